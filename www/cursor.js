// The time cursor (SPEC §14): one time t shared by every time-axis chart (a vertical line), the
// phase planes (a marker at (e(t), ė(t)) per run) and whatever registers with onCursor (the robot
// view), with a readout of the focused run at t. The `Time` slider (one sample per step, so the
// arrow keys step one sample), `Play`/`Pause` at a chosen speed, and a drag across any time-axis
// chart move it. Nothing here recomputes or redraws a chart: the cursor is drawn on each chart's
// overlay (overlay.js) from the samples the core kept (`Playground.sampleAt`: one sample of a
// run, not its whole series), placed by the layout each chart's draw returned (plots.js).
import { contenderNames } from './contenders.js';
import { $ } from './dom.js';
import { canvasPoint, clearedContext, columnOf, dirty, inside, overlayOf, rowOf, stepColor, valueAtColumn } from './overlay.js';
import { isStale, layouts } from './plots.js';

/** The charts with a time axis: the cursor is a vertical line on each of their panels. */
export const TIME_CHARTS = ['response', 'torque', 'omega', 'lyapunov'];

/**
 * The cursor's state. `runs[i]` is run i of the kept result (compute's row order): its `law`,
 * `contender`, `contenderIndex`, `step` and `stepIndex` (its step's colour index), and `at(j)`,
 * its values at sample j (`Playground.sampleAt`: `{t, q, qdot, e, u, omega, motors}`); `t` is
 * the cursor time (s), `dt` the sample spacing, `samples` the runs' sample count; `stats`
 * records playback frames for the benches.
 */
export const cursor = {
  runs: [], t: 0, dt: 0.01, tEnd: 0, samples: 1, focus: 0, playing: false, speed: 1, last: 0, wrote: 0,
  stats: { frames: [], draws: [] },
};
const listeners = []; // called with (cursor, sample) after every cursor draw
let page = null; // the page's context (app.js): its engine keeps the runs

/** Calls `listener(cursor, sample)` whenever the cursor is drawn (the robot view's pose). */
export function onCursor(listener) {
  listeners.push(listener);
}

/** The sample index at the cursor time. */
export function sampleAt(t = cursor.t) {
  const last = cursor.samples - 1;
  return Math.max(0, Math.min(last, Math.round(t / cursor.dt)));
}

/** The focused run (the `Focus` select), or undefined before the first result. */
export function focusedRun() {
  return cursor.runs[cursor.focus];
}

/** Reads the kept result's runs after a compute and redraws the cursor on the new charts. */
export function followResult(state, rows) {
  const pg = page.engine;
  const steps = state.steps.length;
  // Compute's rows are line-up-major, then step: run i is contender ⌊i / steps⌋ at step i mod steps.
  cursor.runs = rows.map((row, i) => ({
    law: row.law, contender: row.contender, contenderIndex: Math.floor(i / steps), step: row.step,
    stepIndex: i % steps, at: (j) => pg.sampleAt(i, j),
  }));
  const first = cursor.runs[0]?.at(0);
  cursor.samples = first?.samples ?? 1;
  cursor.dt = cursor.samples > 1 ? cursor.runs[0].at(1).t : 1;
  cursor.tEnd = cursor.samples > 1 ? cursor.runs[0].at(cursor.samples - 1).t : 0;
  const slider = $('time');
  slider.max = String(cursor.tEnd);
  slider.step = String(cursor.dt);
  cursor.t = Math.min(cursor.t, cursor.tEnd);
  cursor.names = contenderNames(state.contenders ?? []);
  fillFocus(rows);
  drawCursor();
}

/** A run's contender as the page names it (contenders.js contenderNames). */
export function runName(run) {
  return cursor.names?.[run.contenderIndex] ?? run.contender ?? run.law.toUpperCase();
}

/**
 * The `Focus` choices, one per run (contender × step, by the contender's name); keeps the chosen
 * run when it still exists, else the first NPD.
 */
function fillFocus(rows) {
  const select = $('focus');
  const before = select.value === '' ? null : select.options[select.selectedIndex]?.textContent;
  const labels = rows.map((row, i) => `${runName(cursor.runs[i] ?? row)} · m = ${row.step} rad`);
  // An edit of a gain keeps the runs and their names: the options stay (new ones relayout the page).
  if (labels.length !== select.options.length || labels.some((l, i) => select.options[i].textContent !== l)) {
    select.replaceChildren(...labels.map((l, i) => new Option(l, String(i))));
  }
  const kept = labels.indexOf(before);
  const npd = rows.findIndex((row) => row.law === 'npd');
  cursor.focus = kept >= 0 ? kept : Math.max(0, npd);
  select.value = String(cursor.focus);
}

