// The figures: each chart's canvas drawn by the core from the kept result, at the canvas's size
// in device pixels. Each draw returns where the chart's panels landed (its layout: plotting
// rectangles in canvas pixels and their data ranges), kept for what is drawn over the charts
// (the time cursor's overlays), which are told after every draw.
import { $, sizeCanvas } from './dom.js';
import { CHARTS, view } from './state.js';

const drawn = []; // called with (layouts) after every drawAll

/** The layout of each chart last drawn, by chart name ({panels: [...]}). */
export const layouts = {};

/** Calls `listener(layouts)` after every drawAll (a new result, a resize, a new pixel density). */
export function afterDraw(listener) {
  drawn.push(listener);
}

/** Draws every chart of the kept result; a hidden canvas (zero width) waits for the next resize. */
export function drawAll() {
  for (const name of CHARTS) {
    const canvas = $(name);
    if (canvas.clientWidth === 0) continue;
    try {
      layouts[name] = view.playground.draw(name, canvas, sizeCanvas(canvas));
    } catch (e) {
      layouts[name] = { panels: [] };
      $('general-error').textContent = `The ${name} plot could not be drawn: ${e.message}`;
    }
  }
  for (const listener of drawn) listener(layouts);
}
