// The figures: each chart's canvas drawn by the core from the kept result, at the canvas's size
// in device pixels.
import { $, sizeCanvas } from './dom.js';
import { CHARTS, view } from './state.js';

/** Draws every chart of the kept result; a hidden canvas (zero width) waits for the next resize. */
export function drawAll() {
  for (const name of CHARTS) {
    const canvas = $(name);
    if (canvas.clientWidth === 0) continue;
    try {
      view.playground.draw(name, canvas, sizeCanvas(canvas));
    } catch (e) {
      $('general-error').textContent = `The ${name} plot could not be drawn: ${e.message}`;
    }
  }
}
