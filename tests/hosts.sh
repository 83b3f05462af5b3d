# Emulated hosts for a multi-host run on one machine (tests/multi_host.sh,
# bench/multi_host.sh). Source it inside a private network namespace (the
# router's: tests/lib.sh makes one); nothing reaches the real network.
#
#   hosts_up N DELAY_MS LOSS   N hosts, each a network namespace of its own
#                              (held by a sleeping process) with one link,
#                              a veth pair to this namespace: host k is
#                              10.0.k.2/24, the router 10.0.k.1, multicast
#                              routed over the link (224.0.0.0/4 dev eth0).
#                              The router forwards the multicast between the
#                              links (tests/lan_relay.py), each datagram held
#                              DELAY_MS ms and lost with probability LOSS
#                              per receiving host: one-way DELAY_MS between
#                              two hosts, none between processes of a host.
#   on_host K CMD...           runs CMD in host K's network namespace.
#   hosts_down                 stops the relay (its counts on stderr, kept
#                              in $hosts_dir/relay.err) and the hosts.
# The LCM URL of such a run: $multi_host_url (ttl=1: one hop, to the router).
multi_host_url="udpm://239.255.76.67:7667?ttl=1"
host_pids=() relay_pid=""
hosts_dir="$(mktemp -d)"
hosts_up() {
  local n="$1" delay="$2" loss="$3" k pid addrs=()
  for k in $(seq 1 "$n"); do
    unshare -n sleep infinity & pid=$!
    host_pids+=("$pid")
    # The namespace exists once sleep runs in it (unshare execs it).
    until [ "$(readlink "/proc/$pid/ns/net" 2>/dev/null)" != "$(readlink /proc/self/ns/net)" ]; do sleep 0.01; done
    ip link add "r$k" type veth peer name eth0 netns "$pid"
    ip addr add "10.0.$k.1/24" dev "r$k"
    ip link set "r$k" up
    nsenter -t "$pid" -n sh -c "ip link set lo up && ip addr add 10.0.$k.2/24 dev eth0 && ip link set eth0 up &&
      ip route add 224.0.0.0/4 dev eth0"
    addrs+=("10.0.$k.1")
  done
  python3 "$here/tests/lan_relay.py" --delay-ms "$delay" --loss "$loss" --ready "$hosts_dir/ready" "${addrs[@]}" \
    2> "$hosts_dir/relay.err" & relay_pid=$!
  until [ -e "$hosts_dir/ready" ]; do
    kill -0 "$relay_pid" 2>/dev/null || { cat "$hosts_dir/relay.err" >&2; return 1; }
    sleep 0.02
  done
}
on_host() { local k="$1"; shift; nsenter -t "${host_pids[$((k - 1))]}" -n -- "$@"; }
hosts_down() {
  local p
  if [ -n "$relay_pid" ]; then kill -TERM "$relay_pid" 2>/dev/null || true; wait "$relay_pid" 2>/dev/null || true; fi
  relay_pid=""
  for p in "${host_pids[@]+"${host_pids[@]}"}"; do kill "$p" 2>/dev/null || true; wait "$p" 2>/dev/null || true; done
  host_pids=()
  for p in $(ip -o link show | awk -F': ' '$2 ~ /^r[0-9]+@/ { sub(/@.*/, "", $2); print $2 }'); do ip link del "$p" 2>/dev/null || true; done
}
