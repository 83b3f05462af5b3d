#!/usr/bin/env bash
# docs/results.md is what scripts/results.py makes of the shipped CSVs
# (docs/results/*.csv), byte for byte: the generator is deterministic (fixed
# bootstrap seed, stable order, no dates) and the shipped chapter is not
# edited by hand. Figures are skipped (--no-figures: the text is the same).
# Then a quick-run chapter from a thinned copy says it is one and quotes no
# percentile from fewer than 100 cases; and CSVs with the columns the sweeps
# are getting (tests/results_future_columns.py) are read.
source "$(dirname "$0")/preamble.sh"
source "$here/tests/bin.sh"
py="$(marsim_python)"
mkdir -p "$tmp/results"
cp "$here"/docs/results/*.csv "$tmp/results/"
"$py" "$here/scripts/results.py" --no-figures "$tmp/results" "$here/study/sweeps" "$tmp/results.md" ||
  fail "results.py failed on the shipped CSVs"
diff -u "$here/docs/results.md" "$tmp/results.md" > "$tmp/diff" ||
  { head -40 "$tmp/diff"; fail "docs/results.md is not what scripts/results.py makes of docs/results/*.csv (rerun it)"; }
# The quick form: 3 Monte Carlo cases each (the header and the first rows).
mkdir -p "$tmp/quick"
for f in "$tmp"/results/*.csv; do
  case "$(basename "$f")" in mc_*) awk '!/^#/ && n++ < 4' "$f" > "$tmp/quick/$(basename "$f")" ;; *) cp "$f" "$tmp/quick/" ;; esac
done
"$py" "$here/scripts/results.py" --quick --no-figures "$tmp/quick" "$here/study/sweeps" "$tmp/quick.md" ||
  fail "results.py --quick failed"
grep -q "^\*\*A quick run\*\*" <<< "$(sed -n 3p "$tmp/quick.md")" || fail "the quick chapter does not say at its top that it is a quick run"
sec="$(sed -n '/^## Monte Carlo: guided/,/^## /p' "$tmp/quick.md")"
grep -q "fewer than 100" <<< "$sec" || fail "the 3-case Monte Carlo does not say it is too small for percentiles"
! grep -q "99 % point" <<< "$sec" || fail "the 3-case Monte Carlo quotes a 99 % point"
! grep -q "^- mc_guided.*99 % point" "$tmp/quick.md" || fail "the answer quotes a 99 % point from 3 cases"
# The columns and words the sweeps are getting: read where present, any
# ended_by that is not planned (or a row with a reason) counted as a failure.
mkdir -p "$tmp/future"
cp "$here"/docs/results/*.csv "$tmp/future/"
for f in "$tmp"/future/mc_*.csv; do  # 300 Monte Carlo rows a set are enough to count (and quick)
  awk '/^#/ || n++ < 301' "$f" > "$f.thin" && mv "$f.thin" "$f"
done
"$py" "$here/tests/results_future_columns.py" "$tmp/future"
"$py" "$here/scripts/results.py" --no-figures "$tmp/future" "$here/study/sweeps" "$tmp/future.md" ||
  fail "results.py failed on CSVs with the new columns"
# A fifth of mc_guided's rows were given the failure words (rows 0 and 1 of every 10).
n=$(grep -vc '^#' "$tmp/future/mc_guided.csv"); n=$((n - 1))
ok=$((n - 2 * (n / 10) - (n % 10 > 0) - (n % 10 > 1)))
grep -q "^- mc_guided: $ok of $n cases ended as planned" "$tmp/future.md" ||
  fail "target_unreachable and propellant_exhausted rows are not counted as failures ($ok of $n expected)"
grep -q "^24 cases; ended by: apoapsis 24. 1 did not end as planned" "$tmp/future.md" ||
  fail "a row with a reason is not counted as a failure"
# TSI's cpu_s_min a tenth of its wall_s, 5 % spreads (a 10 % bound): the
# thesis launch's RKF78/TSI ratios (under 1.3 by wall_s in any shipped
# wp.csv) are then all over 1 beyond the bound.
grep -q "^TSI against RKF78: TSI is faster over the matched errors (their median ratio" "$tmp/future.md" ||
  fail "the timing spread columns (cpu_s_min, cpu_s_spread) are not read"
echo "results chapter: docs/results.md reproduced; the quick form says so"
