// One recompute of the view, the page's one-way flow: form → view state → core → charts and
// table → URL, then whatever follows a new result (the map, the robot view, the time cursor…),
// each registered with afterCompute. A chart never reads the form. The view state computed
// last is the page's (app.js's store): the form's fields over it, so that what the form does not
// hold (the layout, the map's choices) stays as it was.
import { contenderNames, refreshPlaceholders } from './contenders.js';
import { $ } from './dom.js';
import { blameEdit, clearErrors, fieldOf, humanise, readForm, showError } from './form.js';
import { drawAll } from './plots.js';
import { spec } from './state.js';
import { fillTable } from './table.js';
import { writeAddress } from './url.js';

const status = $('status');
let page = null; // the page's context (app.js): its engine and its view state
const computed = []; // called with (state, rows) after each successful compute
let pending = false; // an update is queued (for the next task or the next frame)
let lastEnd = -Infinity; // performance.now() when the last update ended
const FRAME_MS = 16; // one frame at 60 Hz
const soon = new MessageChannel(); // a task, queued behind the event's own (input, then change)
soon.port1.onmessage = () => { if (pending) update(); };

/** Hands the view its page's context (app.js), before the first update. */
export function wireView(context) {
  page = context;
}

/** Calls `listener(state, rows)` after every successful compute, once the status is written. */
export function afterCompute(listener) {
  computed.push(listener);
}

/**
 * Recomputes from the controls. Invalid input: message beside the field, last plots kept.
 * Returns true when computed; false for invalid input; { error, id } when the core refused it
 * (`error` the thrown `Error`, with the field `path` it blames).
 */
export function update({ fromUser = true } = {}) {
  pending = false;
  try {
    return recompute(fromUser);
  } finally {
    lastEnd = performance.now();
  }
}

/** update()'s work: returns what update() returns. */
function recompute(fromUser) {
  clearErrors();
  const form = readForm();
  // The contenders' greyed placeholders show what this run uses, whatever wrote the shared fields.
  refreshPlaceholders();
  const { errors } = form;
  const state = { ...page.view.get(), ...form.state };
  const shown = page.shown();
  if (Object.keys(errors).length) {
    for (const [id, message] of Object.entries(errors)) showError(id, message);
    status.textContent = shown
      ? `Not recomputed: ${Object.keys(errors).length} invalid value(s); the plots show the last valid input.`
      : `Nothing computed: ${Object.keys(errors).length} invalid value(s).`;
    return false;
  }
  const t0 = performance.now();
  const engineSpec = spec(state);
  let rows;
  try {
    rows = page.engine.compute(engineSpec);
  } catch (e) {
    const id = fieldOf(e);
    const blamed = blameEdit(e, state);
    if (blamed) showError(blamed.id, blamed.message);
    else showError(id ?? 'general', id ? humanise(e, id) : e.message);
    const why = id ? 'an input was refused' : 'a run failed';
    status.textContent = shown
      ? `Not recomputed: ${why} (see the message); the last valid plots are shown.`
      : `Nothing computed: ${why} (see the message).`;
    return { error: e, id };
  }
  const t1 = performance.now();
  $('copy-note').textContent = '';
  document.querySelector('.plots').classList.toggle('many', state.steps.length > 8);
  const undrawn = drawAll();
  fillTable(rows, contenderNames(state.contenders));
  const t2 = performance.now();
  if (!shown) for (const b of document.querySelectorAll('button.png, button.svg, #download-csv, #export-controller')) b.disabled = false;
  page.view.set(state);
  page.computed = engineSpec; // what the engine holds, for a file computed again (downloads.js)
  if (fromUser) writeAddress(state);
  status.textContent = `${computedText(state)}${undrawn ? `; ${plots(undrawn)} not drawn (see the message)` : ''}`;
  // The timings, for whoever measures the page: a details line under the status.
  $('timings-text').textContent = `Computed in ${(t1 - t0).toFixed(1)} ms, drawn in ${(t2 - t1).toFixed(1)} ms (${(t2 - t0).toFixed(1)} ms in all).`;
  status.dataset.computeMs = (t1 - t0).toFixed(3);
  status.dataset.drawMs = (t2 - t1).toFixed(3);
  for (const listener of computed) listener(state, rows);
  return true;
}

/** "1 plot", "2 plots". */
const plots = (n) => `${n} ${n === 1 ? 'plot' : 'plots'}`;

/**
 * The status of a computed view in a student's words: "Computed: NPD and PD, 5 steps each
 * (parallel mode)", "Computed: PD, 1 step (serial mode)".
 */
export function computedText(state) {
  const names = contenderNames(state.contenders);
  const laws = names.length > 1 ? `${names.slice(0, -1).join(', ')} and ${names.at(-1)}` : names[0];
  const n = state.steps.length;
  const steps = `${n} ${n === 1 ? 'step' : 'steps'}${names.length > 1 ? ' each' : ''}`;
  return `Computed: ${laws}, ${steps} (${state.mode} mode)`;
}

/**
 * Recomputes for an edit, once for what arrives together: in the next task when no update ended
 * in the last frame (16 ms), so that the edit's pixels are in the next frame instead of the one
 * after a wait for it; else at the next frame, which coalesces bursts of input (a dragged slider,
 * a held spinner) into one recompute per frame. A task, not the event itself: a select's or a
 * checkbox's `input` is followed in the same task by its `change`, whose listeners may rewrite
 * the form first (the line-up of a Controller preset). An update() called directly in the
 * meantime takes the queued one's place.
 */
export function schedule() {
  if (pending) return;
  pending = true;
  if (performance.now() - lastEnd > FRAME_MS) soon.port2.postMessage(null);
  else requestAnimationFrame(() => { if (pending) update(); });
}
