// <sepa-chart>'s first draw after page load (SPEC §19), in headless Chromium: a plain page with one
// element (the default view state, view=response, 800 × 450 CSS px at devicePixelRatio 1), timed
// from the navigation's start (performance.now()'s origin) to the element's first `sepa:drawn`
// event, that is: the module loaded, the wasm compiled and instantiated, the default experiment
// (NPD and PD, five steps) computed and the chart drawn. Two builds, interleaved per round:
//
//   www   the module from www/ with its imports and www/pkg/sepa_lite_bg.wasm (compiled while streamed);
//   dist  dist/sepa-element.js alone, the wasm inlined gzipped as base64 (node scripts/bundle-element.mjs).
//
// Each round opens a fresh browser context (no cache). Prints the median and the spread per build.
//   node benches/element_first_draw.mjs [ROUNDS=9]
import { copyFileSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { ROOT, launch, median, serve } from './page_harness.mjs';

const ROUNDS = Number(process.argv[2] ?? 9);
const PAGE = `<!doctype html><html lang="en"><meta charset="utf-8"><link rel="icon" href="data:,"><title>first draw</title>
<body style="margin: 0"><sepa-chart style="width: 800px; height: 450px"></sepa-chart>
<script type="module" src="sepa-element.js"></script></body></html>`;

/** The ms from navigation to the first draw of the page at `url`. */
async function firstDraw(browser, url) {
  const context = await browser.newContext({ viewport: { width: 1000, height: 700 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  await page.addInitScript(() => {
    document.addEventListener('sepa:drawn', () => { window.firstDraw ??= performance.now(); }, { capture: true });
  });
  await page.goto(url);
  await page.waitForFunction(() => window.firstDraw !== undefined, null, { timeout: 60_000 });
  const ms = await page.evaluate(() => window.firstDraw);
  await context.close();
  return ms;
}

const dist = mkdtempSync(join(tmpdir(), 'sepa-first-draw-'));
copyFileSync(join(ROOT, 'dist', 'sepa-element.js'), join(dist, 'sepa-element.js'));
writeFileSync(join(dist, 'index.html'), PAGE);
writeFileSync(join(ROOT, 'www', 'first-draw.bench.html'), PAGE);
const servers = { www: await serve(join(ROOT, 'www'), 0), dist: await serve(dist, 0) };
const urls = {
  www: `http://127.0.0.1:${servers.www.address().port}/first-draw.bench.html`,
  dist: `http://127.0.0.1:${servers.dist.address().port}/`,
};
const browser = await launch();
const times = { www: [], dist: [] };
try {
  await firstDraw(browser, urls.www); // warms the server's file reads and Chromium's start
  for (let r = 0; r < ROUNDS; r += 1) {
    for (const build of ['www', 'dist']) times[build].push(await firstDraw(browser, urls[build]));
    console.error(`# round ${r + 1}: www ${times.www.at(-1).toFixed(0)} ms, dist ${times.dist.at(-1).toFixed(0)} ms`);
  }
} finally {
  await browser.close();
  for (const s of Object.values(servers)) await new Promise((ok) => s.close(ok));
  rmSync(join(ROOT, 'www', 'first-draw.bench.html'), { force: true });
  rmSync(dist, { recursive: true, force: true });
}
for (const build of ['www', 'dist']) {
  const v = times[build];
  console.log(`${build}: first draw median ${median(v).toFixed(0)} ms (min ${Math.min(...v).toFixed(0)}, max ${Math.max(...v).toFixed(0)}, ${v.length} loads)`);
}
