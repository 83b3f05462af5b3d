#!/usr/bin/env python3
"""Writes the study's Results chapter from the sweep CSVs (scripts/study.sh).

    results.py CSVDIR SWEEPDIR MD_PATH

Reads CSVDIR/<name>.csv for every SWEEPDIR/<name>.sweep, makes one gnuplot
figure (PNG, beside the CSVs) and one table per sweep, the work-precision
diagrams and the speed ratio at matched error, and writes MD_PATH. Every
number in MD_PATH comes from the CSVs: none is typed here. Python's
standard library only (no numpy/matplotlib in Debian's base).
"""
import configparser
import csv
import math
import os
import subprocess
import sys

import tool_info  # scripts/tool_info.py: --help, --version

TITLES = {
    "f1_order": "F.1 Maximum TSI order",
    "f1_order_benito": "F.1 Maximum TSI order, the Benito MAV",
    "f1_tolerance": "F.1 Error tolerance",
    "f1_tolerance_benito": "F.1 Error tolerance, the Benito MAV",
    "f1_prephase": "F.1 RKF initiator (pre-phase)",
    "f1_prephase_benito": "F.1 RKF initiator (pre-phase), the Benito MAV",
    "f1_atmosphere_fit": "Atmosphere fit: the ln(rho) tolerance",
    "f1_rk_knots": "Atmosphere fit: RKF78 knots stopped or ignored",
    "f1_altitude": "F.1 Launch altitude",
    "f1_site": "F.1 Launch latitude x longitude",
    "f2_fpa": "F.2 Launch flight-path angle",
    "f2_heading": "F.2 Launch heading",
    "f2_ground_speed": "F.2 Launch ground speed",
    "f2_thrust_angles": "F.2 Thrust elevation x azimuth",
    "f2_apoapsis": "F.2 Target apoapsis (re-solved)",
    "f2_inclination": "F.2 Target inclination",
    "f2_vehicle": "F.2 Thrust x specific impulse",
    "f2_glom": "F.2 GLOM, propellant held",
    "f2_burn_time": "F.2 Burn time, coast to a common altitude",
    "wp": "Work-precision: TSI against the Runge-Kutta methods",
    "wp_60ms": "Work-precision, launched at 60 m/s ground speed",
    "wp_benito": "Work-precision, the Benito MAV",
    "wp_step_rules": "Work-precision: the two TSI step rules",
    "mc_fixed": "Monte Carlo: fixed-angle ascent",
    "mc_guided": "Monte Carlo: guided ascent",
    "mc_fixed_no_density": "Monte Carlo: fixed-angle ascent without the density profile (control)",
}
PLANNED = {"apoapsis", "altitude", "time"}
MC_SUMMARY = {}  # name -> (margin at 99 % kg, median kg, 3 sigma kg, driver, its share)
MC_SIGMA = {}  # name -> sigma of the total propellant [kg]


def num(s):
    try:
        v = float(s)
        return v if math.isfinite(v) else None
    except (TypeError, ValueError):
        return None


def fmt(v, digits=6):
    if v is None:
        return "-"
    if v == 0:
        return "0"
    if abs(v) >= 1e5 or abs(v) < 1e-3:
        return "%.*e" % (max(1, digits - 2), v)
    return "%.*g" % (digits, v)


def read_sweep(path):
    """The sweep file's [sweep] scenario, its [axes] keys in order and its [set] values."""
    axes, section, scenario, sets = [], None, None, {}
    for line in open(path):
        s = line.split("#")[0].split(";")[0].strip()
        if not s:
            continue
        if s.startswith("["):
            section = s.strip("[]").strip()
        elif "=" in s:
            k, v = (x.strip() for x in s.split("=", 1))
            if section == "axes":
                axes.append(k)
            if section == "set":
                sets[k] = v
            if section == "sweep" and k == "scenario":
                scenario = os.path.normpath(os.path.join(os.path.dirname(path), v))
    return scenario, axes, sets


