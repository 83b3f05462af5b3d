"""Reads marsim's LCM logs in pure Python (no `lcm` module needed).

    import marsim_log
    run = marsim_log.load("out/mars_woolley/run.lcmlog")
    run.states["t_s"], run.states["altitude_km"]     # one row per frame
    run.taylor["t0_s"], run.taylor["coefficients"]   # one row per step (Taylor or Hermite)
    t, x = run.dense(n=8)                            # the integrator's dense output

The log format is LCM's public one: per event a sync word 0xEDA1DA01, the
event number (int64), the timestamp (int64, [us]; marsim's logger writes
simulation time), the channel's length (int32), the data's length (int32),
the channel and the data, all big-endian. The data are decoded with the
message types lcm-gen generates into build/python/marsim (they need only
the standard library). numpy is needed only by load().
"""
import os
import stat
import struct

import marsim

SYNC = 0xEDA1DA01
_HEADER = struct.Struct(">IqqII")
_MAX_CHANNEL = 256   # LCM's limit on a channel name [bytes]
_MAC_BYTES = 32      # a keyed run's log has each message's MAC after it (docs/lockstep.md)
_PIECE = 1 << 20     # bytes read at a time where the file's size is not known

# Channels (lockstep/channels.h) and their message types.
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
    """The file is not a marsim log, or not a consistent one: the message
    names the file, the event number and its byte offset."""


def is_final(tick):
    """frame_tick_t's end-of-run flag (the field is_final: "final" is a Java
    keyword, and lcm-gen --java refuses it)."""
    return bool(tick.is_final)


class _Scan:
    """The events of a log file, each checked before it is believed: the
    sync word, the event number (0, 1, 2, ...), lengths that the file can
    hold. No length is used to allocate more than the bytes that are there.
    After the iteration, `cut` says where a log cut short (a crash mid-write)
    ends, or is None."""

    def __init__(self, path):
        self.path = path
        self.cut = None
        self.events = 0  # whole events read

    def _fail(self, number, offset, what):
        raise LogError("%s: event %d at byte %d: %s" % (self.path, number, offset, what))

    def __iter__(self):
        with open(self.path, "rb") as f:
            st = os.fstat(f.fileno())
            size = st.st_size if stat.S_ISREG(st.st_mode) else None
            offset = number = 0
            while True:
                head = f.read(_HEADER.size)
                if not head:
                    return
                if len(head) < _HEADER.size or _HEADER.unpack(head)[0] != SYNC:
                    if not SYNC.to_bytes(4, "big").startswith(head[:4]):
                        self._fail(number, offset, "no LCM sync word (not a log, or a log written over)")
                    self.cut = "event %d at byte %d: header cut (%d bytes)" % (number, offset, len(head))
                    return
                yield from self._event(f, head, number, offset, size)
                if self.cut is not None:
                    return
                offset += _HEADER.size + self._lengths
                number += 1
                self.events = number

    def _event(self, f, head, number, offset, size):
        sync, got_number, utime, channel_len, data_len = _HEADER.unpack(head)
        if got_number != number:
            self._fail(number, offset, "event number %d%s" % (
                got_number, " (a second log starts here)" if got_number == 0 else ""))
        if not 0 < channel_len <= _MAX_CHANNEL:
            self._fail(number, offset, "impossible channel length %d" % channel_len)
        length = channel_len + data_len
        left = None if size is None else size - offset - _HEADER.size
        body = self._read(f, length if left is None else min(length, left))
        if len(body) < length:
            # Cut short, unless another event starts inside it: then its
            # length field is wrong (an edited log, or two logs spliced).
            start = body.find(SYNC.to_bytes(4, "big"))
            if start >= 0:
                self._fail(number, offset, "its length (%d bytes) runs over another event at byte %d" % (
                    length, offset + _HEADER.size + start))
            self.cut = "event %d at byte %d: cut (%d of %d bytes)" % (number, offset, len(body), length)
            return
        try:
            channel = body[:channel_len].decode("utf-8")
        except UnicodeDecodeError:
            self._fail(number, offset, "channel name is not text")
        self._lengths = length
        yield number, utime, channel, body[channel_len:], offset

    @staticmethod
    def _read(f, n):
        parts, got = [], 0
        while got < n:
            part = f.read(min(_PIECE, n - got))
            if not part:
                break
            parts.append(part)
            got += len(part)
        return b"".join(parts)


