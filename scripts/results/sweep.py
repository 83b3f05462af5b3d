"""One section a parameter sweep (F.1, F.2): its table, its figures (one
claim each) and its sensitivity, the slope of the propellant at the nominal."""
import os

from . import nominal, plot
from .table import ended_words, fmt, method_name, num, planned, words

TITLES = {
    "f1_order": "F.1 Maximum TSI order", "f1_order_benito": "F.1 Maximum TSI order, the Benito MAV",
    "f1_tolerance": "F.1 Integrator tolerance", "f1_tolerance_benito": "F.1 Integrator tolerance, the Benito MAV",
    "f1_prephase": "F.1 RKF initiator (pre-phase)", "f1_prephase_benito": "F.1 RKF initiator (pre-phase), the Benito MAV",
    "f1_atmosphere_fit": "Atmosphere fit: the ln(density) tolerance",
    "f1_rk_knots": "Atmosphere fit: RKF78 stopped at the knots or not", "f1_altitude": "F.1 Launch altitude",
    "f1_site": "F.1 Launch latitude and longitude", "f2_fpa": "F.2 Launch flight-path angle",
    "f2_heading": "F.2 Launch heading", "f2_ground_speed": "F.2 Launch ground speed",
    "f2_thrust_angles": "F.2 Thrust elevation and azimuth", "f2_apoapsis": "F.2 Target apoapsis (re-solved)",
    "f2_inclination": "F.2 Target inclination", "f2_vehicle": "F.2 Thrust and specific impulse",
    "f2_glom": "F.2 Gross lift-off mass, propellant held", "f2_burn_time": "F.2 Burn time, coast to a common altitude",
}
FIGURE_NAMES = {"total_propellant_kg": "propellant", "error_vs_reference_m": "error", "evaluations": "evaluations",
                "steps": "steps", "wall_s": "time"}
COLUMNS = ["ended_by", "apoapsis_km", "inclination_deg", "total_propellant_kg", "d_propellant_kg", "steps", "rejected",
           "event_steps", "evaluations", "error_vs_reference_m", "wall_s"]


def unit(key):
    w = words(key)
    return " " + w[w.index("[") + 1:w.index("]")] if "[" in w else ""


def layout(rows, axes):
    """The x axis and the grouping axis: a named (non-numeric) axis groups
    curves over the tolerance."""
    x = axes[0] if axes else "tolerance"
    group = axes[1] if len(axes) > 1 else None
    if axes and any(num(r[x]) is None for r in rows):
        x, group = "tolerance", axes[0]
    return x, group


def table(rows, axes, noms):
    extra = [c for c in ("reason", "cpu_s_min") if rows and c in rows[0]]
    tol = len({r["tolerance"] for r in rows}) > 1
    hdr = axes + ["method"] + (["tolerance"] if tol else []) + COLUMNS[:1] + extra + COLUMNS[1:]
    out = ["| " + " | ".join(words(h) if h in axes else h for h in hdr) + " |", "|" + "---|" * len(hdr)]
    for r in rows:
        dp = nominal.d_propellant(r, noms) if planned(r) else None
        cells = [r[a] for a in axes] + [method_name(r["method"])] + ([r["tolerance"]] if tol else []) + [r["ended_by"]]
        cells += [fmt(num(r.get(c)), 3) if c == "cpu_s_min" else r.get(c) or "-" for c in extra]
        cells += [fmt(num(r.get(c))) for c in ("apoapsis_km", "inclination_deg", "total_propellant_kg")] + [fmt(dp, 3)]
        cells += [r.get(c) or "-" for c in ("steps", "rejected", "event_steps", "evaluations")]
        cells += [fmt(num(r.get("error_vs_reference_m")), 2), fmt(num(r.get("wall_s")), 2)]
        out.append("| " + " | ".join(cells) + " |")
    return out + [""]


