// The line-up on the page (SPEC §10, §14): contenders added, preset, linked and
// refused, each drawn in every chart in its own line style, named in the table and the legend.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { start, open, picture, table, SHOTS } from './browser.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

const CHARTS = ['response', 'torque', 'phase', 'omega', 'lyapunov', 'robot'];
const pictures = (page) => Promise.all(CHARTS.map((name) => picture(page, `#${name}`)));
const laws = (page) => page.getByLabel('Law to compare', { exact: true }).evaluateAll((all) => all.map((s) => s.value));
const names = (rows) => [...new Set(rows.map((r) => r[0]))];
const computed = (page, pattern) => page.waitForFunction((p) => new RegExp(p).test(document.getElementById('status').textContent), pattern.source);
const legend = (page) => page.$$eval('#figure-legend li', (lis) => lis.map((li) => ({ text: li.textContent, ...li.dataset })));

test('adding a contender draws it in every chart, the legend and the table', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?steps=0.5,1.5`);
  assert.deepEqual(await laws(page), ['npd', 'pd']);
  assert.equal(await page.getByLabel('Controller').inputValue(), 'both');
  const before = await pictures(page);
  // The legend is the page's, once: steps by colour, contenders by line style.
  assert.deepEqual((await legend(page)).map((e) => e.text), ['m = 0.5 rad', 'm = 1.5 rad', 'NPD', 'PD']);
  await page.getByRole('button', { name: 'Add contender' }).click();
  await computed(page, /^Computed: NPD, PD and PID, 2 steps each/);
  assert.deepEqual(await laws(page), ['npd', 'pd', 'pid']);
  assert.equal(await page.getByLabel('Controller').inputValue(), 'lineup');
  const after = await pictures(page);
  after.forEach((p, i) => {
    assert.notEqual(p.hash, before[i].hash, `${CHARTS[i]} redrawn with the third contender`);
    assert.ok(p.inked / p.total > 0.02, `${CHARTS[i]} has drawn pixels`);
  });
  let rows = await table(page);
  assert.equal(rows.length, 3 * 2 * 2, 'contenders × steps × joints');
  assert.deepEqual(names(rows), ['NPD', 'PD', 'PID']);
  // Its label names it everywhere; each contender has its own dash, the first solid.
  await page.locator('#c3-label').fill('PID, Ki = 2');
  await computed(page, /NPD, PD and PID, Ki = 2, 2 steps each/);
  rows = await table(page);
  assert.deepEqual(names(rows), ['NPD', 'PD', 'PID, Ki = 2']);
  const entries = (await legend(page)).filter((e) => e.contender !== undefined);
  assert.deepEqual(entries.map((e) => e.text), ['NPD', 'PD', 'PID, Ki = 2']);
  assert.equal(entries[0].dash, 'solid');
  assert.equal(new Set(entries.map((e) => e.dash)).size, 3, JSON.stringify(entries));
  const focus = await page.getByLabel('Focus').evaluate((s) => [...s.options].map((o) => o.textContent));
  assert.ok(focus.includes('PID, Ki = 2 · m = 1.5 rad'), focus.join(' | '));
  await page.screenshot({ path: join(SHOTS, 'contenders-three.png'), fullPage: true });
  // Removing it gives the paper's pair back, and its plots.
  await page.getByRole('button', { name: 'Remove contender 3' }).click();
  await computed(page, /^Computed: NPD and PD, 2 steps each/);
  assert.equal(await page.getByLabel('Controller').inputValue(), 'both');
  (await pictures(page)).forEach((p, i) => assert.equal(p.hash, before[i].hash, `${CHARTS[i]} as before`));
  assert.deepEqual(problems, []);
  await context.close();
});

test('each line-up preset gives its documented line-up', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?steps=1`);
  await page.getByRole('button', { name: 'Every law the paper cites' }).click();
  await computed(page, /NPD, PD, Seraji, Armstrong and Lewis, 1 step each/);
  assert.deepEqual(await laws(page), ['npd', 'pd', 'seraji', 'armstrong', 'lewis']);
  assert.deepEqual(names(await table(page)), ['NPD', 'PD', 'Seraji', 'Armstrong', 'Lewis']);
  // Their own parameters are shown empty, the SPEC §10 defaults as placeholders.
  assert.equal(await page.locator('#c4-eSwitch1').getAttribute('placeholder'), '0.2');
  assert.equal(await page.locator('#c5-beta1').getAttribute('placeholder'), '1.5');
  await page.getByLabel('Kv 1').fill('5');
  await page.getByRole('button', { name: "NPD against PD with NPD's damping at rest (Kv·2)" }).click();
  await computed(page, /NPD and PD, Kv·2, 1 step each/);
  assert.deepEqual(await laws(page), ['npd', 'pd']);
  assert.equal(await page.locator('#c2-label').inputValue(), 'PD, Kv·2');
  assert.deepEqual([await page.locator('#c2-kv1').inputValue(), await page.locator('#c2-kv2').inputValue()], ['10', '9']);
  assert.equal(await page.getByLabel('Controller').inputValue(), 'lineup');
  await page.getByRole('button', { name: "The paper's NPD against PD" }).click();
  await computed(page, /^Computed: NPD and PD, 1 step each/);
  assert.deepEqual(await laws(page), ['npd', 'pd']);
  assert.equal(await page.getByLabel('Controller').inputValue(), 'both');
  assert.equal(await page.locator('#c2-label').inputValue(), '');
  // The Controller select is the quick preset of the first line-ups.
  await page.getByLabel('Controller').selectOption('pd');
  await computed(page, /^Computed: PD, 1 step \(/);
  assert.deepEqual(await laws(page), ['pd']);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a permalink with three contenders, one with its own Kv and a label, reloads them exactly', async () => {
  const { page, context } = await open(env.browser, `${env.base}?steps=0.5,1`);
  await page.getByRole('button', { name: 'Add contender' }).click(); // pid
  await page.getByLabel('Law to compare', { exact: true }).nth(2).selectOption('lewis');
  await page.locator('#c2-kv1').fill('9');
  await page.locator('#c2-kv2').fill('8.5');
  await page.locator('#c2-label').fill('PD, Kv = 9 & 8.5');
  await page.locator('#c3-beta1').fill('2.5');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('c3.beta') === '2.5,1.5');
  const url = page.url();
  const q = new URL(url).searchParams;
  assert.equal(q.get('controller'), null, 'a line-up other than the presets is written as cN');
  assert.deepEqual([q.get('c1'), q.get('c2'), q.get('c3')], ['npd', 'pd', 'lewis']);
  assert.equal(q.get('c2.kv'), '9,8.5');
  assert.equal(q.get('c2.label'), 'PD, Kv = 9 & 8.5');
  const rows = await table(page);
  const pics = await pictures(page);
  await context.close();

  const again = await open(env.browser, url);
  assert.deepEqual(await laws(again.page), ['npd', 'pd', 'lewis']);
  assert.equal(await again.page.locator('#c2-kv1').inputValue(), '9');
  assert.equal(await again.page.locator('#c2-kv2').inputValue(), '8.5');
  assert.equal(await again.page.locator('#c2-label').inputValue(), 'PD, Kv = 9 & 8.5');
  assert.equal(await again.page.locator('#c3-beta1').inputValue(), '2.5');
  assert.equal(await again.page.locator('#c1-kv1').inputValue(), '', 'NPD keeps the shared Kv');
  assert.deepEqual(await table(again.page), rows);
  assert.deepEqual(names(rows), ['NPD', 'PD, Kv = 9 & 8.5', 'Lewis']);
  (await pictures(again.page)).forEach((p, i) => assert.equal(p.hash, pics[i].hash, `${CHARTS[i]} identical`));
  assert.equal(again.page.url(), url, 'the address is the view shown');
  assert.deepEqual(again.problems, []);
  await again.context.close();
});

