// The SEPA PD Playground page: reads the controls (or the URL), asks the wasm engine to compute
// the experiment, draws every chart, fills the metrics table, and keeps the URL a permalink.
// No framework, no bundler: an ES module loading the `wasm-pack build --target web` output.
import init, { Playground, criticallyDampedKv, drawUniformity } from './pkg/sepa.js';

const PAPER = { kp: [9, 9], kv: [4.5, 4.5], lambda: [2, 2], k: [2, 2] };
const DEFAULTS = {
  mode: 'parallel', controller: 'both', ...PAPER,
  steps: [0.25, 0.5, 1, 1.5, 2], direction: [1, -1], q0: [0, Math.PI / 2], tend: 10,
};
const MAX_STEPS = 20;
const ANGLE_MAX = 100; // rad: the core's bound on every angle, a step's target included
// Long enough for MAX_STEPS values in full (a shortest round-trip double has ≤ 25 characters:
// "-0.0000012345678901234567") with ", " between them, as the form writes them; longer text is
// refused unread.
const MAX_PARAM_LENGTH = MAX_STEPS * 27;
const CHARTS = ['response', 'torque', 'phase', 'omega', 'lyapunov'];
const MODES = ['parallel', 'redundant', 'serial'];
const CONTROLLERS = ['npd', 'pd', 'both'];
const PAIRS = ['kp', 'kv', 'lambda', 'k', 'direction', 'q0'];
const LABELS = { kp: 'Kp', kv: 'Kv', lambda: 'λ', k: 'k', direction: 'Direction', q0: 'q0' };

const $ = (id) => document.getElementById(id);
const status = $('status');
let playground = null;
let lastGood = null;   // the state of the plots on screen
let pending = false;   // an animation frame is already scheduled
let lastEdited = null; // the id of the form field the user changed last

// ---- state <-> form -------------------------------------------------------------------------

/** Puts `state` in the controls (a link, a preset, a map cell): no field is then the user's edit. */
function writeForm(state) {
  lastEdited = null;
  $('mode').value = state.mode;
  $('controller').value = state.controller;
  for (const name of PAIRS) {
    $(`${name}1`).value = String(state[name][0]);
    $(`${name}2`).value = String(state[name][1]);
  }
  $('steps').value = state.steps.join(', ');
  $('tend').value = String(state.tend);
}

/** Reads the controls; returns { state, errors } with errors keyed by input id. */
function readForm() {
  const errors = {};
  const number = (id) => {
    const v = parseNumber($(id).value);
    if (Number.isNaN(v)) errors[id] = `${labelOf(id)}: enter a number`;
    return v;
  };
  const state = { mode: $('mode').value, controller: $('controller').value };
  for (const name of PAIRS) state[name] = [number(`${name}1`), number(`${name}2`)];
  state.tend = number('tend');
  const steps = parseList($('steps').value);
  if (typeof steps === 'string') errors.steps = `Steps: ${steps}`;
  state.steps = typeof steps === 'string' ? [] : steps;
  return { state, errors };
}

/** "0.25, 0.5,1" → [0.25, 0.5, 1], or a message saying what is wrong. */
function parseList(text, { count } = {}) {
  if (text.length > MAX_PARAM_LENGTH) return `too long (${text.length} characters)`;
  const parts = text.split(',').map((s) => s.trim()).filter((s) => s !== '');
  if (parts.length === 0) return 'enter at least one number';
  if (count === undefined && parts.length > MAX_STEPS) return `at most ${MAX_STEPS} steps, got ${parts.length}`;
  if (count !== undefined && parts.length !== count) return `expected ${count} numbers, got ${parts.length}`;
  const values = parts.map(parseNumber);
  const bad = parts.find((p, i) => Number.isNaN(values[i]));
  if (bad === undefined) return values;
  const hint = /[;\s]/.test(bad) ? ': separate the numbers with commas' : '';
  return `“${clip(bad)}” is not a number${hint}`;
}

/** A finite decimal number, or NaN: Number() would also take "0x10" and "0b1". A typographic
 * minus, as pasted from a document, is a minus. */
function parseNumber(text) {
  const t = text.trim().replace(/\u2212/g, '-');
  const v = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(t) ? Number(t) : NaN;
  return Number.isFinite(v) ? v : NaN;
}

