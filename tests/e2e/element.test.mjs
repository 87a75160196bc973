// <sepa-chart> and the anywidget front end (www/sepa-element.js, SPEC §19) in Chromium: elements on
// a plain HTML page draw, share one wasm instance and redraw on an attribute change; the element
// draws the pixels of the page's view=; the anywidget render draws and follows change:query; and
// dist/sepa-element.js alone in a static folder works with no other request.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { copyFileSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { bundleElement } from '../../scripts/bundle-element.mjs';
import { serve } from '../../scripts/static-server.mjs';
import { CHROMIUM, CHROMIUM_ARGS, ROOT, SHOTS, open, picture, start } from './browser.mjs';

const DIST = join(ROOT, 'dist', 'sepa-element.js');
const QUERY = 'mode=redundant&controller=both&kp=9,9&kv=4.5,3.25&steps=0.5,1&tend=10';

let env;
before(async () => {
  bundleElement(join(ROOT, 'www'), DIST);
  env = await start();
});
after(async () => { await env?.close(); });

/**
 * A page at `url` whose HTML is `body` (served by the test, beside www/'s modules), counting the
 * wasm instantiations and the requests, and collecting errors.
 */
async function plain(browser, url, body, { dpr = 1 } = {}) {
  const context = await browser.newContext({ viewport: { width: 1200, height: 900 }, deviceScaleFactor: dpr });
  const page = await context.newPage();
  const problems = [];
  const requests = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('request', (r) => requests.push(r.url()));
  await page.addInitScript(() => {
    window.wasmInstances = 0;
    const instantiate = WebAssembly.instantiate;
    WebAssembly.instantiate = function (...args) {
      window.wasmInstances += 1;
      return instantiate.apply(this, args);
    };
    window.firstDraw = null;
    document.addEventListener('sepa:drawn', () => { window.firstDraw ??= performance.now(); }, { capture: true });
  });
  await page.route(url, (route) => route.fulfill({ contentType: 'text/html; charset=utf-8', body }));
  await page.goto(url);
  return { page, problems, requests, context };
}

const html = (script, elements) => `<!doctype html><html lang="en"><meta charset="utf-8"><title>sepa-chart</title>
<body style="margin: 0">${elements}<script type="module" src="${script}"></script></body></html>`;

/** Waits until element `selector` has drawn more than `count` times; returns its drawCount. */
async function drawnBeyond(page, selector, count = 0) {
  await page.waitForFunction(([s, n]) => (document.querySelector(s)?.drawCount ?? 0) > n, [selector, count]);
  return page.$eval(selector, (e) => e.drawCount);
}

/** The drawn pixels of an element's canvas (inked count and hash, as browser.mjs's picture). */
function pixels(page, selector) {
  return page.$eval(selector, (e) => {
    const { width, height } = e.canvas;
    const data = e.canvas.getContext('2d').getImageData(0, 0, width, height).data;
    let inked = 0;
    let hash = 2166136261;
    for (let i = 0; i < data.length; i += 4) {
      if (data[i] < 250 || data[i + 1] < 250 || data[i + 2] < 250) inked += 1;
      hash = Math.imul(hash ^ (data[i] + 3 * data[i + 1] + 7 * data[i + 2]), 16777619) >>> 0;
    }
    return { inked, total: width * height, hash, width, height };
  });
}

/** The blocks of `file` (docs/book/…) fenced as ```{name} …: their bodies, in order. */
function fenced(file, name) {
  const text = readFileSync(join(ROOT, 'docs', 'book', file), 'utf8');
  return [...text.matchAll(new RegExp(`^\`\`\`\\{${name}\\}[^\\n]*\\n([\\s\\S]*?)^\`\`\`$`, 'gm'))].map((m) => m[1]);
}

/** The accessible name of canvas `id` in www/index.html. */
function pageLabel(id) {
  const m = new RegExp(`<canvas id="${id}" aria-label="([^"]*)"`).exec(readFileSync(join(ROOT, 'www', 'index.html'), 'utf8'));
  return m[1];
}

