"""Run.dense() for every method (tests/python_dense.sh): python_dense.py TMP
REFERENCE_CSV METHOD... with TMP/METHOD/run.lcmlog the run of each method and
REFERENCE_CSV the float128 TSI reference sampled every 0.0125 s.

At the knots: each step's polynomials start on the state the step started
from (a frame's tick state, bit for bit) and end where the next step starts.
Between them, against the reference (docs/trajectory.md, "Dense output"):
the error-controlled methods within ERROR_BOUND_M of it all the way; the
fixed-step ones (whose knots lie on the reference's samples) no further from
it between a step's knots than the larger of the two knots' errors plus the
interpolant's own bound (INTERPOLANT_BOUND_M)."""
import sys

import numpy as np

import marsim_log

KIND = {"tsi": "taylor", "rkf45": "hermite3", "rkf56": "hermite5", "rkf78": "hermite5",
        "dopri87": "hermite5", "rk4": "hermite3", "euler": "hermite3"}
FIXED_STEP = ("rk4", "euler")
ERROR_BOUND_M = 0.05  # position, at tolerance 1e-12 (measured: 2.4 cm at most, bench/dense_accuracy)
INTERPOLANT_BOUND_M = {"hermite3": 1e-5, "hermite5": 1e-8, "taylor": 1e-8}
CHAIN_RELATIVE = 1e-12  # as marsim-log check

failures = []


def expect(ok, what):
    print("  %s: %s" % ("ok" if ok else "FAIL", what))
    if not ok:
        failures.append(what)


def positions(run, t):
    """The dense output's position at times t (inside the steps), and each
    time's step: its start t0 and end."""
    rows = run.taylor
    t0, h, order = rows["t0_s"], rows["h_s"], rows["order"]
    k = np.clip(np.searchsorted(t0, t, side="right") - 1, 0, len(t0) - 1)
    tau = t - t0[k]
    r = np.zeros((len(t), 3))
    c = rows["coefficients"][k]
    p = order[k]
    for q in np.unique(p):
        sel = p == q
        for i in range(3):
            acc = c[sel, i * (q + 1) + q]
            for j in range(q - 1, -1, -1):
                acc = acc * tau[sel] + c[sel, i * (q + 1) + j]
            r[sel, i] = acc
    return r, t0[k], t0[k] + h[k]


def check_knots(method, run):
    rows = run.taylor
    width = rows["coefficients"].shape[1]
    worst, starts = 0.0, 0
    for s, n in zip(rows[:-1], rows[1:]):
        p1 = int(s["order"]) + 1
        end = [marsim_log.poly(s["coefficients"][v * p1:(v + 1) * p1], s["h_s"]) for v in range(7)]
        q1 = int(n["order"]) + 1
        start = n["coefficients"][0:7 * q1:q1]
        worst = max(worst, max(abs(a - b) / max(1.0, abs(b)) for a, b in zip(end, start)))
    # A frame's first step starts on its tick's state, to the bit.
    by_t0 = {float(t): i for i, t in enumerate(rows["t0_s"])}
    exact = True
    for tick in run.states:
        i = by_t0.get(float(tick["t_s"]))
        if i is None:
            continue
        p1 = int(rows[i]["order"]) + 1
        c0 = rows[i]["coefficients"][0:7 * p1:p1]
        want = list(tick["r_I"]) + list(tick["v_I"]) + [tick["mass_kg"]]
        exact = exact and list(c0) == want
        starts += 1
    expect(width > 0 and worst <= CHAIN_RELATIVE,
           "%s: %d steps chain at the knots (largest relative mismatch %.2e)" % (method, len(rows), worst))
    expect(exact and starts > 0.9 * len(run.states), "%s: %d frames' first steps start on their tick's state bit for bit"
           % (method, starts))


def check_between(method, run, ref_t, ref_r):
    rows = run.taylor
    end = rows["t0_s"][-1] + rows["h_s"][-1]
    inside = (ref_t >= rows["t0_s"][0]) & (ref_t <= end)
    t, want = ref_t[inside], ref_r[inside]
    got, t0, t1 = positions(run, t)
    err = np.linalg.norm(got - want, axis=1)
    on_knot = (np.abs(t - t0) < 1e-9) | (np.abs(t - t1) < 1e-9)
    between = err[~on_knot]
    kind = KIND[method]
    if method not in FIXED_STEP:
        expect(len(between) > 1000 and between.max() <= ERROR_BOUND_M,
               "%s: %d points between the knots within %g m of the reference (largest %.2e m)"
               % (method, len(between), ERROR_BOUND_M, between.max()))
        return
    # Per step: the errors at its two knots (on the reference's samples: a
    # step's end is the next step's start, where the sample is counted) and
    # between them.
    n = len(rows)
    step_of = np.searchsorted(rows["t0_s"], t0)
    start = on_knot & (np.abs(t - t0) < 1e-9)
    start_err = np.full(n + 1, np.nan)
    start_err[step_of[start]] = err[start]
    inner = np.full(n, -np.inf)
    np.maximum.at(inner, step_of[~on_knot], err[~on_knot])
    ends = rows["t0_s"] + rows["h_s"]
    joined = np.append(np.abs(rows["t0_s"][1:] - ends[:-1]) < 1e-9, False)
    ok = joined & np.isfinite(inner) & ~np.isnan(start_err[:n]) & ~np.isnan(start_err[1:])
    steps = int(ok.sum())
    excess = float((inner[ok] - np.maximum(start_err[:n][ok], start_err[1:][ok])).max()) if steps else np.inf
    expect(steps > 1000 and excess <= INTERPOLANT_BOUND_M[kind],
           "%s: between the knots of %d steps no more than %g m beyond the knots' error (at most %.2e m)"
           % (method, steps, INTERPOLANT_BOUND_M[kind], excess))


def main():
    tmp, reference = sys.argv[1], sys.argv[2]
    ref = np.genfromtxt(reference, delimiter=",", skip_header=1, usecols=(0, 1, 2, 3))
    ref_t, ref_r = ref[:, 0], ref[:, 1:4]
    for method in sys.argv[3:]:
        run = marsim_log.load("%s/%s/run.lcmlog" % (tmp, method))
        t, x = run.dense(n=8)
        kinds = set(run.taylor["kind"])
        expect(len(t) == 9 * len(run.taylor) > 0 and np.all(np.diff(t) >= 0) and kinds == {KIND[method]},
               "%s: dense(8) gives %d points, time ordered, of kind %s" % (method, len(t), ", ".join(sorted(kinds))))
        if len(t) == 0:
            continue
        check_knots(method, run)
        check_between(method, run, ref_t, ref_r)
    if failures:
        sys.exit("%d failed" % len(failures))


main()
