#!/usr/bin/env bash
# marsim-sweep stopped by SIGINT exits 130 with a prefix of the cases;
# --resume completes it to the file of an uninterrupted run (timing columns
# aside). --resume refuses (exit 2, naming the file's line and what differs)
# a file of another sweep, of a changed scenario or atmosphere table, of
# other options, one recording no inputs, and rows the sweep would not have
# written: an extra column, an altered or digit-flipped axis value, a
# changed point or case index. A bad sweep file exits 2 naming its line,
# also for a huge axis (at once) and an impossible path; --version exits 0.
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
  [ "$(grep -v '^#' "$tmp/cut.csv" 2>/dev/null | wc -l)" -ge 2 ] && break
  sleep 0.05
done
kill -INT $pid
rc=0; wait $pid || rc=$?
[ $rc -eq 130 ] || { cat "$tmp/cut.err"; fail "interrupted sweep exited $rc, not 130"; }
rows=$(($(grep -v '^#' "$tmp/cut.csv" | wc -l) - 1))
[ $rows -ge 1 ] && [ $rows -lt 180 ] || fail "interrupted sweep holds $rows rows"
printf '99,trunc' >> "$tmp/cut.csv"  # a row cut off by a kill
"$sweep" "$tmp/fpa.sweep" -o "$tmp/cut.csv" --resume --workers 2 --no-progress 2> "$tmp/resume.err" ||
  { cat "$tmp/resume.err"; fail "resume"; }
grep -q "($rows already in" "$tmp/resume.err" || { cat "$tmp/resume.err"; fail "resume did not keep the $rows rows"; }
python3 "$here/tests/strip_timing.py" "$tmp/full.csv" > "$tmp/full.cmp"
python3 "$here/tests/strip_timing.py" "$tmp/cut.csv" > "$tmp/cut.cmp"
diff "$tmp/full.cmp" "$tmp/cut.cmp" || fail "interrupted and resumed sweep differs from the uninterrupted one"

# refused NAME SWEEP FILE PATTERN...: --resume of FILE exits 2, each PATTERN in its message.
refused() {
  local name=$1 sw=$2 f=$3 rc=0
  shift 3
  "$sweep" "$sw" -o "$f" --resume --workers 2 --no-progress "${extra[@]}" 2> "$tmp/$name.err" || rc=$?
  [ $rc -eq 2 ] || { cat "$tmp/$name.err"; fail "$name: --resume exited $rc, not 2"; }
  for p in "$@"; do grep -qF -- "$p" "$tmp/$name.err" || { cat "$tmp/$name.err"; fail "$name: the message lacks '$p'"; }; done
}
extra=()
line_of() { grep -n "^$1," "$tmp/full.csv" | cut -d: -f1; }  # the line of case $1
edited() {  # edited NAME CASE AWK-ACTION: full.csv with the row of case CASE changed
  awk -F, -v OFS=, -v c="$2" "/^#/ {print; next} \$1 == c {$3} {print}" "$tmp/full.csv" > "$tmp/$1.csv"
}
# Another sweep's rows (the same columns, steps of 4 deg): its first 40.
sed 's/0:358:2/0:358:4/' "$tmp/fpa.sweep" > "$tmp/fpa4.sweep"
head -n "$(line_of 39)" "$tmp/full.csv" > "$tmp/foreign.csv"
refused foreign "$tmp/fpa4.sweep" "$tmp/foreign.csv" "foreign.csv:1:" "the sweep $tmp/fpa4.sweep"
extra=(--thin 3)
cp "$tmp/full.csv" "$tmp/thinned.csv"
refused thinned "$tmp/fpa.sweep" "$tmp/thinned.csv" "thinned.csv:1:" "the options"
extra=()
grep -v '^#' "$tmp/full.csv" > "$tmp/norecord.csv"
refused norecord "$tmp/fpa.sweep" "$tmp/norecord.csv" "norecord.csv:1:" "records no inputs"
edited extra 31 '$0 = $0 ",x"'
refused extra "$tmp/fpa.sweep" "$tmp/extra.csv" "extra.csv:$(line_of 31):" "fields"
edited altered 36 '$3 = "73"'
refused altered "$tmp/fpa.sweep" "$tmp/altered.csv" "altered.csv:$(line_of 36):" "launch.heading_deg is '73', the sweep's is '72'"
edited flipped 26 '$3 = "25"'
refused flipped "$tmp/fpa.sweep" "$tmp/flipped.csv" "flipped.csv:$(line_of 26):" "launch.heading_deg is '25', the sweep's is '52'"
edited point 10 '$2 = "11"'
refused point "$tmp/fpa.sweep" "$tmp/point.csv" "point.csv:$(line_of 10):" "point is '11'"
edited index 12 '$1 = "13"'
refused index "$tmp/fpa.sweep" "$tmp/index.csv" "index.csv:$(line_of 12):" "case is '13', the sweep's is '12'"
# A changed input file: the scenario (thrust 3560 -> 3000), the atmosphere table.
cp "$here/data/mars-gram/MarsGRAMNominal.txt" "$tmp/table.txt"
sed "s|^table = .*|table = $tmp/table.txt|" "$woolley" > "$tmp/w.ini"
printf '[sweep]\nscenario = %s\nmethods = rkf78\n[axes]\nlaunch.heading_deg = 0:20:4\n' "$tmp/w.ini" > "$tmp/small.sweep"
"$sweep" "$tmp/small.sweep" -o "$tmp/small.csv" --no-progress 2> "$tmp/small.err" || { cat "$tmp/small.err"; fail "small sweep"; }
cp "$tmp/small.csv" "$tmp/thrust.csv"
sed -i 's/^thrust_N = 3560/thrust_N = 3000/' "$tmp/w.ini"
refused thrust "$tmp/small.sweep" "$tmp/thrust.csv" "thrust.csv:1:" "the scenario $tmp/w.ini"
sed -i 's/^thrust_N = 3000/thrust_N = 3560/' "$tmp/w.ini"
"$sweep" "$tmp/small.sweep" -o "$tmp/small.csv" --resume --no-progress 2> "$tmp/small.err" ||
  { cat "$tmp/small.err"; fail "the restored scenario's file is refused"; }
