"""marsim_log.load on what a capture of the bus holds, made from a run's log:
the start-up handshake's tick, resent copies, other channels and receive
order give the run's own arrays; two runs in one file need run_id.

usage: python_capture.py LOG_A LOG_B   (two runs with different run ids)
"""
import os
import struct
import sys
import tempfile

import numpy as np

import marsim_log
from log_events import write

log_a, log_b = sys.argv[1:3]
failures = []


def expect(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def same(a, b):
    return (len(a.states) == len(b.states) and np.array_equal(a.states, b.states) and
            np.array_equal(a.taylor, b.taylor) and np.array_equal(a.events, b.events) and
            np.array_equal(a.commands, b.commands) and a.summary_json == b.summary_json and
            a.run_id == b.run_id)


ev_a = [(ts, ch, data) for _, ts, ch, data in marsim_log.events(log_a)]
ev_b = [(ts, ch, data) for _, ts, ch, data in marsim_log.events(log_b)]
run_a, run_b = marsim_log.load(log_a), marsim_log.load(log_b)
expect(run_a.run_id != run_b.run_id, "two runs with run ids %d and %d" % (run_a.run_id, run_b.run_id))

# A capture: the handshake tick (frame -1) first, each frame's record as it
# arrives (the tick after the Taylor steps it counts), every tenth message
# resent, an acknowledgement-like message on another channel.
tick0 = next(d for _, ch, d in ev_a if ch == "MARSIM_TICK")
handshake = bytearray(tick0)
handshake[16:24] = struct.pack(">q", -1)  # frame, after the fingerprint and run_id
capture = [(0, "MARSIM_TICK", bytes(handshake))]
for i, e in enumerate(reversed(ev_a)):  # receive order other than the log's
    capture.append(e)
    if i % 10 == 0:
        capture.append(e)
    if i % 50 == 0:
        capture.append((0, "MARSIM_ACK_LIKE", b"\x00" * 12))
tmp = tempfile.mkdtemp()
cap = os.path.join(tmp, "capture.lcmlog")
write(cap, capture)
run_c = marsim_log.load(cap)
expect(same(run_c, run_a), "a capture (handshake, resends, other channels, any order) reads as the run's log: "
       "%d states, %d Taylor steps" % (len(run_c.states), len(run_c.taylor)))
expect(run_c.channels["MARSIM_TICK"] > len(run_c.states), "channels counts the capture's copies too")

# Two runs in one capture: an error naming both, unless run_id says which.
both = os.path.join(tmp, "both.lcmlog")
write(both, [e for pair in zip(ev_a, ev_b) for e in pair])
try:
    marsim_log.load(both)
    expect(False, "two runs in one file raise LogError")
except marsim_log.LogError as e:
    expect(str(run_a.run_id) in str(e) and str(run_b.run_id) in str(e), "two runs in one file: %s" % e)
expect(same(marsim_log.load(both, run_id=run_a.run_id), run_a) and
       same(marsim_log.load(both, run_id=run_b.run_id), run_b), "run_id picks either run of the two")
try:
    marsim_log.load(log_a, run_id=run_a.run_id + 1)
    expect(False, "a run id the log does not hold raises LogError")
except marsim_log.LogError as e:
    expect(True, "a run id the log does not hold: %s" % e)

print("%d failed" % len(failures))
sys.exit(1 if failures else 0)
