#!/usr/bin/env python3
"""Prints a marsim-sweep CSV without its timing columns (wall_s,
case_wall_s; cpu_s_min, cpu_s_spread with --timing interleaved), the only columns that may differ between two runs of one
sweep, and without its '#' lines, the record of its inputs
(docs/sweeps.md).   strip_timing.py FILE.csv"""
import csv
import sys

TIMING = {"wall_s", "case_wall_s", "cpu_s_min", "cpu_s_spread"}
rows = list(csv.reader(line for line in open(sys.argv[1], newline="") if not line.startswith("#")))
keep = [i for i, name in enumerate(rows[0]) if name not in TIMING]
out = csv.writer(sys.stdout, lineterminator="\n")
for r in rows:
    out.writerow([r[i] for i in keep])
