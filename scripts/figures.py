#!/usr/bin/env python3
"""Draws the project's figures (docs/figures.md) from the data scripts/plots.sh flew.

    figures.py DATADIR OUTDIR

Reads DATADIR's CSV files (marsim-solo trajectories, the Taylor steps, the
benchmark's rows) and writes OUTDIR/<figure>.png with matplotlib (Agg):
900 x 600 pixels, the work-precision figure 1200 x 900. Every axis is a
quantity with its unit; the settings typed here are the shipped
scenarios' (Pu-238's half-life, the Moon's and Mars's radii) and plots.sh's
own choices. Needs numpy and matplotlib (Debian's python3-numpy,
python3-matplotlib).
"""
import csv
import math
import os
import sys

import tool_info  # scripts/tool_info.py: --help, --version

R_MOON_KM = 1731.1  # scenarios/lunar_ascent.ini's body radius
R_MARS_KM = 3396.19  # Mars's equatorial radius (docs/model.md)
HALF_LIFE_YR = 87.7  # Pu-238 (scenarios/decay.ini)
MAGNIFY = 10  # fig. 2.6 draws the altitude 10 x
DPI = 120


def table(path):
    """A CSV file as {column: [values]} (numbers where they parse)."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    def value(s):
        try:
            return float(s)
        except ValueError:
            return s
    return {k: [value(r[k]) for r in rows] for k in (rows[0].keys() if rows else [])}


def figure(plt, size=(7.5, 5.0)):
    fig, ax = plt.subplots(figsize=size)
    ax.grid(True, alpha=0.3)
    return fig, ax


def save(plt, fig, out, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out, name + ".png"), dpi=DPI, metadata={"Software": None})
    plt.close(fig)


def decay(plt, d, out):
    fig, ax = figure(plt)
    t = [i * 0.5 for i in range(1001)]
    lam = math.log(2) / HALF_LIFE_YR
    ax.plot(t, [math.exp(-lam * x) for x in t], color="black", lw=2, label="analytic N0 exp(-lambda t)")
    for h, m in ((50, "o"), (25, "s"), (10, "D")):
        c = table(os.path.join(d, "decay_euler_%d.csv" % h))
        ax.plot(c["t"], c["n"], linestyle="none", marker=m, markersize=5, label="Euler, h = %d yr" % h)
    ax.set(xlim=(0, 500), ylim=(0, 1.05), xlabel="time t [yr]", ylabel="remaining fraction N / N0",
           title="Radioactive decay of Pu-238 (workshop fig. 2.1)")
    ax.legend()
    save(plt, fig, out, "fig2_1_decay")


def shm(plt, d, out, runs, name, title):
    fig, ax = figure(plt)
    t = [i * 0.02 for i in range(1001)]
    ax.plot(t, [math.cos(x) for x in t], color="black", lw=2, label="analytic cos(omega t)")
    for f, label, every, m in runs:
        c = table(os.path.join(d, f))
        ax.plot(c["t"][::every], c["x"][::every], linestyle="none", marker=m, markersize=3, label=label)
    ax.set(xlim=(0, 20), xlabel="time t [s]", ylabel="position x [m]", title=title)
    ax.legend(fontsize=8, loc="upper left")
    save(plt, fig, out, name)


def lunar(plt, d, out):
    c = table(os.path.join(d, "lunar.csv"))
    ang = [math.atan2(y, x) for x, y in zip(c["x_I_m"], c["y_I_m"])]
    down_km = [R_MOON_KM * a for a in ang]
    alt = c["altitude_km"]
    burn = [p == "burn" for p in c["phase"]]
    fig, ax = figure(plt)
    sel = [i for i, t in enumerate(c["t_s"]) if t <= 16]
    ax.plot([down_km[i] * 1e3 for i in sel], [alt[i] * 1e3 for i in sel], lw=2, label="trajectory")
    marks = [i for i in sel if abs(c["t_s"][i] / 2 - round(c["t_s"][i] / 2)) < 1e-6]
    ax.plot([down_km[i] * 1e3 for i in marks], [alt[i] * 1e3 for i in marks], "o", label="every 2 s")
    ax.set(xlabel="downrange (arc on the surface) [m]", ylabel="altitude [m]",
           title="Lunar ascent, first 16 s: vertical rise and pitch-over (workshop fig. 2.4)")
    ax.legend(loc="upper left")
    save(plt, fig, out, "fig2_4_lunar_rise")
    fig, ax = figure(plt)
    ax.plot([x for x, b in zip(down_km, burn) if b], [a for a, b in zip(alt, burn) if b], lw=2, label="burn")
    ax.set(xlabel="downrange (arc on the surface) [km]", ylabel="altitude [km]",
           title="Lunar ascent: altitude against downrange over the burn (workshop fig. 2.5)")
    ax.legend(loc="lower right")
    save(plt, fig, out, "fig2_5_lunar_burn")
    lunar_orbit(plt, out, ang, alt, burn)


def lunar_orbit(plt, out, ang, alt, burn):
    """Fig. 2.6: the radius drawn is R + 10 h, so the axes are in Moon radii, not km."""
    fig, ax = figure(plt)
    u = [i * 2 * math.pi / 360 for i in range(361)]
    ax.plot([math.cos(a) for a in u], [math.sin(a) for a in u], color="gray", label="Moon")
    for phase, want in (("burn", True), ("coast", False)):
        r = [(1 + MAGNIFY * h / R_MOON_KM, a) for h, a, b in zip(alt, ang, burn) if b == want]
        ax.plot([q * math.cos(a) for q, a in r], [q * math.sin(a) for q, a in r], lw=2, label=phase)
    ax.set_aspect("equal")
    ax.set(xlabel="x / lunar radius (altitude drawn %d x)" % MAGNIFY, ylabel="y / lunar radius (altitude drawn %d x)" % MAGNIFY,
           title="Lunar ascent, burn and coast, altitude magnified %d x (workshop fig. 2.6)" % MAGNIFY)
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5))
    save(plt, fig, out, "fig2_6_lunar_orbit")


def split_burn(c, cols, every_coast=1):
    burn = [p == "burn" for p in c["phase"]]
    pick = lambda want, step: [[v / 1e3 for v, b in zip(c[k], burn) if b == want][::step] for k in cols]
    return pick(True, 1), pick(False, every_coast)


def woolley(plt, d, out):
    c = table(os.path.join(d, "woolley.csv"))
    cols = ("x_I_m", "y_I_m", "z_I_m")
    burn, coast = split_burn(c, cols)
    fig = plt.figure(figsize=(7.5, 5.0))
    ax = fig.add_subplot(projection="3d")
    u = [i * 2 * math.pi / 48 for i in range(49)]
    v = [-math.pi / 2 + i * math.pi / 24 for i in range(25)]
    import numpy as np
    uu, vv = np.meshgrid(u, v)
    ax.plot_wireframe(R_MARS_KM * np.cos(uu) * np.cos(vv), R_MARS_KM * np.sin(uu) * np.cos(vv), R_MARS_KM * np.sin(vv),
                      color="#d9a98c", linewidth=0.4, label="Mars")
    ax.plot(*burn, lw=3, color="#d62728", label="burn")
    ax.plot(*coast, lw=3, color="#0b2a66", label="coast")
    ax.set(xlim=(-4000, 4000), ylim=(-4000, 4000), zlim=(-4000, 4000), xlabel="x [km]", ylabel="y [km]", zlabel="z [km]",
           title="Woolley MAV ascent to apoapsis, Mars-centred inertial frame (thesis fig. 7.1)")
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=25, azim=160)
    ax.legend(loc="upper left")
    save(plt, fig, out, "fig7_1_woolley_3d")
    for name, (a, b), axis, num in (("fig7_2_woolley_yz", (1, 2), "x", "7.2"), ("fig7_3_woolley_xz", (0, 2), "y", "7.3"),
                                     ("fig7_4_woolley_xy", (0, 1), "z", "7.4")):
        fig, ax = figure(plt)
        t = [i * 2 * math.pi / 360 for i in range(361)]
        ax.fill([R_MARS_KM * math.cos(q) for q in t], [R_MARS_KM * math.sin(q) for q in t], color="#f3dccd",
                edgecolor="#d9a98c", label="Mars")
        ax.plot(burn[a], burn[b], lw=3, color="#d62728", label="burn")
        ax.plot(coast[a], coast[b], lw=3, color="#1f4e9c", label="coast")
        ax.set_aspect("equal")
        ax.set(xlabel="%s [km]" % "xyz"[a], ylabel="%s [km]" % "xyz"[b],
               title="Woolley MAV ascent seen from the %s axis (thesis fig. %s)" % (axis, num))
        ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5))
        save(plt, fig, out, name)


def staging(plt, d, out):
    fig, ax = figure(plt)
    for f, label in (("staging_one.csv", "one stage"), ("staging_two.csv", "two stages")):
        c = table(os.path.join(d, f))
        ax.plot(c["t_s"], c["inertial_speed_m_s"], lw=2, label="%s (%.1f m/s)" % (label, max(c["inertial_speed_m_s"])))
    ax.set(xlabel="time t [s]", ylabel="speed [m/s]", title="Staging (workshop ch. 3): one stage against two, gravity-free")
    ax.legend(loc="lower right")
    save(plt, fig, out, "staging")


def taylor(plt, d, out):
    """The four steps of taylor_steps.csv: '# t0 = ...' then k,term lines."""
    blocks, title = [], None
    for line in open(os.path.join(d, "taylor_steps.csv")):
        if line.startswith("# "):
            title = line[2:].strip()
            blocks.append((title, [], []))
        elif "," in line and blocks:
            k, v = line.split(",")[:2]
            if v.strip():
                blocks[-1][1].append(int(k))
                blocks[-1][2].append(float(v))
    fig, ax = figure(plt)
    for title, ks, vs in blocks:
        ax.plot(ks, vs, marker="o", markersize=4, lw=2, label=title)
    ax.axhline(1e-12, color="black", linestyle="--", label="tolerance 1e-12")
    ax.set(yscale="log", xlim=(0, 16), xlabel="order k",
           ylabel=r"$\max_i |c_{ik}| h^k / \max(1, |x_i|)$ (relative term)",
           title="Decay of the Taylor terms in four steps of the TSI Woolley run (tolerance 1e-12)")
    ax.legend(fontsize=8, loc="upper right")
    save(plt, fig, out, "taylor_coefficients")


BENCH_METHODS = [("tsi", "TSI (compiled)"), ("tsi-int", "TSI (interpreter)"), ("rkf78", "RKF78 through kinks"),
                 ("rkf78-loc", "RKF78 located"), ("rkf78-kn", "RKF78 knot-aware"), ("dopri87", "DOPRI87")]
BENCH_PANELS = [("mars_woolley", "thesis_1e-5kms_89deg", "Woolley, thesis launch (0.01 m/s, 89 deg)"),
                ("mars_woolley", "60ms_75deg", "Woolley, 60 m/s, 75 deg"),
                ("mars_benito", "thesis_1e-5kms_89deg", "Benito, thesis launch"),
                ("mars_benito", "60ms_75deg", "Benito, 60 m/s, 75 deg")]


def work_precision(plt, d, out):
    """bench/tsi_vs_rkf78's rows: vehicle launch method tol steps evals cpu_us error."""
    rows = [line.split() for line in open(os.path.join(d, "work_precision.dat")) if line.strip()]
    fig, axes = plt.subplots(2, 2, figsize=(10.0, 7.5))
    markers = "osD^vP"
    for ax, (vehicle, launch, title) in zip(axes.flat, BENCH_PANELS):
        for (m, label), mk in zip(BENCH_METHODS, markers):
            pts = sorted((float(r[6]), float(r[7])) for r in rows if r[0] == vehicle and r[1] == launch and r[2] == m
                         and float(r[6]) > 0 and float(r[7]) > 0)
            if pts:
                ax.plot(*zip(*pts), marker=mk, markersize=4, lw=1.5, label=label)
        ax.set(xscale="log", yscale="log", title=title, xlabel="CPU time of one flight [us]",
               ylabel="relative end-state error")
        ax.grid(True, alpha=0.3)
    axes.flat[0].legend(fontsize=7, loc="lower left")
    fig.suptitle("Work against precision: end-state error against CPU time (bench/tsi_vs_rkf78 --quick, "
                 "tolerances 1e-6 to 1e-15)", fontsize=10)
    save(plt, fig, out, "work_precision")


