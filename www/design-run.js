// Running gain designs (SPEC §13) on the page's worker pool (pool.js): several whole designs,
// as many at once as asked (one worker each), or one design with each candidate's grid split by
// rows across n workers while the page replays the sequential search in the core's
// DesignSession (the same answer, bit for bit). A run is a list of jobs, one per design:
//   { law, spec, points: [[evaluations, best]], done, total, state: 'waiting' | 'running' |
//     'done' | 'failed', answer, error, ms }
// and reports through `onProgress(run)` while it runs and `onEnd(run, ms)` once every job is
// done or failed; `cancel()` ends its workers. The panel (design.js) draws what it reports.
import { DesignSession } from './pkg/sepa.js';
import { lease } from './pool.js';

let sessions = 0; // ids of the split designs' sessions, one per run (a worker parses each once)

/** The cells of a design's grid and of its verification grid (64 points per axis of more than one). */
export function gridCells(spec) {
  const fine = [spec.d0.count, spec.steps.count].map((n) => (n > 1 ? 64 : 1));
  return { cells: spec.d0.count * spec.steps.count, verify: fine[0] * fine[1], fine };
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
    this.cleanups = []; // what the run frees when it ends, however it ends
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

  /** The run's end: its workers back to the pool (`end`: ended), what it holds freed. */
  close({ end }) {
    this.over = true;
    for (const w of [...this.leases]) this.give(w, { end });
    for (const f of this.cleanups.splice(0)) f();
  }

  /** Calls onEnd once every job is done or failed. */
  settle() {
    if (this.over || !this.jobs.every((j) => j.state === 'done' || j.state === 'failed')) return;
    // A worker still computing (a split design's other part, after one failed) is ended.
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

/**
 * One design of `law` with each candidate's grid split by rows across `parts` workers: the page
 * asks its DesignSession (the spec and the grids so far, kept in wasm; it replays the search
 * with them) for the next grid, the workers compute its rows, and their parts go back to the
 * session, which merges them. Returns the run (one job).
 */
export function runSplit(law, spec, parts, handlers) {
  const run = new Run([{ law, spec }], handlers);
  const [job] = run.jobs;
  job.state = 'running';
  let session;
  try {
    session = new DesignSession(spec);
  } catch (e) {
    run.fail(job, e.message);
    queueMicrotask(() => run.settle());
    return run;
  }
  run.cleanups.push(() => session.free());
  const id = ++sessions;
  const workers = Array.from({ length: parts }, () => run.take());
  let drawn = 0;
  const end = (error) => {
    if (run.over) return;
    if (error) run.fail(job, error);
    run.settle();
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
      run.succeed(job, next.answer, run.elapsed());
      end();
      return;
    }
    if (next.need === 'search') {
      job.done = next.evaluations;
      if (next.best != null) job.points.push([next.evaluations, next.best]);
      const now = performance.now();
      if (now - drawn > 50) {
        drawn = now;
        run.onProgress(run);
      }
    }
    const verify = next.need === 'verify';
    Promise.all(workers.map((w, k) => w.request({ kind: 'part', session: id, spec, x: next.x, rows: { start: k, stride: parts }, verify })))
      .then((replies) => {
        if (run.over) return;
        try {
          session.supply(replies.map((r) => r.grid));
        } catch (e) {
          end(e.message);
          return;
        }
        ask();
      }, (e) => {
        if (!e.cancelled) end(e.message);
      });
  };
  run.onProgress(run);
  ask();
  return run;
}
