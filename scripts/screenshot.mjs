// Writes the README's screenshots in docs/: the default view in headless Chromium
// (devicePixelRatio 1), the time cursor at 1.2 s so that the robot view shows the linkage in
// motion:
//   docs/screenshot.png         1366 × 900, the page's top (the README's first picture)
//   docs/screen-1366x768.png    a laptop: the sticky controls column beside two charts per row
//   docs/screen-801x900.png     a narrow desktop window
//   docs/screen-390x844.png     a phone, the Controls sheet open under the charts
//   build_www first (scripts/tools.sh), then: node scripts/screenshot.mjs [DIR]
import { join } from 'node:path';
import { open, start, ROOT } from '../tests/e2e/browser.mjs';

const dir = process.argv[2] ?? join(ROOT, 'docs');
const SHOTS = [
  ['screenshot.png', 1366, 900],
  ['screen-1366x768.png', 1366, 768],
  ['screen-801x900.png', 801, 900],
  ['screen-390x844.png', 390, 844],
];
const env = await start();
try {
  for (const [name, width, height] of SHOTS) {
    const { page, problems, context } = await open(env.browser, env.base, { dpr: 1 });
    await page.setViewportSize({ width, height });
    await page.waitForTimeout(300); // the resize redraw
    await page.getByLabel('Time', { exact: true }).evaluate((el) => {
      el.value = '1.2';
      el.dispatchEvent(new Event('input', { bubbles: true }));
    });
    if (width <= 600) await page.getByRole('button', { name: 'Controls' }).click();
    await page.waitForTimeout(200);
    await page.screenshot({ path: join(dir, name) });
    if (problems.length) throw new Error(problems.join('\n'));
    await context.close();
  }
} finally {
  await env.close();
}
