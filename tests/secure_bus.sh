#!/usr/bin/env bash
# A run on a network (run.sh --lcm-url) is authenticated by default
# (docs/lockstep.md, threat model): run.sh makes a fresh key (DIR/run.key,
# mode 0600, handed over as a file name, never on a command line) and says
# so; forged engine-off commands (marsim-inject) are then counted and
# ignored, the run's result that of a private run; its log checks clean with
# marsim-log check --key, and a log with a forged frame fails that check,
# naming the first forged event (and marsim-view --key, replaying it, counts
# that one event unauthenticated). --insecure runs it without a key and warns
# on stderr (the forged commands then change the result); --insecure with
# --key, and --only without a key, are refused.
source "$(dirname "$0")/lib.sh"
id=5151
log="$build/bin/marsim-log"
# The reference: a private run (unkeyed: nobody else on its bus).
"$runsh" "$woolley" --run-id "$id" --out "$tmp/private" > /dev/null 2> "$tmp/private.err" || { cat "$tmp/private.err"; fail "private run"; }
[ ! -e "$tmp/private/run.key" ] || fail "the private run made a key"

attacked() {  # attacked NAME [run.sh options]: a --lcm-url run under 20 forged engine-off commands
  local name="$1"; shift
  "$build/bin/marsim-inject" engine-off "$id" 20 > "$tmp/$name.inject" 2>&1 &
  local inj=$!
  rc=0
  timeout 120 "$runsh" "$woolley" --lcm-url "$LCM_DEFAULT_URL" --run-id "$id" --out "$tmp/$name" "$@" \
    > /dev/null 2> "$tmp/$name.err" || rc=$?
  wait "$inj" || { cat "$tmp/$name.inject"; fail "$name: the injector sent nothing"; }
}

# By default: keyed with a fresh key, the forgeries ignored, the result the private run's.
attacked keyed
grep -q " 20 forged engine-off commands sent" "$tmp/keyed.inject" || { cat "$tmp/keyed.inject"; fail "keyed: fewer than 20 forged commands sent"; }
[ "$rc" -eq 0 ] || { cat "$tmp/keyed.err"; fail "the keyed run under forged commands: exit $rc"; }
grep -q "^run.sh: every message on $LCM_DEFAULT_URL authenticated with a fresh key, $tmp/keyed/run.key" "$tmp/keyed.err" ||
  { cat "$tmp/keyed.err"; fail "run.sh did not say it made a key"; }
[ "$(stat -c %a "$tmp/keyed/run.key")" = 600 ] && [ "$(stat -c %s "$tmp/keyed/run.key")" = 32 ] || fail "run.key is not 32 bytes of mode 0600"
cmp "$tmp/private/summary.json" "$tmp/keyed/summary.json" || fail "forged commands changed the keyed run's summary"
cmp "$tmp/private/trajectory.csv" "$tmp/keyed/trajectory.csv" || fail "forged commands changed the keyed run's trajectory"
grep -E "^\[integrator\] .*unauthenticated [1-9]" "$tmp/keyed.err" > /dev/null ||
  { cat "$tmp/keyed.err"; fail "the integrator did not count the forged commands as unauthenticated"; }
# Used: every logged message carries its MAC (32 bytes more than the private run's).
[ "$(stat -c %s "$tmp/keyed/run.lcmlog")" -gt "$(stat -c %s "$tmp/private/run.lcmlog")" ] || fail "the keyed log carries no MACs"
"$log" check "$tmp/keyed/run.lcmlog" --key "$tmp/keyed/run.key" > "$tmp/check.txt" ||
  { cat "$tmp/check.txt"; fail "the keyed log does not check with its key"; }

# A forged frame in the keyed log: one MARSIM_COMMAND's body changed (its MAC
# left as it was). marsim-log check without the key cannot tell; with it, it fails
# and names that event.
want=$(python3 - "$tmp/keyed/run.lcmlog" "$tmp/forged.lcmlog" <<'PY'
import struct, sys
data = bytearray(open(sys.argv[1], "rb").read())
at, n = 0, 0
while at + 28 <= len(data):
    _, eventnum, _, channel_len, data_len = struct.unpack(">IqqII", data[at:at + 28])
    channel = data[at + 28:at + 28 + channel_len].decode()
    body = at + 28 + channel_len
    if channel == "MARSIM_COMMAND":
        n += 1
        if n == 10:  # the tenth command: flip a bit of its last field byte before the MAC
            data[body + data_len - 33] ^= 0x01
            print(eventnum)
    at = body + data_len
open(sys.argv[2], "wb").write(data)
PY
)
[ -n "$want" ] || fail "no tenth command in the keyed log"
rc=0; "$log" check "$tmp/forged.lcmlog" --key "$tmp/keyed/run.key" > "$tmp/fcheck.txt" 2> "$tmp/fcheck.err" || rc=$?
[ "$rc" -eq 1 ] || { cat "$tmp/fcheck.txt" "$tmp/fcheck.err"; fail "check --key of a forged log: exit $rc, want 1"; }
grep -q "forged: event $want (MARSIM_COMMAND) carries no valid MAC under the key $tmp/keyed/run.key (1 of " "$tmp/fcheck.err" ||
  { cat "$tmp/fcheck.txt" "$tmp/fcheck.err"; fail "check --key did not name the forged event $want"; }
