// The playground page in a real browser (Debian's Chromium), against www/ served on 127.0.0.1.
// Screenshots for review land in target/e2e/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { join } from 'node:path';
import { start, open, picture, table, SHOTS, ROOT } from './browser.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

const CANVASES = ['response', 'torque', 'phase'].map((name) => `canvas[aria-label*="${name}"]`);

async function pictures(page) {
  return Promise.all(CANVASES.map((s) => picture(page, s)));
}

test('the default view draws every plot and the metrics table without console errors', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  assert.equal(await page.getByRole('status').textContent(), 'Computed: NPD and PD, 5 steps each (parallel mode)');
  // The timings in a details line under it.
  await page.locator('#timings summary').click();
  assert.match(await page.locator('#timings-text').textContent(), /^Computed in [\d.]+ ms, drawn in [\d.]+ ms \([\d.]+ ms in all\)\.$/);
  for (const [i, p] of (await pictures(page)).entries()) {
    assert.equal(p.width, Math.round((await page.$eval(CANVASES[i], (c) => c.clientWidth)) * 2), `${CANVASES[i]} backing store at devicePixelRatio 2`);
    assert.ok(p.inked / p.total > 0.02, `${CANVASES[i]} has drawn pixels (${p.inked} of ${p.total})`);
  }
  const rows = await table(page);
  assert.equal(rows.length, 2 * 5 * 2, 'laws × steps × joints');
  assert.deepEqual(rows.slice(0, 2).map((r) => r.slice(0, 3)), [['NPD', '0.25', '1'], ['NPD', '0.25', '2']]);
  const headers = await page.$$eval('#metrics thead th', (ths) => ths.map((th) => th.textContent));
  for (const h of ['Overshoot', 'Rise', 'Settling']) assert.ok(headers.some((t) => t.includes(h)), h);
  // The paper's claim, visible in the table: NPD's worst overshoot is below PD's.
  const worst = (law) => Math.max(...rows.filter((r) => r[0] === law).map((r) => Number(r[3])));
  assert.ok(worst('NPD') < worst('PD') / 5, `NPD ${worst('NPD')} % vs PD ${worst('PD')} %`);
  await page.screenshot({ path: join(SHOTS, 'default.png'), fullPage: true });
  assert.deepEqual(problems, []);
  await context.close();
});

test('changing Mode and Kp 1 changes the metrics and the pictures', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  const before0 = { rows: await table(page), pics: await pictures(page) };
  await page.getByLabel('Mode').selectOption('serial');
  await page.waitForFunction(() => document.getElementById('status').textContent.endsWith('(serial mode)'));
  const afterMode = { rows: await table(page), pics: await pictures(page) };
  assert.notDeepEqual(afterMode.rows, before0.rows);
  afterMode.pics.forEach((p, i) => assert.notEqual(p.hash, before0.pics[i].hash, `${CANVASES[i]} redrawn for serial`));
  // The torque plot gains motor C in the serial mode.
  await page.getByLabel('Kp 1').fill('20');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('kp') === '20,9');
  const afterKp = { rows: await table(page), pics: await pictures(page) };
  assert.notDeepEqual(afterKp.rows, afterMode.rows);
  afterKp.pics.forEach((p, i) => assert.notEqual(p.hash, afterMode.pics[i].hash, `${CANVASES[i]} redrawn for Kp 1 = 20`));
  await page.screenshot({ path: join(SHOTS, 'serial-kp20.png'), fullPage: true });
  assert.deepEqual(problems, []);
  await context.close();
});

