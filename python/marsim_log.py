"""Reads marsim's LCM logs in pure Python (no `lcm` module needed).

    import marsim_log
    run = marsim_log.load("out/mars_woolley/run.lcmlog")
    run.states["t_s"], run.states["altitude_km"]     # one row per frame
    run.taylor["t0_s"], run.taylor["coefficients"]   # one row per Taylor step
    t, x = run.dense(n=8)                            # the integrator's dense output

The log format is LCM's public one: per event a sync word 0xEDA1DA01, the
event number (int64), the timestamp (int64, [us]; marsim's logger writes
simulation time), the channel's length (int32), the data's length (int32),
the channel and the data, all big-endian. The data are decoded with the
message types lcm-gen generates into build/python/marsim (they need only
the standard library). numpy is needed only by load().
"""
import struct

import marsim

SYNC = 0xEDA1DA01
_HEADER = struct.Struct(">IqqII")

# Channels (lcmtypes/node.h) and their message types.
CHANNELS = {
    "MARSIM_TICK": marsim.frame_tick_t,
    "MARSIM_COMMAND": marsim.guidance_command_t,
    "MARSIM_ATMOSPHERE": marsim.atmosphere_model_t,
    "MARSIM_TAYLOR": marsim.taylor_step_t,
    "MARSIM_EVENT": marsim.event_t,
    "MARSIM_SUMMARY": marsim.run_summary_t,
    "MARSIM_ACK": marsim.frame_ack_t,
    "MARSIM_ABORT": marsim.abort_t,
    "MARSIM_ATM_QUERY": marsim.atmosphere_query_t,
    "MARSIM_ATM_REPLY": marsim.atmosphere_reply_t,
}

PHASES = {0: "burn", 1: "coast", 2: "ended"}

