// Goals for exercises (SPEC §16) in a real browser: a goal= link's `Goal` region, its verdict
// after every edit, the goal contender, the map's quantities, and a malformed goal refused there
// while the rest of the link loads.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { start, open, SHOTS } from './browser.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

const verdict = (page) => page.locator('#goal-verdict').textContent();
const conditions = (page) => page.$$eval('#goal-conditions li', (lis) => lis.map((li) => li.textContent));
const waitVerdict = (page, text, timeout = 30_000) => page.waitForFunction((t) => document.getElementById('goal-verdict').textContent === t, text, { timeout });

test('a goal link reads Goal not met, and Goal met after an edit that meets it', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=serial&controller=pd&goal=overshoot<1,settling<4`);
  await page.getByLabel('Follow changes').uncheck();
  const goal = page.getByRole('region', { name: 'Goal' });
  assert.equal(await goal.isVisible(), true);
  await waitVerdict(page, 'Goal not met');
  // The serial mode's PD at the paper's gains: 19.45 % on joint 1 of the 0.25 rad step (docs/claims.md).
  const [overshoot, settling] = await conditions(page);
  assert.equal(overshoot, 'worst overshoot < 1 %: 19.45 % — does not hold');
  assert.match(settling, /^worst settling time < 4 s: [\d.]+ s — does not hold$/);
  assert.match(await page.locator('#goal-for').textContent(), /^For PD · the worst of its 5 runs on screen$/);
  assert.match(new URL(page.url()).search, /goal=overshoot%3C1,settling%3C4$/, 'the address keeps the goal');
  // NPD's damping at rest for PD: Kv = 9 on both joints. Worst overshoot 0.81 %, settling < 4 s.
  await page.getByLabel('Kv 1').fill('9');
  await page.getByLabel('Kv 2').fill('9');
  await waitVerdict(page, 'Goal met');
  const [met, settled] = await conditions(page);
  assert.match(met, /^worst overshoot < 1 %: 0\.\d\d % — holds$/);
  assert.match(settled, /^worst settling time < 4 s: 3\.\d{3} s — holds$/);
  assert.match(new URL(page.url()).search, /kv=9,9.*goal=overshoot%3C1,settling%3C4$/, 'the edit keeps the goal in the address');
  await goal.screenshot({ path: join(SHOTS, 'goal-met.png') });
  // An edit that breaks it again.
  await page.getByLabel('Kv 1').fill('2');
  await waitVerdict(page, 'Goal not met');
  assert.deepEqual(problems, []);
  await context.close();
});

test('goalContender picks the contender; the map\'s quantities are the worst over the default map', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=serial&goal=mapOvershoot<5,overshoot<1&goalContender=2`);
  await page.getByLabel('Follow changes').uncheck();
  await waitVerdict(page, 'Goal not met', 60_000);
  assert.match(await page.locator('#goal-for').textContent(), /^For PD · the worst of its 5 runs on screen; the map's worst over 64 × 64 cells \(m up to 2 rad\)$/);
  // docs/claims.md: PD's worst overshoot over the serial mode's default map is 30.95 %.
  const [map] = await conditions(page);
  assert.match(map, /^worst overshoot over the map < 5 %: 30\.9\d % — does not hold$/);
  await context.close();
  const npd = await open(env.browser, `${env.base}?mode=serial&goal=mapOvershoot<5,mapSettling<4&goalContender=1`);
  await npd.page.getByLabel('Follow changes').uncheck();
  await waitVerdict(npd.page, 'Goal met', 60_000);
  const [overshoot, settling] = await conditions(npd.page);
  assert.match(overshoot, /^worst overshoot over the map < 5 %: 3\.1\d % — holds$/);
  assert.match(settling, /^worst settling time over the map < 4 s: 3\.\d{3} s — holds$/);
  assert.deepEqual([...problems, ...npd.problems], []);
  await npd.context.close();
});

test('a malformed goal is refused with its message in Goal while the rest of the link loads', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=serial&kp=12,12&goal=overshot<1`);
  const goal = page.getByRole('region', { name: 'Goal' });
  assert.equal(await goal.isVisible(), true);
  assert.equal(await verdict(page), 'Goal not checked');
  assert.equal(await page.locator('#goal-error').textContent(),
    'The link\'s goal=“overshot<1” names “overshot”, not one of overshoot, settling, rise, peakTorque, mapOvershoot, mapSettling, mapPeakTorque.');
  assert.equal(await page.getByRole('status').textContent(), 'Computed: NPD and PD, 5 steps each (serial mode)');
  assert.equal(await page.getByLabel('Kp 1').inputValue(), '12', 'the rest of the link loads');
  assert.equal(await page.locator('#general-error').textContent(), '', 'goal= is the page\'s parameter, not an unknown one');
  await context.close();
  const cases = {
    'overshoot=1': /has no < or >/,
    'overshoot<1,rise<x': /bounds rise by “x”, not a number \(condition 2, “rise<x”\)/,
    'overshoot<1,,settling<3': /has an empty condition/,
  };
  for (const [text, message] of Object.entries(cases)) {
    const bad = await open(env.browser, `${env.base}?steps=1&goal=${encodeURIComponent(text)}`);
    assert.match(await bad.page.locator('#goal-error').textContent(), message, text);
    assert.match(await bad.page.getByRole('status').textContent(), /^Computed: NPD and PD, 1 step each/);
    problems.push(...bad.problems);
    await bad.context.close();
  }
  // A goal contender the line-up does not have: the first, said so in the region.
  const other = await open(env.browser, `${env.base}?steps=1&goal=overshoot<1&goalContender=7`);
  await waitVerdict(other.page, 'Goal met');
  assert.equal(await other.page.locator('#goal-error').textContent(), 'Goal: the link\'s goalContender=“7” is not a contender\'s number (1 to 2); using 1.');
  assert.match(await other.page.locator('#goal-for').textContent(), /^For NPD /);
  assert.deepEqual([...problems, ...other.problems], []);
  await other.context.close();
});

test('the README\'s third exercise: not met at the paper\'s gains, met by NPD at Kp = 12, Kv = 6 over the map', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=serial&controller=npd&goal=mapOvershoot<1,mapSettling<4,mapPeakTorque<30`);
  await page.getByLabel('Follow changes').uncheck();
  await waitVerdict(page, 'Goal not met', 60_000);
  assert.match((await conditions(page))[0], /^worst overshoot over the map < 1 %: 3\.1\d % — does not hold$/);
  for (const [label, value] of [['Kp 1', '12'], ['Kp 2', '12'], ['Kv 1', '6'], ['Kv 2', '6']]) await page.getByLabel(label).fill(value);
  await page.waitForFunction(() => new URL(location.href).searchParams.get('kv') === '6,6');
  await waitVerdict(page, 'Goal met', 60_000);
  const [overshoot, settling, torque] = await conditions(page);
  assert.match(overshoot, /: 0\.5\d % — holds$/);
  assert.match(settling, /: 3\.8\d\d s — holds$/);
  assert.match(torque, /: 24\.00 N·m — holds$/);
  assert.deepEqual(problems, []);
  await context.close();
});
