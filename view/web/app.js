// marsim view: Mars and the trajectory in 3D from the integrator's step
// telemetry (dense output: each step's polynomials at several points), with
// live plots, the phase and the events. Data: server-sent events from
// marsim-view (/events), each a JSON array of items (run, tick, step,
// command, event, summary, abort).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { Line2 } from 'three/addons/lines/Line2.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { LineGeometry } from 'three/addons/lines/LineGeometry.js';

const BURN = new THREE.Color(0x00e5ff), COAST = new THREE.Color(0xffd400);
const $ = (id) => document.getElementById(id);

// ------------------------------------------------------------------ state
let run = null;
// The time shown: the latest of the run (following), or a cursor that the
// playback controls move (replays and finished runs: pause, scrub, speed).
const play = { follow: true, playing: false, t: 0, speed: 20 };
function newRun(id, source, mode) {
  run = { id, source, mode: mode || 'live', R: 3396.0, steps: new Map(), kinds: new Set(), ticks: [], commands: [], events: [],
          cutoffT: null, final: false, summary: null, abort: null, dirty: true, tEnd: 0 };
  play.follow = true; play.playing = false; play.t = 0;
  $('runid').textContent = id === null ? '' : `run ${id}`;
  $('source').textContent = source || '';
  $('eventlist').innerHTML = '';
}
newRun(null, '');

// What the browser test (tests/view_browser.sh) reads.
window.marsimView = { items: 0, ticks: 0, steps: 0, points: 0, events: 0, drawnPoints: 0, final: false,
                      renders: 0, webgl: false, cursor: null, following: true, controls: false };

function handle(it) {
  switch (it.type) {
    case 'run': newRun(it.run_id, it.source, it.mode); break;
    case 'tick':
      run.ticks.push(it);
      run.tEnd = Math.max(run.tEnd, it.t);
      if (it.frame === 0 && it.alt_km !== undefined) run.R = Math.hypot(...it.r) / 1000 - it.alt_km;
      if (it.final) run.final = true;
      if (it.phase >= 1 && run.cutoffT === null) run.cutoffT = it.t;  // refined by the cut-off event
      break;
    case 'step':
      run.steps.set(`${it.frame}:${it.index}`, it);  // a frame may hold a million steps
      if (it.kind) run.kinds.add(it.kind);
      run.tEnd = Math.max(run.tEnd, it.t0 + it.h);
      break;
    case 'command': run.commands.push(it); break;
    case 'event':
      run.events.push(it);
      if ((it.kind === 'cutoff' || it.kind === 'burnout') && (run.cutoffT === null || it.t < run.cutoffT))
        run.cutoffT = it.t;
      addEvent(it);
      break;
    case 'summary': run.summary = it.summary; break;
    case 'abort': run.abort = it; break;
  }
  run.dirty = true;
}

function eventItem(e) {
  const li = document.createElement('li');
  li.className = e.kind;
  li.dataset.t = e.t;
  li.innerHTML = `<span class="t">${e.t.toFixed(3)} s</span><span class="k"></span><span class="d"></span>`;
  li.querySelector('.k').textContent = e.kind;
  li.querySelector('.d').textContent = e.detail;
  return li;
}

// Consecutive atmosphere-section events (most of a run's events) fold into
// one line, "N atmosphere sections, t1 - t2 s", that opens to list them.
function addEvent(e) {
  const list = $('eventlist');
  if (e.kind !== 'section') { list.appendChild(eventItem(e)); return; }
  let group = list.lastElementChild;
  if (!group || !group.classList.contains('sections')) {
    group = document.createElement('li');
    group.className = 'sections';
    group.innerHTML = '<details><summary></summary><ol></ol></details>';
    group.dataset.t = e.t;
    group.dataset.t0 = e.t;
    list.appendChild(group);
  }
  group.querySelector('ol').appendChild(eventItem(e));
  const n = group.querySelectorAll('ol > li').length;
  group.querySelector('summary').textContent = n === 1 ? `${Number(group.dataset.t0).toFixed(3)} s  atmosphere section`
    : `${n} atmosphere sections, ${Number(group.dataset.t0).toFixed(1)} - ${e.t.toFixed(1)} s`;
}

function connect() {
  const es = new EventSource('/events');
  es.onmessage = (m) => {
    const items = JSON.parse(m.data);
    for (const it of items) handle(it);
    window.marsimView.items += items.length;
  };
  es.onerror = () => { $('source').textContent = 'connection lost; retrying'; };
}

