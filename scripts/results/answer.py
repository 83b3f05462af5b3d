"""The Answer: the thesis's research questions (seed thesis section 2.3:
is TSI faster and more accurate than the Runge-Kutta-Fehlberg method it is
compared with, RKF78, on an ascent; appendix F: how sensitive the ascent
is to its inputs) answered in words made from the data."""
from . import wp
from .table import fmt, num, planned, radius_m

LAUNCHES = {"wp": "the thesis launch (Woolley MAV, lift-off from rest)",
            "wp_60ms": "the launch at 60 m/s ground speed (Woolley MAV)", "wp_benito": "the Benito MAV (thesis launch)"}
TRACK = 10.0  # an error 10 x over its floor is one that still follows the tolerance


ACCURACY_BAND = 2.0  # smallest errors within 2 x of each other: the same floor


def accuracy_verdict(best):
    """TSI's smallest error against RKF78's, with a factor-2 dead band."""
    if "TSI" not in best or "RKF78" not in best:
        return ""
    q = best["RKF78"] / best["TSI"]
    if q > ACCURACY_BAND:
        return " So TSI is more accurate: its smallest error is %s x under RKF78's." % fmt(q, 2)
    if q < 1 / ACCURACY_BAND:
        return " So RKF78 is more accurate: its smallest error is %s x under TSI's." % fmt(1 / q, 2)
    return " So neither is more accurate: their smallest errors are within a factor %g (%s x)." % (ACCURACY_BAND, fmt(q, 2))


def accuracy(name, rows):
    out, best = [], {}
    for m, label in (("tsi", "TSI"), ("rkf78", "RKF78")):
        pts = sorted(((float(r["tolerance"]), num(r["error_vs_reference_m"]), radius_m(r)) for r in rows
                      if r["method"] == m and planned(r) and num(r.get("error_vs_reference_m"))), reverse=True)
        if not pts:
            continue
        t_min, e_min, rad = min(pts, key=lambda p: p[1])
        best[label] = e_min
        track = [e / (t * rad) for t, e, rad in pts if rad and e > TRACK * e_min]
        tighter = [e for t, e, _ in pts if t < t_min]
        out.append("%s: the smallest error is %s m (%s of the orbit radius) at tolerance %g%s; where the error is still "
                   "over 10 x that floor it is %s to %s times the tolerance times the radius." % (
                       label, fmt(e_min, 2), fmt(e_min / rad, 2) if rad else "-", t_min,
                       ("; the tighter tolerances (down to %g) do not lower it: a floor" % pts[-1][0]) if tighter else "",
                       fmt(min(track), 2) if track else "-", fmt(max(track), 2) if track else "-"))
    return ["- On %s: %s%s" % (LAUNCHES.get(name, name), " ".join(out), accuracy_verdict(best))] if out else []


def floors_word(wps):
    """Why the floor: the thesis launch against the launch that is not from rest."""
    def floor(name):
        es = [num(r["error_vs_reference_m"]) for r in wps.get(name, []) if planned(r) and num(r.get("error_vs_reference_m"))]
        return min(es) if es else None
    a, b = floor("wp"), floor("wp_60ms")
    if a is None or b is None:
        return []
    return ["- The floor: every method's smallest error on the thesis launch is %s m or more, on the launch at 60 m/s "
            "it is %s m. The floor is the lift-off from rest, not the integrators: the thrust follows the air-relative "
            "velocity, which vanishes about 1 ms before a launch from rest, a branch point of the solution that every "
            "method steps towards (docs/tsi.md, Lift-off); the 60 m/s launch moves it about 6 s before launch." % (fmt(a, 2), fmt(b, 2))]


