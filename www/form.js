// The form: the view state into the controls and back, and the messages beside the fields (the
// form's own, the URL's and the core's, each put beside the field it is about).
import { controllerOf, humaniseContender, isShared, readLineup, writeLineup } from './contenders.js';
import { parameter } from './laws.js';
import { $, labelOf } from './dom.js';
import { fieldOfPath, segments } from './fields.js';
import { parseList, parseNumber } from './parse.js';
import { readInputs, writeInputs } from './inputs.js';
import { readRealtime, writeRealtime } from './realtime.js';
import { readRobot, writeRobot } from './robot-fields.js';
import { ANGLE_MAX, PAIRS } from './state.js';

let edited = null; // the id of the control the user changed last, or null

/** Notes that the user changed control `id` (null: none, the form was written for them). */
export function markEdited(id) {
  edited = id;
}

/** Puts `state` in the controls (a link, a preset, a map cell): no field is then the user's edit. */
export function writeForm(state) {
  edited = null;
  $('mode').value = state.mode;
  for (const name of PAIRS) {
    $(`${name}1`).value = String(state[name][0]);
    $(`${name}2`).value = String(state[name][1]);
  }
  writeLineup(state.contenders); // after the shared gains: they are its placeholders
  $('controller').value = controllerOf(state.contenders);
  $('steps').value = state.steps.join(', ');
  $('tend').value = String(state.tend);
  writeRobot(state);
  writeRealtime(state);
  writeInputs(state);
}

/** Reads the controls; returns { state, errors } with errors keyed by input id. */
export function readForm() {
  const errors = {};
  const number = (id) => {
    const v = parseNumber($(id).value);
    if (Number.isNaN(v)) errors[id] = `${labelOf(id)}: enter a number`;
    return v;
  };
  const lineup = readLineup();
  Object.assign(errors, lineup.errors);
  const state = { mode: $('mode').value, contenders: lineup.contenders };
  for (const name of PAIRS) state[name] = [number(`${name}1`), number(`${name}2`)];
  state.tend = number('tend');
  const steps = parseList($('steps').value);
  if (typeof steps === 'string') errors.steps = `Steps: ${steps}`;
  state.steps = typeof steps === 'string' ? [] : steps;
  Object.assign(state, readRobot(state.mode, errors), readRealtime(state.mode, errors), readInputs(errors));
  return { state, errors };
}

// ---- messages beside the fields --------------------------------------------------------------

/**
 * Adds the general message (after the status line) and describes each field by its message, so
 * a screen reader reads the message with the field. Returns the general message's element.
 */
export function prepareMessages(status) {
  const general = document.createElement('p');
  general.id = 'general-error';
  general.className = 'error';
  general.setAttribute('role', 'alert');
  status.after(general);
  for (const alert of document.querySelectorAll('.error[id$="-error"]')) {
    const field = $(alert.id.slice(0, -'-error'.length));
    if (!field) continue;
    const described = [field.getAttribute('aria-describedby'), alert.id].filter(Boolean);
    field.setAttribute('aria-describedby', described.join(' '));
  }
  return general;
}

/** Clears the messages of the view's controls (the map's Largest step keeps its own). */
export function clearErrors() {
  for (const el of document.querySelectorAll('.error:not(#map-steps-max-error)')) el.textContent = '';
  for (const el of document.querySelectorAll('[aria-invalid]:not(#map-steps-max)')) el.removeAttribute('aria-invalid');
}

export function showError(id, message) {
  const alert = $(`${id}-error`) ?? $('general-error');
  alert.textContent = message; // text only: nothing typed or linked is ever parsed as HTML
  $(id)?.setAttribute('aria-invalid', 'true');
}

/**
 * The input a core error is about, from the field path it carries (`error.path`): `kp[1]` →
 * kp2, `steps[3]` → steps; `null` for an error that blames no field (a failed run). A
 * contender's parameter (`contenders[1].kv[0]`) is its row's field when the row has a value of
 * its own there, else the shared field it took (the core checks each contender's scenario with
 * the shared gains in it); a parameter its row does not show is the row's law.
 */
export function fieldOf(error) {
  const path = error?.path;
  if (typeof path !== 'string') return null;
  const s = segments(path);
  const own = s?.[0].name === 'contenders' && s[0].index !== undefined ? s[1] : null;
  if (own && parameter(own.name)) {
    const n = s[0].index + 1;
    const typed = [1, 2].map((k) => $(`c${n}-${own.name}${k}`)?.value.trim() ?? '');
    if (isShared(own.name) && typed.every((v) => v === '')) return `${own.name}${(own.index ?? 0) + 1}`;
    if (!$(`c${n}-${own.name}1`)) return `c${n}-law`;
  }
  return fieldOfPath(path);
}

/**
 * A step refused for its target (q0 + m·direction beyond ±ANGLE_MAX rad: the one rule the core
 * reports against `steps[i]`) right after the user changed q0 or a direction: the message goes
 * beside that field, naming the step, since the edit is what moved the target. `null` when the
 * refusal is not of that kind or the steps were the edit.
 */
export function blameEdit(error, state) {
  const lastEdited = edited;
  const refused = /^steps\[(\d+)\]$/.exec(error?.path ?? '');
  if (!refused || !/^(q0|direction)[12]$/.test(lastEdited ?? '')) return null;
  const m = state.steps[Number(refused[1])];
  return { id: lastEdited, message: `${labelOf(lastEdited)} puts the target of the ${m} rad step beyond ±${ANGLE_MAX} rad (target = q0 + m·direction)` };
}

/**
 * A core error's message with its field path (`error.path`) as the label of `id`: "kp[1] must be
 * > 0, got -3" → "Kp 2 must be > 0, got -3" (and "disturbances[0].t …").
 */
export function humanise(error, id) {
  const { message, path } = error;
  if (!id || typeof path !== 'string' || !message.startsWith(path)) return message;
  if (/^c\d+-|^lineup$/.test(id)) return humaniseContender(error, id);
  return `${labelOf(id)}${message.slice(path.length)}`;
}
