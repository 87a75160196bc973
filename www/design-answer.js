// What the design panel writes of a run (design-run.js): while it runs, the evaluation count
// with the time left, a line per law when several run, and the progress plot (design-plot.js);
// once done, the answer of one design (its gains, both grids with their ranges, their worst values
// and verdicts, the values at a search bound, the search's numbers) or the answers of every law
// side by side, and the status line: an answer that misses a bound on either grid is called
// infeasible there, with the bound and the value (SPEC §15, "A design says what limits it").
import { drawDesignProgress } from './design-plot.js';
import { gridCells, jobWork, verificationGrid } from './design-run.js';
import { nameOf } from './design-panel.js';
import { $ } from './dom.js';
import { short } from './parse.js';
import { timeLeft } from './progress.js';

const fixed = (v, digits = 3) => Number(v).toFixed(digits);
/** A worst settling time: "1.125 s", or "never settles" where a cell never settles. */
const settling = (v) => (v == null ? 'never settles' : `${fixed(v)} s`);
export const upper = (law) => law.toUpperCase();

/** The evaluation counts (with the time left while it runs), the per-law lines and the plot of `run`. */
export function showProgress(run) {
  const jobs = run?.jobs ?? [];
  const done = jobs.reduce((s, j) => s + j.done, 0);
  const total = jobs.reduce((s, j) => s + j.total, 0);
  const evals = $('design-evals');
  const work = jobs.map(jobWork).reduce((s, w) => ({ done: s.done + w.done, total: s.total + w.total }), { done: 0, total: 0 });
  const left = run && !run.over ? timeLeft(work.done, work.total, run.elapsed()) : '';
  evals.textContent = `${done} / ${total} evaluations${left ? ` · ${left}` : ''}`;
  evals.dataset.done = String(done);
  const list = $('design-laws');
  if (jobs.length > 1) {
    list.replaceChildren(...jobs.map((j) => {
      const li = document.createElement('li');
      li.dataset.law = j.law;
      const best = j.points.at(-1)?.[1];
      const what = { running: 'running', done: 'done', failed: `failed: ${j.error}` }[j.state] ?? 'waiting';
      li.textContent = `${upper(j.law)}: ${j.done} / ${j.total} evaluations, ${what}${best != null ? `, best ${fixed(best)} s` : ''}`;
      return li;
    }));
  } else list.replaceChildren();
  drawProgress(jobs);
}

/** The progress plot of `jobs` (the run on screen). */
export function drawProgress(jobs) {
  drawDesignProgress($('design-progress'), jobs);
}

/** Hides the answer of the last run (a new run starts). */
export function clearAnswer() {
  $('design-result').hidden = true;
  $('design-note').textContent = '';
}

/** The gains as a contender of the line-up: `{law, label, kp, kv, …}`. */
export function contenderOf(answer) {
  return { law: answer.law, label: `${upper(answer.law)} designed`, ...answer.gains };
}

/** A number with a true minus sign, 4 significant digits (−3.142, 0.03125, 2). */
const num = (v) => short(v).replace(/^-/, '\u2212');

/** A grid's size and range: `12 × 8; d0 −3.14…3.14 rad, m 0.1…2 rad`. */
export function gridText({ d0, steps }) {
  const axis = (a, name) => (a.count > 1 ? `${name} ${num(a.min)}…${num(a.max)} rad` : `${name} = ${num(a.min)} rad`);
  return `${d0.count} × ${steps.count}; ${axis(d0, 'd0')}, ${axis(steps, 'm')}`;
}

/** The values at a search bound: `kp at its upper bound 100, kv joint 2 at its lower bound 0.1`, or ''. */
export function boundsText(atBounds = []) {
  return atBounds.map((b) => `${b.name}${b.joint == null ? '' : ` joint ${b.joint}`} at its ${b.bound} bound ${short(b.value)}`).join(', ');
}

/**
 * The bounds `spec` sets that the worst values `w` of a grid miss (`failed` cells failed):
 * `worst overshoot 2.5 % > bound 1 %`, … ([] when it meets them all).
 */
function missed(w, spec, failed = 0) {
  const out = [];
  if (failed) out.push(`${failed} ${failed === 1 ? 'cell' : 'cells'} failed`);
  else if (w.settlingTime == null) out.push('a cell never settles');
  if (w.overshootPct > spec.overshootPct) out.push(`worst overshoot ${short(w.overshootPct)} % > bound ${short(spec.overshootPct)} %`);
  if (spec.peakTorque != null && w.peakTorque > spec.peakTorque) out.push(`peak torque ${short(w.peakTorque)} N·m > bound ${short(spec.peakTorque)} N·m`);
  return out;
}

/**
 * Why the answer `a` of a design of `spec` is infeasible: `Infeasible: worst overshoot 2.5 % > bound
 * 1 % on the verification grid (64 × 64)`, or '' when it meets every bound on both grids.
 */
