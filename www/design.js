// The gain design panel (SPEC §13–§14): the spec of one design (the law, its free parameters
// and their ranges, the bounds, the grid, the budget and the seed from the panel; the mode, the
// gains that are not free, t end, the direction and the real-time conditions from the view
// state), run in module workers with their own wasm instances (design-worker.js): one design in
// one worker, or (setDesignWorkers(n), up to four) each candidate's cells split across n workers
// while the page replays the sequential search with the grids so far (the core's DesignSession:
// the same answer, bit for bit; measured no faster, so not the default), a progress plot of the best worst-case settling time
// against evaluations, Cancel (the page ends the workers), and the answer: Apply writes the
// gains into the form as presets.js does and recomputes; Add as contender dispatches
// `sepa:add-contender`. "Design every law for this mode" runs the six laws (as many at once as
// the machine has cores) and dispatches `sepa:set-contenders` with each at its best. The panel
// keeps no state in the URL.
import { DesignSession } from './pkg/sepa.js';
import { drawDesignProgress } from './design-plot.js';
import { LAW_PARAMS } from './contenders.js';
import { $ } from './dom.js';
import { parseNumber } from './parse.js';
import { robotConditions, view } from './state.js';
import { update } from './view.js';
import { withWasm } from './wasm.js';

/**
 * The core's default search bounds per parameter (src/design/mod.rs: `default_bounds`; the core
 * checks every value again); each law's parameters are the line-up's LAW_PARAMS (SPEC §10).
 */
const BOUNDS = {
  kp: [1, 100], kv: [0.1, 50], lambda: [0.1, 20], k: [0.05, 20], ki: [0.01, 20], omega0: [0.05, 5],
  eMax: [0.05, 3], dkp: [0.01, 100], dkv: [0.01, 50], eSwitch: [0.01, 1], beta: [0, 2], e0: [0.01, 2],
};
const NAMES = {
  kp: 'Kp', kv: 'Kv', lambda: 'λ', k: 'k', ki: 'Ki', omega0: 'ω0', eMax: 'eMax', dkp: 'ΔKp',
  dkv: 'ΔKv', eSwitch: 'eSwitch', beta: 'β', e0: 'e0',
};
/** The parameters the "Gains per joint" fields hold (kp1 … k2). */
const SHARED = ['kp', 'kv', 'lambda', 'k'];
/** The real-time conditions of the view state (SPEC §12 names) a design runs under. */
const CONDITIONS = ['torqueLimit', 'controlRate', 'delay', 'encoder', 'velocityFilterHz'];
/** The panel's own fields and the spec field each one's messages are about. */
const FIELDS = { overshootPct: 'design-overshoot', peakTorque: 'design-peak', d0: 'design-d0', steps: 'design-steps', budget: 'design-budget', seed: 'design-seed' };

const panel = { jobs: [], id: 0, answer: null, lawTouched: false, all: false, workerCount: 0 };
/** Most workers one design is split across. */
const SPLIT_MAX = 4;

/** The workers running now (for tests: 0 once a design ends or is cancelled). */
export function designWorkerCount() {
  return panel.jobs.reduce((n, j) => n + (j.worker ? 1 : 0) + (j.workers?.length ?? 0), 0);
}

/** The answer on screen (one design's), or null; for tests. */
export function designAnswer() {
  return panel.answer;
}

/** Sets the number of workers one design is split across (0 or 1: one worker; at most 4); for tests and measurements. */
export function setDesignWorkers(n) {
  panel.workerCount = n;
}

/** The line-up's first law: `state.contenders` when present, else the legacy controller's. */
function firstLaw(state) {
  const law = state?.contenders?.[0]?.law ?? (state?.controller === 'pd' ? 'pd' : 'npd');
  return LAW_PARAMS[law] ? law : 'npd';
}

