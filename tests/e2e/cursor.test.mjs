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
  await page.locator('#torque').scrollIntoViewIfNeeded(); // below the fold in two columns of 4:3 charts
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
    const m = await import('./pkg/sepa_lite.js');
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

test('the robot view draws the linkage and poses it at the cursor time', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  const robot = page.locator('canvas[aria-label*="robot"]');
  assert.equal(await robot.count(), 1);
  assert.match(await robot.getAttribute('aria-label'), /inferred from eq\. 9/);
  assert.match(await page.locator('.plots').textContent(), /Linkage inferred from eq\. 9 \(the paper's reference 16 is not available\)/);
  const chart = await picture(page, 'canvas#robot');
  assert.ok(chart.inked / chart.total > 0.02, `the robot chart has drawn pixels (${chart.inked} of ${chart.total})`);
  const at0 = await picture(page, overlay('robot'));
  assert.ok(at0.inked > 200, `the posed linkage is drawn on the overlay (${at0.inked} px)`);
  await setTime(page, 0.6);
  const at06 = await picture(page, overlay('robot'));
  assert.notEqual(at06.hash, at0.hash, 'the pose follows Time');
  assert.equal((await picture(page, 'canvas#robot')).hash, chart.hash, 'the robot chart itself is not redrawn');
  await page.screenshot({ path: join(SHOTS, 'robot.png') });
  assert.deepEqual(problems, []);
  await context.close();
});

test('the robot view follows the focus when the line-up shrinks under it', async () => {
  // Focus on PD (the second contender), then leave NPD alone: the edit draws the robot before
  // the cursor reads the new runs, with an index the new line-up does not have.
  const { page, problems, context } = await open(env.browser, env.base);
  const labels = await page.$$eval('#focus option', (os) => os.map((o) => o.textContent));
  await page.selectOption('#focus', { label: labels.find((l) => l.startsWith('PD')) });
  await page.$eval('#status', (s) => { delete s.dataset.computeMs; });
  await page.selectOption('#controller', 'npd');
  await page.waitForFunction(() => document.getElementById('status').dataset.computeMs !== undefined);
  const status = await page.getByRole('status').textContent();
  assert.doesNotMatch(status, /not drawn/, status);
  assert.equal(await page.$eval('#general-error', (e) => e.textContent), '');
  assert.match(await page.$eval('#focus', (s) => s.options[s.selectedIndex].textContent), /^NPD/);
  const chart = await picture(page, 'canvas#robot');
  assert.ok(chart.inked / chart.total > 0.02, `the robot chart is drawn (${chart.inked} of ${chart.total})`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('dragging the end effector sets q0 by inverse kinematics and the plots follow', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  const q0 = async () => [Number(await page.getByLabel('q0 1').inputValue()), Number(await page.getByLabel('q0 2').inputValue())];
  const before0 = { q0: await q0(), response: await picture(page, 'canvas#response'), rows: await table(page) };
  const start = await page.evaluate(async () => (await import('./robot.js')).handlePoint());
  assert.ok(start, 'the robot view has a drag handle at P(q0)');
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i += 1) await page.mouse.move(start.x - 4 * i, start.y + 3 * i);
  await page.mouse.up();
  // Drawn for the dropped q0: the address is written by the update that computed and drew the
  // view (www/view.js), so it carries the form's final q0 only once the plots show it.
  await page.waitForFunction((old) => {
    const linked = new URLSearchParams(location.search).get('q0');
    const form = ['q01', 'q02'].map((id) => Number(document.getElementById(id).value));
    return form.some((q, i) => q !== old[i]) && linked !== null && linked.split(',').map(Number).every((q, i) => q === form[i]);
  }, before0.q0);
  const after0 = { q0: await q0(), response: await picture(page, 'canvas#response'), rows: await table(page) };
  assert.notDeepEqual(after0.q0, before0.q0, 'q0 changed');
  assert.notEqual(after0.response.hash, before0.response.hash, 'the response plot was redrawn for the new q0');
  assert.notDeepEqual(after0.rows, before0.rows, 'the metrics follow');
  // The new q0 puts P where the pointer was released: forward kinematics of the form's q0.
  const landed = await page.evaluate(async () => {
    const { linkagePose } = await import('./pkg/sepa_lite.js');
    const { layouts } = await import('./plots.js');
    const canvas = document.getElementById('robot');
    const box = canvas.getBoundingClientRect();
    const p = layouts.robot.panels[0];
    const [x, y] = linkagePose('parallel', [Number(document.getElementById('q01').value), Number(document.getElementById('q02').value)]).P;
    return {
      x: box.left + (p.x + (x - p.xRange[0]) / (p.xRange[1] - p.xRange[0]) * p.width) * box.width / canvas.width,
      y: box.top + (p.y + p.height - (y - p.yRange[0]) / (p.yRange[1] - p.yRange[0]) * p.height) * box.height / canvas.height,
    };
  });
  const released = { x: start.x - 40, y: start.y + 30 };
  assert.ok(Math.hypot(landed.x - released.x, landed.y - released.y) < 2, `P(q0) at ${JSON.stringify(landed)}, released at ${JSON.stringify(released)}`);
  assert.match(new URL(page.url()).searchParams.get('q0'), /^-?[\d.]+,-?[\d.]+$/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the table says per run how close it came to a flat configuration, and whether overshoot crossed one', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=parallel&controller=both&steps=0.5,1.5&q0=0,0.4`);
  const headers = await page.$$eval('#metrics thead th', (ths) => ths.map((th) => th.textContent));
  assert.ok(headers.some((h) => h.includes('smin = least |sin(q2 − q1)|')), headers.join(' | '));
  assert.ok(headers.includes('smin at t (s)'));
  assert.ok(headers.includes('Crossed a flat configuration its path did not need'));
  const rows = await table(page);
  const expected = await page.evaluate(async () => {
    const m = await import('./pkg/sepa_lite.js');
    const p = new m.Playground();
    return p.compute({ mode: 'parallel', controllers: ['npd', 'pd'], steps: [0.5, 1.5], direction: [1, -1], q0: [0, 0.4], tEnd: 10 })
      .map((r) => r.singularity);
  });
  assert.equal(rows.length, 2 * expected.length);
  rows.forEach((row, k) => {
    const s = expected[k >> 1];
    const [smin, at, crossed] = row.slice(-3);
    assert.equal(smin, s.min.toFixed(3));
    assert.equal(at, s.tMin.toFixed(2));
    assert.equal(crossed, s.crossings > s.pathCrossings ? 'yes (overshoot)' : 'no');
  });
  // d0 = 0.4 rad and direction (1, −1): d moves by −2m, so both steps' paths cross the
  // stretched rhombus d = 0 (pathCrossings 1): the columns are not all zeros by construction.
  assert.ok(expected.some((s) => s.pathCrossings > 0), JSON.stringify(expected));
  assert.deepEqual(problems, []);
  await context.close();
});
