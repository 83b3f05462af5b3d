"""Work-precision: each method's Pareto front (dominated points removed),
the cost ratio at matched error where both methods reach it and above
both floors, and a verdict that a stated timing dead band keeps stable."""
import math

from .table import method_name, num, planned

FLOOR_FACTOR = 2.0  # no ratio is quoted at an error under 2 x either method's smallest error
# The band of a time ratio: how far a matched ratio moved between whole
# reruns of the timed sweeps on one binary (scripts/answer_stability.sh,
# three runs on 20-21 December 2026 with the machine at a load average of
# 16-19: a case's cpu_s_min moved by up to RERUN_CASE_MOVED, a matched ratio
# by a median 5.9 % and at most 24.9 %). A case's own cpu_s_spread (its 3
# repeats within one run) is no guide to that: its median was 6 %, 41 % and
# 7 % in those three runs. A ratio within this band of 1 is "the same
# within the timing noise".
RERUN_MARGIN = 0.25
RERUN_CASE_MOVED = 0.49


def curve_label(r):
    rule = r.get("integrator.step_rule")
    return method_name(r["method"]) + (" " + rule if rule else "")


def time_of(r):
    """A case's time: the minimum of its timing rounds where the CSV has it."""
    return num(r.get("cpu_s_min")) if num(r.get("cpu_s_min")) is not None else num(r.get("wall_s"))


def ratio_band(rows, default):
    """The relative band of a time ratio of these cases: RERUN_MARGIN where
    they were timed by the protocol (cpu_s_min), else (a quick or serial
    run, one timing a case) the wider of it and twice the default spread."""
    if all(num(r.get("cpu_s_min")) is not None for r in rows):
        return RERUN_MARGIN
    return max(RERUN_MARGIN, 2 * default)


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


def verdict(ms, band, better="faster", worse="slower", by_median=True):
    """Words from the ratios and their band. by_median (time): the median
    ratio over the matched errors against its band (one error's ratio near
    the band's edge would turn "every" into "some" from run to run); else
    (evaluations, exact) error by error."""
    if not ms:
        return "no matched error (the two fronts do not overlap above their floors)"
    if by_median:
        med = sorted(ms, key=lambda m: m[3])[len(ms) // 2]
        if med[3] / (1 + band(med)) > 1 or med[3] * (1 + band(med)) < 1:
            return "TSI is %s over the matched errors (their median ratio, %s, is beyond its band of 1)" % (
                better if med[3] > 1 else worse, fmt_timing(med[3], band(med)))
        return "the same within the timing noise over the matched errors (their median ratio, %s, is within its band of 1)" % (
            fmt_timing(med[3], band(med)))
    ups = sum(1 for m in ms if m[3] / (1 + band(m)) > 1)
    downs = sum(1 for m in ms if m[3] * (1 + band(m)) < 1)
    if ups == len(ms) or downs == len(ms):
        return "TSI is %s at every matched error" % (better if ups else worse)
    if ups and downs:
        return "it depends on the error: TSI is %s at some errors and %s at others" % (better, worse)
    if ups or downs:
        return "TSI is %s at some errors and the same at the others" % (better if ups else worse)
    return "the same at every matched error"


def fronts(rows, cost):
    labels = sorted({curve_label(r) for r in rows})
    return {lab: pareto(points(rows, lab, cost)) for lab in labels}
