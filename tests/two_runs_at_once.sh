#!/usr/bin/env bash
# Two runs started at once on the same LCM URL both complete, each with the
# results it would have alone: the run id keeps them apart (one bus:
# --lcm-url, this namespace's). Both are paced
# (--rate 300: about 5 s each) so that they surely overlap, even when one
# starts late on a loaded machine. Both have the same key, so that each
# run's messages reach the other's decoders (and are counted foreign).
source "$(dirname "$0")/lib.sh"
key="$tmp/run.key"
(umask 077 && head -c 32 /dev/urandom > "$key")
"$runsh" "$woolley" --lcm-url "$LCM_DEFAULT_URL" --out "$tmp/a" --run-id 101 --rate 300 --key "$key" > /dev/null 2> "$tmp/a.err" &
pa=$!
"$runsh" "$woolley" --lcm-url "$LCM_DEFAULT_URL" --out "$tmp/b" --run-id 202 --integrator rkf78 --rate 300 --key "$key" > /dev/null 2> "$tmp/b.err" &
pb=$!
wait $pa || { cat "$tmp/a.err"; fail "run a failed"; }
wait $pb || { cat "$tmp/b.err"; fail "run b failed"; }
"$solo" "$woolley" --frames 2 --no-wall-time --summary-json "$tmp/solo_a.json" > /dev/null
"$solo" "$woolley" --integrator rkf78 --frames 2 --no-wall-time --summary-json "$tmp/solo_b.json" > /dev/null
cmp "$tmp/solo_a.json" "$tmp/a/summary.json" || fail "run a differs from marsim-solo"
cmp "$tmp/solo_b.json" "$tmp/b/summary.json" || fail "run b differs from marsim-solo"
grep -E "foreign [1-9]" "$tmp/a.err" "$tmp/b.err" > /dev/null || fail "the runs never saw each other's messages"
pass
