// The gain design panel's form (SPEC §13–§14): the table of free parameters of the law to
// design (Free, Min, Max, Per joint, each range with its message), the spec of one design read
// from the panel and the view state (the law, its free parameters and their ranges, the bounds,
// the grid, the budget and the seed from the panel; the mode, the gains that are not free, t end,
// the direction and the real-time conditions from the view state), and the messages beside the
// panel's fields, a core message placed by the field it names.
import { $ } from './dom.js';
import { lawNames, lawParams, parameter } from './laws.js';
import { parseNumber } from './parse.js';
import { robotConditions } from './state.js';

/** A parameter's name in the panel: the schema's label (Kp, λ, ΔKp …). */
export const nameOf = (name) => parameter(name)?.label ?? name;
/** A parameter's default search range: the schema's design bounds (the core checks every value again). */
const boundsOf = (name) => parameter(name).bounds;
/** The real-time conditions of the view state (SPEC §12 names) a design runs under. */
const CONDITIONS = ['torqueLimit', 'controlRate', 'delay', 'encoder', 'velocityFilterHz'];
/** The panel's own fields and the spec field each one's messages are about. */
const FIELDS = { overshootPct: 'design-overshoot', peakTorque: 'design-peak', d0: 'design-d0', steps: 'design-steps', budget: 'design-budget', seed: 'design-seed' };

/** The laws the panel designs, in the order "Design every law" runs them: the schema's. */
export const designLaws = () => lawNames();

/** The line-up's first law. */
export function firstLaw(state) {
  const law = state?.contenders?.[0]?.law ?? 'npd';
  return lawParams(law) ? law : 'npd';
}

/** One row per parameter of `law`: Free, Min, Max, Per joint, each range with its message. */
export function buildFreeTable(law) {
  const body = $('design-free').tBodies[0];
  body.replaceChildren();
  for (const name of lawParams(law)) {
    const [lo, hi] = boundsOf(name);
    const row = body.insertRow();
    const head = document.createElement('th');
    head.scope = 'row';
    head.textContent = nameOf(name);
    row.append(head);
    const cell = (input, errorId) => {
      const td = row.insertCell();
      td.append(input);
      if (errorId) {
        const alert = document.createElement('span');
        alert.className = 'design-error';
        alert.setAttribute('role', 'alert');
        alert.id = errorId;
        input.setAttribute('aria-describedby', errorId);
        td.append(alert);
      }
    };
    const box = (id, label, checked) => {
      const input = Object.assign(document.createElement('input'), { type: 'checkbox', id, checked });
      input.setAttribute('aria-label', label);
      return input;
    };
    const number = (id, label, value) => {
      const input = Object.assign(document.createElement('input'), { type: 'number', id, value: String(value), step: 'any', min: '0', inputMode: 'decimal' });
      input.setAttribute('aria-label', label);
      return input;
    };
    const free = box(`design-free-${name}`, `${nameOf(name)} free`, true);
    cell(free);
    cell(number(`design-min-${name}`, `${nameOf(name)} min`, lo), `design-min-${name}-error`);
    cell(number(`design-max-${name}`, `${nameOf(name)} max`, hi), `design-max-${name}-error`);
    cell(box(`design-joint-${name}`, `${nameOf(name)} per joint`, false));
    // A parameter that is not free takes the view's value: its range does not apply.
    free.addEventListener('change', () => {
      for (const id of [`design-min-${name}`, `design-max-${name}`, `design-joint-${name}`]) $(id).disabled = !free.checked;
    });
  }
}

export function clearMessages() {
  for (const el of document.querySelectorAll('#design .design-error')) el.textContent = '';
  for (const el of document.querySelectorAll('#design [aria-invalid]')) el.removeAttribute('aria-invalid');
}

export function showMessage(id, message) {
  const alert = $(`${id}-error`) ?? $('design-general-error');
  alert.textContent = message;
  $(id)?.setAttribute('aria-invalid', 'true');
}

/** The panel field a core message is about ("free.kp.max must be …" → design-max-kp), or null. */
export function designFieldOf(message) {
  const m = /^([A-Za-z0-9]+)(?:\.([A-Za-z0-9]+))?(?:\.(min|max))?/.exec(message);
  if (!m) return null;
  const [, head, name, end] = m;
  if (head === 'free' && name && end && $(`design-${end}-${name}`)) return `design-${end}-${name}`;
  return FIELDS[head] ?? null;
}

/** "free.kp.max must be ≥ min (5), got 2" → "Kp max must be ≥ min (5), got 2". */
export function humanise(message, id) {
  const label = document.querySelector(`label[for="${id}"]`)?.textContent ?? $(id)?.getAttribute('aria-label');
  return label ? message.replace(/^[\w.[\]]+/, label) : message;
}

/**
 * The spec of one design of `law` from the panel and the view state `state`, or { errors } by
 * field id; `defaults` (Design every law): every parameter free and tied, at its default range.
 */
export function designSpec(state, law, { defaults = false } = {}) {
  const errors = {};
  const read = (id, label, { optional = false } = {}) => {
    const text = $(id).value;
    if (optional && text.trim() === '') return undefined;
    const v = parseNumber(text);
    if (Number.isNaN(v)) errors[id] = `${label}: enter a number`;
    return v;
  };
  const overshootPct = read('design-overshoot', 'Overshoot bound');
  const peakTorque = read('design-peak', 'Peak torque bound', { optional: true });
  const d0 = read('design-d0', 'd0 points');
  const steps = read('design-steps', 'Step points');
  const budget = read('design-budget', 'Budget');
  const seed = read('design-seed', 'Seed');
  const free = {};
  for (const name of lawParams(law)) {
    if (defaults) {
      free[name] = { min: boundsOf(name)[0], max: boundsOf(name)[1], tied: true };
    } else if ($(`design-free-${name}`).checked) {
      free[name] = {
        min: read(`design-min-${name}`, `${nameOf(name)} min`),
        max: read(`design-max-${name}`, `${nameOf(name)} max`),
        tied: !$(`design-joint-${name}`).checked,
      };
    }
  }
  if (!defaults && Object.keys(free).length === 0) errors['design-general'] = 'Free parameters: tick at least one';
  if (Object.keys(errors).length) return { errors };
  // The gains that are not free: the shared ones, then the first contender's own if it is this law.
  const conditions = { kp: state.kp, kv: state.kv, lambda: state.lambda, k: state.k, tEnd: state.tend };
  const first = state.contenders?.[0];
  if (first?.law === law) for (const name of lawParams(law)) if (first[name] != null) conditions[name] = first[name];
  // The real-time conditions that are set (delay 0 is the default: not sent, as spec(state) does).
  for (const key of CONDITIONS) if (state[key] != null && !(key === 'delay' && state[key] === 0)) conditions[key] = state[key];
  Object.assign(conditions, robotConditions(state));
  const spec = {
    mode: state.mode, law, free, direction: state.direction,
    d0: { min: -Math.PI, max: Math.PI, count: d0 }, steps: { min: 0.1, max: 2, count: steps },
    overshootPct, conditions, budget, seed,
  };
  if (peakTorque !== undefined) spec.peakTorque = peakTorque;
  return { spec };
}
