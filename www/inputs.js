// The "Reference, load and disturbance" fieldset (SPEC §11): the reference (a step, or the double
// pulse under which the paper reports the nonlinear servomechanism unstable), a constant load per
// joint, and one disturbance pulse, each off by default. Reads and writes its fields; the view
// state holds them by their JSON names (src/permalink's ViewState, which also writes and reads
// them in a link): `reference` ({kind: 'step'} or {kind: 'doublePulse', width, gap}), `load`
// ([u1, u2] N·m) and `disturbances` ([] or one {t, duration, torque: [u1, u2]}).
import { $, labelOf } from './dom.js';
import { parseNumber } from './parse.js';

const PULSE = ['pulse-width', 'pulse-gap'];
const DISTURBANCE = ['disturbance-t', 'disturbance-duration', 'disturbance-torque1', 'disturbance-torque2'];
/** What the fields hold when a state without them is written. */
const PLACEHOLDERS = { 'pulse-width': 0.5, 'pulse-gap': 0.5, 'disturbance-t': 5, 'disturbance-duration': 0.2, 'disturbance-torque1': 5, 'disturbance-torque2': 0 };

/** Enables the double pulse's fields with its reference, the pulse's with its checkbox. */
function syncInputs() {
  const pulse = $('reference').value === 'doublePulse';
  for (const id of PULSE) $(id).disabled = !pulse;
  for (const id of DISTURBANCE) $(id).disabled = !$('disturbance').checked;
}

/** Puts the inputs of `state` in the controls (a state without them: a step, no load or pulse). */
export function writeInputs(state) {
  const reference = state.reference ?? { kind: 'step' };
  const pulse = state.disturbances?.[0];
  const values = {
    'pulse-width': reference.width, 'pulse-gap': reference.gap,
    'disturbance-t': pulse?.t, 'disturbance-duration': pulse?.duration,
    'disturbance-torque1': pulse?.torque[0], 'disturbance-torque2': pulse?.torque[1],
  };
  $('reference').value = reference.kind;
  for (const [id, v] of Object.entries(values)) {
    if (v !== undefined) $(id).value = String(v);
    else if ($(id).value === '') $(id).value = String(PLACEHOLDERS[id]);
  }
  $('disturbance').checked = pulse !== undefined;
  const load = state.load ?? [0, 0];
  $('load1').value = String(load[0]);
  $('load2').value = String(load[1]);
  syncInputs();
}

/** Reads the inputs' fields; messages go into `errors` by input id. */
export function readInputs(errors) {
  syncInputs();
  const number = (id) => {
    const v = parseNumber($(id).value);
    if (Number.isNaN(v)) errors[id] = `${labelOf(id)}: enter a number`;
    return v;
  };
  const reference = $('reference').value === 'doublePulse'
    ? { kind: 'doublePulse', width: number('pulse-width'), gap: number('pulse-gap') }
    : { kind: 'step' };
  const load = [number('load1'), number('load2')];
  const disturbances = $('disturbance').checked
    ? [{ t: number('disturbance-t'), duration: number('disturbance-duration'), torque: [number('disturbance-torque1'), number('disturbance-torque2')] }]
    : [];
  return { reference, load, disturbances };
}

/** The state field of an input's id (`load2` → `load`), or null. */
export function inputsKey(id) {
  if (PULSE.includes(id) || id === 'reference') return 'reference';
  if (id === 'load1' || id === 'load2') return 'load';
  if (DISTURBANCE.includes(id) || id === 'disturbance') return 'disturbances';
  return null;
}
