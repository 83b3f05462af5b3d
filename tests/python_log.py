"""Checks python/marsim_log.py against independent decoders of the same run.

usage: python_log.py RUN_DIR CHECK_TXT TAYLOR_CSV
  RUN_DIR     a run's output (run.lcmlog, trajectory.csv, summary.json)
  CHECK_TXT   `marsim-log check` of its log (messages per channel)
  TAYLOR_CSV  `marsim-log taylor` of its log (per step and order, max |c_k| h^k)
"""
import csv
import json
import os
import shutil
import sys
import tempfile

import numpy as np

import marsim_log

run_dir, check_txt, taylor_csv = sys.argv[1:4]
log = os.path.join(run_dir, "run.lcmlog")
failures = []


def expect(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


run = marsim_log.load(log)

# Messages per channel, as liblcm's reader counted them.
counted = {}
for line in open(check_txt):
    parts = line.split()
    if len(parts) == 3 and parts[2] == "messages":
        counted[parts[0]] = int(parts[1])
expect(counted and run.channels == counted,
       "messages per channel as marsim-log check: %s" % sorted(run.channels.items()))

# pandas takes each record array (pd.DataFrame(run.states)): every field is
# 1-D (r_I is r_I_x, r_I_y, r_I_z), while run.states["r_I"] is still (n, 3).
flat = all(a.dtype[f].shape == () for a in (run.states, run.events, run.commands, run.taylor)
           for f in a.dtype.names)
expect(flat and run.states["r_I"].shape == (len(run.states), 3) and len(run.states[0]["v_I"]) == 3 and
       run.taylor["coefficients"].shape[0] == len(run.taylor), "every record field is 1-D; r_I is (n, 3)")
try:
    import pandas
except ImportError:
    pandas = None
if pandas is not None:
    frame = pandas.DataFrame(run.states)
    expect(len(frame) == len(run.states) and (frame["r_I_x"].to_numpy() == run.states["r_I"][:, 0]).all(),
           "pandas.DataFrame(run.states)")

# trajectory.csv prints t, r, v and mass with 17 digits (exact): its first
# row is the first tick's state, its event rows are the log's events, in order.
rows = list(csv.DictReader(open(os.path.join(run_dir, "trajectory.csv"))))
fields = ("t_s", "x_I_m", "y_I_m", "z_I_m", "vx_I_m_s", "vy_I_m_s", "vz_I_m_s", "mass_kg")
s0 = run.states[0]
expect([float(rows[0][k]) for k in fields] == [s0["t_s"], *s0["r_I"], *s0["v_I"], s0["mass_kg"]],
       "the launch row is the first tick's state bit for bit")
event_rows = [r for r in rows[1:] if r["event"]]
exact = len(event_rows) == len(run.events) > 2
for row, e in zip(event_rows, run.events):
    want = [float(row[k]) for k in fields]
    got = [e["t_s"], *e["r_I"], *e["v_I"], e["mass_kg"]]
    if want != got or row["event"] != e["kind"]:
        exact = False
        print("  event %s: csv %s, reader %s" % (e["kind"], want, got))
        break
expect(exact, "%d event rows equal the log's %d events bit for bit" % (len(event_rows), len(run.events)))
expect(bool(run.states["is_final"][-1]) and not run.states["is_final"][:-1].any(), "only the last tick is final")

# Taylor steps: the same per-order figures, formatted as marsim-log prints them.
mine = ["t0_s,h_s,order,k,term,kind"]
for s in run.taylor:
    p1 = int(s["order"]) + 1
    c = s["coefficients"]
    for k in range(p1):
        m = 0.0
        for v in range(int(s["n_vars"])):
            scale = max(1.0, abs(c[v * p1]))
            m = max(m, abs(c[v * p1 + k]) * s["h_s"] ** k / scale)
        mine.append("%.9g,%.9g,%d,%d,%.6e,%s" % (s["t0_s"], s["h_s"], s["order"], k, m, s["kind"]))
theirs = open(taylor_csv).read().splitlines()
diff = next((i for i, (a, b) in enumerate(zip(mine, theirs)) if a != b), None)
expect(len(mine) == len(theirs) > 1000 and diff is None,
       "%d Taylor steps: marsim-log taylor's %d lines, line for line%s"
       % (len(run.taylor), len(theirs) - 1, "" if diff is None else " (first difference: %r vs %r)"
          % (mine[diff], theirs[diff])))

# Dense output: each frame's steps chain and end on the next frame's state.
t, x = run.dense(n=8)
expect(len(t) == 9 * len(run.taylor) and np.all(np.diff(t) >= 0), "dense output: %d points, time ordered" % len(t))
worst = 0.0
by_frame = {int(f): run.states[i] for i, f in enumerate(run.states["frame"])}
for i, s in enumerate(run.taylor):
    end = x[9 * i + 8]
    if i + 1 < len(run.taylor) and run.taylor[i + 1]["frame"] == s["frame"]:
        nxt = x[9 * (i + 1)]
    elif int(s["frame"]) + 1 in by_frame:
        st = by_frame[int(s["frame"]) + 1]
        nxt = np.array([*st["r_I"], *st["v_I"], st["mass_kg"]])
    else:
        continue
    worst = max(worst, float(np.max(np.abs(end - nxt) / np.maximum(1.0, np.abs(nxt)))))
expect(worst <= 1e-12, "dense output chains to the frame states: largest relative mismatch %.3e" % worst)

# Events, commands and the summary.
kinds = list(run.events["kind"])
expect("liftoff" in kinds and "burnout" in kinds and "apoapsis" in kinds, "events: %s" % kinds)
expect(len(run.commands) == counted.get("MARSIM_COMMAND") and run.commands["engine_on"][0],
       "%d commands, engine on at the first" % len(run.commands))
summary = json.load(open(os.path.join(run_dir, "summary.json")))
expect(run.summary_json is not None and json.loads(run.summary_json) == summary, "summary equals summary.json")
# The typed fields (what lcm-spy shows) say what the JSON says, to the bit
# (the JSON prints the shortest form that reads back to the same double);
# one stage, so no dry mass is dropped.
m = run.summary
typed = [(m.burnout_t_s, summary["burnout"]["t_s"]), (m.burnout_mass_kg, summary["burnout"]["mass_kg"]),
         (m.burnout_altitude_km, summary["burnout"]["altitude_km"]),
         (m.burnout_flight_path_deg, summary["burnout"]["flight_path_deg"]),
         (m.burnout_inertial_speed_m_s, summary["burnout"]["inertial_speed_m_s"]),
         (m.coast_end_t_s, summary["apoapsis"]["t_s"]), (m.coast_ended_by, summary["ended_by"]),
         (m.planned, summary["planned"]),
         (m.coast_end_altitude_km, summary["apoapsis"]["altitude_km"]),
         (m.apoapsis_altitude_km, summary["apoapsis"]["altitude_km"]),
         (m.burnout_osculating_apoapsis_km, summary["orbit_at_burnout"]["apoapsis_km"]),
         (m.burnout_osculating_periapsis_km, summary["orbit_at_burnout"]["periapsis_km"]),
         (m.circularisation_dv_m_s, summary["circularisation"]["dv_m_s"]),
         (m.circularisation_propellant_kg, summary["circularisation"]["propellant_kg"]),
         (m.ascent_propellant_kg, summary["ascent_propellant_kg"]), (m.steps, summary["stats"]["steps"]),
         (m.scenario, summary["scenario"]), (m.integrator, summary["integrator"]["method"])]
expect(all(a == b for a, b in typed), "typed summary fields equal summary.json: %s" %
       [(a, b) for a, b in typed if a != b])
apo = run.events[run.events["kind"] == "apoapsis"]
expect(len(apo) == 1 and abs(np.linalg.norm(apo["r_I"][0]) - 3396.0e3 - 390.0e3) < 2e3,
       "apoapsis at |r| - 3396 km = %.3f km" % ((np.linalg.norm(apo["r_I"][0]) - 3396.0e3) / 1e3 if len(apo) else 0))

# A log cut mid-event reads up to its last whole event; one that is not a log is an error.
tmp = tempfile.mkdtemp()
try:
    cut = os.path.join(tmp, "cut.lcmlog")
    with open(log, "rb") as f:
        data = f.read()
    with open(cut, "wb") as f:
        f.write(data[:len(data) // 2])
    n_all = sum(1 for _ in marsim_log.events(log))
    n_cut = sum(1 for _ in marsim_log.events(cut))
    expect(0 < n_cut < n_all, "a log cut in half: %d of %d events" % (n_cut, n_all))
    bad = os.path.join(tmp, "bad.lcmlog")
    with open(bad, "wb") as f:
        f.write(b"\x00" * 64)
    try:
        list(marsim_log.events(bad))
        expect(False, "a file without sync words is rejected")
    except marsim_log.LogError as e:
        expect(True, "a file without sync words is rejected: %s" % e)
finally:
    shutil.rmtree(tmp)

if failures:
    sys.exit("%d checks failed" % len(failures))
