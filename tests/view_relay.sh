#!/usr/bin/env bash
# marsim-view without a browser: (1) the path run.sh --view takes from
# outside a run's private network namespace (view/run_view.sh: the page
# served here, a relay inside the run's own namespace forwarding LCM packets
# through a unix socket) receives every message of the run; (2) --log
# replays a log completely; the dense output it serves is the log's Taylor
# polynomials evaluated (checked against marsim_log).
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/bin.sh"
view_exe="$(marsim_view)"

status() { python3 -c "import json, sys, urllib.request; s = json.load(urllib.request.urlopen(sys.argv[1] + 'status')); print(s[sys.argv[2]])" "$1" "$2"; }
wait_final() {  # wait_final URL SECONDS
  local i
  for i in $(seq $(( $2 * 10 ))); do
    [ "$(status "$1" final 2>/dev/null)" = True ] && return 0
    sleep 0.1
  done
  return 1
}

# (1) Relayed from a namespace of the run's own, as run.sh --view does it.
(
  source "$here/view/run_view.sh"
  export MARSIM_VIEW_HOLD=1
  exec > "$tmp/outer.out" 2> "$tmp/outer.err"
  trap 'view_finish || true' EXIT  # as run.sh does: the page held after the run's results
  view_outer 0 "$runsh" "$woolley" --out "$tmp/run"
) &
outer=$!
for i in $(seq 200); do grep -q "live view at" "$tmp/outer.err" 2>/dev/null && break; sleep 0.05; done
url="$(grep -o 'http://127.0.0.1:[0-9]*/' "$tmp/outer.err" | head -1)"
[ -n "$url" ] || { cat "$tmp/outer.err"; fail "view_outer printed no URL"; }
wait_final "$url" 60 || { cat "$tmp/outer.err"; fail "the relayed view never saw the final tick"; }
for i in $(seq 50); do [ -s "$tmp/outer.out" ] && break; sleep 0.1; done  # run.sh's outputs line
steps="$(status "$url" steps)" ticks="$(status "$url" ticks)" events="$(status "$url" events)"
read -r log_steps log_ticks log_events < <(python3 - "$tmp/run/run.lcmlog" <<'PY'
import sys, marsim_log
n = {}
for _, _, ch, _ in marsim_log.events(sys.argv[1]):
    n[ch] = n.get(ch, 0) + 1
print(n.get("MARSIM_TAYLOR"), n.get("MARSIM_TICK"), n.get("MARSIM_EVENT"))
PY
)
echo "relayed: $steps Taylor steps, $ticks ticks, $events events; the log: $log_steps, $log_ticks, $log_events"
[ "$steps" = "$log_steps" ] && [ "$ticks" = "$log_ticks" ] && [ "$events" = "$log_events" ] \
  || fail "the relayed view missed messages"
kill -TERM $outer
wait $outer || fail "view_outer failed"
! status "$url" final 2>/dev/null || fail "the viewer outlived view_outer"

# (2) Replay of the same log, at once.
"$view_exe" --log "$tmp/run/run.lcmlog" --rate 0 --port 0 --url-file "$tmp/replay.url" > /dev/null 2> "$tmp/replay.err" &
replay=$!
for i in $(seq 200); do [ -f "$tmp/replay.url" ] && break; sleep 0.05; done
rurl="$(cat "$tmp/replay.url")"
wait_final "$rurl" 30 || { cat "$tmp/replay.err"; fail "the replay never reached the final tick"; }
sleep 0.3
python3 - "$rurl" "$tmp/run/run.lcmlog" <<'PY' || fail "the replayed dense output differs from the log's polynomials"
import json, sys, urllib.request, marsim_log
url, log = sys.argv[1:3]
s = json.load(urllib.request.urlopen(url + "status"))
steps = [m for _, ch, m in marsim_log.messages(log) if ch == "MARSIM_TAYLOR"]
assert s["steps"] == len(steps) and s["points"] == 9 * len(steps), s
# The served items: read the event stream until every step has come.
items, buf = [], b""
r = urllib.request.urlopen(url + "events", timeout=10)
while sum(i["type"] == "step" for i in items) < len(steps):
    line = r.readline()
    if line.startswith(b"data: "):
        items += json.loads(line[6:])
served = [i for i in items if i["type"] == "step"]
worst = 0.0
for a, b in zip(served, steps):
    assert (a["frame"], a["index"], a["t0"], a["h"]) == (b.frame, b.index, b.t0_s, b.h_s)
    for j, p in enumerate(a["pts"]):
        want = marsim_log.step_state(b, b.h_s * j / 8)
        worst = max(worst, max(abs(x - y) for x, y in zip(p[1:], want)))
print("replayed: %d steps, %d points, each the log's polynomial at its point (largest difference %g)"
      % (len(served), s["points"], worst))
assert worst == 0.0
PY
kill $replay; wait $replay 2>/dev/null || true

# (3) An idle relay stops on TERM: no packet comes, so it waits its 0.2 s
# and exits (once it spun on its socket until run.sh killed it).
"$view_exe" --relay-to "$tmp/idle.sock" --ready-file "$tmp/idle.ready" > /dev/null 2> "$tmp/idle.err" &
idle=$!
for i in $(seq 100); do [ -f "$tmp/idle.ready" ] && break; sleep 0.05; done
[ -f "$tmp/idle.ready" ] || { cat "$tmp/idle.err"; fail "the idle relay did not start"; }
sleep 0.3
kill -TERM $idle
for i in $(seq 20); do kill -0 $idle 2>/dev/null || break; sleep 0.05; done
if kill -0 $idle 2>/dev/null; then
  kill -9 $idle; fail "an idle relay was still running 1 s after TERM"
fi
wait $idle || fail "the idle relay exited with $? on TERM"
echo "an idle relay stopped within 1 s of TERM"
pass
