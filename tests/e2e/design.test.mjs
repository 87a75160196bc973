// The gain design panel (SPEC §13–§15) in Chromium: it runs in a worker with a progress plot,
// cancels, applies its gains to the designed law's contender alone, hands contenders to the
// line-up by page events, shows both grids with their ranges, lists the values at a search bound,
// calls an answer that misses a bound infeasible, and puts a refused bound's message beside its
// field. Small budgets and grids keep it short.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { join } from 'node:path';
import { start, open, picture, SHOTS, ROOT } from './browser.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

const lineupLaws = (page) => page.getByLabel('Law to compare', { exact: true }).evaluateAll((all) => all.map((s) => s.value));
const CHARTS = ['response', 'torque', 'phase'].map((name) => `canvas[aria-label*="${name}"]`);

/** The page with the map stopped (it would share the cores) and the design panel opened. */
async function openPanel(url = env.base) {
  const opened = await open(env.browser, url);
  const { page } = opened;
  await page.locator('#map-follow').uncheck();
  // In one task: a map that ends between a check and a click would leave Cancel disabled.
  await page.evaluate(() => { const cancel = document.getElementById('map-cancel'); if (!cancel.disabled) cancel.click(); });
  assert.equal(await page.getByRole('button', { name: 'Design gains' }).isVisible(), false, 'the panel starts closed');
  await page.locator('#design summary').click();
  return opened;
}

async function setGrid(page, { d0, steps, budget }) {
  await page.getByLabel('d0 points').fill(String(d0));
  await page.getByLabel('Step points').fill(String(steps));
  await page.getByLabel('Budget').fill(String(budget));
}

const state = (page) => page.locator('#design-status').getAttribute('data-state');
const finished = (page, timeout = 120_000) => page.waitForFunction(
  () => document.getElementById('design-status').dataset.state !== 'running', null, { timeout, polling: 50 });

/** The answer table's rows as { key: text } (a gain's key is its name, Kp; the grids' `design` and `verified`). */
async function answer(page) {
  const rows = await page.$$eval('#design-answer tbody tr', (trs) => trs.map((tr) => [tr.dataset.key, tr.cells[1].textContent]));
  return Object.fromEntries(rows);
}

/** The answer table's row heads by key. */
async function heads(page) {
  return Object.fromEntries(await page.$$eval('#design-answer tbody tr', (trs) => trs.map((tr) => [tr.dataset.key, tr.cells[0].textContent])));
}

