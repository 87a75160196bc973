// The time cursor, the robot view and drag to explore, in a real browser (Debian's Chromium),
// against www/ served on 127.0.0.1. Screenshots for review land in target/e2e/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { start, open, picture, table, SHOTS } from './browser.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

const RESPONSE = 'canvas#response';
const overlay = (id) => `#${id} + canvas.overlay`;
/** The cursor's slider value, as a number. */
const timeValue = (page) => page.getByLabel('Time', { exact: true }).inputValue().then(Number);

/** Sets the Time slider to `t` as a user's drag of it would (an input event). */
async function setTime(page, t) {
  await page.getByLabel('Time', { exact: true }).evaluate((el, v) => {
    el.value = String(v);
    el.dispatchEvent(new Event('input', { bubbles: true }));
  }, t);
}

test('moving Time moves the cursor on the overlays and leaves the charts\' own pixels alone', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  const slider = page.getByLabel('Time', { exact: true });
  assert.equal(await slider.getAttribute('type'), 'range');
  assert.equal(await slider.getAttribute('max'), '10');
  assert.equal(Number(await slider.getAttribute('step')), 0.01, 'one sample of 1001 over 10 s');
  const chartsBefore = await Promise.all(['response', 'torque', 'phase', 'omega', 'lyapunov'].map((c) => picture(page, `canvas#${c}`)));
  await setTime(page, 1);
  const at1 = await Promise.all(['response', 'phase'].map((c) => picture(page, overlay(c))));
  await setTime(page, 4);
  const at4 = await Promise.all(['response', 'phase'].map((c) => picture(page, overlay(c))));
  assert.ok(at1[0].inked > 0, 'the cursor line is drawn on the response overlay');
  assert.notEqual(at1[0].hash, at4[0].hash, 'the response overlay changes with Time');
  assert.notEqual(at1[1].hash, at4[1].hash, 'the phase markers move with Time');
  const chartsAfter = await Promise.all(['response', 'torque', 'phase', 'omega', 'lyapunov'].map((c) => picture(page, `canvas#${c}`)));
  chartsAfter.forEach((p, i) => assert.equal(p.hash, chartsBefore[i].hash, `chart ${i} not redrawn by the cursor`));
  // The line sits where the response chart's layout puts t = 4 s.
  const column = await page.evaluate(async () => {
    const { layouts } = await import('./plots.js');
    const p = layouts.response.panels[0];
    return Math.round(p.x + (4 - p.xRange[0]) / (p.xRange[1] - p.xRange[0]) * p.width);
  });
  const inked = await page.$eval(overlay('response'), (c, x) => {
    const d = c.getContext('2d').getImageData(x - 1, 0, 3, c.height).data;
    let n = 0;
    for (let i = 3; i < d.length; i += 4) if (d[i] > 0) n += 1;
    return n;
  }, column);
  assert.ok(inked > 100, `the overlay is inked at the column of t = 4 s (${inked} px)`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the arrow keys step the cursor by one sample', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  await setTime(page, 2);
  await page.getByLabel('Time', { exact: true }).focus();
  await page.keyboard.press('ArrowRight');
  assert.ok(Math.abs((await timeValue(page)) - 2.01) < 1e-9, `${await timeValue(page)}`);
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  assert.ok(Math.abs((await timeValue(page)) - 1.99) < 1e-9, `${await timeValue(page)}`);
  assert.match(await page.locator('#readout').textContent(), /^t = 1\.990 s/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('Play advances the cursor and Pause stops it', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  assert.equal(await timeValue(page), 0);
  await page.getByLabel('Speed').selectOption('2');
  await page.getByRole('button', { name: 'Play' }).click();
  await page.waitForTimeout(400);
  const playing = await timeValue(page);
  assert.ok(playing > 0.1, `the cursor advanced to ${playing} s`);
  assert.equal(await page.locator('#readout').getAttribute('aria-live'), 'off', 'no announcement per frame');
  await page.getByRole('button', { name: 'Pause' }).click();
  const paused = await timeValue(page);
  assert.ok(paused >= playing);
  await page.waitForTimeout(300);
  assert.equal(await timeValue(page), paused, 'constant while paused');
  assert.equal(await page.getByRole('button', { name: 'Play' }).count(), 1, 'the button reads Play again');
  assert.equal(await page.locator('#readout').getAttribute('aria-live'), 'polite');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a drag across a time-axis chart moves the cursor to the time under the pointer', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  const target = await page.evaluate(async () => {
    const { layouts } = await import('./plots.js');
    const canvas = document.getElementById('torque');
    const box = canvas.getBoundingClientRect();
    const p = layouts.torque.panels[1];
    const css = (px) => px * box.width / canvas.width;
    const at = (t) => box.left + css(p.x + (t - p.xRange[0]) / (p.xRange[1] - p.xRange[0]) * p.width);
    return { x3: at(3), x6: at(6), y: box.top + css(p.y + p.height / 2) };
  });
  await page.mouse.move(target.x3, target.y);
  await page.mouse.down();
  assert.ok(Math.abs((await timeValue(page)) - 3) < 0.03, `pressed at t = 3 s, got ${await timeValue(page)}`);
  await page.mouse.move(target.x6, target.y, { steps: 5 });
  await page.mouse.up();
  assert.ok(Math.abs((await timeValue(page)) - 6) < 0.03, `dragged to t = 6 s, got ${await timeValue(page)}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the readout shows the focused run at the cursor sample', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  await setTime(page, 0.73);
  // The first NPD run is focused by default; pick the third run (NPD, m = 1 rad) instead.
  assert.match(await page.getByLabel('Focus').locator('option:checked').textContent(), /^NPD · m = 0.25 rad$/);
  await page.getByLabel('Focus').selectOption('2');
  const text = await page.locator('#readout').textContent();
  assert.match(text, /^t = 0\.730 s · NPD, m = 1 rad: /);
  const number = (name) => Number(text.match(new RegExp(`${name} = \\(([-\\d.e+]+), ([-\\d.e+]+)\\)`)).slice(1, 3)[1]);
  // The same run from a fresh engine through the JS API: q2, q̇2 and Ω2 at sample 73.
  const expected = await page.evaluate(async () => {
    const m = await import('./pkg/sepa.js');
    const p = new m.Playground();
    p.compute({ mode: 'parallel', controllers: ['npd', 'pd'], steps: [0.25, 0.5, 1, 1.5, 2], direction: [1, -1], q0: [0, Math.PI / 2], tEnd: 10 });
    const run = p.series(2);
    return { law: run.law, step: run.step, t: run.t[73], q: run.q[1][73], qdot: run.qdot[1][73], omega: run.omega[1][73] };
  });
  assert.deepEqual([expected.law, expected.step], ['npd', 1]);
  assert.ok(Math.abs(expected.t - 0.73) < 1e-12);
  for (const [name, v] of [['q', expected.q], ['q̇', expected.qdot], ['Ω', expected.omega]]) {
    assert.ok(Math.abs(number(name) - v) <= 5e-5 + 1e-3 * Math.abs(v), `${name}2: readout ${number(name)}, series ${v}`);
  }
  assert.deepEqual(problems, []);
  await context.close();
});
