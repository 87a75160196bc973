// The arm's cost in the page (headless Chromium, the page's release wasm): one default run
// (target (1, 0.5), 1001 samples, NPD and PD) of the SEPA's parallel mode, of the arm, and of the
// arm with gravity left uncompensated, through the page's `simulate` export, and the page's own
// compute + draw of its default view in `parallel` and in `arm`.
//
//   source scripts/tools.sh && build_www     # the page's wasm, as served (www/pkg)
//   node benches/arm_page.mjs [ROUNDS] [REDRAWS]   → one JSON line on stdout
//
// Runs: ROUNDS rounds (default 7), each timing 40 runs of every case in turn (the cases
// interleaved, so the machine's load falls on each alike), after 20 runs of warm-up; reported
// per case: the median µs over every run. Views: REDRAWS edits (default 15) of Kp 1 (9 ↔ 9.5) in
// each mode, the page's data-compute-ms and data-draw-ms after each; reported: the medians.
import { join } from 'node:path';
import { ROOT, firstPlot, launch, median, serve, unfollowMap } from './page_harness.mjs';

const ROUNDS = Number(process.argv[2] ?? 7);
const REDRAWS = Number(process.argv[3] ?? 15);

const server = await serve(join(ROOT, 'www'), 0);
const base = `http://127.0.0.1:${server.address().port}/`;
const browser = await launch();
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  await page.goto(base);
  await firstPlot(page);
  await unfollowMap(page);
  const runs = await page.evaluate(async (rounds) => {
    const { simulate } = await import('./pkg/sepa_lite.js');
    const of = (mode, controller, extra = {}) => ({ mode, controller, target: [1, 0.5], ...extra });
    const cases = {};
    for (const law of ['npd', 'pd']) {
      cases[`parallel ${law}`] = of('parallel', law);
      cases[`arm ${law}`] = of('arm', law);
      cases[`arm ${law}, G not compensated`] = of('arm', law, { gravityCompensation: false });
    }
    const times = Object.fromEntries(Object.keys(cases).map((k) => [k, []]));
    let sink = 0;
    for (const s of Object.values(cases)) for (let i = 0; i < 20; i += 1) sink += simulate(s).q[0][1];
    for (let r = 0; r < rounds; r += 1) {
      for (const [name, s] of Object.entries(cases)) {
        for (let i = 0; i < 40; i += 1) {
          const t0 = performance.now();
          sink += simulate(s).q[0][1];
          times[name].push(1000 * (performance.now() - t0));
        }
      }
    }
    const med = (v) => [...v].sort((a, b) => a - b)[v.length >> 1];
    return { us: Object.fromEntries(Object.entries(times).map(([k, v]) => [k, Math.round(med(v))])), sink };
  }, ROUNDS);
  const views = {};
  for (const mode of ['parallel', 'arm']) {
    await page.goto(`${base}?mode=${mode}`);
    await firstPlot(page);
    await unfollowMap(page);
    const compute = [];
    const draw = [];
    for (let i = 0; i < REDRAWS; i += 1) {
      await page.evaluate((v) => {
        delete document.getElementById('status').dataset.computeMs;
        const kp = document.getElementById('kp1');
        kp.value = String(v);
        kp.dispatchEvent(new Event('input', { bubbles: true }));
      }, i % 2 ? 9 : 9.5);
      await firstPlot(page);
      const d = await page.$eval('#status', (s) => ({ c: Number(s.dataset.computeMs), d: Number(s.dataset.drawMs) }));
      compute.push(d.c);
      draw.push(d.d);
    }
    views[mode] = { computeMs: median(compute), drawMs: median(draw) };
  }
  const parallel = (law) => runs.us[`parallel ${law}`];
  const ratios = Object.fromEntries(Object.entries(runs.us).map(([k, v]) => [k, +(v / parallel(k.split(' ')[1].replace(',', ''))).toFixed(2)]));
  console.log(JSON.stringify({ rounds: ROUNDS, usPerRun: runs.us, timesParallel: ratios, views }));
} finally {
  await browser.close();
  server.close();
}
