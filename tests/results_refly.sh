#!/usr/bin/env bash
# The shipped CSVs (docs/results/*.csv) come from the current binary and
# inputs: the last rows of ten sweeps (30 cases: integrator settings, flight
# inputs, impacts, unreachable targets, Monte Carlo samples, timed
# work-precision cases) are cut off and flown again with --resume (in the
# instruction set the file records, --isa), which
# also refuses the file unless its record of inputs (sweep, scenario,
# tables, version, ISA, options: docs/sweeps.md) is the current one; every
# row then equals the shipped one digit for digit, the timing columns
# aside (tests/strip_timing.py).
source "$(dirname "$0")/preamble.sh"
source "$here/tests/bin.sh"
sweep="$build/bin/marsim-sweep"
cut=3 reflown=0
for name in f1_altitude f1_order f1_site f2_fpa f2_glom f2_inclination f2_vehicle mc_fixed mc_guided wp; do
  shipped="$here/docs/results/$name.csv"
  # The shipped file less its last $cut rows, its '#' record kept.
  head -n "-$cut" "$shipped" > "$tmp/$name.csv"
  # In the instruction set the file records (its '# input isa' line): the
  # rows are that ISA's digits, and --resume refuses any other.
  isa="$(sed -n 's/^# input isa [^,]*,isa=\([a-z0-9-]*\).*/\1/p' "$shipped")"
  [ -n "$isa" ] || fail "$name: no '# input isa ...,isa=' line in docs/results/$name.csv"
  args=(--isa "$isa")
  case "$name" in wp*) args+=(--timing interleaved) ;; esac  # as scripts/study.sh runs it
  "$sweep" "$here/study/sweeps/$name.sweep" -o "$tmp/$name.csv" --resume --no-progress --workers 2 "${args[@]}" \
    2> "$tmp/$name.err" || { cat "$tmp/$name.err"; fail "$name: --resume of the shipped rows refused or failed"; }
  grep -q "$cut run" "$tmp/$name.err" || { cat "$tmp/$name.err"; fail "$name: not $cut cases flown again"; }
  python3 "$here/tests/strip_timing.py" "$shipped" > "$tmp/shipped.txt"
  python3 "$here/tests/strip_timing.py" "$tmp/$name.csv" > "$tmp/reflown.txt"
  diff "$tmp/shipped.txt" "$tmp/reflown.txt" > "$tmp/diff" ||
    { head -20 "$tmp/diff"; fail "$name: the reflown rows differ from docs/results/$name.csv (rerun scripts/study.sh docs/results)"; }
  reflown=$((reflown + cut))
done
[ "$reflown" -ge 20 ] || fail "only $reflown rows reflown"
echo "results refly: $reflown shipped rows of 10 sweeps flown again, every non-timing column equal"
