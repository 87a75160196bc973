// The uniformity map of <sepa-chart view="map"> (sepa-element.js): the page's map for the
// element's view state, at the page's default Resolution and Largest step, its colour scale, map
// direction and map axis read from mapScale=, mapDirection= and mapAxis= as a link's are (map.js);
// swept by the page's one wasm on the main thread (an element has no worker) and drawn by the core.
import { drawUniformity, sweep } from './pkg/sepa.js';
import { MAP_AXES, MAP_DEFAULTS, MAP_DIRECTIONS, MAP_SCALES, mapDirectionOf, sweepSpec } from './map-spec.js';
import { clip } from './parse.js';

/** The values each of the map's parameters may take (the page's options). */
const CHOICES = { mapScale: MAP_SCALES, mapDirection: ['form', ...MAP_DIRECTIONS], mapAxis: Object.keys(MAP_AXES) };

/**
 * The map's three choices in `params`, taken out of it; one that is not an option keeps its
 * default and leaves a message in `notes`.
 */
export function mapChoices(params, notes) {
  const choice = {};
  for (const [key, values] of Object.entries(CHOICES)) {
    const given = params.get(key);
    params.delete(key);
    const value = given?.replace(/\s+/g, '');
    choice[key] = values.includes(value) ? value : MAP_DEFAULTS[key];
    if (given !== null && !values.includes(value)) {
      notes.push(`the link's ${key}=“${clip(given)}” is not one of ${values.join(', ')}: using the default`);
    }
  }
  return choice;
}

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

/** Draws a computed map on `canvas` (its backing store in device pixels); returns its layout. */
export function drawMap(canvas, result, dpr, scale) {
  return drawUniformity(canvas, result, dpr, scale);
}
