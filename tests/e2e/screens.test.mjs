// The page on a phone, a narrow desktop window and a laptop screen (Debian's Chromium): every
// chart and the uniformity map have drawn pixels, the map's status never claims a map that is not
// drawn, a click on the map loads its cell; and a map split over workers equals the one-worker
// map cell for cell. Screenshots for review land in target/e2e/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { start, picture, SHOTS, table } from './browser.mjs';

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
  await page.waitForFunction(() => /^Computed:/.test(document.getElementById('status').textContent));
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

// ---- Layout: an edit and its effect on one screen -------------------------------------------

/** Whether some chart's canvas shows at least 120 px of its height between `top` and `bottom`. */
async function chartShown(page, top, bottom) {
  return page.evaluate(([names, lo, hi]) => names.some((name) => {
    const r = document.getElementById(name).getBoundingClientRect();
    return Math.min(r.bottom, hi) - Math.max(r.top, lo) >= 120 && r.width > 0;
  }), [CHARTS, top, bottom]);
}

/** Waits for the recompute after an edit (the status's data-compute-ms is set again). */
async function edited(page, edit) {
  await page.$eval('#status', (s) => { delete s.dataset.computeMs; });
  await edit();
  await page.waitForFunction(() => document.getElementById('status').dataset.computeMs !== undefined);
}

/** Drags the range input `slider` from its left end to `fraction` of its width. */
async function drag(page, slider, fraction) {
  await slider.scrollIntoViewIfNeeded();
  const box = await slider.boundingBox();
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + 2, y);
  await page.mouse.down();
  for (const f of [0.2, 0.4, fraction]) await page.mouse.move(box.x + box.width * f, y);
  await page.mouse.up();
}

for (const [width, height] of [[390, 844], [801, 900], [1366, 768]]) {
  test(`at ${width} × ${height} a gain edit's chart is on screen, and the sliders follow the fields both ways`, async () => {
    const { page, context, problems } = await openAt(width, height);
    const phone = width <= 600;
    const toggle = page.getByRole('button', { name: 'Controls' });
    const sheet = page.locator('#controls');
    if (phone) {
      // The charts first: the sheet is closed, a chart is on screen; the button opens it.
      assert.equal(await toggle.getAttribute('aria-expanded'), 'false');
      assert.equal(await sheet.isVisible(), false);
      assert.ok(await chartShown(page, 0, height), 'a chart on screen with the sheet closed');
      await toggle.click();
      assert.equal(await toggle.getAttribute('aria-expanded'), 'true');
      assert.equal(await sheet.isVisible(), true);
    } else {
      assert.equal(await toggle.isVisible(), false, 'no Controls button beside a controls column');
    }
    const field = page.getByLabel('Kp 1', { exact: true });
    const slider = page.getByLabel('Kp slider, joint 1');
    assert.equal(await field.getAttribute('type'), 'number');
    assert.equal(await slider.getAttribute('type'), 'range');
    // Field → slider.
    await edited(page, () => field.fill('14'));
    assert.equal(await slider.inputValue(), '14');
    // The edit's effect on the same screen: some chart visible beside or above the controls.
    const sheetTop = phone ? (await sheet.boundingBox()).y : height;
    assert.ok(await chartShown(page, 0, sheetTop), `a chart on screen after the edit (above ${sheetTop} px)`);
    const url = await page.evaluate(() => location.search);
    assert.match(url, /kp=14,9/);
    // Slider → field: a drag recomputes through the same path as typing.
    await edited(page, () => drag(page, slider, 0.75));
    const dragged = Number(await field.inputValue());
    assert.ok(dragged > 14 && dragged <= 40, `Kp 1 follows the drag: ${dragged}`);
    assert.equal(Number(await slider.inputValue()), dragged);
    assert.match(await page.evaluate(() => location.search), new RegExp(`kp=${dragged},9`));
    // A preset writes the fields: the sliders follow.
    await edited(page, () => page.locator('#preset-paper').click());
    assert.equal(await slider.inputValue(), '9');
    if (phone) {
      await toggle.click();
      assert.equal(await toggle.getAttribute('aria-expanded'), 'false');
      assert.equal(await sheet.isVisible(), false);
    }
    if (width >= 1100) {
      // The controls column stays in view when the page scrolls to the table and the map.
      await page.evaluate(() => window.scrollTo(0, document.body.scrollHeight));
      assert.ok(await page.evaluate(() => window.scrollY) > 600, 'the page scrolled');
      // The column itself is pinned at the top (its own scroll keeps whichever field was in use;
      // with the line-up and the real-time fieldsets it is taller than the window).
      const column = await page.locator('#controls').boundingBox();
      // (At the very bottom it may be pushed up by what follows <main>: most of it stays in view.)
      assert.ok(column.y <= 1 && column.y + column.height >= 0.9 * height && column.height <= height + 1,
        `the controls column pinned in view (y = ${column.y}, height ${column.height})`);
      await field.scrollIntoViewIfNeeded();
      const box = await field.boundingBox();
      assert.ok(box.y >= 0 && box.y + box.height <= height, `Kp 1 brought into view within the column (y = ${box.y})`);
      assert.ok(await page.evaluate(() => window.scrollY) > 600, 'by the column\'s own scroll, the page staying at the table');
      // Each joint's plot area at least 26,010 CSS px² (its layout, / dpr²): room for a response.
      await page.evaluate(() => window.scrollTo(0, 0));
      const area = await page.evaluate(async () => {
        const { layouts } = await import('./plots.js');
        const p = layouts.response.panels[0];
        return (p.width * p.height) / window.devicePixelRatio ** 2;
      });
      assert.ok(area >= 26_010, `joint plot area ${Math.round(area)} CSS px²`);
    }
    // The metrics table directly under the charts, before the map.
    const [plots, table, map] = await Promise.all(['.plots', '#metrics', '#uniformity'].map((s) => page.locator(s).boundingBox()));
    assert.ok(table.y >= plots.y + plots.height && table.y - (plots.y + plots.height) < 80, `table at ${table.y}, plots end at ${plots.y + plots.height}`);
    assert.ok(map.y > table.y, 'the map after the table');
    assert.deepEqual(problems, []);
    await context.close();
  });
}

