// The uniformity map: worst overshoot over the initial offset d0 and the step magnitude m, for PD
// and NPD, computed in module workers with their own wasm instances (sweep-worker.js), up to
// navigator.hardwareConcurrency of them, each computing every n-th row (the sweep spec's rows:
// {start, stride}), interleaved back here into the map one worker would compute, bit for bit; drawn
// by the core. Hover or the arrow keys read a cell out, a click or Enter loads it into the view.
// The status claims a map only once it is drawn; a map that cannot be drawn says why, in the status
// and on the canvas.
import { drawUniformity } from './pkg/sepa.js';
import { $, sizeCanvas, writeOnCanvas } from './dom.js';
import { download, pngAt, pngScale, shortHash } from './downloads.js';
import { clip, parseNumber, short } from './parse.js';
import { view } from './state.js';
import { update } from './view.js';

const map = { workers: [], workerCount: 0, drawError: '', id: 0, result: null, resultSpec: null, resultStatus: '', layout: [], spec: '', timer: 0, cursor: null };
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

/** How many workers a map of `rows` rows runs on: the one set by setMapWorkers, else one per core. */
function workersFor(rows) {
  const wanted = map.workerCount || navigator.hardwareConcurrency || 1;
  return Math.max(1, Math.min(wanted, rows, 16));
}

/** Sets the number of map workers (0: one per core); for tests and benchmarks. */
export function setMapWorkers(n) {
  map.workerCount = n;
}

/** The map computed last (the merged result), or null. */
export function mapResult() {
  return map.result;
}

/** The per-cell series of a map (row-major, d0 fastest), as the core's sweep returns them. */
const MAP_SERIES = ['overshootPct', 'settlingTime', 'peakTorque', 'extraCrossings'];

/** Interleaves the workers' row subsets (part k holds rows k, k + n, …) into one result. */
function mergeParts(parts) {
  if (parts.length === 1) return parts[0];
  const n = parts.length;
  const cols = parts[0].d0.length;
  const rows = parts.reduce((sum, p) => sum + p.steps.length, 0);
  const steps = new Float64Array(rows);
  const maps = parts[0].maps.map((m) => ({
    ...m, // the names (controller, contender)
    ...Object.fromEntries(MAP_SERIES.map((key) => [key, new Float64Array(rows * cols)])),
    stats: Object.fromEntries(Object.keys(m.stats).map((k) => [k, 0])),
  }));
  parts.forEach((part, k) => {
    part.steps.forEach((m, r) => {
      const i = k + r * n;
      steps[i] = m;
      maps.forEach((out, law) => {
        const from = part.maps[law];
        for (const key of MAP_SERIES) {
          out[key].set(from[key].subarray(r * cols, (r + 1) * cols), i * cols);
        }
      });
    });
    maps.forEach((out, law) => {
      for (const key of Object.keys(out.stats)) out.stats[key] += part.maps[law].stats[key];
    });
  });
  return { ...parts[0], steps, maps };
}

/** Ends the running workers, if any (a re-run that followMap scheduled stays scheduled). */
function endWorker() {
  for (const w of map.workers) w.terminate();
  map.workers = [];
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
  const spec = mapSpec(view.lastGood);
  const field = $('map-steps-max');
  $('map-steps-max-error').textContent = typeof spec === 'string' ? spec : '';
  if (typeof spec === 'string') field.setAttribute('aria-invalid', 'true');
  else field.removeAttribute('aria-invalid');
  return typeof spec === 'string' ? null : spec;
}

