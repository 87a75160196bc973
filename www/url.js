// The URL is the whole view state, readable (?mode=serial&kp=9,9&steps=0.5,1,2): toQuery writes
// it, fromQuery reads it back, so a link or a reload reproduces the view. The line-up is
// `controller=npd|pd|both` when it is one of those presets (so links written with controller=
// alone keep their meaning), else one parameter set per contender: `c1=npd&c2=pd&c2.kv=9,9&
// c2.label=PD%2C%20Kv·2` (cN.<JSON name>); a link with cN wins over its controller=.
import { CONTENDERS_MAX, LABEL_MAX, LAW_PARAMS, LAWS, PARAMS, controllerOf } from './contenders.js';
import { labelOf } from './dom.js';
import { VIEWS } from './embed.js';
import { clip, parseList, parseNumber } from './parse.js';
import { inputsFromQuery, inputsQuery } from './inputs.js';
import { realtimeFromQuery, realtimeQuery } from './realtime.js';
import { CONTROLLERS, DEFAULTS, MODES, PAIRS } from './state.js';

/** The query of a view state (an embedded page stays embedded, one chart stays alone). */
export function toQuery(state) {
  const parts = [`mode=${state.mode}`];
  const lineup = state.contenders;
  const preset = lineup ? controllerOf(lineup) : state.controller;
  if (preset !== 'lineup') parts.push(`controller=${preset}`);
  for (const name of [...PAIRS.slice(0, 4), 'steps', 'direction', 'q0']) {
    parts.push(`${name}=${state[name].map(String).join(',')}`); // shortest exact round trip
  }
  parts.push(`tend=${state.tend}`);
  if (preset === 'lineup') {
    lineup.forEach((c, i) => {
      parts.push(`c${i + 1}=${c.law}`);
      for (const name of Object.keys(PARAMS)) if (c[name]) parts.push(`c${i + 1}.${name}=${c[name].map(String).join(',')}`);
      if (c.label) parts.push(`c${i + 1}.label=${encodeURIComponent(c.label)}`);
    });
  }
  parts.push(...realtimeQuery(state), ...inputsQuery(state));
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
  readContenders(params, state, errors);
  if (params.has('tend')) {
    const v = parseNumber(params.get('tend'));
    if (Number.isFinite(v)) state.tend = v;
    else refuse('tend', 'tend', 'is not a number');
  }
  realtimeFromQuery(params, state, errors);
  inputsFromQuery(params, state, errors);
  return { state, errors };
}

/**
 * The line-up a link asks for in c1, c2, … (up to CONTENDERS_MAX, in number order), into
 * `state.contenders` and `state.controller`. A broken law is NPD, a broken parameter the shared
 * one, a label too long dropped, each with its message beside its field (keyed as the form's
 * ids: c2-law, c2-kv1, c2-label); a link without cN keeps the controller's line-up.
 */
function readContenders(params, state, errors) {
  const numbers = [...new Set([...params.keys()].map((k) => /^c(\d+)(?:\.|$)/.exec(k)?.[1]).filter(Boolean).map(Number))]
    .sort((a, b) => a - b);
  if (numbers.length === 0) {
    state.contenders = structuredClone({ npd: [{ law: 'npd' }], pd: [{ law: 'pd' }] }[state.controller] ?? DEFAULTS.contenders);
    return;
  }
  const lineup = [];
  const refuseAt = (id, key, why, fallback) => {
    const field = id.endsWith('-law') ? 'Law to compare' : `Contender ${lineup.length + 1}`;
    errors[id] = `${field}: the link's ${key}=“${clip(params.get(key) ?? '')}” ${why}; ${fallback}`;
  };
  for (const k of numbers) {
    if (lineup.length >= CONTENDERS_MAX) {
      errors.lineup = `Contenders: the link asks for more than ${CONTENDERS_MAX}; only the first ${CONTENDERS_MAX} were loaded`;
      break;
    }
    const n = lineup.length + 1; // the row it becomes (a gap in the link's numbers closes)
    const key = `c${k}`;
    const law = params.get(key);
    const c = { law: LAWS.includes(law) ? law : 'npd' };
    if (!LAWS.includes(law)) refuseAt(`c${n}-law`, key, law === null ? 'is missing' : `is not one of ${LAWS.join(', ')}`, 'using npd');
    for (const [name, value] of params) {
      if (!name.startsWith(`${key}.`)) continue;
      const field = name.slice(key.length + 1);
      if (field === 'label') {
        if ([...value].length > LABEL_MAX) refuseAt(`c${n}-label`, name, `is longer than ${LABEL_MAX} characters`, 'no label');
        else if (value.trim()) c.label = value.trim();
      } else if (!PARAMS[field] || !LAW_PARAMS[c.law].includes(field)) {
        refuseAt(`c${n}-law`, name, `is not a parameter of ${c.law} (${LAW_PARAMS[c.law].join(', ')})`, 'ignored');
      } else {
        const v = parseList(value, { count: 2 });
        if (typeof v === 'string') refuseAt(`c${n}-${field}1`, name, `is not two numbers (${v})`, 'using the shared value');
        else c[field] = v;
      }
    }
    lineup.push(c);
  }
  state.contenders = lineup;
  state.controller = controllerOf(lineup);
}
