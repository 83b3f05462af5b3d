"""Monte Carlo as mission analysis: the success probability with its Wilson
interval, the statistics of the successes only, the 99 % point with its
bootstrap interval and its convergence against N, the variance shares. A
fixed-angle set flies open loop: it is reported as the dispersion of the
apoapsis and the burn-out state, not as a propellant margin."""
import os

import numpy as np

from . import nominal, plot, stats
from .table import ended_words, fmt, num, planned, words

TITLES = {"mc_fixed": "Monte Carlo: fixed-angle (open-loop) ascent", "mc_guided": "Monte Carlo: guided ascent",
          "mc_fixed_no_density": "Monte Carlo: fixed-angle ascent without the density profile (control)"}
OPEN_LOOP = ("apoapsis_km", "inclination_deg", "burnout_altitude_km", "burnout_speed_m_s", "burnout_fpa_deg")


def inputs(rows, cols):
    return cols[cols.index("sample") + 1:cols.index("method")] if "sample" in cols and "method" in cols else []


def success(rows):
    ok = sum(1 for r in rows if planned(r))
    lo, hi = stats.wilson(ok, len(rows))
    return ["%d cases: %d ended as planned, %d did not (%s). Success probability %s, 95 %% Wilson interval %s to %s." %
            (len(rows), ok, len(rows) - ok, ended_words([r for r in rows if not planned(r)]) or "none",
             fmt(ok / len(rows) if rows else None, 4), fmt(lo, 4), fmt(hi, 4)), ""]


def spread_table(ok, quantities):
    if len(ok) < stats.MIN_CASES:
        return ["%d successes: fewer than %d, so no percentile is quoted; the range only." % (len(ok), stats.MIN_CASES), "",
                "| quantity | smallest | largest |", "|---|---|---|"] + \
               ["| %s | %s | %s |" % (words(q), fmt(min(v)), fmt(max(v))) for q in quantities
                for v in [[num(r[q]) for r in ok if num(r.get(q)) is not None]] if v] + [""]
    out = ["| quantity (successes only) | mean | standard deviation | 1 % | median | 99 % | 99 % point, 95 % interval |",
           "|---|---|---|---|---|---|---|"]
    for q in quantities:
        v = [num(r[q]) for r in ok if num(r.get(q)) is not None]
        if len(v) >= stats.MIN_CASES:
            lo, hi = stats.percentile_ci(v, 99)
            out.append("| %s | %s | %s | %s | %s | %s | %s to %s |" % (
                words(q), fmt(float(np.mean(v))), fmt(float(np.std(v, ddof=1)), 3), fmt(stats.percentile(v, 1)),
                fmt(stats.percentile(v, 50)), fmt(stats.percentile(v, 99)), fmt(lo), fmt(hi)))
    return out + [""]


def shares(ok, keys, q):
    """Each scalar input's r^2 with q (and its bootstrap interval), and all together."""
    y = [num(r[q]) for r in ok]
    scalars = [k for k in keys if not k.endswith("_seed")]
    rows = []
    for k in scalars:
        x = [num(r[k]) for r in ok]
        c = stats.correlation(x, y)
        if c is not None:
            rows.append((c * c, k, c, stats.share_ci(x, y)))
    rows.sort(key=lambda t: (-t[0], t[1]))
    out = ["Which input drives the %s (r^2: the share of its variance a straight line in that input alone explains):" %
           words(q).split(" [")[0], "", "| input | r | r^2 | r^2, 95 % interval |", "|---|---|---|---|"]
    out += ["| %s | %s | %s | %s to %s |" % (words(k), fmt(c, 3), fmt(r2, 3), fmt(ci[0], 3), fmt(ci[1], 3))
            for r2, k, c, ci in rows]
    joint = stats.joint_r2([[num(r[k]) for r in ok] for k in scalars], y) if scalars else None
    out += ["", "A linear fit in all of them together explains r^2 = %s; the rest is the response's non-linearity%s." %
            (fmt(joint, 3), " and the density profile (a seed is no number to fit)" if len(scalars) < len(keys) else ""), ""]
    return out, rows


def convergence(name, ok, q, figdir, mddir):
    v = [num(r[q]) for r in ok]
    ns = sorted({int(n) for n in np.geomspace(stats.MIN_CASES, len(v), 8)})
    est, lows, highs = [], [], []
    for n in ns:
        est.append(stats.percentile(v[:n], 99))
        lo, hi = stats.percentile_ci(v[:n], 99)
        lows.append(lo)
        highs.append(hi)
    png = os.path.join(figdir, "%s_p99_convergence.png" % name)
    plot.convergence(png, "%s: the 99 %% point against N" % TITLES.get(name, name), "99 % point of the " + words(q),
                     ns, est, lows, highs)
    return ["![the 99 %% point against the number of cases](%s)" % os.path.relpath(png, mddir), "",
            "The 99 %% point from the first N successes (N = %s): %s." % (
                ", ".join(str(n) for n in ns), ", ".join("%s [%s, %s]" % (fmt(e), fmt(a), fmt(b))
                                                         for e, a, b in zip(est, lows, highs))), ""]