/** Computes the map of the view in a new worker (ending the one running). */
function runMap() {
  clearTimeout(map.timer);
  if (!view.lastGood) {
    $('map-status').textContent = 'Nothing to map yet: the view above has not been computed.';
    return;
  }
  const spec = checkedMapSpec();
  if (!spec) return;
  stopMap();
  map.spec = JSON.stringify(spec);
  const id = ++map.id;
  const cells = spec.d0.count * spec.steps.count;
  const n = workersFor(spec.steps.count);
  const parts = new Array(n).fill(null);
  const done = new Array(n).fill(0);
  const t0 = performance.now();
  const finish = () => {
    const ms = performance.now() - t0;
    const result = mergeParts(parts);
    map.result = result;
    map.resultSpec = spec;
    map.cursor = null;
    endWorker();
    $('map-hover').textContent = '\u00a0';
    $('map-progress').value = 1;
    const worst = result.maps.map((m) => `${m.controller.toUpperCase()} ${Math.max(...m.overshootPct).toFixed(2)} %`).join(', ');
    const workers = n === 1 ? '1 worker' : `${n} workers`;
    const computed = `${result.mode} · ${spec.d0.count} × ${spec.steps.count} cells per law: ${ms.toFixed(0)} ms for ${2 * cells} simulations (${workers}) · worst overshoot ${worst}`;
    const status = $('map-status');
    status.dataset.ms = ms.toFixed(1);
    status.dataset.workers = String(n);
    status.dataset.sweepMs = parts.map((p) => p.ms.toFixed(1)).join(',');
    map.resultStatus = computed;
    showMapStatus(drawMap());
  };
  for (let k = 0; k < n; k += 1) {
    const worker = new Worker('./sweep-worker.js', { type: 'module' });
    worker.onmessage = ({ data }) => {
      if (data.id !== map.id) return;
      if (data.type === 'progress') {
        done[k] = data.done;
        $('map-progress').value = done.reduce((a, b) => a + b, 0) / (2 * cells);
      } else if (data.type === 'done') {
        parts[k] = { ...data.result, ms: data.ms };
        if (parts.every(Boolean)) finish();
      } else {
        // Not stopMap: a re-run that followMap scheduled meanwhile must still happen.
        endWorker();
        $('map-status').textContent = `Map not computed: ${data.message}`;
      }
    };
    worker.onerror = (e) => {
      endWorker();
      $('map-status').textContent = `Map worker failed: ${e.message}`;
    };
    worker.postMessage({ id, spec: n === 1 ? spec : { ...spec, rows: { start: k, stride: n } } });
    map.workers.push(worker);
  }
  $('map-cancel').disabled = false;
  $('map-status').textContent = `Computing ${2 * cells} simulations (PD and NPD, ${spec.d0.count} × ${spec.steps.count})…`;
}

/** Re-runs the map after a change of what it depends on (mode, gains, direction, t end). */
export function followMap() {
  const embedded = document.body.classList.contains('embed') && document.body.dataset.view !== 'map';
  if (!$('map-follow').checked || !view.lastGood || embedded) return;
  const spec = checkedMapSpec();
  if (!spec) return;
  const key = JSON.stringify(spec);
  clearTimeout(map.timer);
  if (key === map.spec) return; // what is running or drawn already
  if (map.resultSpec && key === JSON.stringify(map.resultSpec)) {
    // Back to the map on screen (a cell of it loaded, say): the run for another view can stop.
    endWorker();
    map.spec = key;
    showMapStatus(map.drawError);
    return;
  }
  map.timer = setTimeout(runMap, 250);
}

/**
 * Draws the map computed last, with the keyboard's cell outlined. Returns why it was not drawn
 * (also written on the canvas and in the status), or '' when it was (or waits, hidden).
 */
export function drawMap() {
  if (!map.result) return '';
  const canvas = $('map');
  if (canvas.clientWidth === 0) return '';
  const dpr = sizeCanvas(canvas);
  try {
    map.layout = drawUniformity(canvas, map.result, dpr);
  } catch (e) {
    map.layout = [];
    map.drawError = e.message;
    writeOnCanvas(canvas, `Map not drawn: ${e.message}`, dpr);
    if (!map.workers.length) showMapStatus(e.message);
    return e.message;
  }
  // A resize that makes the map drawable again brings back its own status.
  if (map.drawError && !map.workers.length) showMapStatus('');
  map.drawError = '';
  if (map.cursor) outlineCell(canvas, ...map.cursor);
  return '';
}

/** The status of the map on screen: what was computed, and why it is not drawn if it is not. */
function showMapStatus(why) {
  $('map-status').textContent = why ? `Map computed but not drawn: ${why} (${map.resultStatus})` : map.resultStatus;
  document.querySelector('.map-png').disabled = Boolean(why);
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

/** The map's controls, its pointer and keyboard, its PNG button. */
export function wireMap() {
  $('map-run').addEventListener('click', runMap);
  $('map-cancel').addEventListener('click', () => stopMap('Cancelled.'));
  $('map-resolution').addEventListener('change', runMap);
  $('map-steps-max').addEventListener('change', runMap);
  $('map-follow').addEventListener('change', followMap);
  const canvas = $('map');
  const show = (c) => {
    const parts = map.result.maps.map((m) => {
      const settle = m.settlingTime[c.index];
      return `${m.controller.toUpperCase()}: overshoot ${m.overshootPct[c.index].toFixed(2)} %, settling ${Number.isNaN(settle) ? 'not settled' : `${settle.toFixed(2)} s`}, peak torque ${m.peakTorque[c.index].toFixed(2)} N·m${m.extraCrossings[c.index] > 0 ? ', crosses a flat configuration its path did not need' : ''}`;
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
    $('tend').value = String(view.lastGood && s.tEnd === Math.min(view.lastGood.tend, 100) ? view.lastGood.tend : s.tEnd);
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
    const canvas = $('map');
    const result = map.result;
    const name = `sepa-${result.mode}-pd-npd-${shortHash(JSON.stringify(map.resultSpec))}-uniformity.png`;
    pngAt({ width: canvas.clientWidth, height: canvas.clientHeight }, pngScale(),
      (off, s) => drawUniformity(off, result, s)).then((blob) => download(name, blob));
  });
}
