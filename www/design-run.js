// Running gain designs (SPEC §13) on the page's worker pool (pool.js): whole designs, one
// worker each, as many at once as asked. A run is a list of jobs, one per design:
//   { law, spec, points: [[evaluations, best]], done, total, state: 'waiting' | 'running' |
//     'done' | 'failed', answer, error, ms }
// and reports through `onProgress(run)` while it runs and `onEnd(run, ms)` once every job is
// done or failed; `cancel()` ends its workers. The panel (design.js) draws what it reports.
import { lease } from './pool.js';

/** The cells of a design's grid and of its verification grid ([`verificationGrid`]). */
export function gridCells(spec) {
  const fine = [spec.d0.count, spec.steps.count].map((n) => (n > 1 ? 64 : 1));
  return { cells: spec.d0.count * spec.steps.count, verify: fine[0] * fine[1], fine };
}

/**
 * The verification grid of a design spec, as the core builds it (src/design/mod.rs,
 * `Design::verification`): the map's grid over the design's ranges, 64 points per axis of more
 * than one: d0 uniform over its range, m = k·max/64 for k = 1…64.
 */
export function verificationGrid(spec) {
  const { d0, steps } = spec;
  return {
    d0: d0.count > 1 ? { ...d0, count: 64 } : d0,
    steps: steps.count > 1 ? { min: steps.max / 64, max: steps.max, count: 64 } : steps,
  };
}

/** The cells a job has computed and will have computed in all (its evaluations, then the verification). */
export function jobWork(job) {
  const { cells, verify } = gridCells(job.spec);
  const total = job.total * cells + verify;
  if (job.state === 'done' || job.state === 'failed') return { done: total, total };
  return { done: Math.min(job.done, job.total) * cells, total };
}

class Run {
  constructor(specs, { onProgress, onEnd }) {
    this.jobs = specs.map(({ law, spec }) => ({
      law, spec, points: [], done: 0, total: spec.budget, state: 'waiting', answer: null, error: null, ms: 0,
    }));
    this.leases = new Set();
    this.t0 = performance.now();
    this.over = false;
    this.onProgress = onProgress;
    this.onEnd = onEnd;
  }

  /** The workers the run holds now. */
  get workers() {
    return this.leases.size;
  }

  /** Ms since the run started. */
  elapsed() {
    return performance.now() - this.t0;
  }

  take() {
    const w = lease();
    this.leases.add(w);
    return w;
  }

  give(w, { end = false } = {}) {
    this.leases.delete(w);
    if (end) w.end();
    else w.release();
  }

  succeed(job, answer, ms) {
    job.answer = answer;
    job.ms = ms;
    job.done = answer.stats.evaluations;
    job.points = answer.history.map((best, i) => [i + 1, best]);
    job.state = 'done';
  }

  fail(job, message) {
    job.error = message;
    job.state = 'failed';
  }

  /** The run's end: its workers back to the pool (`end`: ended). */
  close({ end }) {
    this.over = true;
    for (const w of [...this.leases]) this.give(w, { end });
  }

  /** Calls onEnd once every job is done or failed. */
  settle() {
    if (this.over || !this.jobs.every((j) => j.state === 'done' || j.state === 'failed')) return;
    this.close({ end: false });
    this.onEnd(this, this.elapsed());
  }

  /** Ends the run's workers; the jobs still running are failed as cancelled. */
  cancel() {
    if (this.over) return;
    this.close({ end: true });
    for (const j of this.jobs) if (j.state === 'running' || j.state === 'waiting') this.fail(j, 'cancelled');
  }
}

/**
 * Runs the designs of `specs` ([{law, spec}]), each in one worker, at most `parallel` at a
 * time. Returns the run.
 */
export function runDesigns(specs, parallel, handlers) {
  const run = new Run(specs, handlers);
  let next = 0;
  const launch = () => {
    if (run.over || next >= run.jobs.length) return;
    const job = run.jobs[next++];
    job.state = 'running';
    const w = run.take();
    const onProgress = (data) => {
      job.done = data.done;
      job.points.push([data.done, data.best]);
      run.onProgress(run);
    };
    w.request({ kind: 'design', spec: job.spec }, { onProgress }).then((data) => {
      if (run.over) return;
      run.give(w);
      run.succeed(job, data.answer, data.ms);
    }, (e) => {
      if (run.over || e.cancelled) return;
      run.give(w); // a refused spec leaves the worker usable
      run.fail(job, e.message);
    }).then(() => {
      if (run.over) return;
      run.onProgress(run);
      run.settle();
      launch();
    });
  };
  for (let k = 0; k < Math.max(1, parallel); k += 1) launch();
  run.onProgress(run);
  return run;
}
