// The gain design panel (SPEC §13–§14), wired: `Design gains` runs one design of the panel's law
// (design-panel.js reads its spec), `Design every law for this mode` the six laws at their default
// ranges (as many at once as the machine has cores), both on the page's worker pool
// (design-run.js), with their progress, Cancel, and the answer (design-answer.js). Apply writes
// the gains into the designed law's contender (the first of that law in the line-up, by
// `sepa:set-contenders`; added by `sepa:add-contender` when the line-up has none), leaving the
// shared gains and the other contenders as they are; Add as contender dispatches
// `sepa:add-contender`; every law's answers become the line-up by `sepa:set-contenders`. The
// panel keeps no state in the URL.
//
// One design runs in one worker: a candidate's grid is small (the default design's 96 cells
// take a few ms), so splitting it across workers would cost round trips and a replay of the
// search at every step for nothing; the cores serve several designs at once instead.
import { buildFreeTable, clearMessages, designFieldOf, designLaws, designSpec, firstLaw, humanise, nameOf, showMessage } from './design-panel.js';
import { clearAnswer, contenderOf, drawProgress, showAll, showAnswer, showProgress, upper } from './design-answer.js';
import { runDesigns } from './design-run.js';
import { $ } from './dom.js';
import { readLineup } from './contenders.js';
const panel = { run: null, answer: null, lawTouched: false };
let page = null; // the page's context (app.js): the view a design runs under

/** The workers running now (for tests: 0 once a design ends or is cancelled). */
export function designWorkerCount() {
  return panel.run && !panel.run.over ? panel.run.workers : 0;
}

/** The answer on screen (one design's), or null; for tests. */
export function designAnswer() {
  return panel.answer;
}

function setRunning(running) {
  $('design-cancel').disabled = !running;
  $('design-run').disabled = running;
  $('design-all').disabled = running;
}

/** Starts `start(handlers)` (a run of design-run.js) as the panel's run; `finish(run, ms)` at its end. */
function begin(start, finish) {
  panel.run?.cancel();
  panel.answer = null;
  clearAnswer();
  setRunning(true);
  const run = start({
    onProgress: (r) => { if (panel.run === r) showProgress(r); },
    onEnd: (r, ms) => {
      if (panel.run !== r) return;
      setRunning(false);
      showProgress(r);
      finish(r, ms);
    },
  });
  panel.run = run;
}

/** The view state a design runs under, or null with the reason in the status. */
function designedState() {
  const state = page.shown();
  if (!state) $('design-status').textContent = 'Nothing to design for yet: the view above has not been computed.';
  return state;
}

/** Runs one design of the panel's law. */
function runOne() {
  clearMessages();
  const state = designedState();
  if (!state) return;
  const law = $('design-law').value;
  const { spec, errors } = designSpec(state, law);
  const status = $('design-status');
  if (errors) {
    for (const [id, message] of Object.entries(errors)) showMessage(id, message);
    status.textContent = 'Design not run: a value is missing (see the message).';
    status.dataset.state = 'invalid';
    return;
  }
  status.textContent = `Designing ${upper(law)} (${state.mode}, ${spec.d0.count} × ${spec.steps.count} cells, budget ${spec.budget})…`;
  status.dataset.state = 'running';
  begin((handlers) => runDesigns([{ law, spec }], 1, handlers), (run, ms) => {
    const [job] = run.jobs;
    if (job.answer) {
      panel.answer = job.answer;
      showAnswer(job, ms);
    } else refused(job.error);
  });
}

/** A design the core refused or that failed: the message beside its field. */
function refused(message) {
  const id = designFieldOf(message);
  showMessage(id ?? 'design-general', id ? humanise(message, id) : message);
  const status = $('design-status');
  status.textContent = id ? 'Design not run: a value was refused (see the message).' : `Design failed: ${message}`;
  status.dataset.state = 'failed';
}

