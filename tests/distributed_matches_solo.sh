#!/usr/bin/env bash
# The Woolley ascent through all processes gives the summary of marsim-solo
# flying the same frames, to the bit (burn-out and apoapsis states included),
# and a log whose Taylor telemetry chains exactly onto the logged states.
source "$(dirname "$0")/lib.sh"
for method in tsi rkf78; do
  "$runsh" "$woolley" --integrator "$method" --out "$tmp/$method" > "$tmp/$method.out" 2> "$tmp/$method.err" \
    || { cat "$tmp/$method.err"; fail "run.sh failed ($method)"; }
  "$solo" "$woolley" --integrator "$method" --frames 2 --no-wall-time --summary-json "$tmp/solo_$method.json" > /dev/null
  cmp "$tmp/solo_$method.json" "$tmp/$method/summary.json" || fail "$method: summary.json differs from marsim-solo --frames 2"
  grep -q '"apoapsis"' "$tmp/$method/summary.json" || fail "$method: no apoapsis in the summary"
  "$build/bin/marsim-log" check "$tmp/$method/run.lcmlog" > "$tmp/check_$method.txt" || { cat "$tmp/check_$method.txt"; fail "$method: log check"; }
  lines=$(wc -l < "$tmp/$method/trajectory.csv")
  [ "$lines" -gt 700 ] || fail "$method: trajectory.csv has $lines lines"
done
grep -q "Taylor steps chained, largest relative mismatch 0.000e+00" "$tmp/check_tsi.txt" || { cat "$tmp/check_tsi.txt"; fail "dense output"; }
# Closed-loop guidance polled in the guidance process; a staged vehicle.
for name in lunar_ascent staging_two; do
  "$runsh" "$here/scenarios/$name.ini" --out "$tmp/$name" > /dev/null 2> "$tmp/$name.err" || { cat "$tmp/$name.err"; fail "run.sh failed ($name)"; }
  "$solo" "$here/scenarios/$name.ini" --no-wall-time --summary-json "$tmp/solo_$name.json" > /dev/null
  cmp "$tmp/solo_$name.json" "$tmp/$name/summary.json" || fail "$name: summary.json differs from marsim-solo"
done
pass
