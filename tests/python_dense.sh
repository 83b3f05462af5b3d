#!/usr/bin/env bash
# marsim_log's Run.dense() returns points for every method: the Woolley
# ascent through all processes by each, its step polynomials (Taylor series,
# or a Runge-Kutta step's Hermite interpolant) checked at the knots against
# the step end states and between them against the float128 TSI reference
# (marsim-solo --reference-csv), within docs/trajectory.md's bounds.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/bin.sh"
py="$(marsim_python)" || fail "python3 with numpy is missing"
methods="tsi rkf45 rkf56 rkf78 dopri87 rk4 euler"
for m in $methods; do
  "$runsh" "$woolley" --integrator "$m" --out "$tmp/$m" > /dev/null 2> "$tmp/$m.err" || { cat "$tmp/$m.err"; fail "run.sh failed ($m)"; }
done
# A sample every 1/8 of the fixed steps' 0.1 s: their knots lie on it.
"$solo" "$woolley" --reference-csv "$tmp/reference.csv" --sample-s 0.0125 > /dev/null || fail "marsim-solo --reference-csv failed"
"$py" "$here/tests/python_dense.py" "$tmp" "$tmp/reference.csv" $methods || fail "dense output"
pass
