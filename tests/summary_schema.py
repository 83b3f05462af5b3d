#!/usr/bin/env python3
"""summary.json against docs/summary.schema.json, for every flight scenario
and for flights that end off plan; and what the schema cannot say: the end
point's numbers are the trajectory's last row to the bit (shortest
round-trip printing loses nothing), the exit code is 0 exactly when
"planned", and the end point is named by ended_by. The workshop problems'
summary (decay, shm with each method) against docs/workshop.schema.json.
Every number of every summary has no more significant digits than the
shortest form that reads back to the same double (Python's repr, as
std::to_chars gives it).

  summary_schema.py MARSIM_SOLO SOURCE_DIR
"""
import csv, json, os, subprocess, sys, tempfile

import jsonschema

def significant_digits(token):
    mantissa = token.lstrip("-").split("e")[0].split("E")[0].replace(".", "")
    return len(mantissa.strip("0")) or 1


def longer_than_shortest(text):
    """The numbers of a JSON text printed with more significant digits than
    the shortest form that reads back to the same double."""
    tokens = []
    json.loads(text, parse_float=lambda t: tokens.append(t) or float(t))
    return [f"{t} has more digits than {float(t)!r}" for t in tokens
            if significant_digits(t) > significant_digits(repr(float(t)))]


solo, src = sys.argv[1], sys.argv[2]
schema = json.load(open(os.path.join(src, "docs", "summary.schema.json")))
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
failures = []

cases = [(name, []) for name in ("mars_woolley", "mars_benito", "mars_guided", "lunar_ascent", "staging_one",
                                 "staging_two", "coast_only")]
cases += [
    ("mars_woolley", ["integrator.method=rk4"]),
    ("mars_woolley", ["vehicle.reference_area_m2=9.079"]),            # impact: burn-out below the surface
    ("mars_woolley", ["integrator.max_steps=50"]),                    # step cap in the burn
    ("mars_woolley", ["launch.flight_path_deg=60", "burn.eps_deg=10"]),  # stalled: velocity vertical
    ("mars_woolley", ["coast.max_time_s=300"]),                       # the escape guard
    ("mars_guided", ["guidance.target_horizontal_speed_m_s=1e-12"]),  # the guidance gives the target up
    ("coast_only", ["launch.altitude_km=0", "launch.flight_path_deg=90", "planet.omega_rad_s=0",
                    "coast.until=impact"]),                           # a planned impact
]
with tempfile.TemporaryDirectory() as tmp:
    for name, sets in cases:
        label = name + (" " + " ".join(sets) if sets else "")
        js, tr = os.path.join(tmp, "s.json"), os.path.join(tmp, "t.csv")
        args = [solo, os.path.join(src, "scenarios", name + ".ini"), "--summary-json", js, "--trajectory-csv", tr]
        for s in sets:
            args += ["--set", s]
        rc = subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
        if rc not in (0, 3):
            failures.append(f"{label}: exit {rc}")
            continue
        s = json.load(open(js))
        failures += [f"{label}: {m}" for m in longer_than_shortest(open(js).read())]
        errors = sorted(validator.iter_errors(s), key=lambda e: e.path)
        for e in errors:
            failures.append(f"{label}: {list(e.path)}: {e.message}")
        if (rc == 0) != s["planned"]:
            failures.append(f"{label}: exit {rc} but planned = {s['planned']}")
        expected_key = ("impact" if s["ended_by"] == "impact" else "end" if not s["planned"]
                        else "apoapsis" if "apoapsis" in s else "coast_end")
        if expected_key not in s:
            failures.append(f"{label}: ended_by {s['ended_by']} but no '{expected_key}' point")
            continue
        rows = list(csv.reader(open(tr)))
        last = rows[-1]
        p = s[expected_key]
        got = p["r_I_m"] + p["v_I_m_s"] + [p["mass_kg"]]
        want = [float(v) for v in last[1:8]]
        if float(last[0]) != p["t_s"] or got != want:
            failures.append(f"{label}: the end point is not the trajectory's last row bit for bit: {got} vs {want}")
        print(f"ok {label}: ended_by {s['ended_by']}, planned {s['planned']}, exit {rc}")

workshop_validator = jsonschema.Draft202012Validator(
    json.load(open(os.path.join(src, "docs", "workshop.schema.json"))))
with tempfile.TemporaryDirectory() as tmp:
    for name in ("decay", "shm"):
        for method in ("euler", "rk4", "tsi"):
            label = f"{name} --integrator {method}"
            js = os.path.join(tmp, "w.json")
            rc = subprocess.run([solo, os.path.join(src, "scenarios", name + ".ini"), "--integrator", method,
                                 "--no-wall-time", "--summary-json", js],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
            if rc != 0:
                failures.append(f"{label}: exit {rc}")
                continue
            text = open(js).read()
            w = json.loads(text)
            for e in sorted(workshop_validator.iter_errors(w), key=lambda e: e.path):
                failures.append(f"{label}: {list(e.path)}: {e.message}")
            failures += [f"{label}: {m}" for m in longer_than_shortest(text)]
            print(f"ok {label}: {w['steps']} steps, max_error {w['max_error']}")

for f in failures:
    print("FAIL", f)
sys.exit(1 if failures else 0)