// ------------------------------------------------------------------ scene
const holder = $('scene');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
window.marsimView.webgl = !!renderer.getContext();
renderer.setPixelRatio(window.devicePixelRatio);
holder.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x05070d);
const camera = new THREE.PerspectiveCamera(40, 1, 5, 1e6);
camera.up.set(0, 0, 1);  // frame I's z axis (Mars's spin axis) up
camera.position.set(9000, 3000, 4000);
const controls = new OrbitControls(camera, renderer.domElement);
let autoFrame = true;
controls.addEventListener('start', () => { autoFrame = false; });
$('reframe').onclick = () => { autoFrame = true; run.dirty = true; };
$('exag').onchange = () => { run.dirty = true; autoFrame = true; };

scene.add(new THREE.AmbientLight(0xffffff, 0.55));
const sun = new THREE.DirectionalLight(0xffffff, 2.2);
scene.add(sun);

let mars = null, grid = null;
function buildMars(R) {
  if (mars) { scene.remove(mars); scene.remove(grid); }
  // The body from its reference radius: the Moon (lunar scenarios) grey, else Mars.
  const moon = Math.abs(R - 1737.4) < 50;
  mars = new THREE.Mesh(new THREE.SphereGeometry(R, 128, 96),
                        new THREE.MeshStandardMaterial({ color: moon ? 0x8c8a86 : 0xa4492a, roughness: 0.95 }));
  mars.rotation.x = Math.PI / 2;  // sphere poles on z
  scene.add(mars);
  // Latitude and longitude lines every 15 deg, just above the surface.
  const v = [], r = R * 1.0015;
  for (let lat = -75; lat <= 75; lat += 15)
    for (let lon = 0; lon < 360; lon += 3) {
      for (const l of [lon, lon + 3]) {
        const a = lat * Math.PI / 180, b = l * Math.PI / 180;
        v.push(r * Math.cos(a) * Math.cos(b), r * Math.cos(a) * Math.sin(b), r * Math.sin(a));
      }
    }
  for (let lon = 0; lon < 360; lon += 15)
    for (let lat = -90; lat < 90; lat += 3) {
      for (const l of [lat, lat + 3]) {
        const a = l * Math.PI / 180, b = lon * Math.PI / 180;
        v.push(r * Math.cos(a) * Math.cos(b), r * Math.cos(a) * Math.sin(b), r * Math.sin(a));
      }
    }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(v, 3));
  grid = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: moon ? 0xc8c8c8 : 0xd27a4f, transparent: true, opacity: 0.35 }));
  scene.add(grid);
}
let builtR = null;

const pathMat = new LineMaterial({ linewidth: 3.5, vertexColors: true, worldUnits: false });
let path = null;
const craft = new THREE.Mesh(new THREE.SphereGeometry(1, 16, 12), new THREE.MeshBasicMaterial({ color: 0xffffff }));
craft.visible = false;
scene.add(craft);
const site = new THREE.Mesh(new THREE.SphereGeometry(1, 16, 12), new THREE.MeshBasicMaterial({ color: 0xff5050 }));
site.visible = false;
scene.add(site);

function display(x, y, z, k, R) {  // km, altitude magnified k times
  const r = Math.hypot(x, y, z) / 1000;
  const f = (R + k * (r - R)) / r / 1000;
  return [x * f, y * f, z * f];
}

function sortedSteps() {
  return [...run.steps.values()].sort((a, b) => a.t0 - b.t0);
}

function cursor() { return play.follow ? Infinity : play.t; }

function rebuildPath() {
  const k = Number($('exag').value), R = run.R, tc = cursor();
  const pos = [], col = [], all = [];  // drawn (up to the cursor); all, which the framing uses
  for (const s of sortedSteps()) {
    for (const p of s.pts) {
      const d = display(p[1], p[2], p[3], k, R);
      all.push(d[0], d[1], d[2]);
      if (p[0] > tc + 1e-9) continue;
      pos.push(d[0], d[1], d[2]);
      const c = run.cutoffT !== null && p[0] > run.cutoffT + 1e-9 ? COAST : BURN;
      col.push(c.r, c.g, c.b);
    }
  }
  window.marsimView.drawnPoints = pos.length / 3;
  if (path) { scene.remove(path); path.geometry.dispose(); path = null; }
  if (pos.length >= 6) {
    const g = new LineGeometry();
    g.setPositions(pos);
    g.setColors(col);
    path = new Line2(g, pathMat);
    path.computeLineDistances();
    scene.add(path);
    const n = pos.length;
    craft.position.set(pos[n - 3], pos[n - 2], pos[n - 1]);
    site.position.set(pos[0], pos[1], pos[2]);
    craft.visible = site.visible = true;
    if (autoFrame) frame(all);
  }
}