test('edits in one task compute once, in the next task; an edit right after an update waits for the next frame', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  const seen = await page.evaluate(async () => {
    const { afterCompute, update } = await import('./view.js');
    const kp = document.getElementById('kp1');
    const computed = [];
    let frameBegun = false; // set by an animation frame callback registered before the edit's
    afterCompute((state) => computed.push({ kp: state.kp[0], inFrame: frameBegun }));
    const edit = (v) => { kp.value = v; kp.dispatchEvent(new Event('input', { bubbles: true })); };
    // A message posted after the edits runs after a task they queued (one task source, in order).
    const nextTask = () => new Promise((r) => { const c = new MessageChannel(); c.port1.onmessage = r; c.port2.postMessage(null); });
    await new Promise((r) => setTimeout(r, 100)); // no update in the last frame
    edit('10');
    edit('11');
    edit('12');
    const inTask = computed.length;
    await nextTask();
    const afterTask = [...computed];
    // Right after an update (a direct one, ending now): the edit waits for the next frame, whose
    // callbacks run in order (the one below first).
    requestAnimationFrame(() => { frameBegun = true; });
    update();
    edit('13');
    await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
    return { inTask, afterTask, after: [...computed], url: new URL(location.href).searchParams.get('kp') };
  });
  assert.equal(seen.inTask, 0, 'not computed inside the input event');
  assert.deepEqual(seen.afterTask, [{ kp: 12, inFrame: false }], 'three edits of one task: one update, in the next task, with the last value');
  assert.deepEqual(seen.after.slice(1), [{ kp: 12, inFrame: false }, { kp: 13, inFrame: true }], 'an edit within a frame of an update: at the next frame');
  assert.equal(seen.url, '13,9');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a select edit (input, then change in the same task) computes once, with what its change listeners wrote', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  const seen = await page.evaluate(async () => {
    const { afterCompute } = await import('./view.js');
    const computed = [];
    afterCompute((state) => computed.push(state.contenders.map((c) => c.law).join(',')));
    await new Promise((r) => setTimeout(r, 100));
    const select = document.getElementById('controller');
    select.value = 'npd';
    select.dispatchEvent(new Event('input', { bubbles: true }));
    select.dispatchEvent(new Event('change', { bubbles: true }));
    await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 50)));
    return computed;
  });
  assert.deepEqual(seen, ['npd'], 'one update, of the line-up the preset wrote');
  assert.deepEqual(problems, []);
  await context.close();
});

test('an invalid value shows an alert beside its field and keeps the last good plots', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  // Every field is described by its own message element (screen readers read them together).
  for (const label of ['Kp 1', 'λ 2', 'Steps', 'Direction 1', 'q0 2', 't end', 'Mode', 'Largest step']) {
    const described = await page.getByLabel(label).getAttribute('aria-describedby');
    const id = await page.getByLabel(label).getAttribute('id');
    assert.ok(described?.split(' ').includes(`${id}-error`), `${label}: ${described}`);
  }
  const good = { rows: await table(page), pics: await pictures(page) };
  await page.getByLabel('Kp 2').fill('-3');
  const alert = page.locator('#kp2-error[role="alert"]');
  await alert.waitFor({ state: 'visible' });
  assert.equal(await alert.textContent(), 'Kp 2 must be > 0, got -3');
  assert.equal(await page.getByLabel('Kp 2').getAttribute('aria-invalid'), 'true');
  assert.match(await page.getByRole('status').textContent(), /Not recomputed/);
  assert.deepEqual(await table(page), good.rows);
  (await pictures(page)).forEach((p, i) => assert.equal(p.hash, good.pics[i].hash, `${CANVASES[i]} kept`));
  // Not a number at all, and a malformed step list.
  await page.getByLabel('Kp 2').fill('9');
  await page.getByLabel('Steps').fill('0.5, one, 2');
  await page.locator('#steps-error').waitFor({ state: 'visible' });
  assert.equal(await page.locator('#steps-error').textContent(), 'Steps: “one” is not a number');
  await page.getByLabel('Steps').fill('0.5, 1');
  await page.waitForFunction(() => /2 steps each/.test(document.getElementById('status').textContent));
  assert.equal(await page.locator('#steps-error').textContent(), '');
  await page.screenshot({ path: join(SHOTS, 'recovered.png') });
  assert.deepEqual(problems, []);
  await context.close();
});

test('a permalink restores the whole state', async () => {
  const { page, context } = await open(env.browser, env.base);
  await page.getByLabel('Mode').selectOption('redundant');
  await page.getByLabel('Controller').selectOption('pd');
  await page.getByLabel('λ 1').fill('3');
  await page.getByLabel('Steps').fill('0.5, 1.25');
  await page.getByLabel('q0 2').fill('0.12345678901234568');
  await page.getByLabel('t end').fill('6');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('tend') === '6');
  const url = page.url();
  assert.match(url, /q0=0,0\.12345678901234568&/, 'every digit survives the link');
  assert.match(url, /mode=redundant&controller=pd&kp=9,9&kv=4\.5,4\.5&lambda=3,2&k=2,2&steps=0\.5,1\.25/);
  const rows = await table(page);
  const pics = await pictures(page);
  await context.close();

  const again = await open(env.browser, url);
  assert.equal(await again.page.getByLabel('Mode').inputValue(), 'redundant');
  assert.equal(await again.page.getByLabel('Controller').inputValue(), 'pd');
  assert.equal(await again.page.getByLabel('λ 1').inputValue(), '3');
  assert.equal(await again.page.getByLabel('Steps').inputValue(), '0.5, 1.25');
  assert.equal(await again.page.getByLabel('t end').inputValue(), '6');
  assert.equal(await again.page.getByLabel('q0 2').inputValue(), '0.12345678901234568');
  assert.deepEqual(await table(again.page), rows);
  (await pictures(again.page)).forEach((p, i) => assert.equal(p.hash, pics[i].hash, `${CANVASES[i]} identical`));
  assert.deepEqual(again.problems, []);
  await again.context.close();
});

