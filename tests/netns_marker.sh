#!/usr/bin/env bash
# run.sh makes its own namespaces whatever the environment says: the old
# marker MARSIM_IN_NETNS=1, or a forged MARSIM_OUTER_NS, in a user's
# environment neither skips the namespace nor changes the current
# namespace's links and routes.
source "$(dirname "$0")/lib.sh"
ip route del 224.0.0.0/4 dev lo  # a route run.sh would add if it took this namespace for its own
ip link set lo multicast off
before="$(ip route show table all; ip -d link show)"
MARSIM_IN_NETNS=1 MARSIM_OUTER_NS="net:[1] pid:[1]" "$runsh" "$woolley" --out "$tmp/run" > /dev/null 2> "$tmp/run.err" ||
  { cat "$tmp/run.err"; fail "the run failed"; }
after="$(ip route show table all; ip -d link show)"
[ "$before" = "$after" ] || { diff <(echo "$before") <(echo "$after") || true; fail "run.sh changed this namespace's links or routes"; }
"$build/bin/marsim-log" check "$tmp/run/run.lcmlog" > /dev/null || fail "the run's log is not whole"
pass
