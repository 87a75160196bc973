// The page on a phone (390 × 844 CSS px, Debian's Chromium): the uniformity map's labels never
// overlap (their boxes, from the layout the core returns, against the text as the browser
// measures it), the Controls button covers no content, closed or open, and the design panel's
// tables fit its width.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { start, SHOTS } from './browser.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

const PHONE = { width: 390, height: 844 };

/** A phone-sized page at devicePixelRatio 2, after its first computed view. */
async function openPhone(query = '') {
  const context = await env.browser.newContext({ viewport: PHONE, deviceScaleFactor: 2, isMobile: true, hasTouch: true });
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  await page.goto(env.base + query);
  await page.waitForFunction(() => /^Computed:/.test(document.getElementById('status').textContent));
  return { page, context, problems };
}

const meets = (a, b) => a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;

for (const [mode, lineup] of [['parallel', ''], ['serial', ''], ['arm', ''], ['parallel', '&c1=npd&c2=pd&c3=pid&c4=seraji']]) {
  test(`at 390 × 844 no two labels of the ${mode} map${lineup ? ' of four contenders' : ''} overlap, each inside its map and holding its text`, async () => {
    const { page, context, problems } = await openPhone(`?mode=${mode}${lineup}`);
    await page.selectOption('#map-resolution', '16');
    await page.locator('#map-run').click();
    await page.waitForFunction(() => /cells per contender/.test(document.getElementById('map-status').textContent), null, { timeout: 60_000 });
    const maps = await page.evaluate(async () => {
      const layout = (await import('./map.js')).mapLayout();
      const ctx = document.createElement('canvas').getContext('2d');
      ctx.font = `${10 * devicePixelRatio}px sans-serif`; // the core's label font, in canvas pixels
      const pad = 2 * devicePixelRatio;
      return layout.map((m) => ({
        x: m.x, y: m.y,
        labels: m.labels.map((l) => ({ text: l.text, x: l.x.start, y: l.y.start, width: l.x.end - l.x.start, height: l.y.end - l.y.start, needs: ctx.measureText(l.text).width + 2 * pad })),
      }));
    });
    assert.ok(maps.length >= 2, `${maps.length} maps`);
    const all = maps.flatMap((m) => m.labels);
    assert.ok(all.some((l) => /stretched/.test(l.text)), `the stretched configuration labelled: ${all.map((l) => l.text)}`);
    for (const m of maps) {
      for (const l of m.labels) {
        assert.ok(l.x >= m.x.start && l.x + l.width <= m.x.end && l.y >= m.y.start && l.y + l.height <= m.y.end, `"${l.text}" inside its map`);
        assert.ok(l.needs <= l.width, `"${l.text}": the box (${l.width} px) holds the text as drawn (${l.needs.toFixed(1)} px)`);
      }
    }
    all.forEach((a, i) => all.slice(i + 1).forEach((b) => assert.ok(!meets(a, b), `"${a.text}" at ${a.x}–${a.x + a.width} meets "${b.text}" at ${b.x}–${b.x + b.width}`)));
    await page.locator('#map').screenshot({ path: join(SHOTS, `phone-map-${mode}${lineup ? '-4' : ''}.png`) });
    assert.deepEqual(problems, []);
    await context.close();
  });
}

/**
 * What lies under the Controls button: the elements at points over its box other than the
 * button, and the content boxes (captions, figures, paragraphs, fields) that meet it: the page's,
 * or with `sheetOnly` the open sheet's (the page behind the sheet is covered by the sheet itself).
 */
function underButton(sheetOnly) {
  const button = document.getElementById('controls-toggle');
  const box = button.getBoundingClientRect();
  const hits = [];
  for (const fx of [0.1, 0.5, 0.9]) {
    for (const fy of [0.2, 0.5, 0.8]) {
      const el = document.elementFromPoint(box.left + fx * box.width, box.top + fy * box.height);
      if (el && !button.contains(el)) hits.push(el.id || el.tagName);
    }
  }
  const sheet = document.getElementById('controls');
  const content = [...(sheetOnly ? sheet : document).querySelectorAll('figcaption, figure, canvas, p, h1, h2, legend, label, input, select, table, .field, fieldset, summary')]
    .filter((el) => !button.contains(el) && el.getClientRects().length);
  const meets = content.filter((el) => {
    const b = el.getBoundingClientRect();
    // A field of the open sheet shows only within the sheet's scrolling box: clipped to it.
    const clip = sheet.contains(el) && sheet.checkVisibility() ? sheet.getBoundingClientRect() : null;
    const r = clip ? { left: b.left, right: b.right, top: Math.max(b.top, clip.top), bottom: Math.min(b.bottom, clip.bottom) } : b;
    if (r.right - r.left <= 0 || r.bottom - r.top <= 0) return false;
    return r.left < box.right && box.left < r.right && r.top < box.bottom && box.top < r.bottom;
  }).map((el) => el.id || `${el.tagName}.${el.className}`);
  return { hits, meets, inView: box.bottom > 0 && box.top < innerHeight, position: getComputedStyle(button).position };
}