# The state variables of a Taylor step, in its coefficients' order.
STATE_VARIABLES = ("x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "mass_kg")


class LogError(ValueError):
    pass


def is_final(tick):
    """frame_tick_t's end-of-run flag (the field is_final: "final" is a Java
    keyword, and lcm-gen --java refuses it)."""
    return bool(tick.is_final)


def events(path):
    """Yields (event number, timestamp [us], channel, data bytes) per log event.

    A log cut short (a crash mid-write) ends at its last whole event; bytes
    that are not a log at all raise LogError."""
    with open(path, "rb") as f:
        while True:
            head = f.read(_HEADER.size)
            if len(head) < _HEADER.size:
                return
            sync, number, utime, channel_len, data_len = _HEADER.unpack(head)
            if sync != SYNC:
                raise LogError("%s: no LCM sync word at byte %d" % (path, f.tell() - len(head)))
            channel = f.read(channel_len)
            data = f.read(data_len)
            if len(channel) < channel_len or len(data) < data_len:
                return
            yield number, utime, channel.decode("utf-8"), data


def decode(channel, data):
    """The message on a marsim channel, or None for other channels."""
    cls = CHANNELS.get(channel)
    if cls is None:
        return None
    return cls.decode(data)


def messages(path):
    """Yields (timestamp [us], channel, message) for every marsim message of a log."""
    for _, utime, channel, data in events(path):
        msg = decode(channel, data)
        if msg is not None:
            yield utime, channel, msg


def poly(c, tau):
    """sum_j c[j] tau^j by Horner's rule (the order marsim-log uses)."""
    s = c[-1]
    for k in range(len(c) - 2, -1, -1):
        s = s * tau + c[k]
    return s


def step_state(step, tau):
    """The state (x, y, z, vx, vy, vz, m) at t0 + tau of one taylor_step_t."""
    p1 = step.order + 1
    return [poly(step.coefficients[v * p1:(v + 1) * p1], tau) for v in range(step.n_vars)]


_STATE_FIELDS = ("t_s", "mass_kg", "altitude_km", "latitude_deg", "longitude_deg",
                 "ground_speed_m_s", "inertial_speed_m_s", "flight_path_deg", "heading_deg",
                 "mach", "dynamic_pressure_Pa")


class Run:
    """A marsim log as numpy arrays (structured arrays, one row per message)."""

    def __init__(self, states, events, commands, taylor, summary, run_id, channels):
        self.states = states
        self.events = events
        self.commands = commands
        self.taylor = taylor
        self.summary = summary  # the run_summary_t message (typed fields), or None
        self.summary_json = summary.summary_json if summary is not None else None
        self.run_id = run_id
        self.channels = channels  # messages per channel

    def dense(self, n=8):
        """The trajectory from the Taylor telemetry: each step's polynomials at
        n + 1 evenly spaced points of [0, h]. Returns (t [s], x) with x's
        columns as STATE_VARIABLES; each step's last point is the next step's
        first (dense output, no gaps)."""
        import numpy as np
        rows = self.taylor
        ts, xs = [], []
        tau = np.linspace(0.0, 1.0, n + 1)
        for r in rows:
            p = int(r["order"])
            c = r["coefficients"][:7 * (p + 1)].reshape(7, p + 1)
            s = tau * r["h_s"]
            # Horner per variable, vectorised over the points.
            x = np.repeat(c[:, p:p + 1], len(s), axis=1)
            for k in range(p - 1, -1, -1):
                x = x * s + c[:, k:k + 1]
            ts.append(r["t0_s"] + s)
            xs.append(x.T)
        if not ts:
            return np.zeros(0), np.zeros((0, 7))
        return np.concatenate(ts), np.concatenate(xs)


def load(path, run_id=None):
    """Reads a marsim log: returns a Run with
      states    per frame tick: frame, t_s, r_I (3), v_I (3), mass_kg, altitude_km, ...,
                phase (0 burn, 1 coast, 2 ended), is_final
      events    frame, index, t_s, kind, detail, r_I, v_I, mass_kg
      commands  frame, t_s, engine_on, cutoff_t_s, throttle, mode, eps_rad, psi_rad,
                pitch_rad, azimuth_rad
      taylor    frame, index, t0_s, h_s, order, n_vars, coefficients (n_vars x (order+1),
                variable-major, zero-padded to the largest order in the log)
    each sorted by frame (then index), as the logger wrote them.

    A capture of the bus (lcm-logger) reads the same: the start-up
    handshake's ticks and the resent copies it holds are left out (the first
    copy of each message is kept), and the record is put in frame order. A
    log holding several runs raises LogError naming their run ids, unless
    run_id says which one to read."""
    import numpy as np
    # The record's messages by channel, each keyed by (run, frame, index).
    record = {"MARSIM_TICK": {}, "MARSIM_TAYLOR": {}, "MARSIM_EVENT": {}, "MARSIM_COMMAND": {},
              "MARSIM_SUMMARY": {}}
    channels = {}
    run_ids = set()
    for _, channel, m in messages(path):
        channels[channel] = channels.get(channel, 0) + 1
        kept = record.get(channel)
        if kept is None or (channel == "MARSIM_TICK" and m.frame < 0):
            continue  # not the record, or the start-up handshake (in a capture)
        run_ids.add(m.run_id)
        if run_id is None or m.run_id == run_id:
            # The first copy; a capture holds resent ones too.
            kept.setdefault((m.run_id, getattr(m, "frame", -1), getattr(m, "index", -1)), m)
    if run_id is None and len(run_ids) > 1:
        raise LogError("%s: messages of %d runs (run ids %s): pass run_id" %
                       (path, len(run_ids), ", ".join(str(i) for i in sorted(run_ids))))
    if run_id is None and run_ids:
        run_id = next(iter(run_ids))
    elif run_id is not None and run_id not in run_ids:
        raise LogError("%s: no message of run %d (run ids %s)" %
                       (path, run_id, ", ".join(str(i) for i in sorted(run_ids)) or "none"))
    # In frame (then index) order; one run's keys differ only there.
    ticks, steps, evs, cmds, summaries = ([kept[k] for k in sorted(kept)] for kept in record.values())
    summary = summaries[-1] if summaries else None

    state_dtype = [("frame", "i8"), ("t_s", "f8"), ("r_I", "f8", 3), ("v_I", "f8", 3)] + \
        [(f, "f8") for f in _STATE_FIELDS if f != "t_s"] + [("phase", "i1"), ("is_final", "?")]
    states = np.zeros(len(ticks), dtype=state_dtype)
    for i, t in enumerate(ticks):
        s = t.state
        row = states[i]
        row["frame"], row["t_s"], row["r_I"], row["v_I"] = t.frame, s.t_s, s.r_I, s.v_I
        for f in _STATE_FIELDS[1:]:
            row[f] = getattr(s, f)
        row["phase"], row["is_final"] = s.phase, is_final(t)

    width = max([len(s.coefficients) for s in steps] or [0])
    taylor = np.zeros(len(steps), dtype=[("frame", "i8"), ("index", "i4"), ("t0_s", "f8"),
                                         ("h_s", "f8"), ("order", "i4"), ("n_vars", "i4"),
                                         ("coefficients", "f8", (width,))])
    for i, s in enumerate(steps):
        taylor[i] = (s.frame, s.index, s.t0_s, s.h_s, s.order, s.n_vars,
                     list(s.coefficients) + [0.0] * (width - len(s.coefficients)))

    kinds = max([len(e.kind) for e in evs] or [1])
    details = max([len(e.detail) for e in evs] or [1])
    events_ = np.zeros(len(evs), dtype=[("frame", "i8"), ("index", "i4"), ("t_s", "f8"),
                                        ("kind", "U%d" % kinds), ("detail", "U%d" % details),
                                        ("r_I", "f8", 3), ("v_I", "f8", 3), ("mass_kg", "f8")])
    for i, e in enumerate(evs):
        events_[i] = (e.frame, e.index, e.t_s, e.kind, e.detail, e.r_I, e.v_I, e.mass_kg)

    commands = np.zeros(len(cmds), dtype=[("frame", "i8"), ("t_s", "f8"), ("engine_on", "?"),
                                          ("cutoff_t_s", "f8"), ("throttle", "f8"), ("mode", "i1"),
                                          ("eps_rad", "f8"), ("psi_rad", "f8"), ("pitch_rad", "f8"),
                                          ("azimuth_rad", "f8")])
    for i, c in enumerate(cmds):
        commands[i] = (c.frame, c.t_s, c.engine_on, c.cutoff_t_s, c.throttle, c.mode, c.eps_rad,
                       c.psi_rad, c.pitch_rad, c.azimuth_rad)

    return Run(states, events_, commands, taylor, summary, run_id, channels)
