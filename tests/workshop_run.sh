#!/usr/bin/env bash
# run.sh runs the workshop problems (decay.ini, shm.ini: no flight) with
# marsim-solo, says so, and writes the results marsim-solo writes; bad
# arguments exit 2 (docs/exit-codes.md).
source "$(dirname "$0")/lib.sh"
for name in decay shm; do
  "$runsh" "$here/scenarios/$name.ini" --out "$tmp/$name" > /dev/null 2> "$tmp/$name.err" ||
    { cat "$tmp/$name.err"; fail "run.sh $name.ini failed"; }
  grep -q "workshop problem" "$tmp/$name.err" || { cat "$tmp/$name.err"; fail "run.sh does not say $name is a workshop problem"; }
  "$solo" "$here/scenarios/$name.ini" --no-wall-time --summary-json "$tmp/$name.json" --trajectory-csv "$tmp/$name.csv" > /dev/null
  cmp "$tmp/$name.json" "$tmp/$name/summary.json" || fail "$name: summary.json differs from marsim-solo's"
  cmp "$tmp/$name.csv" "$tmp/$name/trajectory.csv" || fail "$name: trajectory.csv differs from marsim-solo's"
  [ ! -e "$tmp/$name/FAILED" ] || fail "$name: FAILED left after a whole run"
done
for bad in "--bogus" "--out" "$tmp/no_such.ini"; do
  set +e; "$runsh" $bad > /dev/null 2> "$tmp/bad.err"; rc=$?; set -e
  [ "$rc" -eq 2 ] || { cat "$tmp/bad.err"; fail "run.sh $bad: exit $rc, not 2"; }
done
pass