/** A number as the table and the map's readout show it: up to 4 significant digits. */
const short = (v) => String(Number(v.toPrecision(4)));

const clip = (s) => (s.length > 24 ? `${s.slice(0, 24)}…` : s);

function labelOf(id) {
  const label = document.querySelector(`label[for="${id}"]`);
  return label ? label.textContent : id;
}

function spec(state) {
  return {
    mode: state.mode,
    controllers: state.controller === 'both' ? ['npd', 'pd'] : [state.controller],
    kp: state.kp, kv: state.kv, lambda: state.lambda, k: state.k,
    q0: state.q0, direction: state.direction, steps: state.steps, tEnd: state.tend,
  };
}

// ---- URL: the whole state, readable (?mode=serial&kp=9,9&steps=0.5,1,2) ------------------------

function toQuery(state) {
  const parts = [`mode=${state.mode}`, `controller=${state.controller}`];
  for (const name of [...PAIRS.slice(0, 4), 'steps', 'direction', 'q0']) {
    parts.push(`${name}=${state[name].map(String).join(',')}`); // shortest exact round trip
  }
  parts.push(`tend=${state.tend}`);
  if (new URLSearchParams(location.search).get('embed') === '1') parts.push('embed=1');
  return `?${parts.join('&')}`;
}

/** The state a URL asks for; a broken parameter keeps its default and leaves a message. */
function fromQuery(search) {
  const params = new URLSearchParams(search);
  const state = structuredClone(DEFAULTS);
  const errors = {};
  const refuse = (id, key, why) => {
    errors[id] = `${labelOf(id)}: the link's ${key}=“${clip(params.get(key))}” ${why}; using the default`;
  };
  if (params.has('mode')) {
    if (MODES.includes(params.get('mode'))) state.mode = params.get('mode');
    else refuse('mode', 'mode', `is not one of ${MODES.join(', ')}`);
  }
  if (params.has('controller')) {
    if (CONTROLLERS.includes(params.get('controller'))) state.controller = params.get('controller');
    else refuse('controller', 'controller', `is not one of ${CONTROLLERS.join(', ')}`);
  }
  for (const name of PAIRS) {
    if (!params.has(name)) continue;
    const v = parseList(params.get(name), { count: 2 });
    if (typeof v === 'string') refuse(`${name}1`, name, `is not two numbers (${v})`);
    else state[name] = v;
  }
  if (params.has('steps')) {
    const v = parseList(params.get('steps'));
    if (typeof v === 'string') refuse('steps', 'steps', `was refused: ${v}`);
    else state.steps = v;
  }
  if (params.has('tend')) {
    const v = parseNumber(params.get('tend'));
    if (Number.isFinite(v)) state.tend = v;
    else refuse('tend', 'tend', 'is not a number');
  }
  return { state, errors };
}

// ---- errors beside the fields ------------------------------------------------------------------

/** Clears the messages of the view's controls (the map's Largest step keeps its own). */
function clearErrors() {
  for (const el of document.querySelectorAll('.error:not(#map-steps-max-error)')) el.textContent = '';
  for (const el of document.querySelectorAll('[aria-invalid]:not(#map-steps-max)')) el.removeAttribute('aria-invalid');
}

function showError(id, message) {
  const alert = $(`${id}-error`) ?? $('general-error');
  alert.textContent = message; // text only: nothing typed or linked is ever parsed as HTML
  $(id)?.setAttribute('aria-invalid', 'true');
}

/** The input a core message is about: "kp[1] must be > 0" → "kp2", "steps[3] …" → "steps". */
function fieldOf(message) {
  const m = /^(\w+)(?:\[(\d+)\])?/.exec(message);
  if (!m) return null;
  const [, path, index] = m;
  if (PAIRS.includes(path)) return `${path}${index === '1' ? 2 : 1}`;
  return { tEnd: 'tend', steps: 'steps', mode: 'mode', controllers: 'controller' }[path] ?? null;
}