/** Designs every law (default free parameters and bounds) and makes them the line-up. */
function runAll() {
  clearMessages();
  const state = designedState();
  if (!state) return;
  const specs = [];
  for (const law of designLaws()) {
    const { spec, errors } = designSpec(state, law, { defaults: true });
    if (errors) {
      for (const [id, message] of Object.entries(errors)) showMessage(id, message);
      $('design-status').textContent = 'Designs not run: a value is missing (see the message).';
      return;
    }
    specs.push({ law, spec });
  }
  const parallel = Math.min(specs.length, navigator.hardwareConcurrency || 1);
  $('design-status').textContent = `Designing all ${specs.length} laws (${state.mode}, default ranges, ${parallel} at a time)…`;
  $('design-status').dataset.state = 'running';
  begin((handlers) => runDesigns(specs, parallel, handlers), (run, ms) => {
    const failed = run.jobs.find((j) => j.error);
    if (failed && designFieldOf(failed.error)) {
      refused(failed.error);
      return;
    }
    const contenders = showAll(run.jobs, ms);
    if (contenders.length) document.dispatchEvent(new CustomEvent('sepa:set-contenders', { detail: contenders }));
  });
}

function cancel() {
  const run = panel.run;
  if (!run || run.over) return;
  const done = run.jobs.reduce((s, j) => s + j.done, 0);
  const total = run.jobs.reduce((s, j) => s + j.total, 0);
  const workers = run.workers;
  run.cancel();
  setRunning(false);
  showProgress(run);
  const status = $('design-status');
  status.textContent = `Design cancelled after ${done} of ${total} evaluations; ${workers === 1 ? 'its worker was' : `its ${workers} workers were`} ended.`;
  status.dataset.state = 'cancelled';
}

/**
 * Apply: the designed gains into the first contender of the designed law (its label kept), or a
 * new "LAW designed" contender when the line-up has none; the line-up recomputes once.
 */
function apply() {
  const a = panel.answer;
  if (!a) return;
  const { contenders } = readLineup();
  const k = contenders.findIndex((c) => c.law === a.law);
  const names = Object.keys(a.gains).map((n) => nameOf(n)).join(', ');
  const note = $('design-note');
  if (k < 0) {
    // Cancelled by the line-up once it took the contender (and recomputed).
    const added = !document.dispatchEvent(new CustomEvent('sepa:add-contender', { detail: contenderOf(a), cancelable: true }));
    note.textContent = added
      ? `The line-up had no ${upper(a.law)}: "${upper(a.law)} designed" added as contender ${contenders.length + 1} with ${names}; the shared gains and the other contenders are unchanged.`
      : `Not applied: the line-up is full and has no ${upper(a.law)} (remove a contender first).`;
    return;
  }
  const next = contenders.map((c, i) => (i === k ? { ...c, ...structuredClone(a.gains) } : c));
  document.dispatchEvent(new CustomEvent('sepa:set-contenders', { detail: next }));
  note.textContent = `${names} written into contender ${k + 1} (${contenders[k].label ?? upper(a.law)}); the shared gains and the other contenders are unchanged.`;
}

function addContender() {
  const a = panel.answer;
  if (!a) return;
  document.dispatchEvent(new CustomEvent('sepa:add-contender', { detail: contenderOf(a) }));
  $('design-note').textContent = `"${upper(a.law)} designed" sent to the line-up.`;
}

/** The panel's law follows the line-up's first law until the user picks one. */
export function followDesign(state) {
  if (panel.lawTouched) return;
  const law = firstLaw(state);
  if ($('design-law').value !== law || !$('design-free').tBodies[0].rows.length) {
    $('design-law').value = law;
    buildFreeTable(law);
  }
}

export function wireDesign(context) {
  page = context;
  $('design-law').replaceChildren(...designLaws().map((law) => new Option(law, law)));
  buildFreeTable($('design-law').value);
  $('design-law').addEventListener('change', () => {
    panel.lawTouched = true;
    clearMessages();
    buildFreeTable($('design-law').value);
  });
  $('design-run').addEventListener('click', runOne);
  $('design-all').addEventListener('click', runAll);
  $('design-cancel').addEventListener('click', cancel);
  $('design-apply').addEventListener('click', apply);
  $('design-add').addEventListener('click', addContender);
  const redraw = () => drawProgress(panel.run?.jobs ?? []);
  $('design').addEventListener('toggle', redraw);
  new ResizeObserver(redraw).observe($('design-progress'));
}
