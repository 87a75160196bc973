// The line-up (SPEC §10, §14): up to the core's contendersMax contenders, each a row with a
// `Law to compare` select (the schema's laws, in its order: laws.js), an optional label, the law's own parameters (empty = the shared value of "Gains per
// joint", shown as the placeholder, or the schema's default for a law's own parameter) and a
// Remove button. The rows are the form's part for `state.contenders` (the core's Contender JSON:
// {law, label?, kp?, kv?, …}); the `Controller` select (npd / pd / both) is the quick preset of
// the first line-ups and reads `line-up` for any other. Other modules change the line-up only
// through the page events `sepa:add-contender` (detail: one contender; a cancelable one is
// cancelled once the contender is added and the view recomputed) and `sepa:set-contenders`
// (detail: the new line-up), which this module listens to.
import { $ } from './dom.js';
import { lawLabel, lawNames, lawParams, limits, parameter, parameterNames } from './laws.js';
import { parseNumber } from './parse.js';
import { contenderNames, PAIRS } from './state.js';

// The page's names for contenders live in state.js (spec() needs them); re-exported.
export { contenderNames };

/** The core's most contenders in a line-up (every law once). */
export const contendersMax = () => limits().contendersMax;
/** The core's longest label, in characters. */
const labelMax = () => limits().labelMax;

/**
 * Whether a law's parameter `name` has a shared field in "Gains per joint" (kp1, kp2 …): the view
 * state's pairs that are law parameters (Kp, Kv, λ, k). A contender's empty field shows that
 * value; any other parameter's shows the core's default (the schema's).
 */
export function isShared(name) {
  return PAIRS.includes(name) && parameter(name) !== undefined;
}

/** The line-ups the `Controller` select stands for (SPEC §8). */
export const CONTROLLER_LINEUPS = { npd: [{ law: 'npd' }], pd: [{ law: 'pd' }], both: [{ law: 'npd' }, { law: 'pd' }] };

/** The `Controller` value of a line-up: npd, pd or both when it is one of those, else `lineup`. */
export function controllerOf(contenders) {
  const plain = (c) => Object.keys(c).length === 1;
  const key = contenders.every(plain) ? contenders.map((c) => c.law).join(',') : null;
  return { npd: 'npd', pd: 'pd', 'npd,pd': 'both' }[key] ?? 'lineup';
}

// ---- the rows --------------------------------------------------------------------------------

const list = () => $('lineup');
const rows = () => [...list().querySelectorAll('.contender')];

function element(tag, props = {}, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(props)) {
    if (k === 'attrs') for (const [a, value] of Object.entries(v)) el.setAttribute(a, value);
    else el[k] = v;
  }
  el.append(...children);
  return el;
}

/** The shared value (placeholder) of parameter `name` at joint j (0 or 1). */
function sharedValue(name, j) {
  if (isShared(name)) return $(`${name}${j + 1}`)?.value ?? '';
  return String(parameter(name).default[j]);
}

/** The parameter fields of row `n` (1-based) for `contender`'s law, with its own values. */
function paramFields(n, contender) {
  const grid = element('div', { className: 'contender-params' });
  for (const name of lawParams(contender.law) ?? []) {
    const p = parameter(name);
    const head = element('span', { className: 'param-name', id: `c${n}-${name}-name` }, p.label);
    if (p.unit) head.title = p.unit;
    grid.append(head);
    for (const j of [0, 1]) {
      const id = `c${n}-${name}${j + 1}`;
      // The accessible name says the joint and the contender ("Kp joint 1, contender 2"), not
      // "Kp 1", so that the shared "Kp 1" field keeps a name of its own.
      const input = element('input', {
        id, type: 'number', inputMode: 'decimal', placeholder: sharedValue(name, j),
        value: contender[name] === undefined ? '' : String(contender[name][j]),
        attrs: { 'aria-label': `${p.label} joint ${j + 1}, contender ${n}`, 'aria-describedby': `${id}-error`, step: 'any', 'data-param': name, 'data-joint': String(j) },
      });
      grid.append(element('span', { className: 'param-field' }, input, element('span', { className: 'error', id: `${id}-error`, attrs: { role: 'alert' } })));
    }
  }
  return grid;
}