def cost(name, comparisons):
    out = []
    for other, c in sorted(comparisons.items()):
        ms = c["time"]
        if not ms:
            out.append("against %s: %s" % (other, c["verdict"]))
            continue
        lo, hi = min(ms, key=lambda m: m[3]), max(ms, key=lambda m: m[3])
        out.append("against %s: %s (time ratio %s/TSI %s to %s, each to the digit its band supports, at errors "
                   "between %s and %s m, where both reach; in evaluations %s)" % (
                       other, c["verdict"], other, wp.fmt_timing(lo[3], c["band"](lo)),
                       wp.fmt_timing(hi[3], c["band"](hi)), fmt(c["overlap"][0], 2), fmt(c["overlap"][1], 2),
                       c["verdict_evaluations"]))
    return ["- On %s, TSI %s." % (LAUNCHES.get(name, name), "; ".join(out))] if out else []


PHASES = (("burn_atm", "the burn below the atmosphere table's top"), ("burn_vac", "the burn above it"),
          ("coast", "the coast"))


def phase_words(r):
    """A case's steps phase by phase: count and mean, shortest, longest step."""
    out = []
    for key, label in PHASES:
        n = num(r.get("steps_" + key))
        if n is None:
            return None
        if n:
            out.append("%s %d (mean %s s, %s to %s s)" % (label, n, fmt(num(r["mean_step_%s_s" % key]), 3),
                                                       fmt(num(r["min_step_%s_s" % key]), 2),
                                                       fmt(num(r["max_step_%s_s" % key]), 2)))
        else:
            out.append("%s none" % label)
    return ", ".join(out)


def steps_words(name, rows):
    out = []
    for m, label in (("tsi", "TSI"), ("rkf78", "RKF78")):
        sel = sorted(((float(r["tolerance"]), r) for r in rows if r["method"] == m and planned(r)), key=lambda p: -p[0])
        if not sel:
            continue
        (t0, a), (t1, b) = sel[0], sel[-1]
        pa, pb = phase_words(a), phase_words(b)
        phases = ("; by phase at %g: %s; at %g: %s" % (t0, pa, t1, pb)) if pa and pb else ""
        out.append("%s takes %s steps at tolerance %g and %s at %g (mean step %s s to %s s), %s to %s of them ending at "
                   "an event, %s to %s rejected%s" % (
                       label, a["steps"], t0, b["steps"], t1, fmt(num(a["t_end_s"]) / num(a["steps"]), 3),
                       fmt(num(b["t_end_s"]) / num(b["steps"]), 3), min(int(r["event_steps"]) for _, r in sel),
                       max(int(r["event_steps"]) for _, r in sel), min(int(r["rejected"]) for _, r in sel),
                       max(int(r["rejected"]) for _, r in sel), phases))
    return ["- On %s: %s." % (LAUNCHES.get(name, name), "; ".join(out))] if out else []


def where_steps_go(wps):
    """The burn's share of the steps against its share of the flight's time,
    over every tolerance of TSI and RKF78."""
    parts = []
    for name in ("wp", "wp_60ms", "wp_benito"):
        for m, label in (("tsi", "TSI"), ("rkf78", "RKF78")):
            rs = [r for r in wps.get(name, []) if r["method"] == m and planned(r) and num(r.get("steps_coast")) is not None]
            if not rs:
                continue
            share = [(num(r["steps_burn_atm"]) + num(r["steps_burn_vac"])) / num(r["steps"]) for r in rs]
            time = num(rs[0]["t_burnout_s"]) / num(rs[0]["t_end_s"])
            parts.append("%s on %s %s to %s %% of the steps in %s %% of the time" % (
                label, name, fmt(100 * min(share), 2), fmt(100 * max(share), 2), fmt(100 * time, 2)))
    return ["- Where they go: the burn's share of the steps against its share of the flight's time, over every "
            "tolerance: %s." % "; ".join(parts)] if parts else []


def events_words(rows):
    """What locating the events costs: evaluations a step of each method."""
    out = []
    for m, label in (("tsi", "TSI (tape sweeps)"), ("rkf78", "RKF78")):
        per = [num(r["evaluations"]) / num(r["steps"]) for r in rows if r["method"] == m and planned(r) and num(r.get("steps"))]
        if per:
            out.append("%s %s to %s evaluations a step" % (label, fmt(min(per), 3), fmt(max(per), 3)))
    return out


