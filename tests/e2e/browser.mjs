// Shared set-up of the browser suites: the page served from www/ on 127.0.0.1 and Debian's
// Chromium driven by playwright-core (which never downloads a browser of its own).
import { chromium } from 'playwright-core';
import { mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from '../../scripts/static-server.mjs';

export const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
export const SHOTS = join(ROOT, 'target', 'e2e');
mkdirSync(SHOTS, { recursive: true });

export const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
export const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
];

/** Starts the server and the browser; returns { base, browser, close }. */
export async function start() {
  const server = await serve(join(ROOT, 'www'), 0);
  const base = `http://127.0.0.1:${server.address().port}/`;
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
  return {
    base,
    browser,
    async close() {
      await browser.close();
      await new Promise((ok) => server.close(ok));
    },
  };
}

/**
 * Opens `url` in a fresh page sized like a laptop screen at devicePixelRatio 2, collecting
 * console errors and uncaught exceptions; waits for the first computed view (or an alert).
 */
export async function open(browser, url, { dpr = 2, wait = true } = {}) {
  const context = await browser.newContext({ viewport: { width: 1400, height: 1000 }, deviceScaleFactor: dpr });
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  await page.goto(url);
  if (wait) await page.waitForFunction(() => /^Computed:|Not recomputed|Nothing computed|could not start/.test(document.getElementById('status').textContent));
  return { page, problems, context };
}

/** Opens a folded group of the form (its summary: `Reference, load and disturbance`, `Real-time controller`). */
export async function unfold(page, name) {
  const group = page.locator('details.group', { has: page.locator('summary', { hasText: name }) });
  if (!(await group.evaluate((d) => d.open))) await group.locator('summary').click();
}

/**
 * Drawn pixels of a canvas: how many differ from white, and a hash of the whole picture. A chart
 * off screen is drawn when it comes near the viewport or the page is idle (www/plots.js marks it
 * data-stale meanwhile): this waits for it to be current.
 */
export async function picture(page, selector) {
  await page.waitForFunction((s) => !('stale' in document.querySelector(s).dataset), selector);
  return page.$eval(selector, (canvas) => {
    const { width, height } = canvas;
    const data = canvas.getContext('2d').getImageData(0, 0, width, height).data;
    let inked = 0;
    let hash = 2166136261;
    for (let i = 0; i < data.length; i += 4) {
      if (data[i] < 250 || data[i + 1] < 250 || data[i + 2] < 250) inked += 1;
      hash = Math.imul(hash ^ (data[i] + 3 * data[i + 1] + 7 * data[i + 2]), 16777619) >>> 0;
    }
    return { inked, total: width * height, hash, width, height };
  });
}

/** The metrics table's body as text rows (once written: off screen it waits for an idle moment). */
export async function table(page) {
  await page.waitForFunction(() => !('stale' in document.getElementById('metrics').dataset));
  return page.$$eval('#metrics tbody tr', (rows) => rows.map((r) => [...r.cells].map((c) => c.textContent)));
}
