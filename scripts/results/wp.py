"""Work-precision: each method's Pareto front (dominated points removed),
the cost ratio at matched error where both methods reach it and above
both floors, and a verdict that a stated timing dead band keeps stable."""
import math

from .table import method_name, num, planned

FLOOR_FACTOR = 2.0  # no ratio is quoted at an error under 2 x either method's smallest error


def curve_label(r):
    rule = r.get("integrator.step_rule")
    return method_name(r["method"]) + (" " + rule if rule else "")


def time_of(r):
    """A case's time: the minimum of its timing rounds where the CSV has it."""
    return num(r.get("cpu_s_min")) if num(r.get("cpu_s_min")) is not None else num(r.get("wall_s"))


def spread_of(r, default):
    """The case's relative timing spread: the CSV's cpu_s_spread (max/min - 1
    of its repeats' minima, docs/sweeps.md) where it has one, else the
    default measured from the study."""
    s = num(r.get("cpu_s_spread"))
    return s if s is not None else default


def points(rows, label, cost):
    """(cost, error, row) of the label's planned cases with both positive."""
    out = []
    for r in rows:
        c = time_of(r) if cost == "time" else num(r.get("evaluations"))
        e = num(r.get("error_vs_reference_m"))
        if curve_label(r) == label and planned(r) and c and e and c > 0 and e > 0:
            out.append((c, e, r))
    return sorted(out, key=lambda p: (p[0], p[1]))


def pareto(pts):
    """The front (no other point is as cheap and more accurate) and the rest."""
    front, dominated, best = [], [], math.inf
    for p in pts:
        (front if p[1] < best else dominated).append(p)
        best = min(best, p[1])
    return front, dominated


def cost_at(front, e):
    """The front's cost at error e, log-log between its two neighbours."""
    for (c1, e1, r1), (c2, e2, r2) in zip(front, front[1:]):
        if e2 <= e <= e1:
            w = 0.0 if e1 == e2 else (math.log(e) - math.log(e1)) / (math.log(e2) - math.log(e1))
            return math.exp(math.log(c1) + w * (math.log(c2) - math.log(c1))), (r1, r2)
    return None, None


def matched(front_a, front_b):
    """[(error, cost_a, cost_b, b/a, rows)] at a's front errors that b's
    front spans, above FLOOR_FACTOR x both floors."""
    if not front_a or not front_b:
        return []
    floor = FLOOR_FACTOR * max(front_a[-1][1], front_b[-1][1])
    out = []
    for c, e, r in front_a:
        cb, rb = cost_at(front_b, e) if len(front_b) > 1 else (None, None)
        if cb is not None and e >= floor:
            out.append((e, c, cb, cb / c, (r,) + rb))
    return out


def verdict(ms, band, better="faster", worse="slower"):
    """Words from the ratios' spread bounds: "faster" only where the lower
    bound is above 1 at every matched error."""
    if not ms:
        return "no matched error (the two fronts do not overlap above their floors)"
    lows = [m[3] / (1 + band(m)) for m in ms]
    highs = [m[3] * (1 + band(m)) for m in ms]
    if min(lows) > 1:
        return "TSI is %s at every matched error" % better
    if max(highs) < 1:
        return "TSI is %s at every matched error" % worse
    if max(lows) > 1 and min(highs) < 1:
        return "it depends on the error: TSI is %s at some errors and %s at others" % (better, worse)
    if max(lows) > 1:
        return "TSI is %s at some errors; at the others the difference is within the timing spread" % better
    if min(highs) < 1:
        return "TSI is %s at some errors; at the others the difference is within the timing spread" % worse
    return "no difference beyond the timing spread"


def fronts(rows, cost):
    labels = sorted({curve_label(r) for r in rows})
    return {lab: pareto(points(rows, lab, cost)) for lab in labels}
