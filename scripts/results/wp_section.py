"""A work-precision sweep's section: the two diagrams (time, evaluations),
the fronts, and TSI's cost ratio at matched error against each other curve."""
import os

from . import plot, wp
from .table import ended_words, fmt, num, words

TITLES = {
    "wp": "the thesis launch (lift-off from rest), the Woolley MAV",
    "wp_60ms": "launched at 60 m/s ground speed, the Woolley MAV",
    "wp_benito": "the thesis launch, the Benito MAV",
    "wp_step_rules": "the two TSI step rules, the thesis launch",
}


def diagrams(name, rows, figdir, mddir):
    out = []
    for cost, xlabel in (("time", words("wall_s")), ("evaluations", words("evaluations"))):
        curves = [(lab, [p[:2] for p in f], [p[:2] for p in d]) for lab, (f, d) in sorted(wp.fronts(rows, cost).items())]
        png = os.path.join(figdir, "%s_wp_%s.png" % (name, cost))
        plot.work_precision(png, "Work-precision, %s" % TITLES.get(name, name), xlabel, curves)
        out += ["![work-precision against %s](%s)" % (cost, os.path.relpath(png, mddir)), ""]
    return out


def front_table(rows):
    out = ["| curve | cases ended as planned | on the time front | dominated | smallest error [m] | at time [s] |",
           "|---|---|---|---|---|---|"]
    for lab, (front, dominated) in sorted(wp.fronts(rows, "time").items()):
        best = min(front + dominated, key=lambda p: p[1]) if front else None
        out.append("| %s | %d | %d | %d | %s | %s |" % (lab, len(front) + len(dominated), len(front), len(dominated),
                                                        fmt(best[1], 3) if best else "-", fmt(best[0], 3) if best else "-"))
    return out + [""]


def case_table(rows):
    """Every case: which points the fronts keep is read off here."""
    front = {id(p[2]) for f, _ in wp.fronts(rows, "time").values() for p in f}
    out = ["| curve | tolerance | ended_by | error [m] | time [s] | on the time front | evaluations | steps | rejected |",
           "|---|---|---|---|---|---|---|---|---|"]
    for r in sorted(rows, key=lambda r: (wp.curve_label(r), -float(r["tolerance"]))):
        out.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            wp.curve_label(r), r["tolerance"], r["ended_by"], fmt(num(r.get("error_vs_reference_m")), 3),
            fmt(wp.time_of(r), 3), "yes" if id(r) in front else "no", r.get("evaluations") or "-", r.get("steps") or "-",
            r.get("rejected") or "-"))
    return out + [""]


def compare(rows, base, other, noise):
    """TSI (base) against other: the matched rows, the verdicts in time and in
    evaluations."""
    ft, fe = wp.fronts(rows, "time"), wp.fronts(rows, "evaluations")
    mt = wp.matched(ft[base][0], ft[other][0])
    me = wp.matched(fe[base][0], fe[other][0])
    band = lambda m: wp.ratio_band(m[4], noise)
    # Where both reach: from FLOOR_FACTOR x the higher floor to the lower of
    # the two largest errors (every planned case: no timing decides it).
    errs = [[p[1] for p in f + d] for f, d in (ft[base], ft[other])]
    overlap = (wp.FLOOR_FACTOR * max(min(e) for e in errs), min(max(e) for e in errs)) if all(errs) else None
    return {"time": mt, "evaluations": me, "band": band, "overlap": overlap,
            "verdict": wp.verdict(mt, band), "verdict_evaluations": wp.verdict(me, lambda m: 0.0, "cheaper", "dearer", by_median=False)}


def section(name, rows, figdir, mddir, noise):
    out = ["## Work-precision, %s" % TITLES.get(name, name), "",
           "%d cases; ended by: %s. Error: the position at the coast end against the float128 reference run; "
           "cost: the CPU time of one flight (the fastest of its timing runs), and the function evaluations. "
           "Each curve's Pareto front is drawn as a line; a point that another point of the same curve beats in "
           "both cost and error is dominated (an open circle) and plays no part in the ratios." %
           (len(rows), ended_words(rows)), ""]
    out += diagrams(name, rows, figdir, mddir) + front_table(rows)
    labels = sorted(wp.fronts(rows, "time"))
    base = [lab for lab in labels if lab.startswith("TSI")][:1]
    results = {}
    for other in labels:
        if not base or other == base[0]:
            continue
        c = compare(rows, base[0], other, noise)
        results[other] = c
        out += ["%s against %s: %s in time; %s in evaluations." % (base[0], other, c["verdict"], c["verdict_evaluations"]), ""]
        if c["time"]:
            out += ["| error [m] | %s time [s] | %s time [s] | time ratio %s/%s | its band |" %
                    (base[0], other, other, base[0]), "|---|---|---|---|---|"]
            out += ["| %s | %s | %s | %s | %s to %s |" % (fmt(e, 3), fmt(a, 3), fmt(b, 3), fmt(q, 3),
                                                          fmt(q / (1 + c["band"](m)), 3), fmt(q * (1 + c["band"](m)), 3))
                    for m in c["time"] for e, a, b, q, _ in [m]]
            out += [""]
    return out + ["Every case:", ""] + case_table(rows), (base[0] if base else None), results
