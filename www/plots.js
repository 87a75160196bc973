// The figures: each chart's canvas drawn by the core from the kept result, at the canvas's size
// in device pixels. Each draw returns where the chart's panels landed (its layout: plotting
// rectangles in canvas pixels and their data ranges), kept for what is drawn over the charts
// (the time cursor's overlays), which are told after every draw.
//
// Only the charts on screen are drawn by the update that changed them: a chart whose canvas is
// farther than NEAR px from the viewport is marked stale (data-stale on its canvas) and drawn
// when it scrolls near, or when the page is next idle, a few at a time — so an edit's pixels
// cost the charts one sees (the heaviest view's six charts drew in ~40 ms, two of them in ~12),
// and every chart is still current a moment later. A draw that fails says why on its canvas,
// in the page's general message, and in the status line.
import { $, sizeCanvas, writeOnCanvas } from './dom.js';
import { chartLegends } from './legend.js';
import { OnScreen, whenIdle } from './later.js';
import { CHARTS, view } from './state.js';

const NEAR = 50; // CSS px beyond the viewport within which a chart counts as on screen
const drawn = []; // called with (layouts) after every batch of draws
const drawers = new Map(CHARTS.map((name) => [name, (canvas, dpr) => view.playground.draw(name, canvas, dpr, chartLegends())]));
const stale = new Set(); // charts whose canvas shows an older result than the kept one
const onScreen = new OnScreen(NEAR, (canvas) => {
  if (stale.has(canvas.id) && flush(isNear)) noteFailure();
});
let idle = false; // an idle callback is pending

/** The layout of each chart last drawn, by chart name ({panels: [...]}). */
export const layouts = {};

/** Calls `listener(layouts)` after every batch of draws (a new result, a resize, a scroll). */
export function afterDraw(listener) {
  drawn.push(listener);
}

/**
 * Adds chart `name` (canvas id `name`) drawn by `draw(canvas, dpr)` → layout, besides the core's
 * CHARTS: the robot view.
 */
export function defineChart(name, draw) {
  drawers.set(name, draw);
  onScreen.watch($(name));
}

/** Draws chart `name` now, or marks it stale when it is off screen. */
export function redraw(name) {
  stale.add(name);
  if (flush(isNear)) noteFailure();
}

/**
 * Marks every chart stale and draws those on screen; the others follow when they come near the
 * viewport or the page is idle. A hidden canvas (zero width) waits for the next resize. Returns
 * how many of the charts drawn now failed.
 */
export function drawAll() {
  for (const name of drawers.keys()) {
    onScreen.watch($(name));
    stale.add(name);
  }
  return flush(isNear);
}

/** Whether `canvas` (a chart's) shows an older result than the kept one, until it is drawn. */
export function isStale(canvas) {
  return 'stale' in canvas.dataset;
}

/** Draws every stale chart now (before printing: a page printed is every chart at once). */
export function drawStale() {
  if (flush(() => true)) noteFailure();
}

/** Whether chart `name` is on screen (one not reported yet counts as on screen). */
function isNear(name) {
  return onScreen.isNear($(name));
}

/**
 * Draws the stale charts that `pick` accepts (while an idle `deadline` leaves time), tells the
 * listeners, schedules the rest; returns how many failed.
 */
function flush(pick, deadline = null) {
  let failed = 0;
  let any = false;
  for (const name of [...stale]) {
    if (!pick(name)) continue;
    if (deadline && any && deadline.timeRemaining() < 8) break;
    any = true;
    if (!drawOne(name)) failed += 1;
  }
  if (any) for (const listener of drawn) listener(layouts);
  scheduleIdle();
  return failed;
}

/** Draws chart `name`; false when it could not be drawn (the canvas then says why). */
function drawOne(name) {
  const canvas = $(name);
  if (!view.playground?.runCount() || canvas.clientWidth === 0) {
    stale.delete(name);
    delete canvas.dataset.stale;
    return true;
  }
  const dpr = sizeCanvas(canvas);
  let ok = true;
  try {
    // Without the steps and contenders in each chart's legend: legend.js shows them once.
    layouts[name] = drawers.get(name)(canvas, dpr);
    // The conditions the chart's subtitle lists, for screen readers too.
    canvas.setAttribute('aria-description', (layouts[name].subtitle ?? []).join(' '));
  } catch (e) {
    ok = false;
    layouts[name] = { panels: [] };
    writeOnCanvas(canvas, `The ${name} plot could not be drawn: ${e.message}`, dpr);
    $('general-error').textContent = `The ${name} plot could not be drawn: ${e.message}`;
  }
  stale.delete(name);
  delete canvas.dataset.stale;
  return ok;
}

/** A chart drawn after its update failed: the status line, written by then, says so too. */
function noteFailure() {
  const status = $('status');
  if (!/not drawn/.test(status.textContent)) status.textContent += '; a plot was not drawn (see the message)';
}

/** Draws the remaining stale charts when the page is idle (at the latest after a second). */
function scheduleIdle() {
  for (const name of stale) $(name).dataset.stale = '';
  if (!stale.size || idle) return;
  idle = true;
  whenIdle((deadline) => {
    idle = false;
    if (flush(() => true, deadline)) noteFailure();
  });
}
