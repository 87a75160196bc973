// The "Real-time controller" fieldset (SPEC §12) and the inputs of SPEC §11 in a real browser:
// a control rate redraws the torques (held, as steps) and changes the metrics, a binding torque
// limit fills the Saturated column, a permalink with every field reloads it into the form, and an
// invalid value is refused beside its field with the last plots kept.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { start, open, picture, table, unfold, SHOTS, ROOT } from './browser.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

const TORQUE = 'canvas[aria-label*="torque"]';
const RESPONSE = 'canvas[aria-label*="response"]';
const param = (page, name) => page.evaluate((n) => new URL(location.href).searchParams.get(n), name);
const waitParam = (page, name, value) => page.waitForFunction(([n, v]) => new URL(location.href).searchParams.get(n) === v, [name, value]);
const column = async (page, title) => {
  const headers = await page.$$eval('#metrics thead th', (ths) => ths.map((th) => th.textContent));
  const i = headers.findIndex((h) => h.startsWith(title));
  assert.ok(i >= 0, `a column "${title}" in ${headers.join(' | ')}`);
  return (await table(page)).map((r) => r[i]);
};

test('a control rate redraws the torques as held steps and changes the metrics', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  await unfold(page, 'Real-time controller'); // folded on a first visit
  const before0 = { rows: await table(page), torque: await picture(page, TORQUE), response: await picture(page, RESPONSE) };
  assert.equal(await page.getByLabel('Control rate').inputValue(), '', 'continuous by default');
  assert.deepEqual(await column(page, 'Saturated'), before0.rows.map(() => '—'), 'no limit, no saturation');
  await page.getByLabel('Control rate').fill('100');
  await waitParam(page, 'controlRate', '100');
  assert.match(await page.getByRole('status').textContent(), /^Computed:/);
  const after = { rows: await table(page), torque: await picture(page, TORQUE), response: await picture(page, RESPONSE) };
  assert.notEqual(after.torque.hash, before0.torque.hash, 'the torque chart is redrawn');
  assert.notEqual(after.response.hash, before0.response.hash, 'the held law moves the arm differently');
  assert.notDeepEqual(after.rows, before0.rows, 'the metrics change');
  // The overshoot column (4th) changes for some run, the steps and joints stay.
  assert.deepEqual(after.rows.map((r) => r.slice(0, 3)), before0.rows.map((r) => r.slice(0, 3)));
  assert.ok(after.rows.some((r, i) => r[3] !== before0.rows[i][3]), 'an overshoot differs');
  // A delay of two periods changes them again; back to continuous restores the default view.
  await page.getByLabel('Delay').fill('2');
  await waitParam(page, 'delay', '2');
  assert.notDeepEqual(await table(page), after.rows);
  await page.screenshot({ path: join(SHOTS, 'realtime-100hz-delay2.png'), fullPage: true });
  await page.getByLabel('Delay').fill('0');
  await page.getByLabel('Control rate').fill('');
  await page.waitForFunction(() => !new URL(location.href).searchParams.has('controlRate'));
  assert.deepEqual(await table(page), before0.rows);
  assert.equal((await picture(page, TORQUE)).hash, before0.torque.hash);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a binding torque limit shows its fraction of the run in the Saturated column', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  await unfold(page, 'Real-time controller'); // folded on a first visit
  const free = await picture(page, TORQUE);
  assert.equal(await page.getByLabel('Torque limit A').isDisabled(), true, 'off until the box is checked');
  await page.getByLabel('Limit motor torques').check();
  for (const m of ['A', 'B', 'C']) await page.getByLabel(`Torque limit ${m}`).fill('5');
  await waitParam(page, 'torqueLimit', '5,5,5');
  const saturated = await column(page, 'Saturated');
  // Parallel mode: motors A and B act (C is passive and left out); the 2 rad steps ask for far
  // more than 5 N·m at first.
  assert.ok(saturated.every((s) => /^A [\d.]+ %, B [\d.]+ %$/.test(s)), saturated.join(' | '));
  const fractions = saturated.map((s) => Math.max(...[...s.matchAll(/([\d.]+) %/g)].map((m) => Number(m[1]))));
  assert.ok(fractions.some((f) => f > 0), `some run saturates (${fractions})`);
  assert.ok(fractions.every((f) => f <= 100));
  assert.notEqual((await picture(page, TORQUE)).hash, free.hash, 'the limits are drawn');
  const peaks = (await table(page)).map((r) => Number(r[7]));
  assert.ok(peaks.every((p) => p <= 5 + 1e-9), `peak torques within the limit: ${peaks}`);
  // Unchecked, the limit is off again (the fields keep their values, disabled).
  await page.getByLabel('Limit motor torques').uncheck();
  await page.waitForFunction(() => !new URL(location.href).searchParams.has('torqueLimit'));
  assert.equal(await page.getByLabel('Torque limit B').inputValue(), '5');
  assert.ok((await column(page, 'Saturated')).every((s) => s === '—'));
  // After the uncheck: a full-page screenshot resizes the page, and a click right after it
  // missed the box in Chromium.
  await page.getByLabel('Limit motor torques').check();
  await waitParam(page, 'torqueLimit', '5,5,5');
  await page.screenshot({ path: join(SHOTS, 'realtime-limit5.png'), fullPage: true });
  assert.deepEqual(problems, []);
  await context.close();
});

