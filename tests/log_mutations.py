"""A deterministic corpus of damaged LCM logs, made from two real runs' logs
(tests/log_fuzz.sh, tests/python_fuzz.py): seeded mutations of the kinds a
reader meets or must survive. Standard library only.

    for name, kind, data in log_mutations.corpus(log_a_bytes, log_b_bytes, seed, n): ...

kinds: "truncate" (cut at a byte: a crash mid-write), "splice" (one log
cut anywhere, the start of another appended), "flip" (1-4 bytes changed),
"length" (one event's channel or data length changed), "count" (a message's
array count or string length made huge or negative), "empty" (no bytes).
Every mutation but "truncate" (and a flip that leaves the bytes a log) is a
log no reader may read silently as whole or as cut short."""
import random
import struct

SYNC = 0xEDA1DA01
HEADER = struct.Struct(">IqqII")
KINDS = ("truncate", "splice", "flip", "length", "count")

# Where, in a message's data (after the 8-byte fingerprint), the counts and
# string lengths are (lcmtypes/*.lcm): taylor_step_t's n_coefficients,
# event_t's kind length, run_summary_t's scenario length.
COUNT_FIELDS = {"MARSIM_TAYLOR": 8 + 8 + 8 + 4 + 8 + 8 + 4 + 4, "MARSIM_EVENT": 8 + 8 + 8 + 4 + 8,
                "MARSIM_SUMMARY": 8 + 8}
HUGE = (0x7FFFFFFF, 0x40000000, 0x10000000, -1, -0x80000000, 0)


def event_offsets(log):
    """[(offset, channel, data offset, data length)] of each event of a whole log."""
    out, at = [], 0
    while at + HEADER.size <= len(log):
        sync, _, _, channel_len, data_len = HEADER.unpack_from(log, at)
        assert sync == SYNC, "not a whole log at byte %d" % at
        channel = log[at + HEADER.size:at + HEADER.size + channel_len].decode()
        out.append((at, channel, at + HEADER.size + channel_len, data_len))
        at += HEADER.size + channel_len + data_len
    return out


def _mutate(kind, a, b, events, rng):
    if kind == "truncate":
        return a[:rng.randrange(1, len(a))]
    if kind == "splice":
        return a[:rng.randrange(1, len(a))] + b[:rng.randrange(HEADER.size, len(b) + 1)]
    m = bytearray(a)
    if kind == "flip":
        for _ in range(rng.randint(1, 4)):
            m[rng.randrange(len(m))] ^= 1 << rng.randrange(8)
        return bytes(m)
    if kind == "length":
        at, _, _, data_len = events[rng.randrange(len(events))]
        field = at + rng.choice((20, 24))
        old = struct.unpack_from(">I", m, field)[0]
        new = rng.choice((old + rng.randint(1, 64), max(old - rng.randint(1, 64), 0), rng.getrandbits(32),
                          old + 32))
        struct.pack_into(">I", m, field, new & 0xFFFFFFFF if new != old else old + 1)
        return bytes(m)
    # count: a message's array count or string length
    at, channel, data_at, _ = rng.choice([e for e in events if e[1] in COUNT_FIELDS])
    struct.pack_into(">i", m, data_at + COUNT_FIELDS[channel], rng.choice(HUGE))
    return bytes(m), channel


def corpus(a, b, seed, n):
    """n seeded mutations of log a (b: a second log, for splices), plus an
    empty file: yields (name, kind, bytes); a count's name ends with the
    channel of the message changed."""
    rng = random.Random(seed)
    events = event_offsets(a)
    yield "empty", "empty", b""
    for i in range(n):
        kind = KINDS[i % len(KINDS)]
        data = _mutate(kind, a, b, events, rng)
        if kind == "count":  # named with the channel of the message changed
            data, channel = data
            yield "count_%04d_%s" % (i, channel), kind, data
        else:
            yield "%s_%04d" % (kind, i), kind, data
