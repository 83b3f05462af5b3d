#!/usr/bin/env bash
# scripts/plots.sh makes every figure of docs/figures.md: each a 900x600
# PNG, and the Taylor-coefficient figure draws four chosen steps.
source "$(dirname "$0")/lib.sh"
python3 -c "import numpy, matplotlib" 2>/dev/null || /usr/bin/python3 -c "import numpy, matplotlib" 2>/dev/null || fail "no python3 with matplotlib (scripts/setup.sh installs python3-matplotlib)"
# Under the sanitizers the benchmark's float128 references take minutes:
# the work-precision figure is made in the normal build only.
# Without the benchmarks built (-DMARSIM_BUILD_BENCHMARKS=OFF) plots.sh
# leaves it out by itself.
opts=(); figures=(work_precision)
if sanitized_build; then opts=(--no-bench); figures=(); fi
[ -x "$build/bin/tsi_vs_rkf78" ] || figures=()
"$here/scripts/plots.sh" "${opts[@]}" "$tmp/figs" > "$tmp/plots.out" 2>&1 || { cat "$tmp/plots.out"; fail "plots.sh"; }
for f in "${figures[@]}"; do
  size="$(python3 -c 'import struct,sys; b=open(sys.argv[1],"rb").read(24); print(*struct.unpack(">II", b[16:24]))' "$tmp/figs/$f.png")"
  [ "$size" = "1200 900" ] || fail "$f.png: $size, not 1200x900"
  grep -q "figures/$f.png" "$here/docs/figures.md" || fail "docs/figures.md does not show $f.png"
  # Six methods drawn from the benchmark's rows: 4 cases x 8 methods x 10 tolerances.
  [ "$(wc -l < "$tmp/figs/data/work_precision.dat")" -eq 320 ] || fail "work_precision.dat: expected 320 rows"
done
for f in fig2_1_decay fig2_2_shm fig2_3_euler_vs_rk4 fig2_4_lunar_rise fig2_5_lunar_burn fig2_6_lunar_orbit \
         fig7_1_woolley_3d fig7_2_woolley_yz fig7_3_woolley_xz fig7_4_woolley_xy staging taylor_coefficients; do
  png="$tmp/figs/$f.png"
  [ -s "$png" ] || fail "$f.png was not made"
  python3 - "$png" <<'PY' || fail "$f.png is not a 900x600 PNG"
import struct, sys
b = open(sys.argv[1], "rb").read(24)
assert b[:8] == b"\x89PNG\r\n\x1a\n" and b[12:16] == b"IHDR", "not a PNG"
assert struct.unpack(">II", b[16:24]) == (900, 600), struct.unpack(">II", b[16:24])
PY
  grep -q "figures/$f.png" "$here/docs/figures.md" || fail "docs/figures.md does not show $f.png"
done
# Four steps, one block each, from k = 0 to the step's order.
[ "$(grep -c '^# t0 = ' "$tmp/figs/data/taylor_steps.csv")" -eq 4 ] || fail "expected four Taylor steps"
awk -F, '/^[0-9]/ && ($2 <= 0 || $2 > 1.0000001) { bad = 1 } END { exit bad }' "$tmp/figs/data/taylor_steps.csv" ||
  fail "a relative Taylor term outside (0, 1]"
pass
