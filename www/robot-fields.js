// The "Robot" fieldset (SPEC §17): the robot's own parameters in the mode. The SEPA's three modes
// take the inertias a, b, the coupling c and the link length ℓ; the two-link arm its masses,
// lengths, centres of mass, inertias, gravity, and whether every law adds G(q) (the
// "Gravity compensation" box, on by default). Only the mode's group shows; an empty field takes
// the mode's default, written greyed as its placeholder to 4 digits (the core's `robotDefaults`),
// and of a pair given half the other half is the default.
//
// The view state holds `robot`, the given fields of the mode's robot by their JSON names
// ({coupling: 0.9}, {masses: [2, 1]}), and `gravityCompensation` (true unless switched off).
// URL parameters, only what is given: `robot.inertia=1.7,1.6&robot.link=1.2`,
// `robot.masses=2,1&robot.gravity=1.62`, `gravityCompensation=false` (the arm's only).
import { robotDefaults } from './pkg/sepa.js';
import { $, labelOf } from './dom.js';
import { clip, parseList, parseNumber, short } from './parse.js';

/** Each robot's fields: JSON name → the ids of its inputs (two for a pair). */
export const ROBOT_FIELDS = {
  sepa: {
    inertia: ['robot-inertia1', 'robot-inertia2'], coupling: ['robot-coupling'], link: ['robot-link'],
  },
  arm: {
    masses: ['robot-masses1', 'robot-masses2'], lengths: ['robot-lengths1', 'robot-lengths2'],
    com: ['robot-com1', 'robot-com2'], inertias: ['robot-inertias1', 'robot-inertias2'],
    gravity: ['robot-gravity'],
  },
};
const NAMES = { sepa: 'the SEPA', arm: 'the arm' };

/** `sepa` or `arm`: whose fields `mode` takes. */
export const robotKind = (mode) => (mode === 'arm' ? 'arm' : 'sepa');

const defaults = new Map(); // mode → robotDefaults(mode)
/** The mode's robot parameters at their defaults (JSON names). */
function defaultsOf(mode) {
  if (!defaults.has(mode)) defaults.set(mode, robotDefaults(mode));
  return defaults.get(mode);
}

/** Shows the mode's group, its defaults as the fields' placeholders. */
function syncRobot(mode) {
  const kind = robotKind(mode);
  $('robot-sepa').hidden = kind !== 'sepa';
  $('robot-arm').hidden = kind !== 'arm';
  const d = defaultsOf(mode);
  for (const [name, ids] of Object.entries(ROBOT_FIELDS[kind])) {
    ids.forEach((id, i) => { $(id).placeholder = short(ids.length > 1 ? d[name][i] : d[name]); });
  }
}

/** Puts the robot of `state` in the controls (a state without one: every field empty). */
export function writeRobot(state) {
  syncRobot(state.mode);
  const robot = state.robot ?? {};
  for (const [name, ids] of Object.entries(ROBOT_FIELDS[robotKind(state.mode)])) {
    const v = robot[name];
    ids.forEach((id, i) => { $(id).value = v === undefined ? '' : String(ids.length > 1 ? v[i] : v); });
  }
  $('gravity-compensation').checked = state.gravityCompensation !== false;
}

/** Reads the mode's robot fields; messages go into `errors` by input id. */
export function readRobot(mode, errors) {
  syncRobot(mode);
  const d = defaultsOf(mode);
  const robot = {};
  for (const [name, ids] of Object.entries(ROBOT_FIELDS[robotKind(mode)])) {
    const texts = ids.map((id) => $(id).value.trim());
    if (texts.every((t) => t === '')) continue;
    const values = ids.map((id, i) => {
      if (texts[i] === '') return ids.length > 1 ? d[name][i] : d[name];
      const v = parseNumber(texts[i]);
      if (Number.isNaN(v)) errors[id] = `${labelOf(id)}: enter a number, or leave it empty for the default`;
      return v;
    });
    robot[name] = ids.length > 1 ? values : values[0];
  }
  return { robot, gravityCompensation: $('gravity-compensation').checked };
}

/** The permalink's parameters of the robot: its given fields, and compensation when off. */
export function robotQuery(state) {
  const parts = [];
  for (const name of Object.keys(ROBOT_FIELDS[robotKind(state.mode)])) {
    const v = state.robot?.[name];
    if (v !== undefined) parts.push(`robot.${name}=${[v].flat().map(String).join(',')}`);
  }
  if (state.mode === 'arm' && state.gravityCompensation === false) parts.push('gravityCompensation=false');
  return parts;
}

/**
 * Reads the robot parameters of `params` into `state` (its mode already read); a broken one, or
 * one of the other robot, is left out with a message in `errors` by input id.
 */
export function robotFromQuery(params, state, errors) {
  const kind = robotKind(state.mode);
  const own = ROBOT_FIELDS[kind];
  const robot = {};
  for (const [key, text] of params) {
    if (!key.startsWith('robot.')) continue;
    const name = key.slice('robot.'.length);
    const ids = own[name];
    if (!ids) {
      const id = Object.values(own)[0][0];
      errors[id] ??= `Robot: the link's ${key}=“${clip(text)}” is not a parameter of ${NAMES[kind]} in mode ${state.mode} (${Object.keys(own).join(', ')}); ignored`;
      continue;
    }
    const v = ids.length > 1 ? parseList(text, { count: 2 }) : parseNumber(text);
    if (typeof v === 'string' || Number.isNaN(v)) {
      errors[ids[0]] = `${labelOf(ids[0])}: the link's ${key}=“${clip(text)}” is not ${ids.length > 1 ? 'two numbers' : 'a number'}; using the default`;
    } else robot[name] = v;
  }
  state.robot = robot;
  if (params.has('gravityCompensation')) {
    const v = params.get('gravityCompensation');
    if (v === 'true' || v === 'false') state.gravityCompensation = v === 'true';
    else errors['gravity-compensation'] = `Gravity compensation: the link's gravityCompensation=“${clip(v)}” is not true or false; using the default`;
  }
}

/** The input a core message is about ("robot.com[1] must be …" → `robot-com2`), or null. */
export function robotField(message) {
  if (/^gravityCompensation\b/.test(message)) return 'gravity-compensation';
  const m = /^robot\.(\w+)(?:\[(\d)\])?/.exec(message);
  if (!m) return null;
  const ids = ROBOT_FIELDS.sepa[m[1]] ?? ROBOT_FIELDS.arm[m[1]];
  return ids ? ids[Number(m[2] ?? 0)] ?? ids[0] : null;
}

/** The robot field of an input (`robot-masses2` → `masses`), or null. */
export function robotKey(id) {
  for (const fields of Object.values(ROBOT_FIELDS)) {
    for (const [name, ids] of Object.entries(fields)) if (ids.includes(id)) return name;
  }
  return null;
}
