// Where a redraw's time goes, per chart, in headless Chromium: each chart of a view drawn N times
// by the page's own Playground.draw; the canvas 2D calls counted and timed by kind (text, path
// building, strokes, fills, clears, state), the rest of a draw's time being the core (wasm:
// layout, decimation, plotters). The last column forces the canvas to raster (getImageData of one
// pixel), which the browser otherwise defers to the frame's paint.
//
//   source scripts/tools.sh && build_www
//   node benches/profile_draw.mjs [QUERY] [DPR] [N]    → a table per chart on stdout
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const require = createRequire(import.meta.url);
const { chromium } = require(require.resolve('playwright-core', { paths: [join(ROOT, 'node_modules')] }));
const { serve } = await import(join(ROOT, 'scripts', 'static-server.mjs'));

const HEAVY = `?mode=serial&controller=both&steps=${Array.from({ length: 20 }, (_, i) => (0.1 * (i + 1)).toFixed(1)).join(',')}`;
const QUERY = process.argv[2] === 'heavy' ? HEAVY : (process.argv[2] ?? HEAVY);
const DPR = Number(process.argv[3] ?? 1);
const N = Number(process.argv[4] ?? 15);
const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];

const server = await serve(process.env.WWW ?? join(ROOT, 'www'), 0);
const base = `http://127.0.0.1:${server.address().port}/`;
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', args: ARGS });
try {
  const context = await browser.newContext({ viewport: { width: 1366, height: 768 }, deviceScaleFactor: DPR });
  const page = await context.newPage();
  await page.goto(base + QUERY);
  await page.waitForFunction(() => document.getElementById('status').dataset.computeMs !== undefined, null, { timeout: 60_000 });
  const out = await page.evaluate(async (n) => {
    const { CHARTS } = await import('./state.js');
    const { page: context } = await import('./app.js');
    const { sizeCanvas } = await import('./dom.js');
    const kinds = {
      fillText: 'text', measureText: 'text', font: 'text', textAlign: 'text', textBaseline: 'text',
      moveTo: 'path', lineTo: 'path', beginPath: 'path', closePath: 'path', arc: 'path',
      stroke: 'stroke', strokeRect: 'stroke', fill: 'fill', fillRect: 'fill',
      clearRect: 'clear', save: 'state', restore: 'state', translate: 'state', rotate: 'state',
      setLineDash: 'state', strokeStyle: 'state', fillStyle: 'state', lineWidth: 'state',
    };
    const P = CanvasRenderingContext2D.prototype;
    const acc = {};
    const count = {};
    for (const [name, kind] of Object.entries(kinds)) {
      const d = Object.getOwnPropertyDescriptor(P, name);
      if (!d) continue;
      const wrap = (f) => function (...a) { const t = performance.now(); try { return f.apply(this, a); } finally { acc[kind] = (acc[kind] ?? 0) + performance.now() - t; count[name] = (count[name] ?? 0) + 1; } };
      if (typeof d.value === 'function') Object.defineProperty(P, name, { ...d, value: wrap(d.value) });
      else if (d.set) Object.defineProperty(P, name, { ...d, set: wrap(d.set) });
    }
    const rows = [];
    for (const name of [...CHARTS, 'robot']) {
      const canvas = document.getElementById(name);
      const dpr = sizeCanvas(canvas);
      const totals = []; const raster = [];
      for (const k of Object.keys(acc)) delete acc[k];
      for (const k of Object.keys(count)) delete count[k];
      for (let i = 0; i < n; i += 1) {
        const t0 = performance.now();
        if (name === 'robot') context.engine.drawRobot(canvas, dpr, 'npd'); else context.engine.draw(name, canvas, dpr);
        const t1 = performance.now();
        canvas.getContext('2d').getImageData(0, 0, 1, 1);
        raster.push(performance.now() - t1);
        totals.push(t1 - t0);
      }
      const med = (v) => [...v].sort((a, b) => a - b)[v.length >> 1];
      const per = Object.fromEntries(Object.entries(acc).map(([k, v]) => [k, +(v / n).toFixed(2)]));
      const calls = Object.fromEntries(Object.entries(count).map(([k, v]) => [k, Math.round(v / n)]));
      rows.push({ name, size: `${canvas.width}x${canvas.height}`, drawMs: +med(totals).toFixed(2), rasterMs: +med(raster).toFixed(2), canvasMs: per, calls });
    }
    return rows;
  }, N);
  for (const r of out) console.log(JSON.stringify(r));
} finally {
  await browser.close();
  await new Promise((ok) => server.close(ok));
}
