#!/usr/bin/env bash
# Output folders hold one whole run or a clearly failed one:
#  - a full disk (a 1 MB tmpfs nearly filled): marsim-solo and run.sh exit 5
#    naming the file, leave no summary.json, and what is left of the log
#    does not check;
#  - a second run into a folder, killed mid-flight, leaves none of the
#    first run's results, and FAILED; a user's own file there stays;
#  - a second run into a folder in use is refused at once (exit 2), and the
#    first completes whole.
if [ "${MARSIM_TEST_MNTNS:-}" != 1 ]; then  # a mount namespace of our own for the tmpfs
  mnt=(unshare -m); [ "$(id -u)" -eq 0 ] || mnt=(unshare -r -m)
  exec env MARSIM_TEST_MNTNS=1 "${mnt[@]}" -- bash "$0" "$@"
fi
source "$(dirname "$0")/lib.sh"
mkdir -p "$tmp/full"
mount -t tmpfs -o size=1m tmpfs "$tmp/full"
trap 'umount "$tmp/full" 2>/dev/null || true; rm -rf "$tmp"' EXIT
fill_leaving() {  # fill_leaving KB: leaves about KB kB free on the tmpfs
  rm -f "$tmp/full/filler"
  local free_kb
  free_kb=$(df -k --output=avail "$tmp/full" | tail -1)
  head -c $(( (free_kb - $1) * 1024 )) /dev/zero > "$tmp/full/filler"
}

# Full disk, marsim-solo.
fill_leaving 8
set +e
"$solo" "$woolley" --trajectory-csv "$tmp/full/solo.csv" --summary-json "$tmp/full/solo.json" > /dev/null 2> "$tmp/solo.err"
rc=$?
set -e
[ "$rc" -eq 5 ] || { cat "$tmp/solo.err"; fail "marsim-solo on a full disk: exit $rc, not 5"; }
grep -q "solo.csv" "$tmp/solo.err" || { cat "$tmp/solo.err"; fail "marsim-solo's error does not name the file"; }
[ ! -e "$tmp/full/solo.csv" ] && [ ! -e "$tmp/full/solo.json" ] || fail "marsim-solo left a result on a full disk"
echo "solo, full disk: $(cat "$tmp/solo.err")"

# Full disk, the distributed run.
fill_leaving 100
set +e
"$runsh" "$woolley" --out "$tmp/full/run" > /dev/null 2> "$tmp/run.err"
rc=$?
set -e
[ "$rc" -eq 5 ] || { cat "$tmp/run.err"; fail "run.sh on a full disk: exit $rc, not 5"; }
grep -qE "(run.lcmlog|trajectory.csv).part.*No space left" "$tmp/run.err" || { cat "$tmp/run.err"; fail "run.sh's error does not name the file"; }
[ -s "$tmp/full/run/FAILED" ] && [ ! -e "$tmp/full/run/summary.json" ] && [ ! -e "$tmp/full/run/run.lcmlog" ] ||
  fail "a run on a full disk left a result, or no FAILED"
if "$build/bin/marsim-log" check "$tmp/full/run/run.lcmlog.part" > "$tmp/check.txt" 2>&1; then
  cat "$tmp/check.txt"; fail "what is left of the log checks whole"
fi
echo "run.sh, full disk: $(grep -m1 'No space' "$tmp/run.err"); check: $(grep -m1 problem: "$tmp/check.txt")"
umount "$tmp/full"

# A second run, killed mid-flight, leaves none of the first run's results.
out="$tmp/stale"
"$runsh" "$woolley" --out "$out" > /dev/null 2> "$tmp/first.err" || { cat "$tmp/first.err"; fail "first run"; }
[ -s "$out/summary.json" ] && [ ! -e "$out/FAILED" ] || fail "a whole run left no summary.json, or a FAILED"
echo "my notes" > "$out/notes.txt"
id=$((RANDOM + 70000))
"$runsh" "$woolley" --out "$out" --run-id "$id" --rate 100 > /dev/null 2> "$tmp/second.err" &
second=$!
for _ in $(seq 100); do
  [ -s "$out/trajectory.csv.part" ] && [ "$(wc -l < "$out/trajectory.csv.part")" -gt 20 ] && break
  sleep 0.1
done
kill -TERM "$second"  # (INT: ignored by a background job of a script)
set +e; wait "$second"; rc=$?; set -e
[ "$rc" -eq 130 ] || { cat "$tmp/second.err"; fail "an interrupted run: exit $rc, not 130"; }
for f in summary.json run.lcmlog trajectory.csv; do
  [ ! -e "$out/$f" ] || fail "the first run's $f is still there beside the killed run's log"
done
grep -q interrupted "$out/FAILED" || { cat "$out/FAILED"; fail "FAILED does not say the run was interrupted"; }
[ "$(cat "$out/notes.txt")" = "my notes" ] || fail "a user's file in the folder was touched"
echo "stale folder: FAILED says: $(cat "$out/FAILED")"

# Two runs into one folder: the second is refused at once.
out="$tmp/shared"
"$runsh" "$woolley" --out "$out" --rate 200 > /dev/null 2> "$tmp/a.err" &
a=$!
for _ in $(seq 100); do [ -s "$out/trajectory.csv.part" ] && break; sleep 0.1; done
set +e
timeout 20 "$runsh" "$woolley" --out "$out" --integrator rkf78 > /dev/null 2> "$tmp/b.err"
rc=$?
set -e
[ "$rc" -eq 2 ] || { cat "$tmp/b.err"; fail "a second run into a folder in use: exit $rc, not 2"; }
grep -q "in use by another run" "$tmp/b.err" || { cat "$tmp/b.err"; fail "the refusal does not say why"; }
wait "$a" || { cat "$tmp/a.err"; fail "the first run failed beside the refused one"; }
"$build/bin/marsim-log" check "$out/run.lcmlog" > "$tmp/check.txt" || { cat "$tmp/check.txt"; fail "the first run's log is not whole"; }
"$solo" "$woolley" --frames 2 --no-wall-time --summary-json "$tmp/solo.json" > /dev/null
cmp "$tmp/solo.json" "$out/summary.json" || fail "the first run's summary is not its own"
echo "two runs into one folder: $(cat "$tmp/b.err")"
pass
