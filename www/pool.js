// The page's workers: one pool of module workers (worker.js), each started with the page's
// compiled wasm (wasm.js's withWasm, so no worker fetches or compiles it again), shared by the
// uniformity map and the gain design. A job leases a worker, sends it requests one at a time and
// hands it back when done, so the next job (a map after a design, a design after a map) starts
// on a warm worker; cancelling ends the leased workers (a busy wasm call cannot be interrupted)
// and the pool starts fresh ones when next asked.
//
//   lease()                 a worker for a job: an idle one, else a new one
//   lease.request(message, { onProgress, transfer })
//                           sends `message` (the worker's protocol: worker.js) and resolves with
//                           its `done` reply; its `progress` replies go to onProgress; an `error`
//                           reply rejects with the core's message (the worker stays usable)
//   lease.release()         back to the pool, idle (or ended, beyond the idle cap)
//   lease.end()             ends the worker: what Cancel does; a pending request rejects with
//                           an error whose `cancelled` is true
import { withWasm } from './wasm.js';

/** Most idle workers kept (each holds a wasm instance and its memory). */
const IDLE_MAX = Math.max(2, Math.min(navigator.hardwareConcurrency || 2, 8));

const idle = [];
let started = 0; // workers started since the page loaded (for tests and measurements)

/** How many workers the pool has started, and how many wait idle. */
export function poolStats() {
  return { started, idle: idle.length };
}

/** A worker leased for one job. */
class Lease {
  constructor(worker) {
    this.worker = worker;
    this.seq = 0;
    this.pending = null; // { seq, resolve, reject, onProgress }
    this.ended = false;
    worker.onmessage = ({ data }) => this.receive(data);
    worker.onerror = (e) => {
      e.preventDefault();
      // A worker whose script failed is not reused.
      this.fail(new Error(`the worker failed: ${e.message}`));
      this.end();
    };
  }

  /** Sends `message` and resolves with the worker's `done` reply (one request at a time). */
  request(message, { onProgress = null, transfer = [] } = {}) {
    if (this.ended) return Promise.reject(cancelled());
    if (this.pending) return Promise.reject(new Error('a leased worker takes one request at a time'));
    const seq = ++this.seq;
    return new Promise((resolve, reject) => {
      this.pending = { seq, resolve, reject, onProgress };
      this.worker.postMessage({ ...message, seq }, transfer);
    });
  }

  receive(data) {
    const p = this.pending;
    if (!p || data.seq !== p.seq) return; // a reply to a request given up on
    if (data.type === 'progress') {
      p.onProgress?.(data);
      return;
    }
    this.pending = null;
    if (data.type === 'done') p.resolve(data);
    else p.reject(new Error(data.message));
  }

  fail(error) {
    const p = this.pending;
    this.pending = null;
    p?.reject(error);
  }

  /** Hands the worker back to the pool, idle for the next job (a pending request is given up). */
  release() {
    if (this.ended) return;
    this.ended = true;
    if (this.pending) {
      // Still computing: not reusable until it ends, so it ends now.
      this.fail(cancelled());
      this.worker.terminate();
      return;
    }
    this.worker.onmessage = null;
    this.worker.onerror = null;
    if (idle.length < IDLE_MAX) idle.push(this.worker);
    else this.worker.terminate();
  }

  /** Ends the worker (Cancel): a pending request rejects as cancelled. */
  end() {
    if (this.ended && !this.pending) return;
    this.ended = true;
    this.fail(cancelled());
    this.worker.terminate();
  }
}

function cancelled() {
  return Object.assign(new Error('cancelled'), { cancelled: true });
}

/** A worker for a job: an idle one of the pool, else a new one with the page's wasm. */
export function lease() {
  const worker = idle.pop();
  if (worker) return new Lease(worker);
  started += 1;
  // The literal URL: scripts/bundle.mjs finds the page's workers by it.
  return new Lease(withWasm(new Worker('./worker.js', { type: 'module' })));
}
