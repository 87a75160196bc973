// The uniformity map of <sepa-chart view="map"> (sepa-element.js): the page's map for the
// element's view state, at the page's default Resolution and Largest step, its colour scale, map
// direction and map axis read from mapScale=, mapDirection= and mapAxis= by the core's permalink;
// swept by the page's full wasm module on the main thread (an element has no worker) and drawn by the core,
// each panel's worst cell ringed as on the page (map-worst.js).
import { drawUniformity, sweep } from './pkg/sepa.js';
import { MAP_DEFAULTS, mapDirectionOf, sweepSpec } from './map-spec.js';
import { ringWorst, worstCells } from './map-worst.js';

/** The map of a view state for `choice`: `{ result }`, the core's sweep, or `{ failure }`, why not. */
export function computeMap(state, choice) {
  const spec = sweepSpec(state, {
    n: MAP_DEFAULTS.resolution, top: MAP_DEFAULTS.stepsMax, axis: choice.mapAxis,
    direction: mapDirectionOf(state, choice.mapDirection),
  });
  if (typeof spec === 'string') return { failure: spec };
  try {
    return { result: sweep(spec) };
  } catch (e) {
    return { failure: e.message };
  }
}

/** Draws a computed map on `canvas` (its backing store in device pixels), its worst cells ringed; returns its layout. */
export function drawMap(canvas, result, dpr, scale) {
  const layout = drawUniformity(canvas, result, dpr, scale);
  ringWorst(canvas, result, layout, worstCells(result), dpr);
  return layout;
}
