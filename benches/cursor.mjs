// The time cursor in headless Chromium: frame times during Play, and (once the robot view exists)
// the time from a drag of the end effector to updated plots.
//
//   source scripts/tools.sh && build_www     # the page's wasm, as served (www/pkg)
//   node benches/cursor.mjs [SECONDS] [DPR]   → one JSON line per view on stdout
//
// Playback: for each view (the default one, and the heaviest: serial, both laws, 20 steps) the
// script presses Play at 1× for SECONDS (default 4) and reads back the cursor's own records
// (www/cursor.js `cursor.stats`): the requestAnimationFrame timestamps of the frames (their
// deltas: how often the page painted a new cursor) and the time each frame spent drawing the
// cursor (every overlay, the phase markers, the robot pose, the readout). Median and 95th
// percentile of each, in ms. 60 fps is a median delta of 16.7 ms. For comparison it first
// records the rAF deltas of the same page idle (nothing drawn) for 2 s: the browser's own frame
// rate on this machine, which playback cannot beat. Both wait for the uniformity map, which the
// page computes in a worker on opening, to finish first.
//
// Drag: on the default view, a scripted drag of the robot's end effector (page.mouse, 40 moves of
// 2 CSS px) and the robot view's own records (www/robot.js `drag.stats`): from each pointermove's
// event time to the end of the recompute and redraw it caused (the page coalesces the moves into
// at most one recompute per animation frame, so a move that shares a frame is not counted twice;
// a move after a quiet frame recomputes in the next task, without waiting for a frame).
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const require = createRequire(import.meta.url);
let chromium;
for (const from of [join(ROOT, 'node_modules'), join(ROOT, 'tests', 'e2e', 'node_modules')]) {
  try { ({ chromium } = require(require.resolve('playwright-core', { paths: [from] }))); break; } catch { /* next */ }
}
if (!chromium) throw new Error('playwright-core not found: npm ci (repository root) first');
const { serve } = await import(join(ROOT, 'scripts', 'static-server.mjs'));

const SECONDS = Number(process.argv[2] ?? 4);
const DPR = Number(process.argv[3] ?? 2);
const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];
const HEAVY = Array.from({ length: 20 }, (_, i) => ((i + 1) / 10).toFixed(1)).join(',');
const VIEWS = { default: '', heaviest: `?mode=serial&controller=both&steps=${HEAVY}` };

const quantile = (v, q) => {
  const s = [...v].sort((a, b) => a - b);
  return s.length ? s[Math.min(s.length - 1, Math.floor(q * s.length))] : NaN;
};
const summary = (v) => ({ median: +quantile(v, 0.5).toFixed(2), p95: +quantile(v, 0.95).toFixed(2), n: v.length });

const server = await serve(join(ROOT, 'www'), 0);
const base = `http://127.0.0.1:${server.address().port}/`;
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', args: ARGS });
try {
  for (const [name, query] of Object.entries(VIEWS)) {
    const context = await browser.newContext({ viewport: { width: 1366, height: 900 }, deviceScaleFactor: DPR });
    const page = await context.newPage();
    await page.goto(base + query);
    await page.waitForFunction(() => /^Computed:/.test(document.getElementById('status').textContent), null, { timeout: 60_000 });
    // The uniformity map follows the view in a worker: let it finish, so it does not share the frames.
    await page.waitForFunction(() => document.getElementById('map-status').dataset.ms !== undefined, null, { timeout: 120_000 });
    // The page's frame rate with nothing to draw, for comparison: rAF deltas for 2 s, idle.
    const idle = await page.evaluate(() => new Promise((done) => {
      const stamps = [];
      const tick = (now) => {
        stamps.push(now);
        if (now - stamps[0] < 2000) requestAnimationFrame(tick);
        else done(stamps.slice(1).map((t, i) => t - stamps[i]));
      };
      requestAnimationFrame(tick);
    }));
    await page.evaluate(async () => {
      const { cursor } = await import('./cursor.js');
      cursor.stats.frames.length = 0;
      cursor.stats.draws.length = 0;
    });
    await page.getByRole('button', { name: 'Play' }).click();
    await page.waitForTimeout(SECONDS * 1000);
    await page.getByRole('button', { name: 'Pause' }).click();
    const { frames, draws, runs } = await page.evaluate(async () => {
      const { cursor } = await import('./cursor.js');
      return { frames: [...cursor.stats.frames], draws: [...cursor.stats.draws], runs: cursor.runs.length };
    });
    const deltas = frames.slice(1).map((t, i) => t - frames[i]);
    const out = { view: name, runs, dpr: DPR, seconds: SECONDS, idleRafDeltaMs: summary(idle), rafDeltaMs: summary(deltas), cursorDrawMs: summary(draws) };
    if (name === 'default') out.drag = await dragTimes(page);
    console.log(JSON.stringify(out));
    await context.close();
  }
} finally {
  await browser.close();
  server.close();
}

/** The robot view's drag-to-plots times, or null while the page has no robot view. */
async function dragTimes(page) {
  const robot = page.locator('canvas[aria-label*="robot"]');
  if (!(await robot.count())) return null;
  const start = await page.evaluate(async () => {
    const { drag, handlePoint } = await import('./robot.js');
    drag.stats.length = 0;
    return handlePoint();
  });
  if (!start) return null;
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  for (let i = 1; i <= 40; i += 1) {
    await page.mouse.move(start.x - 2 * i, start.y + i);
    await page.waitForTimeout(20);
  }
  await page.mouse.up();
  await page.waitForTimeout(200);
  const stats = await page.evaluate(async () => [...(await import('./robot.js')).drag.stats]);
  return summary(stats);
}
