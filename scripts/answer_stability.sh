#!/usr/bin/env bash
# Is the Results chapter's Answer stable (issue 21's done-when)? Reruns the
# timed sweeps (wp, wp_60ms, wp_benito, wp_step_rules: the only ones whose
# columns feed timing words) RUNS times with the built marsim-sweep, as
# scripts/study.sh runs them (--timing interleaved), then writes each run's
# chapter (scripts/results.py --no-figures) beside a copy of the other
# sweeps' CSVs from BASE and diffs the Answer sections (from "## The
# answer" to the next "## "). The rest of the study is deterministic (the
# same binary and inputs fly the same digits: study.results_refly checks
# shipped rows of ten sweeps); this checks it on the timed sweeps' own
# non-timing columns, run against run and against BASE's.
# Prints how far the timings moved: a case's cpu_s_min and each matched
# time ratio, largest change between any two runs. Exit 0 when every
# Answer is the same word for word, 1 when one differs. Not in CI (about
# 3 minutes a run on a quiet machine; longer when it is shared).
#   scripts/answer_stability.sh [--runs N] [--base DIR] OUTDIR
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$here/scripts/tool_info.sh"
build="${BUILD_DIR:-$here/build}"
runs=3 base="$here/docs/results" out=""
usage="usage: scripts/answer_stability.sh [--runs N] [--base DIR] OUTDIR (--help: what it does)"
bad() { echo "answer_stability.sh: $1; $usage" >&2; exit 2; }
for ((i = 1; i <= $#; i++)); do
  a="${!i}"
  case "$a" in
    --runs|--base) ((i++)); [ "$i" -le $# ] || bad "$a needs a value"; [ "$a" = --runs ] && runs="${!i}" || base="${!i}" ;;
    -h|--help) script_help "$0"; exit 0 ;;
    --version) script_version "$0"; exit 0 ;;
    -*) bad "unknown option $a" ;;
    *) [ -z "$out" ] || bad "one OUTDIR only"; out="$a" ;;
  esac
done
[ -n "$out" ] || bad "no OUTDIR"
[[ "$runs" =~ ^[0-9]+$ ]] && [ "$runs" -ge 2 ] || bad "--runs '$runs': at least 2"
sweep="$build/bin/marsim-sweep"
[ -x "$sweep" ] || { echo "answer_stability.sh: no $sweep (build first)" >&2; exit 2; }
[ -f "$base/wp.csv" ] || { echo "answer_stability.sh: --base $base: no wp.csv (run scripts/study.sh DIR first)" >&2; exit 2; }
py=/usr/bin/python3
"$py" -c "import numpy" 2>/dev/null || py=python3
timed=(wp wp_60ms wp_benito wp_step_rules)
mkdir -p "$out"
out="$(cd "$out" && pwd)"
strip() { "$py" "$here/tests/strip_timing.py" "$1"; }
# The timed sweeps, run after run (the machine's load as it comes).
for k in $(seq 1 "$runs"); do
  d="$out/run$k"
  rm -rf "$d" && mkdir -p "$d"
  t0=$(date +%s)
  for name in "${timed[@]}"; do
    "$sweep" "$here/study/sweeps/$name.sweep" -o "$d/$name.csv" --timing interleaved --no-progress 2> "$d/$name.log" ||
      { cat "$d/$name.log" >&2; echo "answer_stability.sh: run $k: $name failed" >&2; exit 1; }
    # Deterministic apart from the timings: the same digits in every run.
    [ "$k" = 1 ] || cmp -s <(strip "$out/run1/$name.csv") <(strip "$d/$name.csv") ||
      { echo "answer_stability.sh: run $k: $name's non-timing columns differ from run 1's" >&2; exit 1; }
  done
  echo "answer_stability.sh: run $k: ${timed[*]} in $(($(date +%s) - t0)) s" >&2
done
for name in "${timed[@]}"; do  # and BASE's, when it comes from this binary (the same columns)
  if [ "$(grep -v '^#' "$base/$name.csv" | head -1)" = "$(grep -v '^#' "$out/run1/$name.csv" | head -1)" ]; then
    cmp -s <(strip "$base/$name.csv") <(strip "$out/run1/$name.csv") ||
      { echo "answer_stability.sh: $name's non-timing columns differ from $base's (another binary?)" >&2; exit 1; }
  else
    echo "answer_stability.sh: $base/$name.csv has other columns (an older binary's): not compared" >&2
  fi