test('a permalink with every real-time field reloads them into the form', async () => {
  const query = '?mode=serial&controlRate=500&delay=1&encoder=4096&velocityFilterHz=50&torqueLimit=20,25,30&steps=0.5,1';
  const { page, problems, context } = await open(env.browser, `${env.base}${query}`);
  assert.match(await page.getByRole('status').textContent(), /^Computed: NPD and PD, 2 steps each \(serial mode\)$/);
  assert.equal(await page.getByLabel('Control rate').inputValue(), '500');
  assert.equal(await page.getByLabel('Delay').inputValue(), '1');
  assert.equal(await page.getByLabel('Encoder').inputValue(), '4096');
  assert.equal(await page.getByLabel('Velocity filter').inputValue(), '50');
  assert.equal(await page.getByLabel('Limit motor torques').isChecked(), true);
  assert.deepEqual(await Promise.all(['A', 'B', 'C'].map((m) => page.getByLabel(`Torque limit ${m}`).inputValue())), ['20', '25', '30']);
  // The address is rewritten from the view shown: the same values, by their JSON names.
  for (const [name, value] of [['controlRate', '500'], ['delay', '1'], ['encoder', '4096'], ['velocityFilterHz', '50'], ['torqueLimit', '20,25,30']]) {
    assert.equal(await param(page, name), value, name);
  }
  // Serial mode: all three motors act, each with its fraction.
  assert.ok((await column(page, 'Saturated')).every((s) => /^A [\d.]+ %, B [\d.]+ %, C [\d.]+ %$/.test(s)));
  // The CSV's header carries the conditions (the experiment as sent to the core).
  const csv = await page.evaluate(async () => (await import('./downloads.js')).csvText());
  const experiment = JSON.parse(/^# experiment: (.*)$/m.exec(csv)[1]);
  assert.deepEqual(
    [experiment.controlRate, experiment.delay, experiment.encoder, experiment.velocityFilterHz, experiment.torqueLimit],
    [500, 1, 4096, 50, [20, 25, 30]],
  );
  assert.deepEqual(problems, []);
  await context.close();
});

test('a link whose delay has no rate, or whose rate the core refuses, falls back with a message', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?delay=2&velocityFilterHz=30`);
  assert.match(await page.getByRole('status').textContent(), /^Computed:/);
  assert.match(await page.locator('#delay-error').textContent(), /^Delay: the link's delay=“2” was refused: Delay needs a Control rate/);
  assert.match(await page.locator('#velocity-filter-error').textContent(), /needs an Encoder and a Control rate/);
  assert.equal(await page.getByLabel('Delay').inputValue(), '0');
  assert.equal(await param(page, 'delay'), null);
  await context.close();
  // 10⁵ Hz over the default 10 s is ten times the cap on control instants: the core refuses
  // it; the rate goes back to continuous and its delay with it.
  const second = await open(env.browser, `${env.base}?controlRate=100000&delay=1`);
  assert.match(await second.page.getByRole('status').textContent(), /^Computed:/);
  assert.match(await second.page.locator('#control-rate-error').textContent(), /^Control rate must be such that controlRate·tEnd ≤ 100000 control instants a run \(tEnd = 10\), got 100000; using the default$/);
  assert.equal(await second.page.getByLabel('Control rate').inputValue(), '');
  assert.equal(await second.page.getByLabel('Delay').inputValue(), '0');
  assert.deepEqual([...problems, ...second.problems], []);
  await second.context.close();
});

test('an invalid rate or a delay without a rate is refused beside its field and the plots stay', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  await unfold(page, 'Real-time controller'); // folded on a first visit
  const good = { rows: await table(page), torque: await picture(page, TORQUE) };
  await page.getByLabel('Control rate').fill('-5');
  const rate = page.locator('#control-rate-error[role="alert"]');
  await rate.waitFor({ state: 'visible' });
  assert.equal(await rate.textContent(), 'Control rate must be > 0, got -5');
  assert.equal(await page.getByLabel('Control rate').getAttribute('aria-invalid'), 'true');
  assert.ok((await page.getByLabel('Control rate').getAttribute('aria-describedby')).split(' ').includes('control-rate-error'));
  assert.match(await page.getByRole('status').textContent(), /Not recomputed/);
  assert.deepEqual(await table(page), good.rows);
  assert.equal((await picture(page, TORQUE)).hash, good.torque.hash);
  // A delay without a rate: the page's own rule, beside Delay.
  await page.getByLabel('Control rate').fill('');
  await page.getByLabel('Delay').fill('3');
  const delay = page.locator('#delay-error[role="alert"]');
  await delay.waitFor({ state: 'visible' });
  assert.equal(await delay.textContent(), 'Delay needs a Control rate (it counts control periods)');
  assert.match(await page.getByRole('status').textContent(), /Not recomputed/);
  assert.equal((await picture(page, TORQUE)).hash, good.torque.hash);
  // A fractional delay, and a limit past the core's bound beside its own motor's field.
  await page.getByLabel('Control rate').fill('200');
  await page.getByLabel('Delay').fill('1.5');
  await page.locator('#delay-error').waitFor({ state: 'visible' });
  assert.equal(await page.locator('#delay-error').textContent(), 'Delay: enter a whole number of control periods, got 1.5');
  await page.getByLabel('Delay').fill('1');
  await page.getByLabel('Limit motor torques').check();
  await page.getByLabel('Torque limit C').fill('-1');
  await page.locator('#torque-limit-c-error').waitFor({ state: 'visible' });
  assert.equal(await page.locator('#torque-limit-c-error').textContent(), 'Torque limit C must be > 0, got -1');
  await page.getByLabel('Torque limit C').fill('30');
  await waitParam(page, 'torqueLimit', '20,20,30');
  assert.match(await page.getByRole('status').textContent(), /^Computed:/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the reference, the load and a disturbance pulse: set in the form, in the link, refused beside their field', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  await unfold(page, 'Reference, load and disturbance'); // folded on a first visit
  const step = { rows: await table(page), response: await picture(page, RESPONSE) };
  assert.equal(await page.getByLabel('Pulse width').isDisabled(), true, 'a step has no width');
  await page.getByLabel('Reference').selectOption('doublePulse');
  await waitParam(page, 'reference', 'doublePulse');
  assert.equal(await param(page, 'width'), '0.5');
  assert.equal(await param(page, 'gap'), '0.5');
  assert.notEqual((await picture(page, RESPONSE)).hash, step.response.hash, 'the response follows the pulses');
  // A constant load: PD settles off target, so its metrics change.
  await page.getByLabel('Reference').selectOption('step');
  await page.getByLabel('Load 1').fill('2');
  await waitParam(page, 'load', '2,0');
  assert.notDeepEqual(await table(page), step.rows);
  // A disturbance pulse, refused for a negative duration beside its field.
  await page.getByLabel('Disturbance pulse').check();
  await waitParam(page, 'disturbances', '5,0.2,5,0');
  const good = await picture(page, RESPONSE);
  await page.getByLabel('Disturbance for').fill('-1');
  await page.locator('#disturbance-duration-error').waitFor({ state: 'visible' });
  assert.equal(await page.locator('#disturbance-duration-error').textContent(), 'Disturbance for must be > 0, got -1');
  assert.equal((await picture(page, RESPONSE)).hash, good.hash, 'the last plots stay');
  await page.getByLabel('Disturbance 2').fill('-3');
  await page.getByLabel('Disturbance for').fill('0.3');
  await waitParam(page, 'disturbances', '5,0.3,5,-3');
  assert.deepEqual(problems, []);
  await context.close();

  const query = '?reference=doublePulse&width=0.4&gap=0.8&load=1,-0.5&disturbances=6,0.25,3,-2';
  const linked = await open(env.browser, `${env.base}${query}`);
  assert.match(await linked.page.getByRole('status').textContent(), /^Computed:/);
  const value = (label) => linked.page.getByLabel(label).inputValue();
  assert.equal(await value('Reference'), 'doublePulse');
  assert.deepEqual(await Promise.all(['Pulse width', 'Pulse gap', 'Load 1', 'Load 2'].map(value)), ['0.4', '0.8', '1', '-0.5']);
  assert.equal(await linked.page.getByLabel('Disturbance pulse').isChecked(), true);
  assert.deepEqual(await Promise.all(['Disturbance at', 'Disturbance for', 'Disturbance 1', 'Disturbance 2'].map(value)), ['6', '0.25', '3', '-2']);
  const csv = await linked.page.evaluate(async () => (await import('./downloads.js')).csvText());
  const experiment = JSON.parse(/^# experiment: (.*)$/m.exec(csv)[1]);
  assert.deepEqual(experiment.reference, { kind: 'doublePulse', width: 0.4, gap: 0.8 });
  assert.deepEqual(experiment.load, [1, -0.5]);
  assert.deepEqual(experiment.disturbances, [{ t: 6, duration: 0.25, torque: [3, -2] }]);
  // A width the core refuses falls back to a step, with the message beside Pulse width.
  const refused = await open(env.browser, `${env.base}?reference=doublePulse&width=-1&gap=0.5`);
  assert.match(await refused.page.getByRole('status').textContent(), /^Computed:/);
  assert.equal(await refused.page.locator('#pulse-width-error').textContent(), 'Pulse width must be > 0, got -1; using the default');
  assert.equal(await refused.page.getByLabel('Reference').inputValue(), 'step');
  assert.deepEqual([...linked.problems, ...refused.problems], []);
  await linked.context.close();
  await refused.context.close();
});

test('Export controller downloads the first contender as C and Rust, as sepa export writes them, with a note of the conditions', async () => {
  const query = 'controlRate=500&encoder=4096&velocityFilterHz=50&torqueLimit=20,20,20';
  const { page, problems, context } = await open(env.browser, `${env.base}?${query}`);
  const { readFileSync, mkdtempSync } = await import('node:fs');
  const { execFileSync } = await import('node:child_process');
  const { tmpdir } = await import('node:os');
  const downloads = [];
  page.on('download', (d) => downloads.push(d));
  await page.getByRole('button', { name: 'Export controller' }).click();
  await page.waitForFunction(() => document.getElementById('copy-note').textContent.startsWith('Exported'));
  while (downloads.length < 2) await new Promise((r) => setTimeout(r, 50));
  const files = Object.fromEntries(await Promise.all(downloads.map(async (d) => [d.suggestedFilename(), readFileSync(await d.path(), 'utf8')])));
  assert.deepEqual(Object.keys(files).sort(), ['sepa_controller.h', 'sepa_controller.rs']);
  // The first contender (NPD, the paper's gains) under the view's conditions, byte for byte what
  // the CLI writes for the same law, gains and conditions (the target is not part of the code).
  const dir = mkdtempSync(join(tmpdir(), 'sepa-export-'));
  const scenario = { mode: 'parallel', controller: 'npd', target: [0, 0], controlRate: 500, encoder: 4096, velocityFilterHz: 50, torqueLimit: [20, 20, 20] };
  for (const lang of ['c', 'rust']) {
    execFileSync(join(ROOT, 'target/debug/sepa'), ['export', '-', '--lang', lang, '--out', dir], { input: JSON.stringify(scenario) });
  }
  assert.equal(files['sepa_controller.h'], readFileSync(join(dir, 'sepa_controller.h'), 'utf8'));
  assert.equal(files['sepa_controller.rs'], readFileSync(join(dir, 'sepa_controller.rs'), 'utf8'));
  assert.match(files['sepa_controller.h'], /#define SEPA_TORQUE_LIMIT \{SEPA_R\(20\.0\), SEPA_R\(20\.0\), SEPA_R\(20\.0\)\}/);
  const note = await page.locator('#copy-note').textContent();
  for (const part of ['NPD', 'parallel mode at 500 Hz', 'velocity filter 50 Hz', 'torque limits 20, 20, 20 N·m', '4096-count encoder']) {
    assert.ok(note.includes(part), `${part} in "${note}"`);
  }
  // Without a control rate (the default view) the export is refused beside the button, naming
  // the field.
  await page.goto(env.base);
  await page.waitForFunction(() => /^Computed:/.test(document.getElementById('status').textContent));
  await page.getByRole('button', { name: 'Export controller' }).click();
  assert.match(await page.locator('#copy-note').textContent(), /^Export controller: controlRate must be a rate in Hz/);
  assert.equal(downloads.length, 2);
  assert.deepEqual(problems, []);
  await context.close();
});
