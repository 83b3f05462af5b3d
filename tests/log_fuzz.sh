#!/usr/bin/env bash
# Every log reader bounded by its input: a seeded corpus of damaged logs
# (tests/log_mutations.py: truncations, two logs spliced, flipped bytes,
# changed length fields, huge array counts and string lengths, the empty
# file) and /dev/zero, made from two short real runs' logs. marsim-log check
# and marsim-log taylor must end on each within a second per MB and 256 MB of
# address space, with a documented exit code (docs/exit-codes.md) and a
# message: 1 and a "problem:" line for a log that is not whole, 0 only for
# a flip the check cannot see (a changed number), or for taylor a damaged
# message that is no Taylor step; never a signal or a timeout. Then python/marsim_log.py on the same corpus (tests/python_fuzz.py):
# LogError or a correct result, never another exception, a hang or a silent
# partial read.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/bin.sh"
marsim_log="$(marsim_bin marsim-log)" || fail "marsim-log is missing"
n="${MARSIM_FUZZ_CASES:-150}"
short=(--set coast.until=duration_s=157.5)  # 151 frames, 675 events, 0.77 MB
"$runsh" "$woolley" "${short[@]}" --out "$tmp/a" > /dev/null 2> "$tmp/a.err" || { cat "$tmp/a.err"; fail "run a"; }
"$runsh" "$woolley" "${short[@]}" --out "$tmp/b" --run-id 77 > /dev/null 2> "$tmp/b.err" || { cat "$tmp/b.err"; fail "run b"; }
mkdir "$tmp/corpus"
PYTHONPATH="$here/tests" python3 - "$tmp/a/run.lcmlog" "$tmp/b/run.lcmlog" "$tmp/corpus" "$n" <<'PY'
import sys, log_mutations
a, b = (open(p, "rb").read() for p in sys.argv[1:3])
for name, kind, data in log_mutations.corpus(a, b, 19, int(sys.argv[4])):
    open("%s/%s.lcmlog" % (sys.argv[3], name), "wb").write(data)
PY
"$marsim_log" check "$tmp/a/run.lcmlog" > /dev/null || fail "the undamaged log does not check"
# Under AddressSanitizer (its shadow memory reserves terabytes of address
# space) the memory bound is ASan's own and the time ten times as long.
slow=1 as=(prlimit --as=$((256 << 20)) --)
if sanitized_build; then slow=10 as=(); fi
bounded() {  # bounded SECONDS CMD...: at most SECONDS, 256 MB of address space
  timeout -s KILL "$(( $1 * slow ))" "${as[@]}" "${@:2}"
}
wrong=0 cases=0
for f in "$tmp"/corpus/*.lcmlog /dev/zero; do
  name="$(basename "$f" .lcmlog)" kind="${name%%_*}"
  [ "$f" = /dev/zero ] && size=1 || size=$(( $(stat -c %s "$f") / 1000000 + 1 ))
  for mode in check taylor; do
    cases=$((cases + 1))
    rc=0
    bounded $((size + 1)) "$marsim_log" "$mode" "$f" > "$tmp/out" 2> "$tmp/err" || rc=$?
    why=""
    case "$rc" in
      0) # taylor reads the Taylor steps only
         [ "$kind" = flip ] || { [ "$mode" = taylor ] && [ "$kind" = count ] && [[ "$name" != *TAYLOR ]]; } ||
           why="exit 0 for a damaged log" ;;
      1) grep -q "^marsim-log: " "$tmp/err" || why="exit 1 without a message"
         [ "$mode" = taylor ] || grep -q "^problem: " "$tmp/out" || why="exit 1 without a problem line" ;;
      2) grep -q "^marsim-log: " "$tmp/err" || why="exit 2 without a message" ;;
      137) why="killed: over $((size + 1)) s" ;;
      *) why="exit code $rc ($(tail -c 200 "$tmp/err"))" ;;
    esac
    if [ -n "$why" ]; then
      wrong=$((wrong + 1))
      echo "marsim-log $mode $name: $why"
    fi
  done
done
echo "marsim-log: $cases runs on $((n + 2)) files, $wrong wrong"
[ "$wrong" -eq 0 ] || fail "marsim-log is not bounded by its input"
if py="$(marsim_python)"; then
  PYTHONPATH="$here/tests:$PYTHONPATH" "$py" "$here/tests/python_fuzz.py" "$tmp/a/run.lcmlog" "$tmp/b/run.lcmlog" "$n" ||
    fail "marsim_log.py is not bounded by its input"
else
  fail "python3 with numpy is missing"
fi
pass