function frame(pos) {
  const n = pos.length / 3;
  const c = new THREE.Vector3();
  for (let i = 0; i < n; i++) c.add(new THREE.Vector3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]));
  c.divideScalar(n);
  let ext = 0;
  for (let i = 0; i < n; i++) ext = Math.max(ext, c.distanceTo(new THREE.Vector3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2])));
  const first = new THREE.Vector3(pos[0], pos[1], pos[2]), last = new THREE.Vector3(pos[3 * n - 3], pos[3 * n - 2], pos[3 * n - 1]);
  let normal = new THREE.Vector3().crossVectors(first, last);
  if (normal.length() < 1e-6 * first.length() * last.length()) normal.crossVectors(first, new THREE.Vector3(0, 0, 1));
  normal.normalize();
  const out = c.clone().normalize();
  // From above the path and off its plane, so that height above the ground shows.
  const a = 50 * Math.PI / 180;
  const dir = out.clone().multiplyScalar(Math.cos(a)).addScaledVector(normal, Math.sin(a)).normalize();
  const d = Math.max(ext * 3.4, 900);
  controls.target.copy(c);
  camera.position.copy(c).addScaledVector(dir, d);
  controls.update();
}

function resize() {
  const w = holder.clientWidth, h = holder.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  pathMat.resolution.set(w, h);
  run.dirty = true;
}
window.addEventListener('resize', resize);

// ------------------------------------------------------------------ plots
function drawPlot(id, title, unit, series, tmax, tc) {
  const cv = $(id), dpr = window.devicePixelRatio || 1;
  const W = cv.clientWidth, H = cv.clientHeight;
  if (cv.width !== W * dpr) { cv.width = W * dpr; cv.height = H * dpr; }
  const g = cv.getContext('2d');
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.clearRect(0, 0, W, H);
  g.fillStyle = '#0e1420'; g.fillRect(0, 0, W, H);
  const L = 52, Rr = 8, T = 18, B = 20, w = W - L - Rr, h = H - T - B;
  let lo = Infinity, hi = -Infinity;
  for (const s of series) for (const y of s.ys) { if (y === null) continue; if (y < lo) lo = y; if (y > hi) hi = y; }
  g.fillStyle = '#c8d0de'; g.font = '12px system-ui, sans-serif';
  const head = `${title} [${unit}]`;
  g.fillText(head, L, 12);
  let lx = L + g.measureText(head).width + 16;
  if (!(hi >= lo)) { g.fillStyle = '#5d6a80'; g.fillText('no data yet', L + 8, T + h / 2); return; }
  if (hi - lo < 1e-9 * Math.max(1, Math.abs(hi))) { lo -= 1; hi += 1; }
  const pad = 0.06 * (hi - lo); lo -= pad; hi += pad;
  const X = (t) => L + w * t / tmax, Y = (y) => T + h * (1 - (y - lo) / (hi - lo));
  // Axes and ticks.
  g.strokeStyle = '#2a3346'; g.lineWidth = 1;
  g.strokeRect(L, T, w, h);
  g.fillStyle = '#7c889e'; g.font = '10px system-ui, sans-serif';
  const step = niceStep((hi - lo) / 4);
  for (let y = Math.ceil(lo / step) * step; y <= hi; y += step) {
    g.beginPath(); g.moveTo(L, Y(y)); g.lineTo(L + w, Y(y)); g.stroke();
    const txt = Math.abs(y) < 1e-12 ? '0' : (Math.abs(step) < 1 ? y.toFixed(Math.ceil(-Math.log10(step))) : y.toFixed(0));
    g.fillText(txt, L - 4 - g.measureText(txt).width, Y(y) + 3);
  }
  // Time ticks, none reaching into the axis name at the right end.
  const ts = niceStep(tmax / 5), axis = 't [s]', axisX = L + w - g.measureText(axis).width - 2;
  for (let t = 0; t <= tmax; t += ts) {
    const txt = `${t.toFixed(0)}`, tw = g.measureText(txt).width;
    if (X(t) + tw / 2 > axisX - 6) break;
    g.fillText(txt, Math.max(L, X(t) - tw / 2), T + h + 12);
  }
  g.fillText(axis, axisX, T + h + 12);
  // Series; a null value (no meaning there, e.g. the attitude with the engine off) is a gap.
  for (const s of series) {
    g.strokeStyle = s.color; g.lineWidth = 1.6; g.beginPath();
    let pen = false;
    for (let i = 0; i < s.xs.length; i++) {
      if (s.xs[i] > tc) break;
      if (s.ys[i] === null) { pen = false; continue; }
      const px = X(s.xs[i]), py = Y(s.ys[i]);
      if (!pen) g.moveTo(px, py); else g.lineTo(px, py);
      pen = true;
    }
    g.stroke();
    if (series.length > 1) {
      g.fillStyle = s.color; g.fillText(s.label, lx, 12); lx += g.measureText(s.label).width + 12;
    }
  }
}
function drawCursor(id, tmax, tc) {  // the playback cursor's time, a vertical line
  if (!(tc < Infinity)) return;
  const cv = $(id), g = cv.getContext('2d'), W = cv.clientWidth, H = cv.clientHeight;
  const L = 52, w = W - L - 8, x = L + w * Math.min(tc, tmax) / tmax;
  g.strokeStyle = '#e5e7eb'; g.lineWidth = 1; g.setLineDash([3, 3]);
  g.beginPath(); g.moveTo(x, 18); g.lineTo(x, H - 20); g.stroke(); g.setLineDash([]);
}
function niceStep(x) {
  const e = Math.pow(10, Math.floor(Math.log10(x))), f = x / e;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * e;
}