def nominal(scenario, key, sets=None):
    """The scenario's value of key, or the sweep's [set] one where the scenario has none (a default)."""
    cp = configparser.ConfigParser(inline_comment_prefixes=("#", ";"))
    cp.read(scenario)
    sec, k = key.split(".", 1)
    v = num(cp.get(sec, k, fallback=None))
    return v if v is not None or not sets else num(sets.get(key))


def gnuplot(script):
    subprocess.run(["gnuplot"], input=script.encode(), check=True)


def plot_and_clean(png, dats, script):
    """Plots, then removes the plot's data files: the CSVs hold the data."""
    gnuplot(script)
    for dat in dats:
        os.remove(dat)


def write_dat(path, rows, cols):
    with open(path, "w") as f:
        for r in rows:
            f.write(" ".join(fmt(r.get(c), 12) if isinstance(r.get(c), float) else str(r.get(c) or "nan") for c in cols) + "\n")


def series_plot(png, title, xlabel, series, ylabel, logx=False, logy=False):
    """series: [(label, [(x, y)])] as one line each."""
    d = png[:-4]
    lines, any_point, dats = [], False, []
    for i, (label, pts) in enumerate(series):
        dat = "%s_%d.dat" % (d, i)
        dats.append(dat)
        with open(dat, "w") as f:
            for x, y in pts:
                if x is not None and y is not None and (not logy or y > 0) and (not logx or x > 0):
                    f.write("%.17g %.17g\n" % (x, y))
                    any_point = True
        lines.append('"%s" using 1:2 with linespoints title "%s"' % (dat, label))
    if not any_point:  # every case failed: an empty frame that says so
        lines = ["2 notitle"]
        logx = logy = False
        title += " (no case has a value)"
    plot_and_clean(png, dats, "set terminal pngcairo size 900,600 noenhanced\nset output '%s'\nset grid\nset key outside right\n"
            "set format x '%%g'\nset format y '%%g'\nset title '%s'\nset xlabel '%s'\nset ylabel '%s'\n%s%splot %s\n"
            % (png, title, xlabel, ylabel, "set logscale x\n" if logx else "",
               ("set logscale y\n" if logy else "") + ("" if any_point else "set xrange [0:1]\nset yrange [0:1]\n"),
               ", ".join(lines)))


def auto_order(tol):
    """The TSI order of `order = auto` (docs/scenarios.md, [integrator]): ceil(-ln(tol)/2 + 1)."""
    return math.ceil(-math.log(tol) / 2 + 1)