def curves(rows, x, group, what):
    """[(label, pts)] of the planned rows and [(label, pts)] of the others, one
    method (the first) when several methods are swept with a second axis."""
    methods = sorted({r["method"] for r in rows}, key=lambda m: (m != "tsi", m))
    if group and len(methods) > 1:
        methods = methods[:1]
    tols = [None] if x == "tolerance" else sorted({r["tolerance"] for r in rows}, key=float)
    groups = sorted({r[group] for r in rows}, key=lambda v: (num(v) is None, num(v) or 0, v)) if group else [None]
    series, failed = [], {}
    for m in methods:
        for t in tols:
            for g in groups:
                sel = [r for r in rows if r["method"] == m and t in (None, r["tolerance"]) and (g is None or r[group] == g)]
                lab = method_name(m) + (" tol %s" % t if len(tols) > 1 else "") + \
                    (", %s = %s%s" % (words(group).split(" [")[0], g, unit(group)) if group else "")
                series.append((lab, [(num(r[x]), num(r[what])) for r in sel if planned(r)]))
                for r in sel:
                    if not planned(r):
                        failed.setdefault(r["ended_by"], []).append((num(r[x]), num(r[what])))
    return series, [("ended by %s (%d)" % (k, len(v)), v) for k, v in sorted(failed.items())]


def same_along(rows, axes, axis, what="total_propellant_kg"):
    """The largest change of `what` along `axis` with the method, tolerance
    and every other axis fixed."""
    keyed = {}
    for r in rows:
        if planned(r) and num(r.get(what)) is not None:
            k = (r["method"], r["tolerance"]) + tuple(r[a] for a in axes if a != axis)
            keyed.setdefault(k, []).append(num(r[what]))
    return max((max(v) - min(v) for v in keyed.values()), default=0.0)


def method_gap(rows, axes, what="total_propellant_kg"):
    """The largest difference of `what` between two methods at the same case."""
    keyed = {}
    for r in rows:
        if planned(r) and num(r.get(what)) is not None:
            keyed.setdefault((r["tolerance"],) + tuple(r[a] for a in axes), []).append(num(r[what]))
    return max((max(v) - min(v) for v in keyed.values() if len(v) > 1), default=None)


def slope(rows, x, axes, noms, what="total_propellant_kg"):
    """d what / d x at the nominal (TSI's, or the first method's): the
    central difference of the nearest planned neighbours on each side."""
    for (m, t), n in sorted(noms.items(), key=lambda kv: (kv[0][0] != "tsi", kv[0])):
        x0, y0 = num(n.get(x)), num(n.get(what))
        pts = sorted((num(r[x]), num(r[what])) for r in rows if r["method"] == m and r["tolerance"] == t and planned(r)
                     and num(r.get(x)) is not None and num(r.get(what)) is not None
                     and all(r[a] == n[a] for a in axes if a != x))
        lo = [p for p in pts if x0 is not None and p[0] < x0]
        hi = [p for p in pts if x0 is not None and p[0] > x0]
        if y0 is not None and (lo or hi):
            a, b = (lo[-1] if lo else (x0, y0)), (hi[0] if hi else (x0, y0))
            return (b[1] - a[1]) / (b[0] - a[0]), m, x0
    return None, None, None


def figures(name, rows, x, group, axes, figdir, mddir):
    """The propellant against the swept value; for the integrator's own
    settings (F.1 and the fit) the cost too: one figure a claim."""
    top = max((num(r["total_propellant_kg"]) or 0.0 for r in rows), default=0.0)
    out, drop_group = [], group and same_along(rows, axes, group) <= 1e-7 * top
    if drop_group:
        out += ["%s changes the total propellant by at most %s kg at any %s: one curve is drawn." %
                (words(group), fmt(same_along(rows, axes, group), 2), words(x).split(" [")[0]), ""]
        rows = [r for r in rows if r[group] == rows[0][group]]
        group = None
    setting = x.startswith(("integrator.", "atmosphere.")) or x == "tolerance" or \
        (group or "").startswith(("integrator.", "atmosphere."))
    has_error = any(num(r.get("error_vs_reference_m")) for r in rows)
    # The integrator's own settings: accuracy and cost; a flight's inputs: the propellant.
    whats = [("error_vs_reference_m", True), ("evaluations", True)] if setting and has_error else \
        [("evaluations", True)] if setting else [("total_propellant_kg", False)]
    if "order" in x:
        whats += [("steps", True), ("wall_s", True)]
    logx = x == "tolerance" or x == "launch.ground_speed_m_s"
    for what, logy in whats:
        series, failed = curves(rows, x, group, what)
        png = os.path.join(figdir, "%s_%s.png" % (name, FIGURE_NAMES[what]))
        plot.lines(png, TITLES.get(name, name), words(x), words(what), series, failed, logx=logx, logy=logy)
        out += ["![%s against %s](%s)" % (words(what), words(x), os.path.relpath(png, mddir)), ""]
        if failed:
            out += ["Drawn as markers of their own, not joined into the curves: the cases %s." %
                    "; ".join(lab for lab, _ in failed), ""]
    return out


