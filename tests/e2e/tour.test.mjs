// A path through the page (SPEC §16) in a real browser: the tour (`Start here`, tour=paper and an
// instructor's tour=PATH, refused when it is not a tour), the glossary buttons, and the groups
// folded on a first visit.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { start, open, SHOTS } from './browser.mjs';
import { PAPER_TOUR } from '../../www/tour-paper.js';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

const text = (page, id) => page.locator(`#${id}`).textContent();

/** Waits for the tour's step `n` of `count` and its computed view; returns the status. */
async function atStep(page, n, count) {
  await page.waitForFunction(([s]) => document.getElementById('tour-step-title').textContent.startsWith(s), [`Step ${n} of ${count}: `]);
  await page.waitForFunction(() => /^Computed:|Not recomputed|Nothing computed/.test(document.getElementById('status').textContent));
  return text(page, 'status');
}

test('Start here opens the paper tour in the Tour region; every step\'s view computes; Back, Next, Escape', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  await page.getByLabel('Follow changes').uncheck(); // the map's runs are not what this test is about
  assert.equal(await page.getByRole('region', { name: 'Tour' }).isVisible(), false);
  await page.getByRole('button', { name: 'Start here' }).click();
  const tour = page.getByRole('region', { name: 'Tour' });
  await tour.waitFor({ state: 'visible' });
  assert.equal(await page.evaluate(() => document.activeElement.id), 'tour', 'the focus moves into the region');
  const count = PAPER_TOUR.steps.length;
  assert.ok(count >= 6, `${count} steps`);
  for (const [i, step] of PAPER_TOUR.steps.entries()) {
    const status = await atStep(page, i + 1, count);
    assert.match(status, /^Computed: /, `step ${i + 1} computes: ${status}`);
    assert.equal(await text(page, 'general-error'), '', `step ${i + 1}: no message`);
    assert.equal(await page.locator('[aria-invalid="true"]').count(), 0, `step ${i + 1}: no refused field`);
    assert.equal(await text(page, 'tour-step-title'), `Step ${i + 1} of ${count}: ${step.title}`);
    assert.equal(await text(page, 'tour-text'), step.text);
    const url = new URL(page.url());
    assert.equal(url.searchParams.get('tour'), 'paper', 'the address keeps tour=paper');
    assert.equal(url.searchParams.get('mode'), new URLSearchParams(step.query).get('mode'), `step ${i + 1}'s mode in the address`);
    assert.equal(await tour.getByRole('button', { name: 'Back' }).isDisabled(), i === 0);
    assert.equal(await tour.getByRole('button', { name: 'Next' }).isDisabled(), i === count - 1);
    if (step.query.includes('controlRate=')) {
      assert.equal(await page.locator('#realtime-group').evaluate((d) => d.open), true, 'the real-time group unfolds for its fields');
      assert.equal(await page.getByLabel('Control rate').inputValue(), '500');
    }
    if (step.open) assert.equal(await page.locator(`#${step.open}`).evaluate((d) => d.open), true, `${step.open} opened`);
    if (i === 1) await page.screenshot({ path: join(SHOTS, 'tour-step-2.png') });
    if (i < count - 1) await tour.getByRole('button', { name: 'Next' }).click();
  }
  assert.match(await text(page, 'status'), /\(serial mode\)$/);
  await tour.getByRole('button', { name: 'Back' }).click();
  await atStep(page, count - 1, count);
  // From the keyboard: Escape in the region closes it and gives the focus back to Start here.
  await tour.getByRole('button', { name: 'Back' }).focus();
  await page.keyboard.press('Escape');
  assert.equal(await tour.isVisible(), false);
  assert.equal(await page.evaluate(() => document.activeElement.id), 'start-here');
  assert.equal(new URL(page.url()).searchParams.get('tour'), null, 'closed: no tour= in the address');
  assert.deepEqual(problems, []);
  await context.close();
});

