// The "Reference, load and disturbance" fieldset (SPEC §11): the reference (a step, or the double
// pulse under which the paper reports the nonlinear servomechanism unstable), a constant load per
// joint, and one disturbance pulse, each off by default. Reads and writes its fields, writes and
// reads the permalink's parameters, and names the field a core message is about. The view state
// holds them by their JSON names (state.js's INPUTS): `reference` ({kind: 'step'} or {kind:
// 'doublePulse', width, gap}), `load` ([u1, u2] N·m) and `disturbances` ([] or one
// {t, duration, torque: [u1, u2]}).
//
// URL parameters (only what differs from the default): `reference=doublePulse&width=0.5&gap=0.5`
// (s), `load=1,-0.5` (N·m per joint), `disturbances=5,0.2,3,0` (one pulse: start t s, duration s,
// torque 1 and torque 2 N·m).
import { $, labelOf } from './dom.js';
import { clip, parseList, parseNumber } from './parse.js';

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

/** The permalink's parameters of the inputs that differ from the default. */
export function inputsQuery(state) {
  const parts = [];
  if (state.reference?.kind === 'doublePulse') {
    parts.push('reference=doublePulse', `width=${state.reference.width}`, `gap=${state.reference.gap}`);
  }
  if (state.load?.some((v) => v !== 0)) parts.push(`load=${state.load.map(String).join(',')}`);
  const pulse = state.disturbances?.[0];
  if (pulse) parts.push(`disturbances=${[pulse.t, pulse.duration, ...pulse.torque].map(String).join(',')}`);
  return parts;
}

/** Reads the inputs of `params` into `state`; a broken one keeps its default with a message. */
export function inputsFromQuery(params, state, errors) {
  const refuse = (id, key, why) => {
    errors[id] = `${labelOf(id)}: the link's ${key}=“${clip(params.get(key))}” ${why}; using the default`;
  };
  if (params.has('reference')) {
    const kind = params.get('reference');
    if (kind === 'step') state.reference = { kind };
    else if (kind !== 'doublePulse') refuse('reference', 'reference', 'is not step or doublePulse');
    else {
      const width = parseNumber(params.get('width') ?? '');
      const gap = parseNumber(params.get('gap') ?? '');
      if (Number.isNaN(width)) refuse('pulse-width', 'width', 'is not a number');
      else if (Number.isNaN(gap)) refuse('pulse-gap', 'gap', 'is not a number');
      else state.reference = { kind, width, gap };
    }
  }
  if (params.has('load')) {
    const v = parseList(params.get('load'), { count: 2 });
    if (typeof v === 'string') refuse('load1', 'load', `is not two numbers (${v})`);
    else state.load = v;
  }
  if (params.has('disturbances')) {
    const v = parseList(params.get('disturbances'), { count: 4 });
    if (typeof v === 'string') refuse('disturbance-t', 'disturbances', `is not four numbers: t, duration, torque 1, torque 2 (${v})`);
    else state.disturbances = [{ t: v[0], duration: v[1], torque: [v[2], v[3]] }];
  }
}

/**
 * The input a core message is about ("reference.width must be …" → `pulse-width`, "load[1] …" →
 * `load2`, "disturbances[0].torque[1] …" → `disturbance-torque2`), or null.
 */
export function inputsField(message) {
  const m = /^(?:reference\.(width|gap)|load\[(\d)\]|disturbances\[\d+\]\.(t|duration|torque\[(\d)\]))(?= |$)/.exec(message);
  if (!m) return null;
  if (m[1]) return `pulse-${m[1]}`;
  if (m[2]) return `load${Number(m[2]) + 1}`;
  if (m[4]) return `disturbance-torque${Number(m[4]) + 1}`;
  return `disturbance-${m[3]}`;
}

/** The state field of an input's id (`load2` → `load`), or null. */
export function inputsKey(id) {
  if (PULSE.includes(id) || id === 'reference') return 'reference';
  if (id === 'load1' || id === 'load2') return 'load';
  if (DISTURBANCE.includes(id) || id === 'disturbance') return 'disturbances';
  return null;
}