test('a response that never passes its target reads "no peak" in the table; one that overshoots has its peak time', async () => {
  // PD with Kv = 30 on Kp = 9: far beyond critical damping at every configuration, no overshoot.
  const { page, context, problems } = await openAt(1366, 768, '?controller=pd&kv=30,30&steps=1');
  const rows = await table(page);
  assert.equal(rows.length, 2);
  for (const row of rows) {
    assert.equal(row[3], '0.00', 'no overshoot');
    assert.equal(row[4], 'no peak');
  }
  // The paper's gains under PD overshoot: a peak time before t end.
  await edited(page, () => page.getByLabel('Kv 1', { exact: true }).fill('1'));
  const [first] = await table(page);
  assert.ok(Number(first[3]) > 0, `overshoot ${first[3]}`);
  assert.ok(Number(first[4]) > 0 && Number(first[4]) < 10, `peak time ${first[4]}`);
  assert.deepEqual(problems, []);
  await context.close();
});

// ---- Frame: the charts off screen follow the edit when seen or idle ---------------------------

test('an edit draws the charts on screen at once and the others later, with the same pixels as a fresh page', async () => {
  const steps = Array.from({ length: 20 }, (_, i) => (0.1 * (i + 1)).toFixed(1)).join(',');
  const query = `?mode=serial&controller=both&steps=${steps}`;
  const { page, context, problems } = await openAt(1366, 768, query);
  await page.evaluate(() => { document.getElementById('map-follow').checked = false; });
  const below = await page.$eval('#lyapunov', (c) => c.getBoundingClientRect().top - innerHeight);
  assert.ok(below > 100, `V's chart starts ${below} px below the window`);
  const before = await picture(page, '#lyapunov');
  // What each chart is when the edit's update ends (then the page goes idle and draws the rest).
  await page.evaluate(async () => {
    const { afterCompute } = await import('./view.js');
    afterCompute(() => {
      window.staleAtCompute = [...document.querySelectorAll('.plots canvas[id]')].filter((c) => 'stale' in c.dataset).map((c) => c.id);
    });
  });
  await edited(page, () => page.getByLabel('Kv 1', { exact: true }).fill('2'));
  const stale = await page.evaluate(() => window.staleAtCompute);
  assert.ok(stale.includes('lyapunov'), `V's chart waits: ${stale}`);
  assert.ok(!stale.includes('response') && !stale.includes('robot'), `the charts on screen are drawn with the edit: ${stale}`);
  const after = await picture(page, '#lyapunov'); // drawn once the page was idle
  assert.notEqual(after.hash, before.hash, 'V changed with Kv 1');
  // The same view opened afresh and V's chart scrolled into view: the very same pixels.
  const url = page.url();
  assert.match(url, /kv=2%2C4\.5|kv=2,4\.5/);
  const fresh = await context.newPage();
  await fresh.goto(url);
  await fresh.waitForFunction(() => document.getElementById('status').dataset.computeMs !== undefined);
  await fresh.locator('#lyapunov').scrollIntoViewIfNeeded();
  assert.equal((await picture(fresh, '#lyapunov')).hash, after.hash);
  assert.deepEqual(problems, []);
  await context.close();
});
