// The uniformity map: worst overshoot over the initial offset d0 and the step magnitude m (or, by
// `Map axis`, the control rate, the encoder's counts or the torque limit at a 1 rad step), one heat
// map per contender of the line-up (state.contenders), on one colour
// scale or one per map (`Colour scale`), in the form's step direction or another (`Map
// direction`); the three choices are in the URL as mapScale=, mapDirection=, mapAxis=. Computed
// on the page's worker pool (pool.js), up to navigator.hardwareConcurrency workers, each
// computing every n-th row (the sweep spec's rows:
// {start, stride}), interleaved back here into the map one worker would compute, bit for bit; drawn
// by the core. Hover or the arrow keys read a cell out, a click or Enter loads it into the view.
// After a map its status names each contender's worst cell, each panel rings it, and a `Load
// worst case of LABEL` button per contender loads it (map-worst.js). A cell whose run failed is hatched, counted in the status ("1 cell failed") and read out
// with its message; the rest of the map is computed as without it.
// The status claims a map only once it is drawn; a map that cannot be drawn says why, in the status
// and on the canvas.
import { drawUniformity } from './pkg/sepa.js';
import { fullWasm } from './wasm.js';
import { $, sizeCanvas, writeOnCanvas } from './dom.js';
import { download, pngAt, pngScale, shortHash } from './downloads.js';
import { writeForm } from './form.js';
import { MAP_AXES, MAP_STEPS_MAX, mapDirectionOf, sweepSpec } from './map-spec.js';
import { cellRect, nameOf, ringWorst, worstButtons, worstCells, worstText } from './map-worst.js';
import { clip, parseNumber, short } from './parse.js';
import { MOTORS } from './state.js';
import { writeAddress } from './url.js';
import { update } from './view.js';
import { lease } from './pool.js';
import { timeLeft } from './progress.js';

const map = { leases: [], workerCount: 0, maxSteps: 0, drawError: '', id: 0, result: null, resultSpec: null, resultState: null, resultStatus: '', layout: [], spec: '', timer: 0, cursor: null, worst: [] };
let page = null; // the page's context (app.js): the view mapped and its choices
/** The view state's map choices and the select of each. */
const MAP_CHOICES = { mapScale: 'map-scale', mapDirection: 'map-direction', mapAxis: 'map-axis' };

export { nameOf };

/** The sweep of the current mode, gains, line-up and direction, or a message for the step field. */
function mapSpec(state) {
  const text = $('map-steps-max').value; // "" when the field holds no number ("1e")
  const top = parseNumber(text);
  if (Number.isNaN(top) || top <= 0 || top > MAP_STEPS_MAX) {
    return text === ''
      ? 'Largest step: enter a number'
      : `Largest step must be > 0 and ≤ ${MAP_STEPS_MAX.toFixed(4)} rad, got ${clip(text)}`;
  }
  const spec = sweepSpec(state, {
    n: Number($('map-resolution').value), top, axis: state.mapAxis,
    direction: mapDirectionOf(state, state.mapDirection),
  });
  if (map.maxSteps && typeof spec === 'object') spec.maxSteps = map.maxSteps;
  return spec;
}

/** The rows of a spec: step magnitudes or the yAxis values. */
const rowsOf = (spec) => (spec.yAxis ? spec.yAxis.values.length : spec.steps.count);

/** How many workers a map of `rows` rows runs on: the one set by setMapWorkers, else one per core. */
function workersFor(rows) {
  const wanted = map.workerCount || navigator.hardwareConcurrency || 1;
  return Math.max(1, Math.min(wanted, rows, 16));
}

/** Sets the number of map workers (0: one per core); for tests and benchmarks. */
export function setMapWorkers(n) {
  map.workerCount = n;
}

/** Caps each cell's attempted integrator steps (the sweep's `maxSteps`; 0: the core's cap of a
 * million): cells that need more fail, as a map with failed cells shows them; for tests. */
export function setMapMaxSteps(n) {
  map.maxSteps = n;
}

/** The map computed last (the merged result), or null. */
export function mapResult() {
  return map.result;
}

/** Each map's worst cell ({ name, value, i, j, index }, value null when every cell failed). */
export function mapWorst() {
  return map.worst;
}