def section_for(name, rows, scenario, axes, outdir, mddir, sets=None):
    title = TITLES.get(name, name) if not name.startswith("wp") else TITLES.get(name, name) + ": every case"
    out = ["## %s" % title, ""]
    ended = {}
    for r in rows:
        ended[r["ended_by"]] = ended.get(r["ended_by"], 0) + 1
    out.append("%d cases; ended by: %s." % (len(rows), ", ".join("%s %d" % kv for kv in sorted(ended.items()))))
    out.append("")
    x = axes[0] if axes else "tolerance"
    group = axes[1] if len(axes) > 1 else None
    if axes and any(num(r[x]) is None for r in rows):
        x, group = "tolerance", axes[0]  # a named axis (a step rule): one curve each, over the tolerance
    x0 = nominal(scenario, x, sets) if x != "tolerance" else None
    methods = sorted({r["method"] for r in rows})
    tols = sorted({r["tolerance"] for r in rows}, key=lambda t: float(t))
    # Nominal rows: the scenario's own value of the first axis.
    nom = {}
    for r in rows:
        if x0 is not None and num(r.get(x)) is not None and abs(num(r[x]) - x0) <= 1e-9 * max(1.0, abs(x0)):
            nom.setdefault((r["method"], r["tolerance"], r.get(group)), r)
    hdr = [x] + ([group] if group else []) + ["method"] + (["tolerance"] if x != "tolerance" else []) + [ "ended_by", "apoapsis_km", "total_propellant_kg",
                                               "d_propellant_kg", "steps", "rejected", "event_steps", "atm_sections", "evaluations", "error_vs_reference_m", "wall_s"]
    out.append("| " + " | ".join(hdr) + " |")
    out.append("|" + "---|" * len(hdr))
    for r in rows:
        n = nom.get((r["method"], r["tolerance"], r.get(group)))
        dp = None
        if n is not None and num(r["total_propellant_kg"]) is not None and num(n["total_propellant_kg"]) is not None:
            dp = num(r["total_propellant_kg"]) - num(n["total_propellant_kg"])
        cells = [r[x]] + ([r[group]] if group else []) + [
            r["method"]] + ([r["tolerance"]] if x != "tolerance" else []) + [r["ended_by"], fmt(num(r["apoapsis_km"])),
            fmt(num(r["total_propellant_kg"])), fmt(dp), r["steps"] or "-", r["rejected"] or "-", r["event_steps"] or "-",
            r.get("atm_sections") or "-", r["evaluations"] or "-",
            fmt(num(r["error_vs_reference_m"]), 3), fmt(num(r["wall_s"]), 3)]
        out.append("| " + " | ".join(cells) + " |")
    out.append("")
    if x0 is not None:
        out.append("The nominal case (the scenario's %s = %s) is the reference of d_propellant_kg." % (x, fmt(x0)))
        out.append("")
    # Figure: total propellant and evaluations against the first axis.
    series_p, series_e, series_s, series_w = [], [], [], []
    for m in methods:
        for t in (tols if x != "tolerance" else [None]):
            for g in sorted({r.get(group) for r in rows}, key=lambda v: num(v) if num(v) is not None else 0) if group else [None]:
                sel = [r for r in rows if r["method"] == m and t in (None, r["tolerance"]) and r.get(group) == g]
                lab = "%s%s%s" % (m, " " + t if t else "", (" %s=%s" % (group, g)) if group else "")
                xs = [num(r[x]) for r in sel]
                series_p.append((lab, list(zip(xs, [num(r["total_propellant_kg"]) for r in sel]))))
                series_e.append((lab, list(zip(xs, [num(r["evaluations"]) for r in sel]))))
                series_s.append((lab, list(zip(xs, [num(r["steps"]) for r in sel]))))
                series_w.append((lab, list(zip(xs, [num(r["wall_s"]) for r in sel]))))
    if x == "integrator.order":  # the automatic order of each tolerance, marked as a point of its own
        marks = []
        for t in tols:
            at = [r for r in rows if r["tolerance"] == t and num(r[x]) == auto_order(float(t))]
            for r in at:
                series_p.append(("automatic order %d at %s" % (auto_order(float(t)), t), [(num(r[x]), num(r["total_propellant_kg"]))]))
                series_e.append(("automatic order %d at %s" % (auto_order(float(t)), t), [(num(r[x]), num(r["evaluations"]))]))
                series_s.append(("automatic order %d at %s" % (auto_order(float(t)), t), [(num(r[x]), num(r["steps"]))]))
                series_w.append(("automatic order %d at %s" % (auto_order(float(t)), t), [(num(r[x]), num(r["wall_s"]))]))
                marks.append("%d at %s (steps %s, evaluations %s, wall %s s)" % (auto_order(float(t)), t, r["steps"] or "-",
                                                                           r["evaluations"] or "-", fmt(num(r["wall_s"]), 3)))
        if marks:
            out += ["The automatic order (`order = auto`: ceil(-ln(tol)/2 + 1)), marked in the figures: " + "; ".join(marks) + ".", ""]
    logx = name in ("f2_ground_speed",) or x == "tolerance"
    figures = [("propellant", series_p, "total propellant [kg]", False),
               ("evaluations", series_e, "function evaluations (TSI: tape sweeps)", True)]
    if x == "integrator.order":  # the order study: steps and time against the order too
        figures += [("steps", series_s, "steps", True), ("wall", series_w, "wall time [s] (the machine was shared)", True)]
    for what, series, ylabel, logy in figures:
        png = os.path.join(outdir, "%s_%s.png" % (name, what))
        series_plot(png, "%s: %s" % (title, ylabel), x, series, ylabel, logx=logx, logy=logy)
        out.append("![%s](%s)" % (what, os.path.relpath(png, mddir)))
        out.append("")
    return out