test('hostile and broken URL parameters end in alerts and defaults, never in injected HTML', async () => {
  const hostile = '<img src=x onerror="window.__pwned=1"><script>window.__pwned=2</script>';
  const many = Array(1_000_000).fill('0.1').join(',').slice(0, 4000);
  const query = `?mode=${encodeURIComponent(hostile)}&kp=1e308,9&steps=${many}&tend=&k=1,2,3&lambda=${encodeURIComponent('2;alert(1)')},2`;
  const { page, problems, context } = await open(env.browser, env.base + query);
  assert.equal(await page.evaluate(() => window.__pwned), undefined, 'no script ran');
  assert.equal(await page.locator('main img, main script').count(), 0, 'nothing injected');
  const alerts = (await page.getByRole('alert').allTextContents()).filter((t) => t);
  for (const field of ['Mode', 'Kp 1', 'Steps', 't end', 'k 1', 'λ 1']) {
    assert.ok(alerts.some((t) => t.startsWith(field)), `an alert for ${field}: ${JSON.stringify(alerts)}`);
  }
  assert.ok(alerts.some((t) => t.includes('<img src=x')), 'the hostile text is shown as text');
  assert.ok(alerts.some((t) => t.startsWith('Kp 1 must be ≤ 10000, got 1e308')), JSON.stringify(alerts));
  // Every refused value fell back to its default, and the view was computed.
  assert.equal(await page.getByLabel('Mode').inputValue(), 'parallel');
  assert.equal(await page.getByLabel('Kp 1').inputValue(), '9');
  assert.equal(await page.getByLabel('Steps').inputValue(), '0.25, 0.5, 1, 1.5, 2');
  assert.match(await page.getByRole('status').textContent(), /^Computed:/);
  assert.equal((await table(page)).length, 20);
  // The address is now the view shown (so "Copy link" reproduces it), the refused values gone.
  assert.match(page.url(), /\?mode=parallel&controller=both&kp=9,9&/);
  assert.ok(!page.url().includes('1e308') && !page.url().includes('img'), page.url());
  await page.screenshot({ path: join(SHOTS, 'hostile-url.png'), fullPage: true });
  assert.deepEqual(problems, []);
  await context.close();
});