test('two elements on a plain page draw, share one wasm instance and redraw on an attribute change', async () => {
  const url = `${env.base}two-charts.html`;
  const { page, problems, requests, context } = await plain(env.browser, url, html('./sepa-element.js',
    `<sepa-chart id="a" mode="serial" kp="9,9" steps="0.5,1" style="width: 600px; height: 340px"></sepa-chart>
     <sepa-chart id="b" mode="parallel" view="phase" style="width: 600px; height: 340px"></sepa-chart>`));
  await drawnBeyond(page, '#a');
  await drawnBeyond(page, '#b');
  const [a, b] = [await pixels(page, '#a'), await pixels(page, '#b')];
  assert.ok(a.inked / a.total > 0.02 && b.inked / b.total > 0.02, `ink on both canvases (${a.inked}, ${b.inked})`);
  assert.notEqual(a.hash, b.hash);
  assert.deepEqual([a.width, a.height], [600, 340], 'sized by its box');
  assert.equal(await page.evaluate(() => window.wasmInstances), 1, 'one wasm instance for both');
  assert.equal(requests.filter((u) => u.endsWith('.wasm')).length, 1, 'the wasm fetched once');
  // The canvases are labelled as on the page.
  assert.equal(await page.$eval('#a', (e) => e.canvas.getAttribute('aria-label')), pageLabel('response'));
  assert.equal(await page.$eval('#b', (e) => e.canvas.getAttribute('aria-label')), pageLabel('phase'));
  assert.equal(await page.$eval('#a', (e) => e.canvas.getAttribute('role')), 'img');

  const drawsB = await page.$eval('#b', (e) => e.drawCount);
  const drawsA = await page.$eval('#a', (e) => e.drawCount);
  await page.$eval('#a', (e) => { e.setAttribute('kp', '30,9'); e.setAttribute('steps', '1'); });
  await drawnBeyond(page, '#a', drawsA);
  assert.equal(await page.$eval('#a', (e) => e.drawCount), drawsA + 1, 'two attributes changed together: one redraw');
  assert.notEqual((await pixels(page, '#a')).hash, a.hash, 'the new gains are drawn');
  assert.equal(await page.$eval('#b', (e) => e.drawCount), drawsB, 'the other element is left alone');
  // A camel-case parameter arrives lower-cased by HTML and is read by its permalink name.
  await page.$eval('#b', (e) => e.setAttribute('torqueLimit', '1,1,1'));
  await drawnBeyond(page, '#b', drawsB);
  assert.match(await page.$eval('#b', (e) => e.query), /torqueLimit=1%2C1%2C1/);
  assert.notEqual((await pixels(page, '#b')).hash, b.hash, 'the torque limit is drawn');
  // A resize redraws at the new size; a refused value says so on the canvas and in the note.
  await page.$eval('#b', (e) => { e.style.width = '500px'; });
  await page.waitForFunction(() => document.querySelector('#b').canvas.width === 500);
  const drawsA2 = await page.$eval('#a', (e) => e.drawCount);
  await page.$eval('#a', (e) => e.setAttribute('kp', '9,-3'));
  await drawnBeyond(page, '#a', drawsA2);
  assert.match(await page.$eval('#a', (e) => e.shadowRoot.querySelector('[role=status]').textContent), /kp\[1\] must be > 0, got -3|Kp 2/);
  // Moved in the page (disconnected, its experiment freed, then connected): drawn again.
  const drawsB2 = await page.$eval('#b', (e) => e.drawCount);
  await page.$eval('#b', (e) => document.body.prepend(e));
  await drawnBeyond(page, '#b', drawsB2);
  assert.equal((await pixels(page, '#b')).inked > 0, true);
  assert.equal(await page.evaluate(() => window.wasmInstances), 1, 'still one wasm instance');
  await page.screenshot({ path: join(SHOTS, 'element-two.png') });
  assert.deepEqual(problems, []);
  await context.close();
});

test('an element draws the pixels of the page’s view= for the same parameters and size', async () => {
  for (const view of ['phase', 'robot']) {
    const { page, context } = await open(env.browser, `${env.base}?${QUERY}&view=${view}`, { dpr: 2 });
    const shown = await picture(page, `#${view}`);
    const box = await page.$eval(`#${view}`, (c) => [c.clientWidth, c.clientHeight]);
    await context.close();
    const url = `${env.base}same-pixels.html`;
    const attributes = [...new URLSearchParams(`${QUERY}&view=${view}`)].map(([k, v]) => `${k}="${v}"`).join(' ');
    const el = await plain(env.browser, url, html('./sepa-element.js',
      `<sepa-chart id="c" ${attributes} style="width: ${box[0]}px; height: ${box[1]}px"></sepa-chart>`), { dpr: 2 });
    await drawnBeyond(el.page, '#c');
    const drawn = await pixels(el.page, '#c');
    assert.deepEqual([drawn.width, drawn.height], [shown.width, shown.height], `${view}: the same canvas size`);
    assert.equal(drawn.hash, shown.hash, `${view}: the same pixels as view=${view}`);
    assert.deepEqual(el.problems, []);
    await el.context.close();
  }
});

test('view=map sweeps and draws the page’s map, its parameters read as a link’s', async () => {
  const query = 'mode=serial&controller=npd&mapDirection=1,1&view=map';
  const { page, context } = await open(env.browser, `${env.base}?${query}`, { dpr: 1 });
  await page.waitForFunction(() => /64 × 64 cells per contender: \d+ ms/.test(document.getElementById('map-status').textContent), null, { timeout: 120_000 });
  const shown = await picture(page, '#map');
  const box = await page.$eval('#map', (c) => [c.clientWidth, c.clientHeight]);
  await context.close();
  const attributes = [...new URLSearchParams(query)].map(([k, v]) => `${k}="${v}"`).join(' ');
  const el = await plain(env.browser, `${env.base}map.html`, html('./sepa-element.js',
    `<sepa-chart id="m" ${attributes} style="width: ${box[0]}px; height: ${box[1]}px"></sepa-chart>`));
  await el.page.waitForFunction(() => (document.querySelector('#m')?.drawCount ?? 0) > 0, null, { timeout: 120_000 });
  const drawn = await pixels(el.page, '#m');
  assert.ok(drawn.inked / drawn.total > 0.2, `map drawn (${drawn.inked} of ${drawn.total})`);
  assert.equal(drawn.hash, shown.hash, 'the same pixels as view=map');
  assert.equal(await el.page.$eval('#m', (e) => e.canvas.getAttribute('aria-label')), pageLabel('map'));
  // A refused choice keeps its default (the map stays, no sweep again) and says so.
  const draws = await el.page.$eval('#m', (e) => e.drawCount);
  await el.page.$eval('#m', (e) => e.setAttribute('mapAxis', 'bogus'));
  await drawnBeyond(el.page, '#m', draws);
  assert.match(await el.page.$eval('#m', (e) => e.shadowRoot.querySelector('[role=status]').textContent), /mapAxis=“bogus” is not one of step, controlRate, encoder, torqueLimit/);
  assert.equal((await pixels(el.page, '#m')).hash, shown.hash);
  assert.deepEqual(el.problems, []);
  await el.context.close();
});