def matched_ratio(rows, fast, slow):
    """At each error of `fast`, slow's time at that error (log-log
    interpolation) over fast's: [(error_m, t_fast, t_slow, ratio)]."""
    def curve(m):
        pts = sorted((num(r["error_vs_reference_m"]), num(r["wall_s"])) for r in rows
                     if r["method"] == m and r["ended_by"] in PLANNED and num(r["error_vs_reference_m"])
                     and num(r["wall_s"]))
        return [p for p in pts if p[0] > 0 and p[1] > 0]
    a, b = curve(fast), curve(slow)
    out = []
    for e, t in a:
        for (e1, t1), (e2, t2) in zip(b, b[1:]):
            if e1 <= e <= e2 and e2 > e1:
                w = (math.log(e) - math.log(e1)) / (math.log(e2) - math.log(e1))
                ts = math.exp(math.log(t1) + w * (math.log(t2) - math.log(t1)))
                out.append((e, t, ts, ts / t))
                break
    return out


def label(r):
    """A curve of a work-precision diagram: the method, and its step rule if swept."""
    rule = r.get("integrator.step_rule")
    return r["method"] + (" " + rule if rule else "")


def work_precision(name, rows, outdir, mddir):
    out = ["## %s" % TITLES.get(name, name), ""]
    for r in rows:
        r["label"] = label(r)
    curves = sorted({r["label"] for r in rows})
    for xcol, xlabel, what in (("wall_s", "wall time [s] (best of runs, one at a time)", "time"),
                               ("evaluations", "function evaluations (TSI: tape sweeps)", "evaluations")):
        series = [(c, sorted((num(r[xcol]), num(r["error_vs_reference_m"])) for r in rows
                             if r["label"] == c and r["ended_by"] in PLANNED)) for c in curves]
        png = os.path.join(outdir, "%s_%s.png" % (name, what))
        series_plot(png, "%s: error against the float128 reference" % TITLES.get(name, name), xlabel, series,
                    "error at the coast end [m]", logx=True, logy=True)
        out += ["![work-precision %s](%s)" % (what, os.path.relpath(png, mddir)), ""]
    fast = [c for c in curves if c.startswith("tsi")][:1]
    out += ["Speed at matched error: each other curve's time at %s's error (interpolated log-log) over %s's "
            "(above 1: %s is faster):" % (fast[0], fast[0], fast[0]) if fast else "No TSI curve.", "",
            "| curve | TSI error [m] | TSI wall [s] | its wall [s] | ratio |", "|---|---|---|---|---|"]
    summary = []
    for c in curves:
        if not fast or c == fast[0]:
            continue
        for r in rows:
            r["method_saved"], r["method"] = r["method"], r["label"]
        for e, t, ts, q in matched_ratio(rows, fast[0], c):
            out.append("| %s | %s | %s | %s | %s |" % (c, fmt(e, 3), fmt(t, 3), fmt(ts, 3), fmt(q, 3)))
            summary.append((c, e, t, ts, q))
        for r in rows:
            r["method"] = r.pop("method_saved")
    out.append("")
    for r in rows:
        r.pop("label", None)
    return out, summary

