// One chart alone (view=, SPEC §14) and embed=1, in Chromium against www/ on 127.0.0.1.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { start, open, picture, ROOT, SHOTS } from './browser.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

const QUERY = 'mode=redundant&controller=both&kp=9,9&kv=4.5,3.25&lambda=2,2&k=2,2&direction=1,-1&q0=0,1.5707963267948966&steps=0.5,1&tend=10';

test('view=phase shows the phase planes alone, filling the window, with a link to the full playground', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?${QUERY}&view=phase`);
  const phase = await picture(page, '#phase');
  assert.ok(phase.inked / phase.total > 0.02, `phase planes drawn (${phase.inked} of ${phase.total})`);
  const box = await page.$eval('#phase', (c) => ({ w: c.clientWidth, h: c.clientHeight, vw: innerWidth, vh: innerHeight }));
  assert.ok(box.w > 0.9 * box.vw && box.h > 0.8 * box.vh, `the chart fills the window: ${JSON.stringify(box)}`);
  for (const other of ['response', 'torque', 'omega', 'lyapunov', 'map']) {
    assert.equal(await page.locator(`#${other}`).isVisible(), false, `${other} hidden`);
    const painted = await page.$eval(`#${other}`, (c) => c.getContext('2d').getImageData(0, 0, c.width, c.height).data.some((v, i) => i % 4 === 3 && v > 0));
    assert.equal(painted, false, `${other} not drawn`);
  }
  for (const hidden of ['#controls', '#metrics', 'header']) assert.equal(await page.locator(hidden).isVisible(), false, hidden);
  // The status keeps a short text, no timings.
  assert.equal(await page.getByRole('status').textContent(), 'Computed: NPD and PD, 2 steps each (redundant mode)');
  const link = page.getByRole('link', { name: 'Open in the playground' });
  const href = new URL(await link.getAttribute('href'), env.base);
  const wanted = new URLSearchParams(QUERY);
  assert.deepEqual([...href.searchParams].sort(), [...wanted].sort(), 'the same parameters minus view and embed');
  assert.equal(await link.getAttribute('target'), '_top');
  assert.match(page.url(), /view=phase/, 'the address keeps view=');
  await page.screenshot({ path: join(SHOTS, 'view-phase.png') });
  assert.deepEqual(problems, []);
  await context.close();
});

test('view=map computes and draws the map alone; an unknown or missing view says so', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=serial&view=map`);
  await page.waitForFunction(() => /64 × 64 cells per contender: \d+ ms/.test(document.getElementById('map-status').textContent), null, { timeout: 90_000 });
  assert.ok((await picture(page, '#map')).inked > 1000);
  assert.equal(await page.locator('#response').isVisible(), false);
  await context.close();
  // robot: the linkage alone, filling the window, its pose overlay exactly over it (an embed's
  // canvas rule must not size the overlay too, or the live pose is drawn off the chart).
  const robot = await open(env.browser, `${env.base}?mode=serial&view=robot`);
  assert.ok((await picture(robot.page, '#robot')).inked > 1000, 'robot drawn');
  assert.equal(await robot.page.locator('#response').isVisible(), false);
  const boxes = await robot.page.$eval('#robot', (c) => {
    const overlay = c.parentElement.querySelector('canvas.overlay');
    const [a, b] = [c.getBoundingClientRect(), overlay.getBoundingClientRect()];
    return { robot: [a.x, a.y, a.width, a.height], overlay: [b.x, b.y, b.width, b.height], vh: innerHeight };
  });
  assert.deepEqual(boxes.overlay, boxes.robot, 'the overlay covers the robot canvas exactly');
  assert.ok(boxes.robot[3] > 0.6 * boxes.vh && boxes.robot[1] + boxes.robot[3] <= boxes.vh + 1, `the robot fills the window: ${JSON.stringify(boxes)}`);
  await robot.context.close();
  const wrong = await open(env.browser, `${env.base}?view=nyquist`);
  assert.match(await wrong.page.locator('#general-error').textContent(), /view=“nyquist” is not one of response, torque, phase, omega, lyapunov, robot, map/);
  assert.equal(await wrong.page.locator('#controls').isVisible(), true);
  await wrong.context.close();
  assert.deepEqual(problems, []);
});

test('in a real iframe of the README\'s size, and of 400 × 420, the phase chart and its caption are whole', async () => {
  // The README's example, read from README.md: its src, width and height.
  const readme = readFileSync(join(ROOT, 'README.md'), 'utf8');
  const m = /<iframe src="https:\/\/your\.host\/sepa\/\?([^"]*view=phase[^"]*)"\s+width="(\d+)" height="(\d+)"/.exec(readme);
  assert.ok(m, 'the README shows a view=phase iframe');
  const [, query, w, h] = m;
  for (const [width, height] of [[Number(w), Number(h)], [400, 420]]) {
    const context = await env.browser.newContext({ viewport: { width: width + 40, height: height + 40 } });
    const page = await context.newPage();
    await page.setContent(`<iframe src="${env.base}?${query}" width="${width}" height="${height}" style="border: 0"></iframe>`);
    const frame = await (await page.$('iframe')).contentFrame();
    await frame.waitForFunction(() => /^Computed:/.test(document.getElementById('status').textContent));
    await frame.waitForFunction(() => !('stale' in document.getElementById('phase').dataset));
    const r = await frame.evaluate(() => {
      const figure = document.querySelector('figure.chosen');
      const [caption, canvas] = [figure.querySelector('figcaption'), figure.querySelector('canvas')].map((e) => e.getBoundingClientRect());
      return { caption: caption.bottom, canvas: canvas.height, width: canvas.width, vh: innerHeight, vw: innerWidth, overflow: document.documentElement.scrollHeight - innerHeight };
    });
    assert.ok(r.caption <= r.vh, `${width} × ${height}: the caption ends at ${r.caption} px, inside the window's ${r.vh}`);
    assert.equal(r.overflow, 0, `${width} × ${height}: nothing below the window`);
    assert.ok(r.canvas >= 0.5 * r.vh && r.width >= 0.9 * r.vw, `${width} × ${height}: the chart fills the rest (${r.canvas} × ${r.width} px)`);
    await page.screenshot({ path: join(SHOTS, `iframe-phase-${width}x${height}.png`) });
    await context.close();
  }
});
