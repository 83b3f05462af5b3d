#!/usr/bin/env bash
# A run split over three emulated hosts (tests/hosts.sh: a network namespace
# each, joined through a router that holds every datagram 5 ms and loses 2 %
# of them), each host's scripts/run.sh --only starting its processes on one
# --lcm-url with ttl=1 and one --key: host 1 the integrator and the
# atmosphere, host 2 guidance, host 3 the logger. The logger's host holds
# summary.json, trajectory.csv and run.lcmlog, the same bytes as one run.sh
# on one host with the same key; the other hosts write no result. The
# router lost datagrams, and every frame took at least the two one-way
# delays of its tick and its answers. The integrator's host starts 5 s
# after the others, longer than --timeout 3: the others wait for it
# (--join-timeout 30), as run.sh typed by hand on real hosts must.
source "$(dirname "$0")/lib.sh"
source "$here/tests/hosts.sh"
trap 'hosts_down; rm -rf "$tmp" "$hosts_dir"' EXIT
scenario="$here/scenarios/mars_woolley.ini"
delay_ms=5
key="$tmp/run.key"
(umask 077 && head -c 32 /dev/urandom > "$key")
"$runsh" "$scenario" --key "$key" --out "$tmp/one" > /dev/null 2> "$tmp/one.err" || { cat "$tmp/one.err"; fail "the one-host run failed"; }

hosts_up 3 "$delay_ms" 0.02
half() {  # half K PROCESSES: host K's run.sh, in the background
  on_host "$1" "$runsh" "$scenario" --lcm-url "$multi_host_url" --key "$key" --only "$2" --timeout 3 --join-timeout 30 \
    --out "$tmp/h$1" > "$tmp/h$1.out" 2> "$tmp/h$1.err" &
}
half 3 logger; p3=$!
half 2 guidance; p2=$!
sleep 5
half 1 integrator,atmosphere; p1=$!
for k in 1 2 3; do
  p="p$k"
  wait "${!p}" || { cat "$tmp/h$k.err"; fail "host $k's run.sh failed"; }
done
hosts_down
for f in summary.json trajectory.csv run.lcmlog; do
  cmp "$tmp/one/$f" "$tmp/h3/$f" || fail "$f of the three-host run differs from the one-host run's"
done
for k in 1 2; do
  for f in summary.json trajectory.csv run.lcmlog FAILED; do
    [ ! -e "$tmp/h$k/$f" ] || fail "host $k (no logger) wrote $f"
  done
done
# The router's counts: it forwarded the run and lost some of it.
read -r forwarded dropped < <(sed -n 's/^relay: forwarded \([0-9]*\), dropped \([0-9]*\)$/\1 \2/p' "$hosts_dir/relay.err")
[ "${forwarded:-0}" -gt 1000 ] && [ "${dropped:-0}" -gt 0 ] || fail "the router forwarded ${forwarded:-?}, lost ${dropped:-?}"
# The delay was there: a frame waits for its tick and then its answers.
read -r frames wall_s < <(sed -n 's/.*frames \([0-9]*\), \([0-9.]*\) s wall.*/\1 \2/p' "$tmp/h1.err")
awk -v f="${frames:-0}" -v s="${wall_s:-0}" -v d="$delay_ms" 'BEGIN { exit !(f > 100 && s >= f * 2 * d / 1000) }' ||
  fail "$frames frames in $wall_s s: faster than two ${delay_ms} ms hops a frame"
echo "three hosts: $frames frames in $wall_s s; the router forwarded $forwarded datagrams and lost $dropped"
pass