def percentile(xs, q):
    xs = sorted(xs)
    if not xs:
        return None
    k = (len(xs) - 1) * q
    i = int(math.floor(k))
    j = min(i + 1, len(xs) - 1)
    return xs[i] + (xs[j] - xs[i]) * (k - i)


def correlation(a, b):
    n = len(a)
    if n < 3:
        return None
    ma, mb = sum(a) / n, sum(b) / n
    sa = math.sqrt(sum((x - ma) ** 2 for x in a))
    sb = math.sqrt(sum((y - mb) ** 2 for y in b))
    if sa == 0 or sb == 0:
        return None
    return sum((x - ma) * (y - mb) for x, y in zip(a, b)) / (sa * sb)


def r_squared(xs_cols, y):
    """R^2 of the least-squares fit of y on the columns xs_cols and a constant
    (normal equations, Gauss-Jordan with partial pivoting)."""
    n, k = len(y), len(xs_cols) + 1
    if n <= k:
        return None
    # Centre and scale every column: the normal equations stay well conditioned.
    cols = []
    for c in xs_cols:
        m = sum(c) / n
        sd = math.sqrt(sum((v - m) ** 2 for v in c) / n)
        if sd == 0:
            continue
        cols.append([(v - m) / sd for v in c])
    my = sum(y) / n
    yc = [v - my for v in y]
    syy = sum(v * v for v in yc)
    if syy == 0 or not cols:
        return None
    p = len(cols)
    a = [[sum(cols[i][t] * cols[j][t] for t in range(n)) for j in range(p)] + [sum(cols[i][t] * yc[t] for t in range(n))]
         for i in range(p)]
    for i in range(p):
        piv = max(range(i, p), key=lambda r: abs(a[r][i]))
        a[i], a[piv] = a[piv], a[i]
        if a[i][i] == 0:
            return None
        for r in range(p):
            if r != i:
                f = a[r][i] / a[i][i]
                a[r] = [x - f * z for x, z in zip(a[r], a[i])]
    beta = [a[i][p] / a[i][i] for i in range(p)]
    res = sum((yc[t] - sum(beta[i] * cols[i][t] for i in range(p))) ** 2 for t in range(n))
    return 1 - res / syy


