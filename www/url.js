// The URL is the whole view state, readable (?mode=serial&kp=9,9&steps=0.5,1,2): toQuery writes
// it, fromQuery reads it back, so a link or a reload reproduces the view.
import { labelOf } from './dom.js';
import { VIEWS } from './embed.js';
import { clip, parseList, parseNumber } from './parse.js';
import { CONTROLLERS, DEFAULTS, MODES, PAIRS } from './state.js';

/** The query of a view state (an embedded page stays embedded, one chart stays alone). */
export function toQuery(state) {
  const parts = [`mode=${state.mode}`, `controller=${state.controller}`];
  for (const name of [...PAIRS.slice(0, 4), 'steps', 'direction', 'q0']) {
    parts.push(`${name}=${state[name].map(String).join(',')}`); // shortest exact round trip
  }
  parts.push(`tend=${state.tend}`);
  const here = new URLSearchParams(location.search);
  if (here.get('embed') === '1') parts.push('embed=1');
  if (VIEWS.includes(here.get('view'))) parts.push(`view=${here.get('view')}`);
  // The map's own controls (map.js reads and writes them) stay in the link.
  for (const key of ['mapScale', 'mapDirection', 'mapAxis']) if (here.has(key)) parts.push(`${key}=${here.get(key)}`);
  return `?${parts.join('&')}`;
}

/** The state a URL asks for; a broken parameter keeps its default and leaves a message. */
export function fromQuery(search) {
  const params = new URLSearchParams(search);
  const state = structuredClone(DEFAULTS);
  const errors = {};
  const refuse = (id, key, why) => {
    errors[id] = `${labelOf(id)}: the link's ${key}=“${clip(params.get(key))}” ${why}; using the default`;
  };
  if (params.has('mode')) {
    if (MODES.includes(params.get('mode'))) state.mode = params.get('mode');
    else refuse('mode', 'mode', `is not one of ${MODES.join(', ')}`);
  }
  if (params.has('controller')) {
    if (CONTROLLERS.includes(params.get('controller'))) state.controller = params.get('controller');
    else refuse('controller', 'controller', `is not one of ${CONTROLLERS.join(', ')}`);
  }
  for (const name of PAIRS) {
    if (!params.has(name)) continue;
    const v = parseList(params.get(name), { count: 2 });
    if (typeof v === 'string') refuse(`${name}1`, name, `is not two numbers (${v})`);
    else state[name] = v;
  }
  if (params.has('steps')) {
    const v = parseList(params.get('steps'));
    if (typeof v === 'string') refuse('steps', 'steps', `was refused: ${v}`);
    else state.steps = v;
  }
  if (params.has('tend')) {
    const v = parseNumber(params.get('tend'));
    if (Number.isFinite(v)) state.tend = v;
    else refuse('tend', 'tend', 'is not a number');
  }
  return { state, errors };
}
