// The robot's own parameters and the two-link arm (SPEC §17) in a real browser (Debian's
// Chromium): `arm` in the Mode select with its Robot group and its two motors, the robot fields
// in the permalink and a link that reproduces the view, refused robot fields beside their
// inputs, the drag of the arm's tip by its own inverse kinematics, and the arm's map.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { start, open, picture, table, unfold, SHOTS } from './browser.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

const byLabel = (page, label) => page.getByLabel(label, { exact: true });
/** Waits until the view on screen was computed for a link whose query has `key=value`. */
const linked = (page, key, value) => page.waitForFunction(([k, v]) => new URLSearchParams(location.search).get(k) === v, [key, value]);
/** Waits until the status says a view of `mode` was computed. */
const computed = (page, mode) => page.waitForFunction((m) => new RegExp(`^Computed: .*\\(${m} mode\\)`).test(document.getElementById('status').textContent), mode);

test('arm in the Mode select shows its Robot group, draws the arm and limits its two motors', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  const robot = page.getByRole('group', { name: 'Robot', exact: true });
  assert.ok(await byLabel(robot, 'Inertia a').isVisible(), 'the SEPA modes show their inertias');
  assert.equal(await byLabel(robot, 'Inertia a').getAttribute('placeholder'), '1.66');
  assert.equal(await byLabel(robot, 'Coupling c').getAttribute('placeholder'), '0.996');
  assert.equal(await byLabel(robot, 'Mass 1').isVisible(), false, 'the arm\'s fields are hidden');
  await byLabel(page, 'Mode').selectOption('serial');
  await computed(page, 'serial');
  assert.equal(await byLabel(robot, 'Inertia a').getAttribute('placeholder'), '3.156', 'the mode\'s own default');

  await byLabel(page, 'Mode').selectOption('arm');
  await computed(page, 'arm');
  assert.equal(new URL(page.url()).searchParams.get('mode'), 'arm');
  for (const [label, value] of [['Mass 1', '1'], ['Length 2', '1'], ['Centre of mass 1', '0.5'], ['Inertia 2', '0.08333'], ['Gravity', '9.81']]) {
    const field = byLabel(robot, label);
    assert.ok(await field.isVisible(), `${label} shows in mode arm`);
    assert.equal(await field.getAttribute('placeholder'), value, label);
  }
  assert.equal(await byLabel(robot, 'Inertia a').isVisible(), false);
  assert.equal(await byLabel(robot, 'Gravity compensation').isChecked(), true, 'compensated by default');
  const drawn = await picture(page, 'canvas#robot');
  assert.ok(drawn.inked / drawn.total > 0.02, `the arm is drawn (${drawn.inked} of ${drawn.total})`);

  // Two motors: the limits are the shoulder's and the elbow's, and C's field goes.
  await unfold(page, 'Real-time controller'); // folded on a first visit
  await byLabel(page, 'Limit motor torques').check();
  await linked(page, 'torqueLimit', '20,20');
  assert.ok(await byLabel(page, 'Torque limit shoulder').isEnabled());
  assert.ok(await byLabel(page, 'Torque limit elbow').isEnabled());
  assert.equal(await page.locator('#torque-limit-c').isVisible(), false);
  await byLabel(page, 'Torque limit elbow').fill('3');
  await linked(page, 'torqueLimit', '20,3');
  const rows = await table(page);
  assert.ok(rows.some((r) => /elbow \d/.test(r.join(' '))), `the table names the elbow's time at its limit: ${rows[0]}`);
  assert.match(await page.locator('#readout').textContent(), /τ shoulder = .*, τ elbow = .* N·m$/);
  await page.locator('#robot').screenshot({ path: join(SHOTS, 'robot-arm.png') });
  // Back to a SEPA mode: three limits again.
  await byLabel(page, 'Mode').selectOption('parallel');
  await computed(page, 'parallel');
  assert.ok(await byLabel(page, 'Torque limit C').isVisible());
  assert.equal(new URL(page.url()).searchParams.get('torqueLimit').split(',').length, 3);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the robot fields recompute, go into the link by their JSON names, and the link reproduces the view', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=arm`);
  const before0 = await table(page);
  await byLabel(page, 'Mass 2').fill('2');
  await linked(page, 'robot.masses', '1,2');
  const heavier = await table(page);
  assert.notDeepEqual(heavier, before0, 'a heavier second link changes the metrics');
  await byLabel(page, 'Gravity compensation').uncheck();
  await linked(page, 'gravityCompensation', 'false');
  await byLabel(page, 'Length 1').fill('0.8');
  await linked(page, 'robot.lengths', '0.8,1');
  const view = {
    rows: await table(page),
    response: (await picture(page, 'canvas#response')).hash,
    robot: (await picture(page, 'canvas#robot')).hash,
  };
  assert.notDeepEqual(view.rows, heavier, 'gravity left uncompensated changes the metrics');
  // The table's overshoots are the core's for the robot the link names (a row per joint).
  const core = await page.evaluate(async () => {
    const { Playground } = await import('./pkg/sepa_lite.js');
    const rows = new Playground().compute({ mode: 'arm', controllers: ['npd', 'pd'], tEnd: 10,
      robot: { masses: [1, 2], lengths: [0.8, 1] }, gravityCompensation: false });
    return rows.flatMap((r) => r.metrics.map((m) => m.overshootPct.toFixed(2)));
  });
  assert.deepEqual(view.rows.map((r) => r[3]), core);
  const url = page.url();
  const again = await open(env.browser, url);
  assert.equal(await byLabel(again.page, 'Mass 2').inputValue(), '2');
  assert.equal(await byLabel(again.page, 'Length 1').inputValue(), '0.8');
  assert.equal(await byLabel(again.page, 'Gravity compensation').isChecked(), false);
  assert.deepEqual(await table(again.page), view.rows, 'the same metrics');
  assert.equal((await picture(again.page, 'canvas#response')).hash, view.response, 'the same response');
  assert.equal((await picture(again.page, 'canvas#robot')).hash, view.robot, 'the same robot view');
  assert.equal(again.page.url(), url);
  assert.deepEqual([...problems, ...again.problems], []);
  await again.context.close();
  await context.close();
});

