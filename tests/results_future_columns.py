"""Rewrites copies of the shipped sweep CSVs (in DIR) with the columns and
words the sweeps are getting (docs/sweeps.md): cpu_s_min and cpu_s_spread
in wp.csv (TSI's times a tenth of its wall_s), the failure words target_unreachable and propellant_exhausted
in a fifth of mc_guided.csv, a nominal marker and a reason column in
f1_altitude.csv. tests/results_chapter.sh checks that results.py counts
them.
    results_future_columns.py DIR
"""
import csv, sys, os
d = sys.argv[1]
def rewrite(name, fn, extra):
    p = os.path.join(d, name)
    rows = list(csv.DictReader(l for l in open(p) if not l.startswith("#")))
    cols = list(rows[0].keys()) + [c for c in extra if c not in rows[0]]
    for i, r in enumerate(rows):
        fn(i, r)
    with open(p, "w", newline="") as f:
        w = csv.DictWriter(f, cols)
        w.writeheader()
        w.writerows(rows)
def wp(i, r):
    # TSI ten times faster than its wall_s says, the others as theirs: the
    # verdict turns to "faster" only if results.py reads these columns.
    t = float(r["wall_s"])
    r["cpu_s_min"] = repr(t / 10 if r["method"] == "tsi" else t)
    r["cpu_s_spread"] = "0.05"  # relative: max/min - 1 (docs/sweeps.md)
def mc(i, r):
    if i % 10 == 0:
        r["ended_by"] = "target_unreachable"
    if i % 10 == 1:
        r["ended_by"] = "propellant_exhausted"
def alt(i, r):
    r["nominal"] = "1" if i in (0, 1) else "0"
    r["reason"] = "unconverged" if i == 5 else ""
rewrite("wp.csv", wp, ["cpu_s_min", "cpu_s_spread"])
rewrite("mc_guided.csv", mc, [])
rewrite("f1_altitude.csv", alt, ["nominal", "reason"])
