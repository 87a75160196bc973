// benches/worker_frame.mjs's worker: its own wasm instance and Playground; it computes the whole
// view it is sent and draws the charts whose OffscreenCanvases it was given, then reports when
// the task after that draw runs (the canvases' frame is committed by then).
import init, { Playground } from './pkg/sepa.js';

const charts = []; // { name, canvas }
let playground = null;
const ready = init().then(() => { playground = new Playground(); });

self.onmessage = async ({ data }) => {
  await ready;
  if (data.charts) {
    charts.push(...data.charts);
    self.postMessage({ ready: true });
    return;
  }
  const t0 = performance.now();
  playground.compute(data.spec);
  const t1 = performance.now();
  for (const { name, canvas } of charts) {
    if (name === 'robot') playground.drawRobot(canvas, data.dpr, 0, false);
    else playground.draw(name, canvas, data.dpr, false);
  }
  const t2 = performance.now();
  setTimeout(() => self.postMessage({ computeMs: t1 - t0, drawMs: t2 - t1 }), 0);
};
