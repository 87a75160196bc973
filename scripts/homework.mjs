// The homework question of docs/design.md in the page (headless Chromium, the built www/pkg):
// serial mode, where is PD's worst overshoot, does NPD fix it, which PD gains keep it under 1 %,
// step by step with `Load worst case of PD` and the design panel. `node scripts/homework.mjs`
// prints each step, its time since the page opened and what the page says.
import { start, open } from '../tests/e2e/browser.mjs';
const env = await start();
const t0 = Date.now();
const log = (step, text) => console.log(`${step} [${((Date.now() - t0) / 1000).toFixed(1)} s] ${text}`);
const { page, problems, context } = await open(env.browser, `${env.base}?mode=serial`);
const mapStatus = () => page.locator('#map-status').textContent();
const mapped = async (old) => {
  await page.waitForFunction((o) => { const t = document.getElementById('map-status').textContent; return t !== o && / 64 × 64 cells per contender: \d+ ms/.test(t); }, old ?? '', { timeout: 300_000 });
  return mapStatus();
};
let status = await mapped();
log('1 open ?mode=serial (the map follows at 64 × 64)', status);
await page.getByRole('button', { name: 'Load worst case of PD' }).click();
await page.waitForFunction(() => /computed in/.test(document.getElementById('status').textContent));
const rows = await page.$$eval('#metrics tbody tr', (trs) => trs.map((tr) => [...tr.cells].slice(0, 7).map((c) => c.textContent)));
const shown = await page.evaluate(async () => (await import('./app.js')).page.shown());
log('2 Load worst case of PD', `q0 = ${JSON.stringify(shown.q0)}, steps = ${shown.steps}; table: ${rows.map((r) => r.join(' | ')).join(' // ')}`);
await page.locator('#design summary').click();
await page.getByLabel('Law to design').selectOption('pd');
await page.getByLabel('Overshoot bound').fill('1');
await page.getByRole('button', { name: 'Design gains' }).click();
await page.waitForFunction(() => document.getElementById('design-status').dataset.state !== 'running', null, { timeout: 600_000, polling: 200 });
const answer = await page.$$eval('#design-answer tbody tr', (trs) => trs.map((tr) => `${tr.cells[0].textContent}: ${tr.cells[1].textContent}`));
log('3 Gain design: Law to design pd, Overshoot bound 1, Design gains', `${await page.locator('#design-status').textContent()}\n   ${answer.join('\n   ')}`);
const before = await mapStatus();
await page.getByRole('button', { name: 'Apply' }).click();
await page.waitForFunction(() => /computed in/.test(document.getElementById('status').textContent));
log('4 Apply', await page.locator('#design-note').textContent());
status = await mapped(before);
log('5 the map follows', status);
console.log('problems', problems);
await context.close();
await env.close();