/**
 * A step refused for its target (q0 + m·direction beyond ±ANGLE_MAX rad: the one rule the core
 * reports against `steps[i]`) right after the user changed q0 or a direction: the message goes
 * beside that field, naming the step, since the edit is what moved the target. `null` when the
 * refusal is not of that kind or the steps were the edit.
 */
function blameEdit(message, state) {
  const refused = /^steps\[(\d+)\]/.exec(message);
  if (!refused || !/^(q0|direction)[12]$/.test(lastEdited ?? '')) return null;
  const m = state.steps[Number(refused[1])];
  return { id: lastEdited, message: `${labelOf(lastEdited)} puts the target of the ${m} rad step beyond ±${ANGLE_MAX} rad (target = q0 + m·direction)` };
}

/** "kp[1] must be > 0, got -3" → "Kp 2 must be > 0, got -3". */
function humanise(message, id) {
  return message.replace(/^\w+(\[\d+\])?/, id ? labelOf(id) : '$&');
}

// ---- compute and draw --------------------------------------------------------------------------

function sizeCanvas(canvas) {
  const dpr = window.devicePixelRatio || 1;
  const w = Math.max(1, Math.round(canvas.clientWidth * dpr));
  const h = Math.max(1, Math.round(canvas.clientHeight * dpr));
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  return dpr;
}

/** Draws every chart of the kept result; a hidden canvas (zero width) waits for the next resize. */
function drawAll() {
  for (const name of CHARTS) {
    const canvas = $(name);
    if (canvas.clientWidth === 0) continue;
    try {
      playground.draw(name, canvas, sizeCanvas(canvas));
    } catch (e) {
      $('general-error').textContent = `The ${name} plot could not be drawn: ${e.message}`;
    }
  }
}

const fmt = (v, digits = 3) => (v === null || v === undefined ? '—' : v.toFixed(digits));

function fillTable(rows) {
  const body = document.querySelector('#metrics tbody');
  const fragment = document.createDocumentFragment();
  for (const row of rows) {
    row.metrics.forEach((m, j) => {
      const tr = document.createElement('tr');
      const peak = Math.max(row.torque.peak.A, row.torque.peak.B, row.torque.peak.C);
      // A joint without a step has no metrics; a response that never reaches 90 % or never
      // stays in the 2 % band says so.
      const metric = (v, digits, never) => (m ? (v === null ? never : fmt(v, digits)) : '—');
      const cells = [row.law.toUpperCase(), short(row.step), String(j + 1),
        m ? fmt(m.overshootPct, 2) : 'no step', metric(m?.peakTime, 2, '—'),
        metric(m?.riseTime, 3, 'not reached'), metric(m?.settlingTime, 3, 'not settled'), fmt(peak, 2)];
      for (const text of cells) {
        const td = document.createElement('td');
        td.textContent = text;
        tr.append(td);
      }
      fragment.append(tr);
    });
  }
  body.replaceChildren(fragment);
}

/** Recomputes from the controls. Invalid input: message beside the field, last plots kept. */
function update({ fromUser = true } = {}) {
  pending = false;
  clearErrors();
  const { state, errors } = readForm();
  if (Object.keys(errors).length) {
    for (const [id, message] of Object.entries(errors)) showError(id, message);
    status.textContent = lastGood
      ? `Not recomputed: ${Object.keys(errors).length} invalid value(s); the plots show the last valid input.`
      : `Nothing computed: ${Object.keys(errors).length} invalid value(s).`;
    return false;
  }
  const t0 = performance.now();
  let rows;
  try {
    rows = playground.compute(spec(state));
  } catch (e) {
    const id = fieldOf(e.message);
    const blamed = blameEdit(e.message, state);
    if (blamed) showError(blamed.id, blamed.message);
    else showError(id ?? 'general', id ? humanise(e.message, id) : e.message);
    const why = id ? 'an input was refused' : 'a run failed';
    status.textContent = lastGood
      ? `Not recomputed: ${why} (see the message); the last valid plots are shown.`
      : `Nothing computed: ${why} (see the message).`;
    return { error: e.message, id };
  }
  const t1 = performance.now();
  $('copy-note').textContent = '';
  document.querySelector('.plots').classList.toggle('many', state.steps.length > 8);
  drawAll();
  fillTable(rows);
  const t2 = performance.now();
  if (!lastGood) for (const b of document.querySelectorAll('button.png, #download-csv')) b.disabled = false;
  lastGood = state;
  if (fromUser) history.replaceState(null, '', toQuery(state));
  const laws = state.controller === 'both' ? 'NPD and PD' : state.controller.toUpperCase();
  status.textContent = `${state.mode} · ${laws} · ${state.steps.length} step(s): computed in ${(t1 - t0).toFixed(1)} ms, drawn in ${(t2 - t1).toFixed(1)} ms (${(t2 - t0).toFixed(1)} ms)`;
  status.dataset.computeMs = (t1 - t0).toFixed(3);
  status.dataset.drawMs = (t2 - t1).toFixed(3);
  followMap();
  return true;
}