OFF_TARGET = 0.10  # a planned apoapsis more than 10 % off the nominal's: not the nominal's mission


def off_target(rows, axes, noms):
    """Planned cases of a fixed-angle flight whose apoapsis is more than
    OFF_TARGET off the nominal's: with the angles fixed a flight ends at
    whatever apoapsis its burn gives, so the propellant of such a case is
    not that of the nominal's mission. The words, and how many."""
    n = next(iter(sorted(noms.items())), (None, None))[1]
    a0 = num(n.get("apoapsis_km")) if n else None
    if not a0 or (n.get("solved_value") or "").strip():
        return [], 0
    off = sorted((r for r in rows if planned(r) and num(r.get("apoapsis_km")) is not None
                  and abs(num(r["apoapsis_km"]) / a0 - 1) > OFF_TARGET), key=lambda r: num(r["apoapsis_km"]))
    if not off:
        return [], 0
    low = off[0]
    where = ", ".join("%s = %s" % (words(a), low[a]) for a in axes)
    text = ("%d of the cases that ended as planned end at an apoapsis more than %d %% off the nominal's %s km (%s to %s "
            "km): the thrust angles are fixed, so a flight ends at whatever apoapsis its burn gives, and such a case's "
            "propellant is not that of the nominal's mission. The lowest, %s km (%s), burns out at %s km and %s m/s "
            "with a flight-path angle of %s deg: its coast rises %s km more to that apoapsis, where the flight ends as "
            "planned (no fault of the sweep's), and circularising there (%s m/s, %s kg) is no mission either." % (
                len(off), round(100 * OFF_TARGET), fmt(a0), fmt(num(low["apoapsis_km"])), fmt(num(off[-1]["apoapsis_km"])),
                fmt(num(low["apoapsis_km"])), where, fmt(num(low["burnout_altitude_km"])),
                fmt(num(low["burnout_speed_m_s"])), fmt(num(low["burnout_fpa_deg"]), 3),
                fmt(num(low["apoapsis_km"]) - num(low["burnout_altitude_km"]), 3),
                fmt(num(low["circularisation_dv_m_s"])), fmt(num(low["circularisation_propellant_kg"]), 3)))
    return [text, ""], len(off)


def section(name, rows, axes, sweep_path, figdir, mddir):
    """The section's lines and its sensitivity summary."""
    x, group = layout(rows, axes)
    noms, values = nominal.find(rows, axes, sweep_path)
    bad = [r for r in rows if not planned(r)]
    out = ["## %s" % TITLES.get(name, name), "",
           "%d cases; ended by: %s." % (len(rows), ended_words(rows)) +
           (" %d did not end as planned: their propellant is no mission figure (d_propellant is left out)." % len(bad)
            if bad else ""), ""]
    if noms:
        out += ["The nominal case (%s) is the one reference of d_propellant_kg." %
                ", ".join("%s = %s" % (words(a), fmt(values.get(a))) for a in axes if values.get(a) is not None), ""]
    elif axes:
        out += ["No case flies the nominal: d_propellant_kg is not given.", ""]
    gap = method_gap(rows, axes)
    if gap is not None:
        out += ["The methods' total propellant differs by at most %s kg at any case." % fmt(gap, 2), ""]
    off_words, off = off_target(rows, axes, noms)
    out += off_words + figures(name, rows, x, group, axes, figdir, mddir) + table(rows, axes, noms)
    s, m, x0 = slope(rows, x, axes, noms) if x != "tolerance" and noms else (None, None, None)
    ok = [num(r["total_propellant_kg"]) for r in rows if planned(r) and num(r.get("total_propellant_kg")) is not None]
    return out, {"name": name, "axis": x, "slope": s, "method": m, "x0": x0, "failed": len(bad), "cases": len(rows),
                 "range": (min(ok), max(ok)) if ok else None, "ended": ended_words(bad) if bad else "", "off_target": off}
