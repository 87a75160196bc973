// The default gain design (SPEC §13; the goal: ≤ 5 s in the browser) in headless Chromium:
// the page's `Design gains` panel with its defaults (the view's mode and first law, four free
// gains, 12 × 8 cells, budget 300, then 64 × 64 verification cells), ROUNDS times, one worker
// each. BUDGET and GRID (d0 points × step points, `16x16`), if given, replace the panel's.
// Reported per round: the wall time from the click to the answer, and the CPU time of
// Chromium's processes (/proc); one JSON line with the medians.
//
//   source scripts/tools.sh && build_www
//   node benches/design_browser.mjs [ROUNDS] [QUERY] [BUDGET] [GRID]
//   e.g. 5 '?mode=serial' 20 16x16
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const require = createRequire(import.meta.url);
const { chromium } = require(require.resolve('playwright-core', { paths: [join(ROOT, 'node_modules')] }));
const { serve } = await import(join(ROOT, 'scripts', 'static-server.mjs'));
const { treeCpuMs, selfPid } = await import('./proc_cpu.mjs');

const ROUNDS = Number(process.argv[2] ?? 5);
const QUERY = process.argv[3] ?? '';
const BUDGET = process.argv[4];
const GRID = process.argv[5]?.split('x');
const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];
const median = (v) => [...v].sort((a, b) => a - b)[v.length >> 1];

const server = await serve(process.env.WWW ?? join(ROOT, 'www'), 0);
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', args: ARGS });
try {
  const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
  await page.goto(`http://127.0.0.1:${server.address().port}/${QUERY}`);
  await page.waitForFunction(() => document.getElementById('status').dataset.computeMs !== undefined, null, { timeout: 60_000 });
  // The map would share the cores: unfollow it and stop one already started.
  await page.locator('#map-follow').uncheck();
  await page.waitForTimeout(400); // past the map's follow-up delay (250 ms)
  await page.evaluate(() => { const cancel = document.getElementById('map-cancel'); if (!cancel.disabled) cancel.click(); });
  await page.locator('#design summary').click();
  if (BUDGET) await page.getByLabel('Budget').fill(BUDGET);
  if (GRID) {
    await page.getByLabel('d0 points').fill(GRID[0]);
    await page.getByLabel('Step points').fill(GRID[1]);
  }
  const out = { wall: [], cpu: [], status: '', answer: null };
  for (let r = 0; r < ROUNDS; r += 1) {
    await page.waitForTimeout(300);
    const c0 = treeCpuMs(selfPid());
    const t0 = Date.now();
    await page.getByRole('button', { name: 'Design gains' }).click();
    await page.waitForFunction(() => document.getElementById('design-status').dataset.state !== 'running', null, { timeout: 1_800_000, polling: 20 });
    out.wall.push((Date.now() - t0) / 1000);
    out.cpu.push((treeCpuMs(selfPid()) - c0) / 1000);
    out.status = await page.locator('#design-status').textContent();
    out.answer = await page.evaluate(async () => (await import('./design.js')).designAnswer());
  }
  console.log(JSON.stringify({
    query: QUERY, budget: BUDGET ?? 'panel', grid: GRID?.join('x') ?? 'panel', rounds: ROUNDS, wallS: median(out.wall), cpuS: median(out.cpu),
    wallAll: out.wall, cpuAll: out.cpu, status: out.status, gains: out.answer?.gains,
  }));
} finally {
  await browser.close();
  server.close();
}