/** Coalesces bursts of input (a dragged spinner, typing) into one recompute per frame. */
function schedule() {
  if (!pending) {
    pending = true;
    requestAnimationFrame(() => update());
  }
}

// ---- downloads ---------------------------------------------------------------------------------

function download(name, blob) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

const baseName = () => `sepa-${lastGood?.mode ?? 'view'}`;

function wireDownloads() {
  for (const b of document.querySelectorAll('button.png')) {
    b.addEventListener('click', () => $(b.dataset.chart).toBlob((blob) => download(`${baseName()}-${b.dataset.chart}.png`, blob)));
  }
  $('download-csv').addEventListener('click', () => download(`${baseName()}.csv`, new Blob([playground.csv()], { type: 'text/csv' })));
  $('copy-link').addEventListener('click', async () => {
    try {
      await navigator.clipboard.writeText(location.href);
      $('copy-note').textContent = 'Link copied.';
    } catch {
      $('copy-note').textContent = `Link: ${location.href}`;
    }
  });
}

function wirePresets() {
  $('preset-paper').addEventListener('click', () => {
    for (const name of ['kp', 'kv', 'lambda', 'k']) {
      $(`${name}1`).value = String(PAPER[name][0]);
      $(`${name}2`).value = String(PAPER[name][1]);
    }
    update();
  });
  $('preset-critical').addEventListener('click', () => {
    const kp = [Number($('kp1').value), Number($('kp2').value)].map((v) => (Number.isFinite(v) && v > 0 ? v : 9));
    const kv = criticallyDampedKv($('mode').value, Float64Array.from(kp));
    $('kp1').value = String(kp[0]);
    $('kp2').value = String(kp[1]);
    $('kv1').value = String(+kv[0].toPrecision(6));
    $('kv2').value = String(+kv[1].toPrecision(6));
    $('controller').value = 'pd';
    update();
  });
}

// ---- the uniformity map (a module worker with its own wasm instance) ---------------------------

const map = { worker: null, id: 0, result: null, resultSpec: null, resultStatus: '', layout: [], spec: '', timer: 0, cursor: null };
const MAP_STEPS_MAX = 2 * Math.PI;

/** The sweep of the current mode, gains and direction, or a message for the step field. */
function mapSpec(state) {
  const n = Number($('map-resolution').value);
  const text = $('map-steps-max').value; // "" when the field holds no number ("1e")
  const top = parseNumber(text);
  if (Number.isNaN(top) || top <= 0 || top > MAP_STEPS_MAX) {
    return text === ''
      ? 'Largest step: enter a number'
      : `Largest step must be > 0 and ≤ ${MAP_STEPS_MAX.toFixed(4)} rad, got ${clip(text)}`;
  }
  return {
    mode: state.mode, controllers: ['pd', 'npd'],
    kp: state.kp, kv: state.kv, lambda: state.lambda, k: state.k, direction: state.direction,
    d0: { min: -Math.PI, max: Math.PI, count: n }, steps: { min: top / n, max: top, count: n },
    tEnd: Math.min(state.tend, 100),
  };
}

/** Ends the running worker, if any (a re-run that followMap scheduled stays scheduled). */
function endWorker() {
  map.worker?.terminate();
  map.worker = null;
  $('map-cancel').disabled = true;
  $('map-progress').value = 0;
}

function stopMap(message) {
  clearTimeout(map.timer);
  endWorker();
  if (message) $('map-status').textContent = message;
}

