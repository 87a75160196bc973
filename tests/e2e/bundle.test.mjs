// The single-file playground (scripts/bundle.mjs → dist/sepa-playground.html) opened from
// file:// in Chromium with no server: it draws, recomputes on an edit and runs the map in its
// Blob-URL worker, under its hash-based CSP; and the served page opened from file:// by mistake
// says that it needs a server.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { statSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';
import { bundle } from '../../scripts/bundle.mjs';
import { CHROMIUM, CHROMIUM_ARGS, ROOT, SHOTS, picture, table } from './browser.mjs';

const OUT = join(ROOT, 'dist', 'sepa-playground.html');
let browser;
before(async () => {
  bundle(join(ROOT, 'www'), OUT);
  browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
});
after(async () => { await browser?.close(); });

/** A page that refuses every request but file:// ones (no network, no server). */
async function offline(url) {
  const context = await browser.newContext({ viewport: { width: 1400, height: 1000 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const problems = [];
  const requests = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('request', (r) => requests.push(r.url()));
  const t0 = Date.now();
  await page.goto(url);
  return { page, problems, requests, context, t0 };
}

test('the single file, from file://: draws, recomputes on an edit and runs the map, with no request but itself', async () => {
  const bytes = statSync(OUT).size;
  // The single file's budget: 1.5 MB (the wasm inside is gzipped, scripts/bundle.mjs); its size
  // is in docs/embedding.md.
  assert.ok(bytes <= 1_500_000, `dist/sepa-playground.html is ${bytes} bytes, over the 1.5 MB budget`);
  const { page, problems, requests, context, t0 } = await offline(pathToFileURL(OUT).href);
  await page.waitForFunction(() => /^Computed:/.test(document.getElementById('status').textContent));
  // From the navigation's start (performance.now()'s origin) to the first computed and drawn view.
  const firstPlot = await page.evaluate(() => performance.now());
  console.log(`# single file: ${bytes} bytes; first plot ${firstPlot.toFixed(0)} ms after navigation from file:// (${Date.now() - t0} ms as the test saw it)`);
  const response = await picture(page, '#response');
  assert.ok(response.inked / response.total > 0.02, `response chart drawn (${response.inked} of ${response.total})`);
  const rows = await table(page);
  await page.getByLabel('Kp 1').fill('20');
  await page.waitForFunction(() => /kp=20,9/.test(location.search));
  assert.notDeepEqual(await table(page), rows, 'an edit recomputes the metrics');
  assert.notEqual((await picture(page, '#response')).hash, response.hash, 'and redraws');
  await page.getByLabel('Resolution').selectOption('16');
  await page.getByRole('button', { name: 'Compute map' }).click();
  await page.waitForFunction(() => /16 × 16 cells per contender: \d+ ms/.test(document.getElementById('map-status').textContent), null, { timeout: 60_000 });
  const map = await picture(page, '#map');
  assert.ok(map.inked / map.total > 0.2, `map drawn (${map.inked} of ${map.total})`);
  await page.screenshot({ path: join(SHOTS, 'bundle.png'), fullPage: true });
  assert.deepEqual(requests.filter((u) => !u.startsWith('file:') && !u.startsWith('blob:') && !u.startsWith('data:')), []);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the single file keeps a CSP with a script hash and no unsafe-inline: an injected script does not run', async () => {
  const { page, context } = await offline(`${pathToFileURL(OUT).href}?steps=%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E`);
  await page.waitForFunction(() => /Nothing computed|^Computed:|Not recomputed/.test(document.getElementById('status').textContent));
  const csp = await page.$eval('meta[http-equiv="Content-Security-Policy"]', (m) => m.content);
  assert.match(csp, /script-src 'sha256-[A-Za-z0-9+/=]+' 'wasm-unsafe-eval'/);
  assert.doesNotMatch(csp, /unsafe-inline/);
  // A script added after load (as an injection would) is refused by the policy.
  const ran = await page.evaluate(() => new Promise((resolve) => {
    const s = document.createElement('script');
    s.textContent = 'window.__injected = true';
    document.body.append(s);
    setTimeout(() => resolve(window.__injected === true), 100);
  }));
  assert.equal(ran, false);
  await context.close();
});

test('the served page opened from file:// says it needs a server and names the single file', async () => {
  const { page, context } = await offline(pathToFileURL(join(ROOT, 'www', 'index.html')).href);
  const note = page.locator('#needs-server');
  await note.waitFor({ state: 'visible' });
  assert.match(await note.textContent(), /needs a web server[\s\S]*scripts\/serve[\s\S]*scripts\/bundle[\s\S]*dist\/sepa-playground\.html/);
  await page.waitForFunction(() => /needs a web server/.test(document.getElementById('status').textContent));
  assert.match(await page.getByRole('status').textContent(), /scripts\/serve.*dist\/sepa-playground\.html/);
  await context.close();
});
