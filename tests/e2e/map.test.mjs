// The uniformity map's line-up, colour scale, direction and axis in a real browser (Debian's
// Chromium): one heat map per contender, a per-map colour scale that repaints without recomputing,
// a map direction that changes what is computed, and a control-rate axis named in the status.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { start, open, picture, table as tableOf, SHOTS } from './browser.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

/** Waits for the map's status to say `pattern` (a map computed and drawn); returns the status. */
async function mapped(page, pattern) {
  await page.waitForFunction((p) => new RegExp(p).test(document.getElementById('map-status').textContent), pattern.source, { timeout: 90_000 });
  return page.locator('#map-status').textContent();
}

/** Per heat map: how many distinct colours its plotting area holds (a painted map holds many). */
function panelColours(page) {
  return page.evaluate(async () => {
    const layout = (await import('./map.js')).mapLayout();
    const ctx = document.getElementById('map').getContext('2d');
    return layout.map(({ contender, x, y }) => {
      const data = ctx.getImageData(x.start, y.start, x.end - x.start, y.end - y.start).data;
      const seen = new Set();
      for (let i = 0; i < data.length; i += 16) seen.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
      return { contender, colours: seen.size };
    });
  });
}

/** The worst overshoot per contender as the status names it ("NPD 0.12 % at d0 = …, m = … rad; PD 19.72 % at …"). */
const worstOf = (status) => Object.fromEntries(status.split('worst overshoot ')[1].split(' · ')[0].split('; ')
  .map((part) => /^(.+?) ([\d.]+) % at d0 = /.exec(part)).map((m) => [m[1], Number(m[2])]));

test('three contenders give three heat maps; Colour scale repaints; Map direction recomputes', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=serial`);
  await page.getByLabel('Resolution').selectOption('16');
  await mapped(page, /^serial · 16 × 16 cells per contender: \d+ ms for 512 simulations/);
  // The view state's line-up (www/contenders.js writes it; set here directly).
  await page.evaluate(async () => {
    const { page: context } = await import('./app.js');
    context.view.update({ contenders: [{ law: 'npd' }, { law: 'pd', label: 'PD Kv·2', kv: [9, 9] }, { law: 'pid' }] });
  });
  await page.locator('#map-run').click();
  const status = await mapped(page, /^serial · 16 × 16 cells per contender: \d+ ms for 768 simulations/);
  const worst = worstOf(status);
  assert.deepEqual(Object.keys(worst), ['NPD', 'PD Kv·2', 'PID'], status);
  const panels = await panelColours(page);
  assert.deepEqual(panels.map((p) => p.contender), ['npd', 'PD Kv·2', 'pid']);
  for (const p of panels) assert.ok(p.colours > 4, `${p.contender}'s heat map is painted (${p.colours} colours)`);
  // The hover names each contender by its label.
  await page.locator('#map').scrollIntoViewIfNeeded();
  const box = await page.locator('#map').boundingBox();
  const layout = await page.evaluate(async () => (await import('./map.js')).mapLayout());
  const scale = box.width / (await page.$eval('#map', (c) => c.width));
  const mid = (r) => (r.start + r.end) / 2;
  await page.mouse.move(box.x + mid(layout[2].x) * scale, box.y + mid(layout[2].y) * scale);
  assert.match(await page.locator('#map-hover').textContent(), /— NPD: overshoot [\d.]+ %.* · PD Kv·2: overshoot [\d.]+ %.* · PID: overshoot/);

  // Per map: the picture changes, nothing is recomputed, the URL says so.
  const shared = await picture(page, '#map');
  const ms = await page.$eval('#map-status', (s) => s.dataset.ms);
  await page.getByLabel('Colour scale').selectOption('per');
  assert.notEqual((await picture(page, '#map')).hash, shared.hash, 'per-map scales repaint the maps');
  assert.equal(await page.$eval('#map-status', (s) => s.dataset.ms), ms, 'a repaint, not a recompute');
  assert.equal(new URL(page.url()).searchParams.get('mapScale'), 'per');
  await page.locator('#map').screenshot({ path: join(SHOTS, 'map-per-contender.png') });

  // Another direction: a new map, with other numbers.
  await page.getByLabel('Map direction').selectOption('1,1');
  const turned = await mapped(page, /direction \(1, 1\) · worst overshoot/);
  assert.notDeepEqual(worstOf(turned), worst, turned);
  assert.equal(new URL(page.url()).searchParams.get('mapDirection'), '1,1');
  assert.deepEqual(problems, []);
  await context.close();
});