/** Where each heat map was drawn last (canvas pixels): [{ controller, contender, x, y, rows, labels }]. */
export function mapLayout() {
  return map.layout;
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
  const values = new Float64Array(rows);
  const maps = parts[0].maps.map((m) => ({
    ...m, // the names (controller, contender)
    ...Object.fromEntries(MAP_SERIES.map((key) => [key, new Float64Array(rows * cols)])),
    stats: Object.fromEntries(Object.keys(m.stats).map((k) => [k, 0])),
    failed: [],
  }));
  parts.forEach((part, k) => {
    part.steps.forEach((m, r) => {
      const i = k + r * n;
      steps[i] = m;
      values[i] = part.yAxis.values[r];
      maps.forEach((out, law) => {
        const from = part.maps[law];
        for (const key of MAP_SERIES) {
          out[key].set(from[key].subarray(r * cols, (r + 1) * cols), i * cols);
        }
      });
    });
    maps.forEach((out, law) => {
      for (const key of Object.keys(out.stats)) out.stats[key] += part.maps[law].stats[key];
      // A failed cell's index in the part (row r, column j) is row k + r·n of the whole.
      for (const f of part.maps[law].failed) {
        const r = Math.floor(f.index / cols);
        out.failed.push({ index: (k + r * n) * cols + (f.index % cols), message: f.message });
      }
    });
  });
  for (const m of maps) m.failed.sort((a, b) => a.index - b.index);
  return { ...parts[0], steps, yAxis: { quantity: parts[0].yAxis.quantity, values }, maps };
}

/** The failure of cell `index` in map `m`, or undefined. */
const failureAt = (m, index) => m.failed?.find((f) => f.index === index);

/** "1 cell failed", "3 cells failed" over the maps of a result, or '' when none did. */
function failedText(result) {
  const n = result.maps.reduce((sum, m) => sum + (m.failed?.length ?? 0), 0);
  return n === 0 ? '' : `${n} ${n === 1 ? 'cell' : 'cells'} failed`;
}

/**
 * Ends the running map: its workers are ended (a busy worker cannot be interrupted), or with
 * `keep` (a map that finished) handed back to the pool, where the next map or design finds them
 * started. A re-run that followMap scheduled stays scheduled.
 */
function endWorker({ keep = false } = {}) {
  for (const w of map.leases) {
    if (keep) w.release();
    else w.end();
  }
  map.leases = [];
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
  const spec = mapSpec(page.shown());
  const field = $('map-steps-max');
  $('map-steps-max-error').textContent = typeof spec === 'string' ? spec : '';
  if (typeof spec === 'string') field.setAttribute('aria-invalid', 'true');
  else field.removeAttribute('aria-invalid');
  return typeof spec === 'string' ? null : spec;
}

