#!/usr/bin/env bash
# A participant stopped (SIGSTOP) mid-run: the run ends after the timeout
# with exit code 4 (a lost participant), and run.sh names the stopped
# process, not the integrator whose clock noticed it.
source "$(dirname "$0")/lib.sh"
id=$((RANDOM + 90000))
"$runsh" "$woolley" --out "$tmp/run" --run-id "$id" --rate 100 --timeout 2 > /dev/null 2> "$tmp/run.err" &
runner=$!
for _ in $(seq 100); do
  [ -s "$tmp/run/trajectory.csv.part" ] && [ "$(wc -l < "$tmp/run/trajectory.csv.part")" -gt 10 ] && break
  sleep 0.1
done
pid=$(pgrep -f "marsim-guidance .*--run-id $id" | head -1 || true)
[ -n "$pid" ] || fail "no marsim-guidance process for run $id"
kill -STOP "$pid"
timeout 30 tail --pid="$runner" -f /dev/null || true
if kill -0 "$runner" 2>/dev/null; then
  kill -CONT "$pid"; kill "$runner"
  fail "run.sh did not end within 30 s of guidance stopping"
fi
set +e; wait "$runner"; rc=$?; set -e
[ "$rc" -eq 4 ] || { cat "$tmp/run.err"; fail "exit code $rc, not 4 (lost participant)"; }
grep -q "^run.sh: marsim-guidance is stopped" "$tmp/run.err" || { cat "$tmp/run.err"; fail "run.sh does not name the stopped guidance"; }
grep -q "marsim-guidance" "$tmp/run/FAILED" || fail "FAILED does not name guidance"
sleep 0.5
if pgrep -f -- "--run-id $id" > /dev/null; then pgrep -af -- "--run-id $id"; fail "processes left behind"; fi
echo "$(grep -m1 '^run.sh:' "$tmp/run.err")"
pass
