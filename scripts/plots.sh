#!/usr/bin/env bash
# Makes the project's figures (PNG, gnuplot) in OUTDIR: the workshop's
# figures 2.1-2.6, the thesis's figures 7.1-7.4, the staging comparison and
# the decay of the Taylor coefficients along a TSI run.
#   scripts/plots.sh OUTDIR
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$here/scripts/tool_info.sh"; answer_help_version "$0" "$@"
build="${BUILD_DIR:-$here/build}"
out="${1:?usage: scripts/plots.sh OUTDIR}"
"$here/scripts/setup.sh" "$build" > /dev/null
if ! command -v gnuplot > /dev/null; then
  sudo_cmd=""; [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq gnuplot-nox > /dev/null
fi
mkdir -p "$out/data"
out="$(cd "$out" && pwd)"
d="$out/data"
solo="$build/bin/marsim-solo"
sc="$here/scenarios"

for m in euler rk4; do
  "$solo" "$sc/decay.ini" --integrator "$m" --trajectory-csv "$d/decay_$m.csv" > /dev/null
  "$solo" "$sc/shm.ini" --integrator "$m" --set integrator.fixed_step_s=0.25 --trajectory-csv "$d/shm_$m.csv" > /dev/null
done
"$solo" "$sc/lunar_ascent.ini" --sample-s 0.1 --trajectory-csv "$d/lunar.csv" > /dev/null
"$solo" "$sc/mars_woolley.ini" --sample-s 0.5 --trajectory-csv "$d/woolley.csv" > /dev/null
"$solo" "$sc/staging_one.ini" --trajectory-csv "$d/staging_one.csv" > /dev/null
"$solo" "$sc/staging_two.ini" --trajectory-csv "$d/staging_two.csv" > /dev/null
"$here/scripts/run.sh" "$sc/mars_woolley.ini" --out "$d/woolley_run" > /dev/null 2>&1
"$build/bin/marsim-log" taylor "$d/woolley_run/run.lcmlog" > "$d/taylor.csv"

cd "$d"
gnuplot <<'GP'
set datafile separator ","
set terminal pngcairo size 900,600 noenhanced
set key top right
set grid

set output "../fig2_1_decay.png"
set title "Radioactive decay of Pu-238 (workshop fig. 2.1): RK4, step 20 yr, against N0 exp(-lambda t)"
set xlabel "t [yr]"; set ylabel "N / N0"
plot "decay_rk4.csv" every ::1 using 1:3 with lines lw 2 title "analytic", \
     "decay_rk4.csv" every ::1 using 1:2 with points pt 7 title "RK4"

set output "../fig2_2_shm.png"
set title "Simple harmonic motion (workshop fig. 2.2): RK4, step 0.25 s, against cos t"
set xlabel "t [s]"; set ylabel "x"
plot "shm_rk4.csv" every ::1 using 1:4 with lines lw 2 title "analytic", \
     "shm_rk4.csv" every ::1 using 1:2 with points pt 7 ps 0.6 title "RK4"

set output "../fig2_3_euler_vs_rk4.png"
set title "Euler against RK4 (workshop fig. 2.3): simple harmonic motion, step 0.25 s"
plot "shm_rk4.csv" every ::1 using 1:4 with lines lw 2 title "analytic", \
     "shm_euler.csv" every ::1 using 1:2 with lines title "Euler (energy grows)", \
     "shm_rk4.csv" every ::1 using 1:2 with lines dt 2 title "RK4"

R = 1731.1
set output "../fig2_4_lunar_rise.png"
set title "Lunar ascent, first 16 s: vertical rise and pitch-over (workshop fig. 2.4), 2 s markers"
set xlabel "downrange [m]"; set ylabel "altitude [m]"
plot "lunar.csv" every ::1 using ($1<=16 ? R*1e3*atan2($3,$2) : 1/0):($1<=16 ? $9*1e3 : 1/0) with lines lw 2 title "trajectory", \
     "lunar.csv" every ::1 using ((abs($1/2-floor($1/2+0.5))<1e-6 && $1<=16) ? R*1e3*atan2($3,$2) : 1/0):($9*1e3) with points pt 7 ps 1.5 title "every 2 s"

set output "../fig2_5_lunar_burn.png"
set title "Lunar ascent: altitude against downrange over the burn (workshop fig. 2.5)"
set xlabel "downrange [km]"; set ylabel "altitude [km]"
plot "lunar.csv" every ::1 using ((strcol(18) eq "burn") ? R*atan2($3,$2) : 1/0):9 with lines lw 2 title "burn"

set output "../fig2_6_lunar_orbit.png"
set title "Lunar ascent, burn and coast, altitude magnified 10x (workshop fig. 2.6)"
set size ratio -1
set xlabel "x [km]"; set ylabel "y [km]"
set parametric; set trange [0:2*pi]
plot R*cos(t), R*sin(t) with lines lc rgb "gray" title "Moon", \
     "lunar.csv" every ::1 using ((R+10*$9)*cos(atan2($3,$2))):((R+10*$9)*sin(atan2($3,$2))) with lines lw 2 title "vehicle"
unset parametric; set size noratio

set output "../fig7_1_woolley_3d.png"
set title "Woolley MAV ascent, inertial frame (thesis fig. 7.1)"
set xlabel "x [km]"; set ylabel "y [km]"; set zlabel "z [km]"
splot "woolley.csv" every ::1 using ($2/1e3):($3/1e3):($4/1e3) with lines lw 2 title "trajectory"
set output "../fig7_2_woolley_yz.png"
set title "Woolley MAV ascent seen from the x axis (thesis fig. 7.2)"
set xlabel "y [km]"; set ylabel "z [km]"
plot "woolley.csv" every ::1 using ($3/1e3):($4/1e3) with lines lw 2 title "trajectory"
set output "../fig7_3_woolley_xz.png"
set title "Woolley MAV ascent seen from the y axis (thesis fig. 7.3)"
set xlabel "x [km]"; set ylabel "z [km]"
plot "woolley.csv" every ::1 using ($2/1e3):($4/1e3) with lines lw 2 title "trajectory"
set output "../fig7_4_woolley_xy.png"
set title "Woolley MAV ascent seen from the z axis (thesis fig. 7.4)"
set xlabel "x [km]"; set ylabel "y [km]"
plot "woolley.csv" every ::1 using ($2/1e3):($3/1e3) with lines lw 2 title "trajectory"

set output "../staging.png"
set title "Staging (workshop ch. 3): speed of one stage against two, gravity-free"
set xlabel "t [s]"; set ylabel "speed [m/s]"
set key bottom right
plot "staging_one.csv" every ::1 using 1:13 with lines lw 2 title "one stage (6774.2 m/s)", \
     "staging_two.csv" every ::1 using 1:13 with lines lw 2 title "two stages (8533.0 m/s)"

set output "../taylor_coefficients.png"
set title "Taylor coefficients along the TSI Woolley run: largest |c_k| h^k, relative"
set xlabel "k"; set ylabel "|c_k| h^k"
set logscale y; set format y "%.0e"
set key off
plot "taylor.csv" every ::1 using 4:($1<1 || abs($1-100)<1.5 || abs($1-700)<1.5 ? $5 : 1/0) with linespoints, \
     "taylor.csv" every 97::1 using 4:5 with points pt 1 lc rgb "gray"
GP
echo "figures in $out:"
ls "$out"/*.png
