#!/usr/bin/env bash
# The lockstep's frames per second across emulated hosts (tests/hosts.sh)
# against the one-way delay and the loss between them: host 1 runs the
# integrator and the atmosphere, host 2 guidance, host 3 the logger, each
# through scripts/run.sh --only. The flight: a coast in vacuum of 500 frames
# of 10 ms (scenarios/coast_only.ini, 5 s), as bench/lockstep.sh, so the
# figure is the loop's, not the physics'. Each case runs REPEAT times
# (default 3; median); the first row is all processes on one host
# (run.sh's private namespace, no router) for reference; the last column,
# for the loss-free cases, is LCM's own round trip between two such hosts
# (bench/lcm_rtt.cc), the floor of a frame (a tick out, answers back).
#   bench/multi_host.sh [REPEAT]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$here/build}"
if [ "${MARSIM_BENCH_NETNS:-}" != 1 ]; then
  "$here/scripts/setup.sh" "$build" > /dev/null
  ns=(unshare -n); [ "$(id -u)" -eq 0 ] || ns=(unshare -rn)
  exec env MARSIM_BENCH_NETNS=1 BUILD_DIR="$build" "${ns[@]}" -- bash "$0" "$@"
fi
ip link set lo up
export MARSIM_SKIP_SETUP=1 BUILD_DIR="$build"
repeat="${1:-3}"
tmp="$(mktemp -d)"
source "$here/tests/hosts.sh"
trap 'hosts_down; rm -rf "$tmp" "$hosts_dir"' EXIT
scenario="$here/scenarios/coast_only.ini"
opts=(--period 0.01 --set coast.until=time_s=5 --timeout 10)

fps_of() {  # fps_of ERRFILE: frames / wall seconds of the integrator's done line
  sed -n 's/.*frames \([0-9]*\), \([0-9.]*\) s wall.*/\1 \2/p' "$1" | awk '{ printf "%.1f\n", $1 / $2 }'
}
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
three_hosts() {  # three_hosts DELAY_MS LOSS: one split run; prints its frames per second
  local p1 p2 p3
  hosts_up 3 "$1" "$2"
  on_host 3 "$here/scripts/run.sh" "$scenario" "${opts[@]}" --lcm-url "$multi_host_url" --only logger --out "$tmp/h3" \
    > /dev/null 2> "$tmp/h3.err" & p3=$!
  on_host 2 "$here/scripts/run.sh" "$scenario" "${opts[@]}" --lcm-url "$multi_host_url" --only guidance --out "$tmp/h2" \
    > /dev/null 2> "$tmp/h2.err" & p2=$!
  on_host 1 "$here/scripts/run.sh" "$scenario" "${opts[@]}" --lcm-url "$multi_host_url" --only integrator,atmosphere \
    --out "$tmp/h1" > /dev/null 2> "$tmp/h1.err" & p1=$!
  wait "$p1" && wait "$p2" && wait "$p3" || { cat "$tmp"/h?.err >&2; hosts_down; return 1; }
  hosts_down
  cmp -s "$tmp/one/summary.json" "$tmp/h3/summary.json" || { echo "summary.json differs from the one-host run's" >&2; return 1; }
  fps_of "$tmp/h1.err"
}

rtt_ms() {  # rtt_ms DELAY_MS: the median LCM round trip between two hosts [ms] (marsim-lcm-rtt, 200 pings)
  local pong us
  hosts_up 2 "$1" 0
  on_host 2 env LCM_DEFAULT_URL="$multi_host_url" "$build/bin/marsim-lcm-rtt" pong & pong=$!
  sleep 0.2
  us=$(on_host 1 env LCM_DEFAULT_URL="$multi_host_url" "$build/bin/marsim-lcm-rtt" ping 200 | sed -n 's/^lcm_round_trip_us: \([0-9.]*\).*/\1/p')
  wait "$pong" || true
  hosts_down
  awk -v us="$us" 'BEGIN { printf "%.2f\n", us / 1000 }'
}

"$here/scripts/run.sh" "$scenario" "${opts[@]}" --out "$tmp/one" > /dev/null 2> "$tmp/one.err"
frames=$(sed -n 's/.*frames \([0-9]*\), .*/\1/p' "$tmp/one.err")
echo "multi_host: $frames frames of 10 ms (coast_only, 5 s), median of $repeat runs each; loss per receiving host"
printf '%-28s %10s %12s %18s\n' case frames/s "ms/frame" "LCM round trip ms"
row() { printf '%-28s %10.1f %12.2f %18s\n' "$1" "$2" "$(awk -v f="$2" 'BEGIN { print 1000 / f }')" "$3"; }
one=$(for i in $(seq "$repeat"); do
  "$here/scripts/run.sh" "$scenario" "${opts[@]}" --out "$tmp/one" > /dev/null 2> "$tmp/one.err"; fps_of "$tmp/one.err"
done | median)
row "one host (no router)" "$one" "-"
for d_loss in "0 0" "1 0" "2 0" "5 0" "10 0" "0 0.02" "0 0.05" "5 0.02" "5 0.05"; do
  read -r d loss <<< "$d_loss"
  fps=$(for i in $(seq "$repeat"); do three_hosts "$d" "$loss"; done | median)
  rtt="-"; [ "$loss" != 0 ] || rtt=$(rtt_ms "$d")
  row "3 hosts, ${d} ms, loss $(awk -v l="$loss" 'BEGIN { print l * 100 }') %" "$fps" "$rtt"
done