function drawPlots() {
  const steps = sortedSteps(), tc = cursor();
  const td = [], alt = [], vi = [], m = [];
  for (const s of steps) for (const p of s.pts) {
    td.push(p[0]);
    alt.push(Math.hypot(p[1], p[2], p[3]) / 1000 - run.R);
    vi.push(Math.hypot(p[4], p[5], p[6]));
    m.push(p[7]);
  }
  const ticks = [...run.ticks].sort((a, b) => a.t - b.t);
  const tt = ticks.map((x) => x.t);
  // The axes span the whole run received so far, also when the cursor is earlier.
  const tmax = Math.max(10, ...(td.length ? [td[td.length - 1]] : []), ...(tt.length ? [tt[tt.length - 1]] : []));
  const plot = (id, title, unit, series) => { drawPlot(id, title, unit, series, tmax, tc); drawCursor(id, tmax, tc); };
  plot('p_alt', 'altitude (dense output)', 'km', [{ label: 'h', color: '#00e5ff', xs: td, ys: alt }]);
  plot('p_speed', 'speed', 'm/s', [
    { label: 'inertial (dense)', color: '#00e5ff', xs: td, ys: vi },
    { label: 'ground (frames)', color: '#ff9f43', xs: tt, ys: ticks.map((x) => x.vg) }]);
  plot('p_fpa', 'flight-path angle (frames)', 'deg', [{ label: 'FPA', color: '#a3e635', xs: tt, ys: ticks.map((x) => x.fpa) }]);
  plot('p_mass', 'mass (dense output)', 'kg', [{ label: 'm', color: '#f472b6', xs: td, ys: m }]);
  // The command means nothing with the engine off (guidance sends its last
  // angles, or wraps them): not drawn there.
  const cmds = [...run.commands].sort((a, b) => a.t - b.t);
  const deg = 180 / Math.PI, tcm = cmds.map((c) => c.t);
  const on = (c, x) => (c.engine_on ? x * deg : null);
  const attitude = cmds.some((c) => c.mode === 1);
  const off = cmds.some((c) => !c.engine_on) ? ' (engine on)' : '';
  plot('p_cmd', (attitude ? 'guidance: attitude' : 'guidance: gimbal') + off, 'deg', attitude ? [
    { label: 'pitch', color: '#60a5fa', xs: tcm, ys: cmds.map((c) => on(c, c.pitch)) },
    { label: 'azimuth', color: '#facc15', xs: tcm, ys: cmds.map((c) => on(c, c.azimuth)) }] : [
    { label: 'eps', color: '#60a5fa', xs: tcm, ys: cmds.map((c) => on(c, c.eps)) },
    { label: 'psi', color: '#facc15', xs: tcm, ys: cmds.map((c) => on(c, c.psi)) }]);
}

