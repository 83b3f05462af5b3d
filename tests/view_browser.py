"""The live view in a real headless Chromium: the page loads, receives a run
as it flies (scripts/run.sh --view), and a screenshot shows the trajectory.

usage: view_browser.py CHROMIUM MARSIM_VIEW OUT_DIR SCREENSHOT -- RUN_COMMAND...
Exit 0 when every check passes, 1 otherwise."""
import json
import os
import re
import signal
import subprocess
import sys
import threading
import time
import urllib.request

import cdp
import marsim_log

chrome, view_exe, out_dir, shot = sys.argv[1:5]
run_cmd = sys.argv[sys.argv.index("--") + 1:]
failures = []


def expect(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        failures.append(what)


def classify(png, rects):
    """Pixels of the 3D view by colour: burn (cyan), coast (yellow), Mars (rust)."""
    w, h, px = cdp.read_png(png)
    scene_w, _, (ox0, oy0, ox1, oy1) = rects
    burn = coast = mars = 0
    for y in range(h):
        row = px[y]
        for x in range(min(w, scene_w)):
            if ox0 <= x < ox1 and oy0 <= y < oy1:
                continue  # the text overlay (its legend has both path colours)
            r, g, b = row[x]
            if r < 90 and g > 150 and b > 170:
                burn += 1
            elif r > 180 and g > 140 and b < 90:
                coast += 1
            elif r > 90 and r > 1.5 * g and r > 1.8 * b:
                mars += 1
    return burn, coast, mars


RECTS = """JSON.stringify([document.getElementById('scene').clientWidth, document.getElementById('scene').clientHeight,
  (() => { const r = document.getElementById('overlay').getBoundingClientRect();
           return [Math.floor(r.left), Math.floor(r.top), Math.ceil(r.right) + 4, Math.ceil(r.bottom) + 4]; })()])"""


def view_state(b):
    return json.loads(b.eval("JSON.stringify(window.marsimView || null)") or "null")


def wait_rendered(b, what):
    for _ in range(300):
        s = view_state(b)
        if s and s["renders"] > 0:
            return s
        time.sleep(0.1)
    sys.exit("the page never rendered (%s)" % what)


t_start = time.monotonic()
b = cdp.Chromium(chrome, 1400, 900)
run = idle = None
try:
    b.call("Target.getTargets", session=False, timeout=30)
    print("chromium up after %.1f s" % (time.monotonic() - t_start), flush=True)
    # The control: the same page from a viewer that hears no run (an unused
    # port) shows Mars and no trajectory. It also warms the browser's cache.
    url_file = os.path.join(out_dir, "idle.url")
    idle = subprocess.Popen([view_exe, "--lcm-url", "udpm://239.255.76.67:7699?ttl=0", "--port", "0",
                             "--url-file", url_file], stdout=subprocess.DEVNULL)
    for _ in range(200):
        if os.path.exists(url_file):
            break
        time.sleep(0.05)
    b.open(open(url_file).read().strip())
    s = wait_rendered(b, "control")
    expect(bool(s and s["webgl"]), "the page runs with WebGL (%.1f s): %s" % (time.monotonic() - t_start, s))
    time.sleep(0.5)
    rects = json.loads(b.eval(RECTS))
    scene = (0, 0, rects[0], rects[1])  # the 3D view: the pixels the check counts
    early = b.screenshot(os.path.join(out_dir, "view_control.png"), scene)
    early_points = view_state(b)["points"]
    idle.terminate()
    idle.wait()
    idle = None

    # Hold the page after the run, and the run until the page watches it.
    env = dict(os.environ, MARSIM_VIEW_HOLD="1", MARSIM_VIEW_WAIT="60")
    run = subprocess.Popen(run_cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env, text=True,
                           start_new_session=True)
    control = classify(early, rects)  # while run.sh starts
    url = None
    lines = []
    for line in run.stdout:
        lines.append(line)
        m = re.search(r"live view at (http://127\.0\.0\.1:\d+/)", line)
        if m:
            url = m.group(1)
            break
    expect(url is not None, "run.sh --view printed the page's URL: %s" % url)
    if url is None:
        sys.exit("".join(lines))
    # The rest of run.sh's output, in the background.
    threading.Thread(target=lambda: lines.extend(run.stdout), daemon=True).start()

    b.open(url)
    wait_rendered(b, url)
    print("the run's page is up after %.1f s" % (time.monotonic() - t_start), flush=True)

    # Live: the drawn path grows while the run flies.
    seen = []
    deadline = time.monotonic() + 45
    while time.monotonic() < deadline:
        s = view_state(b)
        if s and (not seen or s["drawnPoints"] != seen[-1][1]):
            seen.append((s["final"], s["drawnPoints"]))
        if s and s["final"] and s["drawnPoints"] == s["points"]:
            break
        time.sleep(0.3)
    growing = [p for f, p in seen if not f and p > 0]
    expect(len(set(growing)) >= 3, "the path was drawn growing during the run: %s" % [p for _, p in seen][:12])
    expect(bool(s and s["final"]), "the page saw the final tick (%.1f s)" % (time.monotonic() - t_start))

    # Everything the log holds arrived and is drawn.
    log = os.path.join(out_dir, "run", "run.lcmlog")
    for _ in range(50):  # the logger has finished once run.sh printed its outputs
        if any("outputs:" in l for l in lines):
            break
        time.sleep(0.1)
    count = {}
    for _, _, ch, _ in marsim_log.events(log):
        count[ch] = count.get(ch, 0) + 1
    time.sleep(0.5)
    s = view_state(b)
    expect(s["steps"] == count.get("MARSIM_TAYLOR") and s["ticks"] == count.get("MARSIM_TICK")
           and s["events"] == count.get("MARSIM_EVENT"),
           "page has %d Taylor steps, %d ticks, %d events; the log %d, %d, %d"
           % (s["steps"], s["ticks"], s["events"], count.get("MARSIM_TAYLOR"), count.get("MARSIM_TICK"),
              count.get("MARSIM_EVENT")))
    expect(s["drawnPoints"] == 9 * s["steps"], "drawn path: %d dense-output points (9 per step)" % s["drawnPoints"])
    expect(len(s.get("kinds", [])) == 1, "the legend names the steps' one kind of polynomials: %s" % s.get("kinds"))
    phase = b.eval("document.getElementById('phase').textContent")
    # Every event is listed, the atmosphere sections folded into groups.
    events = b.eval("document.querySelectorAll('#eventlist li:not(.sections)').length")
    lines_shown = b.eval("document.getElementById('eventlist').children.length")
    expect("ended" in phase and events == count.get("MARSIM_EVENT"),
           "phase %r, %s events listed in %s lines" % (phase, events, lines_shown))
    expect(lines_shown < events, "the atmosphere-section events are folded (%s lines for %s events)"
           % (lines_shown, events))
    side = json.loads(b.eval("JSON.stringify([document.getElementById('side').scrollWidth, "
                             "document.getElementById('side').clientWidth])"))
    # (Headless Chromium's scrollbars overlay the content, so this cannot see
    # the 15 px a desktop scrollbar took from the old fixed 404 px plots; it
    # does catch content wider than the panel.)
    expect(side[0] <= side[1], "the side panel's content is not wider than it (%d px, panel %d px)" % tuple(side))
    source = b.eval("document.getElementById('source').textContent")
    expect("lcm.sock" not in source and "/tmp/" not in source, "the page names no socket path: %r" % source)

    # Let the last frames render, then the screenshot.
    r0 = s["renders"]
    for _ in range(50):
        if view_state(b)["renders"] >= r0 + 3:
            break
        time.sleep(0.1)
    b.screenshot(shot)  # the whole page, for people
    png = b.screenshot(os.path.join(out_dir, "view_scene.png"), scene)
    t_shot = time.monotonic()
    burn0, coast0, mars0 = control
    burn, coast, mars = classify(png, rects)
    print("screenshots classified in %.1f s" % (time.monotonic() - t_shot))
    print("pixels without a run: burn %d, coast %d, Mars %d; after the run: burn %d, coast %d, Mars %d (%s)"
          % (burn0, coast0, mars0, burn, coast, mars, shot), flush=True)
    expect(early_points == 0 and burn0 + coast0 < 20 and mars0 >= 50000,
           "the control (a viewer that hears no run) shows Mars and no trajectory")
    expect(burn >= 30 and coast >= 500, "the screenshot shows the trajectory: burn and coast colours")
    expect(mars >= 50000, "the screenshot shows Mars")

    # The finished run's playback controls: pause, scrub to half the flight
    # (the path drawn up to there), then play at 500x back to the end.
    st = view_state(b)
    expect(st["controls"] and st["following"], "the finished run offers the playback controls: %s" % st)
    t_end = float(b.eval("document.getElementById('scrub').max"))
    b.eval("document.getElementById('playpause').click()")
    b.eval("(() => { const s = document.getElementById('scrub'); s.value = %f; "
           "s.dispatchEvent(new Event('input')); })()" % (t_end / 2))
    for _ in range(50):
        st = view_state(b)
        if 0 < st["drawnPoints"] < st["points"]:
            break
        time.sleep(0.1)
    shown_t = float(b.eval("document.getElementById('v_t').textContent").split()[0])
    expect(st["cursor"] is not None and abs(st["cursor"] - t_end / 2) < 0.2
           and 0.3 * st["points"] < st["drawnPoints"] < 0.9 * st["points"] and shown_t <= t_end / 2 + 1e-6,
           "scrubbed to %.1f s of %.1f: %d of %d points drawn, the overlay at %.2f s"
           % (t_end / 2, t_end, st["drawnPoints"], st["points"], shown_t))
    b.screenshot(os.path.join(out_dir, "view_scrubbed.png"))
    b.eval("(() => { const s = document.getElementById('speed'); s.value = '500'; "
           "s.dispatchEvent(new Event('change')); document.getElementById('playpause').click(); })()")
    t_play = time.monotonic()
    mid = None
    for _ in range(100):
        st = view_state(b)
        if mid is None and st["cursor"] is not None and st["cursor"] > t_end / 2 + 1:
            mid = st["drawnPoints"]
        if st["following"] and st["drawnPoints"] == st["points"]:
            break
        time.sleep(0.1)
    took = time.monotonic() - t_play
    expect(st["following"] and st["drawnPoints"] == st["points"] and mid is not None and took < 30,
           "played at 500x from the cursor to the end in %.1f s (%s points drawn on the way)" % (took, mid))

    # Ctrl-C (here TERM) ends run.sh and its viewer.
    os.kill(run.pid, signal.SIGTERM)
    rc = run.wait(15)
    try:
        urllib.request.urlopen(url + "status", timeout=2)
        gone = False
    except OSError:
        gone = True
    expect(rc == 0 and gone, "run.sh --view exits %s when stopped, and its viewer is gone: %s" % (rc, gone))
    run = None
    print("".join(l for l in lines if "run.sh" in l or "outputs" in l).rstrip(), flush=True)
finally:
    if run is not None and run.poll() is None:
        os.killpg(run.pid, signal.SIGKILL)
    if idle is not None:
        idle.kill()
    b.close()
print("browser test: %.1f s" % (time.monotonic() - t_start))
sys.exit(1 if failures else 0)
