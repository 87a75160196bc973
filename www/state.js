// The view state's vocabulary: the paper's gains, the limits the form checks against, the
// charts, and the view state's experiment for the core. The view state itself is a plain,
// serialisable object ({ mode, contenders, kp, kv, lambda, k, direction, q0, steps, tend, the
// real-time controller of SPEC §12 and the inputs of SPEC §11 by their JSON names, the robot's
// own parameters of SPEC §17 (`robot`, `gravityCompensation`; robot-fields.js), embed, view,
// mapScale, mapDirection, mapAxis}: src/permalink's ViewState, its defaults there); app.js
// keeps the one on screen in a store (store.js) that the modules are handed. `contenders` is
// the line-up (1 to 6 in the core's Contender JSON, contenders.js).
import { lawLabel } from './laws.js';

export const PAPER = { kp: [9, 9], kv: [4.5, 4.5], lambda: [2, 2], k: [2, 2] };
export const MAX_STEPS = 20;
export const ANGLE_MAX = 100; // rad: the core's bound on every angle, a step's target included
// Long enough for MAX_STEPS values in full (a shortest round-trip double has ≤ 25 characters:
// "-0.0000012345678901234567") with ", " between them, as the form writes them; longer text is
// refused unread.
export const MAX_PARAM_LENGTH = MAX_STEPS * 27;
export const CHARTS = ['response', 'torque', 'phase', 'omega', 'lyapunov'];
/** The motors of each mode, in the core's order (SPEC §1, §17): the keys of a result's `motors`. */
export const MOTORS = { parallel: ['A', 'B', 'C'], redundant: ['A', 'B', 'C'], serial: ['A', 'B', 'C'], arm: ['shoulder', 'elbow'] };
export const PAIRS = ['kp', 'kv', 'lambda', 'k', 'direction', 'q0'];


/**
 * The names the page gives the contenders (table, Focus, legend, file names): the label, else
 * the law's name (the schema's label, laws.js); a name that repeats gets its place ("PD (contender 3)").
 */
export function contenderNames(contenders) {
  const names = contenders.map((c) => c.label || lawLabel(c.law) || c.law);
  return names.map((n, i) => (names.indexOf(n) !== names.lastIndexOf(n) ? `${n} (contender ${i + 1})` : n));
}

/**
 * The line-up as the core gets it: a contender whose name repeats (two unlabelled PDs) is sent
 * with the page's name for it ("PD (contender 2)"), so the charts' legends and the CSV tell
 * them apart as the table does; the view state keeps it unlabelled.
 */
function named(contenders) {
  const names = contenderNames(contenders);
  return contenders.map((c, i) => (!c.label && names[i] !== lawLabel(c.law) ? { ...c, label: names[i] } : c));
}

/** The core's experiment (SPEC §5) for a view state. */
export function spec(state) {
  return {
    mode: state.mode,
    contenders: named(state.contenders),
    kp: state.kp, kv: state.kv, lambda: state.lambda, k: state.k,
    q0: state.q0, direction: state.direction, steps: state.steps, tEnd: state.tend,
    ...conditions(state),
  };
}

/**
 * The real-time controller (SPEC §12) and the inputs (SPEC §11) of a view state as the core's
 * JSON: only what is set.
 */
export function conditions(state) {
  const out = {};
  for (const name of ['torqueLimit', 'controlRate', 'encoder', 'velocityFilterHz']) {
    if (state[name] != null) out[name] = state[name];
  }
  if (state.delay) out.delay = state.delay;
  if (state.reference && state.reference.kind !== 'step') out.reference = state.reference;
  if (state.load && state.load.some((v) => v !== 0)) out.load = state.load;
  if (state.disturbances?.length) out.disturbances = state.disturbances;
  return Object.assign(out, robotConditions(state));
}

/**
 * The robot of a view state as the core's JSON (SPEC §17): `robot` when a parameter is given,
 * `gravityCompensation: false` when the arm's is off (robot-fields.js reads and writes them).
 */
export function robotConditions(state) {
  const out = {};
  if (state.robot && Object.keys(state.robot).length) out.robot = state.robot;
  if (state.mode === 'arm' && state.gravityCompensation === false) out.gravityCompensation = false;
  return out;
}
