#!/usr/bin/env bash
# marsim-log check judges whether a log is one whole run: a whole run's log
# and a user's own lcm-logger capture of one run check clean (resent copies
# and acknowledgements set aside; a capture that lost packets says only
# that, and is taken again, up to three times); a log cut mid-event, one cut
# at an event boundary (no summary), one without a Taylor step (only that
# frame incomplete, the rest chaining), one with a step bent, two logs in
# one file and a capture of two runs at once each fail, saying why.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/bin.sh"  # PYTHONPATH: marsim_log, for tests/log_events.py
export PYTHONPATH="$here/tests:$PYTHONPATH"
check() { "$build/bin/marsim-log" check "$1" > "$tmp/check.txt" 2>&1; }
expect_fail() {  # expect_fail LOG PATTERN WHAT
  if check "$1"; then cat "$tmp/check.txt"; fail "$3 checks whole"; fi
  grep -qE "problem: $2" "$tmp/check.txt" || { cat "$tmp/check.txt"; fail "$3: the check does not say '$2'"; }
  echo "$3: $(grep -m1 problem: "$tmp/check.txt")"
}
"$runsh" "$woolley" --out "$tmp/a" > /dev/null 2> "$tmp/a.err" || { cat "$tmp/a.err"; fail "run a"; }
log="$tmp/a/run.lcmlog"
check "$log" || { cat "$tmp/check.txt"; fail "a whole run's log does not check"; }
grep -q "log check: ok" "$tmp/check.txt" || fail "no verdict"

head -c -100 "$log" > "$tmp/cut.lcmlog"
expect_fail "$tmp/cut.lcmlog" "truncated: the event at byte" "a log cut mid-event"
# Cut at an event boundary: the last event (the summary) dropped.
python3 - "$log" "$tmp/nosummary.lcmlog" <<'PY'
import sys, log_events
log_events.write(sys.argv[2], log_events.read(sys.argv[1])[:-1])
PY
expect_fail "$tmp/nosummary.lcmlog" "truncated: no summary" "a log without its summary"
# One Taylor step taken out (as a capture loses a packet), one bent, or one
# renumbered beyond its frame's count of steps.
edit_step() {  # edit_step drop|bend|stray OUT: frame with 3+ steps, its step 1
  python3 - "$log" "$2" "$1" <<'PY'
import struct, sys, log_events
events = log_events.read(sys.argv[1])
steps = {}
for i, (_, ch, data) in enumerate(events):
    if ch == "MARSIM_TAYLOR":
        frame, index = struct.unpack(">qi", data[16:28])
        steps.setdefault(frame, {})[index] = i
frame = min(f for f, s in steps.items() if len(s) >= 3)
i = steps[frame][1]
if sys.argv[3] == "drop":
    del events[i]
elif sys.argv[3] == "stray":  # index (byte 24) = the frame's count
    events[i][2][24:28] = struct.pack(">i", len(steps[frame]))
else:  # coefficients at byte 56 (after fingerprint and header), c[x][1] doubled
    c1 = struct.unpack(">d", events[i][2][64:72])[0]
    events[i][2][64:72] = struct.pack(">d", 2 * c1)
log_events.write(sys.argv[2], events)
PY
}
edit_step drop "$tmp/lost_step.lcmlog"
expect_fail "$tmp/lost_step.lcmlog" "incomplete: 1 frames lack a message" "a log without one Taylor step"
grep "problem:" "$tmp/check.txt" | grep -v "problem: incomplete: 1 frames lack" &&
  fail "a log without one Taylor step: more than the frame it lacks"
grep -q "largest relative mismatch 0.000e+00" "$tmp/check.txt" || { cat "$tmp/check.txt"; fail "the steps left do not chain"; }
edit_step stray "$tmp/stray_step.lcmlog"
expect_fail "$tmp/stray_step.lcmlog" "incomplete: 1 frames lack a message" "a log with a step beyond its frame"
grep "problem:" "$tmp/check.txt" | grep -v "problem: incomplete: 1 frames lack" &&
  fail "a log with a step beyond its frame: more than the frame it lacks"