# The viewer checks what check --key checks: replaying the forged log with
# the key, it counts that one command as unauthenticated and shows the rest.
source "$(dirname "$0")/bin.sh"
view_exe="$(marsim_view)"
"$view_exe" --log "$tmp/forged.lcmlog" --rate 0 --port 0 --url-file "$tmp/view.url" --key "$tmp/keyed/run.key" \
  > /dev/null 2> "$tmp/view.err" &
view_pid=$!
for _ in $(seq 200); do [ -f "$tmp/view.url" ] && break; sleep 0.05; done
[ -f "$tmp/view.url" ] || { cat "$tmp/view.err"; fail "marsim-view did not start"; }
for _ in $(seq 100); do grep -q "replayed" "$tmp/view.err" && break; sleep 0.1; done
status=$(python3 -c "import sys, urllib.request; print(urllib.request.urlopen(sys.argv[1] + 'status').read().decode())" "$(cat "$tmp/view.url")")
kill "$view_pid"; wait "$view_pid" 2>/dev/null || true
python3 -c 'import json, sys; s = json.loads(sys.argv[1]); assert s["unauthenticated"] == 1 and s["final"], s' "$status" ||
  fail "marsim-view --key on the forged log: $status"
# Another key: the first event is already foreign.
(umask 077 && head -c 32 /dev/urandom > "$tmp/other.key")
rc=0; "$log" check "$tmp/keyed/run.lcmlog" --key "$tmp/other.key" > /dev/null 2> "$tmp/other.err" || rc=$?
[ "$rc" -eq 1 ] && grep -q "forged: event 0 " "$tmp/other.err" || { cat "$tmp/other.err"; fail "check under another key: exit $rc"; }
# A key file others may read: refused (2), as the processes refuse it.
cp "$tmp/other.key" "$tmp/open.key" && chmod 644 "$tmp/open.key"
rc=0; "$log" check "$tmp/keyed/run.lcmlog" --key "$tmp/open.key" > /dev/null 2> "$tmp/open.err" || rc=$?
[ "$rc" -eq 2 ] && grep -q "mode 0644" "$tmp/open.err" || { cat "$tmp/open.err"; fail "check --key with a 0644 key: exit $rc"; }

# --insecure: warned about, and the forgeries get through.
attacked insecure --insecure
grep -q "^run.sh: WARNING: --insecure: run $id on $LCM_DEFAULT_URL is NOT authenticated" "$tmp/insecure.err" ||
  { cat "$tmp/insecure.err"; fail "--insecure gave no warning"; }
[ ! -e "$tmp/insecure/run.key" ] || fail "--insecure made a key"
# (It ends early: the engine is off from the first forged command, so the
# injector may send fewer than 20 before the run is over.)
cmp -s "$tmp/private/summary.json" "$tmp/insecure/summary.json" &&
  fail "forged engine-off commands did not change an --insecure run (the attack no longer works)"
echo "--insecure under forged commands: $(python3 -c 'import json, sys; s = json.load(open(sys.argv[1])); print("burn-out at", s["burnout"]["t_s"], "s, apoapsis", s["orbit_at_burnout"]["apoapsis_km"], "km, exit", sys.argv[2])' "$tmp/insecure/summary.json" "$rc")"

# Refused before anything runs (2).
rc=0; "$runsh" "$woolley" --lcm-url "$LCM_DEFAULT_URL" --insecure --key "$tmp/other.key" --out "$tmp/r1" > /dev/null 2> "$tmp/r1.err" || rc=$?
[ "$rc" -eq 2 ] && grep -q -- "--insecure and --key exclude each other" "$tmp/r1.err" || { cat "$tmp/r1.err"; fail "--insecure --key: exit $rc"; }
rc=0; "$runsh" "$woolley" --lcm-url "$LCM_DEFAULT_URL" --only guidance --out "$tmp/r2" > /dev/null 2> "$tmp/r2.err" || rc=$?
[ "$rc" -eq 2 ] && grep -q -- "--only on --lcm-url: the processes elsewhere need this run's key" "$tmp/r2.err" || { cat "$tmp/r2.err"; fail "--only without a key: exit $rc"; }
pass
