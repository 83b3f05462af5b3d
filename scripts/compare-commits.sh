#!/usr/bin/env bash
# Builds two commits side by side and compares every scenario's outputs:
# marsim-solo (one propagation per phase), marsim-solo --frames 2 (lockstep
# frames in one process) and the distributed run through all processes
# (scripts/run.sh). Summaries are written with no wall time, so equal
# results are equal files; the distributed run's log and trajectory are
# compared too.
#
#   scripts/compare-commits.sh A B [--keep DIR] [--scenarios "a.ini b.ini"]
#
# A, B: anything git rev-parse takes (a commit, a branch, HEAD, HEAD~3). The
# builds are kept under DIR (default: build-compare/) by commit, so a second
# comparison against the same commit does not build it again. Exit code 0
# when every output is identical, 1 when any differs, 2 for bad arguments.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$here/scripts/tool_info.sh"; answer_help_version "$0" "$@"
[ $# -ge 2 ] || { sed -n '2,15p' "$0"; exit 2; }
rev_a="$1" rev_b="$2"; shift 2
keep="$here/build-compare" only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --keep) keep="$2"; shift 2 ;;
    --scenarios) only="$2"; shift 2 ;;
    *) echo "compare-commits: unknown argument $1" >&2; exit 2 ;;
  esac
done
sha_a=$(git -C "$here" rev-parse --verify "$rev_a^{commit}") || exit 2
sha_b=$(git -C "$here" rev-parse --verify "$rev_b^{commit}") || exit 2
mkdir -p "$keep"
keep="$(cd "$keep" && pwd)"

# build SHA: a source tree and a build of it under $keep/SHA.
build() {
  local sha="$1" src="$keep/$1/src" bld="$keep/$1/build"
  if [ ! -d "$src" ]; then
    mkdir -p "$src"
    git -C "$here" archive "$sha" | tar -x -C "$src"
  fi
  "$src/scripts/setup.sh" "$bld" > "$keep/$sha/build.log" 2>&1 \
    || { tail -20 "$keep/$sha/build.log" >&2; echo "compare-commits: build of $sha failed" >&2; exit 1; }
}
# tool SHA NAME: the path of an executable in that commit's build.
tool() {
  find "$keep/$1/build" -type f -name "$2" -perm -u+x -not -path '*/CMakeFiles/*' | head -1
}

for sha in "$sha_a" "$sha_b"; do echo "building $sha" >&2; build "$sha"; done

results="$keep/results-${sha_a:0:10}-${sha_b:0:10}"
rm -rf "$results"
mkdir -p "$results"
scen_dir="$keep/$sha_a/src/scenarios"
if [ -n "$only" ]; then scenarios="$only"; else scenarios=$(cd "$scen_dir" && ls *.ini); fi

# run SHA SCENARIO MODE OUTDIR: one scenario one way with that commit's tools.
run() {
  local sha="$1" name="$2" mode="$3" out="$4" src="$keep/$1/src"
  local solo
  solo=$(tool "$sha" marsim-solo)
  local scen="$src/scenarios/$name"
  mkdir -p "$out"
  case "$mode" in
    solo) "$solo" "$scen" --no-wall-time --summary-json "$out/summary.json" --trajectory-csv "$out/trajectory.csv" > "$out/stdout" 2>&1 ;;
    frames) "$solo" "$scen" --frames 2 --no-wall-time --summary-json "$out/summary.json" > "$out/stdout" 2>&1 ;;
    distributed) BUILD_DIR="$keep/$sha/build" "$src/scripts/run.sh" "$scen" --out "$out/run" > "$out/stdout" 2>&1 ;;
  esac
}

status=0
printf '%-20s %-12s %s\n' scenario mode result
for name in $scenarios; do
  modes="solo frames distributed"
  grep -Eq '^[[:space:]]*problem[[:space:]]*=[[:space:]]*(decay|shm)' "$scen_dir/$name" && modes="solo"
  cmp -s "$keep/$sha_a/src/scenarios/$name" "$keep/$sha_b/src/scenarios/$name" \
    || echo "note: $name differs between the commits; each runs its own" >&2
  for mode in $modes; do
    a="$results/a/$name/$mode" b="$results/b/$name/$mode"
    rc_a=0 rc_b=0
    run "$sha_a" "$name" "$mode" "$a" || rc_a=$?
    run "$sha_b" "$name" "$mode" "$b" || rc_b=$?
    verdict="identical"
    if [ "$rc_a" != "$rc_b" ]; then
      verdict="DIFFERENT exit code ($rc_a vs $rc_b)"
    else
      files="summary.json"
      [ "$mode" = solo ] && files="summary.json trajectory.csv"
      [ "$mode" = distributed ] && files="run/summary.json run/trajectory.csv run/run.lcmlog"
      for f in $files; do
        if [ ! -f "$a/$f" ] && [ ! -f "$b/$f" ]; then continue; fi
        cmp -s "$a/$f" "$b/$f" || verdict="DIFFERENT ($f)"
      done
      [ "$rc_a" = 0 ] || verdict="$verdict, both exit $rc_a"
    fi
    case "$verdict" in DIFFERENT*) status=1 ;; esac
    printf '%-20s %-12s %s\n' "$name" "$mode" "$verdict"
  done
done
echo "outputs in $results"
exit $status