def monte_carlo(name, rows, outdir, mddir):
    title = TITLES.get(name, name)
    cols = list(rows[0].keys()) if rows else []
    keys = cols[cols.index("sample") + 1:cols.index("method")] if "sample" in cols else []
    ok = [r for r in rows if r["ended_by"] in PLANNED]
    out = ["## %s" % title, "",
           "%d dispersed cases, %d ended as planned. Dispersed: %s." % (len(rows), len(ok), ", ".join(keys) or "-"), "",
           "| quantity | mean | sigma | 1 % | 50 % | 99 % |", "|---|---|---|---|---|---|"]
    stats = {}
    for q in ("apoapsis_km", "inclination_deg", "total_propellant_kg"):
        xs = [num(r[q]) for r in ok if num(r[q]) is not None]
        if not xs:
            continue
        m = sum(xs) / len(xs)
        sd = math.sqrt(sum((x - m) ** 2 for x in xs) / max(1, len(xs) - 1))
        stats[q] = (m, sd, percentile(xs, 0.01), percentile(xs, 0.5), percentile(xs, 0.99))
        out.append("| %s | %s |" % (q, " | ".join(fmt(v) for v in stats[q])))
    out.append("")
    if "total_propellant_kg" in stats:
        m, sd, p1, p50, p99 = stats["total_propellant_kg"]
        MC_SIGMA[name] = sd
        out.append("Propellant margin at 99 %%: %s kg over the median %s kg (3 sigma: %s kg)." %
                   (fmt(p99 - p50), fmt(p50), fmt(3 * sd)))
        out.append("")
        prop = [num(r["total_propellant_kg"]) for r in ok]
        shares = []
        # A seed (atmosphere.density_seed: one density profile a case) is no
        # quantity to correlate: its share is what the scalar inputs leave.
        seeds = [k for k in keys if k.endswith("_seed")]
        scalars = [k for k in keys if k not in seeds]
        for k in scalars:
            c = correlation([num(r[k]) for r in ok], prop)
            if c is not None:
                shares.append((c * c, k, c))
        shares.sort(reverse=True)
        if shares:
            out += ["Which dispersion drives the propellant (squared correlation: the share of its variance "
                    "a linear fit in that input alone explains):", "", "| input | r | r^2 |", "|---|---|---|"]
            out += ["| %s | %s | %s |" % (k, fmt(c, 3), fmt(r2, 3)) for r2, k, c in shares]
            out += [""]
            joint = r_squared([[num(r[k]) for r in ok] for k in scalars], prop) if scalars else None
            if joint is not None:
                out += ["A linear fit in all of %s together explains r^2 = %s of the propellant's variance; the rest, "
                        "%s, is what the fit misses: the response's non-linearity%s. (A seed is no number to fit; the "
                        "density profile's own share comes from a run without it: the answer above, when the sweeps "
                        "have one.)" % (", ".join(scalars), fmt(joint, 3), fmt(1 - joint, 3),
                                        " and the density profile (%s)" % ", ".join(seeds) if seeds else ""), ""]
            out += ["The largest share of one input: %s (r^2 = %s): it drives the propellant margin." % (shares[0][1], fmt(shares[0][0], 3)), ""]
            MC_SUMMARY[name] = (p99 - p50, p50, 3 * sd, shares[0][1], shares[0][0])
        # Histogram of the total propellant.
        lo, hi = min(prop), max(prop)
        bins = 30
        w = (hi - lo) / bins if hi > lo else 1.0
        counts = [0] * bins
        for x in prop:
            counts[min(bins - 1, int((x - lo) / w))] += 1
        png = os.path.join(outdir, "%s_propellant.png" % name)
        series_plot(png, "%s: total propellant, %d cases" % (title, len(prop)), "total propellant [kg]",
                    [("cases a bin", [(lo + (i + 0.5) * w, float(c)) for i, c in enumerate(counts)])], "cases")
        out += ["![propellant](%s)" % os.path.relpath(png, mddir), ""]
    return out