test('embed=1 shows the plots without the controls', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=serial&embed=1`);
  assert.equal(await page.locator('#controls').isVisible(), false);
  assert.ok((await picture(page, CANVASES[0])).inked > 1000);
  assert.match(page.url(), /embed=1/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a link that cannot be computed says so, names the failed run and offers no empty downloads', async () => {
  // Undamped (Kv = 0) with Kp = 10⁴ for 1000 s: within every limit, but past the step cap.
  const link = `${env.base}?mode=serial&controller=pd&kp=10000,10000&kv=0,0&tend=1000&steps=4`;
  const { page, problems, context } = await open(env.browser, link);
  assert.equal(await page.getByRole('status').textContent(), 'Nothing computed: a run failed (see the message).');
  const alerts = (await page.getByRole('alert').allTextContents()).filter((t) => t);
  const failed = /^PD, step 4 rad: integration failed: step limit of 1000000 reached at t = [\d.]+ s/;
  assert.ok(alerts.some((t) => failed.test(t)), JSON.stringify(alerts));
  assert.equal(page.url(), link, 'a link that computed nothing is left as it was');
  // Embedded, with a refused parameter too: the one visible message says both.
  const embedded = await open(env.browser, `${link}&lambda=-1,2&embed=1`);
  const general = await embedded.page.locator('#general-error').textContent();
  assert.ok(failed.test(general) && general.includes(' · λ 1 must be > 0, got -1'), general);
  assert.deepEqual(embedded.problems, []);
  await embedded.context.close();
  const downloads = ['#download-csv', ...['response', 'torque', 'phase', 'omega', 'lyapunov'].map((c) => `button.png[data-chart="${c}"]`)];
  for (const b of downloads) assert.equal(await page.locator(b).isDisabled(), true, `${b} disabled with nothing computed`);
  // A valid value computes the view, and the downloads come alive.
  await page.getByLabel('Kv 1').fill('4.5');
  await page.getByLabel('Kv 2').fill('4.5');
  await page.waitForFunction(() => /^Computed:/.test(document.getElementById('status').textContent));
  for (const b of downloads) assert.equal(await page.locator(b).isDisabled(), false, `${b} enabled`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a linked q0 that pushes the steps out of range falls back alone, with its message beside it', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=serial&kv=2,2&q0=99.9,0&steps=0.5,1`);
  assert.match(await page.getByRole('status').textContent(), /^Computed: NPD and PD, 2 steps each \(serial mode\)$/);
  assert.equal(await page.getByLabel('Kv 1').inputValue(), '2', 'the rest of the link is kept');
  assert.equal(await page.getByLabel('q0 1').inputValue(), '0');
  assert.equal(await page.getByLabel('q0 2').inputValue(), String(Math.PI / 2));
  assert.match(await page.locator('#q01-error').textContent(), /^q0 1: the link's q0=“99\.9,0” puts a step's target beyond ±100 rad; using the default$/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('an embedded view shows its link errors, and a narrow screen scrolls the table, not the page', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?embed=1&kp=-1,9`);
  const general = page.locator('#general-error');
  assert.equal(await general.isVisible(), true);
  assert.match(await general.textContent(), /^Kp 1: the link's kp=“-1,9”|^Kp 1 must be > 0, got -1/);
  await context.close();
  const narrow = await env.browser.newContext({ viewport: { width: 420, height: 900 }, deviceScaleFactor: 1 });
  const small = await narrow.newPage();
  small.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  for (const query of ['', '?embed=1']) {
    await small.goto(env.base + query);
    await small.waitForFunction(() => /^Computed:/.test(document.getElementById('status').textContent));
    const widths = await small.evaluate(() => ({ page: document.documentElement.scrollWidth, view: window.innerWidth, table: document.getElementById('metrics').scrollWidth }));
    assert.ok(widths.page <= widths.view, `page ${widths.page} px in a ${widths.view} px view (${query || 'default'})`);
    assert.ok(widths.table > widths.view, 'the table is wider than the view and scrolls inside its box');
  }
  assert.deepEqual(problems, []);
  await narrow.close();
});

test('downloads: PNG per plot and CSV trajectories; draw() refuses an unknown chart', async () => {
  const { page, context } = await open(env.browser, `${env.base}?steps=0.5,1`);
  const grab = async (selector) => {
    const [dl] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
    return { name: dl.suggestedFilename(), path: await dl.path() };
  };
  const { readFileSync } = await import('node:fs');
  const png = await grab('button.png[data-chart="phase"]');
  assert.match(png.name, /^sepa-parallel-npd-pd-[0-9a-f]{6}-phase\.png$/);
  assert.deepEqual([...readFileSync(png.path).subarray(0, 4)], [0x89, 0x50, 0x4e, 0x47]);
  const message = await page.evaluate(async () => {
    const m = await import('./pkg/sepa_lite.js');
    const p = new m.Playground();
    try { p.draw('response', document.createElement('canvas'), 1); } catch (e) { var first = e.message; }
    p.compute({ mode: 'serial', steps: [0.5] });
    try { p.draw('nyquist', document.createElement('canvas'), 1); } catch (e) { return [first, e.message]; }
    return [first, 'no error'];
  });
  assert.deepEqual(message, ['nothing computed yet: call compute(spec) first', 'unknown chart "nyquist": expected one of response, torque, phase, omega, lyapunov, robot']);
  const csv = await grab('#download-csv');
  const lines = readFileSync(csv.path, 'utf8').trim().split('\n').filter((l) => !l.startsWith('#'));
  assert.equal(lines.length, 1 + 2 * 2 * 1001);
  assert.match(lines[0], /^law,step_rad,t_s,q1_rad \(link AC\)/);
  await context.close();
});

test('the page computes exactly what the native CLI computes (≤ 1e-12)', async () => {
  const scenarios = [
    { mode: 'parallel', target: [0.5, 1.2] },
    { mode: 'redundant', controller: 'pd', target: [1.0, 0.2], qdot0: [1, -2], friction: [0.2, 0.1] },
    { mode: 'serial', target: [-1.0, 2.5], k: [8, 8], samples: 301, rtol: 1e-9, atol: 1e-12 },
  ];
  const native = JSON.parse(execFileSync('cargo', ['run', '--quiet', '--bin', 'sepa', '--', 'simulate', '-'],
    { cwd: ROOT, input: JSON.stringify(scenarios), maxBuffer: 1 << 28 }));
  const { page, context } = await open(env.browser, env.base);
  const wasm = await page.evaluate(async (input) => {
    const m = await import('./pkg/sepa_lite.js');
    const plain = (v) => (ArrayBuffer.isView(v) ? Array.from(v) : Array.isArray(v) ? v.map(plain)
      : v && typeof v === 'object' ? Object.fromEntries(Object.entries(v).map(([k, x]) => [k, plain(x)])) : v);
    return plain(m.simulate(input));
  }, scenarios);
  let worst = 0;
  const compare = (a, b, path) => {
    if (typeof a === 'number') {
      assert.equal(typeof b, 'number', path);
      worst = Math.max(worst, Math.abs(a - b));
      assert.ok(Math.abs(a - b) <= 1e-12 * Math.max(1, Math.abs(a)), `${path}: ${a} vs ${b}`);
    } else if (a === null) {
      assert.equal(b, null, path);
    } else {
      assert.deepEqual(Object.keys(b).sort(), Object.keys(a).sort(), path);
      for (const k of Object.keys(a)) compare(a[k], b[k], `${path}.${k}`);
    }
  };
  compare(native, wasm, 'result');
  console.log(`# largest |native − wasm| over ${scenarios.length} scenarios: ${worst.toExponential(2)}`);
  // Stronger than the 1e-12 contract: every transcendental comes from the libm crate, so the two
  // builds agree bit for bit.
  assert.equal(worst, 0, 'native and wasm are bit-identical');
  await context.close();
});