test('a legacy controller=pd link loads as it did, and cN wins over controller', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=redundant&controller=pd&kv=4.5,3.25&steps=0.5,1`);
  assert.equal(await page.getByLabel('Controller').inputValue(), 'pd');
  assert.deepEqual(await laws(page), ['pd']);
  assert.match(await page.getByRole('status').textContent(), /^Computed: PD, 2 steps \(redundant mode\)$/);
  assert.deepEqual(names(await table(page)), ['PD']);
  assert.match(page.url(), /\?mode=redundant&controller=pd&kp=9,9&kv=4\.5,3\.25&/);
  await context.close();
  const both = await open(env.browser, `${env.base}?controller=pd&c1=seraji&c2=npd&steps=1`);
  assert.deepEqual(await laws(both.page), ['seraji', 'npd']);
  assert.deepEqual(names(await table(both.page)), ['Seraji', 'NPD']);
  assert.deepEqual([...problems, ...both.problems], []);
  await both.context.close();
});

test('a broken contender in a link or the form says so beside its field and keeps the plots', async () => {
  const link = `${env.base}?steps=1&c1=npd&c2=foo&c3=pd&c3.kv=9;9&c3.lambda=3&c4=pd&c4.kp=-2,9`;
  const { page, problems, context } = await open(env.browser, link);
  assert.deepEqual(await laws(page), ['npd', 'npd', 'pd', 'pd']);
  const text = (id) => page.locator(`#${id}-error`).textContent();
  assert.equal(await text('c2-law'), 'Law to compare: the link\'s c2=“foo” is not one of npd, pd, pid, seraji, armstrong, lewis; using npd');
  assert.match(await text('c3-kv1'), /^Contender 3: the link's c3\.kv=“9;9” is not two numbers/);
  assert.match(await text('c3-law'), /c3\.lambda=“3” is not a parameter of pd/);
  // The core refuses Kp ≤ 0: beside that field of that row, the rest of the line-up kept.
  assert.match(await text('c4-kp1'), /^Kp joint 1, contender 4 must be > 0, got -2; using the shared value/);
  assert.equal(await page.locator('#c4-kp1').inputValue(), '');
  assert.match(await page.getByRole('status').textContent(), /^Computed:/);
  assert.equal(new URL(page.url()).searchParams.get('c4.kp'), null);
  // In the form: a negative Kv of contender 2 is refused beside it, the last plots kept.
  const good = { rows: await table(page), pics: await pictures(page) };
  await page.locator('#c2-kv1').fill('-1');
  const alert = page.locator('#c2-kv1-error[role="alert"]');
  await alert.waitFor({ state: 'visible' });
  assert.match(await alert.textContent(), /^Kv joint 1, contender 2 must be ≥ 0, got -1$/);
  assert.equal(await page.locator('#c2-kv1').getAttribute('aria-invalid'), 'true');
  assert.match(await page.getByRole('status').textContent(), /Not recomputed/);
  assert.deepEqual(await table(page), good.rows);
  (await pictures(page)).forEach((p, i) => assert.equal(p.hash, good.pics[i].hash, `${CHARTS[i]} kept`));
  await page.locator('#c2-kv1').fill('');
  await computed(page, /^Computed:/);
  assert.equal(await text('c2-kv1'), '');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the page events add and set contenders; a full line-up refuses with a message', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?steps=1`);
  await page.evaluate(() => document.dispatchEvent(new CustomEvent('sepa:set-contenders', {
    detail: [{ law: 'pd', kv: [3, 3], label: 'soft PD' }, { law: 'pd', kv: [9, 9], label: 'stiff PD' }],
  })));
  await computed(page, /soft PD and stiff PD, 1 step each/);
  assert.deepEqual(names(await table(page)), ['soft PD', 'stiff PD']);
  const dashes = (await legend(page)).filter((e) => e.contender !== undefined).map((e) => e.dash);
  assert.notEqual(dashes[0], dashes[1], 'two PD contenders are told apart');
  for (const law of ['npd', 'pid', 'seraji', 'lewis']) {
    await page.evaluate((l) => document.dispatchEvent(new CustomEvent('sepa:add-contender', { detail: { law: l } })), law);
  }
  await computed(page, /Lewis, 1 step each/);
  assert.equal((await laws(page)).length, 6);
  assert.equal(await page.getByRole('button', { name: 'Add contender' }).isDisabled(), true);
  await page.evaluate(() => document.dispatchEvent(new CustomEvent('sepa:add-contender', { detail: { law: 'armstrong' } })));
  assert.match(await page.locator('#lineup-error').textContent(), /The line-up is full: at most 6 contenders/);
  assert.equal((await laws(page)).length, 6);
  assert.equal(names(await table(page)).length, 6);
  await page.screenshot({ path: join(SHOTS, 'contenders-six.png'), fullPage: true });
  assert.deepEqual(problems, []);
  await context.close();
});