def timing_words(noise):
    """How much timings move, and the band a ratio gets from it."""
    med, top, n, kind = noise
    how = ("each timed case is the least thread CPU time of 9 warm, interleaved (round-robin) rounds, repeated 3 "
           "times (the CSV's cpu_s_min; its cpu_s_spread is the spread of the 3 repeats)"
           if kind == "repeats" else "the cases were timed once each (no cpu_s_min: a quick or serial run)")
    return ["How much timings move: %s. Between three whole reruns of the timed sweeps on one binary, on this machine "
            "shared with other work (scripts/answer_stability.sh), a case's time moved by up to %d %% and a time ratio "
            "at matched error by up to %d %%: that is a ratio's band. Every timing figure is printed to the digit its "
            "band supports and moves between reruns in that digit only. TSI is called faster where the median ratio "
            "over the matched errors is over 1 by more than the band, slower where it is under 1 by more than the band, "
            "and the same within the timing noise otherwise; the range says how the ratio varies with the error. "
            "Ratios are read off each method's Pareto front at TSI's front errors, only where both fronts reach and at "
            "least %g x above both floors." % (how, round(100 * wp.RERUN_CASE_MOVED), round(100 * wp.RERUN_MARGIN),
                                               wp.FLOOR_FACTOR)]


def chapter(tables, wps, comps, sens, mcs, noise):
    from . import mission
    out = ["## The answer", "",
           "The thesis expects TSI to be faster and more accurate than the Runge-Kutta-Fehlberg method it is compared "
           "with (RKF78) on an ascent, as it was on orbits and re-entries (seed thesis, section 2.3), and proposes "
           "the sensitivity analysis of appendix F. Each question below is answered from the work-precision sweeps "
           "(wp: the thesis launch; wp_60ms: a launch at 60 m/s; wp_benito: the Benito MAV) and the other sweeps.", "",
           "### Accuracy: is TSI more accurate?", ""]
    for name in ("wp", "wp_60ms", "wp_benito"):
        out += accuracy(name, wps.get(name, []))
    out += floors_word(wps) + ["", "### Cost: is TSI faster at the same error?", ""] + timing_words(noise) + [""]
    for name in ("wp", "wp_60ms", "wp_benito"):
        out += cost(name, {k: v for k, v in comps.get(name, {}).items() if k == "RKF78"})
    others = sorted({k for c in comps.values() for k in c if k != "RKF78"})
    out += ["", "Against the other curves (%s), the work-precision sections below give the same verdicts and tables." % ", ".join(others), "",
            "### Step sizes: where do the steps go?", ""]
    for name in ("wp", "wp_60ms", "wp_benito"):
        out += steps_words(name, wps.get(name, []))
    out += where_steps_go(wps)
    out += ["", "### Event handling: what do the events cost?", ""]
    for name in ("wp", "wp_60ms", "wp_benito"):
        e = events_words(wps.get(name, []))
        if e:
            out.append("- On %s, every event (burn-out, the atmosphere table's knots and section bounds) ends a step "
                       "of both methods (the event steps above); %s. TSI's tape sweep and a Runge-Kutta evaluation "
                       "are not the same work: the time is the common measure." % (LAUNCHES.get(name, name), "; ".join(e)))
    out += ["", "### Sensitivities (appendix F)", ""] + mission.sensitivities(sens)
    out += ["", "### Monte Carlo", ""] + mission.monte_carlo(mcs)
    return out + [""]


def run_words(tables):
    """The run itself (no answer: its wall time moves with the machine's load)."""
    total = sum(len(t[0]) for t in tables.values())
    bad = sum(1 for t in tables.values() for r in t[0] if not planned(r))
    wall = sum(num(r.get("case_wall_s")) or 0.0 for t in tables.values() for r in t[0])
    return ["## The run", "", "%d cases in all, %d of them ended otherwise than planned (their rows say how); the cases' "
            "own wall time (case_wall_s) sums to %s s on a machine shared with other work." % (total, bad, fmt(wall, 2)), ""]
