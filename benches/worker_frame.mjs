// Would drawing in workers bring the heaviest view's edit within one frame? The heaviest view
// (serial, NPD and PD, 20 steps) at 1400 × 1000 in headless Chromium, its four charts on screen
// (robot, joint angles, motor torques, phase planes: those www/plots.js draws with an edit) moved
// onto OffscreenCanvases in WORKERS workers (round robin), each worker with its own wasm
// instance computing the whole view (Playground.compute) and drawing its charts
// (benches/worker_frame_worker.js). Each edit of Kp 1 (9.5, 9, … as benches/browser.mjs; the
// page's own update does not run) is posted to every worker; input → pixels runs from the input
// event to the first task after the page's next frame once the last worker has drawn (its
// canvases' frame committed), as browser.mjs times the page's own update.
// One worker and two (this machine's cores), interleaved over ROUNDS rounds of REDRAWS edits,
// each round in a fresh page; medians of the rounds' medians (and of their 95th percentiles).
//
//   source scripts/tools.sh && build_www
//   node benches/worker_frame.mjs [REDRAWS] [ROUNDS] [DPR]     → one JSON line per worker count
import { cpSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { HEAVY, ROOT, firstPlot, launch, median, p95, serve, unfollowMap } from './page_harness.mjs';

const REDRAWS = Number(process.argv[2] ?? 25);
const ROUNDS = Number(process.argv[3] ?? 3);
const DPR = Number(process.argv[4] ?? 1);
const CHARTS = ['robot', 'response', 'torque', 'phase'];

// The page as served, with the worker beside it (a module worker must be of the page's origin).
const dir = mkdtempSync(join(tmpdir(), 'worker-frame-'));
cpSync(process.env.WWW ?? join(ROOT, 'www'), dir, { recursive: true });
cpSync(join(ROOT, 'benches', 'worker_frame_worker.js'), join(dir, 'worker_frame_worker.js'));
const server = await serve(dir, 0);
const browser = await launch();
try {
  const byWorkers = {}; // worker count → each round's frames
  for (let round = 0; round < ROUNDS; round += 1) {
    for (const workers of [1, 2]) {
      const context = await browser.newContext({ viewport: { width: 1400, height: 1000 }, deviceScaleFactor: DPR });
      const page = await context.newPage();
      const problems = [];
      page.on('pageerror', (e) => problems.push(e.message));
      await page.goto(`http://127.0.0.1:${server.address().port}/${HEAVY}`);
      await firstPlot(page);
      await unfollowMap(page);
      await page.evaluate(async ([charts, workers, dpr]) => {
        const { spec } = await import('./state.js');
        const { page: context } = await import('./app.js');
        const pool = Array.from({ length: workers }, () => new Worker('./worker_frame_worker.js', { type: 'module' }));
        // Each chart's canvas hidden (the page then leaves it alone) behind one of the same
        // size whose drawing is a worker's.
        const moved = charts.map((name) => {
          const old = document.getElementById(name);
          const canvas = document.createElement('canvas');
          canvas.width = old.width;
          canvas.height = old.height;
          canvas.style.width = `${old.clientWidth}px`;
          canvas.style.height = `${old.clientHeight}px`;
          old.after(canvas);
          old.style.display = 'none';
          return { name, canvas: canvas.transferControlToOffscreen() };
        });
        await Promise.all(pool.map((worker, w) => new Promise((ok) => {
          const mine = moved.filter((_, i) => i % workers === w); // round robin
          worker.onmessage = ok;
          worker.postMessage({ charts: mine }, mine.map((c) => c.canvas));
        })));
        const base = spec(context.shown());
        const field = document.getElementById('kp1');
        window.workerFrames = [];
        field.addEventListener('input', (e) => {
          e.stopImmediatePropagation();
          const from = e.timeStamp;
          const s = { ...base, kp: [Number(field.value), base.kp[1]] };
          const replies = [];
          for (const worker of pool) {
            worker.onmessage = ({ data }) => {
              replies.push(data);
              if (replies.length < pool.length) return;
              // As browser.mjs: the first task after the page's frame that follows the last
              // worker's frame, in the page's clock.
              requestAnimationFrame(() => setTimeout(() => window.workerFrames.push({
                pixelsMs: performance.now() - from,
                computeMs: Math.max(...replies.map((r) => r.computeMs)),
                drawMs: Math.max(...replies.map((r) => r.drawMs)),
              }), 0));
            };
            worker.postMessage({ spec: s, dpr });
          }
        }, { capture: true });
      }, [CHARTS, workers, DPR]);
      for (let i = 0; i < REDRAWS + 3; i += 1) { // the first 3: the workers' warm-up
        await page.fill('#kp1', i % 2 === 0 ? '9.5' : '9');
        await page.waitForFunction((n) => window.workerFrames.length > n, i);
      }
      const frames = (await page.evaluate(() => window.workerFrames)).slice(3);
      if (problems.length) throw new Error(`page errors: ${problems.join('; ')}`);
      (byWorkers[workers] ??= []).push(frames);
      await context.close();
    }
  }
  for (const [workers, rounds] of Object.entries(byWorkers)) {
    const of = (key) => rounds.map((frames) => median(frames.map((f) => f[key])));
    console.log(JSON.stringify({
      workers: Number(workers), charts: CHARTS, dpr: DPR, redraws: REDRAWS, rounds: ROUNDS,
      medianInputToPixelsMs: median(of('pixelsMs')), p95InputToPixelsMs: median(rounds.map((f) => p95(f.map((x) => x.pixelsMs)))),
      medianComputeMs: median(of('computeMs')), medianDrawMs: median(of('drawMs')),
      roundsInputToPixelsMs: of('pixelsMs'),
    }));
  }
} finally {
  await browser.close();
  await new Promise((ok) => server.close(ok));
  rmSync(dir, { recursive: true, force: true });
}