/** The map's spec for the view, or null with the message beside Largest step. */
function checkedMapSpec() {
  const spec = mapSpec(lastGood);
  const field = $('map-steps-max');
  $('map-steps-max-error').textContent = typeof spec === 'string' ? spec : '';
  if (typeof spec === 'string') field.setAttribute('aria-invalid', 'true');
  else field.removeAttribute('aria-invalid');
  return typeof spec === 'string' ? null : spec;
}

function runMap() {
  clearTimeout(map.timer);
  if (!lastGood) {
    $('map-status').textContent = 'Nothing to map yet: the view above has not been computed.';
    return;
  }
  const spec = checkedMapSpec();
  if (!spec) return;
  stopMap();
  map.spec = JSON.stringify(spec);
  const id = ++map.id;
  const cells = spec.d0.count * spec.steps.count;
  map.worker = new Worker('./sweep-worker.js', { type: 'module' });
  map.worker.onmessage = ({ data }) => {
    if (data.id !== map.id) return;
    if (data.type === 'progress') {
      $('map-progress').value = data.done / data.total;
    } else if (data.type === 'done') {
      map.result = data.result;
      map.resultSpec = spec;
      map.cursor = null;
      endWorker();
      $('map-hover').textContent = '\u00a0';
      $('map-progress').value = 1;
      drawMap();
      document.querySelector('.map-png').disabled = false;
      const worst = data.result.maps.map((m) => `${m.controller.toUpperCase()} ${Math.max(...m.overshootPct).toFixed(2)} %`).join(', ');
      map.resultStatus = `${data.result.mode} · ${spec.d0.count} × ${spec.steps.count} cells per law: ${(data.ms).toFixed(0)} ms for ${2 * cells} simulations · worst overshoot ${worst}`;
      $('map-status').textContent = map.resultStatus;
      $('map-status').dataset.ms = data.ms.toFixed(1);
    } else {
      // Not stopMap: a re-run that followMap scheduled meanwhile must still happen.
      endWorker();
      $('map-status').textContent = `Map not computed: ${data.message}`;
    }
  };
  map.worker.onerror = (e) => {
    endWorker();
    $('map-status').textContent = `Map worker failed: ${e.message}`;
  };
  map.worker.postMessage({ id, spec });
  $('map-cancel').disabled = false;
  $('map-status').textContent = `Computing ${2 * cells} simulations (PD and NPD, ${spec.d0.count} × ${spec.steps.count})…`;
}

/** Re-runs the map after a change of what it depends on (mode, gains, direction, t end). */
function followMap() {
  if (!$('map-follow').checked || !lastGood || document.body.classList.contains('embed')) return;
  const spec = checkedMapSpec();
  if (!spec) return;
  const key = JSON.stringify(spec);
  clearTimeout(map.timer);
  if (key === map.spec) return; // what is running or drawn already
  if (map.resultSpec && key === JSON.stringify(map.resultSpec)) {
    // Back to the map on screen (a cell of it loaded, say): the run for another view can stop.
    endWorker();
    map.spec = key;
    $('map-status').textContent = map.resultStatus;
    return;
  }
  map.timer = setTimeout(runMap, 250);
}

function drawMap() {
  if (!map.result) return;
  const canvas = $('map');
  if (canvas.clientWidth === 0) return;
  try {
    map.layout = drawUniformity(canvas, map.result, sizeCanvas(canvas));
  } catch (e) {
    $('map-status').textContent = `Map not drawn: ${e.message}`;
    return;
  }
  if (map.cursor) outlineCell(canvas, ...map.cursor);
}

/** Frames cell (i, j) in every law's heat map: where the keyboard is (black, then white). */
function outlineCell(canvas, i, j) {
  const r = map.result;
  const ctx = canvas.getContext('2d');
  const dpr = window.devicePixelRatio || 1;
  ctx.save();
  for (const { x, y } of map.layout) {
    const w = (x.end - x.start) / r.d0.length;
    const h = (y.end - y.start) / r.steps.length;
    const [left, top] = [x.start + j * w, y.end - (i + 1) * h];
    ctx.lineWidth = 3 * dpr;
    ctx.strokeStyle = '#000';
    ctx.strokeRect(left, top, w, h);
    ctx.lineWidth = dpr;
    ctx.strokeStyle = '#fff';
    ctx.strokeRect(left, top, w, h);
  }
  ctx.restore();
}

