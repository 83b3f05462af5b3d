"""Work-precision: each method's Pareto front (dominated points removed),
the cost ratio at matched error where both methods reach it and above
both floors, and a verdict that a stated timing dead band keeps stable."""
import math

from .table import method_name, num, planned

FLOOR_FACTOR = 2.0  # no ratio is quoted at an error under 2 x either method's smallest error
# The least band a time ratio gets, whatever its cases' own spreads say: a
# case's cpu_s_spread is the spread of its 3 repeats within one run, but
# between whole reruns of the study a case's time moves further (measured
# with scripts/answer_stability.sh, docs/sweeps.md: three reruns of the
# timed sweeps on one binary under load; a matched ratio moved by at most
# RERUN_MARGIN there). A ratio within this band of 1 is "the same within
# the timing noise".
RERUN_MARGIN = 0.10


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


def ratio_band(spread_a, spread_b):
    """The relative band of a time ratio from its two cases' spreads, never
    under RERUN_MARGIN."""
    return max(RERUN_MARGIN, spread_a + spread_b)


def fmt_timing(v, band):
    """A timing figure to the digit its band supports: the last digit printed
    is the one the band's first significant digit sits at (0.671 with a 10 %
    band: 0.067, so "0.67"; with a 30 % band "0.7")."""
    if v is None:
        return "-"
    step = 10 ** math.floor(math.log10(abs(v) * band)) if v and band > 0 else None
    if not step:
        return "%g" % v
    decimals = max(0, -int(round(math.log10(step))))
    return "%.*f" % (decimals, round(v / step) * step)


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
    """Words from the ratios' bands: "faster" at an error only where the
    ratio's lower bound is above 1, "slower" only where its upper bound is
    under 1, else the same within the timing noise."""
    if not ms:
        return "no matched error (the two fronts do not overlap above their floors)"
    ups = sum(1 for m in ms if m[3] / (1 + band(m)) > 1)
    downs = sum(1 for m in ms if m[3] * (1 + band(m)) < 1)
    same = len(ms) - ups - downs
    if ups == len(ms) or downs == len(ms):
        return "TSI is %s at every matched error" % (better if ups else worse)
    if ups and downs:
        return "it depends on the error: TSI is %s at some errors and %s at others" % (better, worse)
    if ups or downs:
        return "TSI is %s at some errors and the same within the timing noise at the others" % (better if ups else worse)
    return "the same within the timing noise at every matched error"


def fronts(rows, cost):
    labels = sorted({curve_label(r) for r in rows})
    return {lab: pareto(points(rows, lab, cost)) for lab in labels}
