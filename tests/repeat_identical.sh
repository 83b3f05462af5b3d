#!/usr/bin/env bash
# Two runs of the same scenario give the same log (events in the same order,
# the same bytes), trajectory.csv and summary.json.
source "$(dirname "$0")/lib.sh"
for i in 1 2; do
  "$runsh" "$woolley" --out "$tmp/run$i" > /dev/null 2> "$tmp/err$i" || { cat "$tmp/err$i"; fail "run $i failed"; }
done
for f in run.lcmlog trajectory.csv summary.json; do
  cmp "$tmp/run1/$f" "$tmp/run2/$f" || fail "$f differs between two runs"
done
pass