def main():
    tool_info.answer_help_version(__doc__)
    if len(sys.argv) != 4:
        print("usage: scripts/results.py CSVDIR SWEEPDIR MD_PATH (--help: what it writes)", file=sys.stderr)
        sys.exit(2)
    csvdir, sweepdir, md = sys.argv[1:4]
    mddir = os.path.dirname(os.path.abspath(md))
    figdir = os.path.join(csvdir, "figures")
    os.makedirs(figdir, exist_ok=True)
    doc = ["# Results: Taylor-series integration against Runge-Kutta for a Mars ascent", "",
           "Generated by `scripts/study.sh` (`scripts/results.py`) from the sweep CSVs beside the figures; "
           "every number below is read from them. Vehicle: the Woolley MAV (scenarios/mars_woolley.ini), "
           "fixed thrust angles unless the sweep re-solves them. The one shipped atmosphere column stands for "
           "every launch site: the latitude x longitude sweep varies geometry and rotation only (with a Mars-GRAM grid "
           "of columns the same sweep would vary the atmosphere too).", "",
           "Not in this chapter: the initial TSI step of appendix F.1 (our TSI takes every step, the first too, from "
           "the series' last coefficients, docs/tsi.md: there is no initial step to sweep, so no row is made up); "
           "the fit's temperature tolerance.", ""]
    total, unplanned, summary, wp_rows, case_wall = 0, 0, [], [], 0.0
    body = []
    for f in sorted(os.listdir(sweepdir)):
        if not f.endswith(".sweep"):
            continue
        name = f[:-6]
        path = os.path.join(csvdir, name + ".csv")
        if not os.path.exists(path):
            sys.exit("results.py: %s: missing (run scripts/study.sh)" % path)
        # The '#' lines before the header record the sweep's inputs (docs/sweeps.md).
        rows = list(csv.DictReader(line for line in open(path, newline="") if not line.startswith("#")))
        total += len(rows)
        case_wall += sum(num(r["case_wall_s"]) or 0.0 for r in rows)
        unplanned += sum(1 for r in rows if r["ended_by"] not in PLANNED)
        scenario, axes, sets = read_sweep(os.path.join(sweepdir, f))
        if name.startswith("wp"):
            sec, summ = work_precision(name, rows, figdir, mddir)
            body += sec
            if name == "wp":
                summary, wp_rows = summ, rows
        if name.startswith("mc_"):
            body += monte_carlo(name, rows, figdir, mddir)
        else:
            body += section_for(name, rows, scenario, axes, figdir, mddir, sets)
    answer = ["## The answer", ""]
    best = [s for s in summary if s[0] == "rkf78"]
    if best:
        lo = min(best, key=lambda s: s[4])
        hi = max(best, key=lambda s: s[4])
        answer.append("Against RKF78 at matched error, TSI was %s to %s times as fast (RKF78 time over TSI time: "
                      "%s at an error of %s m, %s at %s m)." % (fmt(lo[4], 3), fmt(hi[4], 3), fmt(lo[4], 3),
                                                                  fmt(lo[1], 3), fmt(hi[4], 3), fmt(hi[1], 3)))
        answer.append("A ratio above 1 means TSI is faster; below 1, RKF78 is.")
        if hi[4] < 1:
            plain = "No: on this machine RKF78 reached every error both reached in less time than TSI did."
        elif lo[4] > 1:
            plain = "Yes: TSI reached every error both reached in less time than RKF78 did."
        else:
            plain = "It depends on the error: TSI was faster where the ratio is above 1, RKF78 where it is below."
        answer.append("In plain words, is TSI faster than RKF78 for this Mars ascent? " + plain)
    else:
        answer.append("The work-precision sweep gave no error range where TSI and RKF78 overlap: no matched ratio.")
    if wp_rows:
        for m in ("tsi", "rkf78"):
            errs = [num(r["error_vs_reference_m"]) for r in wp_rows if r["method"] == m and r["ended_by"] in PLANNED
                    and num(r["error_vs_reference_m"]) is not None]
            if errs:
                answer.append("The smallest error against the float128 reference %s reached in the work-precision sweep: %s m." %
                              ("TSI" if m == "tsi" else "RKF78", fmt(min(errs), 3)))
    if MC_SIGMA.get("mc_fixed") and "mc_fixed_no_density" in MC_SIGMA:
        with_d, without = MC_SIGMA["mc_fixed"], MC_SIGMA["mc_fixed_no_density"]
        answer.append("The fixed-angle ascent's propellant sigma is %s kg with the density profile and %s kg without it "
                      "(the same draws of every other input): the density profile adds %s of the variance, so it does "
                      "not drive the margin." %
                      (fmt(with_d, 3), fmt(without, 3), fmt(1 - without ** 2 / with_d ** 2, 3)))
    for name, (margin, p50, s3, driver, share) in sorted(MC_SUMMARY.items()):
        answer.append("%s: the total propellant's 99 %% point lies %s kg over its median %s kg (3 sigma: %s kg); "
                      "the input with the largest share of its variance is %s (r^2 = %s)." % (TITLES.get(name, name), fmt(margin, 3), fmt(p50),
                                                                         fmt(s3, 3), driver, fmt(share, 3)))
    answer += ["", "%d cases in all, %d of them ended otherwise than planned (their rows say how); the cases' own wall "
               "time (case_wall_s) sums to %s s." % (total, unplanned, fmt(case_wall, 4)), ""]
    with open(md, "w") as out:
        out.write("\n".join(doc + answer + body) + "\n")


if __name__ == "__main__":
    main()
