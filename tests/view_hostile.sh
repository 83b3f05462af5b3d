#!/usr/bin/env bash
# marsim-view under hostile traffic: what a forged packet or connection can
# make it keep is bounded (memory, partial messages, threads), a forged tick
# of another run does not take the page over, and with --key only messages
# with the run's valid tag are shown (tests/view_hostile.py; docs/view.md,
# "Hostile traffic"). The run is a keyed Woolley ascent: its log holds the
# processes' own tags, which the viewer's check must accept.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/bin.sh"
view_exe="$(marsim_view)"
(umask 077 && head -c 32 /dev/urandom > "$tmp/run.key" && head -c 32 /dev/urandom > "$tmp/other.key")
"$runsh" "$woolley" --out "$tmp/run" --key "$tmp/run.key" > "$tmp/run.out" 2>&1 \
  || { cat "$tmp/run.out"; fail "the keyed run failed"; }
log="$tmp/run/run.lcmlog"

python3 "$here/tests/view_hostile.py" "$view_exe" "$log" "$tmp" || fail "the view gave way to hostile traffic"

# --key: the keyed log replayed with its key shows every message; with
# another key, none (each counted as unauthenticated).
replay() {  # replay KEYFILE NAME: prints the replay's final status as JSON
  rm -f "$tmp/$2.url"
  "$view_exe" --log "$log" --rate 0 --port 0 --url-file "$tmp/$2.url" --key "$1" > /dev/null 2> "$tmp/$2.err" &
  local pid=$! i
  for i in $(seq 200); do [ -f "$tmp/$2.url" ] && break; sleep 0.05; done
  [ -f "$tmp/$2.url" ] || { cat "$tmp/$2.err" >&2; return 1; }
  for i in $(seq 100); do grep -q "replayed" "$tmp/$2.err" && break; sleep 0.1; done
  python3 -c "import sys, urllib.request; print(urllib.request.urlopen(sys.argv[1] + 'status').read().decode())" \
    "$(cat "$tmp/$2.url")"
  kill $pid; wait $pid 2>/dev/null || true
}
python3 - "$log" "$(replay "$tmp/run.key" right)" "$(replay "$tmp/other.key" wrong)" <<'PY' \
  || fail "--key does not check the tags as the processes make them"
import json, sys, marsim_log
log, right, wrong = sys.argv[1], json.loads(sys.argv[2]), json.loads(sys.argv[3])
n = {}
for _, _, ch, _ in marsim_log.events(log):
    n[ch] = n.get(ch, 0) + 1
used = sum(v for k, v in n.items() if k in ("MARSIM_TICK", "MARSIM_TAYLOR", "MARSIM_COMMAND", "MARSIM_EVENT",
                                            "MARSIM_SUMMARY", "MARSIM_ABORT"))
print("the right key: %d ticks, %d steps, %d unauthenticated; another key: %d ticks, %d unauthenticated of %d"
      % (right["ticks"], right["steps"], right["unauthenticated"], wrong["ticks"], wrong["unauthenticated"], used))
assert right["final"] and right["unauthenticated"] == 0 and right["ticks"] == n["MARSIM_TICK"] \
    and right["steps"] == n["MARSIM_TAYLOR"], right
assert wrong["ticks"] == 0 and wrong["run_id"] is None and wrong["unauthenticated"] == used, wrong
PY
# A key file others may read is refused, as the processes refuse it.
chmod 644 "$tmp/other.key"
! "$view_exe" --log "$log" --port 0 --key "$tmp/other.key" 2> "$tmp/mode.err" > /dev/null \
  && grep -q "mode 0644" "$tmp/mode.err" || fail "a key file of mode 0644 was accepted"
pass
