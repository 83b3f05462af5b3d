#!/usr/bin/env bash
# scripts/run.sh --view with the view held (MARSIM_VIEW_HOLD=1, as on a
# terminal): once the flight has ended, and while the page still serves,
# the run's outputs are final (summary.json, trajectory.csv, run.lcmlog; no
# FAILED) and its result lines are on stdout; TERM then stops the view and
# run.sh exits 0.
source "$(dirname "$0")/lib.sh"
out="$tmp/run"
MARSIM_VIEW_HOLD=1 "$runsh" "$woolley" --view --view-port 0 --out "$out" > "$tmp/stdout" 2> "$tmp/stderr" &
run=$!  # our own child, not yet reaped: its PID is still its own
held=""
for i in $(seq 600); do
  grep -q "the view stays at" "$tmp/stderr" 2>/dev/null && { held=1; break; }
  kill -0 "$run" 2>/dev/null || break
  sleep 0.1
done
[ -n "$held" ] || { cat "$tmp/stderr"; fail "run.sh --view never said it holds the view"; }
url="$(grep -o 'http://127.0.0.1:[0-9]*/' "$tmp/stderr" | head -1)"
[ -n "$url" ] || fail "run.sh printed no view URL"
# The page serves, and has seen the run's final tick (within 10 s: the
# viewer reads the relayed messages on its own time).
final="$(python3 -c "
import json, sys, time, urllib.request
for _ in range(100):
    final = json.load(urllib.request.urlopen(sys.argv[1] + 'status'))['final']
    if final: break
    time.sleep(0.1)
print(final)" "$url")" ||
  fail "the held view does not answer at $url"
[ "$final" = True ] || fail "the held view has not seen the final tick (final: $final)"
[ ! -e "$out/FAILED" ] || fail "FAILED exists while the view is held: $(cat "$out/FAILED")"
for f in summary.json trajectory.csv run.lcmlog; do
  [ -s "$out/$f" ] || fail "$out/$f is missing while the view is held"
  [ ! -e "$out/$f.part" ] || fail "$out/$f.part is left while the view is held"
done
# The result lines, from summary.json itself (not from run.sh's words).
read -r t_s h_km < <(python3 -c "import json, sys; a = json.load(open(sys.argv[1]))['apoapsis']; print('%.3f %.3f' % (a['t_s'], a['altitude_km']))" "$out/summary.json")
grep -q "apoapsis  t = $t_s s  h = $h_km km" "$tmp/stdout" ||
  { cat "$tmp/stdout"; fail "no apoapsis result line (t = $t_s s, h = $h_km km) on stdout while the view is held"; }
grep -q "^outputs: $out/run.lcmlog $out/trajectory.csv $out/summary.json$" "$tmp/stdout" ||
  { cat "$tmp/stdout"; fail "no outputs line on stdout while the view is held"; }
kill -0 "$run" 2>/dev/null || fail "run.sh ended before the view was stopped"
echo "held view at $url: apoapsis h = $h_km km printed, outputs final, no FAILED"
kill -TERM "$run"
rc=0
wait "$run" || rc=$?
[ "$rc" -eq 0 ] || { cat "$tmp/stderr"; fail "run.sh exited $rc after the view was stopped"; }
! python3 -c "import sys, urllib.request; urllib.request.urlopen(sys.argv[1] + 'status', timeout=2)" "$url" 2>/dev/null ||
  fail "the view still serves after run.sh ended"
[ ! -e "$out/FAILED" ] || fail "FAILED appeared when the view was stopped"
pass
