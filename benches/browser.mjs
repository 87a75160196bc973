// The page in headless Chromium: time to the first plot, and the compute + draw time (median and
// 95th percentile) of the default view (parallel, NPD and PD, steps 0.25…2 rad, every chart) and of
// the heaviest (serial, NPD and PD, 20 steps 0.1…2 rad) over repeated redraws.
//
//   source scripts/tools.sh && build_www     # the page's wasm, as served (www/pkg)
//   node benches/browser.mjs [REDRAWS] [DPR] [MAPS] [MAP_N]   → one JSON line on stdout
//   VIEWPORT=1366x768 … opens another window size (default 1400x1000)
//   THROTTLE=1600 … a network of 1600 kbit/s down with 150 ms of latency (Chromium's emulation;
//     the bench's server sends files uncompressed), for the first plot over a slow link
//
// Each redraw changes an input (Kp 1 alternates between 9 and 9.5), which runs the page's own
// update path: Playground.compute (all runs of the view), then drawing every chart and the table.
// The page reports the two parts in #status's data-compute-ms and data-draw-ms after each update;
// this script clears data-compute-ms before each change and waits for it to come back. It also
// times input → pixels: from the input event to the first task after the frame that drew the
// update, i.e. with the browser's raster of the canvases (deferred to the paint) included.
// Each view also reports its frame's floor (`floor`: the same edits with less and less of the
// update, see floor() below), which bounds what any update could reach on this machine.
//
// Then it times the uniformity map at MAP_N × MAP_N cells (default 64, the page's default; PD and
// NPD: 2·MAP_N² simulations), MAPS times (default 5) on one worker and MAPS times on the page's
// default, one worker per core (navigator.hardwareConcurrency), interleaved: it clears
// #map-status's data-ms, presses "Compute map" and reads back the page's time from starting the
// workers to the merged result (data-ms: workers started, their wasm compiled and instantiated,
// every sweep() call, the messages), each worker's own sweep() time (data-sweep-ms), and its own
// time from the click to the map drawn.
import { join } from 'node:path';
import { HEAVY, ROOT, firstPlot, launch, median, p95, serve, unfollowMap } from './page_harness.mjs';

const REDRAWS = Number(process.argv[2] ?? 25);
const DPR = Number(process.argv[3] ?? 2);
const MAPS = Number(process.argv[4] ?? 5);
const MAP_N = Number(process.argv[5] ?? 64);