test('tour=paper in a link opens the tour at its first step', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?tour=paper`);
  await page.getByLabel('Follow changes').uncheck();
  const status = await atStep(page, 1, PAPER_TOUR.steps.length);
  assert.equal(status, 'Computed: PD, 5 steps (serial mode)');
  // Keyboard alone: Tab reaches Back (disabled at the first step, skipped), Next; Enter moves on.
  await page.getByRole('region', { name: 'Tour' }).getByRole('button', { name: 'Next' }).press('Enter');
  await atStep(page, 2, PAPER_TOUR.steps.length);
  assert.deepEqual(problems, []);
  await context.close();
});

test('an instructor\'s tour file is read; one that is not JSON, not a tour or on another site is refused in the Tour region', async () => {
  const own = await open(env.browser, `${env.base}?tour=tours/serial-homework.json`);
  await own.page.getByLabel('Follow changes').uncheck();
  assert.match(await atStep(own.page, 1, 3), /^Computed: PD, 5 steps \(serial mode\)$/);
  assert.equal(await text(own.page, 'tour-title'), 'Tour: Homework: PD\'s worst case in the serial mode');
  assert.deepEqual(own.problems, []);
  await own.context.close();

  const { page, problems, context } = await open(env.browser, `${env.base}?mode=serial&tour=index.html`);
  const tour = page.getByRole('region', { name: 'Tour' });
  await tour.waitFor({ state: 'visible' });
  await page.waitForFunction(() => document.getElementById('tour-error').textContent !== '');
  assert.match(await tour.textContent(), /Tour not opened: the tour file “index\.html” is not JSON \(/);
  assert.equal(await text(page, 'status'), 'Computed: NPD and PD, 5 steps each (serial mode)', 'the link\'s view loads');
  assert.equal(await tour.getByRole('button', { name: 'Next' }).isDisabled(), true);
  await page.screenshot({ path: join(SHOTS, 'tour-refused.png') });
  const refusal = async (path, body) => {
    if (body !== undefined) await page.route(`**/${path}`, (r) => r.fulfill({ body, contentType: 'application/json' }));
    await page.goto(`${env.base}?tour=${encodeURIComponent(path)}`);
    await page.waitForFunction(() => document.getElementById('tour-error').textContent !== '');
    return text(page, 'tour-error');
  };
  assert.match(await refusal('shape.json', '{"title": "T", "steps": [{"title": "a", "text": "b"}]}'), /“shape\.json” steps\[0\]\.query is not a text/);
  assert.match(await refusal('empty.json', '{"title": "T", "steps": []}'), /“empty\.json” has no steps/);
  assert.match(await refusal('extra.json', '{"title": "T", "steps": [{"title": "a", "text": "b", "query": "?steps=1"}], "author": "x"}'), /has a field “author” that a tour does not have/);
  assert.match(await refusal('https://example.com/tour.json'), /is on another site \(https:\/\/example\.com\); a tour is read from this page's own site only/);
  assert.match(await refusal('missing.json'), /“missing\.json” could not be read \(HTTP 404\)/);
  assert.deepEqual(problems.filter((p) => !/404/.test(p)), []);
  await context.close();
});

test('each glossary button shows its definition, by pointer or keyboard', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  const terms = {
    'What is d0?': /d0 = q2 − q1 at the start/,
    'What is m?': /step magnitude \(rad\): each joint's target is q0 \+ m·direction/,
    'What is Ω?': /Ω = 1 \+ exp\(−k\(λ\|e\| − \|q̇\|\)\)/,
    'What is V?': /V = ½ q̇ᵀ M\(q\) q̇ \+ ½ eᵀ Kp e \(J\).*Lyapunov function/,
    'What is s_min?': /the least \|sin d\| along the run/,
    'What is overshoot?': /100 · max\(0, max r − 1\)/,
    'What is settling time?': /within ±2 % of its step/,
  };
  for (const [name, definition] of Object.entries(terms)) {
    const button = page.getByRole('button', { name, exact: true });
    const id = await button.getAttribute('aria-controls');
    assert.equal(await page.locator(`#${id}`).isVisible(), false, `${name}: hidden at first`);
    await button.click();
    assert.equal(await button.getAttribute('aria-expanded'), 'true');
    assert.equal(await page.locator(`#${id}`).isVisible(), true, `${name}: shown`);
    assert.match(await page.locator(`#${id}`).textContent(), definition, name);
  }
  const omega = page.getByRole('button', { name: 'What is Ω?' });
  await omega.focus();
  await page.keyboard.press('Enter');
  assert.equal(await omega.getAttribute('aria-expanded'), 'false', 'Enter hides it again');
  await page.locator('#omega').scrollIntoViewIfNeeded();
  await page.screenshot({ path: join(SHOTS, 'glossary.png') });
  assert.deepEqual(problems, []);
  await context.close();
});

test('a first visit folds the input, real-time and design groups; a link that sets a field unfolds its group', async () => {
  const folded = async (page) => page.$$eval('#inputs-group, #realtime-group, #design', (ds) => ds.map((d) => d.open));
  const first = await open(env.browser, env.base);
  assert.deepEqual(await folded(first.page), [false, false, false]);
  assert.equal(await first.page.getByLabel('Control rate').isVisible(), false);
  assert.equal(await first.page.getByLabel('Load 1').isVisible(), false);
  await first.page.getByText('Real-time controller', { exact: true }).click();
  assert.equal(await first.page.getByLabel('Control rate').isVisible(), true, 'its summary unfolds it');
  await first.context.close();
  const rate = await open(env.browser, `${env.base}?controlRate=500`);
  assert.deepEqual(await folded(rate.page), [false, true, false]);
  assert.equal(await rate.page.getByLabel('Control rate').inputValue(), '500');
  assert.equal(await rate.page.getByLabel('Control rate').isVisible(), true);
  await rate.context.close();
  const load = await open(env.browser, `${env.base}?load=1,0`);
  assert.deepEqual(await folded(load.page), [true, false, false]);
  assert.deepEqual(load.problems, []);
  await load.context.close();
});
