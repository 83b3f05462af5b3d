#!/usr/bin/env bash
# Killing any one process mid-run ends the run within 10 s with an error
# naming it and exit code 4 (a lost participant), leaves no process behind,
# a FAILED file, no summary.json, and a log that reads back to where it was
# cut (marsim-log check: not whole, but nothing corrupt or mixed).
source "$(dirname "$0")/lib.sh"
cut_log_reads() {  # cut_log_reads LOG WHAT: the check fails, saying the run is cut, and finds nothing worse
  if "$build/bin/marsim-log" check "$1" > "$tmp/check.txt"; then cat "$tmp/check.txt"; fail "a cut log checks whole ($2)"; fi
  grep -q "malformed 0" "$tmp/check.txt" && grep -qE "problem: (truncated|incomplete)" "$tmp/check.txt" &&
    ! grep -qE "problem: (corrupt|mixed|dense)" "$tmp/check.txt" || { cat "$tmp/check.txt"; fail "log unreadable after $2"; }
}
for victim in integrator guidance atmosphere logger; do
  id=$((RANDOM + 1000))
  "$runsh" "$woolley" --out "$tmp/$victim" --run-id "$id" --rate 100 > /dev/null 2> "$tmp/$victim.err" &
  runner=$!
  # Wait until the run is under way (frames are being logged).
  for _ in $(seq 100); do
    [ -s "$tmp/$victim/trajectory.csv.part" ] && [ "$(wc -l < "$tmp/$victim/trajectory.csv.part")" -gt 20 ] && break
    sleep 0.1
  done
  pid=$(pgrep -f "marsim-$victim .*--run-id $id" | head -1 || true)
  [ -n "$pid" ] || fail "no marsim-$victim process for run $id"
  killed_at=$(date +%s.%N)
  kill -9 "$pid"
  set +e
  wait $runner
  rc=$?
  set -e
  took=$(echo "$(date +%s.%N) - $killed_at" | bc)
  [ "$rc" -eq 4 ] || { cat "$tmp/$victim.err"; fail "run.sh exit code $rc after killing marsim-$victim (4: lost participant)"; }
  [ -s "$tmp/$victim/FAILED" ] && [ ! -e "$tmp/$victim/summary.json" ] || fail "the folder is not marked failed after killing $victim"
  (( $(echo "$took < 10" | bc) )) || fail "killing marsim-$victim took $took s to end the run"
  grep -q "$victim" "$tmp/$victim.err" || { cat "$tmp/$victim.err"; fail "the error does not name $victim"; }
  sleep 0.2
  if pgrep -f "marsim-.*--run-id $id" > /dev/null; then pgrep -af "marsim-.*--run-id $id"; fail "processes left behind after killing $victim"; fi
  cut_log_reads "$tmp/$victim/run.lcmlog.part" "killing $victim"
  echo "killed marsim-$victim: run ended in $took s: $(grep -m1 -E 'no answer|no tick|exited with code' "$tmp/$victim.err")"
done
# Without run.sh watching (processes spread over machines), the protocol
# itself notices: the integrator aborts naming the silent participant, and
# the abort ends every other process.
id=$((RANDOM + 50000))
common=(--run-id "$id" --timeout 3)
"$build/bin/marsim-logger" --out "$tmp/bare" "${common[@]}" 2> "$tmp/bare_logger.err" & lp=$!
"$build/bin/marsim-atmosphere" serve "$woolley" "${common[@]}" 2> "$tmp/bare_atm.err" & ap=$!
"$build/bin/marsim-guidance" "$woolley" "${common[@]}" 2> "$tmp/bare_guid.err" & gp=$!
"$build/bin/marsim-integrator" "$woolley" "${common[@]}" --rate 100 2> "$tmp/bare_int.err" & ip_=$!
sleep 1.5
kill -9 $gp
killed_at=$(date +%s.%N)
set +e
wait $ip_; irc=$?
wait $lp; lrc=$?
wait $ap; arc=$?
set -e
took=$(echo "$(date +%s.%N) - $killed_at" | bc)
[ "$irc" -eq 4 ] || { cat "$tmp/bare_int.err"; fail "integrator exit code $irc after guidance died"; }
grep -q "no answer from guidance" "$tmp/bare_int.err" || { cat "$tmp/bare_int.err"; fail "the abort does not name guidance"; }
[ "$lrc" -eq 4 ] && [ "$arc" -eq 4 ] || fail "logger ($lrc) and atmosphere ($arc) did not end on the abort"
(( $(echo "$took < 10" | bc) )) || fail "the protocol took $took s to end the run"
echo "protocol abort in $took s: $(grep -m1 'no answer' "$tmp/bare_int.err")"
cut_log_reads "$tmp/bare/run.lcmlog.part" "the abort"
pass