/** Cell (i, j) of the map's result r: step index i, d0 index j, their values, the flat index. */
const cell = (r, i, j) => ({ i, j, d0: r.d0[j], m: r.steps[i], index: i * r.d0.length + j });

/** The cell under a pointer event: { law, i, j, d0, m, index } or null. */
function cellAt(event) {
  const canvas = $('map');
  const rect = canvas.getBoundingClientRect();
  const px = (event.clientX - rect.left) * (canvas.width / rect.width);
  const py = (event.clientY - rect.top) * (canvas.height / rect.height);
  const r = map.result;
  for (const area of map.layout) {
    const { x, y } = area;
    if (px < x.start || px >= x.end || py < y.start || py >= y.end) continue;
    const j = Math.min(r.d0.length - 1, Math.floor(((px - x.start) / (x.end - x.start)) * r.d0.length));
    const i = Math.min(r.steps.length - 1, Math.floor(((y.end - py) / (y.end - y.start)) * r.steps.length));
    return { law: area.controller, ...cell(r, i, j) };
  }
  return null;
}

function wireMap() {
  $('map-run').addEventListener('click', runMap);
  $('map-cancel').addEventListener('click', () => stopMap('Cancelled.'));
  $('map-resolution').addEventListener('change', runMap);
  $('map-steps-max').addEventListener('change', runMap);
  $('map-follow').addEventListener('change', followMap);
  const canvas = $('map');
  const show = (c) => {
    const parts = map.result.maps.map((m) => {
      const settle = m.settlingTime[c.index];
      return `${m.controller.toUpperCase()}: overshoot ${m.overshootPct[c.index].toFixed(2)} %, settling ${Number.isNaN(settle) ? 'not settled' : `${settle.toFixed(2)} s`}, peak torque ${m.peakTorque[c.index].toFixed(2)} N·m`;
    });
    $('map-hover').textContent = `d0 = ${c.d0.toFixed(3)} rad, m = ${short(c.m)} rad — ${parts.join(' · ')}`;
  };
  // A cell loads as the map computed it: its mode, gains, direction and t end, which differ
  // from the view's when the map does not follow it.
  const load = (c) => {
    const s = map.resultSpec;
    $('mode').value = s.mode;
    for (const name of ['kp', 'kv', 'lambda', 'k', 'direction']) {
      $(`${name}1`).value = String(s[name][0]);
      $(`${name}2`).value = String(s[name][1]);
    }
    // The map's t end is the view's, capped at 100 s: keep the view's when that is what it was.
    $('tend').value = String(lastGood && s.tEnd === Math.min(lastGood.tend, 100) ? lastGood.tend : s.tEnd);
    $('q01').value = '0';
    $('q02').value = String(c.d0);
    $('steps').value = String(c.m);
    update();
    $('response').scrollIntoView({ block: 'nearest' });
  };
  canvas.addEventListener('mousemove', (e) => {
    const c = map.result && cellAt(e);
    if (c) show(c);
  });
  canvas.addEventListener('click', (e) => {
    const c = map.result && cellAt(e);
    if (c) load(c);
  });
  // From the keyboard: the arrows move through the cells (→ larger d0, ↑ larger step), the readout
  // says where, Enter loads the cell into the plots.
  canvas.addEventListener('keydown', (e) => {
    const r = map.result;
    if (!r) return;
    const move = { ArrowLeft: [0, -1], ArrowRight: [0, 1], ArrowDown: [-1, 0], ArrowUp: [1, 0] }[e.key];
    if (!move && e.key !== 'Enter') return;
    e.preventDefault();
    const clamp = (v, n) => Math.min(n - 1, Math.max(0, v));
    const [i, j] = map.cursor ?? [r.steps.length >> 1, r.d0.length >> 1];
    map.cursor = move ? [clamp(i + move[0], r.steps.length), clamp(j + move[1], r.d0.length)] : [i, j];
    const c = cell(r, ...map.cursor);
    if (e.key === 'Enter') load(c);
    else {
      show(c);
      drawMap();
    }
  });
  document.querySelector('.map-png').addEventListener('click', () => {
    $('map').toBlob((blob) => download(`sepa-${map.result.mode}-uniformity.png`, blob));
  });
}