grep -q "largest relative mismatch 0.000e+00" "$tmp/check.txt" || { cat "$tmp/check.txt"; fail "a step beyond its frame chained"; }
edit_step bend "$tmp/bent_step.lcmlog"
expect_fail "$tmp/bent_step.lcmlog" "dense output: the Taylor steps do not chain" "a log with one Taylor step bent"
cat "$log" "$log" > "$tmp/twice.lcmlog"
expect_fail "$tmp/twice.lcmlog" "mixed: a second log starts" "two logs in one file"

# A user's own capture (lcm-logger, on the run's bus, started before it):
# the runs start once the logger has written a probe (a one-message log
# lcm-logplayer sends, on a channel outside the record), so it is listening.
probe="$tmp/probe.lcmlog"
python3 -c 'import sys, log_events; log_events.write(sys.argv[1], [(0, "LOG_CHECK_PROBE", b"probe")])' "$probe"
capture() {  # capture FILE RUN-ARGS...: lcm-logger around the runs given
  local file="$1"; shift
  rm -f "$file"
  lcm-logger --lcm-url="$LCM_DEFAULT_URL" -f "$file" > /dev/null 2>&1 &
  local lg=$! i
  for i in $(seq 200); do
    lcm-logplayer --lcm-url="$LCM_DEFAULT_URL" "$probe" > /dev/null 2>&1 || true
    [ -s "$file" ] && break
    sleep 0.05
  done
  [ -s "$file" ] || fail "lcm-logger wrote nothing of the probe in 10 s"
  "$@"
  sleep 0.5
  kill -INT "$lg"; wait "$lg" 2>/dev/null || true
}
one_run() { "$runsh" "$woolley" --lcm-url "$LCM_DEFAULT_URL" --out "$tmp/b$attempt" --rate 200 > /dev/null 2> "$tmp/b.err" || { cat "$tmp/b.err"; fail "run b"; }; }
# Clean. A capture may lose packets on a busy machine (udpm has no
# retransmission), and then must fail for exactly that: frames missing or
# lacking a message (or, if the lost packet was the last tick or the
# summary, an end missing), nothing mixed, the steps it has chaining; it is
# then taken again, up to three times. Before the clock paced its bursts,
# captures often lost frame 0's liftoff event (7 of 18 tries: behind 31
# Taylor steps, over LCM's 30-message subscription queue).
for attempt in 1 2 3; do
  capture "$tmp/capture.lcmlog" one_run
  check "$tmp/capture.lcmlog" && break
  ! grep "problem:" "$tmp/check.txt" | grep -Ev "problem: (incomplete:|truncated: no (summary|final frame) after)" > /dev/null &&
    grep -q "largest relative mismatch 0.000e+00" "$tmp/check.txt" || { cat "$tmp/check.txt"; fail "a capture of one run does not check"; }
  echo "capture $attempt of one run lost messages: $(grep -m1 problem: "$tmp/check.txt")"
  [ "$attempt" -lt 3 ] || { cat "$tmp/check.txt"; fail "three captures of one run in a row lost messages"; }
done
echo "capture of one run: $(grep -m1 'log check' "$tmp/check.txt"); $(grep -m1 'dense output' "$tmp/check.txt"); $(grep -m1 'resent copies' "$tmp/check.txt" || true)"
two_runs() {
  "$runsh" "$woolley" --lcm-url "$LCM_DEFAULT_URL" --out "$tmp/c" --run-id 301 --rate 200 > /dev/null 2>&1 & local c=$!
  "$runsh" "$woolley" --lcm-url "$LCM_DEFAULT_URL" --out "$tmp/d" --run-id 302 --rate 200 > /dev/null 2>&1 || fail "run d"
  wait "$c" || fail "run c"
}
capture "$tmp/capture2.lcmlog" two_runs
expect_fail "$tmp/capture2.lcmlog" "mixed: messages of 2 runs" "a capture of two runs"
pass