test('a design runs in a worker, shows its progress, and ends with gains that its numbers say meet the bounds or not', async () => {
  const { page, problems, context } = await openPanel();
  assert.equal(await page.getByLabel('Law to design').inputValue(), 'npd', 'the first contender of controller=both is NPD');
  await setGrid(page, { d0: 3, steps: 2, budget: 60 });
  // Every evaluation count the panel shows, recorded in the page as it changes.
  await page.evaluate(() => {
    window.counts = [];
    const evals = document.getElementById('design-evals');
    new MutationObserver(() => window.counts.push(Number(evals.dataset.done))).observe(evals, { attributes: true, attributeFilter: ['data-done'] });
  });
  await page.getByRole('button', { name: 'Design gains' }).click();
  assert.equal(await state(page), 'running');
  await finished(page);
  const seen = new Set(await page.evaluate(() => window.counts));
  const counts = [...seen].sort((a, b) => a - b);
  assert.ok(counts.length >= 3 && counts.at(-1) === 60, `evaluation counts seen ${counts}`);
  const status = await page.locator('#design-status').textContent();
  assert.match(status, /^(Infeasible: .+\. )?NPD designed \(parallel\) in [\d.]+ s: worst settling [\d.]+ s on 3 × 2 cells \((in)?feasible\), ([\d.]+ s|never settles) on 64 × 64 verified/);
  const designed = await page.evaluate(async () => (await import('./design.js')).designAnswer());
  assert.equal(status.startsWith('Infeasible: '), !(designed.feasible && designed.verifiedFeasible), status);
  assert.equal(await page.locator('#design-evals').textContent(), '60 / 60 evaluations');
  const p = await picture(page, '#design-progress');
  assert.ok(p.inked / p.total > 0.005, `the progress plot has drawn pixels (${p.inked} of ${p.total})`);
  const rows = await answer(page);
  for (const name of ['Kp', 'Kv', 'λ', 'k']) assert.match(rows[name], /^[\d.e+-]+, [\d.e+-]+$/, name);
  // Each grid beside its answer with its range: the design grid from m = 0.1 rad, the
  // verification grid the default map's (m = k·2/64 rad).
  const head = await heads(page);
  assert.equal(head.design, 'Design grid (3 × 2; d0 −3.142…3.142 rad, m 0.1…2 rad)');
  assert.equal(head.verified, 'Verified (64 × 64; d0 −3.142…3.142 rad, m 0.03125…2 rad: the map\'s grid)');
  // Each grid's verdict agrees with its own numbers against the 0.5 % bound.
  for (const key of ['design', 'verified']) {
    const text = rows[key];
    const overshoot = Number(/overshoot ([\d.]+) %/.exec(text)[1]);
    const settles = !/never settles/.test(text);
    assert.equal(/— meets the bounds/.test(text), settles && overshoot <= 0.5, `${key}: ${text}`);
  }
  assert.equal(await page.evaluate(async () => (await import('./design.js')).designWorkerCount()), 0, 'the worker ended');
  await page.locator('#design').screenshot({ path: join(SHOTS, 'design.png') });
  assert.deepEqual(problems, []);
  await context.close();
});

test('Cancel ends the worker: the count stops and the status says cancelled', async () => {
  const { page, problems, context } = await openPanel();
  await setGrid(page, { d0: 12, steps: 8, budget: 2000 });
  await page.getByRole('button', { name: 'Design gains' }).click();
  await page.waitForFunction(() => Number(document.getElementById('design-evals').dataset.done) >= 5, null, { timeout: 60_000 });
  // The count says the time left once the rate is known (400 ms and 1 % of the work in).
  await page.waitForFunction(() => / evaluations · about \d+ (s|min|h) left$/.test(document.getElementById('design-evals').textContent), null, { timeout: 60_000, polling: 50 });
  const workers = await page.evaluate(async () => (await import('./design.js')).designWorkerCount());
  assert.equal(workers, 1, 'one design, one worker');
  await page.locator('#design').getByRole('button', { name: 'Cancel' }).click();
  const status = await page.locator('#design-status').textContent();
  assert.match(status, workers === 1
    ? /^Design cancelled after (\d+) of 2000 evaluations; its worker was ended\.$/
    : new RegExp(`^Design cancelled after (\\d+) of 2000 evaluations; its ${workers} workers were ended\\.$`));
  assert.equal(await state(page), 'cancelled');
  assert.equal(await page.evaluate(async () => (await import('./design.js')).designWorkerCount()), 0);
  const count = await page.locator('#design-evals').getAttribute('data-done');
  await page.waitForTimeout(1500);
  assert.equal(await page.locator('#design-evals').getAttribute('data-done'), count, 'no progress after Cancel');
  assert.equal(await page.locator('#design-result').isVisible(), false);
  assert.equal(await page.getByRole('button', { name: 'Design gains' }).isEnabled(), true);
  assert.deepEqual(problems, []);
  await context.close();
});

