// The page's first load in a real browser (Debian's Chromium): the first plot needs only the
// first-load module (www/pkg/sepa_lite_bg.wasm, built without the crate's feature `full`), and
// the full module (www/pkg/sepa_bg.wasm) comes when the map, a worker or a file asks for it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { start, picture, ROOT } from './browser.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

const gzipped = (file) => gzipSync(readFileSync(join(ROOT, 'www', 'pkg', file)), { level: 9 }).length;

test('the first plot loads the first-load module alone; the map then loads the full one', async () => {
  const context = await env.browser.newContext({ viewport: { width: 1400, height: 1000 }, deviceScaleFactor: 1 });
  // The full module is held back until the first plot is on screen: the page must draw without it.
  let release;
  const held = new Promise((resolve) => { release = resolve; });
  await context.route('**/pkg/sepa_bg.wasm', async (route) => { await held; await route.continue(); });
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  const wasm = [];
  page.on('request', (r) => { if (r.url().endsWith('.wasm')) wasm.push(r.url().split('/').pop()); });
  await page.goto(`${env.base}?mode=serial`);
  await page.waitForFunction(() => /^Computed:/.test(document.getElementById('status').textContent));
  const response = await picture(page, '#response');
  assert.ok(response.inked / response.total > 0.02, `the response chart is drawn (${response.inked} of ${response.total})`);
  const fetched = [...new Set(wasm)];
  assert.ok(fetched.includes('sepa_lite_bg.wasm'), `the first-load module is fetched: ${fetched}`);
  // What the first plot cost in wasm: the first-load module, gzipped as a server would send it.
  // The goal is 250 KiB (docs/performance.md says what it weighs and why it is above); this bound
  // guards against the full module's exports creeping back into it (the full one is ~490 kB).
  const bytes = gzipped('sepa_lite_bg.wasm');
  console.log(`# first load: sepa_lite_bg.wasm ${bytes} bytes gzipped, sepa_bg.wasm ${gzipped('sepa_bg.wasm')}`);
  assert.ok(bytes <= 340_000, `the first-load module is ${bytes} bytes gzipped`);
  assert.ok(bytes < 0.75 * gzipped('sepa_bg.wasm'), 'well below the full module');
  // The map needs the full module (its workers and its drawing): released, it computes and draws.
  release();
  await page.getByLabel('Resolution').selectOption('16');
  await page.waitForFunction(() => /16 × 16 cells per contender: \d+ ms/.test(document.getElementById('map-status').textContent), null, { timeout: 60_000 });
  const map = await picture(page, '#map');
  assert.ok(map.inked / map.total > 0.2, `the map is drawn (${map.inked} of ${map.total})`);
  assert.ok(wasm.includes('sepa_bg.wasm'), `then the full module: ${[...new Set(wasm)]}`);
  assert.deepEqual(problems, []);
  await context.close();
});
