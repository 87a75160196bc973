// The uniformity map's worker: a module worker with its own wasm instance, so a sweep of
// thousands of simulations never blocks the page. No SharedArrayBuffer: cancelling is the page
// terminating this worker.
//   page → worker: { id, spec }
//   worker → page: { id, type: 'progress', done, total } | { id, type: 'done', result, ms }
//                  | { id, type: 'error', message }
import { sweep } from './pkg/sepa.js';
import { wasmReady as ready } from './worker-wasm.js';

self.onmessage = async ({ data: { id, spec } }) => {
  let shown = 0;
  try {
    await ready;
    const t0 = performance.now();
    const result = sweep(spec, (done, total) => {
      const now = performance.now();
      // Four updates a second: each repaints the page's progress bar on the cores the map uses
      // (30 ms updates cost the two-worker 128 × 128 map about 10 %).
      if (now - shown > 250 || done === total) {
        shown = now;
        self.postMessage({ id, type: 'progress', done, total });
      }
      return true;
    });
    const ms = performance.now() - t0;
    const buffers = [result.d0, result.steps, result.yAxis.values, ...result.maps.flatMap((m) => [m.overshootPct, m.settlingTime, m.peakTorque, m.extraCrossings])]
      .map((a) => a.buffer);
    self.postMessage({ id, type: 'done', result, ms }, buffers);
  } catch (e) {
    self.postMessage({ id, type: 'error', message: e.message });
  }
};