test('Map axis = control rate draws d0 × rate, names it in the status, and a link reloads the choices', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=parallel&mapAxis=controlRate&mapScale=per&mapDirection=1,-1`);
  assert.equal(await page.getByLabel('Map axis').inputValue(), 'controlRate');
  assert.equal(await page.getByLabel('Colour scale').inputValue(), 'per');
  assert.equal(await page.getByLabel('Map direction').inputValue(), '1,-1');
  await page.getByLabel('Resolution').selectOption('16');
  const status = await mapped(page, /^parallel · 16 × 6 cells per contender over d0 × control rate \(Hz\) at a 1 rad step: \d+ ms for 192 simulations/);
  const drawn = await picture(page, '#map');
  assert.ok(drawn.inked / drawn.total > 0.3, `rate maps drawn (${drawn.inked} of ${drawn.total})`);
  const result = await page.evaluate(async () => {
    const r = (await import('./map.js')).mapResult();
    return { quantity: r.yAxis.quantity, values: Array.from(r.yAxis.values), steps: Array.from(r.steps) };
  });
  assert.deepEqual(result, { quantity: 'controlRate', values: [50, 100, 200, 500, 1000, 2000], steps: [1, 1, 1, 1, 1, 1] });
  // The rows of a log axis: the hover reads the rate of the row under the pointer.
  const layout = await page.evaluate(async () => (await import('./map.js')).mapLayout());
  await page.locator('#map').scrollIntoViewIfNeeded();
  const box = await page.locator('#map').boundingBox();
  const scale = box.width / drawn.width;
  const { x, rows } = layout[0];
  await page.mouse.move(box.x + ((x.start + x.end) / 2) * scale, box.y + ((rows[0] + rows[1]) / 2) * scale);
  assert.match(await page.locator('#map-hover').textContent(), /^d0 = -?[\d.]+ rad, control rate = 50 Hz, m = 1 rad — NPD/);
  await page.mouse.move(box.x + ((x.start + x.end) / 2) * scale, box.y + ((rows[5] + rows[6]) / 2) * scale);
  assert.match(await page.locator('#map-hover').textContent(), /control rate = 2000 Hz/);
  assert.match(status, /worst overshoot NPD [\d.]+ % at d0 = −?[\d.]+ rad, control rate = \d+ Hz; PD [\d.]+ % at d0 = −?[\d.]+ rad, control rate = \d+ Hz/);
  await page.locator('#map').screenshot({ path: join(SHOTS, 'map-control-rate.png') });
  assert.deepEqual(problems, []);
  await context.close();
});

test('a cell whose run fails is hatched, counted in the status and read out; the rest of the map is computed', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=parallel`);
  await page.getByLabel('Resolution').selectOption('16');
  await mapped(page, /^parallel · 16 × 16 cells per contender: \d+ ms for 512 simulations/);
  const read = () => page.evaluate(async () => (await import('./map.js')).mapResult().maps.map((m) => ({
    name: m.contender, failed: m.failed, overshoot: Array.from(m.overshootPct), peak: Array.from(m.peakTorque),
  })));
  const whole = await read();
  assert.ok(whole.every((m) => m.failed.length === 0));
  // Every cell may attempt 45 integrator steps (the sweep's maxSteps): the longer runs fail. Three
  // workers take every third row each, so the failures are merged back across them.
  await page.evaluate(async () => {
    const m = await import('./map.js');
    m.setMapWorkers(3);
    m.setMapMaxSteps(45);
  });
  await page.locator('#map-run').click();
  const status = await mapped(page, /cells? failed/);
  const n = Number(status.match(/· (\d+) cells? failed/)[1]);
  const capped = await read();
  const failed = capped.flatMap((m) => m.failed);
  assert.equal(failed.length, n, status);
  assert.ok(n > 0 && n < 512, status);
  assert.equal(await page.locator('#map-status').getAttribute('data-failed'), String(n));
  capped.forEach((m, k) => {
    const at = new Set(m.failed.map((f) => f.index));
    m.overshoot.forEach((v, i) => {
      if (at.has(i)) assert.ok(Number.isNaN(v) && Number.isNaN(m.peak[i]), `${m.name} cell ${i} has no numbers`);
      else {
        assert.equal(v, whole[k].overshoot[i], `${m.name} cell ${i} as computed without the cap`);
        assert.equal(m.peak[i], whole[k].peak[i]);
      }
    });
    for (const f of m.failed) assert.match(f.message, /^integration failed: step limit of 45 reached at t = [\d.e-]+ s$/);
  });
  // The hatching: the failed cells' grey shows in the panel that has them.
  const withFailures = capped.findIndex((m) => m.failed.length > 0);
  const layout = await page.evaluate(async () => (await import('./map.js')).mapLayout());
  const grey = await page.evaluate(({ x, y }) => {
    const data = document.getElementById('map').getContext('2d').getImageData(x.start, y.start, x.end - x.start, y.end - y.start).data;
    let count = 0;
    for (let i = 0; i < data.length; i += 4) if (data[i] === 222 && data[i + 1] === 222 && data[i + 2] === 222) count += 1;
    return count;
  }, layout[withFailures]);
  assert.ok(grey > 20, `hatched cells drawn (${grey} grey pixels)`);
  // Hover over a failed cell: the readout says why it failed.
  const { index, message } = capped[withFailures].failed[0];
  const [i, j] = [Math.floor(index / 16), index % 16];
  await page.locator('#map').scrollIntoViewIfNeeded();
  const box = await page.locator('#map').boundingBox();
  const scale = box.width / (await page.$eval('#map', (c) => c.width));
  const { x, rows } = layout[withFailures];
  await page.mouse.move(box.x + (x.start + ((j + 0.5) * (x.end - x.start)) / 16) * scale, box.y + ((rows[i] + rows[i + 1]) / 2) * scale);
  const name = capped[withFailures].name.toUpperCase();
  const said = await page.locator('#map-hover').textContent();
  assert.ok(said.includes(`${name}: failed — ${message}`), said);
  // From the keyboard: the arrows bring the cursor (from the middle cell) onto it.
  await page.locator('#map').focus();
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('ArrowDown');
  for (let k = 8; k < i; k += 1) await page.keyboard.press('ArrowUp');
  for (let k = 8; k > i; k -= 1) await page.keyboard.press('ArrowDown');
  for (let k = 8; k < j; k += 1) await page.keyboard.press('ArrowRight');
  for (let k = 8; k > j; k -= 1) await page.keyboard.press('ArrowLeft');
  const keyed = await page.locator('#map-hover').textContent();
  assert.ok(keyed.includes(`${name}: failed — ${message}`), keyed);
  await page.locator('#map').screenshot({ path: join(SHOTS, 'map-failed-cells.png') });
  await context.close();
  assert.deepEqual(problems, []);
});