def events(path):
    """Yields (event number, timestamp [us], channel, data bytes) per log event.

    A log cut short (a crash mid-write) ends at its last whole event; bytes
    that are not a log, or a log whose lengths or event numbers disagree
    with its bytes (edited, two logs spliced), raise LogError."""
    for number, utime, channel, data, _ in _Scan(path):
        yield number, utime, channel, data


def decode(channel, data):
    """The message on a marsim channel, or None for other channels. Raises
    LogError when the bytes are not one whole message of the channel's type
    (followed by nothing, or by a keyed run's MAC)."""
    cls = CHANNELS.get(channel)
    if cls is None:
        return None
    try:
        msg = cls.decode(bytes(data))
        size = len(msg.encode())
    except Exception as e:  # lcm-gen's decoders raise struct.error, ValueError, ...
        raise LogError("%s message does not decode (%s: %s)" % (channel, type(e).__name__, e)) from None
    if len(data) not in (size, size + _MAC_BYTES):
        raise LogError("%s message of %d bytes in %d bytes of data" % (channel, size, len(data)))
    if channel == "MARSIM_TAYLOR" and not (
            msg.order >= 0 and msg.n_vars >= 0 and len(msg.coefficients) >= msg.n_vars * (msg.order + 1)):
        raise LogError("Taylor step of order %d, %d variables in %d coefficients" %
                       (msg.order, msg.n_vars, len(msg.coefficients)))
    return msg


def _messages(scan):
    """(timestamp [us], channel, message, data) per marsim message of a _Scan."""
    for number, utime, channel, data, offset in scan:
        try:
            msg = decode(channel, data)
        except LogError as e:
            raise LogError("%s: event %d at byte %d: %s" % (scan.path, number, offset, e)) from None
        if msg is not None:
            yield utime, channel, msg, data


def messages(path):
    """Yields (timestamp [us], channel, message) for every marsim message of a log."""
    for utime, channel, msg, _ in _messages(_Scan(path)):
        yield utime, channel, msg


def _numpy():
    """numpy, which load() and Run.dense() need (the rest does not)."""
    try:
        import numpy
    except ImportError:
        raise ImportError("marsim_log needs numpy (Debian: python3-numpy)") from None
    return numpy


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


class _Row:
    """One row of a record array: its fields by name, a vector field (r_I,
    coefficients) as a numpy array of its columns."""
    __slots__ = ("record", "vectors")

    def __init__(self, record, vectors):
        self.record, self.vectors = record, vectors

    def __getitem__(self, key):
        columns = self.vectors.get(key)
        if columns is None:
            return self.record[key]
        return _numpy().array([self.record[c] for c in columns])

    def __repr__(self):
        return repr(self.record)


_RECORDS = []  # the Records class, made on first use (it needs numpy)


def _records_type():
    """Record arrays whose fields are all 1-D, so that pandas takes them
    (pd.DataFrame(run.states): a vector field such as r_I is the columns
    r_I_x, r_I_y, r_I_z), while run.states["r_I"] is still the (n, 3) array
    and a row's row["r_I"] its 3 values."""
    if _RECORDS:
        return _RECORDS[0]
    np = _numpy()

    class Records(np.ndarray):
        def __array_finalize__(self, obj):
            self.vectors = getattr(obj, "vectors", {})

        def __getitem__(self, key):
            if isinstance(key, str):
                columns = self.vectors.get(key)
                if columns is None:
                    return np.asarray(super().__getitem__(key))
                return np.stack([np.asarray(super(Records, self).__getitem__(c)) for c in columns], axis=-1)
            got = super().__getitem__(key)
            return _Row(got, self.vectors) if isinstance(got, np.void) else got

        def __iter__(self):
            for i in range(len(self)):
                yield self[i]

    _RECORDS.append(Records)
    return Records


