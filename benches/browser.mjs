// The page in headless Chromium: time to the first plot, and the median compute + draw time of
// the default view (parallel, NPD and PD, steps 0.25…2 rad, every chart) over repeated redraws.
//
//   source scripts/tools.sh && build_www     # the page's wasm, as served (www/pkg)
//   node benches/browser.mjs [REDRAWS] [DPR] [MAPS]   → one JSON line on stdout
//
// Each redraw changes an input (Kp 1 alternates between 9 and 9.5), which runs the page's own
// update path: Playground.compute (all runs of the view), then drawing every chart and the table.
// The page reports the two parts in #status's data-compute-ms and data-draw-ms after each update;
// this script clears data-compute-ms before each change and waits for it to come back.
//
// Then it times the uniformity map at the page's default resolution (64 × 64 cells, PD and NPD:
// 8192 simulations in the page's worker), MAPS times (default 5): it clears #map-status's
// data-ms, presses "Compute map" and reads back the worker's own time of its sweep() call
// (data-ms), and its own time from the click to that result (worker start, the worker's wasm
// compiled and instantiated, both messages, the map drawn).
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const require = createRequire(import.meta.url);
// playwright-core from the repository's node_modules, else from the e2e suite's.
let chromium;
for (const from of [join(ROOT, 'node_modules'), join(ROOT, 'tests', 'e2e', 'node_modules')]) {
  try { ({ chromium } = require(require.resolve('playwright-core', { paths: [from] }))); break; } catch { /* next */ }
}
if (!chromium) throw new Error('playwright-core not found: npm ci (repository root) first');
const { serve } = await import(join(ROOT, 'scripts', 'static-server.mjs'));

const REDRAWS = Number(process.argv[2] ?? 25);
const DPR = Number(process.argv[3] ?? 2);
const MAPS = Number(process.argv[4] ?? 5);
const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];

const median = (v) => { const s = [...v].sort((a, b) => a - b); return s[s.length >> 1]; };

const server = await serve(join(ROOT, 'www'), 0);
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', args: ARGS });
try {
  const context = await browser.newContext({ viewport: { width: 1400, height: 1000 }, deviceScaleFactor: DPR });
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') problems.push(m.text()); });

  const t0 = performance.now();
  await page.goto(`http://127.0.0.1:${server.address().port}/`);
  await page.waitForFunction(() => document.getElementById('status').dataset.computeMs !== undefined, null, { timeout: 60_000 });
  const firstPlotMs = performance.now() - t0;
  const status = () => page.$eval('#status', (s) => ({ text: s.textContent, compute: +s.dataset.computeMs, draw: +s.dataset.drawMs }));
  const first = await status();

  const compute = [];
  const draw = [];
  const total = [];
  const roundTrip = [];
  for (let i = 0; i < REDRAWS; i += 1) {
    await page.$eval('#status', (s) => { delete s.dataset.computeMs; });
    const r0 = performance.now();
    await page.fill('#kp1', i % 2 === 0 ? '9.5' : '9');
    await page.waitForFunction(() => document.getElementById('status').dataset.computeMs !== undefined);
    roundTrip.push(performance.now() - r0);
    const s = await status();
    if (!/computed in/.test(s.text)) throw new Error(`redraw ${i}: ${s.text}`);
    compute.push(s.compute);
    draw.push(s.draw);
    total.push(s.compute + s.draw);
  }

  // The map. A press of "Compute map" clears the timer that "Follow changes" may have armed
  // and ends any map in flight, so each press times one whole map.
  const mapMs = [];
  const mapRoundTripMs = [];
  let mapCells = 0;
  for (let i = 0; i < MAPS; i += 1) {
    await page.$eval('#map-status', (s) => { delete s.dataset.ms; });
    const m0 = performance.now();
    await page.click('#map-run');
    await page.waitForFunction(() => document.getElementById('map-status').dataset.ms !== undefined, null, { timeout: 60_000 });
    mapRoundTripMs.push(performance.now() - m0);
    const m = await page.$eval('#map-status', (s) => ({ text: s.textContent, ms: +s.dataset.ms }));
    const cells = /(\d+) × (\d+) cells per law/.exec(m.text);
    if (!cells) throw new Error(`map ${i}: ${m.text}`);
    mapCells = 2 * Number(cells[1]) * Number(cells[2]);
    mapMs.push(m.ms);
  }
  if (problems.length) throw new Error(`page errors: ${problems.join('; ')}`);
  console.log(JSON.stringify({
    redraws: REDRAWS, dpr: DPR, view: first.text.split(':')[0],
    firstPlotMs, firstComputeMs: first.compute, firstDrawMs: first.draw,
    medianComputeMs: median(compute), medianDrawMs: median(draw), medianTotalMs: median(total),
    minTotalMs: Math.min(...total), medianRoundTripMs: median(roundTrip),
    maps: MAPS, mapSimulations: mapCells, medianMapMs: median(mapMs), minMapMs: Math.min(...mapMs),
    medianMapRoundTripMs: median(mapRoundTripMs),
    chromium: browser.version(),
  }));
} finally {
  await browser.close();
  await new Promise((ok) => server.close(ok));
}
