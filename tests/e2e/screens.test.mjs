// The page on a phone, a narrow desktop window and a laptop screen (Debian's Chromium): every
// chart and the uniformity map have drawn pixels, the map's status never claims a map that is not
// drawn, a click on the map loads its cell; and a map split over workers equals the one-worker
// map cell for cell. Screenshots for review land in target/e2e/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { start, picture, SHOTS } from './browser.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

const CHARTS = ['response', 'torque', 'phase', 'omega', 'lyapunov'];

/** A page at `width` × `height` CSS px, devicePixelRatio 2, after its first computed view. */
async function openAt(width, height, query = '') {
  const context = await env.browser.newContext({ viewport: { width, height }, deviceScaleFactor: 2 });
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  await page.goto(env.base + query);
  await page.waitForFunction(() => /computed in/.test(document.getElementById('status').textContent));
  return { page, context, problems };
}

/** Waits until the map's status is final (computed, not drawn, not computed); returns it. */
async function mapSettled(page) {
  await page.waitForFunction(() => /cells per contender|not drawn|not computed|failed/.test(document.getElementById('map-status').textContent), null, { timeout: 60_000 });
  return page.locator('#map-status').textContent();
}

for (const [width, height] of [[390, 844], [801, 900], [1366, 768]]) {
  test(`at ${width} × ${height} every chart and the map are drawn, and a click on the map loads its cell`, async () => {
    const { page, context, problems } = await openAt(width, height);
    assert.doesNotMatch(await page.locator('#status').textContent(), /not drawn/);
    for (const name of CHARTS) {
      const p = await picture(page, `#${name}`);
      assert.ok(p.width >= 2 * 280, `${name}: ${p.width} px wide`);
      assert.ok(p.inked / p.total > 0.02, `${name} at ${width} px has drawn pixels (${p.inked} of ${p.total})`);
    }
    assert.equal(await page.locator('#general-error').textContent(), '');
    // The map at the default 64 × 64 (it follows the view once computed).
    await page.locator('#map-run').click();
    const status = await mapSettled(page);
    assert.match(status, /^parallel · 64 × 64 cells per contender: \d+ ms for 8192 simulations \(\d+ workers?\)/);
    const map = await picture(page, '#map');
    assert.ok(map.inked / map.total > 0.2, `map at ${width} px drawn (${map.inked} of ${map.total})`);
    // A click in the middle of the right-hand (PD) heat map loads a cell: q0 2 becomes its d0.
    await page.locator('#map').scrollIntoViewIfNeeded();
    const box = await page.locator('#map').boundingBox();
    const before = await page.locator('#q02').inputValue();
    await page.mouse.click(box.x + box.width * 0.62, box.y + box.height * 0.55);
    await page.waitForFunction((q) => document.getElementById('q02').value !== q, before);
    assert.match(await page.locator('#map-hover').textContent(), /^d0 = /);
    await page.screenshot({ path: join(SHOTS, `screen-${width}x${height}.png`), fullPage: true });
    assert.deepEqual(problems, []);
    await context.close();
  });
}

test('the map status never claims a map that is not drawn: too small says so, on the canvas too', async () => {
  // 300 px of window leaves the map's canvas below the compact layout's least size (230 × 130 CSS
  // px) only if it is squeezed; force that by styling the canvas small.
  const { page, context, problems } = await openAt(1366, 768);
  await page.selectOption('#map-resolution', '16');
  assert.match(await mapSettled(page), /^parallel · 16 × 16 cells per contender/);
  await page.$eval('#map', (c) => { c.style.width = '200px'; });
  await page.waitForFunction(() => /^Map computed but not drawn: drawing area/.test(document.getElementById('map-status').textContent));
  assert.ok(await page.locator('.map-png').isDisabled(), 'no PNG of a map that is not drawn');
  const message = await picture(page, '#map');
  assert.ok(message.inked > 200 && message.inked / message.total < 0.3, `the message is written on the canvas (${message.inked} of ${message.total})`);
  // Room again: the map and its own status come back.
  await page.$eval('#map', (c) => { c.style.width = ''; });
  await page.waitForFunction(() => /^parallel · 16 × 16 cells per contender/.test(document.getElementById('map-status').textContent));
  assert.ok((await picture(page, '#map')).inked / message.total > 0.3);
  assert.ok(!(await page.locator('.map-png').isDisabled()));
  assert.deepEqual(problems, []);
  await context.close();
});

test('a map split over two workers equals the one-worker map cell for cell', async () => {
  const { page, context, problems } = await openAt(1366, 768, '?mode=serial');
  const run = async (workers) => {
    await page.evaluate(async (n) => (await import('./map.js')).setMapWorkers(n), workers);
    await page.$eval('#map-status', (s) => { s.textContent = ''; });
    await page.locator('#map-run').click();
    assert.match(await mapSettled(page), new RegExp(`^serial · 16 × 16 cells per contender: \\d+ ms for 512 simulations \\(${workers} workers?\\)`));
    assert.equal(await page.$eval('#map-status', (s) => s.dataset.workers), String(workers));
    return page.evaluate(async () => {
      const r = (await import('./map.js')).mapResult();
      const plain = (a) => Array.from(a);
      return {
        d0: plain(r.d0), steps: plain(r.steps), rows: plain(r.yAxis.values),
        maps: r.maps.map((m) => ({ controller: m.controller, overshootPct: plain(m.overshootPct), settlingTime: plain(m.settlingTime), peakTorque: plain(m.peakTorque), stats: m.stats })),
      };
    });
  };
  await page.selectOption('#map-resolution', '16');
  await mapSettled(page);
  const one = await run(1);
  const two = await run(2);
  const three = await run(3); // 16 rows over 3 workers: 6, 5 and 5 rows
  assert.equal(one.steps.length, 16);
  assert.equal(one.maps[0].overshootPct.length, 256);
  assert.ok(one.maps[0].overshootPct.some((v, i) => v !== one.maps[0].overshootPct[(i + 16) % 256]), 'rows differ');
  // Bit for bit (deepStrictEqual compares numbers with Object.is; NaN is an unsettled cell).
  assert.deepStrictEqual(two, one);
  assert.deepStrictEqual(three, one);
  assert.deepEqual(problems, []);
  await context.close();
});
