#!/usr/bin/env bash
# The launcher (run.sh) killed with SIGKILL mid-run: within 5 s no process
# of the run is left, nor a temporary folder; in the private namespaces (the
# default) and with --lcm-url. Processes are found by the run's unique id.
source "$(dirname "$0")/lib.sh"
export TMPDIR="$tmp/tmpdir"  # where a temporary folder would be left
for mode in namespace lcm-url; do
  mkdir -p "$TMPDIR"
  id=$((RANDOM + 80000))
  extra=()
  [ "$mode" = namespace ] || extra=(--lcm-url "$LCM_DEFAULT_URL")
  "$runsh" "$woolley" --out "$tmp/$mode" --run-id "$id" --rate 50 "${extra[@]}" > /dev/null 2> "$tmp/$mode.err" &
  launcher=$!
  for _ in $(seq 100); do
    [ -s "$tmp/$mode/trajectory.csv.part" ] && [ "$(wc -l < "$tmp/$mode/trajectory.csv.part")" -gt 10 ] && break
    sleep 0.1
  done
  [ "$(pgrep -fc -- "--run-id $id")" -ge 4 ] || { cat "$tmp/$mode.err"; fail "$mode: the run did not start"; }
  kill -9 "$launcher"
  killed_at=$(date +%s.%N)
  left=""
  for _ in $(seq 50); do
    left="$(pgrep -af -- "--run-id $id" || true)"
    [ -z "$left" ] && break
    sleep 0.1
  done
  took=$(echo "$(date +%s.%N) - $killed_at" | bc)
  [ -z "$left" ] || { echo "$left"; fail "$mode: processes left 5 s after the launcher was killed"; }
  [ -z "$(ls -A "$TMPDIR")" ] || { ls -la "$TMPDIR"; fail "$mode: a temporary folder was left behind"; }
  grep -q "has not finished" "$tmp/$mode/FAILED" && [ ! -e "$tmp/$mode/summary.json" ] ||
    fail "$mode: the folder does not say the run did not finish"
  echo "$mode: launcher killed, every process gone in $took s"
done
pass
