#!/usr/bin/env python3
"""The router between emulated hosts (tests/hosts.sh): it forwards LCM's
multicast datagrams from each host's link to every other host's link, each
held DELAY ms and dropped with probability LOSS, independently for every
receiving link. It stands in for `tc qdisc ... netem delay D loss P`, which
needs the kernel's sch_netem (absent in some containers).

    lan_relay.py --delay-ms D --loss P [--seed N] [--ready FILE] ADDR...

ADDR: the router's own address on each link (a /24: a datagram from an
address of that /24 came in on that link). On SIGTERM it prints
"relay: forwarded N, dropped M" on stderr and exits 0.
"""
import argparse
import heapq
import random
import select
import signal
import socket
import sys
import time


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--group", default="239.255.76.67")
    ap.add_argument("--port", type=int, default=7667)
    ap.add_argument("--delay-ms", type=float, default=0.0)
    ap.add_argument("--loss", type=float, default=0.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--ready", help="file written once the relay listens")
    ap.add_argument("address", nargs="+")
    a = ap.parse_args(argv)
    if not a.delay_ms >= 0:
        ap.error(f"--delay-ms must be >= 0, not {a.delay_ms}")
    if not 0 <= a.loss < 1:
        ap.error(f"--loss must be in [0, 1), not {a.loss}")
    return a


def listener(group, port, addresses):
    rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    rx.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    rx.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 8 << 20)
    rx.bind((group, port))
    for a in addresses:
        mreq = socket.inet_aton(group) + socket.inet_aton(a)
        rx.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP, mreq)
    rx.setblocking(False)
    return rx


def sender(address):
    tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    tx.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF, socket.inet_aton(address))
    tx.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, 1)
    tx.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_LOOP, 0)
    tx.bind((address, 0))
    return tx


def link_of(source, addresses):
    """The router address whose /24 holds source (None: not a host's)."""
    net = source.rsplit(".", 1)[0]
    for a in addresses:
        if a.rsplit(".", 1)[0] == net and a != source:
            return a
    return None


def relay(a):
    rx = listener(a.group, a.port, a.address)
    tx = {addr: sender(addr) for addr in a.address}
    rng = random.Random(a.seed)
    delay_s = a.delay_ms / 1000.0
    queue, seq = [], 0  # (due [s], seq, out address, datagram)
    counts = {"forwarded": 0, "dropped": 0}
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    if a.ready:
        open(a.ready, "w").close()
    while not stop:
        timeout = max(0.0, queue[0][0] - time.monotonic()) if queue else 0.2
        try:
            select.select([rx], [], [], timeout)
        except InterruptedError:
            continue
        while True:
            try:
                data, (source, _) = rx.recvfrom(65536)
            except BlockingIOError:
                break
            came_in = link_of(source, a.address)
            if came_in is None:
                continue
            for out in a.address:
                if out == came_in:
                    continue
                if rng.random() < a.loss:
                    counts["dropped"] += 1
                    continue
                seq += 1
                heapq.heappush(queue, (time.monotonic() + delay_s, seq, out, data))
        now = time.monotonic()
        while queue and queue[0][0] <= now:
            _, _, out, data = heapq.heappop(queue)
            tx[out].sendto(data, (a.group, a.port))
            counts["forwarded"] += 1
    print(f"relay: forwarded {counts['forwarded']}, dropped {counts['dropped']}", file=sys.stderr)


if __name__ == "__main__":
    relay(parse_args(sys.argv[1:]))