test('the uniformity map: a heat map per contender drawn in a worker, progress completes, a click loads the cell', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=serial`);
  await page.getByLabel('Resolution').selectOption('32');
  await page.waitForFunction(() => /32 × 32 cells per contender: \d+ ms/.test(document.getElementById('map-status').textContent), null, { timeout: 60_000 });
  assert.equal(await page.$eval('#map-progress', (p) => p.value), 1);
  const drawn = await picture(page, '#map');
  assert.ok(drawn.inked / drawn.total > 0.3, `heat maps drawn (${drawn.inked} of ${drawn.total})`);
  const status = await page.locator('#map-status').textContent();
  const worst = Object.fromEntries([...status.matchAll(/(PD|NPD) ([\d.]+) %/g)].map((m) => [m[1], Number(m[2])]));
  assert.ok(worst.NPD < worst.PD / 3, `NPD's worst overshoot far below PD's over the workspace: ${status}`);

  // Hover a cell of the right-hand (PD: the legacy line-up is NPD then PD) map, then click it.
  await page.locator('#map').scrollIntoViewIfNeeded();
  const box = await page.locator('#map').boundingBox();
  const rowsBefore = await table(page);
  await page.mouse.move(box.x + box.width * 0.62, box.y + box.height * 0.45);
  assert.match(await page.locator('#map-hover').textContent(), /d0 = -?[\d.]+ rad, m = [\d.]+ rad — NPD: overshoot [\d.]+ %.* PD: overshoot/);
  await page.mouse.click(box.x + box.width * 0.62, box.y + box.height * 0.45);
  await page.waitForFunction(() => new URL(location.href).searchParams.get('q0') !== `0,${Math.PI / 2}`);
  const q02 = Number(await page.getByLabel('q0 2').inputValue());
  const steps = await page.getByLabel('Steps').inputValue();
  assert.ok(Number.isFinite(q02) && Math.abs(q02) <= Math.PI, `q0 2 = ${q02}`);
  assert.match(steps, /^[\d.]+$/, 'one step loaded');
  assert.equal(await page.getByLabel('q0 1').inputValue(), '0');
  const rowsAfter = await table(page);
  assert.equal(rowsAfter.length, 2 * 1 * 2);
  assert.notDeepEqual(rowsAfter, rowsBefore);

  // The same from the keyboard: focus the map, one cell up from the centre (i 17, j 16 of 32 × 32:
  // m = 18 · 2/32 rad, d0 = −π + 16 · 2π/31 rad), Enter loads it. The map is found as a screen
  // reader finds it: a keyboard widget (role application, so the arrows reach it), by its name.
  await page.getByRole('application', { name: /^Uniformity map: worst overshoot/ }).focus();
  const unframed = await picture(page, '#map');
  await page.keyboard.press('ArrowUp');
  assert.match(await page.locator('#map-hover').textContent(), /^d0 = 0\.101 rad, m = 1\.125 rad — NPD: overshoot [\d.]+ %/);
  assert.notEqual((await picture(page, '#map')).hash, unframed.hash, 'the keyboard\'s cell is framed on the map');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => document.getElementById('steps').value === '1.125');
  assert.ok(Math.abs(Number(await page.getByLabel('q0 2').inputValue()) - (-Math.PI + (16 * 2 * Math.PI) / 31)) < 1e-12);
  await page.screenshot({ path: join(SHOTS, 'uniformity.png'), fullPage: true });
  assert.deepEqual(problems, []);
  await context.close();
});

test('the uniformity map can be cancelled and refuses a bad largest step', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  await page.getByLabel('Resolution').selectOption('64');
  await page.getByRole('button', { name: 'Cancel' }).click();
  assert.equal(await page.locator('#map-status').textContent(), 'Cancelled.');
  assert.equal(await page.$eval('#map-progress', (p) => p.value), 0);
  await page.getByLabel('Largest step').fill('-1');
  await page.getByLabel('Largest step').dispatchEvent('change');
  assert.match(await page.locator('#map-steps-max-error').textContent(), /^Largest step must be > 0/);
  // The message stays while the view changes (the map cannot follow it), with the field marked.
  await page.getByLabel('Kp 1').fill('10');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('kp') === '10,9');
  assert.match(await page.locator('#map-steps-max-error').textContent(), /^Largest step must be > 0/);
  assert.equal(await page.getByLabel('Largest step').getAttribute('aria-invalid'), 'true');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the map follows a mode changed while it runs, even when that run ends first', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  // The follow-up waits 250 ms for input to settle. Hold that timer (and honour clearTimeout), so
  // that the run in progress surely ends before it fires, whatever the machine's speed.
  await page.evaluate(() => {
    const [set, clear, held] = [window.setTimeout, window.clearTimeout, new Map()];
    let next = 1e9;
    window.setTimeout = (f, ms, ...args) => (ms === 250 ? (held.set(++next, f), next) : set(f, ms, ...args));
    window.clearTimeout = (id) => (held.delete(id) ? undefined : clear(id));
    window.releaseHeld = () => { const fs = [...held.values()]; held.clear(); fs.forEach((f) => f()); return fs.length; };
  });
  const mapped = (mode) => page.waitForFunction((m) => new RegExp(`^${m} · 16 × 16 cells per contender`).test(document.getElementById('map-status').textContent), mode, { timeout: 30_000 });
  await page.getByLabel('Resolution').selectOption('16');
  await mapped('parallel');
  await page.locator('#map').focus();
  await page.keyboard.press('ArrowUp');
  assert.match(await page.locator('#map-hover').textContent(), /^d0 = /);
  // Mode changed while a map runs; that run ends; then the follow-up fires.
  await page.getByLabel('Resolution').selectOption('32');
  await page.getByLabel('Mode').selectOption('serial');
  await page.waitForFunction(() => /^parallel · 32 × 32 cells per contender/.test(document.getElementById('map-status').textContent), null, { timeout: 30_000 });
  assert.equal(await page.evaluate(() => window.releaseHeld()), 1, 'the follow-up was still scheduled');
  await page.waitForFunction(() => /^serial · 32 × 32 cells per contender/.test(document.getElementById('map-status').textContent), null, { timeout: 30_000 });
  assert.equal(await page.locator('#map-hover').textContent(), '\u00a0', 'the readout of the old map is gone');
  assert.deepEqual(problems, []);
  await context.close();
});

test('steps: twenty full-precision values round-trip through the link; pasted lists are read or explained', async () => {
  const steps = Array.from({ length: 20 }, (_, i) => -(i + 1) * 0.09817477042468103);
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=serial&steps=${steps.join(',')}`);
  assert.match(await page.getByRole('status').textContent(), /^Computed: NPD and PD, 20 steps each \(serial mode\)$/);
  assert.equal((await table(page)).length, 2 * 20 * 2);
  assert.deepEqual(new URL(page.url()).searchParams.get('steps').split(',').map(Number), steps);
  // The longest numbers there are (25 characters each) fit too, once the form has re-written them.
  const longest = Array.from({ length: 20 }, (_, i) => -(1 + i / 100) * 1.2345678901234567e-6);
  const long = await open(env.browser, `${env.base}?steps=${longest.join(',')}`);
  assert.match(await long.page.getByRole('status').textContent(), /^Computed: .*, 20 steps each \(/);
  assert.deepEqual(long.problems, []);
  await long.context.close();
  // Reload: the page reads back what it wrote, and computes again.
  await page.reload();
  await page.waitForFunction(() => /^Computed:/.test(document.getElementById('status').textContent));
  assert.equal((await table(page)).length, 2 * 20 * 2);
  const tried = async (text) => {
    await page.getByLabel('Steps').fill(text);
    // Input is read once per animation frame: two frames later it has been.
    await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
    return { steps: await page.locator('#steps-error').textContent(), status: await page.getByRole('status').textContent() };
  };
  assert.match((await tried('\u22120.5, 1')).status, /^Computed: NPD and PD, 2 steps each \(serial mode\)$/, 'a typographic minus is a minus');
  assert.equal((await tried('0x10')).steps, 'Steps: “0x10” is not a number');
  assert.equal((await tried('0.5; 1')).steps, 'Steps: “0.5; 1” is not a number: separate the numbers with commas');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the table says which metrics never happened: no step, not settled', async () => {
  // Joint 2 has no step (direction 0); joint 1 is undamped (Kv = 0), so it never settles.
  const { page, problems, context } = await open(env.browser, `${env.base}?controller=pd&kv=0,4.5&direction=1,0&steps=1&tend=5`);
  const rows = await table(page);
  assert.equal(rows.length, 2);
  assert.equal(rows[0][6], 'not settled', JSON.stringify(rows[0]));
  assert.deepEqual(rows[1].slice(3, 7), ['no step', '—', '—', '—'], JSON.stringify(rows[1]));
  assert.deepEqual(problems, []);
  await context.close();
});

