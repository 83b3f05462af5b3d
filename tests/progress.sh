#!/usr/bin/env bash
# A paced run (--rate R) not on a terminal prints a status line every 5 s of
# wall time: simulation time, phase, altitude, speed, frames per second and
# the wall time left; its coast estimate (Kepler time to apoapsis at the pace
# so far) adds up to the apoapsis time of summary.json within a frame's worth.
# An unpaced run prints none; a bad --progress is refused (2).
source "$(dirname "$0")/lib.sh"
"$runsh" "$woolley" --rate 120 --out "$tmp/paced" > "$tmp/paced.out" 2> "$tmp/paced.err" || { cat "$tmp/paced.err"; fail "paced run"; }
grep -E '^t = [0-9.]+ s  (burn|coast)  h = [0-9.]+ km  v = [0-9.]+ m/s  [0-9.]+ frames/s  wall left ' "$tmp/paced.out" > "$tmp/lines" ||
  { cat "$tmp/paced.out"; fail "no status line"; }
t_apo=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["apoapsis"]["t_s"])' "$tmp/paced/summary.json")
# On a coast line: t + left * pace = the apoapsis time, pace = 120 (within 25 %: a loaded machine falls behind).
awk -v apo="$t_apo" '$5 == "coast" && $NF == "s" { t = $3; left = $(NF-1); n++; est = t + left * 120
  if (est < apo - 0.25 * (apo - t) - 2 || est > apo + 0.25 * (apo - t) + 2) { print "estimate " est " for " apo; bad = 1 } }
  END { exit bad || n == 0 }' "$tmp/lines" || { cat "$tmp/lines"; fail "the wall time left does not add up to the apoapsis"; }
"$runsh" "$woolley" --out "$tmp/fast" > "$tmp/fast.out" 2> /dev/null || fail "unpaced run"
! grep -q "wall left" "$tmp/fast.out" || fail "an unpaced run printed status lines"
rc=0; "$build/bin/marsim-integrator" "$woolley" --progress loud > /dev/null 2> "$tmp/bad.err" || rc=$?
[ "$rc" -eq 2 ] && grep -q -- "--progress loud" "$tmp/bad.err" || fail "--progress loud: code $rc"
pass
