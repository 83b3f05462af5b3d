#!/usr/bin/env bash
# The study (issue 10, docs/sweeps.md): runs every sweep of study/sweeps/
# with marsim-sweep into OUTDIR/<name>.csv, then scripts/results.py makes
# the figures (OUTDIR/figures) and the Results chapter: docs/results.md
# when OUTDIR is docs/results, else (and always with --quick: 3 values per
# axis and tolerance, one timing run) OUTDIR/results.md, and checks that every table and figure is there and every
# case has its row with how it ended. It prints a line a sweep (its case
# count and time) and, on a terminal, marsim-sweep's own progress.
# --resume continues the CSVs already in OUTDIR (marsim-sweep --resume).
#   scripts/study.sh [--quick] [--resume] OUTDIR
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$here/scripts/tool_info.sh"
build="${BUILD_DIR:-$here/build}"
quick=0 resume=() out=""
usage="usage: scripts/study.sh [--quick] [--resume] OUTDIR (--help: what it does)"
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --resume) resume=(--resume) ;;
    -h|--help) script_help "$0"; exit 0 ;;
    --version) script_version "$0"; exit 0 ;;
    -*) echo "study.sh: unknown option $1; $usage" >&2; exit 2 ;;
    *) [ -z "$out" ] || { echo "study.sh: one OUTDIR only, not '$out' and '$1'; $usage" >&2; exit 2; }; out="$1" ;;
  esac
  shift
done
[ -n "$out" ] || { echo "study.sh: no OUTDIR; $usage" >&2; exit 2; }
sweep="$build/bin/marsim-sweep"
[ -x "$sweep" ] || { echo "study.sh: no $sweep (build first)" >&2; exit 2; }
# results.py needs numpy and matplotlib: the first python3 that has them
# (pyenv's may not; Debian's python3-numpy and python3-matplotlib).
py=""
for p in python3 /usr/bin/python3; do
  if "$p" -c "import numpy, matplotlib" 2>/dev/null; then py="$p"; break; fi
done
[ -n "$py" ] || { echo "study.sh: no python3 with numpy and matplotlib (apt-get install python3-numpy python3-matplotlib)" >&2; exit 2; }
mkdir -p "$out"
out="$(cd "$out" && pwd)"
start=$(date +%s)
sweeps=("$here"/study/sweeps/*.sweep)
i=0
for f in "${sweeps[@]}"; do
  name="$(basename "$f" .sweep)"
  i=$((i + 1))
  args=()
  case "$name" in wp*) args+=(--timing interleaved) ;; esac
  # Quick: 3 values an axis, one timing run, and a case may take 2 s
  # (TSI of order 2 takes minutes: its row then says wall_limit).
  [ $quick = 1 ] && args+=(--thin 3 --repeats 1 --case-wall-limit 2)
  cases=$("$sweep" "$f" --list "${args[@]}" | awk '{print $3}')
  [ -t 2 ] && echo "study.sh: [$i/${#sweeps[@]}] $name: $cases cases ..." >&2
  t0=$(date +%s)
  # On a terminal marsim-sweep shows its progress (and its log is kept to
  # show a failure); elsewhere its stderr goes to the log only.
  if [ -t 2 ]; then
    "$sweep" "$f" -o "$out/$name.csv" "${args[@]}" "${resume[@]}" 2> >(tee "$out/$name.log" >&2) ||
      { echo "study.sh: $name failed" >&2; exit 1; }
  else
    "$sweep" "$f" -o "$out/$name.csv" --no-progress "${args[@]}" "${resume[@]}" 2> "$out/$name.log" ||
      { cat "$out/$name.log" >&2; echo "study.sh: $name failed" >&2; exit 1; }
  fi
  echo "study.sh: [$i/${#sweeps[@]}] $name: $cases cases in $(($(date +%s) - t0)) s" >&2
  # Every case has its row, and every row says how its case ended.
  rows=$(($(grep -v '^#' "$out/$name.csv" | wc -l) - 1))  # '#' lines: the record of its inputs
  [ "$rows" -eq "$cases" ] || { echo "study.sh: $name: $rows rows for $cases cases" >&2; exit 1; }
  "$py" - "$out/$name.csv" <<'PY' || exit 1
import csv, sys
rows = list(csv.DictReader(l for l in open(sys.argv[1], newline="") if not l.startswith("#")))
bad = [r["case"] for r in rows if not r["ended_by"]]
if bad:
    sys.exit("study.sh: %s: cases %s have no ended_by" % (sys.argv[1], bad))
if [r["case"] for r in rows] != [str(i) for i in range(len(rows))]:
    sys.exit("study.sh: %s: the rows are not cases 0..%d, once each" % (sys.argv[1], len(rows) - 1))
PY
done
# The shipped chapter only from the shipped folder: a study into any other
# folder (a rerun to compare, scripts/answer_stability.sh) writes its own
# OUTDIR/results.md and leaves docs/results.md alone.
md="$out/results.md" quick_flag=()
[ "$(cd "$out" && pwd)" = "$here/docs/results" ] && [ $quick = 0 ] && md="$here/docs/results.md"
[ $quick = 1 ] && quick_flag=(--quick)
echo "study.sh: the chapter and its figures (scripts/results.py) ..." >&2
"$py" "$here/scripts/results.py" "${quick_flag[@]}" "$out" "$here/study/sweeps" "$md"
# Every sweep has its figures, every figure is a non-empty PNG.
for f in "${sweeps[@]}"; do
  name="$(basename "$f" .sweep)"
  grep -q "figures/${name}_[a-z0-9_]*\.png" "$md" || { echo "study.sh: $md lacks the $name section" >&2; exit 1; }
done
for png in $(grep -o '([^)]*\.png)' "$md" | tr -d '()'); do
  p="$(dirname "$md")/$png"
  [ -s "$p" ] && [ "$(head -c 4 "$p" | tail -c 3)" = PNG ] || { echo "study.sh: figure $p missing or not a PNG" >&2; exit 1; }
done
echo "study.sh: ${#sweeps[@]} sweeps in $(($(date +%s) - start)) s; $md"
rm -f "$out"/*.log  # each sweep's stderr, kept only to show a failure