/** One row per parameter of `law`: Free, Min, Max, Per joint, each with its message. */
function buildFreeTable(law) {
  const body = $('design-free').tBodies[0];
  body.replaceChildren();
  for (const name of LAW_PARAMS[law]) {
    const [lo, hi] = BOUNDS[name];
    const row = body.insertRow();
    const head = document.createElement('th');
    head.scope = 'row';
    head.textContent = NAMES[name];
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
    const box = (id, label, checked) => Object.assign(document.createElement('input'), { type: 'checkbox', id, checked });
    const number = (id, label, value) => {
      const input = Object.assign(document.createElement('input'), { type: 'number', id, value: String(value), step: 'any', min: '0', inputMode: 'decimal' });
      input.setAttribute('aria-label', label);
      return input;
    };
    const free = box(`design-free-${name}`, `${NAMES[name]} free`, true);
    free.setAttribute('aria-label', `${NAMES[name]} free`);
    cell(free);
    cell(number(`design-min-${name}`, `${NAMES[name]} min`, lo), `design-min-${name}-error`);
    cell(number(`design-max-${name}`, `${NAMES[name]} max`, hi), `design-max-${name}-error`);
    const joint = box(`design-joint-${name}`, `${NAMES[name]} per joint`, false);
    joint.setAttribute('aria-label', `${NAMES[name]} per joint`);
    cell(joint);
    // A parameter that is not free takes the view's value: its range does not apply.
    free.addEventListener('change', () => {
      for (const id of [`design-min-${name}`, `design-max-${name}`, `design-joint-${name}`]) $(id).disabled = !free.checked;
    });
  }
}

function clearMessages() {
  for (const el of document.querySelectorAll('#design .design-error')) el.textContent = '';
  for (const el of document.querySelectorAll('#design [aria-invalid]')) el.removeAttribute('aria-invalid');
}

