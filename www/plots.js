// The figures: each chart's canvas drawn by the core from the kept result, at the canvas's size
// in device pixels.
import { $, sizeCanvas, writeOnCanvas } from './dom.js';
import { CHARTS, view } from './state.js';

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
      view.playground.draw(name, canvas, dpr);
    } catch (e) {
      failed += 1;
      writeOnCanvas(canvas, `The ${name} plot could not be drawn: ${e.message}`, dpr);
      $('general-error').textContent = `The ${name} plot could not be drawn: ${e.message}`;
    }
  }
  return failed;
}