test('a typed q0 or direction that puts a step beyond ±100 rad is blamed beside that field', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  const settle = () => page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  // Steps 0.25…2 rad in direction +1: q0 1 = 99.5 puts the 1 rad step's target at 100.5 rad.
  await page.getByLabel('q0 1').fill('99.5');
  await settle();
  assert.equal(await page.locator('#q01-error').textContent(),
    'q0 1 puts the target of the 1 rad step beyond ±100 rad (target = q0 + m·direction)');
  assert.equal(await page.getByLabel('q0 1').getAttribute('aria-invalid'), 'true');
  assert.equal(await page.locator('#steps-error').textContent(), '');
  assert.match(await page.getByRole('status').textContent(), /^Not recomputed: an input was refused/);
  // The same refusal after an edit of the steps is the steps' own.
  await page.getByLabel('Steps').fill('0.25, 0.5');
  await settle();
  assert.match(await page.getByRole('status').textContent(), /^Computed: .*, 2 steps each \(/);
  await page.getByLabel('Steps').fill('0.25, 3');
  await settle();
  assert.match(await page.locator('#steps-error').textContent(), /^Steps must be a finite magnitude with q0 \+ m·direction within ±100 rad, got 3/);
  assert.equal(await page.locator('#q01-error').textContent(), '');
  // And a direction: 2 doubles joint 1's reach (99.5 + 2 · 0.25 = 100 rad, allowed), 3 triples it.
  await page.getByLabel('Steps').fill('0.25');
  await settle();
  await page.getByLabel('Direction 1').fill('2');
  await settle();
  assert.match(await page.getByRole('status').textContent(), /^Computed: .*, 1 step each \(/);
  await page.getByLabel('Direction 1').fill('3');
  await settle();
  assert.equal(await page.locator('#direction1-error').textContent(),
    'Direction 1 puts the target of the 0.25 rad step beyond ±100 rad (target = q0 + m·direction)');
  assert.equal(await page.locator('#steps-error').textContent(), '');
  assert.deepEqual(problems, []);
  await context.close();
});