function updateStatus() {
  const tc = cursor();
  const latest = (xs) => xs.reduce((a, b) => (b.t <= tc && (!a || b.frame > a.frame) ? b : a), null);
  const last = latest(run.ticks);
  for (const li of document.querySelectorAll('#eventlist li[data-t]'))
    li.classList.toggle('future', Number(li.dataset.t) > tc);
  const ph = $('phase');
  if (!last) { ph.textContent = run.id === null ? 'waiting for a run' : 'starting'; ph.className = 'phase'; return; }
  const name = ['burn', 'coast', 'ended'][last.phase] || '?';
  const over = run.final && play.follow;
  ph.textContent = run.abort && play.follow ? `aborted: ${run.abort.reason}` : over ? `${name}, run over` : name;
  ph.className = 'phase ' + name;
  $('v_t').textContent = `${last.t.toFixed(2)} s (frame ${last.frame})`;
  $('v_alt').textContent = `${last.alt_km.toFixed(3)} km`;
  $('v_vg').textContent = `${last.vg.toFixed(2)} m/s (inertial ${last.vi.toFixed(2)})`;
  $('v_fpa').textContent = `${last.fpa.toFixed(3)} deg`;
  $('v_mass').textContent = `${last.mass.toFixed(3)} kg`;
  const c = latest(run.commands);
  if (c) {
    const deg = 180 / Math.PI;
    $('v_cmd').textContent = !c.engine_on ? 'engine off' : c.mode === 1
      ? `pitch ${(c.pitch * deg).toFixed(2)} deg, azimuth ${(c.azimuth * deg).toFixed(2)} deg, throttle ${c.throttle.toFixed(2)}`
      : `eps ${(c.eps * deg).toFixed(3)} deg, psi ${(c.psi * deg).toFixed(3)} deg, throttle ${c.throttle.toFixed(2)}`;
  }
}

// ------------------------------------------------------------------ playback
// Replays and finished runs: pause, scrub over simulation time, play at a speed.
function updatePlayback() {
  const bar = $('playback'), on = run.mode === 'replay' || run.final;
  bar.hidden = !on;
  window.marsimView.controls = on;
  window.marsimView.cursor = play.follow ? null : play.t;
  window.marsimView.following = play.follow;
  if (!on) return;
  const sl = $('scrub');
  sl.max = run.tEnd.toFixed(1);
  if (document.activeElement !== sl || play.playing) sl.value = (play.follow ? run.tEnd : play.t).toFixed(1);
  $('playpause').textContent = play.follow || play.playing ? 'pause' : 'play';
  $('playtime').textContent = `${(play.follow ? run.tEnd : play.t).toFixed(1)} / ${run.tEnd.toFixed(1)} s`;
}
$('playpause').onclick = () => {
  if (play.follow || play.playing) {
    if (play.follow) play.t = run.tEnd;
    play.follow = play.playing = false;
  } else {
    if (play.t >= run.tEnd - 1e-6) play.t = 0;
    play.playing = true;
  }
  run.dirty = true;
  updatePlayback();
};
$('scrub').oninput = () => {
  const t = Number($('scrub').value);
  play.follow = t >= run.tEnd - 0.05;
  play.t = Math.min(t, run.tEnd);
  run.dirty = true;
  updatePlayback();
};
$('speed').onchange = () => { play.speed = Number($('speed').value); };
play.speed = Number($('speed').value);

// ------------------------------------------------------------------ loop
let lastBuild = 0, lastFrame = 0;
function tick(now) {
  requestAnimationFrame(tick);
  const dt = lastFrame ? Math.min(2, (now - lastFrame) / 1000) : 0;  // s of wall time (a slow page plays on in time)
  lastFrame = now;
  if (play.playing) {
    play.t += dt * play.speed;
    if (play.t >= run.tEnd) { play.t = run.tEnd; play.playing = false; play.follow = true; }
    run.dirty = true;
  }
  if (run.dirty && now - lastBuild > (play.playing ? 80 : 150)) {
    lastBuild = now;
    run.dirty = false;
    if (builtR !== run.R) { buildMars(run.R); builtR = run.R; }
    rebuildPath();
    const s = Math.max(8, camera.position.distanceTo(controls.target) / 250);
    craft.scale.setScalar(s); site.scale.setScalar(s);
    drawPlots();
    updateStatus();
    updatePlayback();
    const v = window.marsimView;
    v.ticks = run.ticks.length; v.steps = run.steps.size; v.events = run.events.length; v.final = run.final;
    v.points = [...run.steps.values()].reduce((a, s) => a + s.pts.length, 0);
    // The legend names the steps' polynomials: Taylor series or Hermite interpolants.
    const names = { taylor: 'Taylor', hermite5: 'quintic Hermite', hermite3: 'cubic Hermite' };
    v.kinds = [...run.kinds].sort();
    document.getElementById('denseKind').textContent =
      (v.kinds.map((k) => names[k] || k).join(', ') || 'no') + ' dense output';
  }
  sun.position.copy(camera.position).add(new THREE.Vector3(2000, -3000, 6000));
  controls.update();
  renderer.render(scene, camera);
  window.marsimView.renders++;
}
resize();
connect();
requestAnimationFrame(tick);