done
# Each run's chapter, with BASE's other CSVs, and its Answer. The Monte
# Carlo sets are cut to their first 1000 cases (the same rows in every run,
# so the same words: only the timed sweeps differ between runs; the whole
# sets make a chapter take minutes more on a loaded machine).
for k in $(seq 1 "$runs"); do
  d="$out/run$k"
  for f in "$base"/*.csv; do
    n="$(basename "$f")"
    [ -e "$d/$n" ] && continue
    case "$n" in mc_*) awk '/^#/ || n++ < 1001' "$f" > "$d/$n" ;; *) cp "$f" "$d/" ;; esac
  done
  "$py" "$here/scripts/results.py" --no-figures "$d" "$here/study/sweeps" "$d/results.md"
  sed -n '/^## The answer/,/^## /p' "$d/results.md" | sed '$d' > "$d/answer.md"
done
PYTHONPATH="$here/scripts" "$py" - "$out" "$runs" <<'PY'
import sys
from results import chapter, wp_section
from results.table import read_csv, num
out, runs = sys.argv[1], int(sys.argv[2])
cpu, ratios = {}, {}
for k in range(1, runs + 1):
    d = "%s/run%d" % (out, k)
    tables = {n: read_csv("%s/%s.csv" % (d, n)) for n in ("wp", "wp_60ms", "wp_benito", "wp_step_rules")}
    noise = chapter.timing_noise(tables)[0]
    for name, (rows, _, _) in tables.items():
        for r in rows:
            if num(r.get("cpu_s_min")):
                cpu.setdefault((name, r["case"]), []).append(num(r["cpu_s_min"]))
        _, _, comps = wp_section.section(name, rows, "/nonexistent", d, noise)
        for other, c in comps.items():
            for m in c["time"]:
                ratios.setdefault((name, other, "%.6g" % m[0]), []).append(m[3])
def moved(v):
    return max(v) / min(v) - 1
c = sorted(moved(v) for v in cpu.values() if len(v) == runs)
q = sorted((moved(v), key) for key, v in ratios.items() if len(v) == runs)
print("answer_stability.sh: a case's cpu_s_min moved between the %d runs by %.1f %% at the median, %.1f %% at most (%d cases)"
      % (runs, 100 * c[len(c) // 2], 100 * c[-1], len(c)))
if q:
    print("answer_stability.sh: a matched time ratio moved by %.1f %% at the median, %.1f %% at most (%s at %s m; %d ratios in every run)"
          % (100 * q[len(q) // 2][0], 100 * q[-1][0], " against ".join(q[-1][1][:2]), q[-1][1][2], len(q)))
PY
# Word for word, the timing figures aside (they may move in their last
# printed digit: the time ratios, "median ratio, X" and "/TSI X to Y").
words() { sed -E 's/(median ratio, )[0-9.]+/\1#/g; s|(/TSI )[0-9.]+ to [0-9.]+|\1# to #|g' "$1"; }
same=1
for k in $(seq 2 "$runs"); do
  diff "$out/run1/answer.md" "$out/run$k/answer.md" > "$out/answer_1_$k.diff" && continue
  if diff <(words "$out/run1/answer.md") <(words "$out/run$k/answer.md") > "$out/words_1_$k.diff"; then
    echo "answer_stability.sh: run $k's Answer has run 1's words; its timing figures moved ($out/answer_1_$k.diff):" >&2
    grep -oE '(median ratio, [0-9.]+|/TSI [0-9.]+ to [0-9.]+)' "$out/run$k/answer.md" | paste -sd ';' >&2
  else
    same=0
    echo "answer_stability.sh: the Answer of run $k differs from run 1's in words ($out/words_1_$k.diff):" >&2
    head -20 "$out/words_1_$k.diff" >&2
  fi
done
[ $same = 1 ] || exit 1
echo "answer_stability.sh: the Answer has the same words in all $runs runs, timing figures aside ($out/run*/answer.md)"