/** A contender's row (`n` 1-based), filled with its law, label and own parameters. */
function makeRow(n, contender) {
  const title = element('h3', { id: `c${n}-title`, className: 'contender-title' }, `Contender ${n}`);
  const remove = element('button', { type: 'button', className: 'remove-contender', attrs: { 'aria-label': `Remove contender ${n}` } }, 'Remove');
  const select = element('select', { id: `c${n}-law`, attrs: { 'aria-describedby': `c${n}-title c${n}-law-error` } },
    ...lawNames().map((law) => new Option(law, law)));
  select.value = lawNames().includes(contender.law) ? contender.law : lawNames()[0];
  const label = element('input', {
    id: `c${n}-label`, type: 'text', maxLength: labelMax(), spellcheck: false,
    placeholder: lawLabel(select.value), value: contender.label ?? '',
    attrs: { 'aria-describedby': `c${n}-title c${n}-label-error` },
  });
  const row = element('div', { className: 'contender', attrs: { role: 'group', 'aria-labelledby': `c${n}-title` } },
    element('div', { className: 'contender-head' }, title, remove),
    element('div', { className: 'field' }, element('label', { htmlFor: `c${n}-law` }, 'Law to compare'), select,
      element('span', { className: 'error', id: `c${n}-law-error`, attrs: { role: 'alert' } })),
    element('div', { className: 'field' }, element('label', { htmlFor: `c${n}-label` }, 'Label'), label,
      element('span', { className: 'error', id: `c${n}-label-error`, attrs: { role: 'alert' } })),
    paramFields(n, { ...contender, law: select.value }));
  select.addEventListener('change', () => {
    // The new law's fields: the values of parameters both laws use are kept.
    const own = readRow(row).contender;
    row.querySelector('.contender-params').replaceWith(paramFields(n, { ...own, law: select.value }));
    label.placeholder = lawLabel(select.value);
  });
  remove.addEventListener('click', () => {
    const next = readLineup().contenders.filter((_, i) => i !== n - 1);
    writeLineup(next);
    changed();
  });
  return row;
}

/** Puts `contenders` (1 to contendersMax()) in the rows and the `Controller` select. */
export function writeLineup(contenders) {
  list().replaceChildren(...contenders.map((c, i) => makeRow(i + 1, c)));
  syncButtons();
}

function syncButtons() {
  const n = rows().length;
  $('add-contender').disabled = n >= contendersMax();
  for (const b of list().querySelectorAll('.remove-contender')) b.disabled = n <= 1;
  $('controller').value = controllerOf(readLineup().contenders);
}

/** One row's contender and the errors of its fields (keyed by input id). */
function readRow(row) {
  const select = row.querySelector('select');
  const n = Number(select.id.slice(1, -'-law'.length));
  const contender = { law: select.value };
  const label = row.querySelector(`#c${n}-label`).value.trim();
  if (label) contender.label = label;
  const errors = {};
  for (const name of lawParams(contender.law) ?? []) {
    const inputs = [0, 1].map((j) => row.querySelector(`#c${n}-${name}${j + 1}`));
    if (inputs.some((i) => !i) || inputs.every((i) => i.value.trim() === '')) continue;
    // One joint typed: the other keeps the shared value (its placeholder).
    const values = inputs.map((input) => parseNumber(input.value.trim() === '' ? input.placeholder : input.value));
    values.forEach((v, j) => {
      if (Number.isNaN(v)) errors[inputs[j].id] = `${inputs[j].getAttribute('aria-label')}: enter a number`;
    });
    contender[name] = values;
  }
  return { contender, errors };
}

/** Reads the rows: { contenders, errors } with errors keyed by input id. */
export function readLineup() {
  const contenders = [];
  const errors = {};
  for (const row of rows()) {
    const r = readRow(row);
    contenders.push(r.contender);
    Object.assign(errors, r.errors);
  }
  return { contenders, errors };
}

// ---- core messages, links ----------------------------------------------------------------------

const CONTENDER_PATH = /^contenders\[(\d+)\](?:\.(\w+)(?:\[(\d+)\])?)?/;

/**
 * A core error about a contender with its field path (`error.path`) as the input's name:
 * "contenders[1].kv[0] must be ≥ 0, got -1" → "Kv joint 1, contender 2 must be ≥ 0, got -1".
 */
