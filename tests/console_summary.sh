#!/usr/bin/env bash
# marsim-solo's console summary says what the integrator did (sim/flight/console.cc):
# a fixed-step method prints its step, not a tolerance, and is warned about
# when halving the step moves the coast's end by more than 0.1% of the climb
# (RK4 at 0.1 s flies Woolley to ~1900 km, not 390; a 20 s vacuum coast at
# 0.1 s is fine); a gravity-free staged flight prints no circularisation and
# its ascent propellant is the stages' propellant (the scenario's
# stage_propellant_kg), not the mass lost with the dropped dry stage; the
# one-column Mars table is a single notice, not a warning.
source "$(dirname "${BASH_SOURCE[0]}")/preamble.sh"
solo="$build/bin/marsim-solo"
sc="$here/scenarios"
failed=0 passed=0
check() { if eval "$2"; then passed=$((passed + 1)); else echo "FAIL: $1" >&2; failed=$((failed + 1)); fi; }

"$solo" "$sc/mars_woolley.ini" --integrator rk4 --set integrator.fixed_step_s=0.1 > "$tmp/rk4.txt"
check "rk4 prints its step" "head -1 '$tmp/rk4.txt' | grep -q 'rk4, fixed step 0.1 s\$'"
check "rk4 prints no tolerance" "! grep -q tolerance '$tmp/rk4.txt'"
check "rk4 at 0.1 s is warned about" "grep -q 'warning: rk4.s fixed step 0.1 s is coarse' '$tmp/rk4.txt'"
"$solo" "$sc/coast_only.ini" --integrator euler --set integrator.fixed_step_s=0.1 > "$tmp/coast.txt"
check "euler prints its step" "head -1 '$tmp/coast.txt' | grep -q 'euler, fixed step 0.1 s\$'"
"$solo" "$sc/coast_only.ini" --integrator rk4 --set integrator.fixed_step_s=0.1 > "$tmp/coast_rk4.txt"
check "rk4 on a short vacuum coast is not warned about" "! grep -q warning '$tmp/coast_rk4.txt'"

"$solo" "$sc/mars_woolley.ini" > "$tmp/tsi.txt"
check "tsi prints its tolerance" "head -1 '$tmp/tsi.txt' | grep -q 'tsi, tolerance 1e-12\$'"
check "the one-column table is one notice" "[ \"\$(grep -c 'notice: the atmosphere table is one column' '$tmp/tsi.txt')\" = 1 ]"
check "a tsi run has no warning" "! grep -qi warning '$tmp/tsi.txt'"

"$solo" "$sc/staging_two.ini" > "$tmp/staging.txt"
check "no circularisation without gravity" "! grep -q circularisation '$tmp/staging.txt'"
want="$(sed -n 's/^stage_propellant_kg *= *\([0-9., ]*\).*/\1/p' "$sc/staging_two.ini" | tr ',' '\n' | awk '{s += $1} END {printf "%.4f", s}')"
check "ascent propellant is the stages' $want kg" "grep -q 'ascent propellant $want kg' '$tmp/staging.txt'"

[ "$failed" = 0 ] || { cat "$tmp"/*.txt >&2; }
echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
