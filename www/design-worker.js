// The gain design's worker (design.js): a module worker with its own wasm instance, so a design's
// thousands of simulations never block the page. Cancelling is the page terminating the worker
// (no SharedArrayBuffer). Two kinds of work:
//   a whole design (SPEC §13), for "Design every law" (one law per worker):
//     page → worker: { id, kind: 'design', spec }
//     worker → page: { id, type: 'progress', done, total, best } (every 5 evaluations, best in s)
//                    | { id, type: 'done', answer, ms } | { id, type: 'error', message }
//   a part of one candidate's grid, for one design split across workers (the page replays the
//   search in its DesignSession and merges the parts; this worker parses the spec once, into
//   its own session):
//     page → worker: { id, kind: 'part', seq, spec, x, rows: { start, stride }, verify }
//     worker → page: { id, type: 'part', seq, grid } | { id, type: 'error', message }
import { DesignSession, design } from './pkg/sepa.js';
import { wasmReady as ready } from './worker-wasm.js';

/** The session of the design whose parts this worker computes (its spec parsed once). */
let parts = { id: null, session: null };

self.onmessage = async ({ data }) => {
  const { id } = data;
  try {
    await ready;
    if (data.kind === 'part') {
      if (parts.id !== id) {
        parts.session?.free();
        parts = { id, session: new DesignSession(data.spec) };
      }
      const grid = parts.session.part(Float64Array.from(data.x), data.rows, data.verify);
      self.postMessage({ id, type: 'part', seq: data.seq, grid });
      return;
    }
    const t0 = performance.now();
    const answer = design(data.spec, (done, total, best) => {
      self.postMessage({ id, type: 'progress', done, total, best });
      return true;
    });
    self.postMessage({ id, type: 'done', answer, ms: performance.now() - t0 });
  } catch (e) {
    self.postMessage({ id, type: 'error', message: e.message });
  }
};