test('the map\'s progress line says the time left while it runs', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  await page.getByLabel('Resolution').selectOption('128');
  // 128 × 128 cells for NPD and PD: long enough to be past the estimate's first 400 ms and 1 %.
  const line = /^Computing 32768 simulations \(NPD, PD; 128 × 128\)… about \d+ (s|min|h) left$/;
  await page.waitForFunction((p) => new RegExp(p).test(document.getElementById('map-status').textContent), line.source, { timeout: 120_000, polling: 50 });
  const progress = await page.$eval('#map-progress', (p) => p.value);
  assert.ok(progress > 0 && progress < 1, `the bar is under way, at ${progress}`);
  await page.getByRole('button', { name: 'Cancel' }).click();
  assert.equal(await page.locator('#map-status').textContent(), 'Cancelled.');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the map says where: each contender\'s worst cell in the status, ringed, and loaded by its button as the map reported it', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=serial`);
  await page.getByLabel('Resolution').selectOption('16');
  const status = await mapped(page, /^serial · 16 × 16 cells per contender: \d+ ms for 512 simulations/);
  const { worst, result } = await page.evaluate(async () => {
    const m = await import('./map.js');
    const r = m.mapResult();
    return { worst: m.mapWorst(), result: { d0: [...r.d0], steps: [...r.steps], pd: [...r.maps[1].overshootPct] } };
  });
  assert.deepEqual(worst.map((w) => w.name), ['NPD', 'PD']);
  // The status names each worst cell where the result has it, and it is the map's largest.
  const pd = worst[1];
  assert.equal(pd.value, Math.max(...result.pd));
  const minus = (v) => v.toFixed(2).replace(/^-/, '−');
  const m = (v) => String(Number(v.toPrecision(4)));
  for (const w of worst) {
    assert.ok(status.includes(`${w.name} ${w.value.toFixed(2)} % at d0 = ${minus(result.d0[w.j])} rad, m = ${m(result.steps[w.i])} rad`), `${w.name} in ${status}`);
  }
  assert.match(status, /worst overshoot NPD [\d.]+ % at d0 = −?[\d.]+ rad, m = [\d.]+ rad; PD [\d.]+ % at d0 = −?[\d.]+ rad, m = [\d.]+ rad/);
  // Each panel rings its worst cell: pure black and white pixels on a circle around the cell.
  const ring = await page.evaluate(async (all) => {
    const { cellRect } = await import('./map-worst.js');
    const { mapLayout, mapResult } = await import('./map.js');
    const canvas = document.getElementById('map');
    const ctx = canvas.getContext('2d');
    const dpr = window.devicePixelRatio || 1;
    return mapLayout().map((panel, k) => {
      const r = cellRect(panel, mapResult(), all[k].i, all[k].j);
      const radius = Math.max(r.w, r.h) / 2 + 4 * dpr;
      const [cx, cy] = [r.left + r.w / 2, r.top + r.h / 2];
      let black = 0;
      let white = 0;
      for (let a = 0; a < 2 * Math.PI; a += Math.PI / 16) {
        const d = ctx.getImageData(Math.round(cx + radius * Math.cos(a)) - 2, Math.round(cy + radius * Math.sin(a)) - 2, 5, 5).data;
        for (let p = 0; p < d.length; p += 4) {
          if (d[p] < 10 && d[p + 1] < 10 && d[p + 2] < 10) black += 1;
          if (d[p] > 245 && d[p + 1] > 245 && d[p + 2] > 245) white += 1;
        }
      }
      return { black, white };
    });
  }, worst);
  for (const [k, r] of ring.entries()) assert.ok(r.black > 32 && r.white > 32, `panel ${k} rings its worst cell: ${JSON.stringify(r)}`);

  // The button loads PD's worst cell: the view's q0 and step are the cell's, and PD's overshoot
  // in the table is the map's worst within the difference of the grids (401 samples against 1001:
  // the map's maximum is taken on the coarser grid) and the two decimals shown.
  // The view on screen is the cell's once it is computed (its table filled in the same update).
  const shownAt = async (i, j) => {
    let s;
    for (let tries = 0; tries < 200; tries += 1) {
      s = await page.evaluate(async () => (await import('./app.js')).page.shown());
      if (s.q0[1] === result.d0[j] && s.steps[0] === result.steps[i]) break;
      await page.waitForTimeout(50);
    }
    return s;
  };
  await page.getByRole('button', { name: 'Load worst case of PD' }).click();
  const shown = await shownAt(pd.i, pd.j);
  assert.deepEqual([shown.q0, shown.steps], [[0, result.d0[pd.j]], [result.steps[pd.i]]]);
  // The table is written once on screen or at an idle moment (table[data-stale] meanwhile).
  const table = await tableOf(page);
  assert.equal(table.length, 4, 'one step, two joints, two contenders');
  const inTable = Math.max(...table.filter(([name]) => name === 'PD').map((row) => Number(row[3])));
  assert.ok(Math.abs(inTable - pd.value) <= 0.01 + 0.01 * pd.value, `table ${inTable} %, map ${pd.value} %`);
  await page.getByRole('button', { name: 'Load worst case of NPD' }).click();
  const npd = worst[0];
  const cellOf = (s) => [s.q0, s.steps];
  const again = await shownAt(npd.i, npd.j);
  assert.deepEqual(cellOf(again), [[0, result.d0[npd.j]], [result.steps[npd.i]]]);
  await page.locator('#uniformity').screenshot({ path: join(SHOTS, 'map-worst.png') });
  assert.deepEqual(problems, []);
  await context.close();
});
