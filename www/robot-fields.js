// The "Robot" fieldset (SPEC §17): the robot's own parameters in the mode. The SEPA's three modes
// take the inertias a, b, the coupling c and the link length ℓ; the two-link arm its masses,
// lengths, centres of mass, inertias, gravity, and whether every law adds G(q) (the
// "Gravity compensation" box, on by default). The fields, their labels, units and each mode's
// defaults are the core's (`schema()`, SPEC §20). Only the mode's group shows; an empty field
// takes the mode's default, written greyed as its placeholder to 4 digits, and of a pair given
// half the other half is the default.
//
// The view state holds `robot`, the given fields of the mode's robot by their JSON names
// ({coupling: 0.9}, {masses: [2, 1]}), and `gravityCompensation` (true unless switched off).
// URL parameters, only what is given: `robot.inertia=1.7,1.6&robot.link=1.2`,
// `robot.masses=2,1&robot.gravity=1.62`, `gravityCompensation=false` (the arm's only).
import { schema } from './pkg/sepa.js';
import { $, labelOf } from './dom.js';
import { clip, parseList, parseNumber, short } from './parse.js';

const NAMES = { sepa: 'the SEPA', arm: 'the arm' };

/** `sepa` or `arm`: whose fields `mode` takes. */
export const robotKind = (mode) => (mode === 'arm' ? 'arm' : 'sepa');

/** The input ids of a field's entries: `robot-masses1`, `robot-masses2`; `robot-coupling`. */
const idsOf = (f) => (f.labels.length > 1 ? f.labels.map((_, i) => `robot-${f.name}${i + 1}`) : [`robot-${f.name}`]);

let described = null; // mode → its robot fields from the core's schema ({name, labels, unit, default, doc, ids})
/** The robot fields of `mode` (SPEC §20's schema: each field's labels, unit and the mode's default). */
function fieldsOf(mode) {
  described ??= new Map(schema().modes.map((m) => [m.name, m.robot.map((f) => ({ ...f, ids: idsOf(f) }))]));
  return described.get(mode) ?? [];
}

/** A field's value as the view state holds it: one number, or one per joint. */
const valueOf = (f, values) => (f.labels.length > 1 ? values : values[0]);

/**
 * Builds the Robot group's inputs from the schema: the SEPA's (their defaults the parallel mode's
 * until a mode is chosen) and the arm's, each with its label, unit and message.
 */
export function buildRobotFields() {
  for (const [kind, mode] of [['sepa', 'parallel'], ['arm', 'arm']]) {
    const grid = $(`robot-${kind}-fields`);
    for (const f of fieldsOf(mode)) {
      f.ids.forEach((id, i) => {
        const field = document.createElement('div');
        field.className = 'field';
        const label = document.createElement('label');
        label.htmlFor = id;
        label.textContent = f.labels[i];
        const input = document.createElement('input');
        Object.assign(input, { id, type: 'number', step: 'any', min: '0', inputMode: 'decimal', title: f.doc });
        const unit = document.createElement('span');
        unit.className = 'unit';
        unit.textContent = f.unit;
        const error = document.createElement('span');
        Object.assign(error, { className: 'error', id: `${id}-error` });
        error.setAttribute('role', 'alert');
        input.setAttribute('aria-describedby', error.id);
        field.append(label, input, unit, error);
        grid.append(field);
      });
    }
  }
}

/** Shows the mode's group, its defaults as the fields' placeholders (to 4 digits). */
function syncRobot(mode) {
  const kind = robotKind(mode);
  $('robot-sepa').hidden = kind !== 'sepa';
  $('robot-arm').hidden = kind !== 'arm';
  for (const f of fieldsOf(mode)) f.ids.forEach((id, i) => { $(id).placeholder = short(f.default[i]); });
}

/** Puts the robot of `state` in the controls (a state without one: every field empty). */
export function writeRobot(state) {
  syncRobot(state.mode);
  const robot = state.robot ?? {};
  for (const f of fieldsOf(state.mode)) {
    const v = robot[f.name];
    f.ids.forEach((id, i) => { $(id).value = v === undefined ? '' : String([v].flat()[i]); });
  }
  $('gravity-compensation').checked = state.gravityCompensation !== false;
}

/** Reads the mode's robot fields; messages go into `errors` by input id. */
export function readRobot(mode, errors) {
  syncRobot(mode);
  const robot = {};
  for (const f of fieldsOf(mode)) {
    const texts = f.ids.map((id) => $(id).value.trim());
    if (texts.every((t) => t === '')) continue;
    const values = f.ids.map((id, i) => {
      if (texts[i] === '') return f.default[i];
      const v = parseNumber(texts[i]);
      if (Number.isNaN(v)) errors[id] = `${labelOf(id)}: enter a number, or leave it empty for the default`;
      return v;
    });
    robot[f.name] = valueOf(f, values);
  }
  return { robot, gravityCompensation: $('gravity-compensation').checked };
}

/** The permalink's parameters of the robot: its given fields, and compensation when off. */
export function robotQuery(state) {
  const parts = [];
  for (const { name } of fieldsOf(state.mode)) {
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
  const own = fieldsOf(state.mode);
  const robot = {};
  for (const [key, text] of params) {
    if (!key.startsWith('robot.')) continue;
    const f = own.find((g) => g.name === key.slice('robot.'.length));
    if (!f) {
      const id = own[0].ids[0];
      errors[id] ??= `Robot: the link's ${key}=“${clip(text)}” is not a parameter of ${NAMES[robotKind(state.mode)]} in mode ${state.mode} (${own.map((g) => g.name).join(', ')}); ignored`;
      continue;
    }
    const pair = f.labels.length > 1;
    const v = pair ? parseList(text, { count: 2 }) : parseNumber(text);
    if (typeof v === 'string' || Number.isNaN(v)) {
      errors[f.ids[0]] = `${labelOf(f.ids[0])}: the link's ${key}=“${clip(text)}” is not ${pair ? 'two numbers' : 'a number'}; using the default`;
    } else robot[f.name] = v;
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
  const f = [...fieldsOf('parallel'), ...fieldsOf('arm')].find((g) => g.name === m[1]);
  return f ? f.ids[Number(m[2] ?? 0)] ?? f.ids[0] : null;
}

/** The robot field of an input (`robot-masses2` → `masses`), or null. */
export function robotKey(id) {
  return /^robot-([a-z]+)\d?$/i.exec(id ?? '')?.[1] ?? null;
}