test('Apply writes the designed gains into the designed law\'s contender alone; Add as contender dispatches them', async () => {
  const { page, problems, context } = await openPanel();
  await page.evaluate(() => {
    window.added = [];
    document.addEventListener('sepa:add-contender', (e) => window.added.push(e.detail));
  });
  // A Kp range that excludes the form's Kp (9): the designed Kp differs from it whatever the search does.
  await page.getByLabel('Kp min', { exact: true }).fill('20');
  await page.getByLabel('Kp max', { exact: true }).fill('40');
  await setGrid(page, { d0: 2, steps: 2, budget: 10 });
  await page.getByRole('button', { name: 'Design gains' }).click();
  await finished(page);
  assert.equal(await state(page), 'done');
  const before = await Promise.all(CHARTS.map((s) => picture(page, s)));
  await page.getByRole('button', { name: 'Add as contender' }).click();
  const [detail] = await page.evaluate(() => window.added);
  assert.equal(detail.law, 'npd');
  assert.equal(detail.label, 'NPD designed');
  for (const name of ['kp', 'kv', 'lambda', 'k']) assert.equal(detail[name].length, 2, name);
  assert.ok(detail.kp[0] >= 20 && detail.kp[0] <= 40 && detail.kp[1] === detail.kp[0], `tied Kp in its range: ${detail.kp}`);
  assert.equal((await answer(page)).Kp, `${+detail.kp[0].toPrecision(5)}, ${+detail.kp[1].toPrecision(5)}`, 'the event carries the gains shown');
  // The line-up (contenders.js) takes it: a third row, NPD with the designed gains and label.
  await page.waitForFunction(() => document.querySelectorAll('#lineup .contender').length === 3);
  assert.deepEqual(await lineupLaws(page), ['npd', 'pd', 'npd']);
  assert.equal(await page.locator('#c3-label').inputValue(), 'NPD designed');
  assert.equal(Number(await page.locator('#c3-kp1').inputValue()), detail.kp[0]);

  const pdBefore = await page.$$eval('#lineup .contender:nth-child(2) input', (all) => all.map((i) => [i.id, i.value, i.placeholder]));
  const third = await page.$$eval('#lineup .contender:nth-child(3) input', (all) => all.map((i) => [i.id, i.value]));
  await page.getByRole('button', { name: 'Apply' }).click();
  // Computed with the applied gains once the address carries them (view.js writes it then).
  await page.waitForFunction((kp) => decodeURIComponent(location.search).includes(kp), String(detail.kp[0]));
  await page.waitForFunction(() => /^Computed:/.test(document.getElementById('status').textContent));
  // Apply writes the first NPD contender (its gains explicit), not the shared gains, and leaves
  // the PD contender and the added one as they were.
  for (const [name, [j1, j2]] of Object.entries({ kp: [9, 9], kv: [4.5, 4.5], lambda: [2, 2], k: [2, 2] })) {
    assert.equal(Number(await page.locator(`#${name}1`).inputValue()), j1, `${name}1 unchanged`);
    assert.equal(Number(await page.locator(`#${name}2`).inputValue()), j2, `${name}2 unchanged`);
    for (const j of [0, 1]) assert.equal(Number(await page.locator(`#c1-${name}${j + 1}`).inputValue()), detail[name][j], `contender 1's ${name} joint ${j + 1}`);
  }
  assert.deepEqual(await lineupLaws(page), ['npd', 'pd', 'npd']);
  assert.deepEqual(await page.$$eval('#lineup .contender:nth-child(2) input', (all) => all.map((i) => [i.id, i.value, i.placeholder])), pdBefore, 'the PD contender is unchanged');
  assert.deepEqual(await page.$$eval('#lineup .contender:nth-child(3) input', (all) => all.map((i) => [i.id, i.value])), third, 'the added contender is unchanged');
  assert.match(await page.locator('#design-note').textContent(), /^Kp, Kv, λ, k written into contender 1 \(NPD\); the shared gains and the other contenders are unchanged\.$/);
  const afterApply = await Promise.all(CHARTS.map((s) => picture(page, s)));
  for (const [i, s] of CHARTS.entries()) assert.notEqual(afterApply[i].hash, before[i].hash, `${s} redrawn with the designed gains`);
  assert.match(decodeURIComponent(page.url()), new RegExp(String(detail.kp[0]).replace('.', '\\.')), 'the permalink carries the applied gains (and no design state)');
  assert.doesNotMatch(page.url(), /[?&]design/, 'no design parameter (a contender label may say "designed")');
  assert.equal((await page.evaluate(() => window.added)).length, 1, 'Apply of NPD with an NPD in the line-up adds nothing');
  assert.deepEqual(problems, []);
  await context.close();
});

