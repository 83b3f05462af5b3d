#!/usr/bin/env bash
# Forged messages with the run's own id, far outside its frame window (issue
# 8, section 4): 100 ticks far ahead (some final) and negative, and one
# forged message of each kind. Every process counts them as out of window
# and ignores them: no crash, no deadlock (the logger hung on such ticks),
# and the result is byte-identical to a clean run. Atmosphere models for the
# current frame that decode but cannot be flown (the integrator died on
# them) are ignored as malformed, whichever comes first, the server's or
# the forger's. (--insecure: unkeyed, so that the frame windows, not the
# MAC, are what stops them; tests/secure_bus.sh has the keyed default.)
source "$(dirname "$0")/lib.sh"
id=4242
run() {  # run NAME [INJECT MODE]: a run of $woolley, with the injector during it
  local name="$1"; shift
  local inj=""
  if [ $# -gt 0 ]; then
    "$build/bin/marsim-inject" "$1" "$id" > "$tmp/$name.inject" 2>&1 &
    inj=$!
  fi
  timeout 120 "$runsh" "$woolley" --lcm-url "$LCM_DEFAULT_URL" --run-id "$id" --rate 400 --insecure --out "$tmp/$name" > /dev/null 2> "$tmp/$name.err" ||
    { cat "$tmp/$name.err"; fail "$name: the run failed or hung"; }
  if [ -n "$inj" ]; then
    wait "$inj" || { cat "$tmp/$name.inject"; fail "$name: the injector saw no run"; }
  fi
}
run clean
for mode in far-ticks each-kind bad-atmosphere; do
  run "$mode" "$mode"
  for f in summary.json trajectory.csv run.lcmlog; do
    cmp "$tmp/clean/$f" "$tmp/$mode/$f" || fail "$mode: $f differs from the clean run"
  done
done
# far-ticks reach the participants (the integrator takes no ticks).
for p in guidance atmosphere logger; do
  grep -E "^\[$p\] .*out of window [1-9]" "$tmp/far-ticks.err" > /dev/null ||
    { cat "$tmp/far-ticks.err"; fail "far-ticks: $p did not report the ticks it ignored"; }
done
# Each kind: every process reports what it ignored.
for p in integrator guidance atmosphere logger; do
  grep -E "^\[$p\] .*out of window [1-9]" "$tmp/each-kind.err" > /dev/null ||
    { cat "$tmp/each-kind.err"; fail "each-kind: $p did not report what it ignored"; }
  grep -E "^\[$p\] .*foreign [1-9]" "$tmp/each-kind.err" > /dev/null ||
    { cat "$tmp/each-kind.err"; fail "each-kind: $p did not count the other run's abort"; }
done
grep -q "^\[atmosphere\] .*ignored 1 queries" "$tmp/each-kind.err" ||
  { cat "$tmp/each-kind.err"; fail "each-kind: the server did not report the query it ignored"; }
pass