test('a greyed placeholder shows the value the run uses, whatever wrote the shared field', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?steps=0.5`);
  const placeholders = () => page.$$eval('#lineup input[data-param]', (all) => all.map((i) => [i.id, i.placeholder]));
  const shared = () => page.$$eval('#lineup input[data-param]', (all) => all.map((i) => [i.id, document.getElementById(`${i.dataset.param}${Number(i.dataset.joint) + 1}`).value]));
  assert.deepEqual(await placeholders(), await shared());
  // A slider writes the shared field without an input event on it: the run takes Kp = 20.
  await page.evaluate(() => {
    const slider = document.getElementById('kp1-slider');
    slider.value = '20';
    slider.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await computed(page, /^Computed:/);
  await page.waitForFunction(() => document.getElementById('c1-kp1').placeholder === '20');
  assert.deepEqual(await placeholders(), await shared());
  // The critically damped preset writes Kv; then a contender added and Paper defaults.
  await page.getByRole('button', { name: 'Critically damped PD at the centre' }).click();
  await computed(page, /^Computed:/);
  await page.getByRole('button', { name: 'Add contender' }).click();
  await computed(page, /^Computed:/);
  // The added row is greyed at the next compute: wait for its placeholders, then compare all.
  await page.waitForFunction(() => [...document.querySelectorAll('#lineup input[data-param]')]
    .every((i) => i.placeholder === document.getElementById(`${i.dataset.param}${Number(i.dataset.joint) + 1}`).value));
  assert.deepEqual(await placeholders(), await shared());
  const kv = await page.locator('#kv1').inputValue();
  assert.notEqual(kv, '4.5');
  assert.equal(await page.locator('#c1-kv1').getAttribute('placeholder'), kv);
  assert.deepEqual(problems, []);
  await context.close();
});

test('Paper defaults restores the paper\'s view, NPD against PD, even after the critically damped preset', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=serial&steps=0.5`);
  await page.getByRole('button', { name: 'Critically damped PD at the centre' }).click();
  await computed(page, /^Computed:/);
  assert.deepEqual(await laws(page), ['pd']);
  await page.getByRole('button', { name: 'Paper defaults' }).click();
  await computed(page, /^Computed: NPD and PD, 1 step each/);
  assert.deepEqual(await laws(page), ['npd', 'pd']);
  assert.equal(await page.getByLabel('Controller').inputValue(), 'both');
  for (const [id, v] of Object.entries({ kp1: 9, kp2: 9, kv1: 4.5, kv2: 4.5, lambda1: 2, lambda2: 2, k1: 2, k2: 2 })) {
    assert.equal(Number(await page.locator(`#${id}`).inputValue()), v, id);
  }
  assert.deepEqual(names(await table(page)), ['NPD', 'PD']);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the `Law to compare` options and each law\'s parameter fields are the schema\'s laws and parameters', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  const schema = await page.evaluate(async () => {
    const { schema: read } = await import('./pkg/sepa_lite.js');
    return read().laws.map((l) => ({ name: l.name, label: l.label, parameters: l.parameters.map((p) => ({ name: p.name, label: p.label, unit: p.unit, default: p.default })) }));
  });
  assert.ok(schema.length >= 6, `the schema lists ${schema.length} laws`);
  const options = (id) => page.$eval(`#${id}`, (s) => [...s.options].map((o) => o.value));
  assert.deepEqual(await options('c1-law'), schema.map((l) => l.name), 'Law to compare: the schema\'s laws in order');
  assert.deepEqual(await options('design-law'), schema.map((l) => l.name), 'Law to design: the schema\'s laws in order');
  const shared = { kp: ['9', '9'], kv: ['4.5', '4.5'], lambda: ['2', '2'], k: ['2', '2'] }; // "Gains per joint" at the paper's values
  for (const law of schema) {
    await page.locator('#c1-law').selectOption(law.name);
    const row = await page.$eval('#lineup .contender', (r) => ({
      heads: [...r.querySelectorAll('.param-name')].map((h) => ({ text: h.textContent, title: h.title })),
      inputs: [...r.querySelectorAll('input[data-param]')].map((i) => ({ param: i.dataset.param, joint: i.dataset.joint, placeholder: i.placeholder })),
      label: r.querySelector('input[type="text"]').placeholder,
    }));
    assert.equal(row.label, law.label, `${law.name}: the label's placeholder is the law's name`);
    assert.deepEqual(row.heads, law.parameters.map((p) => ({ text: p.label, title: p.unit })), `${law.name}: its parameters' labels and units`);
    assert.deepEqual(row.inputs, law.parameters.flatMap((p) => [0, 1].map((j) => ({
      param: p.name, joint: String(j), placeholder: shared[p.name]?.[j] ?? String(p.default[j]),
    }))), `${law.name}: a field per parameter and joint, greyed with the shared value or the schema's default`);
  }
  assert.deepEqual(problems, []);
  await context.close();
});
