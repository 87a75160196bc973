// The uniformity map's sweep for a view state (SPEC §13, §12's map axes): which contenders, gains,
// direction, d0 columns and rows (step magnitudes, or a real-time quantity) the core sweeps. No
// DOM: the page's map (map.js) gives it its controls' values, <sepa-chart view="map">
// (sepa-element.js) the page's defaults and its mapDirection= and mapAxis= attributes.

/** The largest step magnitude a map may reach (rad). */
export const MAP_STEPS_MAX = 2 * Math.PI;
/** The rows a `Map axis` other than the step magnitude maps (SPEC §12 JSON names, their units). */
export const MAP_AXES = {
  step: { label: 'm', unit: 'rad' },
  controlRate: { label: 'control rate', unit: 'Hz', values: [50, 100, 200, 500, 1000, 2000] },
  encoder: { label: 'encoder', unit: 'counts/rev', values: [64, 256, 1024, 4096, 16384, 65536] },
  torqueLimit: { label: 'torque limit', unit: 'N·m', values: [2, 5, 10, 20, 50, 100] },
};
/** The step directions `Map direction` offers besides the form's ('form'). */
export const MAP_DIRECTIONS = ['1,1', '1,-1', '-1,1', '-1,-1', '1,0', '0,1'];
export const MAP_SCALES = ['shared', 'per'];
/** The map's controls as the page starts: Resolution, Largest step (rad) and the three choices. */
export const MAP_DEFAULTS = { resolution: 64, stepsMax: 2, mapScale: 'shared', mapDirection: 'form', mapAxis: 'step' };
/** The real-time fields of SPEC §12 a sweep spec passes to every cell (null: off). */
const REALTIME = ['torqueLimit', 'controlRate', 'delay', 'encoder', 'velocityFilterHz'];
/** The control rate of an encoder axis when the view has none (Hz). */
const ENCODER_RATE = 1000;
/** A cap of the core: controlRate·tEnd ≤ this many control instants a run. */
const INSTANTS_MAX = 1e5;

/** The line-up of a view state: state.contenders, else the line-up of its `Controller` preset. */
function lineupOf(state) {
  if (Array.isArray(state.contenders) && state.contenders.length) return state.contenders;
  return { npd: [{ law: 'npd' }], pd: [{ law: 'pd' }] }[state.controller] ?? [{ law: 'npd' }, { law: 'pd' }];
}

/** The step direction of a map: `choice` ('form' or one of MAP_DIRECTIONS) for a view state. */
export function mapDirectionOf(state, choice) {
  return choice === 'form' ? state.direction : choice.split(',').map(Number);
}

/** The rows of `Map axis` for a view state: the values the core accepts with the view's fields. */
function axisValues(axis, state) {
  const tEnd = Math.min(state.tend, 100);
  let values = MAP_AXES[axis].values;
  if (axis === 'controlRate') {
    values = values.filter((r) => r * tEnd <= INSTANTS_MAX);
    // A velocity filter needs a rate above twice its corner (Nyquist).
    if (state.velocityFilterHz != null) values = values.filter((r) => state.velocityFilterHz < r / 2);
  }
  return values;
}

/**
 * The sweep spec of a view state's mode, gains, line-up and real-time fields: `n` × `n` cells
 * (d0 over [−π, π], step magnitudes up to `top` rad) or `n` columns by the rows of `axis`, in
 * step `direction`; or a message when `axis` has no row the view's fields allow.
 */
export function sweepSpec(state, { n, top, axis, direction }) {
  const spec = {
    mode: state.mode, contenders: lineupOf(state),
    kp: state.kp, kv: state.kv, lambda: state.lambda, k: state.k, direction,
    d0: { min: -Math.PI, max: Math.PI, count: n },
    tEnd: Math.min(state.tend, 100),
  };
  // The view's real-time conditions, but the one the axis sets per row.
  for (const name of REALTIME) {
    if (state[name] != null && name !== axis && !(name === 'delay' && !state[name])) spec[name] = state[name];
  }
  if (axis === 'step') spec.steps = { min: top / n, max: top, count: n };
  else {
    const values = axisValues(axis, state);
    if (!values.length) return `Map axis: no ${MAP_AXES[axis].label} can be mapped with these settings (t end, velocity filter)`;
    spec.yAxis = { quantity: axis, values };
    // An encoder is read by a sampled law: a continuous one on a quantised q chatters at the
    // counts' edges (the integrator's step cap ends such a run), so without a rate: 1 kHz.
    if (axis === 'encoder' && spec.controlRate == null) spec.controlRate = ENCODER_RATE;
  }
  return spec;
}