test('Apply of a law with parameters beyond the form sends them to the line-up', async () => {
  const { page, problems, context } = await openPanel();
  await page.evaluate(() => {
    window.added = [];
    document.addEventListener('sepa:add-contender', (e) => window.added.push(e.detail));
  });
  await page.getByLabel('Law to design').selectOption('pid');
  assert.deepEqual(await page.$$eval('#design-free tbody th', (ths) => ths.map((t) => t.textContent)), ['Kp', 'Kv', 'Ki']);
  await page.getByLabel('Kv free').uncheck();
  await page.getByLabel('Ki per joint').check();
  await setGrid(page, { d0: 2, steps: 1, budget: 8 });
  await page.getByRole('button', { name: 'Design gains' }).click();
  await finished(page);
  assert.equal(await state(page), 'done');
  const rows = await answer(page);
  assert.equal(rows.Kv, '4.5, 4.5', 'Kv not free: the form\'s');
  assert.match(rows.verified, /worst settling/);
  assert.match((await heads(page)).verified, /^Verified \(64 × 1; d0 /, 'one step magnitude: the verification grid is 64 × 1');
  await page.evaluate(async () => {
    window.updates = [];
    (await import('./view.js')).afterCompute((state) => window.updates.push(state.contenders.map((c) => c.law).join(',')));
  });
  await page.getByRole('button', { name: 'Apply' }).click();
  await page.waitForFunction(() => window.updates.length > 0);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 50))));
  assert.deepEqual(await page.evaluate(() => window.updates), ['npd,pd,pid'], 'one recompute, with the designed contender in the line-up');
  const [detail] = await page.evaluate(() => window.added);
  assert.equal(detail.law, 'pid');
  assert.equal(detail.label, 'PID designed');
  assert.equal(detail.ki.length, 2);
  assert.equal(rows.Ki, `${+detail.ki[0].toPrecision(5)}, ${+detail.ki[1].toPrecision(5)}`);
  assert.equal(Number(await page.locator('#kp1').inputValue()), 9, 'the shared Kp is unchanged');
  assert.equal(Number(await page.locator('#c3-kp1').inputValue()), detail.kp[0], 'the added PID contender has the designed Kp');
  assert.match(await page.locator('#design-note').textContent(), /^The line-up had no PID: "PID designed" added as contender 3/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a refused bound shows its message beside its field, and nothing runs', async () => {
  const { page, problems, context } = await openPanel();
  await setGrid(page, { d0: 2, steps: 1, budget: 5 });
  await page.getByLabel('Kp max', { exact: true }).fill('0.5');
  await page.getByRole('button', { name: 'Design gains' }).click();
  await finished(page);
  assert.equal(await page.locator('#design-max-kp-error').textContent(), 'Kp max must be ≥ min (1), got 0.5');
  assert.equal(await page.getByLabel('Kp max', { exact: true }).getAttribute('aria-invalid'), 'true');
  assert.equal(await page.locator('#design-status').textContent(), 'Design not run: a value was refused (see the message).');
  assert.equal(await page.locator('#design-result').isVisible(), false);

  await page.getByLabel('Kp max', { exact: true }).fill('100');
  await page.getByLabel('Overshoot bound').fill('-1');
  await page.getByRole('button', { name: 'Design gains' }).click();
  await finished(page);
  assert.equal(await page.locator('#design-max-kp-error').textContent(), '', 'the fixed field\'s message is gone');
  assert.equal(await page.locator('#design-overshoot-error').textContent(), 'Overshoot bound must be ≥ 0, got -1');

  await page.getByLabel('Overshoot bound').fill('0.5');
  await page.getByLabel('Budget').fill('');
  await page.getByRole('button', { name: 'Design gains' }).click();
  assert.equal(await page.locator('#design-budget-error').textContent(), 'Budget: enter a number');
  assert.equal(await state(page), 'invalid');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a designed PD with an overshoot bound of 1 % lists kp at its upper bound; the status says what limits it', async () => {
  const { page, problems, context } = await openPanel(`${env.base}?mode=serial&controller=pd`);
  await page.getByLabel('Overshoot bound').fill('1');
  await setGrid(page, { d0: 4, steps: 3, budget: 30 });
  await page.getByRole('button', { name: 'Design gains' }).click();
  await finished(page);
  assert.equal(await state(page), 'done');
  const a = await page.evaluate(async () => (await import('./design.js')).designAnswer());
  assert.deepEqual(a.atBounds, [{ name: 'kp', joint: null, bound: 'upper', value: 100 }]);
  assert.equal((await answer(page)).atBounds, 'kp at its upper bound 100');
  const status = await page.locator('#design-status').textContent();
  assert.match(status, /^PD designed \(serial\) in [\d.]+ s: .*; limited by kp at its upper bound 100\.$/);
  assert.ok(a.feasible && a.verifiedFeasible, status);
  assert.deepEqual(problems, []);
  await context.close();
});

