// The page's module worker (pool.js): its own wasm instance of the page's compiled module
// (worker-wasm.js), so thousands of simulations never block the page. One request at a time,
// each answered with its `seq`; a core error is an `error` reply and the worker stays usable.
// No SharedArrayBuffer: cancelling is the page terminating the worker.
//
//   { seq, kind: 'sweep', spec }       the uniformity map's rows (SPEC §13's cells)
//       → { seq, type: 'progress', done, total }   four times a second at most
//       → { seq, type: 'done', result, ms }        its Float64Arrays transferred
//   { seq, kind: 'design', spec }      a whole gain design (SPEC §13)
//       → { seq, type: 'progress', done, total, best }   every 5 evaluations (best in s)
//       → { seq, type: 'done', answer, ms }
//   any of them → { seq, type: 'error', message }
import { design, sweep } from './pkg/sepa.js';
import { wasmReady } from './worker-wasm.js';

/** Four progress updates a second: each repaints the page's progress on the cores the work uses. */
const PROGRESS_MS = 250;

function runSweep(seq, spec) {
  let shown = 0;
  const t0 = performance.now();
  const result = sweep(spec, (done, total) => {
    const now = performance.now();
    if (now - shown > PROGRESS_MS || done === total) {
      shown = now;
      self.postMessage({ seq, type: 'progress', done, total });
    }
    return true;
  });
  const ms = performance.now() - t0;
  const buffers = [result.d0, result.steps, result.yAxis.values,
    ...result.maps.flatMap((m) => [m.overshootPct, m.settlingTime, m.peakTorque, m.extraCrossings])].map((a) => a.buffer);
  self.postMessage({ seq, type: 'done', result, ms }, buffers);
}

function runDesign(seq, spec) {
  const t0 = performance.now();
  const answer = design(spec, (done, total, best) => {
    self.postMessage({ seq, type: 'progress', done, total, best });
    return true;
  });
  self.postMessage({ seq, type: 'done', answer, ms: performance.now() - t0 });
}

self.onmessage = async ({ data }) => {
  const { seq } = data;
  try {
    await wasmReady;
    if (data.kind === 'sweep') runSweep(seq, data.spec);
    else if (data.kind === 'design') runDesign(seq, data.spec);
    else throw new Error(`unknown request kind “${data.kind}”`);
  } catch (e) {
    self.postMessage({ seq, type: 'error', message: e.message });
  }
};
