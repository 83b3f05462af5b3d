#!/usr/bin/env bash
# Message authentication (docs/lockstep.md, "Threat model"): with a key,
# every message carries a MAC and the log is byte-identical between runs;
# trajectory and summary are those of an unkeyed run, and the log (MACs
# after each message) checks clean, reads in Python and replays through
# lcm-logplayer to a keyed guidance. 20 forged engine-off commands with the
# run's id change an unkeyed run's result, and change nothing in a keyed
# run (counted as unauthenticated). A key file others may read is refused.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/bin.sh"
id=4343
key="$tmp/run.key"
(umask 077 && head -c 32 /dev/urandom | od -An -v -tx1 | tr -d ' \n' > "$key" && echo >> "$key")
run() {  # run NAME [run.sh options]
  local name="$1"; shift
  timeout 120 "$runsh" "$woolley" --run-id "$id" --out "$tmp/$name" "$@" > /dev/null 2> "$tmp/$name.err" ||
    { cat "$tmp/$name.err"; fail "$name: run failed"; }
}
same() {  # same A B FILE...
  local a="$1" b="$2"; shift 2
  for f in "$@"; do cmp "$tmp/$a/$f" "$tmp/$b/$f" || fail "$f differs between $a and $b"; done
}
run plain
run keyed1 --key "$key"
run keyed2 --key "$key"
same keyed1 keyed2 run.lcmlog trajectory.csv summary.json
same plain keyed1 trajectory.csv summary.json
cmp -s "$tmp/plain/run.lcmlog" "$tmp/keyed1/run.lcmlog" && fail "the keyed log carries no MAC"
# Each message 32 bytes longer: a MAC after each.
plain_size=$(stat -c %s "$tmp/plain/run.lcmlog") keyed_size=$(stat -c %s "$tmp/keyed1/run.lcmlog")
events=$(python3 - "$tmp/plain/run.lcmlog" <<'PY'
import struct, sys
n = 0
with open(sys.argv[1], "rb") as f:
    while len(h := f.read(28)) == 28:
        _, _, _, channel_len, data_len = struct.unpack(">IqqII", h)
        f.seek(channel_len + data_len, 1)
        n += 1
print(n)
PY
)
[ "$keyed_size" -eq $((plain_size + 32 * events)) ] ||
  fail "keyed log is $keyed_size bytes, want $plain_size + 32 x $events"
"$build/bin/marsim-log" check "$tmp/keyed1/run.lcmlog" > "$tmp/check.txt" || { cat "$tmp/check.txt"; fail "the keyed log does not check"; }
# lcm-gen's Python decoders ignore the MAC too: each keyed message is the
# plain one plus 32 bytes and decodes to the same message.
python3 - "$tmp/plain/run.lcmlog" "$tmp/keyed1/run.lcmlog" <<'PY' || fail "Python decodes the keyed log differently"
import struct, sys
import marsim
def read(path):
    with open(path, "rb") as f:
        while len(h := f.read(28)) == 28:
            _, _, _, channel_len, data_len = struct.unpack(">IqqII", h)
            yield f.read(channel_len).decode(), f.read(data_len)
types = {"MARSIM_TICK": "frame_tick_t", "MARSIM_TAYLOR": "taylor_step_t", "MARSIM_EVENT": "event_t",
         "MARSIM_ATMOSPHERE": "atmosphere_model_t", "MARSIM_COMMAND": "guidance_command_t",
         "MARSIM_SUMMARY": "run_summary_t"}
for (ca, da), (cb, db) in zip(read(sys.argv[1]), read(sys.argv[2]), strict=False):
    assert ca == cb and len(db) == len(da) + 32 and db[:len(da)] == da, ca
    t = getattr(marsim, types[ca])
    assert t.decode(db).encode() == t.decode(da).encode() == da, ca
PY
if py=$(marsim_python 2>/dev/null); then
  "$py" - "$tmp/plain/run.lcmlog" "$tmp/keyed1/run.lcmlog" <<'PY' || fail "Python reads the keyed log differently"
import sys
import numpy as np
import marsim_log
a, b = marsim_log.load(sys.argv[1]), marsim_log.load(sys.argv[2])
assert a.summary_json == b.summary_json
assert np.array_equal(a.states, b.states) and np.array_equal(a.taylor, b.taylor)
PY
fi
# A replay of the keyed log reaches a keyed guidance (the MACs are over the
# same channels) whose commands match the logged ones.
"$build/bin/marsim-log" compare-replay "$tmp/keyed1/run.lcmlog" --timeout 20 > "$tmp/compare.txt" &
cmp_pid=$!
"$build/bin/marsim-guidance" "$woolley" --replay --timeout 20 --key "$key" 2> "$tmp/replay.err" &
g_pid=$!
sleep 0.5
lcm-logplayer -s 200 "$tmp/keyed1/run.lcmlog" > /dev/null
wait $g_pid || { cat "$tmp/replay.err"; fail "keyed replaying guidance failed"; }
wait $cmp_pid || { cat "$tmp/compare.txt"; fail "replayed commands differ"; }