export function infeasibleText(a, spec) {
  const fine = gridCells(spec).fine.join(' × ');
  const parts = [];
  if (!a.feasible) parts.push(`${missed(a.worst, spec).join(', ') || 'a bound missed'} on the design grid (${spec.d0.count} × ${spec.steps.count})`);
  if (!a.verifiedFeasible) parts.push(`${missed(a.verified, spec, a.stats.verifiedFailedCells ?? 0).join(', ') || 'a bound missed'} on the verification grid (${fine})`);
  return parts.length ? `Infeasible: ${parts.join('; ')}` : '';
}

function worstText(w, ok, failed = 0) {
  const cells = failed ? `, ${failed} ${failed === 1 ? 'cell' : 'cells'} failed` : '';
  return `worst settling ${settling(w.settlingTime)}, overshoot ${w.overshootPct.toFixed(3)} %, peak torque ${w.peakTorque.toFixed(2)} N·m${cells} — ${ok ? 'meets the bounds' : 'does NOT meet the bounds'}`;
}

/** The answer table's rows, emptied, and a function adding one (a header cell, then cells). */
function answerRows() {
  const body = $('design-answer').tBodies[0];
  body.replaceChildren();
  return (head, key, ...cells) => {
    const tr = body.insertRow();
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = head;
    tr.append(th);
    for (const c of cells) tr.insertCell().textContent = c;
    tr.dataset.key = key;
  };
}

/** The answer of one design `job` after `ms`: gains, both grids, Apply and Add. */
export function showAnswer(job, ms) {
  const a = job.answer;
  const row = answerRows();
  for (const [name, [g1, g2]] of Object.entries(a.gains)) row(nameOf(name), nameOf(name), `${+g1.toPrecision(5)}, ${+g2.toPrecision(5)}`);
  const grid = `${job.spec.d0.count} × ${job.spec.steps.count}`;
  const fine = gridCells(job.spec).fine.join(' × ');
  row(`Design grid (${gridText(job.spec)})`, 'design', worstText(a.worst, a.feasible));
  row(`Verified (${gridText(verificationGrid(job.spec))}: the map's grid)`, 'verified', worstText(a.verified, a.verifiedFeasible, a.stats.verifiedFailedCells ?? 0));
  const limits = boundsText(a.atBounds);
  row('At a bound', 'atBounds', limits || 'none: every value inside its search range');
  row('Search', 'Search', `${a.stats.evaluations} evaluations, ${a.stats.cells} cells, ${a.stats.restarts} restart(s), ${(ms / 1000).toFixed(2)} s`);
  $('design-result').hidden = false;
  $('design-apply').hidden = false;
  $('design-add').hidden = false;
  const status = $('design-status');
  const infeasible = infeasibleText(a, job.spec);
  const what = `${upper(a.law)} designed (${job.spec.mode}) in ${(ms / 1000).toFixed(2)} s: worst settling ${settling(a.worst.settlingTime)} on ${grid} cells (${a.feasible ? 'feasible' : 'infeasible'}), ${settling(a.verified.settlingTime)} on ${fine} verified (${a.verifiedFeasible ? 'feasible' : 'infeasible'})${limits ? `; limited by ${limits}` : ''}.`;
  status.textContent = infeasible ? `${infeasible}. ${what}` : what;
  status.dataset.ms = ms.toFixed(1);
  status.dataset.state = 'done';
  status.dataset.feasible = String(!infeasible);
}

/** Every law's answer side by side after `ms`; returns the line-up of the laws designed. */
export function showAll(jobs, ms) {
  const row = answerRows();
  for (const j of jobs) {
    const a = j.answer;
    const infeasible = a ? infeasibleText(a, j.spec) : '';
    const limits = a ? boundsText(a.atBounds) : '';
    row(upper(j.law), j.law, a
      ? `${infeasible ? `${infeasible}. ` : ''}worst settling ${settling(a.worst.settlingTime)} on the design grid, ${settling(a.verified.settlingTime)} verified (${a.verifiedFeasible ? 'feasible' : 'infeasible'}); ${Object.entries(a.gains).map(([n, [g1, g2]]) => `${nameOf(n)} ${+g1.toPrecision(4)}${g1 === g2 ? '' : `/${+g2.toPrecision(4)}`}`).join(', ')}${limits ? `; at a bound: ${limits}` : ''}`
      : `failed: ${j.error}`);
  }
  $('design-result').hidden = false;
  $('design-apply').hidden = true;
  $('design-add').hidden = true;
  const ok = jobs.filter((j) => j.answer);
  const infeasible = ok.filter((j) => infeasibleText(j.answer, j.spec)).map((j) => upper(j.law));
  const verdict = infeasible.length
    ? `infeasible: ${infeasible.join(', ')} (each row says which bound it misses)`
    : 'each meets the bounds on both grids';
  const status = $('design-status');
  status.textContent = `${ok.length} of ${jobs.length} laws designed in ${(ms / 1000).toFixed(1)} s; ${verdict}; the line-up is now the ${ok.length} designs.`;
  status.dataset.infeasible = infeasible.join(',');
  status.dataset.ms = ms.toFixed(1);
  status.dataset.state = 'done';
  return ok.map((j) => contenderOf(j.answer));
}