def nominal_load_kg(sweep_path):
    """The scenario's own propellant load (lift-off mass less its dry mass)
    and the sweep's (its [set] dry mass, the lift-off mass the same), or
    (None, None) where the sweep does not change the dry mass."""
    scenario, sets = nominal.read_sweep(sweep_path)
    mass = nominal.scenario_value(scenario, {}, "vehicle.mass_kg")
    dry = nominal.scenario_value(scenario, {}, "vehicle.dry_mass_kg")
    flown_dry = num(sets.get("vehicle.dry_mass_kg"))
    if None in (mass, dry, flown_dry) or "vehicle.mass_kg" in sets or flown_dry == dry:
        return None, None
    return mass - dry, mass - flown_dry


def at_nominal_load(rows, sweep_path):
    """The guided set flown with a larger tank at the same lift-off mass: at
    the scenario's own load a case succeeds when it succeeded and its ascent
    burned no more than that load (the flights are the same up to cut-off:
    docs/sweeps.md). Its success probability and the load 99 % of the
    cases need, each with its 95 % interval; {} where it does not apply."""
    load, flown = nominal_load_kg(sweep_path)
    if load is None:
        return {}
    ok = [r for r in rows if planned(r) and num(r.get("propellant_kg")) is not None]
    ascent = [num(r["propellant_kg"]) for r in ok]
    fits = sum(1 for a in ascent if a <= load)
    out = {"load": load, "flown": flown, "n": len(rows), "fits": fits, "wilson": stats.wilson(fits, len(rows))}
    if len(ascent) >= stats.MIN_CASES:
        out.update(p99=stats.percentile(ascent, 99), p99_ci=stats.percentile_ci(ascent, 99))
    return out


def nominal_load_words(m):
    if not m:
        return []
    lo, hi = m["wilson"]
    text = ("At the scenario's own load, %s kg (this set flies %s kg at the same lift-off mass), %d of the %d cases "
            "succeed: success probability %s, 95 %% Wilson interval %s to %s (a case succeeds when it reached the "
            "target with an ascent of no more than that load)." % (fmt(m["load"]), fmt(m["flown"]), m["fits"], m["n"],
                                                                  fmt(m["fits"] / m["n"], 3), fmt(lo, 3), fmt(hi, 3)))
    if "p99" in m:
        text += " The load 99 %% of the cases need is %s kg (95 %% bootstrap interval %s to %s)." % (
            fmt(m["p99"]), fmt(m["p99_ci"][0]), fmt(m["p99_ci"][1]))
    return [text, ""]


def section(name, rows, cols, figdir, mddir, sweep_path=None):
    keys = inputs(rows, cols)
    ok = [r for r in rows if planned(r) and num(r.get("total_propellant_kg")) is not None]
    fixed = "fixed" in name
    q = "apoapsis_km" if fixed else "total_propellant_kg"
    out = ["## %s" % TITLES.get(name, name), "", "Dispersed: %s." % (", ".join(words(k) for k in keys) or "-"), ""]
    out += success(rows)
    load = {} if fixed or not sweep_path else at_nominal_load(rows, sweep_path)
    out += nominal_load_words(load)
    if fixed:
        out += ["The thrust angles are fixed, so the burn time is too: this set is the open-loop dispersion of the "
                "apoapsis and the burn-out state, not a propellant margin.", ""]
    out += spread_table(ok, OPEN_LOOP if fixed else ("total_propellant_kg", "propellant_kg", "apoapsis_km", "inclination_deg"))
    summary = {"name": name, "n": len(rows), "ok": len(ok), "q": q, "fixed": fixed,
               "wilson": stats.wilson(sum(1 for r in rows if planned(r)), len(rows)),
               "sd": float(np.std([num(r[q]) for r in ok], ddof=1)) if len(ok) > 2 else None, "load": load}
    v = [num(r[q]) for r in ok]
    png = os.path.join(figdir, "%s_%s.png" % (name, q.split("_")[0] if fixed else "propellant"))
    if len(ok) < stats.MIN_CASES:  # the bars alone: no percentile from so few
        plot.histogram(png, "%s, %d successes" % (TITLES.get(name, name), len(v)), words(q), v, [])
        return out + ["![%s histogram, no percentile marked](%s)" % (words(q), os.path.relpath(png, mddir)), ""], summary
    p50, p99 = stats.percentile(v, 50), stats.percentile(v, 99)
    summary.update(p50=p50, p99=p99, p99_ci=stats.percentile_ci(v, 99), p1=stats.percentile(v, 1))
    plot.histogram(png, "%s, %d successes" % (TITLES.get(name, name), len(v)), words(q),
                   v, [("median %s" % fmt(p50), p50), ("99 %% point %s" % fmt(p99), p99)] +
                   ([("1 %% point %s" % fmt(summary["p1"]), summary["p1"])] if fixed else []))
    out += ["![%s histogram](%s)" % (words(q), os.path.relpath(png, mddir)), ""]
    out += convergence(name, ok, q, figdir, mddir)
    sh, summary["shares"] = shares(ok, keys, q)
    return out + sh, summary
