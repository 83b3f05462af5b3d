"""The Answer's mission side: the sensitivities of the sweeps (appendix F)
and the Monte Carlo sets in words."""
from . import stats, sweep
from .table import fmt, words

# Quantities with a true zero, where 1 % of the nominal means something.
RATIO_SCALE = ("vehicle.", "burn.duration_s")


def unit_of(key):
    w = words(key)
    return w[w.index("[") + 1:w.index("]")] if "[" in w else "unit"


def sensitivities(sens):
    out = []
    for s in sorted(sens, key=lambda s: s["name"]):
        if s["name"].startswith("f1_") and s["axis"].startswith(("integrator", "atmosphere", "tolerance")):
            continue  # the integrator's own settings: the cost questions above
        parts = []
        if s["slope"] is None and not s["name"].startswith("f1_"):
            parts.append("no case on the grid flies the nominal, so no slope at it")
        if s["slope"] is not None:
            parts.append("%s kg of total propellant a %s of %s at the nominal%s" % (
                fmt(s["slope"], 3), unit_of(s["axis"]), words(s["axis"]).split(" [")[0],
                " (%s kg for 1 %% of its nominal %s)" % (fmt(s["slope"] * s["x0"] / 100, 3), fmt(s["x0"]))
                if s.get("x0") and s["axis"].startswith(RATIO_SCALE) else ""))
        if s["range"]:
            parts.append("%s to %s kg over the planned cases" % (fmt(s["range"][0]), fmt(s["range"][1])))
        if s.get("off_target"):
            parts.append("%d of them end more than %d %% off the nominal's apoapsis (fixed angles: no longer its mission; "
                         "the section says which)" % (s["off_target"], round(100 * sweep.OFF_TARGET)))
        if s["failed"]:
            parts.append("%d of %d cases did not end as planned (%s)" % (s["failed"], s["cases"], s["ended"]))
        out.append("- %s: %s." % (s["name"], "; ".join(parts) or "no planned case"))
    return out


def monte_carlo(mcs):
    out = []
    for name, m in sorted(mcs.items()):
        head = "- %s: %d of %d cases ended as planned" % (name, m["ok"], m["n"])
        if "p99" not in m:
            out.append(head + " (fewer than 100 successes: no percentile is quoted).")
            continue
        q, u = words(m["q"]).split(" [")[0], unit_of(m["q"])
        lo, hi = m["p99_ci"]
        text = head + " (success probability %s, 95 %% Wilson interval %s to %s); %s: median %s %s, 99 %% point %s %s " \
            "(95 %% interval %s to %s)" % (fmt(m["ok"] / m["n"], 4), fmt(m["wilson"][0], 4), fmt(m["wilson"][1], 4),
                                          q, fmt(m["p50"]), u, fmt(m["p99"]), u, fmt(lo), fmt(hi))
        if m["fixed"]:
            text += ", 1 %% point %s %s: the open-loop dispersion, no propellant margin" % (fmt(m["p1"]), u)
        else:
            text += (": the 99 %% point is %s kg over the median; the circularisation's propellant is the rocket "
                     "equation's from the mass at apoapsis, not drawn from the ascent's tank (docs/model.md, "
                     "Circularisation), so the load the tank must hold is the ascent's, below" % fmt(m["p99"] - m["p50"], 3))
        load = m.get("load")
        if load:
            text += ("; at the scenario's own load of %s kg (the set flies %s kg at the same lift-off mass, so the "
                     "flights are the same up to cut-off) the success probability is %s (95 %% Wilson interval %s to %s), "
                     "and 99 %% of the cases need an ascent load of %s kg (95 %% bootstrap interval %s to %s)" % (
                         fmt(load["load"]), fmt(load["flown"]), fmt(load["fits"] / load["n"], 3), fmt(load["wilson"][0], 3),
                         fmt(load["wilson"][1], 3), fmt(load.get("p99")), fmt(load.get("p99_ci", (None, None))[0]),
                         fmt(load.get("p99_ci", (None, None))[1])))
        if m.get("shares"):
            r2, k, _, ci = m["shares"][0]
            text += "; the input with the largest share of its variance is %s (r^2 = %s, 95 %% interval %s to %s)" % (
                words(k), fmt(r2, 3), fmt(ci[0], 3), fmt(ci[1], 3))
        out.append(text + ".")
    a, b = mcs.get("mc_fixed"), mcs.get("mc_fixed_no_density")
    if a and b and a.get("sd") and b.get("sd") and min(a["ok"], b["ok"]) >= stats.MIN_CASES:
        out.append("- The density profile: the fixed-angle %s has a standard deviation of %s with it and %s without it "
                   "(the same draws of every other input, %s): the density profile changes its variance by %s %%." % (
                       words(a["q"]).split(" [")[0], fmt(a["sd"], 3), fmt(b["sd"], 3), unit_of(a["q"]),
                       fmt(100 * (a["sd"] ** 2 / b["sd"] ** 2 - 1), 2)))
    return out