function showMessage(id, message) {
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

/** The spec of one design of `law` from the panel and the view state, or { errors } by field id. */
function designSpec(state, law, { defaults = false } = {}) {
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
  for (const name of LAW_PARAMS[law]) {
    if (defaults) {
      free[name] = { min: BOUNDS[name][0], max: BOUNDS[name][1], tied: true };
    } else if ($(`design-free-${name}`).checked) {
      free[name] = {
        min: read(`design-min-${name}`, `${NAMES[name]} min`),
        max: read(`design-max-${name}`, `${NAMES[name]} max`),
        tied: !$(`design-joint-${name}`).checked,
      };
    }
  }
  if (!defaults && Object.keys(free).length === 0) errors['design-general'] = 'Free parameters: tick at least one';
  if (Object.keys(errors).length) return { errors };
  // The gains that are not free: the shared ones, then the first contender's own if it is this law.
  const conditions = { kp: state.kp, kv: state.kv, lambda: state.lambda, k: state.k, tEnd: state.tend };
  const first = state.contenders?.[0];
  if (first?.law === law) for (const name of LAW_PARAMS[law]) if (first[name] != null) conditions[name] = first[name];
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

/** "free.kp.max must be ≥ min (5), got 2" → "Kp max must be ≥ min (5), got 2". */
function humanise(message, id) {
  const label = document.querySelector(`label[for="${id}"]`)?.textContent ?? $(id)?.getAttribute('aria-label');
  return label ? message.replace(/^[\w.[\]]+/, label) : message;
}

const fixed = (v, digits = 3) => (v == null ? 'never settles' : Number(v).toFixed(digits));
const upper = (law) => law.toUpperCase();

/** Ends every worker of the run on screen. */
function endWorkers() {
  for (const job of panel.jobs) {
    job.worker?.terminate();
    job.worker = null;
    for (const w of job.workers ?? []) w.terminate();
    job.workers = [];
  }
  $('design-cancel').disabled = true;
  $('design-run').disabled = false;
  $('design-all').disabled = false;
}

/** Starts the designs of `specs` ([{law, spec}]), at most `parallel` at a time. */
function start(specs, parallel, finish) {
  endWorkers();
  const id = ++panel.id;
  panel.answer = null;
  $('design-result').hidden = true;
  $('design-note').textContent = '';
  panel.jobs = specs.map(({ law, spec }) => ({ law, spec, points: [], done: 0, total: spec.budget, worker: null, answer: null, error: null, ms: 0 }));
  const t0 = performance.now();
  let next = 0;
  const launch = () => {
    if (next >= panel.jobs.length) return;
    const job = panel.jobs[next++];
    const worker = withWasm(new Worker('./design-worker.js', { type: 'module' }));
    job.worker = worker;
    job.state = 'running';
    worker.onmessage = ({ data }) => {
      if (data.id !== id || panel.id !== id) return;
      if (data.type === 'progress') {
        job.done = data.done;
        job.points.push([data.done, data.best]);
        showProgress();
        return;
      }
      worker.terminate();
      job.worker = null;
      if (data.type === 'done') {
        job.answer = data.answer;
        job.ms = data.ms;
        job.done = data.answer.stats.evaluations;
        job.points = data.answer.history.map((best, i) => [i + 1, best]);
        job.state = 'done';
      } else {
        job.error = data.message;
        job.state = 'failed';
      }
      showProgress();
      if (panel.jobs.every((j) => j.state === 'done' || j.state === 'failed')) {
        endWorkers();
        finish(panel.jobs, performance.now() - t0);
      } else launch();
    };
    worker.onerror = (e) => {
      e.preventDefault();
      worker.onmessage({ data: { id, type: 'error', message: `the design worker failed: ${e.message}` } });
    };
    worker.postMessage({ id, kind: 'design', spec: job.spec });
  };
  for (let k = 0; k < Math.max(1, parallel); k += 1) launch();
  $('design-cancel').disabled = false;
  $('design-run').disabled = true;
  $('design-all').disabled = true;
  showProgress();
}

/**
 * One design with each candidate's grid split by rows across `parts` workers: the page asks the
 * core (a DesignSession, which keeps the spec and the grids so far in wasm and replays the
 * search with them) for the next grid, the workers compute its rows (each with its own session's
 * `part`), and their parts go back to the session, which merges them.
 */
function startSplit(law, spec, parts, finish) {
  endWorkers();
  const id = ++panel.id;
  panel.answer = null;
  $('design-result').hidden = true;
  $('design-note').textContent = '';
  const job = { law, spec, points: [], done: 0, total: spec.budget, worker: null, workers: [], answer: null, error: null, ms: 0, state: 'running' };
  panel.jobs = [job];
  const t0 = performance.now();
  let session;
  try {
    session = new DesignSession(spec);
  } catch (e) {
    job.error = e.message;
    job.state = 'failed';
    showProgress();
    finish(panel.jobs, performance.now() - t0);
    return;
  }
  let seq = 0;
  let need = 'search'; // what the grid being computed is: a candidate's, or the verification
  let grids = [];
  let got = 0;
  let drawn = 0;
  const end = (error) => {
    if (job.state !== 'running' && !job.answer) return; // a second worker's error after the first
    if (job.ended) return;
    job.ended = true;
    if (error) {
      job.error = error;
      job.state = 'failed';
    }
    endWorkers();
    session.free();
    showProgress();
    finish(panel.jobs, performance.now() - t0);
  };
  const ask = () => {
    let next;
    try {
      next = session.step();
    } catch (e) {
      end(e.message);
      return;
    }
    if (next.need === 'done') {
      job.answer = next.answer;
      job.ms = performance.now() - t0;
      job.done = next.answer.stats.evaluations;
      job.points = next.answer.history.map((best, i) => [i + 1, best]);
      job.state = 'done';
      end();
      return;
    }
    if (next.need === 'search') {
      job.done = next.evaluations;
      if (next.best != null) job.points.push([next.evaluations, next.best]);
      const now = performance.now();
      if (now - drawn > 50) {
        drawn = now;
        showProgress();
      }
    }
    seq += 1;
    need = next.need;
    grids = new Array(parts);
    got = 0;
    const verify = need === 'verify';
    job.workers.forEach((w, k) => w.postMessage({ id, kind: 'part', seq, spec, x: next.x, rows: { start: k, stride: parts }, verify }));
  };
  for (let k = 0; k < parts; k += 1) {
    const worker = withWasm(new Worker('./design-worker.js', { type: 'module' }));
    worker.onmessage = ({ data }) => {
      if (data.id !== id || panel.id !== id) return;
      if (data.type === 'error') {
        end(data.message);
        return;
      }
      if (data.seq !== seq) return;
      grids[k] = data.grid;
      got += 1;
      if (got < parts) return;
      try {
        session.supply(grids);
      } catch (e) {
        end(e.message);
        return;
      }
      ask();
    };
    worker.onerror = (e) => {
      e.preventDefault();
      if (panel.id === id) end(`the design worker failed: ${e.message}`);
    };
    job.workers.push(worker);
  }
  $('design-cancel').disabled = false;
  $('design-run').disabled = true;
  $('design-all').disabled = true;
  showProgress();
  ask();
}

/** The evaluation counts, the per-law lines and the progress plot of the run on screen. */
function showProgress() {
  const done = panel.jobs.reduce((s, j) => s + j.done, 0);
  const total = panel.jobs.reduce((s, j) => s + j.total, 0);
  const evals = $('design-evals');
  evals.textContent = `${done} / ${total} evaluations`;
  evals.dataset.done = String(done);
  const list = $('design-laws');
  if (panel.jobs.length > 1) {
    list.replaceChildren(...panel.jobs.map((j) => {
      const li = document.createElement('li');
      li.dataset.law = j.law;
      const best = j.points.at(-1)?.[1];
      const what = { running: 'running', done: 'done', failed: `failed: ${j.error}` }[j.state] ?? 'waiting';
      li.textContent = `${upper(j.law)}: ${j.done} / ${j.total} evaluations, ${what}${best != null ? `, best ${fixed(best)} s` : ''}`;
      return li;
    }));
  } else list.replaceChildren();
  drawProgress();
}

/** The progress plot of the run on screen. */
function drawProgress() {
  drawDesignProgress($('design-progress'), panel.jobs);
}

/** The gains as a contender of the line-up, as `sepa:add-contender` takes it: `{law, label, kp, kv, …}`. */
function contenderOf(answer) {
  return { law: answer.law, label: `${upper(answer.law)} designed`, ...answer.gains };
}

function worstText(w, ok, failed = 0) {
  const cells = failed ? `, ${failed} ${failed === 1 ? 'cell' : 'cells'} failed` : '';
  return `worst settling ${fixed(w.settlingTime)} s, overshoot ${w.overshootPct.toFixed(3)} %, peak torque ${w.peakTorque.toFixed(2)} N·m${cells} — ${ok ? 'meets the bounds' : 'does NOT meet the bounds'}`;
}

/** The answer of one design: its gains, both grids' worst values, Apply and Add as contender. */
function showAnswer(job, ms, parts = 1) {
  const a = job.answer;
  panel.answer = a;
  const body = $('design-answer').tBodies[0];
  body.replaceChildren();
  const row = (head, ...cells) => {
    const tr = body.insertRow();
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = head;
    tr.append(th);
    for (const c of cells) tr.insertCell().textContent = c;
    tr.dataset.key = head;
  };
  for (const [name, [g1, g2]] of Object.entries(a.gains)) row(NAMES[name] ?? name, `${+g1.toPrecision(5)}, ${+g2.toPrecision(5)}`);
  const grid = `${job.spec.d0.count} × ${job.spec.steps.count}`;
  // The core's verification grid: 64 points on each axis that has more than one.
  const fine = [job.spec.d0.count, job.spec.steps.count].map((n) => (n > 1 ? 64 : 1)).join(' × ');
  row(`Design grid (${grid})`, worstText(a.worst, a.feasible));
  row(`Verified (${fine})`, worstText(a.verified, a.verifiedFeasible, a.stats.verifiedFailedCells ?? 0));
  row('Search', `${a.stats.evaluations} evaluations, ${a.stats.cells} cells, ${a.stats.restarts} restart(s), ${(ms / 1000).toFixed(2)} s on ${parts} worker${parts > 1 ? 's' : ''}`);
  $('design-result').hidden = false;
  $('design-apply').hidden = false;
  $('design-add').hidden = false;
  const status = $('design-status');
  status.textContent = `${upper(a.law)} designed (${job.spec.mode}) in ${(ms / 1000).toFixed(2)} s: worst settling ${fixed(a.worst.settlingTime)} s on ${grid} cells (${a.feasible ? 'feasible' : 'infeasible'}), ${fixed(a.verified.settlingTime)} s verified on ${fine} (${a.verifiedFeasible ? 'feasible' : 'infeasible'}).`;
  status.dataset.ms = ms.toFixed(1);
  status.dataset.workers = String(parts);
  status.dataset.state = 'done';
}

/** Runs one design of the panel's law. */
function runOne() {
  clearMessages();
  const state = view.lastGood;
  if (!state) {
    $('design-status').textContent = 'Nothing to design for yet: the view above has not been computed.';
    return;
  }
  const law = $('design-law').value;
  const { spec, errors } = designSpec(state, law);
  if (errors) {
    for (const [id, message] of Object.entries(errors)) showMessage(id, message);
    $('design-status').textContent = 'Design not run: a value is missing (see the message).';
    $('design-status').dataset.state = 'invalid';
    return;
  }
  panel.all = false;
  $('design-status').textContent = `Designing ${upper(law)} (${state.mode}, ${spec.d0.count} × ${spec.steps.count} cells, budget ${spec.budget})…`;
  $('design-status').dataset.state = 'running';
  // One worker unless setDesignWorkers asks for a split: measured, the split's replay costs as
  // much as it saves (docs/performance.md).
  const parts = Math.max(1, Math.min(panel.workerCount || 1, SPLIT_MAX, spec.steps.count));
  const done = ([job], ms) => {
    if (job.answer) showAnswer(job, ms, parts);
    else refused(job.error);
  };
  if (parts > 1) startSplit(law, spec, parts, done);
  else start([{ law, spec }], 1, done);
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
  const state = view.lastGood;
  if (!state) {
    $('design-status').textContent = 'Nothing to design for yet: the view above has not been computed.';
    return;
  }
  const specs = [];
  for (const law of Object.keys(LAW_PARAMS)) {
    const { spec, errors } = designSpec(state, law, { defaults: true });
    if (errors) {
      for (const [id, message] of Object.entries(errors)) showMessage(id, message);
      $('design-status').textContent = 'Designs not run: a value is missing (see the message).';
      return;
    }
    specs.push({ law, spec });
  }
  panel.all = true;
  const parallel = Math.min(specs.length, navigator.hardwareConcurrency || 1);
  $('design-status').textContent = `Designing all ${specs.length} laws (${state.mode}, default ranges, ${parallel} at a time)…`;
  $('design-status').dataset.state = 'running';
  start(specs, parallel, (jobs, ms) => {
    const failed = jobs.find((j) => j.error);
    if (failed && designFieldOf(failed.error)) {
      refused(failed.error);
      return;
    }
    showAll(jobs, ms);
  });
}

/** The six answers side by side, then the line-up set to them (`sepa:set-contenders`). */
function showAll(jobs, ms) {
  const body = $('design-answer').tBodies[0];
  body.replaceChildren();
  const ok = jobs.filter((j) => j.answer);
  for (const j of jobs) {
    const tr = body.insertRow();
    tr.dataset.key = j.law;
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = upper(j.law);
    tr.append(th);
    const a = j.answer;
    tr.insertCell().textContent = a
      ? `${fixed(a.worst.settlingTime)} s on the design grid, ${fixed(a.verified.settlingTime)} s verified (${a.verifiedFeasible ? 'feasible' : 'infeasible'}); ${Object.entries(a.gains).map(([n, [g1, g2]]) => `${NAMES[n]} ${+g1.toPrecision(4)}${g1 === g2 ? '' : `/${+g2.toPrecision(4)}`}`).join(', ')}`
      : `failed: ${j.error}`;
  }
  $('design-result').hidden = false;
  $('design-apply').hidden = true;
  $('design-add').hidden = true;
  const contenders = ok.map((j) => contenderOf(j.answer));
  if (contenders.length) document.dispatchEvent(new CustomEvent('sepa:set-contenders', { detail: contenders }));
  const status = $('design-status');
  status.textContent = `${ok.length} of ${jobs.length} laws designed in ${(ms / 1000).toFixed(1)} s; the line-up is now each law at its best.`;
  status.dataset.ms = ms.toFixed(1);
  status.dataset.state = 'done';
}

function cancel() {
  if (!designWorkerCount()) return;
  const done = panel.jobs.reduce((s, j) => s + j.done, 0);
  const total = panel.jobs.reduce((s, j) => s + j.total, 0);
  const workers = designWorkerCount();
  panel.id += 1; // late messages of the ended workers are ignored
  endWorkers();
  for (const j of panel.jobs) if (j.state === 'running' || !j.state) j.state = 'failed', j.error = 'cancelled';
  const status = $('design-status');
  status.textContent = `Design cancelled after ${done} of ${total} evaluations; ${workers === 1 ? 'its worker was' : `its ${workers} workers were`} ended.`;
  status.dataset.state = 'cancelled';
}

/** Apply: the designed gains into the form's "Gains per joint" (the rest to the contender), recompute. */
function apply() {
  const a = panel.answer;
  if (!a) return;
  for (const name of SHARED) {
    const g = a.gains[name];
    if (!g) continue;
    $(`${name}1`).value = String(g[0]);
    $(`${name}2`).value = String(g[1]);
  }
  const others = Object.keys(a.gains).filter((n) => !SHARED.includes(n));
  view.lastEdited = null;
  // The line-up recomputes when it takes the contender (and cancels the event): once is enough.
  const added = others.length > 0
    && !document.dispatchEvent(new CustomEvent('sepa:add-contender', { detail: contenderOf(a), cancelable: true }));
  $('design-note').textContent = others.length
    ? `Kp and Kv written into the gains; ${others.map((n) => NAMES[n]).join(', ')} sent to the line-up as "${upper(a.law)} designed".`
    : 'Gains written into the form.';
  if (!added) update();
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

export function wireDesign() {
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
  $('design').addEventListener('toggle', () => drawProgress());
  new ResizeObserver(() => drawProgress()).observe($('design-progress'));
}
