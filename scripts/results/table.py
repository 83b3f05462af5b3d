"""The study's CSVs as rows, the number formats, and the words each column
and axis is drawn and tabulated with."""
import csv
import math
import os

# How a case may end as planned (docs/sweeps.md): any other ended_by word
# (impact, max_time, wall_limit, above_table, target_unreachable,
# propellant_exhausted, ...) is a case that did not end as planned, never a success.
PLANNED = ("apoapsis", "altitude", "time")

# Every quantity in words with its unit. A key not listed here is named
# from its own spelling (section.name_unit -> "name [unit]").
WORDS = {
    "vehicle.thrust_N": "thrust F [N]",
    "vehicle.isp_s": "specific impulse I_sp [s]",
    "vehicle.mass_kg": "gross lift-off mass [kg]",
    "launch.altitude_km": "launch altitude (MOLA) [km]",
    "launch.latitude_deg": "launch latitude [deg]",
    "launch.longitude_deg": "launch longitude [deg]",
    "launch.flight_path_deg": "launch flight-path angle [deg]",
    "launch.heading_deg": "launch heading [deg]",
    "launch.ground_speed_m_s": "launch ground speed [m/s]",
    "burn.eps_deg": "thrust elevation angle [deg]",
    "burn.psi_deg": "thrust azimuth angle [deg]",
    "burn.duration_s": "burn time [s]",
    "target.apoapsis_km": "target apoapsis altitude [km]",
    "target.inclination_deg": "target inclination [deg]",
    "integrator.order": "maximum TSI order",
    "integrator.prephase_s": "RKF initiator (pre-phase) length [s]",
    "integrator.rk_knots": "atmosphere-fit knots (RKF78)",
    "integrator.step_rule": "TSI step rule",
    "atmosphere.density_tol": "tolerance of the ln(density) fit",
    "atmosphere.density_seed": "density profile (seed)",
    "guidance.pointing_error_pitch_deg": "pointing error in pitch [deg]",
    "guidance.pointing_error_azimuth_deg": "pointing error in azimuth [deg]",
    "tolerance": "integrator tolerance (relative)",
    "total_propellant_kg": "total propellant, ascent and circularisation [kg]",
    "propellant_kg": "ascent propellant [kg]",
    "apoapsis_km": "apoapsis altitude [km]",
    "inclination_deg": "achieved inclination [deg]",
    "burnout_altitude_km": "burn-out altitude [km]",
    "burnout_speed_m_s": "burn-out speed [m/s]",
    "burnout_fpa_deg": "burn-out flight-path angle [deg]",
    "evaluations": "function evaluations (TSI: tape sweeps)",
    "steps": "integration steps",
    "wall_s": "integration time of one flight, wall clock [s]",
    "cpu_s_min": "thread CPU time of one flight, least of the interleaved rounds [s]",
    "error_vs_reference_m": "position error at the coast end against the float128 reference [m]",
}
METHODS = {"tsi": "TSI", "rkf45": "RKF45", "rkf56": "RKF56", "rkf78": "RKF78", "dopri87": "DOPRI8(7)"}


def words(key):
    if key in WORDS:
        return WORDS[key]
    name = key.split(".", 1)[-1]
    for unit in ("m_s", "km", "kg", "deg", "s", "N", "m"):
        if name.endswith("_" + unit):
            return "%s [%s]" % (name[:-len(unit) - 1].replace("_", " "), unit.replace("m_s", "m/s"))
    return name.replace("_", " ")


def method_name(m):
    return METHODS.get(m, m)


def num(s):
    try:
        v = float(s)
        return v if math.isfinite(v) else None
    except (TypeError, ValueError):
        return None


def fmt(v, digits=4):
    """v to `digits` significant figures, or "-" where there is none."""
    if v is None:
        return "-"
    if v == 0:
        return "0"
    if abs(v) >= 1e5 or abs(v) < 1e-3:
        return "%.*e" % (max(0, digits - 1), v)
    return "%.*g" % (digits, v)


def planned(r):
    """Ended as planned: an ended_by of PLANNED and no reason (a `reason`
    column, where the CSV has one, names what went wrong: unconverged,
    singular, ...)."""
    return r.get("ended_by") in PLANNED and (r.get("reason") or "").strip().lower() in ("", "-", "none", "ok")


def read_csv(path):
    """The rows of a sweep CSV (the '#' lines before the header record its
    inputs, docs/sweeps.md), and its axes: the columns between point (or
    sample) and method."""
    with open(path, newline="") as f:
        reader = csv.DictReader(line for line in f if not line.startswith("#"))
        rows, cols = list(reader), reader.fieldnames or []
    for need in ("case", "method", "ended_by"):
        if need not in cols:
            raise SystemExit("results.py: %s: no column %s in the header" % (path, need))
    for i, r in enumerate(rows):
        if None in r.values() or None in r:
            raise SystemExit("results.py: %s: data row %d (case %s): %d fields, the header has %d" %
                             (path, i + 1, r.get("case"), len(cols) + len(r.get(None) or []) - list(r.values()).count(None),
                              len(cols)))
        if r.get("tolerance") and num(r["tolerance"]) is None:
            raise SystemExit("results.py: %s: data row %d (case %s): tolerance '%s' is no number" %
                             (path, i + 1, r["case"], r["tolerance"]))
    first = cols.index("sample") + 1 if "sample" in cols else cols.index("point") + 1 if "point" in cols else 1
    axes = [c for c in cols[first:cols.index("method")]]
    return rows, axes, cols


def sweep_names(sweepdir):
    return sorted(f[:-6] for f in os.listdir(sweepdir) if f.endswith(".sweep"))


def ended_words(rows):
    """"apoapsis 20, impact 3": how the cases ended, in a stable order."""
    count = {}
    for r in rows:
        count[r["ended_by"]] = count.get(r["ended_by"], 0) + 1
    return ", ".join("%s %d" % kv for kv in sorted(count.items()))


def radius_m(r):
    xs = [num(r.get("r_end_%s_m" % a)) for a in "xyz"]
    return math.sqrt(sum(x * x for x in xs)) if None not in xs else None
