// The URL is the whole view state, readable (?mode=serial&kp=9,9&steps=0.5,1,2): the grammar is
// the core's (src/permalink: the wasm exports toQuery and fromQuery, which `sepa figures --link`
// reads too). This module writes the address from the view state, and turns a link's refusals
// into the page's messages, each keyed by the control it is about (fields.js).
import { fromQuery as readQuery, toQuery as writeQuery } from './pkg/sepa.js';
import { labelOf } from './dom.js';
import { fieldOfPath } from './fields.js';
import { firstRobotField } from './robot-fields.js';

/** The query of a view state (with its `?`). */
export function toQuery(state) {
  return writeQuery(state);
}

/** Makes the address the view state's (no new history entry). */
export function writeAddress(state) {
  history.replaceState(null, '', toQuery(state));
}

/** The name a refusal's message starts with: the control's label, or the line-up's row. */
function nameOf(path, id) {
  if (/^contenders\[\d+\]\.law$/.test(path)) return 'Law to compare';
  const row = /^contenders\[(\d+)\]/.exec(path);
  if (row) return `Contender ${Number(row[1]) + 1}`;
  if (path === 'contenders') return 'Contenders';
  if (path === 'robot') return 'Robot';
  return labelOf(id);
}

/**
 * The view state a URL's query asks for, a broken parameter at its default: `{ state, errors,
 * general, notes, given }`, `errors` the messages by the id of the page's control each is about
 * ("Kp 1: the link's kp=“9,x” is not two numbers (…); using the default"), `general` those about
 * no control (a parameter the grammar does not know, view=), `notes` every message without a
 * control's name (for a chart without the form: <sepa-chart>), `given` the link's parameters as
 * it wrote them ({ q0: '99.9,0' }).
 */
export function fromQuery(search) {
  const { state, refusals, given } = readQuery(search);
  const errors = {};
  const general = [];
  const notes = [];
  for (const r of refusals) {
    const message = `${r.text}; ${r.fallback}`;
    notes.push(message);
    // A field of the other robot: beside the first of the mode's robot fields.
    const id = fieldOfPath(r.path) ?? (r.path === 'robot' ? firstRobotField(state.mode) : null);
    if (id) errors[id] = `${nameOf(r.path, id)}: ${message}`;
    else general.push(message);
  }
  return { state, errors, general, notes, given };
}

/** The view state of a link without parameters: the page's defaults. */
export function defaultState() {
  return readQuery('').state;
}