const server = await serve(process.env.WWW ?? join(ROOT, 'www'), 0); // WWW: another build of the page, to compare
const base = `http://127.0.0.1:${server.address().port}/`;
const browser = await launch();
try {
  // VIEWPORT=WxH: another window (default 1400x1000); the charts on screen are drawn with an edit.
  const [width, height] = (process.env.VIEWPORT ?? '1400x1000').split('x').map(Number);
  const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor: DPR });
  const page = await context.newPage();
  if (process.env.THROTTLE) {
    const kbps = Number(process.env.THROTTLE);
    const cdp = await context.newCDPSession(page);
    await cdp.send('Network.emulateNetworkConditions', {
      offline: false, latency: 150, downloadThroughput: (kbps * 1000) / 8, uploadThroughput: (kbps * 1000) / 8,
    });
  }
  const problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') problems.push(m.text()); });
  const status = () => page.$eval('#status', (s) => ({ text: s.textContent, compute: +s.dataset.computeMs, draw: +s.dataset.drawMs }));

  /** Opens the view of `query`; REDRAWS changes of Kp 1 (9.5, 9, …), each timed by the page. */
  async function redraws(query) {
    const t0 = performance.now();
    await page.goto(base + query);
    await firstPlot(page);
    const firstPlotMs = performance.now() - t0;
    const first = await status();
    await unfollowMap(page);
    // Input → pixels: from the input event to the first task after the frame that paints the
    // update (that frame's paint rasters the charts' canvases), kept in #status's
    // data-pixels-ms. The update runs in a task of its own or, in a burst, in an animation frame
    // callback (www/view.js schedule): a timeout set in a frame callback runs after that frame's
    // paint; one set in any other task must wait for the next frame first (afterPaint).
    await page.evaluate(async () => {
      const { afterCompute } = await import('./view.js');
      const raf = window.requestAnimationFrame.bind(window);
      let inFrame = 0;
      window.requestAnimationFrame = (callback) => raf((t) => {
        inFrame += 1;
        try { callback(t); } finally { inFrame -= 1; }
      });
      window.afterPaint = (f) => (inFrame ? setTimeout(f, 0) : raf(() => setTimeout(f, 0)));
      const s = document.getElementById('status');
      let input = null;
      document.getElementById('kp1').addEventListener('input', (e) => { input = e.timeStamp; });
      afterCompute(() => {
        if (input === null) return;
        const from = input;
        input = null;
        window.afterPaint(() => { s.dataset.pixelsMs = (performance.now() - from).toFixed(3); });
      });
    });
    const compute = [];
    const draw = [];
    const total = [];
    const roundTrip = [];
    const pixels = [];
    for (let i = 0; i < REDRAWS; i += 1) {
      await page.$eval('#status', (s) => { delete s.dataset.computeMs; delete s.dataset.pixelsMs; });
      const r0 = performance.now();
      await page.fill('#kp1', i % 2 === 0 ? '9.5' : '9');
      await page.waitForFunction(() => document.getElementById('status').dataset.pixelsMs !== undefined);
      pixels.push(await page.$eval('#status', (s) => +s.dataset.pixelsMs));
      roundTrip.push(performance.now() - r0);
      const s = await status();
      if (!/^Computed:/.test(s.text) || /not drawn/.test(s.text)) throw new Error(`redraw ${i}: ${s.text}`);
      compute.push(s.compute);
      draw.push(s.draw);
      total.push(s.compute + s.draw);
    }
    return {
      view: first.text.replace(/^Computed: /, ''), firstPlotMs, firstComputeMs: first.compute, firstDrawMs: first.draw,
      floor: await floor(),
      medianComputeMs: median(compute), medianDrawMs: median(draw), p95DrawMs: p95(draw),
      medianTotalMs: median(total), p95TotalMs: p95(total), minTotalMs: Math.min(...total),
      medianRoundTripMs: median(roundTrip), medianInputToPixelsMs: median(pixels), p95InputToPixelsMs: p95(pixels),
    };
  }

  /**
   * The frame's floor on this view: input → pixels, timed as above (to the first task after the
   * frame that follows the input event's task), of REDRAWS edits of Kp 1
   * whose update is replaced by less and less of it (the page's own listeners do not run):
   * `field` the field's new value alone; `status` and the status line's text; `canvases` and a
   * rectangle on every chart an edit draws (those near the viewport), which the browser then
   * rasters; `compute` and the view's Playground.compute, not drawn. What the page's update
   * (medianInputToPixelsMs) takes beyond `compute` is its drawing and what follows it.
   */
  async function floor() {
    const out = {};
    for (const kind of ['field', 'status', 'canvases', 'compute']) {
      await page.evaluate(async (kind) => {
        const { spec } = await import('./state.js');
        const { page: context } = await import('./app.js');
        const field = document.getElementById('kp1');
        const s = document.getElementById('status');
        // The charts an edit draws: those within plots.js's NEAR (50 px) of the viewport.
        const near = (c) => { const r = c.getBoundingClientRect(); return r.bottom > -50 && r.top < innerHeight + 50; };
        const drawn = [...document.querySelectorAll('.plots canvas')].filter((c) => !c.classList.contains('overlay') && near(c));
        field.dataset.floorMs = '';
        field.onfloor?.abort();
        field.onfloor = new AbortController();
        field.addEventListener('input', (e) => {
          e.stopImmediatePropagation();
          const n = field.dataset.floorMs.split(',').filter(Boolean).length;
          if (kind !== 'field') s.textContent = `floor ${kind} ${n}`;
          if (kind === 'canvases' || kind === 'compute') {
            for (const c of drawn) {
              const g = c.getContext('2d');
              g.fillStyle = n % 2 ? '#d62728' : '#1f77b4';
              g.fillRect(10, 10, 100, 100);
            }
          }
          if (kind === 'compute') context.engine.compute(spec(context.shown()));
          window.afterPaint(() => { field.dataset.floorMs += `,${(performance.now() - e.timeStamp).toFixed(3)}`; });
        }, { capture: true, signal: field.onfloor.signal });
      }, kind);
      const ms = [];
      for (let i = 0; i < REDRAWS; i += 1) {
        await page.fill('#kp1', i % 2 === 0 ? '9.5' : '9');
        await page.waitForFunction((n) => document.getElementById('kp1').dataset.floorMs.split(',').filter(Boolean).length > n, i);
      }
      ms.push(...(await page.$eval('#kp1', (f) => f.dataset.floorMs.split(',').filter(Boolean).map(Number))));
      out[kind] = { medianInputToPixelsMs: median(ms), p95InputToPixelsMs: p95(ms) };
    }
    await page.evaluate(() => document.getElementById('kp1').onfloor.abort());
    return out;
  }

  const heavy = await redraws(HEAVY);
  const light = await redraws('');

  // The map, on the default view: one worker and one per core in turn. A press of "Compute
  // map" clears the timer that "Follow changes" may have armed and ends any map in flight, so
  // each press times one whole map.
  if (MAPS) await page.evaluate((n) => {
    const select = document.getElementById('map-resolution');
    if (![...select.options].some((o) => o.value === String(n))) select.add(new Option(`${n} × ${n}`, String(n)));
    select.value = String(n);
  }, MAP_N);
  const cores = await page.evaluate(() => navigator.hardwareConcurrency || 1);
  const runs = { 1: [], [cores]: [] };
  for (let i = 0; i < MAPS; i += 1) {
    for (const workers of Object.keys(runs).map(Number)) {
      await page.evaluate(async (n) => (await import('./map.js')).setMapWorkers(n), workers);
      await page.$eval('#map-status', (s) => { delete s.dataset.ms; });
      const m0 = performance.now();
      await page.click('#map-run');
      // Polled every 100 ms, not every frame: a poll per frame keeps the page's main thread busy on
      // the cores the map's workers use.
      await page.waitForFunction(() => document.getElementById('map-status').dataset.ms !== undefined, null, { timeout: 120_000, polling: 100 });
      const roundTripMs = performance.now() - m0;
      const m = await page.$eval('#map-status', (s) => ({ text: s.textContent, ms: +s.dataset.ms, sweep: s.dataset.sweepMs.split(',').map(Number), workers: +s.dataset.workers }));
      if (!/cells per contender/.test(m.text) || /not drawn/.test(m.text)) throw new Error(`map ${i}: ${m.text}`);
      if (m.workers !== Math.min(workers, MAP_N)) throw new Error(`map ${i}: ${m.workers} workers, asked ${workers}`);
      runs[workers].push({ ...m, roundTripMs });
    }
  }
  const simulations = 2 * MAP_N * MAP_N;
  const summary = (list) => {
    const ms = list.map((r) => r.ms);
    const sweepMs = list.map((r) => Math.max(...r.sweep));
    const workers = list[0].workers;
    return {
      workers, medianMapMs: median(ms), minMapMs: Math.min(...ms), medianSweepMs: median(sweepMs),
      medianMapRoundTripMs: median(list.map((r) => r.roundTripMs)),
      cellsPerSecond: simulations / (median(ms) / 1000),
      cellsPerSecondPerWorker: simulations / workers / (median(list.map((r) => median(r.sweep))) / 1000),
    };
  };
  const one = MAPS ? summary(runs[1]) : null;
  const parallel = MAPS ? summary(runs[cores]) : {};
  if (problems.length) throw new Error(`page errors: ${problems.join('; ')}`);
  console.log(JSON.stringify({
    redraws: REDRAWS, dpr: DPR, ...light, heavy,
    maps: MAPS, mapN: MAP_N, mapSimulations: simulations, cores,
    medianMapMs: parallel.medianMapMs, minMapMs: parallel.minMapMs, medianMapRoundTripMs: parallel.medianMapRoundTripMs,
    mapOneWorker: one, mapParallel: parallel,
    chromium: browser.version(),
  }));
} finally {
  await browser.close();
  await new Promise((ok) => server.close(ok));
}
