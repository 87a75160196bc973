// What the page benchmarks (browser.mjs, worker_frame.mjs) share: playwright-core and Debian's
// Chromium, the static server, the heaviest view, medians, and opening a view ready to be timed.
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const require = createRequire(import.meta.url);
// playwright-core from the repository's node_modules, else from the e2e suite's.
let found;
for (const from of [join(ROOT, 'node_modules'), join(ROOT, 'tests', 'e2e', 'node_modules')]) {
  try { ({ chromium: found } = require(require.resolve('playwright-core', { paths: [from] }))); break; } catch { /* next */ }
}
if (!found) throw new Error('playwright-core not found: npm ci (repository root) first');
export const chromium = found;
export const { serve } = await import(join(ROOT, 'scripts', 'static-server.mjs'));

const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];

/** Debian's Chromium (CHROMIUM: another binary), headless, no GPU. */
export const launch = () => chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', args: ARGS });

/** The heaviest view: serial, NPD and PD, 20 steps 0.1…2 rad. */
export const HEAVY = `?mode=serial&controller=both&steps=${Array.from({ length: 20 }, (_, i) => (0.1 * (i + 1)).toFixed(1)).join(',')}`;

const sorted = (v) => [...v].sort((a, b) => a - b);
export const median = (v) => sorted(v)[v.length >> 1];
export const p95 = (v) => sorted(v)[Math.min(v.length - 1, Math.ceil(0.95 * v.length) - 1)];

/** Waits for the page's first plot (#status's data-compute-ms). */
export function firstPlot(page) {
  return page.waitForFunction(() => document.getElementById('status').dataset.computeMs !== undefined, null, { timeout: 60_000 });
}

/**
 * The map follows every change in its workers by default, which would take the cores from the
 * edits timed: unfollows it, and lets the map started by the first view finish.
 */
export async function unfollowMap(page) {
  await page.evaluate(() => { document.getElementById('map-follow').checked = false; });
  await page.waitForFunction(() => /cells per contender|not drawn|not computed|failed|^$/.test(document.getElementById('map-status').textContent), null, { timeout: 120_000 });
}
