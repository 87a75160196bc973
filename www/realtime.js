// The "Real-time controller" fieldset (SPEC §12): torque limits per motor, a control rate with a
// delay, an encoder and a velocity filter, each off by default. Reads and writes its fields, checks
// the combinations the core would accept but that mean nothing (a delay without a rate), and
// names the field a core error's path is about. The view state holds them by their JSON names
// (src/permalink's ViewState, which also writes and reads them in a link: `torqueLimit=20,20,20`,
// `controlRate=500`, `delay=1`, `encoder=4096`, `velocityFilterHz=50`).
//
// The limits go together (SPEC: one per motor of the mode, or null): one checkbox, "Limit motor
// torques", enables their fields, so a half-filled set cannot be sent; unchecked, the fields keep
// their values for the next time. The SEPA's three are A, B and C; the arm's two (SPEC §17) use
// the first two fields, labelled shoulder and elbow. An empty rate, encoder or filter field is off.
import { $, labelOf } from './dom.js';
import { parseNumber } from './parse.js';
import { MOTORS } from './state.js';

/** The input of each state field (a torque limit's three inputs are `torque-limit-a/b/c`). */
export const REALTIME_FIELDS = {
  torqueLimit: 'limit-torques', controlRate: 'control-rate', delay: 'delay', encoder: 'encoder',
  velocityFilterHz: 'velocity-filter',
};
const LIMIT_IDS = ['torque-limit-a', 'torque-limit-b', 'torque-limit-c'];
/** What the limit fields hold when a state without limits is written (N·m). */
const LIMIT_PLACEHOLDER = 20;

/**
 * Combinations that are refused (the core would ignore the value): per state field, the
 * message. A delay counts control periods; the filter smooths the encoder's velocity estimate,
 * which only a sampled law makes.
 */
export function realtimeConflicts(rt) {
  const problems = {};
  if (rt.delay && rt.controlRate == null) problems.delay = 'Delay needs a Control rate (it counts control periods)';
  if (rt.velocityFilterHz != null && (rt.encoder == null || rt.controlRate == null)) {
    problems.velocityFilterHz = 'Velocity filter needs an Encoder and a Control rate (it filters the velocity estimated from the encoder at each control instant)';
  }
  return problems;
}

/** The mode's motor names and the number of them in words (`three`, `both`). */
const motorsOf = (mode) => MOTORS[mode] ?? MOTORS.parallel;
const together = (mode) => (motorsOf(mode).length === 2 ? 'both motors are' : 'all three motors are');

/** Enables the limit fields with their checkbox; one field per motor of `mode`, named by it. */
function syncLimits(mode) {
  const on = $('limit-torques').checked;
  const motors = motorsOf(mode);
  LIMIT_IDS.forEach((id, m) => {
    $(id).disabled = !on;
    $(id).closest('.field').hidden = m >= motors.length;
    if (m < motors.length) document.querySelector(`label[for="${id}"]`).textContent = `Torque limit ${motors[m]}`;
  });
}

/** Puts the real-time fields of `state` in the controls (a state without them: all off). */
export function writeRealtime(state) {
  const limit = state.torqueLimit ?? null;
  $('limit-torques').checked = limit !== null;
  LIMIT_IDS.forEach((id, m) => {
    if (limit !== null && m < limit.length) $(id).value = String(limit[m]);
    else if ($(id).value === '') $(id).value = String(LIMIT_PLACEHOLDER);
  });
  syncLimits(state.mode);
  const text = (v) => (v == null ? '' : String(v));
  $('control-rate').value = text(state.controlRate);
  $('delay').value = String(state.delay ?? 0);
  $('encoder').value = text(state.encoder);
  $('velocity-filter').value = text(state.velocityFilterHz);
}

/** Reads the real-time fields of `mode`; messages go into `errors` by input id. */
export function readRealtime(mode, errors) {
  syncLimits(mode);
  const optional = (id, off) => {
    const text = $(id).value.trim();
    if (text === '') return null;
    const v = parseNumber(text);
    if (Number.isNaN(v)) errors[id] = `${labelOf(id)}: enter a number, or leave it empty for ${off}`;
    return v;
  };
  const whole = (v, id, what) => {
    if (v !== null && !Number.isNaN(v) && !(Number.isInteger(v) && v >= 0)) errors[id] = `${labelOf(id)}: enter a whole number of ${what}, got ${v}`;
    return v;
  };
  let torqueLimit = null;
  if ($('limit-torques').checked) {
    torqueLimit = LIMIT_IDS.slice(0, motorsOf(mode).length).map((id) => {
      const v = parseNumber($(id).value);
      if (Number.isNaN(v)) errors[id] = `${labelOf(id)}: enter a number (${together(mode)} limited together)`;
      return v;
    });
  }
  const rt = {
    torqueLimit,
    controlRate: optional('control-rate', 'a continuous law'),
    delay: whole($('delay').value.trim() === '' ? 0 : parseNumber($('delay').value), 'delay', 'control periods'),
    encoder: whole(optional('encoder', 'an exact measurement'), 'encoder', 'counts per revolution'),
    velocityFilterHz: optional('velocity-filter', 'no filter'),
  };
  if (Number.isNaN(rt.delay)) errors.delay = 'Delay: enter a whole number of control periods';
  for (const [name, message] of Object.entries(realtimeConflicts(rt))) {
    errors[REALTIME_FIELDS[name]] ??= message;
  }
  return rt;
}

/** The input a core message's path is about (`torqueLimit[2]` → `torque-limit-c`), or null. */
export function realtimeField(path, index) {
  if (path === 'torqueLimit') return LIMIT_IDS[Number(index ?? 0)] ?? LIMIT_IDS[0];
  return REALTIME_FIELDS[path] ?? null;
}

/** The state field of a real-time input (`torque-limit-b` → `torqueLimit`), or null. */
export function realtimeKey(id) {
  if (LIMIT_IDS.includes(id)) return 'torqueLimit';
  return Object.keys(REALTIME_FIELDS).find((name) => REALTIME_FIELDS[name] === id) ?? null;
}