def main():
    tool_info.answer_help_version(__doc__)
    if len(sys.argv) != 3 or sys.argv[1].startswith("-"):
        print("usage: scripts/figures.py DATADIR OUTDIR (--help: what it draws)", file=sys.stderr)
        sys.exit(2)
    d, out = sys.argv[1:3]
    try:
        import matplotlib
    except ImportError as e:
        sys.exit("figures.py: %s (apt-get install python3-matplotlib; run with /usr/bin/python3)" % e)
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.rcParams.update({"font.size": 10})
    decay(plt, d, out)
    shm(plt, d, out, [("shm_euler_0.1.csv", "Euler, h = 0.1 s", 1, "o"), ("shm_euler_0.05.csv", "Euler, h = 0.05 s", 2, "s"),
                      ("shm_euler_0.01.csv", "Euler, h = 0.01 s", 10, "D")], "fig2_2_shm",
        "Simple harmonic motion (workshop fig. 2.2): Euler against cos(omega t), omega = 1 rad/s")
    shm(plt, d, out, [("shm_euler_0.1.csv", "Euler, h = 0.1 s", 1, "o"), ("shm_rk4_0.4.csv", "RK4, h = 0.4 s", 1, "s")],
        "fig2_3_euler_vs_rk4", "Euler against RK4 at equal evaluations (workshop fig. 2.3): 200 over 20 s")
    lunar(plt, d, out)
    woolley(plt, d, out)
    staging(plt, d, out)
    taylor(plt, d, out)
    if os.path.exists(os.path.join(d, "work_precision.dat")):
        work_precision(plt, d, out)


if __name__ == "__main__":
    main()
