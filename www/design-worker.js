// The gain design's worker (design.js): a module worker with its own wasm instance running one
// design of SPEC §13, so its thousands of simulations never block the page. Cancelling is the
// page terminating this worker (no SharedArrayBuffer).
//   page → worker: { id, spec }
//   worker → page: { id, type: 'progress', done, total, best } (every 5 evaluations, best in s)
//                  | { id, type: 'done', answer, ms } | { id, type: 'error', message }
import init, { design } from './pkg/sepa.js';

const ready = init();

self.onmessage = async ({ data: { id, spec } }) => {
  try {
    await ready;
    const t0 = performance.now();
    const answer = design(spec, (done, total, best) => {
      self.postMessage({ id, type: 'progress', done, total, best });
      return true;
    });
    self.postMessage({ id, type: 'done', answer, ms: performance.now() - t0 });
  } catch (e) {
    self.postMessage({ id, type: 'error', message: e.message });
  }
};
