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
// Its URL parameters (`robot.inertia=1.7,1.6&robot.link=1.2`, `robot.masses=2,1`,
// `gravityCompensation=false`, the arm's only) are the core's permalink's (src/permalink).
import { schema } from './pkg/sepa_lite.js';
import { $, labelOf } from './dom.js';
import { parseNumber, short } from './parse.js';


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

/** The input of `mode`'s first robot field (`robot-inertia1`): where a link's other-robot field is refused. */
export function firstRobotField(mode) {
  return fieldsOf(mode)[0]?.ids[0] ?? null;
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
