#!/usr/bin/env bash
# lcm-logplayer replays a run's log; a guidance computer in replay mode,
# fed by it, publishes commands identical to the logged ones.
source "$(dirname "$0")/lib.sh"
"$runsh" "$woolley" --out "$tmp/run" > /dev/null 2> "$tmp/run.err" || { cat "$tmp/run.err"; fail "run failed"; }
"$build/bin/marsim-log" compare-replay "$tmp/run/run.lcmlog" --timeout 20 > "$tmp/compare.txt" &
cmp_pid=$!
"$build/bin/marsim-guidance" "$woolley" --replay --timeout 20 &
g_pid=$!
sleep 0.5
# Simulation-time timestamps: 1404 s of flight at 200x is about 7 s.
lcm-logplayer -s 200 "$tmp/run/run.lcmlog" > /dev/null
wait $g_pid || fail "replaying guidance failed"
wait $cmp_pid || { cat "$tmp/compare.txt"; fail "replayed commands differ"; }
cat "$tmp/compare.txt"
pass
