// Counts the controls a first visit shows (visible inputs, selects and buttons, anywhere on the
// page, in Debian's Chromium at 1400 × 1000 CSS px) of the page in ROOT (default www/).
//   node scripts/visible-controls.mjs [ROOT]
// Prints "N visible controls (inputs I, selects S, buttons B)" once the first view is computed.
import { chromium } from 'playwright-core';
import { join, resolve } from 'node:path';
import { serve } from './static-server.mjs';
import { CHROMIUM, CHROMIUM_ARGS } from '../tests/e2e/browser.mjs';

const root = resolve(process.argv[2] ?? join(import.meta.dirname, '..', 'www'));
const server = await serve(root, 0);
const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  await page.goto(`http://127.0.0.1:${server.address().port}/`);
  await page.waitForFunction(() => /^Computed:|computed in/.test(document.getElementById('status').textContent));
  const counts = await page.evaluate(() => {
    const shown = (el) => el.checkVisibility({ visibilityProperty: true }) && el.getClientRects().length > 0;
    const count = (selector) => [...document.querySelectorAll(selector)].filter(shown).length;
    return { inputs: count('input:not([type="hidden"])'), selects: count('select'), buttons: count('button') };
  });
  const n = counts.inputs + counts.selects + counts.buttons;
  console.log(`${n} visible controls (inputs ${counts.inputs}, selects ${counts.selects}, buttons ${counts.buttons}) in ${root}`);
} finally {
  await browser.close();
  await new Promise((ok) => server.close(ok));
}
