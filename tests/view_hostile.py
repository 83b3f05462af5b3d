"""marsim-view under hostile traffic (tests/view_hostile.sh): a real run's
messages come through --from-socket (as the relay of run.sh --view sends
them), and between its halves forged packets and connections: fragments
that declare huge messages, many partial messages, a tick of another run at
frame 0, and many HTTP connections. The viewer's memory and threads stay
bounded and its state is the real run's throughout.

usage: view_hostile.py MARSIM_VIEW RUN.lcmlog OUT_DIR
Exit 0 when every check passes, 1 at the first that fails."""
import json
import os
import socket
import struct
import subprocess
import sys
import time
import urllib.error
import urllib.request

import marsim_log

view_exe, log_path, out_dir = sys.argv[1:4]
RSS_MAX_KB = 100 * 1024
THREADS_MAX = 16 + 8  # marsim-view's MAX_CLIENTS, plus its own few
SENDER = socket.inet_aton("127.0.0.1") + struct.pack(">H", 40000)
FORGER = socket.inet_aton("127.0.0.2") + struct.pack(">H", 40001)
seq = [0]


def expect(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        sys.exit(1)


def proc_status(pid):
    out = {}
    for line in open("/proc/%d/status" % pid):
        k, _, v = line.partition(":")
        out[k] = v.split()
    return int(out["VmRSS"][0]), int(out["Threads"][0])


def packets(channel, data, frag=1400):
    """LCM's UDP packets of one message: LC02 if small, else LC03 fragments."""
    seq[0] += 1
    ch = channel.encode() + b"\0"
    if len(ch) + len(data) <= frag:
        return [struct.pack(">II", 0x4C433032, seq[0]) + ch + data]
    chunks = [data[i:i + frag] for i in range(0, len(data), frag)]
    out, off = [], 0
    for n, c in enumerate(chunks):
        out.append(struct.pack(">IIIIHH", 0x4C433033, seq[0], len(data), off, n, len(chunks))
                   + (ch if n == 0 else b"") + c)
        off += len(c)
    return out


def status(url):
    return json.load(urllib.request.urlopen(url + "status", timeout=5))


def settle(url, what, key, want=None, seconds=20):
    """Waits until status[key] stops changing (or equals want)."""
    last, t_end = None, time.monotonic() + seconds
    while time.monotonic() < t_end:
        s = status(url)
        if (want is not None and s[key] == want) or (want is None and s[key] == last):
            return s
        last = s[key]
        time.sleep(0.3)
    sys.exit("FAIL  %s: %s never settled (%s)" % (what, key, last))


events = list(marsim_log.events(log_path))
ticks = [marsim_log.decode(ch, d) for _, _, ch, d in events if ch == "MARSIM_TICK"]
run_id = ticks[0].run_id
n_log = {}
for _, _, ch, _ in events:
    n_log[ch] = n_log.get(ch, 0) + 1
half = next(i for i, (_, _, ch, d) in enumerate(events)
            if ch == "MARSIM_TICK" and marsim_log.decode(ch, d).frame == len(ticks) // 2)
largest = max(len(d) for _, _, _, d in events)
print("the log: run %d, %d messages (the largest %d bytes), %d ticks" % (run_id, len(events), largest, len(ticks)))

sock_path = os.path.join(out_dir, "lcm.sock")
url_file = os.path.join(out_dir, "hostile.url")
view = subprocess.Popen([view_exe, "--from-socket", sock_path, "--port", "0", "--url-file", url_file],
                        stdout=subprocess.DEVNULL)
out = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
held = []
try:
    for _ in range(200):
        if os.path.exists(url_file) and os.path.exists(sock_path):
            break
        time.sleep(0.05)
    url = open(url_file).read().strip()

    def send(sender, pkts):
        for p in pkts:
            out.sendto(sender + p, sock_path)

    for _, _, ch, d in events[:half]:
        send(SENDER, packets(ch, d))
    s = settle(url, "the first half", "ticks", len(ticks) // 2)
    rss0, threads0 = proc_status(view.pid)
    print("first half of the run: %d ticks; RSS %d kB, %d threads" % (s["ticks"], rss0, threads0), flush=True)

    # (1) Fragments that declare messages of 256 MB: one 40-byte packet each.
    for i in range(4):
        seq[0] += 1
        body = b"MARSIM_TICK\0" + b"x" * 8
        send(FORGER, [struct.pack(">IIIIHH", 0x4C433033, seq[0], (1 << 28) - 1, 0, 0, 65535) + body])
    time.sleep(1.0)
    rss, threads = proc_status(view.pid)
    expect(rss < RSS_MAX_KB, "4 fragments declaring 256 MB messages: RSS %d kB (< %d)" % (rss, RSS_MAX_KB))

    # (2) Many partial messages, each declaring 4 MB and sending 16 fragments of 60 kB.
    for i in range(100):
        seq[0] += 1
        for n in range(16):
            body = (b"MARSIM_TAYLOR\0" if n == 0 else b"") + b"y" * 60000
            send(FORGER, [struct.pack(">IIIIHH", 0x4C433033, seq[0], 4 << 20, n * 60000, n, 70) + body])
    time.sleep(1.0)
    rss, threads = proc_status(view.pid)
    s = status(url)
    expect(rss < RSS_MAX_KB and s.get("partials", 1 << 30) <= 8,
           "100 partial messages of 960 kB sent: RSS %d kB, %s kept" % (rss, s.get("partials")))

    # (3) A plausible tick of another run at frame 0 while the real run flies.
    fake = marsim_log.decode("MARSIM_TICK", [d for _, _, ch, d in events if ch == "MARSIM_TICK"][0])
    fake.run_id = fake.state.run_id = run_id + 1
    send(FORGER, packets("MARSIM_TICK", fake.encode()))
    time.sleep(0.5)
    s = status(url)
    expect(s["run_id"] == run_id and s["runs"] == 1 and s["foreign"] >= 1,
           "a forged frame-0 tick of run %d: the view stays on run %s (runs %d, foreign %d)"
           % (fake.run_id, s["run_id"], s["runs"], s["foreign"]))

    # (4) Many connections: 150 that send nothing, 20 event streams.
    for i in range(150):
        c = socket.create_connection(("127.0.0.1", int(url.rsplit(":", 1)[1].strip("/"))), timeout=5)
        held.append(c)
    for i in range(20):
        c = socket.create_connection(("127.0.0.1", int(url.rsplit(":", 1)[1].strip("/"))), timeout=5)
        c.sendall(b"GET /events HTTP/1.1\r\nHost: x\r\n\r\n")
        held.append(c)
    t_end, most = time.monotonic() + 2.0, 0
    while time.monotonic() < t_end:
        most = max(most, proc_status(view.pid)[1])
        time.sleep(0.1)
    refused = 0
    for c in held:
        c.settimeout(0.05)
        try:
            refused += c.recv(64).startswith(b"HTTP/1.1 503")
        except OSError:
            pass
    expect(most <= THREADS_MAX and refused >= 150,
           "170 connections at once: at most %d threads (<= %d), %d answered 503" % (most, THREADS_MAX, refused))
    for c in held:
        c.close()
    held = []
    for _ in range(50):  # the slots come back once the connections close
        try:
            s = status(url)
            break
        except (OSError, urllib.error.HTTPError):
            time.sleep(0.1)
    else:
        sys.exit("FAIL  /status does not answer after the connections closed")

    # The rest of the run: all of it arrives, and nothing of the forgeries.
    for _, _, ch, d in events[half:]:
        send(SENDER, packets(ch, d))
    s = settle(url, "the whole run", "final", True)
    time.sleep(0.5)
    s = status(url)
    rss, threads = proc_status(view.pid)
    expect(s["run_id"] == run_id and s["runs"] == 1 and s["ticks"] == n_log["MARSIM_TICK"]
           and s["steps"] == n_log["MARSIM_TAYLOR"] and s["events"] == n_log["MARSIM_EVENT"],
           "after the forgeries the view holds the real run %s: %d ticks, %d steps, %d events (the log: %d, %d, %d)"
           % (s["run_id"], s["ticks"], s["steps"], s["events"], n_log["MARSIM_TICK"], n_log["MARSIM_TAYLOR"],
              n_log["MARSIM_EVENT"]))
    expect(rss < RSS_MAX_KB, "RSS at the end %d kB (at half the run %d kB); %d threads" % (rss, rss0, threads))
    # What a page is sent: one run, the real one, with every tick.
    items, r = [], urllib.request.urlopen(url + "events", timeout=10)
    while sum(i["type"] == "tick" for i in items) < n_log["MARSIM_TICK"]:
        line = r.readline()
        if line.startswith(b"data: "):
            items += json.loads(line[6:])
    runs = [i for i in items if i["type"] == "run"]
    r.close()
    expect(len(runs) == 1 and runs[0]["run_id"] == run_id and "lcm.sock" not in runs[0]["source"],
           "the page is sent one run, %s, from %r" % ([i["run_id"] for i in runs], runs[0]["source"]))

    # Once the run is over, a new run's frame 0 does start the page afresh.
    send(FORGER, packets("MARSIM_TICK", fake.encode()))
    time.sleep(0.5)
    s = status(url)
    expect(s["run_id"] == fake.run_id and s["runs"] == 2, "after the final tick a new run's frame 0 is shown: %s"
           % s["run_id"])
finally:
    for c in held:
        c.close()
    view.kill()
    view.wait()
print("hostile traffic: every check passed")