/** Computes the map of the view in a new worker (ending the one running). */
function runMap() {
  clearTimeout(map.timer);
  if (!page.shown()) {
    $('map-status').textContent = 'Nothing to map yet: the view above has not been computed.';
    return;
  }
  const spec = checkedMapSpec();
  if (!spec) return;
  stopMap();
  map.spec = JSON.stringify(spec);
  const state = page.shown();
  const id = ++map.id;
  const rows = rowsOf(spec);
  const laws = spec.contenders.length;
  const cells = spec.d0.count * rows;
  const n = workersFor(rows);
  const parts = new Array(n).fill(null);
  const done = new Array(n).fill(0);
  const t0 = performance.now();
  const drawable = fullWasm(); // drawUniformity is in the full module, which the workers load too
  drawable.catch(() => {}); // a module that does not load fails the workers' jobs, which say so
  const finish = () => {
    const ms = performance.now() - t0;
    const result = mergeParts(parts);
    map.result = result;
    map.resultSpec = spec;
    map.resultState = state;
    map.cursor = null;
    map.worst = worstCells(result);
    worstButtons($('map-worst'), map.worst, (w) => loadCell(cell(result, w.i, w.j)));
    endWorker({ keep: true });
    $('map-hover').textContent = '\u00a0';
    $('map-progress').value = 1;
    const worst = worstText(result, map.worst);
    const workers = n === 1 ? '1 worker' : `${n} workers`;
    const rate = spec.yAxis?.quantity === 'encoder' ? `, ${spec.controlRate} Hz` : '';
    const axis = spec.yAxis ? ` over d0 × ${MAP_AXES[spec.yAxis.quantity].label} (${MAP_AXES[spec.yAxis.quantity].unit}) at a ${short(result.steps[0])} rad step${rate}` : '';
    const failed = failedText(result);
    const computed = `${result.mode} · ${spec.d0.count} × ${rows} cells per contender${axis}: ${ms.toFixed(0)} ms for ${laws * cells} simulations (${workers}) · direction (${spec.direction.join(', ')}) · worst overshoot ${worst}${failed ? ` · ${failed} (hatched; hover one for why)` : ''}`;
    const status = $('map-status');
    status.dataset.failed = String(result.maps.reduce((sum, m) => sum + m.failed.length, 0));
    status.dataset.ms = ms.toFixed(1);
    status.dataset.workers = String(n);
    status.dataset.sweepMs = parts.map((p) => p.ms.toFixed(1)).join(',');
    map.resultStatus = computed;
    showMapStatus(drawMap());
  };
  const computing = `Computing ${laws * cells} simulations (${spec.contenders.map((c) => c.label ?? c.law.toUpperCase()).join(', ')}; ${spec.d0.count} × ${rows})…`;
  for (let k = 0; k < n; k += 1) {
    const worker = lease();
    map.leases.push(worker);
    const onProgress = (data) => {
      if (id !== map.id) return;
      done[k] = data.done;
      const sum = done.reduce((a, b) => a + b, 0);
      $('map-progress').value = sum / (laws * cells);
      const left = timeLeft(sum, laws * cells, performance.now() - t0);
      $('map-status').textContent = left ? `${computing} ${left}` : computing;
    };
    worker.request({ kind: 'sweep', spec: n === 1 ? spec : { ...spec, rows: { start: k, stride: n } } }, { onProgress })
      .then((data) => {
        if (id !== map.id) return;
        parts[k] = { ...data.result, ms: data.ms };
        if (parts.every(Boolean)) return drawable.then(() => { if (id === map.id) finish(); });
      }).catch((e) => {
        if (id !== map.id || e.cancelled) return;
        // Not stopMap: a re-run that followMap scheduled meanwhile must still happen.
        endWorker();
        $('map-status').textContent = `Map not computed: ${e.message}`;
      });
  }
  $('map-cancel').disabled = false;
  $('map-status').textContent = computing;
}

/** Re-runs the map after a change of what it depends on (mode, gains, direction, t end). */
export function followMap() {
  const embedded = document.body.classList.contains('embed') && document.body.dataset.view !== 'map';
  if (!$('map-follow').checked) clearTimeout(map.timer); // unfollowed: no follow-up is due
  if (!$('map-follow').checked || !page.shown() || embedded) return;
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
  // Four or more maps wrap into two rows: a taller canvas keeps them near square.
  canvas.dataset.panels = String(map.result.maps.length);
  const dpr = sizeCanvas(canvas);
  try {
    map.layout = drawUniformity(canvas, map.result, dpr, page.view.get().mapScale);
  } catch (e) {
    map.layout = [];
    map.drawError = e.message;
    writeOnCanvas(canvas, `Map not drawn: ${e.message}`, dpr);
    if (!map.leases.length) showMapStatus(e.message);
    return e.message;
  }
  // A resize that makes the map drawable again brings back its own status.
  if (map.drawError && !map.leases.length) showMapStatus('');
  map.drawError = '';
  ringWorst(canvas, map.result, map.layout, map.worst, dpr);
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
  for (const panel of map.layout) {
    const { left, top, w, h } = cellRect(panel, r, i, j);
    ctx.lineWidth = 3 * dpr;
    ctx.strokeStyle = '#000';
    ctx.strokeRect(left, top, w, h);
    ctx.lineWidth = dpr;
    ctx.strokeStyle = '#fff';
    ctx.strokeRect(left, top, w, h);
  }
  ctx.restore();
}

/** Cell (i, j) of the map's result r: row i, d0 index j, their values (the row's step m and its
 * yAxis value v), the flat index. */
const cell = (r, i, j) => ({ i, j, d0: r.d0[j], m: r.steps[i], v: r.yAxis?.values[i], index: i * r.d0.length + j });