test('at 390 × 844 nothing is under the Controls button, closed at every scroll or open over its sheet', async () => {
  const { page, context, problems } = await openPhone();
  const toggle = page.getByRole('button', { name: 'Controls' });
  const height = await page.evaluate(() => document.documentElement.scrollHeight);
  let seen = 0;
  for (let y = 0; y < height; y += 400) {
    await page.evaluate((top) => window.scrollTo(0, top), y);
    const under = await page.evaluate(underButton, false);
    assert.notEqual(under.position, 'fixed', 'closed, the button is in the flow');
    if (!under.inView) continue;
    seen += 1;
    assert.deepEqual(under.hits, [], `at scroll ${y}: only the button under its box`);
    assert.deepEqual(under.meets, [], `at scroll ${y}: no content meets the button`);
  }
  assert.ok(seen >= 1, 'the button was in view');
  // Open: the sheet's head, above the fields that scroll; at every scroll of the sheet.
  await page.evaluate(() => window.scrollTo(0, 0));
  await toggle.click();
  assert.equal(await toggle.getAttribute('aria-expanded'), 'true');
  const sheetHeight = await page.$eval('#controls', (f) => f.scrollHeight);
  for (let y = 0; y < sheetHeight; y += 300) {
    await page.$eval('#controls', (f, top) => { f.scrollTop = top; }, y);
    const under = await page.evaluate(underButton, true);
    assert.ok(under.inView, 'open, the button stays in view');
    assert.deepEqual(under.hits, [], `sheet scrolled ${y}: only the button under its box`);
    assert.deepEqual(under.meets, [], `sheet scrolled ${y}: no field meets the button`);
    const [button, form] = await Promise.all(['#controls-toggle', '#controls'].map((s) => page.locator(s).boundingBox()));
    assert.ok(button.y + button.height <= form.y + 0.5, `the button (bottom ${button.y + button.height}) above the fields (top ${form.y})`);
  }
  await page.screenshot({ path: join(SHOTS, 'phone-sheet-open.png') });
  await toggle.click();
  assert.equal(await page.locator('#controls').isVisible(), false);
  assert.deepEqual(problems, []);
  await context.close();
});

test('at 390 × 844 the design panel\'s tables fit its width: no column clipped', async () => {
  const { page, context, problems } = await openPhone();
  await page.locator('#map-follow').uncheck();
  await page.evaluate(() => { const cancel = document.getElementById('map-cancel'); if (!cancel.disabled) cancel.click(); });
  await page.locator('#design summary').click();
  const fits = () => page.evaluate(() => {
    const panel = document.getElementById('design');
    const inner = panel.getBoundingClientRect().right - parseFloat(getComputedStyle(panel).paddingRight) - parseFloat(getComputedStyle(panel).borderRightWidth);
    return {
      panel: [panel.scrollWidth, panel.clientWidth],
      page: [document.documentElement.scrollWidth, document.documentElement.clientWidth],
      tables: [...panel.querySelectorAll('table')].filter((t) => t.getClientRects().length).map((t) => {
        const box = t.parentElement;
        const scrolls = getComputedStyle(box).overflowX === 'auto' && box.getBoundingClientRect().right <= inner + 0.5;
        return { id: t.id, right: t.getBoundingClientRect().right, inner, fits: t.getBoundingClientRect().right <= inner + 0.5, scrolls };
      }),
    };
  });
  // Every law's ranges table (Armstrong's has the most rows and the longest names).
  for (const law of await page.$eval('#design-law', (s) => [...s.options].map((o) => o.value))) {
    await page.selectOption('#design-law', law);
    const f = await fits();
    assert.ok(f.panel[0] <= f.panel[1], `${law}: the panel does not scroll sideways (${f.panel})`);
    assert.ok(f.page[0] <= f.page[1], `${law}: the page does not scroll sideways (${f.page})`);
    for (const t of f.tables) assert.ok(t.fits, `${law}: ${t.id} ends at ${t.right}, inside the panel's ${t.inner}`);
  }
  await page.selectOption('#design-law', 'npd');
  await page.getByLabel('d0 points').fill('3');
  await page.getByLabel('Step points').fill('2');
  await page.getByLabel('Budget').fill('12');
  await page.getByRole('button', { name: 'Design gains' }).click();
  await page.waitForFunction(() => !document.getElementById('design-result').hidden, null, { timeout: 120_000 });
  const f = await fits();
  assert.ok(f.tables.some((t) => t.id === 'design-answer'), 'the answer is shown');
  assert.ok(f.panel[0] <= f.panel[1], `the panel does not scroll sideways (${f.panel})`);
  for (const t of f.tables) assert.ok(t.fits || t.scrolls, `${t.id} ends at ${t.right}, inside the panel's ${t.inner} or in its scroll box`);
  await page.locator('#design').screenshot({ path: join(SHOTS, 'phone-design.png') });
  assert.deepEqual(problems, []);
  await context.close();
});
