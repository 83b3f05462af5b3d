"""marsim_log on a seeded corpus of damaged logs (tests/log_mutations.py):
truncations, splices of two logs, flipped bytes, changed length fields,
huge counts, the empty file, /dev/zero. Each must end, within a time and
memory bound (resource.setrlimit, signal.alarm), in LogError naming the
file (and the event and byte at fault, where one is), or in a correct
result: a cut log read as its whole events with `truncated` saying where
(never a splice or an edited length read as a cut), any other log read
whole (a flipped byte may change a number, or say the run is not whole). Anything else (struct.error, ValueError,
MemoryError, a hang, a partial read without a word) fails.

    python_fuzz.py LOG_A LOG_B [N] [--report]

--report counts the outcomes by kind instead of failing at the first."""
import itertools
import resource
import signal
import sys
import tempfile
import time

import log_mutations
import marsim_log

MEMORY = 256 << 20   # bytes of address space for the whole process
SECONDS_PER_MB = 1.0


class Timeout(Exception):
    pass


def on_alarm(signum, frame):
    raise Timeout()


def outcome(path, size, whole):
    """'ok', 'cut', 'LogError', or what else happened, for one file."""
    signal.signal(signal.SIGALRM, on_alarm)
    signal.alarm(max(2, int(SECONDS_PER_MB * size / 1e6) + 1))
    try:
        run = marsim_log.load(path)
    except marsim_log.LogError as e:
        return "LogError" if path in str(e) else "LogError not naming the file: %s" % e
    except Timeout:
        return "timeout"
    except Exception as e:  # what the reader must never let out
        return "%s.%s" % (type(e).__module__, type(e).__name__)
    finally:
        signal.alarm(0)
    if getattr(run, "truncated", None):
        n = len(run.states)
        prefix = n <= len(whole.states) and (whole.states[:n] == run.states).all()
        return "cut" if prefix else "cut, not a prefix of the run"
    if len(run.states) == len(whole.states) and run.summary is not None:
        return "ok"
    if getattr(run, "missing_frames", 0) > 0:
        return "frames missing"  # said, not silent
    return "partial: %d of %d states%s" % (len(run.states), len(whole.states),
                                          "" if run.summary is not None else ", no summary")


# What each kind may end in: a truncation may be read as cut; a flipped
# byte inside a number is no error a reader can see (in a final flag or a
# channel name it makes the run unfinished, cut, or lose a frame, which
# Run.missing_frames says).
ALLOWED = {"truncate": {"LogError", "cut", "ok"},
           "flip": {"LogError", "ok", "cut", "cut, not a prefix of the run", "frames missing"}}


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    report = "--report" in sys.argv
    log_a, log_b = args[0], args[1]
    n = int(args[2]) if len(args) > 2 else 300
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))
    whole = marsim_log.load(log_a)
    a, b = open(log_a, "rb").read(), open(log_b, "rb").read()
    counts, failures = {}, []
    start = time.time()
    cases = itertools.chain(log_mutations.corpus(a, b, 19, n), [("dev_zero", "zero", None)])
    with tempfile.NamedTemporaryFile(suffix=".lcmlog") as f:
        for name, kind, data in cases:
            path = "/dev/zero" if data is None else f.name
            if data is not None:
                f.seek(0)
                f.truncate()
                f.write(data)
                f.flush()
            got = outcome(path, len(a) if data is None else len(data), whole)
            grouped = (kind, got.split(":")[0])
            counts[grouped] = counts.get(grouped, 0) + 1
            if got not in ALLOWED.get(kind, {"LogError"}):
                failures.append("%s: %s" % (name, got))
    for (kind, got), c in sorted(counts.items()):
        print("%-9s %-40s %d" % (kind, got, c))
    print("%d logs in %.1f s, %d wrong" % (sum(counts.values()), time.time() - start, len(failures)))
    for line in failures[:20]:
        print("FAIL:", line)
    return 0 if report or not failures else 1


if __name__ == "__main__":
    sys.exit(main())
