#!/usr/bin/env bash
# marsim-sweep stopped by SIGINT exits 130 with a prefix of the cases;
# --resume completes it to the file of an uninterrupted run (timing columns
# aside). A bad sweep file exits 2 naming its line.
source "$(dirname "$0")/lib.sh"
sweep="$build/bin/marsim-sweep"
cat > "$tmp/fpa.sweep" <<INI
[sweep]
scenario = $woolley
methods = rkf78
[axes]
launch.heading_deg = 0:358:2
INI
"$sweep" "$tmp/fpa.sweep" -o "$tmp/full.csv" --workers 2 --no-progress 2> "$tmp/full.err" ||
  { cat "$tmp/full.err"; fail "uninterrupted sweep"; }
"$sweep" "$tmp/fpa.sweep" -o "$tmp/cut.csv" --workers 1 --no-progress 2> "$tmp/cut.err" &
pid=$!
for _ in $(seq 200); do  # until the first row is written
  [ "$(wc -l < "$tmp/cut.csv" 2>/dev/null || echo 0)" -ge 2 ] && break
  sleep 0.05
done
kill -INT $pid
rc=0; wait $pid || rc=$?
[ $rc -eq 130 ] || { cat "$tmp/cut.err"; fail "interrupted sweep exited $rc, not 130"; }
rows=$(($(wc -l < "$tmp/cut.csv") - 1))
[ $rows -ge 1 ] && [ $rows -lt 180 ] || fail "interrupted sweep holds $rows rows"
printf '99,trunc' >> "$tmp/cut.csv"  # a row cut off by a kill
"$sweep" "$tmp/fpa.sweep" -o "$tmp/cut.csv" --resume --workers 2 --no-progress 2> "$tmp/resume.err" ||
  { cat "$tmp/resume.err"; fail "resume"; }
grep -q "($rows already in" "$tmp/resume.err" || { cat "$tmp/resume.err"; fail "resume did not keep the $rows rows"; }
python3 "$here/tests/strip_timing.py" "$tmp/full.csv" > "$tmp/full.cmp"
python3 "$here/tests/strip_timing.py" "$tmp/cut.csv" > "$tmp/cut.cmp"
diff "$tmp/full.cmp" "$tmp/cut.cmp" || fail "interrupted and resumed sweep differs from the uninterrupted one"
printf '[sweep]\nscenario = %s\n[axes]\nlaunch.flight_path_dgr = 1, 2\n' "$woolley" > "$tmp/bad.sweep"
rc=0; "$sweep" "$tmp/bad.sweep" -o "$tmp/bad.csv" 2> "$tmp/bad.err" || rc=$?
[ $rc -eq 2 ] || fail "bad sweep file exited $rc, not 2"
grep -q "bad.sweep:4" "$tmp/bad.err" || { cat "$tmp/bad.err"; fail "the error does not name bad.sweep:4"; }
pass
