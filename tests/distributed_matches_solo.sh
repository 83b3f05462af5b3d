#!/usr/bin/env bash
# The Woolley ascent through all processes gives the summary of marsim-solo
# flying the same frames, to the bit (burn-out and apoapsis states included),
# and a log whose Taylor telemetry chains exactly onto the logged states.
# Its trajectory.csv (sampled from the step telemetry: Taylor series, or
# RKF78's Hermite interpolants) is marsim-solo's --frames 2 --trajectory-csv
# byte for byte; a row every second of
# simulation time, and one per event.
source "$(dirname "$0")/lib.sh"
for method in tsi rkf78; do
  "$runsh" "$woolley" --integrator "$method" --out "$tmp/$method" > "$tmp/$method.out" 2> "$tmp/$method.err" \
    || { cat "$tmp/$method.err"; fail "run.sh failed ($method)"; }
  "$solo" "$woolley" --integrator "$method" --frames 2 --no-wall-time --summary-json "$tmp/solo_$method.json" \
    --trajectory-csv "$tmp/solo_$method.csv" > /dev/null
  cmp "$tmp/solo_$method.json" "$tmp/$method/summary.json" || fail "$method: summary.json differs from marsim-solo --frames 2"
  grep -q '"apoapsis"' "$tmp/$method/summary.json" || fail "$method: no apoapsis in the summary"
  "$build/bin/marsim-log" check "$tmp/$method/run.lcmlog" > "$tmp/check_$method.txt" || { cat "$tmp/check_$method.txt"; fail "$method: log check"; }
  csv="$tmp/$method/trajectory.csv"
  # Times never go back; the flight's end is the last row.
  awk -F, 'NR > 2 && $1 < t { bad = 1 } NR > 1 { t = $1 } END { exit bad }' "$csv" || fail "$method: trajectory.csv goes back in time"
  t_end=$(tail -1 "$csv" | cut -d, -f1)
  events=$(awk -F, 'NR > 2 && $19 != "" { n++ } END { print n + 0 }' "$csv")
  [ "$events" -ge 3 ] || fail "$method: $events event rows"
  # Both methods sample their step polynomials (RK: Hermite interpolants).
  cmp "$tmp/solo_$method.csv" "$csv" || fail "$method: trajectory.csv differs from marsim-solo --frames 2 --trajectory-csv"
  # The samples are t = 1, 2, ... s, each once, up to the end.
  awk -F, -v end="$t_end" 'NR > 2 && $19 == "" { k++; if ($1 != k) bad = 1 } END { exit bad || k != int(end) - (int(end) == end) }' "$csv" ||
    fail "$method: the samples of trajectory.csv are not one a second up to $t_end s"
done
grep -q "Taylor steps chained, largest relative mismatch 0.000e+00" "$tmp/check_tsi.txt" || { cat "$tmp/check_tsi.txt"; fail "dense output"; }
# RKF78's Hermite steps chain to rounding (their ends are evaluated, not the integrated states).
grep -Eq "dense output: [1-9][0-9]* Taylor steps chained" "$tmp/check_rkf78.txt" || { cat "$tmp/check_rkf78.txt"; fail "rkf78: no dense output"; }
# A dispersed density profile: the atmosphere server disperses the fit
# through prepare_atmosphere as marsim-solo does, so the flights agree to the bit.
disp=(--set atmosphere.density_dispersion=1 --set atmosphere.density_seed=7)
"$runsh" "$woolley" "${disp[@]}" --integrator tsi --out "$tmp/dispersed" > /dev/null 2> "$tmp/dispersed.err" ||
  { cat "$tmp/dispersed.err"; fail "run.sh failed (dispersed density)"; }
"$solo" "$woolley" "${disp[@]}" --integrator tsi --frames 2 --no-wall-time --summary-json "$tmp/solo_dispersed.json" > /dev/null
cmp "$tmp/solo_dispersed.json" "$tmp/dispersed/summary.json" || fail "dispersed density: summary.json differs from marsim-solo"
cmp -s "$tmp/solo_dispersed.json" "$tmp/solo_tsi.json" && fail "dispersed density: the summary is the undispersed one"
# Closed-loop guidance polled in the guidance process; a staged vehicle.
for name in lunar_ascent staging_two; do
  "$runsh" "$here/scenarios/$name.ini" --out "$tmp/$name" > /dev/null 2> "$tmp/$name.err" || { cat "$tmp/$name.err"; fail "run.sh failed ($name)"; }
  "$solo" "$here/scenarios/$name.ini" --no-wall-time --summary-json "$tmp/solo_$name.json" > /dev/null
  cmp "$tmp/solo_$name.json" "$tmp/$name/summary.json" || fail "$name: summary.json differs from marsim-solo"
done
pass
