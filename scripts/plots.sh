#!/usr/bin/env bash
# Makes the project's figures (PNG, gnuplot) in OUTDIR: the workshop's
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
if ! command -v gnuplot > /dev/null; then
  sudo_cmd=""; [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq gnuplot-nox > /dev/null
fi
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
# Four Taylor steps of that run, one gnuplot block each: the first step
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
{ echo "array T[4]"; grep '^#' "$d/taylor_steps.csv" | sed 's/^# //' | awk '{ printf "T[%d] = \"%s\"\n", NR, $0 }'; } > "$d/taylor_steps.gp"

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
say "drawing (gnuplot)"
cd "$d"
gnuplot <<'GP'
set datafile separator ","
set terminal pngcairo size 900,600 noenhanced font ",11"
set grid
set key box opaque

set output "../fig2_1_decay.png"
set title "Radioactive decay of Pu-238 (workshop fig. 2.1): Euler against N0 exp(-lambda t)"
set xlabel "t [yr]"; set ylabel "N / N0 [dimensionless]"
set key top right
lambda = log(2) / 87.7
set xrange [0:500]; set yrange [0:1.05]
set samples 500
plot exp(-lambda*x) with lines lw 2 lc rgb "black" title "analytic", \
     "decay_euler_50.csv" every ::1 using 1:2 with points pt 7 ps 1.1 title "Euler, h = 50 yr", \
     "decay_euler_25.csv" every ::1 using 1:2 with points pt 5 ps 0.8 title "Euler, h = 25 yr", \
     "decay_euler_10.csv" every ::1 using 1:2 with points pt 9 ps 0.7 title "Euler, h = 10 yr"
unset xrange; unset yrange

set output "../fig2_2_shm.png"
set title "Simple harmonic motion (workshop fig. 2.2): Euler against cos(omega t), omega = 1 rad/s"
set xlabel "t [s]"; set ylabel "x [m]"
set key outside right top
set xrange [0:20]
plot cos(x) with lines lw 2 lc rgb "black" title "analytic", \
     "shm_euler_0.1.csv" every ::1 using 1:2 with points pt 7 ps 0.5 title "Euler, h = 0.1 s", \
     "shm_euler_0.05.csv" every 2::1 using 1:2 with points pt 5 ps 0.4 title "Euler, h = 0.05 s", \
     "shm_euler_0.01.csv" every 10::1 using 1:2 with points pt 9 ps 0.4 title "Euler, h = 0.01 s"

set output "../fig2_3_euler_vs_rk4.png"
set title "Euler against RK4 at equal evaluations (workshop fig. 2.3): 200 evaluations over 20 s"
plot cos(x) with lines lw 2 lc rgb "black" title "analytic", \
     "shm_euler_0.1.csv" every ::1 using 1:2 with points pt 7 ps 0.5 title "Euler, h = 0.1 s", \
     "shm_rk4_0.4.csv" every ::1 using 1:2 with points pt 5 ps 0.8 title "RK4, h = 0.4 s"
unset xrange

R = 1731.1
set output "../fig2_4_lunar_rise.png"
set title "Lunar ascent, first 16 s: vertical rise and pitch-over (workshop fig. 2.4)"
set xlabel "downrange [m]"; set ylabel "altitude [m]"
set key inside top left
plot "lunar.csv" every ::1 using ($1<=16 ? R*1e3*atan2($3,$2) : 1/0):($1<=16 ? $9*1e3 : 1/0) with lines lw 2 title "trajectory", \
     "lunar.csv" every ::1 using ((abs($1/2-floor($1/2+0.5))<1e-6 && $1<=16) ? R*1e3*atan2($3,$2) : 1/0):($9*1e3) with points pt 7 ps 1.2 title "every 2 s"

set output "../fig2_5_lunar_burn.png"
set title "Lunar ascent: altitude against downrange over the burn (workshop fig. 2.5)"
set xlabel "downrange [km]"; set ylabel "altitude [km]"
set key inside bottom right
plot "lunar.csv" every ::1 using ((strcol(18) eq "burn") ? R*atan2($3,$2) : 1/0):9 with lines lw 2 title "burn"

set output "../fig2_6_lunar_orbit.png"
set title "Lunar ascent, burn and coast, altitude magnified 10x (workshop fig. 2.6)"
set size ratio -1
set key outside right top
set xlabel "x [km]"; set ylabel "y [km]"
set parametric; set trange [0:2*pi]
plot R*cos(t), R*sin(t) with lines lc rgb "gray" title "Moon", \
     "lunar.csv" every ::1 using ((strcol(18) eq "burn") ? (R+10*$9)*cos(atan2($3,$2)) : 1/0):((R+10*$9)*sin(atan2($3,$2))) with lines lw 2 title "burn", \
     "lunar.csv" every ::1 using ((strcol(18) ne "burn") ? (R+10*$9)*cos(atan2($3,$2)) : 1/0):((R+10*$9)*sin(atan2($3,$2))) with lines lw 2 title "coast"
unset parametric

# Thesis figs. 7.1-7.4: Mars (equatorial radius, model.md) drawn, equal axes.
RM = 3396.19
burn(c) = (strcol(18) eq "burn") ? column(c)/1e3 : 1/0
coast(c) = (strcol(18) ne "burn") ? column(c)/1e3 : 1/0
set output "../fig7_1_woolley_3d.png"
set title "Woolley MAV ascent to apoapsis, Mars-centred inertial frame (thesis fig. 7.1)"
set xlabel "x [km]"; set ylabel "y [km]"; set zlabel "z [km]" rotate parallel
set view 65, 160
set view equal xyz
set xyplane 0
set xrange [-4000:4000]; set yrange [-4000:4000]; set zrange [-4000:4000]
set xtics 3000; set ytics 3000; set ztics 3000
set parametric; set urange [0:2*pi]; set vrange [-pi/2:pi/2]; set isosamples 48, 24
set hidden3d offset 0
splot RM*cos(u)*cos(v), RM*sin(u)*cos(v), RM*sin(v) with lines lc rgb "#d9a98c" title "Mars", \
      "woolley.csv" every ::1 using (burn(2)):(burn(3)):(burn(4)) with lines lw 3 lc rgb "#d62728" title "burn", \
      "woolley.csv" every 10::1 using (coast(2)):(coast(3)):(coast(4)) with lines lw 3 lc rgb "#0b2a66" title "coast"
unset hidden3d; unset parametric; set view noequal; unset xrange; unset yrange; unset zrange; set xtics autofreq; set ytics autofreq

set size ratio -1
set key outside right top
set parametric; set trange [0:2*pi]
do for [view in "yz xz xy"] {
  a = (view eq "xy") ? 2 : (view eq "yz") ? 3 : 2
  b = (view eq "xy") ? 3 : 4
  axis = (view eq "yz") ? "x" : (view eq "xz") ? "y" : "z"
  num = (view eq "yz") ? "7.2" : (view eq "xz") ? "7.3" : "7.4"
  set output sprintf("../fig%s_woolley_%s.png", (view eq "yz") ? "7_2" : (view eq "xz") ? "7_3" : "7_4", view)
  set title sprintf("Woolley MAV ascent seen from the %s axis (thesis fig. %s)", axis, num)
  set xlabel sprintf("%s [km]", view[1:1]); set ylabel sprintf("%s [km]", view[2:2])
  plot RM*cos(t), RM*sin(t) with filledcurves lc rgb "#f3dccd" title "Mars", \
       RM*cos(t), RM*sin(t) with lines lc rgb "#d9a98c" notitle, \
       "woolley.csv" every ::1 using (burn(a)):(burn(b)) with lines lw 3 lc rgb "#d62728" title "burn", \
       "woolley.csv" every ::1 using (coast(a)):(coast(b)) with lines lw 3 lc rgb "#1f4e9c" title "coast"
}
unset parametric; set size noratio

set output "../staging.png"
set title "Staging (workshop ch. 3): speed of one stage against two, gravity-free"
set xlabel "t [s]"; set ylabel "speed [m/s]"
set key inside bottom right
stats "staging_one.csv" every ::1 using 13 nooutput; v_one = STATS_max
stats "staging_two.csv" every ::1 using 13 nooutput; v_two = STATS_max
plot "staging_one.csv" every ::1 using 1:13 with lines lw 2 title sprintf("one stage (%.1f m/s)", v_one), \
     "staging_two.csv" every ::1 using 1:13 with lines lw 2 title sprintf("two stages (%.1f m/s)", v_two)

set terminal pngcairo size 900,600 enhanced font ",11"
set output "../taylor_coefficients.png"
set title "Decay of the Taylor terms in four steps of the TSI Woolley run (tolerance 1e-12)"
set xlabel "order k"
set ylabel "max_i |c_{ik}| h^k / max(1, |x_i|)   (relative to each variable's size)"
set logscale y; set format y "10^{%L}"
set key inside top right
set xrange [0:16]
load "taylor_steps.gp"
plot for [i=0:3] "taylor_steps.csv" index i using 1:2 with linespoints lw 2 pt 7 ps 0.8 title T[i+1], \
     1e-12 with lines dt 2 lc rgb "black" title "tolerance"
GP
if [ "$bench" = 1 ]; then
gnuplot <<'GP'
set terminal pngcairo size 1200,900 enhanced font ",10"
set output "../work_precision.png"
set multiplot layout 2,2 title "Work against precision: end-state error against CPU time (bench/tsi_vs_rkf78 --quick, tolerances 1e-6 to 1e-15)" noenhanced
set logscale xy; set format y "10^{%L}"; set grid
set xlabel "CPU time a flight [us]"; set ylabel "relative end-state error [dimensionless]"
set key bottom left box opaque font ",9"
array M[6] = ["tsi", "tsi-int", "rkf78", "rkf78-loc", "rkf78-kn", "dopri87"]
array N[6] = ["TSI (compiled)", "TSI (interpreter)", "RKF78 through kinks", "RKF78 located", "RKF78 knot-aware", "DOPRI87"]
array V[4] = ["mars_woolley", "mars_woolley", "mars_benito", "mars_benito"]
array L[4] = ["thesis_1e-5kms_89deg", "60ms_75deg", "thesis_1e-5kms_89deg", "60ms_75deg"]
array T[4] = ["Woolley, thesis launch (0.01 m/s, 89 deg)", "Woolley, 60 m/s, 75 deg", "Benito, thesis launch", "Benito, 60 m/s, 75 deg"]
sel(c, v, l, m) = (strcol(1) eq v && strcol(2) eq l && strcol(3) eq m) ? column(c) : 1/0
do for [j=1:4] {
  set title T[j]
  plot for [i=1:6] "work_precision.dat" using (sel(7, V[j], L[j], M[i])):(sel(8, V[j], L[j], M[i])) \
       with linespoints lw 2 pt (i+4) ps 0.9 title N[i]
}
unset multiplot
GP
fi
echo "figures in $out:"
ls "$out"/*.png
