#!/usr/bin/env python3
"""Writes the study's Results chapter from the sweep CSVs (scripts/study.sh).

    results.py [--quick] [--no-figures] CSVDIR SWEEPDIR MD_PATH

Reads CSVDIR/<name>.csv for every SWEEPDIR/<name>.sweep and writes MD_PATH:
the answer to the thesis's research questions, then one section a sweep
(tables, work-precision fronts and matched-error ratios, Monte Carlo
statistics), and the figures (matplotlib PNGs) in CSVDIR/figures.
--quick says at the top that the CSVs come from a quick run;
--no-figures writes the text only (the same text: the figures' names do
not depend on them being drawn). Every number in MD_PATH comes from the
CSVs; the bootstrap has a fixed seed, so the same CSVs give the same
bytes. Needs numpy, and matplotlib for the figures (Debian's python3-numpy,
python3-matplotlib); the code is in scripts/results/.
"""
import sys

import tool_info  # scripts/tool_info.py: --help, --version

USAGE = "usage: scripts/results.py [--quick] [--no-figures] CSVDIR SWEEPDIR MD_PATH (--help: what it writes)"


def main():
    tool_info.answer_help_version(__doc__)
    args = sys.argv[1:]
    flags = {a for a in args if a.startswith("-")}
    paths = [a for a in args if not a.startswith("-")]
    unknown = flags - {"--quick", "--no-figures"}
    if unknown or len(paths) != 3:
        print("results.py: %s%s" % ("unknown option %s; " % sorted(unknown)[0] if unknown else "", USAGE), file=sys.stderr)
        sys.exit(2)
    try:  # checked here: a clear word instead of a trace
        import numpy  # noqa: F401
        if "--no-figures" not in flags:
            import matplotlib  # noqa: F401
    except ImportError as e:
        sys.exit("results.py: %s (apt-get install python3-numpy python3-matplotlib; run with /usr/bin/python3)" % e)
    from results import chapter, plot
    plot.ENABLED = "--no-figures" not in flags
    chapter.write(*paths, quick="--quick" in flags)


if __name__ == "__main__":
    main()
