// The figures: each chart's canvas drawn by the core from the kept result, at the canvas's size
// in device pixels. Each draw returns where the chart's panels landed (its layout: plotting
// rectangles in canvas pixels and their data ranges), kept for what is drawn over the charts
// (the time cursor's overlays), which are told after every draw.
import { $, sizeCanvas, writeOnCanvas } from './dom.js';
import { chartLegends } from './legend.js';
import { CHARTS, view } from './state.js';

const drawn = []; // called with (layouts) after every drawAll

/** The layout of each chart last drawn, by chart name ({panels: [...]}). */
export const layouts = {};

/** Calls `listener(layouts)` after every drawAll (a new result, a resize, a new pixel density). */
export function afterDraw(listener) {
  drawn.push(listener);
}

/**
 * Draws every chart of the kept result; a hidden canvas (zero width) waits for the next resize.
 * A chart that cannot be drawn says why on its canvas and below the form; returns how many failed.
 */
export function drawAll() {
  let failed = 0;
  for (const name of CHARTS) {
    const canvas = $(name);
    if (canvas.clientWidth === 0) continue;
    const dpr = sizeCanvas(canvas);
    try {
      // Without the steps and contenders in each chart's legend: legend.js shows them once.
      layouts[name] = view.playground.draw(name, canvas, dpr, chartLegends());
    } catch (e) {
      failed += 1;
      layouts[name] = { panels: [] };
      writeOnCanvas(canvas, `The ${name} plot could not be drawn: ${e.message}`, dpr);
      $('general-error').textContent = `The ${name} plot could not be drawn: ${e.message}`;
    }
  }
  for (const listener of drawn) listener(layouts);
  return failed;
}
