// The URL is the whole view state, readable (?mode=serial&kp=9,9&steps=0.5,1,2): the grammar is
// the core's (src/permalink: the wasm exports toQuery and fromQuery, which `sepa figures --link`
// reads too). This module writes the address from the view state, and turns a link's refusals
// into the page's messages, each keyed by the control it is about (fields.js). The page's own
// parameters (PAGE_PARAMS: tour=, goal=, goalContender=) are not the core's view state: they are
// read here beside it, and the address keeps them after the view state's query.
import { fromQuery as readQuery, toQuery as writeQuery } from './pkg/sepa_lite.js';
import { labelOf } from './dom.js';
import { fieldOfPath } from './fields.js';
import { firstRobotField } from './robot-fields.js';

/** The parameters the page reads beside the core's view state, in the order the address writes them. */
export const PAGE_PARAMS = ['tour', 'goal', 'goalContender'];

/** The page's own parameters of the address ({ tour: 'paper' }), kept by writeAddress. */
const pageParams = {};

/** Sets (a string) or drops (null) the page's own parameter `name` and rewrites the address. */
export function setPageParam(name, value) {
  if (value == null || value === '') delete pageParams[name];
  else pageParams[name] = String(value);
  const { search } = location;
  history.replaceState(null, '', withPageParams(splitQuery(search).core));
}

/** A view state's query with the page's own parameters after it. */
function withPageParams(query) {
  const extra = PAGE_PARAMS.filter((name) => name in pageParams)
    .map((name) => `${name}=${encodeURIComponent(pageParams[name]).replace(/%2C/g, ',')}`);
  if (!extra.length) return query;
  return `${query}${query.length > 1 ? '&' : ''}${extra.join('&')}`;
}

/**
 * A query split into the core's part (its pairs as written, in order, with `?`) and the page's
 * own parameters, decoded ({ tour: 'paper' }); a parameter given twice keeps its last value.
 */
export function splitQuery(search) {
  const core = [];
  const own = {};
  for (const pair of search.replace(/^\?/, '').split('&')) {
    if (!pair) continue;
    const [key, value = ''] = pair.split(/=(.*)/s);
    const name = decode(key);
    if (PAGE_PARAMS.includes(name)) own[name] = decode(value);
    else core.push(pair);
  }
  return { core: `?${core.join('&')}`, own };
}

/** A query component decoded ('+' a space); a malformed escape is kept as written. */
function decode(text) {
  try {
    return decodeURIComponent(text.replace(/\+/g, ' '));
  } catch {
    return text;
  }
}

/** The query of a view state (with its `?`). */
export function toQuery(state) {
  return writeQuery(state);
}

/** Makes the address the view state's, the page's own parameters after it (no new history entry). */
export function writeAddress(state) {
  history.replaceState(null, '', withPageParams(toQuery(state)));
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
 * it wrote them ({ q0: '99.9,0' }), `own` the page's own parameters (PAGE_PARAMS) as written.
 */
export function fromQuery(search) {
  const { core, own } = splitQuery(search);
  const { state, refusals, given } = readQuery(core);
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
  return { state, errors, general, notes, given, own };
}

/** Keeps the page's own parameters of a link (its `own`) in the address from now on. */
export function keepPageParams(own) {
  for (const name of PAGE_PARAMS) {
    if (own[name] != null) pageParams[name] = own[name];
  }
}

/** The view state of a link without parameters: the page's defaults. */
export function defaultState() {
  return readQuery('').state;
}