test('a SEPA link takes its inertias, coupling and link length; refused robot fields keep their defaults with a message', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=serial&robot.inertia=3,1.2&robot.coupling=0.5&robot.link=1.5`);
  assert.equal(await byLabel(page, 'Inertia b').inputValue(), '1.2');
  assert.equal(await byLabel(page, 'Link length ℓ').inputValue(), '1.5');
  assert.equal(await page.locator('#general-error').textContent(), '');
  // ℓ = 1.5 m scales the linkage: the end effector reaches 3 m.
  const reach = await page.evaluate(async () => {
    const { linkagePose } = await import('./pkg/sepa_lite.js');
    const { P } = linkagePose('serial', [0, 0], { link: 1.5 });
    return Math.hypot(...P);
  });
  assert.equal(reach, 3);
  assert.equal(new URL(page.url()).searchParams.get('robot.link'), '1.5');
  await context.close();

  // The arm's field in a SEPA mode, and a coupling with c² ≥ a·b (M not positive definite).
  const refused = await open(env.browser, `${env.base}?mode=serial&robot.masses=1,1&robot.coupling=5`);
  assert.match(await refused.page.locator('#robot-inertia1-error').textContent(), /^Robot: the link's robot\.masses=“1,1” is not a parameter of the SEPA in mode serial \(inertia, coupling, link\); ignored$/);
  assert.match(await refused.page.locator('#robot-coupling-error').textContent(), /^Coupling c must be such that coupling² < a·b = 3\.67\d* \(M positive definite at every d\), got 5; using the default$/);
  assert.equal(await byLabel(refused.page, 'Coupling c').getAttribute('aria-invalid'), 'true');
  const params = new URL(refused.page.url()).searchParams;
  assert.equal(params.get('robot.coupling'), null, 'the address drops what was refused');
  assert.equal(params.get('robot.masses'), null);
  assert.deepEqual([...problems, ...refused.problems], []);
  await refused.context.close();
});

test('dragging the arm\'s tip sets q0 by its inverse kinematics, with its own link lengths', async () => {
  const robot = { lengths: [0.8, 0.6] };
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=arm&robot.lengths=0.8,0.6`);
  const q0 = async () => [Number(await byLabel(page, 'q0 1').inputValue()), Number(await byLabel(page, 'q0 2').inputValue())];
  const before0 = await q0();
  await page.locator('#robot').scrollIntoViewIfNeeded();
  const start0 = await page.evaluate(async () => (await import('./robot.js')).handlePoint());
  assert.ok(start0, 'the arm has a drag handle at its tip P(q0)');
  await page.mouse.move(start0.x, start0.y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i += 1) await page.mouse.move(start0.x - 4 * i, start0.y + 3 * i);
  await page.mouse.up();
  await page.waitForFunction((old) => {
    const linkedQ0 = new URLSearchParams(location.search).get('q0');
    const form = ['q01', 'q02'].map((id) => Number(document.getElementById(id).value));
    return form.some((q, i) => q !== old[i]) && linkedQ0 !== null && linkedQ0.split(',').map(Number).every((q, i) => q === form[i]);
  }, before0);
  const after0 = await q0();
  assert.ok(after0[1] > 0, `the elbow side of q0 is kept (q2 = ${after0[1]})`);
  // The tip of the arm with l1 = 0.8 m, l2 = 0.6 m at the new q0 is where the pointer was released.
  const landed = await page.evaluate(async (r) => {
    const { linkagePose } = await import('./pkg/sepa_lite.js');
    const { layouts } = await import('./plots.js');
    const canvas = document.getElementById('robot');
    const box = canvas.getBoundingClientRect();
    const p = layouts.robot.panels[0];
    const q = ['q01', 'q02'].map((id) => Number(document.getElementById(id).value));
    const [x, y] = linkagePose('arm', q, r).P;
    const closed = 0.8 * Math.cos(q[0]) + 0.6 * Math.cos(q[0] + q[1]);
    return {
      x: box.left + (p.x + (x - p.xRange[0]) / (p.xRange[1] - p.xRange[0]) * p.width) * box.width / canvas.width,
      y: box.top + (p.y + p.height - (y - p.yRange[0]) / (p.yRange[1] - p.yRange[0]) * p.height) * box.height / canvas.height,
      closedFormError: Math.abs(closed - x),
    };
  }, robot);
  const released = { x: start0.x - 40, y: start0.y + 30 };
  assert.ok(Math.hypot(landed.x - released.x, landed.y - released.y) < 2, `P(q0) at ${JSON.stringify(landed)}, released at ${JSON.stringify(released)}`);
  assert.ok(landed.closedFormError < 1e-12);
  assert.equal(new URL(page.url()).searchParams.get('robot.lengths'), '0.8,0.6', 'the lengths stay in the link');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the arm\'s map: NPD against PD over the elbow\'s start angle, then without gravity compensation', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=arm`);
  /** Waits for a map status that says `pattern` and is not `old`; returns it. */
  const mapped = async (pattern, old = '') => {
    await page.waitForFunction(([p, o]) => {
      const text = document.getElementById('map-status').textContent;
      return text !== o && new RegExp(p).test(text);
    }, [pattern.source, old], { timeout: 120_000 });
    return page.locator('#map-status').textContent();
  };
  await byLabel(page, 'Resolution').selectOption('16');
  const compensated = await mapped(/^arm · 16 × 16 cells per contender: \d+ ms for 512 simulations/);
  const worst = (status) => Object.fromEntries(status.split('worst overshoot ')[1].split(' · ')[0].split('; ')
    .map((part) => /^(.+?) ([\d.]+) % at d0 = /.exec(part)).map((m) => [m[1], Number(m[2])]));
  const withG = worst(compensated);
  assert.ok(withG.NPD < withG.PD, `NPD overshoots less than PD on the compensated arm: ${compensated}`);
  const painted = await picture(page, '#map');
  assert.ok(painted.inked / painted.total > 0.2, 'the map is painted');
  await page.locator('#map').screenshot({ path: join(SHOTS, 'map-arm.png') });
  // The map follows the view: without compensation gravity holds every joint off target.
  await byLabel(page, 'Gravity compensation').uncheck();
  const uncompensated = await mapped(/^arm · 16 × 16 cells per contender: .*worst overshoot/, compensated);
  const withoutG = worst(uncompensated);
  assert.ok(withoutG.PD > withG.PD && withoutG.NPD > withG.NPD, `${compensated} → ${uncompensated}`);
  assert.deepEqual(problems, []);
  await context.close();
});