test('an answer that misses a bound is infeasible: its status begins Infeasible: and names the bound and the value', async () => {
  const { page, problems, context } = await openPanel(`${env.base}?mode=serial&controller=pd`);
  // No gains give a peak torque under 0.01 N·m: Kp·e at t = 0 is at least 1 × 0.1 N·m.
  await page.getByLabel('Peak torque bound').fill('0.01');
  await setGrid(page, { d0: 2, steps: 1, budget: 5 });
  await page.getByRole('button', { name: 'Design gains' }).click();
  await finished(page);
  const a = await page.evaluate(async () => (await import('./design.js')).designAnswer());
  assert.equal(a.feasible || a.verifiedFeasible, false);
  const status = await page.locator('#design-status').textContent();
  const peak = (w) => String(Number(w.peakTorque.toPrecision(4)));
  assert.ok(status.startsWith('Infeasible: '), status);
  assert.ok(status.includes(`peak torque ${peak(a.worst)} N·m > bound 0.01 N·m on the design grid (2 × 1)`), status);
  assert.ok(status.includes(`peak torque ${peak(a.verified)} N·m > bound 0.01 N·m on the verification grid (64 × 1). PD designed (serial)`), status);
  assert.doesNotMatch(status, /best/);
  assert.equal(await page.locator('#design-status').getAttribute('data-feasible'), 'false');
  assert.deepEqual(problems, []);
  await context.close();
});