echo >> "$tmp/table.txt"
refused table "$tmp/small.sweep" "$tmp/small.csv" "small.csv:1:" "the atmosphere_table $tmp/table.txt"
printf '[sweep]\nscenario = %s\n[axes]\nlaunch.flight_path_dgr = 1, 2\n' "$woolley" > "$tmp/bad.sweep"
rc=0; "$sweep" "$tmp/bad.sweep" -o "$tmp/bad.csv" 2> "$tmp/bad.err" || rc=$?
[ $rc -eq 2 ] || fail "bad sweep file exited $rc, not 2"
grep -q "bad.sweep:4" "$tmp/bad.err" || { cat "$tmp/bad.err"; fail "the error does not name bad.sweep:4"; }
printf '[sweep]\nscenario = %s\n[axes]\nlaunch.altitude_km = 1:1e300:1000000/decade\n' "$woolley" > "$tmp/huge.sweep"
rc=0; timeout 20 "$sweep" "$tmp/huge.sweep" --check 2> "$tmp/huge.err" || rc=$?
[ $rc -eq 2 ] && grep -q "huge.sweep:4: the axis has" "$tmp/huge.err" || { cat "$tmp/huge.err"; fail "huge axis: exit $rc"; }
printf '[sweep]\nscenario = %s\n' "$(printf '9%.0s' $(seq 300))" > "$tmp/nines.sweep"
rc=0; "$sweep" "$tmp/nines.sweep" --check 2> "$tmp/nines.err" || rc=$?
[ $rc -eq 2 ] && grep -q "nines.sweep:2: \[sweep\] scenario" "$tmp/nines.err" || { cat "$tmp/nines.err"; fail "a 300-byte file name: exit $rc"; }
printf '[sweep]\nscenario = %s\n[set]\nvehicle.isp_s = -1\n' "$woolley" > "$tmp/set.sweep"
rc=0; "$sweep" "$tmp/set.sweep" --check 2> "$tmp/set.err" || rc=$?
[ $rc -eq 2 ] && grep -q "set.sweep:4: \[set\]" "$tmp/set.err" && ! grep -q -- "--set" "$tmp/set.err" ||
  { cat "$tmp/set.err"; fail "a bad [set] value: exit $rc, not naming set.sweep:4"; }
# --lanes N > 1 where the build has no lane kernels for the cases' ISA (the
# baseline's: sim/ensemble builds them for x86-64-v3 only) exits 2 naming
# --lanes and the ISA.
if "$sweep" --version | grep -q "built: baseline"; then
  rc=0; "$sweep" "$tmp/fpa.sweep" --check --isa baseline --lanes 4 2> "$tmp/lanes.err" || rc=$?
  [ $rc -eq 2 ] && grep -q -- "--lanes 4: no lane kernels for the cases' instruction set baseline" "$tmp/lanes.err" ||
    { cat "$tmp/lanes.err"; fail "--lanes 4 at the baseline: exit $rc"; }
fi
version="$(sed -n 's/^project(marsim VERSION \([0-9.]*\).*/\1/p' "$here/CMakeLists.txt")"
# (its second line the instruction set, tests/help_version.sh)
[ "$("$sweep" --version | head -n 1)" = "marsim-sweep (marsim $version)" ] || fail "marsim-sweep --version"
"$sweep" --help > /dev/null || fail "marsim-sweep --help exits $?"
pass