# Forged engine-off commands with the run's id, sent as the run goes (on
# this namespace's bus, --lcm-url, where the injector is).
forged() {  # forged NAME [run.sh options]
  local name="$1"; shift
  "$build/bin/marsim-inject" engine-off "$id" 20 > "$tmp/$name.inject" 2>&1 &
  local inj=$!
  timeout 120 "$runsh" "$woolley" --lcm-url "$LCM_DEFAULT_URL" --run-id "$id" --out "$tmp/$name" "$@" > /dev/null 2> "$tmp/$name.err" || true
  wait "$inj" || { cat "$tmp/$name.inject"; fail "$name: the injector sent nothing"; }
}
# The attack is a race: a forged command is taken only if it reaches the
# clock after it has moved to the command's frame and before guidance's
# answer does. On a loaded machine all 20 can lose it (CI's dry run of
# 8976605, this test started beside the suite's heaviest), so up to three
# unkeyed runs are forged; one changed run shows the attack works.
changed=0
for attempt in 1 2 3; do
  rm -rf "$tmp/forged_plain"  # the last attempt's outputs stay for a failure's diagnosis
  forged forged_plain --insecure
  if ! cmp -s "$tmp/plain/summary.json" "$tmp/forged_plain/summary.json"; then changed=1; break; fi
  echo "forged unkeyed run $attempt: its summary is the unforged run's"
done
[ "$changed" = 1 ] ||
  fail "20 forged engine-off commands did not change an unkeyed run in 3 runs (the test's attack no longer works)"
forged forged_keyed --key "$key"
grep -q " 20 forged engine-off commands sent" "$tmp/forged_keyed.inject" || { cat "$tmp/forged_keyed.inject"; fail "fewer than 20 forged commands sent to the keyed run"; }
same keyed1 forged_keyed run.lcmlog trajectory.csv summary.json
grep -E "^\[integrator\] .*unauthenticated [1-9]" "$tmp/forged_keyed.err" > /dev/null ||
  { cat "$tmp/forged_keyed.err"; fail "the integrator did not report the unauthenticated commands"; }

# The atmosphere server's point queries: answered with the key, not without.
"$build/bin/marsim-atmosphere" serve "$woolley" --run-id 78 --timeout 3 --key "$key" 2> "$tmp/serve.err" &
srv=$!
"$build/bin/marsim-atmosphere" ask --height-km 37.5 --key "$key" > /dev/null || { cat "$tmp/serve.err"; fail "a keyed query got no answer"; }
rc=0; "$build/bin/marsim-atmosphere" ask --height-km 37.5 --wait 1 > /dev/null 2>&1 || rc=$?
[ "$rc" -eq 4 ] || fail "a keyed server answered a query without a MAC (ask exit $rc)"
wait $srv || true
grep -q "unauthenticated [1-9]" "$tmp/serve.err" || { cat "$tmp/serve.err"; fail "the server did not report the unauthenticated query"; }

# A generated key: same result as any key.
run generated --key generate
same keyed1 generated trajectory.csv summary.json

# Key files refused: readable by others, wrong size.
cp "$key" "$tmp/open.key" && chmod 644 "$tmp/open.key"
rc=0; "$runsh" "$woolley" --run-id "$id" --out "$tmp/refused" --key "$tmp/open.key" > /dev/null 2> "$tmp/refused.err" || rc=$?
[ "$rc" -eq 2 ] || { cat "$tmp/refused.err"; fail "a key file of mode 0644 gave exit $rc, want 2"; }
grep -q "mode 0644.*0600 or stricter" "$tmp/refused.err" || { cat "$tmp/refused.err"; fail "no clear error for mode 0644"; }
(umask 077 && printf 'short' > "$tmp/short.key")
rc=0; "$build/bin/marsim-guidance" "$woolley" --key "$tmp/short.key" 2> "$tmp/short.err" || rc=$?
[ "$rc" -eq 2 ] && grep -q "holds 5 bytes" "$tmp/short.err" || { cat "$tmp/short.err"; fail "a 5-byte key file was not refused"; }
pass