test('Design every law for this mode designs the six laws and sets the line-up to them', async () => {
  const { page, problems, context } = await openPanel(`${env.base}?mode=serial&controller=pd`);
  assert.equal(await page.getByLabel('Law to design').inputValue(), 'pd', 'the first contender of controller=pd');
  await page.evaluate(() => {
    window.lineups = [];
    document.addEventListener('sepa:set-contenders', (e) => window.lineups.push(e.detail));
  });
  await setGrid(page, { d0: 2, steps: 1, budget: 5 });
  await page.getByRole('button', { name: 'Design every law for this mode' }).click();
  await page.waitForFunction(() => document.querySelectorAll('#design-laws li').length === 6);
  await finished(page);
  const status = await page.locator('#design-status').textContent();
  assert.match(status, /^6 of 6 laws designed in [\d.]+ s; (infeasible: [A-Z, ]+ \(each row says which bound it misses\)|each meets the bounds on both grids); the line-up is now the 6 designs\.$/);
  assert.doesNotMatch(status, /best/);
  // The status names exactly the laws whose row begins Infeasible:.
  const infeasibleRows = await page.$$eval('#design-answer tbody tr', (trs) => trs.filter((tr) => tr.cells[1].textContent.startsWith('Infeasible: ')).map((tr) => tr.cells[0].textContent));
  assert.equal(await page.locator('#design-status').getAttribute('data-infeasible'), infeasibleRows.join(','));
  if (infeasibleRows.length) assert.ok(status.includes(`infeasible: ${infeasibleRows.join(', ')}`), status);
  const lines = await page.$$eval('#design-laws li', (lis) => lis.map((li) => li.textContent));
  assert.deepEqual(lines.map((l) => l.split(':')[0]), ['NPD', 'PD', 'PID', 'SERAJI', 'ARMSTRONG', 'LEWIS']);
  for (const l of lines) assert.match(l, /: 5 \/ 5 evaluations, done, best [\d.]+ s$/);
  const [lineup] = await page.evaluate(() => window.lineups);
  assert.deepEqual(lineup.map((c) => c.law), ['npd', 'pd', 'pid', 'seraji', 'armstrong', 'lewis']);
  assert.deepEqual(lineup.map((c) => c.label), ['NPD designed', 'PD designed', 'PID designed', 'SERAJI designed', 'ARMSTRONG designed', 'LEWIS designed']);
  assert.ok(lineup[5].beta && lineup[5].e0 && lineup[3].omega0 && lineup[3].eMax, 'each law with its own parameters');
  // The line-up (contenders.js) becomes those six, and the page computes them.
  await page.waitForFunction(() => document.querySelectorAll('#lineup .contender').length === 6);
  assert.deepEqual(await lineupLaws(page), ['npd', 'pd', 'pid', 'seraji', 'armstrong', 'lewis']);
  await page.waitForFunction(() => document.querySelectorAll('#metrics tbody tr').length > 0
    && [...document.querySelectorAll('#metrics tbody tr')].some((tr) => tr.cells[0].textContent === 'LEWIS designed'));
  assert.deepEqual(problems, []);
  await context.close();
});

test('the panel\'s design is the CLI\'s, bit for bit', async () => {
  const { page, problems, context } = await openPanel();
  await page.evaluate(() => {
    window.sent = [];
    // Every worker's messages, the pool's idle ones included: a worker's first message is the
    // page's wasm module (wasm.js), then its work; a design's work names its spec.
    const post = Worker.prototype.postMessage;
    Worker.prototype.postMessage = function (message, ...rest) {
      if (message.kind === 'design') window.sent.push(message.spec);
      return post.call(this, message, ...rest);
    };
  });
  await page.getByLabel('k per joint').check();
  await setGrid(page, { d0: 3, steps: 3, budget: 25 });
  await page.getByRole('button', { name: 'Design gains' }).click();
  await finished(page);
  assert.equal(await state(page), 'done');
  const wasm = await page.evaluate(async () => (await import('./design.js')).designAnswer());
  const sent = await page.evaluate(() => window.sent);
  assert.equal(sent.length, 1, 'one design, sent to one worker');
  const [spec] = sent;
  assert.deepEqual(spec.free.k, { min: 0.05, max: 20, tied: false });
  assert.deepEqual(spec.conditions, { kp: [9, 9], kv: [4.5, 4.5], lambda: [2, 2], k: [2, 2], tEnd: 10 });
  const native = JSON.parse(execFileSync('cargo', ['run', '--quiet', '--bin', 'sepa', '--', 'design', '-'],
    { cwd: ROOT, input: JSON.stringify(spec), maxBuffer: 1 << 26 }));
  assert.equal(native.stats.evaluations, 25);
  assert.equal(native.stats.verifiedCells, 64 * 64);
  assert.deepEqual(wasm, native);
  assert.deepEqual(problems, []);
  await context.close();
});
