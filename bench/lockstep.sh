#!/usr/bin/env bash
# The lockstep loop's speed with all processes running, in a private network
# namespace, next to the LCM round trip measured there:
#   frames per second on a coast in vacuum (2000 frames of 10 ms),
#   wall time of the full Woolley ascent end to end (703 frames of 2 s).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$here/build}"
if [ "${MARSIM_BENCH_NETNS:-}" != 1 ]; then
  "$here/scripts/setup.sh" "$build" > /dev/null
  if [ "$(id -u)" -eq 0 ]; then exec env MARSIM_BENCH_NETNS=1 BUILD_DIR="$build" unshare -n -- bash "$0" "$@"; fi
  exec env MARSIM_BENCH_NETNS=1 BUILD_DIR="$build" unshare -rn -- bash "$0" "$@"
fi
ip link set lo up; ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo
export LCM_DEFAULT_URL="udpm://239.255.76.67:7667?ttl=0" MARSIM_SKIP_SETUP=1 BUILD_DIR="$build"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT

"$build/bin/marsim-lcm-rtt" pong & pong=$!
sleep 0.2
"$build/bin/marsim-lcm-rtt" ping 2000
wait $pong

for i in 1 2 3; do
  "$here/scripts/run.sh" "$here/scenarios/coast_only.ini" --period 0.01 --out "$tmp/coast" > /dev/null 2> "$tmp/coast.err"
  grep -o "frames [0-9]*, [0-9.]* s wall" "$tmp/coast.err"
done | awk '{f=$2; gsub(",","",f); s=$3; fps=f/s; if (fps>best) {best=fps; bf=f; bs=s}} END {printf "lockstep_frames_per_second: %.0f (coast in vacuum, %d frames in %.3f s, best of 3)\n", best, bf, bs}'

start=$(date +%s.%N)
"$here/scripts/run.sh" "$here/scenarios/mars_woolley.ini" --out "$tmp/woolley" > /dev/null 2> "$tmp/w.err"
end=$(date +%s.%N)
frames=$(grep -o "frames [0-9]*" "$tmp/w.err" | cut -d' ' -f2)
echo "woolley_end_to_end_s: $(echo "$end - $start" | bc) ($frames frames of 2 s, all processes, start-up included)"