/** Moves the cursor to `t` (clamped to the runs) and draws it. */
export function setTime(t) {
  cursor.t = Math.max(0, Math.min(cursor.tEnd, t));
  $('time').value = String(cursor.t);
  drawCursor();
}

/**
 * Whether `cursor.runs` are the kept result's: a compute's own redraw (drawAll tells its
 * listeners, this cursor among them) comes before followResult reads the new runs, and the old
 * runs' indices may then be beyond the new result's.
 */
function current() {
  const pg = page.engine;
  return pg.runCount() === cursor.runs.length && pg.sampleAt(0, 0).samples === cursor.samples;
}

let queued = false; // a drawCursor is due at the end of this task

/**
 * Draws the cursor on every overlay and writes the readout, once at the end of the current task
 * however often it is asked (an edit asks after its charts are drawn and again after the new
 * runs are read; each overlay's recording would otherwise hold every call's markers until the
 * frame rasters them).
 */
export function drawCursor() {
  if (queued) return;
  queued = true;
  queueMicrotask(() => {
    queued = false;
    drawCursorNow();
  });
}

/** Draws the cursor now; records its own time. */
function drawCursorNow() {
  if (!cursor.runs.length || !current()) return;
  const start = performance.now();
  const i = sampleAt();
  const t = cursor.runs[0].at(i).t;
  for (const name of TIME_CHARTS) drawTimeLine(name, t);
  drawPhaseMarkers(i);
  for (const listener of listeners) listener(cursor, i);
  // While playing, the text (a relayout) follows at 10 Hz; the lines and markers every frame.
  if (!cursor.playing || start - cursor.wrote >= 100) {
    cursor.wrote = start;
    writeReadout(i);
  }
  record(cursor.stats.draws, performance.now() - start);
}

/** Appends to a playback record, keeping the last few thousand entries. */
function record(list, value) {
  if (list.length >= 8192) list.splice(0, 4096);
  list.push(value);
}

function drawTimeLine(name, t) {
  const canvas = $(name);
  const ctx = clearedContext(canvas);
  if (isStale(canvas)) return; // drawn again with the chart (an afterDraw)
  const dpr = window.devicePixelRatio || 1;
  ctx.strokeStyle = 'rgba(20, 20, 20, 0.75)';
  ctx.lineWidth = Math.max(1, dpr);
  ctx.beginPath();
  for (const panel of layouts[name]?.panels ?? []) {
    const x = Math.round(columnOf(panel, t)) + 0.5;
    ctx.moveTo(x, panel.y);
    ctx.lineTo(x, panel.y + panel.height);
    dirty(canvas, x - ctx.lineWidth, panel.y, 2 * ctx.lineWidth, panel.height);
  }
  ctx.stroke();
}

/** Fills a disc of radius `r` at (`x`, `y`) in `colour`. */
function disc(ctx, x, y, r, colour) {
  ctx.beginPath();
  ctx.arc(x, y, r, 0, 2 * Math.PI);
  ctx.fillStyle = colour;
  ctx.fill();
}

function drawPhaseMarkers(i) {
  const canvas = $('phase');
  const ctx = clearedContext(canvas);
  if (isStale(canvas)) return;
  const dpr = window.devicePixelRatio || 1;
  for (const panel of layouts.phase?.panels ?? []) {
    const j = panel.joint ?? 0;
    ctx.save();
    ctx.beginPath();
    ctx.rect(panel.x, panel.y, panel.width, panel.height);
    ctx.clip();
    cursor.runs.forEach((run, k) => {
      const s = run.at(i);
      const x = columnOf(panel, s.e[j]);
      const y = rowOf(panel, -s.qdot[j]);
      const r = (k === cursor.focus ? 5 : 3.5) * dpr;
      const reach = r + (k === cursor.focus ? 4 : 1) * dpr;
      dirty(canvas, x - reach, y - reach, 2 * reach, 2 * reach);
      // The first contender is solid on the charts: its markers are filled (a white rim), the
      // others' hollow (a ring 2 px wide in the step's colour). Each is two filled discs: a
      // browser without a GPU rasters a stroke wider than a pixel many times slower than a fill.
      const hollow = run.contenderIndex > 0;
      const colour = stepColor(run.stepIndex);
      const [outer, inner] = hollow ? [colour, '#fff'] : ['#fff', colour];
      const rim = (hollow ? 1 : 0.5) * dpr;
      disc(ctx, x, y, r + rim, outer);
      disc(ctx, x, y, r - rim, inner);
      if (k === cursor.focus) {
        ctx.beginPath();
        ctx.arc(x, y, r + 2.5 * dpr, 0, 2 * Math.PI);
        ctx.lineWidth = 1.5 * dpr;
        ctx.strokeStyle = '#111';
        ctx.stroke();
      }
    });
    ctx.restore();
  }
}

