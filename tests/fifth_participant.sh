#!/usr/bin/env bash
# A fifth process joins a run with no change to lockstep/: marsim-echo
# (tests/echo.cc, the lockstep library alone) acknowledges every tick, and
# marsim-integrator --participant echo waits on it as on the other three.
# The run's outputs are the same bytes as a run of four; an echo that falls
# silent ends the run with exit code 4, the integrator naming it; a
# --participant name of the run's own is refused (2).
source "$(dirname "$0")/lib.sh"
url="udpm://239.255.76.67:7667?ttl=0"
id=$((RANDOM + 70000))
integrator="$build/bin/marsim-integrator"
echo_bin="$build/bin/marsim-echo"
"$runsh" "$woolley" --run-id "$id" --out "$tmp/four" > /dev/null 2> "$tmp/four.err" || {
  cat "$tmp/four.err"; fail "the run of four failed"; }

# five: run.sh starts guidance, atmosphere and logger; the integrator and
# the echo are started here.
five() {  # OUT TIMEOUT ECHO-OPTIONS...
  local out="$1" timeout="$2"; shift 2
  "$runsh" "$woolley" --run-id "$id" --lcm-url "$url" --timeout "$timeout" --only guidance,atmosphere,logger --insecure \
    --out "$tmp/$out" > /dev/null 2> "$tmp/$out.err" & three=$!
  "$echo_bin" --run-id "$id" --lcm-url "$url" --timeout "$timeout" "$@" 2> "$tmp/$out.echo.err" & echo_pid=$!
  rc_int=0
  "$integrator" "$woolley" --run-id "$id" --lcm-url "$url" --timeout "$timeout" --seed 1 --no-wall-time \
    --participant echo 2> "$tmp/$out.int.err" || rc_int=$?
  rc_three=0; wait "$three" || rc_three=$?
  rc_echo=0; wait "$echo_pid" || rc_echo=$?
}

five five 5
[ "$rc_int" -eq 0 ] && [ "$rc_three" -eq 0 ] && [ "$rc_echo" -eq 0 ] || {
  cat "$tmp/five.err" "$tmp/five.int.err" "$tmp/five.echo.err"
  fail "the run of five: integrator $rc_int, run.sh $rc_three, echo $rc_echo"; }
for f in summary.json trajectory.csv run.lcmlog; do
  cmp "$tmp/four/$f" "$tmp/five/$f" || fail "$f of the run of five differs from the run of four"
done

five silent 2 --silent-from 5
[ "$rc_int" -eq 4 ] || { cat "$tmp/silent.int.err"; fail "a silent echo: integrator exit $rc_int, not 4"; }
grep -q "no answer from echo for 2.0 s (frame 5," "$tmp/silent.int.err" || {
  cat "$tmp/silent.int.err"; fail "the integrator does not name the silent echo"; }
[ "$rc_echo" -eq 4 ] && [ "$rc_three" -eq 4 ] || fail "after the abort: echo $rc_echo, run.sh $rc_three (not 4)"

rc=0; "$integrator" "$woolley" --participant logger > /dev/null 2> "$tmp/dup.err" || rc=$?
[ "$rc" -eq 2 ] && grep -q "a name of its own" "$tmp/dup.err" || fail "--participant logger: code $rc"
sleep 0.5
if pgrep -f -- "--run-id $id" > /dev/null; then pgrep -af -- "--run-id $id"; fail "processes left behind"; fi
pass