/** The cell under a pointer event: { law, i, j, d0, m, index } or null. */
function cellAt(event) {
  const canvas = $('map');
  const rect = canvas.getBoundingClientRect();
  const px = (event.clientX - rect.left) * (canvas.width / rect.width);
  const py = (event.clientY - rect.top) * (canvas.height / rect.height);
  const r = map.result;
  for (const area of map.layout) {
    const { x, y, rows } = area;
    if (px < x.start || px >= x.end || py < y.start || py >= y.end) continue;
    const j = Math.min(r.d0.length - 1, Math.floor(((px - x.start) / (x.end - x.start)) * r.d0.length));
    const below = rows ? rows.findIndex((edge, k) => k > 0 && py > edge) : -1;
    const i = rows
      ? Math.max(0, (below < 0 ? rows.length - 1 : below) - 1)
      : Math.min(r.steps.length - 1, Math.floor(((y.end - py) / (y.end - y.start)) * r.steps.length));
    return { law: area.controller, ...cell(r, i, j) };
  }
  return null;
}

/**
 * Loads cell `c` as the map computed it: the view state it was computed for (mode, gains,
 * line-up, real-time fields, t end, which differ from the view's when the map does not follow
 * it), with the map's direction, q0 = (0, d0), the cell's step and its row's quantity.
 */
function loadCell(c) {
  const s = map.resultSpec;
  const state = { ...map.resultState, direction: s.direction, q0: [0, c.d0], steps: [c.m] };
  const q = s.yAxis?.quantity;
  if (q === 'controlRate' || q === 'encoder') state[q] = c.v;
  if (q === 'torqueLimit') state.torqueLimit = MOTORS[state.mode].map(() => c.v);
  writeForm(state);
  update();
  $('response').scrollIntoView({ block: 'nearest' });
}

/** Puts the view state's choice `key` (mapScale, mapDirection, mapAxis) from its select into the view and the address. */
function choose(key) {
  page.view.update({ [key]: $(MAP_CHOICES[key]).value });
  writeAddress(page.view.get());
}

/** The map's controls (its choices as the view state has them), its pointer and keyboard, its PNG button. */
export function wireMap(context) {
  page = context;
  for (const [key, id] of Object.entries(MAP_CHOICES)) $(id).value = page.view.get()[key];
  $('map-run').addEventListener('click', runMap);
  $('map-cancel').addEventListener('click', () => stopMap('Cancelled.'));
  $('map-resolution').addEventListener('change', runMap);
  $('map-steps-max').addEventListener('change', runMap);
  $('map-follow').addEventListener('change', followMap);
  // The colour scale only redraws; the direction and the axis change what is computed.
  $('map-scale').addEventListener('change', () => {
    choose('mapScale');
    showMapStatus(drawMap());
  });
  for (const key of ['mapDirection', 'mapAxis']) {
    $(MAP_CHOICES[key]).addEventListener('change', () => {
      choose(key);
      runMap();
    });
  }
  const canvas = $('map');
  const show = (c) => {
    const parts = map.result.maps.map((m) => {
      const failure = failureAt(m, c.index);
      if (failure) return `${nameOf(m)}: failed — ${failure.message}`;
      const settle = m.settlingTime[c.index];
      return `${nameOf(m)}: overshoot ${m.overshootPct[c.index].toFixed(2)} %, settling ${Number.isNaN(settle) ? 'not settled' : `${settle.toFixed(2)} s`}, peak torque ${m.peakTorque[c.index].toFixed(2)} N·m${m.extraCrossings[c.index] > 0 ? ', crosses a flat configuration its path did not need' : ''}`;
    });
    const q = map.result.yAxis?.quantity ?? 'step';
    const row = q === 'step' ? `m = ${short(c.m)} rad` : `${MAP_AXES[q].label} = ${short(c.v)} ${MAP_AXES[q].unit}, m = ${short(c.m)} rad`;
    $('map-hover').textContent = `d0 = ${c.d0.toFixed(3)} rad, ${row} — ${parts.join(' · ')}`;
  };
  const load = loadCell;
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
    const laws = result.maps.map((m) => m.controller).join('-');
    const name = `sepa-${result.mode}-${laws}-${shortHash(JSON.stringify(map.resultSpec))}-uniformity.png`;
    const colours = page.view.get().mapScale;
    pngAt({ width: canvas.clientWidth, height: canvas.clientHeight }, pngScale(),
      (off, s) => drawUniformity(off, result, s, colours)).then((blob) => download(name, blob));
  });
}