/** A value for the readout: 4 decimals, or 4 significant digits when very large or small. */
export function format(v) {
  const a = Math.abs(v);
  return a !== 0 && (a >= 1e4 || a < 1e-3) ? v.toExponential(3) : v.toFixed(4);
}

function writeReadout(i) {
  const run = focusedRun();
  if (!run) return;
  const s = run.at(i);
  const pair = (v) => `(${format(v[0])}, ${format(v[1])})`;
  const m = s.motors;
  $('time-value').textContent = `${s.t.toFixed(2)} s`;
  $('readout').textContent = `t = ${s.t.toFixed(3)} s · ${runName(run)}, m = ${run.step} rad: `
    + `q = ${pair(s.q)} rad · q̇ = ${pair(s.qdot)} rad/s · Ω = ${pair(s.omega)} · u = ${pair(s.u)} N·m · `
    + `${Object.entries(m).map(([name, v]) => `τ${name.length > 1 ? ` ${name}` : name} = ${format(v)}`).join(', ')} N·m`;
}

/** Starts playback at the chosen speed (from 0 when at the end). */
export function play() {
  if (cursor.playing || !cursor.runs.length) return;
  if (cursor.t >= cursor.tEnd) setTime(0);
  cursor.playing = true;
  cursor.last = performance.now();
  $('play').textContent = 'Pause';
  $('readout').setAttribute('aria-live', 'off'); // a readout per frame would flood a screen reader
  requestAnimationFrame(frame);
}

/** Stops playback where it is. */
export function pause() {
  if (!cursor.playing) return;
  cursor.playing = false;
  $('play').textContent = 'Play';
  $('readout').setAttribute('aria-live', 'polite');
  // Announced once, where it stopped: by the cursor's draw when one is due this task.
  if (!queued) writeReadout(sampleAt());
}

function frame(now) {
  if (!cursor.playing) return;
  record(cursor.stats.frames, now);
  const elapsed = Math.max(0, now - cursor.last) / 1000;
  cursor.last = now;
  setTime(cursor.t + elapsed * cursor.speed);
  if (cursor.t >= cursor.tEnd) pause();
  else requestAnimationFrame(frame);
}

/** A drag across a time-axis chart moves the cursor to the time under the pointer. */
function wireDrag(name) {
  const canvas = $(name);
  const overlay = overlayOf(canvas);
  overlay.classList.add('scrub');
  const timeAt = (event) => {
    const p = canvasPoint(overlay, event);
    const panels = layouts[name]?.panels ?? [];
    return { p, panel: panels.find((panel) => inside(panel, p, 6)) };
  };
  overlay.addEventListener('pointerdown', (event) => {
    const { p, panel } = timeAt(event);
    if (!panel || !cursor.runs.length) return;
    overlay.setPointerCapture(event.pointerId);
    overlay.dragPanel = panel;
    setTime(valueAtColumn(panel, p.x));
    event.preventDefault();
  });
  overlay.addEventListener('pointermove', (event) => {
    if (!overlay.dragPanel || !overlay.hasPointerCapture(event.pointerId)) return;
    setTime(valueAtColumn(overlay.dragPanel, canvasPoint(overlay, event).x));
  });
  const end = () => { overlay.dragPanel = null; };
  overlay.addEventListener('pointerup', end);
  overlay.addEventListener('pointercancel', end);
}

/** Wires the cursor's controls and the drags; call once, after the charts' canvases exist. */
export function wireCursor(context) {
  page = context;
  const slider = $('time');
  slider.addEventListener('input', () => setTime(Number(slider.value)));
  $('play').addEventListener('click', () => (cursor.playing ? pause() : play()));
  const speed = $('speed');
  cursor.speed = Number(speed.value);
  speed.addEventListener('change', () => { cursor.speed = Number(speed.value); });
  $('focus').addEventListener('change', (e) => {
    cursor.focus = Number(e.target.value);
    drawCursor();
  });
  for (const name of TIME_CHARTS) wireDrag(name);
  overlayOf($('phase'));
}