test('the anywidget front end draws the model’s query and redraws on change:query', async () => {
  // The state the MyST page's first {anywidget} directive gives.
  const state = JSON.parse(fenced('sepa-chart.md', 'anywidget')[0]);
  const url = `${env.base}widget.html`;
  const { page, problems, context } = await plain(env.browser, url, `<!doctype html><html lang="en"><meta charset="utf-8"><title>widget</title>
<body><div id="out" style="width: 640px"></div><script type="module">
import widget from './sepa-element.js';
const listeners = {};
const model = {
  query: ${JSON.stringify(state.query)},
  get(key) { return key === 'query' ? this.query : undefined; },
  on(name, f) { (listeners[name] ??= []).push(f); },
  off(name, f) { listeners[name] = (listeners[name] ?? []).filter((g) => g !== f); },
  set(query) { this.query = query; for (const f of listeners['change:query'] ?? []) f(); },
};
window.model = model;
window.listeners = listeners;
window.cleanup = widget.render({ model, el: document.getElementById('out') });
</script></body></html>`);
  await drawnBeyond(page, '#out sepa-chart');
  const first = await pixels(page, '#out sepa-chart');
  assert.ok(first.inked / first.total > 0.02, `drawn (${first.inked} of ${first.total})`);
  assert.equal(first.width, 640, 'as wide as the widget’s box');
  await page.evaluate(() => window.model.set('mode=serial&view=phase&kp=20,20'));
  await drawnBeyond(page, '#out sepa-chart', 1);
  const second = await pixels(page, '#out sepa-chart');
  assert.notEqual(second.hash, first.hash, 'redrawn for the new query');
  assert.equal(await page.$eval('#out sepa-chart', (e) => e.canvas.getAttribute('aria-label')), pageLabel('phase'));
  // The cleanup render returns stops following the model and removes the chart.
  await page.evaluate(() => window.cleanup());
  assert.equal(await page.evaluate(() => (window.listeners['change:query'] ?? []).length), 0);
  assert.equal(await page.$('#out sepa-chart'), null);
  assert.deepEqual(problems, []);
  await context.close();
});

test('dist/sepa-element.js copied alone into a static folder draws the Quarto snippet, with no other request', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'sepa-book-'));
  copyFileSync(DIST, join(dir, 'sepa-element.js'));
  // The page is docs/book/sepa-chart.qmd's HTML block, as Quarto writes it into its page.
  const [snippet] = fenced('sepa-chart.qmd', '=html');
  writeFileSync(join(dir, 'index.html'), `<!doctype html><html lang="en"><meta charset="utf-8"><link rel="icon" href="data:,"><title>book</title><body>${snippet}</body></html>`);
  const server = await serve(dir, 0);
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
  try {
    const base = `http://127.0.0.1:${server.address().port}/`;
    const context = await browser.newContext({ viewport: { width: 1200, height: 900 } });
    const page = await context.newPage();
    const problems = [];
    const requests = [];
    page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
    page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
    page.on('request', (r) => requests.push(r.url()));
    await page.addInitScript(() => {
      document.addEventListener('sepa:drawn', () => { window.firstDraw ??= performance.now(); }, { capture: true });
    });
    await page.goto(base);
    for (const n of [1, 2]) {
      const selector = `sepa-chart:nth-of-type(${n})`;
      await drawnBeyond(page, selector);
      const drawn = await pixels(page, selector);
      assert.ok(drawn.inked / drawn.total > 0.02, `chart ${n} drawn (${drawn.inked} of ${drawn.total})`);
    }
    const firstDraw = await page.evaluate(() => window.firstDraw);
    console.log(`# dist/sepa-element.js: first draw ${firstDraw.toFixed(0)} ms after navigation (the Quarto snippet, 1200 px wide)`);
    assert.deepEqual(requests, [base, `${base}sepa-element.js`], 'no request but the page and the module');
    assert.deepEqual(problems, []);
    await context.close();
  } finally {
    await browser.close();
    await new Promise((ok) => server.close(ok));
    rmSync(dir, { recursive: true, force: true });
  }
});
