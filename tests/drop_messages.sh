#!/usr/bin/env bash
# Every process drops 5% of what it receives, at random: the run still
# completes, with results identical to a clean run.
source "$(dirname "$0")/lib.sh"
"$runsh" "$woolley" --out "$tmp/clean" > /dev/null 2> "$tmp/clean.err" || { cat "$tmp/clean.err"; fail "clean run"; }
"$runsh" "$woolley" --out "$tmp/lossy" --drop-rate 0.05 > /dev/null 2> "$tmp/lossy.err" || { cat "$tmp/lossy.err"; fail "lossy run"; }
grep -E "dropped [1-9]" "$tmp/lossy.err" > /dev/null || { cat "$tmp/lossy.err"; fail "nothing was dropped"; }
for f in summary.json trajectory.csv run.lcmlog; do
  cmp "$tmp/clean/$f" "$tmp/lossy/$f" || fail "$f differs from the clean run"
done
pass