// ---- start -------------------------------------------------------------------------------------

async function main() {
  if (new URLSearchParams(location.search).get('embed') === '1') document.body.classList.add('embed');
  const general = document.createElement('p');
  general.id = 'general-error';
  general.className = 'error';
  general.setAttribute('role', 'alert');
  status.after(general);
  // Each field is described by its message, so a screen reader reads the message with the field.
  for (const alert of document.querySelectorAll('.error[id$="-error"]')) {
    const field = $(alert.id.slice(0, -'-error'.length));
    if (!field) continue;
    const described = [field.getAttribute('aria-describedby'), alert.id].filter(Boolean);
    field.setAttribute('aria-describedby', described.join(' '));
  }

  await init();
  playground = new Playground();

  const { state, errors } = fromQuery(location.search);
  writeForm(state);
  // A linked value the core refuses (1e308, a negative gain…) falls back to its default too. A
  // step refused for its target (q0 + m·direction beyond ±100 rad) blames the linked q0 and
  // direction when the steps would pass with their defaults, else the steps. A field refused
  // twice sends the whole view to the defaults.
  const linked = (name) => new URLSearchParams(location.search).get(name);
  const passAtDefaults = (steps) => steps.every((m) => DEFAULTS.q0.every((q, i) => Math.abs(q + m * DEFAULTS.direction[i]) <= ANGLE_MAX));
  const refused = new Set();
  for (let attempt = 0; attempt <= PAIRS.length * 2 + 3; attempt += 1) {
    const outcome = update({ fromUser: false });
    if (outcome === true || !outcome || !outcome.id) break;
    const key = PAIRS.includes(outcome.id.slice(0, -1)) ? outcome.id.slice(0, -1) : outcome.id;
    const culprits = ['q0', 'direction'].filter((name) => linked(name) !== null && !refused.has(name));
    if (key === 'steps' && culprits.length && passAtDefaults(state.steps)) {
      for (const name of culprits) {
        errors[`${name}1`] = `${labelOf(`${name}1`)}: the link's ${name}=“${clip(linked(name))}” puts a step's target beyond ±${ANGLE_MAX} rad; using the default`;
        state[name] = structuredClone(DEFAULTS[name]);
        refused.add(name);
      }
    } else {
      errors[outcome.id] = `${humanise(outcome.error, outcome.id)}; using the default`;
      if (refused.has(key)) Object.assign(state, structuredClone(DEFAULTS));
      else state[key] = structuredClone(DEFAULTS[key]);
      refused.add(key);
    }
    writeForm(state);
  }
  for (const [id, message] of Object.entries(errors)) showError(id, message);
  // An embedded view hides the form, and with it the messages beside the fields: they join the
  // general message (which may already name a failed run).
  if (document.body.classList.contains('embed') && Object.keys(errors).length) {
    general.textContent = [general.textContent, ...Object.values(errors)].filter(Boolean).join(' · ');
  }
  // The address becomes the view shown, with any refused parameter at its fallback, so that a
  // reload or "Copy link" reproduces it; a link that computed nothing is left as it was.
  if (location.search && lastGood) history.replaceState(null, '', toQuery(lastGood));

  const form = $('controls');
  form.addEventListener('input', (e) => {
    lastEdited = e.target.id;
    schedule();
  });
  form.addEventListener('change', schedule);
  form.addEventListener('submit', (e) => e.preventDefault());
  wireDownloads();
  wirePresets();
  wireMap();
  new ResizeObserver(() => { if (lastGood) drawAll(); }).observe(document.querySelector('.plots'));
  new ResizeObserver(() => drawMap()).observe($('map'));
  // A window moved to a screen of another pixel density: redraw sharp there (no resize fires).
  const watchDensity = () => {
    matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`).addEventListener('change', () => {
      if (lastGood) drawAll();
      drawMap();
      watchDensity();
    }, { once: true });
  };
  watchDensity();
}

main().catch((e) => {
  status.textContent = `The simulator could not start: ${e.message}`;
});
