#!/usr/bin/env bash
# Makes the project's figures (PNG, matplotlib: scripts/figures.py) in OUTDIR: the workshop's
# figures 2.1-2.6, the thesis's figures 7.1-7.4, the staging comparison and
# the decay of the Taylor coefficients along a TSI run.
#   scripts/plots.sh OUTDIR
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$here/scripts/tool_info.sh"; answer_help_version "$0" "$@"
build="${BUILD_DIR:-$here/build}"
bench=1
if [ "${1:-}" = "--no-bench" ]; then bench=0; shift; fi
[ $# -eq 1 ] && [ "${1#-}" = "$1" ] || { echo "usage: scripts/plots.sh [--no-bench] OUTDIR (--help: what it makes)" >&2; exit 2; }
out="$1"
# MARSIM_SKIP_SETUP=1 (the test suite): the build is current, do not rebuild.
[ "${MARSIM_SKIP_SETUP:-}" = 1 ] || "$here/scripts/setup.sh" "$build" > /dev/null
# figures.py needs matplotlib: the first python3 that has it (pyenv's may
# not; Debian's python3-matplotlib).
py=""
for p in python3 /usr/bin/python3; do
  if "$p" -c "import numpy, matplotlib" 2>/dev/null; then py="$p"; break; fi
done
[ -n "$py" ] || { echo "plots.sh: no python3 with numpy and matplotlib (apt-get install python3-numpy python3-matplotlib)" >&2; exit 2; }
mkdir -p "$out/data"
out="$(cd "$out" && pwd)"
d="$out/data"
solo="$build/bin/marsim-solo"
sc="$here/scenarios"

say() { echo "plots: $*" >&2; }
say "workshop 2.1-2.3: Euler and RK4 on decay and SHM"
# Workshop figs. 2.1-2.3: Euler at several step sizes against the exact
# solution; Euler against RK4 at equal numbers of evaluations (RK4 takes
# four a step, so its step is four times Euler's).
for h in 10 25 50; do
  "$solo" "$sc/decay.ini" --integrator euler --set integrator.fixed_step_s=$h --trajectory-csv "$d/decay_euler_$h.csv" > /dev/null
done
for h in 0.01 0.05 0.1; do
  "$solo" "$sc/shm.ini" --integrator euler --set integrator.fixed_step_s=$h --trajectory-csv "$d/shm_euler_$h.csv" > /dev/null
done
"$solo" "$sc/shm.ini" --integrator rk4 --set integrator.fixed_step_s=0.4 --trajectory-csv "$d/shm_rk4_0.4.csv" > /dev/null
say "lunar ascent, Woolley, staging (marsim-solo)"
# Smooth curves: the trajectories are sampled from TSI's dense output.
"$solo" "$sc/lunar_ascent.ini" --sample-s 0.1 --trajectory-csv "$d/lunar.csv" > /dev/null
"$solo" "$sc/mars_woolley.ini" --sample-s 0.5 --trajectory-csv "$d/woolley.csv" > /dev/null
"$solo" "$sc/staging_one.ini" --trajectory-csv "$d/staging_one.csv" > /dev/null
"$solo" "$sc/staging_two.ini" --trajectory-csv "$d/staging_two.csv" > /dev/null
say "Woolley through all processes, for its Taylor steps (scripts/run.sh)"
"$here/scripts/run.sh" "$sc/mars_woolley.ini" --out "$d/woolley_run" > "$d/woolley_run.log" 2>&1 ||
  { cat "$d/woolley_run.log" >&2; exit 1; }
"$build/bin/marsim-log" taylor "$d/woolley_run/run.lcmlog" > "$d/taylor.csv"
# Four Taylor steps of that run, one block each: the first step
# after launch, mid-burn, just before burn-out (142.5 s) and mid-coast.
awk -F, -v picks="0 70 140 900" '
  NR == 1 || $6 != "taylor" { next }
  { if (n == 0 || $1 != last) { n++; t0[n] = $1; h[n] = $2; p[n] = $3; last = $1 } c[n, $4] = $5 }
  END {
    m = split(picks, want, " ")
    for (j = 1; j <= m; j++) {
      best = 1
      for (i = 1; i <= n; i++) if ((t0[i] - want[j])^2 < (t0[best] - want[j])^2) best = i
      printf "# t0 = %.4g s, h = %.3g s, order %d\n", t0[best], h[best], p[best]
      for (k = 0; k <= p[best]; k++) printf "%d,%s\n", k, c[best, k]
      printf "\n\n"
    }
  }' "$d/taylor.csv" > "$d/taylor_steps.csv"

if [ "$bench" = 1 ] && [ ! -x "$build/bin/tsi_vs_rkf78" ]; then
  say "no work-precision figure: $build/bin/tsi_vs_rkf78 is not built (-DMARSIM_BUILD_BENCHMARKS=ON builds it)"
  bench=0
fi
if [ "$bench" = 1 ]; then
  say "work-precision: bench/tsi_vs_rkf78 --quick (about 30 s)"
  "$build/bin/tsi_vs_rkf78" --quick > "$d/tsi_vs_rkf78.txt"
  # The benchmark's flight rows: vehicle launch method tol steps evals cpu_us error.
  awk 'NF == 8 && $1 ~ /^mars_/ && $4 ~ /^1e-/' "$d/tsi_vs_rkf78.txt" > "$d/work_precision.dat"
fi
say "drawing (scripts/figures.py, matplotlib)"
[ "$bench" = 1 ] || rm -f "$d/work_precision.dat"
"$py" "$here/scripts/figures.py" "$d" "$out"
echo "figures in $out:"
ls "$out"/*.png
