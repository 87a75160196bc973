// The page's redraw as CPU time, which a shared machine's load inflates far less than wall time:
// the default and the heaviest view (serial, both laws, 20 steps; optionally CONTENDERS of them
// passed to Playground.compute directly), REDRAWS updates each, in headless Chromium on Linux.
// One update is the page's own update() (Kp 1 alternating 9 / 9.5: compute, every chart, the
// table), then one pixel read back from every chart canvas, which makes the browser raster what
// was drawn (otherwise deferred to the paint). Reported per update: the renderer processes' CPU
// time (utime + stime from /proc, summed over Chromium's processes: every descendant of this Node process)
// and the wall time, medians over ROUNDS rounds; and the wall time of update() alone (compute +
// draw, what #status's data-draw-ms and data-compute-ms add up to) and of the raster. The map's
// "Follow changes" is turned off first: its workers would recompute the map after every update.
//
//   source scripts/tools.sh && build_www
//   node benches/frame_cpu.mjs [REDRAWS] [DPR] [ROUNDS]     → one JSON line per view
//   WWW=dir  serves another build of the page, to compare
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const require = createRequire(import.meta.url);
const { chromium } = require(require.resolve('playwright-core', { paths: [join(ROOT, 'node_modules')] }));
const { serve } = await import(join(ROOT, 'scripts', 'static-server.mjs'));
const { treeCpuMs, selfPid } = await import('./proc_cpu.mjs');

const REDRAWS = Number(process.argv[2] ?? 20);
const DPR = Number(process.argv[3] ?? 1);
const ROUNDS = Number(process.argv[4] ?? 3);
const STEPS = Array.from({ length: 20 }, (_, i) => (0.1 * (i + 1)).toFixed(1)).join(',');
// heaviest4: the heaviest view's page with four contenders (NPD, PD, PID, Seraji: 80 runs)
// passed to Playground.compute directly, then drawn by the page's drawAll.
const VIEWS = { default: '', heaviest: `?mode=serial&controller=both&steps=${STEPS}`, heaviest4: `?mode=serial&controller=both&steps=${STEPS}` };
const CONTENDERS = { heaviest4: [{ law: 'npd' }, { law: 'pd' }, { law: 'pid' }, { law: 'seraji' }] };
const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];
const median = (v) => [...v].sort((a, b) => a - b)[v.length >> 1];

const server = await serve(process.env.WWW ?? join(ROOT, 'www'), 0);
const base = `http://127.0.0.1:${server.address().port}/`;
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', args: ARGS });
const browserPid = selfPid(); // this Node process
try {
  const context = await browser.newContext({ viewport: { width: 1366, height: 768 }, deviceScaleFactor: DPR });
  const page = await context.newPage();
  const out = [];
  for (const [name, query] of Object.entries(VIEWS)) {
    await page.goto(base + query);
    await page.waitForFunction(() => document.getElementById('status').dataset.computeMs !== undefined, null, { timeout: 60_000 });
    // The map follows every change in its workers by default: that is not the redraw, and it
    // would take the cores from it. Unfollow, then let a map already started finish.
    await page.evaluate(() => { document.getElementById('map-follow').checked = false; });
    await page.waitForFunction(() => /cells per contender|not drawn|not computed|failed|^$/.test(document.getElementById('map-status').textContent), null, { timeout: 120_000 });
    await page.waitForTimeout(500);
    const cpu = []; const wall = []; const update = []; const raster = [];
    for (let r = 0; r < ROUNDS; r += 1) {
      const c0 = treeCpuMs(browserPid);
      const t = await page.evaluate(async ([n, contenders]) => {
        const { update: pageUpdate } = await import('./view.js');
        const { drawAll } = await import('./plots.js');
        const { readForm } = await import('./form.js');
        const { spec } = await import('./state.js');
        const { page: context } = await import('./app.js');
        const { fillTable } = await import('./table.js');
        // With contenders: the page's update with the line-up added to its experiment.
        const update = contenders ? () => {
          fillTable(context.engine.compute({ ...spec(readForm().state), contenders }));
          drawAll();
        } : pageUpdate;
        const canvases = [...document.querySelectorAll('.plots canvas:not(.overlay)')];
        const field = document.getElementById('kp1');
        const u = []; const ra = [];
        const t0 = performance.now();
        for (let i = 0; i < n; i += 1) {
          field.value = i % 2 === 0 ? '9.5' : '9';
          const a = performance.now();
          update();
          const b = performance.now();
          for (const c of canvases) c.getContext('2d').getImageData(0, 0, 1, 1);
          ra.push(performance.now() - b);
          u.push(b - a);
        }
        const med = (v) => [...v].sort((x, y) => x - y)[v.length >> 1];
        return { wall: (performance.now() - t0) / n, update: med(u), raster: med(ra) };
      }, [REDRAWS, CONTENDERS[name] ?? null]);
      cpu.push((treeCpuMs(browserPid) - c0) / REDRAWS);
      wall.push(t.wall); update.push(t.update); raster.push(t.raster);
    }
    out.push({ view: name, dpr: DPR, redraws: REDRAWS, rounds: ROUNDS, cpuMsPerUpdate: median(cpu), wallMsPerUpdate: median(wall), updateMs: median(update), rasterMs: median(raster), cpuRounds: cpu });
  }
  for (const o of out) console.log(JSON.stringify(o));
} finally {
  await browser.close();
  await new Promise((ok) => server.close(ok));
}