def _flat(nested):
    """A structured array with vector fields as Records of 1-D fields."""
    np = _numpy()
    names, formats, vectors = [], [], {}
    for name in nested.dtype.names:
        field = nested.dtype[name]
        if field.shape:
            n = field.shape[0]
            vectors[name] = [name + (("_x", "_y", "_z")[j] if n == 3 else "_%d" % j) for j in range(n)]
            names += vectors[name]
            formats += [field.base] * n
        else:
            names.append(name)
            formats.append(field)
    flat = np.zeros(len(nested), dtype=list(zip(names, formats)))
    for name in nested.dtype.names:
        for j, column in enumerate(vectors.get(name, [])):
            flat[column] = nested[name][:, j]
        if name not in vectors:
            flat[name] = nested[name]
    records = flat.view(_records_type())
    records.vectors = vectors
    return records


class Run:
    """A marsim log as numpy arrays (structured arrays, one row per message)."""

    def __init__(self, states, events, commands, taylor, summary, run_id, channels, truncated=None):
        self.states = states
        self.events = events
        self.commands = commands
        self.taylor = taylor
        self.summary = summary  # the run_summary_t message (typed fields), or None
        self.summary_json = summary.summary_json if summary is not None else None
        self.run_id = run_id
        self.channels = channels  # messages per channel
        self.truncated = truncated  # None, or where the log is cut short (a crash mid-write)
        # Frames of 0..last with no tick (a capture's lost packets, or a damaged log).
        self.missing_frames = int(states["frame"][-1]) + 1 - len(states) if len(states) else 0

    def dense(self, n=8):
        """The trajectory from the step telemetry: each step's polynomials at
        n + 1 evenly spaced points of [0, h]. Returns (t [s], x) with x's
        columns as STATE_VARIABLES; each step's last point is the next step's
        first (dense output, no gaps). Every method has it: a TSI step's
        Taylor series, a Runge-Kutta step's Hermite interpolant (the kind
        column of run.taylor; their accuracy in docs/trajectory.md)."""
        np = _numpy()
        rows = self.taylor
        ts, xs = [], []
        tau = np.linspace(0.0, 1.0, n + 1)
        coefficients = rows["coefficients"]
        for r, order, h, t0 in zip(coefficients, rows["order"], rows["h_s"], rows["t0_s"]):
            p = int(order)
            c = r[:7 * (p + 1)].reshape(7, p + 1)
            s = tau * h
            # Horner per variable, vectorised over the points.
            x = np.repeat(c[:, p:p + 1], len(s), axis=1)
            for k in range(p - 1, -1, -1):
                x = x * s + c[:, k:k + 1]
            ts.append(t0 + s)
            xs.append(x.T)
        if not ts:
            return np.zeros(0), np.zeros((0, 7))
        return np.concatenate(ts), np.concatenate(xs)


def _record(scan, run_id):
    """The record's messages of one run, by channel, each keyed by (run,
    frame, index) and kept as (message, data); the messages per channel; the
    run id. Raises LogError for two different messages under one key, no
    marsim message, or several runs without run_id."""
    # The record's messages by channel, each keyed by (run, frame, index).
    record = {"MARSIM_TICK": {}, "MARSIM_TAYLOR": {}, "MARSIM_EVENT": {}, "MARSIM_COMMAND": {},
              "MARSIM_SUMMARY": {}}
    channels = {}
    run_ids = set()
    path = scan.path
    for _, channel, m, data in _messages(scan):
        channels[channel] = channels.get(channel, 0) + 1
        kept = record.get(channel)
        if kept is None or (channel == "MARSIM_TICK" and m.frame < 0):
            continue  # not the record, or the start-up handshake (in a capture)
        run_ids.add(m.run_id)
        if run_id is None or m.run_id == run_id:
            # The first copy; a capture holds resent ones too (the same bytes).
            key = (m.run_id, getattr(m, "frame", -1), getattr(m, "index", -1))
            first = kept.setdefault(key, (m, data))
            if first[1] != data:
                raise LogError("%s: two different %s messages for frame %d index %d (run %d)" %
                               (path, channel, key[1], key[2], key[0]))
    if not channels:
        raise LogError("%s: no marsim message in the file%s" % (path, " (%s)" % scan.cut if scan.cut else ""))
    if run_id is None and len(run_ids) > 1:
        raise LogError("%s: messages of %d runs (run ids %s): pass run_id" %
                       (path, len(run_ids), ", ".join(str(i) for i in sorted(run_ids))))
    if run_id is None and run_ids:
        run_id = next(iter(run_ids))
    elif run_id is not None and run_id not in run_ids:
        raise LogError("%s: no message of run %d (run ids %s)" %
                       (path, run_id, ", ".join(str(i) for i in sorted(run_ids)) or "none"))
    return record, channels, run_id