export function humaniseContender({ message, path }, id) {
  const input = $(id);
  const name = input?.getAttribute('aria-label') ?? (id.endsWith('-label') ? `Label of contender ${id.slice(1, -6)}` : null);
  return name && CONTENDER_PATH.test(path) && message.startsWith(path) ? `${name}${message.slice(path.length)}` : message;
}

/**
 * A linked contender field the core refused, dropped from `state.contenders` (its parameter
 * then takes the shared value; a refused label goes; a refused law becomes NPD). Returns
 * whether `id` was a contender field.
 */
export function dropRefused(state, id) {
  const m = /^c(\d+)-(\w+?)(\d)?$/.exec(id ?? '');
  if (!m || !state.contenders) return false;
  const c = state.contenders[Number(m[1]) - 1];
  if (!c) return false;
  if (m[2] === 'law') state.contenders[Number(m[1]) - 1] = { law: 'npd' };
  else delete c[m[2]];
  return true;
}

// ---- the line-up's changes -------------------------------------------------------------------

let recompute = () => {};

function changed() {
  syncButtons();
  recompute();
}

/** Shows `message` under the line-up (a full line-up, a refused event); '' clears it. */
function say(message) {
  $('lineup-error').textContent = message;
}

/**
 * Appends `contender` (the core's Contender JSON) to the line-up and recomputes; refused with a
 * visible message when the line-up is full.
 */
export function addContender(contender = { law: 'pd' }) {
  const { contenders } = readLineup();
  if (contenders.length >= contendersMax()) {
    say(`The line-up is full: at most ${contendersMax()} contenders. Remove one first.`);
    return false;
  }
  writeLineup([...contenders, contender]);
  changed();
  return true;
}

/** Replaces the line-up by `contenders` (1 to contendersMax()) and recomputes. */
export function setContenders(contenders) {
  if (!Array.isArray(contenders) || contenders.length === 0) {
    say('A line-up needs at least one contender: not changed.');
    return false;
  }
  writeLineup(structuredClone(contenders.slice(0, contendersMax())));
  changed(); // clears the messages: the one below is said after
  if (contenders.length > contendersMax()) say(`Only the first ${contendersMax()} contenders were kept (at most ${contendersMax()}).`);
  return true;
}

/**
 * Wires the line-up: Add contender, the `Controller` preset, the shared gains' placeholders and
 * the page events. `update` recomputes the view.
 */
export function wireContenders(update) {
  recompute = update;
  $('add-contender').addEventListener('click', () => {
    // The next law not yet in the line-up, so that a click adds a new rival.
    const { contenders } = readLineup();
    const law = lawNames().find((l) => !contenders.some((c) => c.law === l)) ?? 'pd';
    if (addContender({ law })) $(`c${contenders.length + 1}-law`)?.focus();
  });
  $('controller').addEventListener('change', () => {
    const preset = CONTROLLER_LINEUPS[$('controller').value];
    if (preset) writeLineup(structuredClone(preset));
    else syncButtons();
  });
  list().addEventListener('change', (e) => {
    if (e.target.matches('select')) syncButtons();
  });
  list().addEventListener('input', () => { $('controller').value = controllerOf(readLineup().contenders); });
  // The shared gains are the rows' placeholders: they follow every edit of "Gains per joint".
  for (const name of parameterNames().filter(isShared)) {
    for (const j of [1, 2]) {
      $(`${name}${j}`).addEventListener('input', (e) => {
        for (const input of list().querySelectorAll(`input[data-param="${name}"][data-joint="${j - 1}"]`)) input.placeholder = e.target.value;
      });
    }
  }
  // Cancelled once added (and recomputed): the sender then need not recompute again.
  document.addEventListener('sepa:add-contender', (e) => { if (addContender(e.detail)) e.preventDefault(); });
  document.addEventListener('sepa:set-contenders', (e) => setContenders(e.detail));
}

/** Refreshes the placeholders from the shared fields (after writeForm). */
export function refreshPlaceholders() {
  for (const input of list().querySelectorAll('input[data-param]')) {
    input.placeholder = sharedValue(input.dataset.param, Number(input.dataset.joint));
  }
}
