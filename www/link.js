// Opening the page from a link: the linked view (url.js reads it), with every parameter that the
// URL or the core refuses at its default and a message beside its field; then the address
// becomes the view shown.
import { dropRefused } from './contenders.js';
import { labelOf } from './dom.js';
import { humanise, showError, writeForm } from './form.js';
import { inputsKey } from './inputs.js';
import { clip } from './parse.js';
import { realtimeConflicts, realtimeKey } from './realtime.js';
import { robotKey } from './robot-fields.js';
import { ANGLE_MAX, PAIRS } from './state.js';
import { defaultState, writeAddress } from './url.js';
import { update } from './view.js';

/** The fields of the view state that only lay the page out (a refused value never resets them). */
const LAYOUT = ['embed', 'view', 'mapScale', 'mapDirection', 'mapAxis'];

/**
 * Shows the view a link asks for: `reading` is url.js's fromQuery of the address ({ state,
 * errors, general, given }), `page` the page's context (app.js), `general` the general message's element.
 */
export function openLink(page, reading, general) {
  const { state, errors } = reading;
  const defaults = Object.fromEntries(Object.entries(defaultState()).filter(([key]) => !LAYOUT.includes(key)));
  writeForm(state);
  // A linked value the core refuses (1e308, a negative gain…) falls back to its default too. A
  // step refused for its target (q0 + m·direction beyond ±100 rad) blames the linked q0 and
  // direction when the steps would pass with their defaults, else the steps. A field refused
  // twice sends the whole view to the defaults.
  const linked = (name) => reading.given[name] ?? null;
  const passAtDefaults = (steps) => steps.every((m) => defaults.q0.every((q, i) => Math.abs(q + m * defaults.direction[i]) <= ANGLE_MAX));
  const refused = new Set();
  for (let attempt = 0; attempt <= PAIRS.length * 2 + 3; attempt += 1) {
    const outcome = update({ fromUser: false });
    if (outcome === true || !outcome || !outcome.id) break;
    // A contender's field the core refused: that field goes (its parameter takes the shared
    // value), the rest of the line-up stays.
    if (dropRefused(state, outcome.id)) {
      errors[outcome.id] = `${humanise(outcome.error, outcome.id)}; using the shared value`;
      writeForm(state);
      continue;
    }
    // A robot parameter the core refused (c² ≥ a·b, a centre of mass off its link): that one
    // takes its default, the others stay.
    const robotName = robotKey(outcome.id);
    if (robotName && state.robot?.[robotName] !== undefined) {
      errors[outcome.id] = `${humanise(outcome.error, outcome.id)}; using the default`;
      delete state.robot[robotName];
      writeForm(state);
      continue;
    }
    const key = realtimeKey(outcome.id) ?? inputsKey(outcome.id) ?? (robotName ? 'robot' : null)
      ?? (PAIRS.includes(outcome.id.slice(0, -1)) ? outcome.id.slice(0, -1) : outcome.id);
    const culprits = ['q0', 'direction'].filter((name) => linked(name) !== null && !refused.has(name));
    if (key === 'steps' && culprits.length && passAtDefaults(state.steps)) {
      for (const name of culprits) {
        errors[`${name}1`] = `${labelOf(`${name}1`)}: the link's ${name}=“${clip(linked(name))}” puts a step's target beyond ±${ANGLE_MAX} rad; using the default`;
        state[name] = structuredClone(defaults[name]);
        refused.add(name);
      }
    } else {
      errors[outcome.id] = `${humanise(outcome.error, outcome.id)}; using the default`;
      if (refused.has(key)) Object.assign(state, structuredClone(defaults));
      else state[key] = structuredClone(defaults[key]);
      refused.add(key);
      // A refused rate or encoder takes the delay or filter that needed it along.
      for (const name of Object.keys(realtimeConflicts(state))) state[name] = structuredClone(defaults[name]);
    }
    writeForm(state);
  }
  for (const [id, message] of Object.entries(errors)) showError(id, message);
  // What is about no field (a parameter the grammar does not know, view=) joins the general
  // message, as does, in an embedded view, every message: it hides the form and the fields'.
  const embedded = document.body.classList.contains('embed');
  const more = [...reading.general, ...(embedded ? Object.values(errors) : [])];
  if (more.length) general.textContent = [general.textContent, ...more].filter(Boolean).join(' · ');
  // The address becomes the view shown, with any refused parameter at its fallback, so that a
  // reload or "Copy link" reproduces it; a link that computed nothing is left as it was.
  if (location.search && page.shown()) writeAddress(page.view.get());
}
