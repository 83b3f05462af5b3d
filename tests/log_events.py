"""Editing LCM logs in tests: read a log's events (marsim_log.events) into a
list, change it, write it back numbered 0, 1, 2, ... as a log must be."""
import struct

import marsim_log


def read(path):
    """[timestamp [us], channel, data (bytearray)] per event, in order."""
    return [[ts, ch, bytearray(data)] for _, ts, ch, data in marsim_log.events(path)]


def write(path, events):
    """Writes (timestamp, channel, data) events as an LCM log."""
    with open(path, "wb") as f:
        for n, (ts, ch, data) in enumerate(events):
            c = ch.encode()
            f.write(struct.pack(">Iqqii", marsim_log.SYNC, n, ts, len(c), len(data)) + c + bytes(data))