def load(path, run_id=None):
    """Reads a marsim log: returns a Run with
      states    per frame tick: frame, t_s, r_I (3), v_I (3), mass_kg, altitude_km, ...,
                phase (0 burn, 1 coast, 2 ended), is_final
      events    frame, index, t_s, kind, detail, r_I, v_I, mass_kg
      commands  frame, t_s, engine_on, cutoff_t_s, throttle, mode, eps_rad, psi_rad,
                pitch_rad, azimuth_rad
      taylor    frame, index, t0_s, h_s, order, n_vars, coefficients (n_vars x (order+1),
                variable-major, zero-padded to the largest order in the log), kind
                ("taylor": a TSI step's series; "hermite5", "hermite3": a Runge-Kutta
                step's interpolant; all in the same power basis)
    each sorted by frame (then index), as the logger wrote them.

    A capture of the bus (lcm-logger) reads the same: the start-up
    handshake's ticks and the resent copies it holds are left out (the first
    copy of each message is kept), and the record is put in frame order. A
    log holding several runs raises LogError naming their run ids, unless
    run_id says which one to read.

    run.truncated is None for a whole run, else where the log is cut short
    (a crash mid-write; the arrays hold what is there). A file that is not a
    consistent marsim log raises LogError (docs/python.md), nothing else."""
    np = _numpy()
    scan = _Scan(path)
    record, channels, run_id = _record(scan, run_id)
    # In frame (then index) order; one run's keys differ only there.
    ticks, steps, evs, cmds, summaries = ([kept[k][0] for k in sorted(kept)] for kept in record.values())
    summary = summaries[-1] if summaries else None
    cut = scan.cut
    if cut is None and (summary is None or not ticks or not is_final(ticks[-1])):
        # Whole events, but not the whole run: cut at an event boundary.
        cut = "after event %d: %s (the run did not finish, or the log is cut)" % (
            scan.events - 1, "no summary" if ticks and is_final(ticks[-1]) else "no final frame")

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
    kind_width = max([len(s.kind) for s in steps] or [1])
    taylor = np.zeros(len(steps), dtype=[("frame", "i8"), ("index", "i4"), ("t0_s", "f8"),
                                         ("h_s", "f8"), ("order", "i4"), ("n_vars", "i4"),
                                         ("coefficients", "f8", (width,)), ("kind", "U%d" % kind_width)])
    for i, s in enumerate(steps):
        taylor[i] = (s.frame, s.index, s.t0_s, s.h_s, s.order, s.n_vars,
                     list(s.coefficients) + [0.0] * (width - len(s.coefficients)), s.kind)

    kinds = max([len(e.kind) for e in evs] or [1])
    details = max([len(e.detail) for e in evs] or [1])
    events_ = np.zeros(len(evs), dtype=[("frame", "i8"), ("index", "i4"), ("t_s", "f8"),
                                        ("kind", "U%d" % kinds), ("detail", "U%d" % details),
                                        ("r_I", "f8", 3), ("v_I", "f8", 3), ("mass_kg", "f8")])
    for i, e in enumerate(evs):
        events_[i] = (e.frame, e.index, e.t_s, e.kind, e.detail, e.r_I, e.v_I, e.mass_kg)

    reasons = max([len(c.target_unreachable) for c in cmds] or [1])
    commands = np.zeros(len(cmds), dtype=[("frame", "i8"), ("t_s", "f8"), ("engine_on", "?"),
                                          ("cutoff_t_s", "f8"), ("throttle", "f8"), ("mode", "i1"),
                                          ("eps_rad", "f8"), ("psi_rad", "f8"), ("pitch_rad", "f8"),
                                          ("azimuth_rad", "f8"), ("target_unreachable", "U%d" % reasons)])
    for i, c in enumerate(cmds):
        commands[i] = (c.frame, c.t_s, c.engine_on, c.cutoff_t_s, c.throttle, c.mode, c.eps_rad,
                       c.psi_rad, c.pitch_rad, c.azimuth_rad, c.target_unreachable)

    return Run(_flat(states), _flat(events_), _flat(commands), _flat(taylor), summary, run_id, channels, cut)
