// Writes docs/screenshot.png: the default view in headless Chromium at 1366 × 900 (devicePixelRatio
// 1), the time cursor at 1.2 s so that the robot view shows the linkage in motion.
//   build_www first (scripts/tools.sh), then: node scripts/screenshot.mjs [OUT]
// (189 KB as Debian's Chromium 156 writes it.)
import { join } from 'node:path';
import { open, start, ROOT } from '../tests/e2e/browser.mjs';

const out = process.argv[2] ?? join(ROOT, 'docs', 'screenshot.png');
const env = await start();
try {
  const { page, problems, context } = await open(env.browser, env.base, { dpr: 1 });
  await page.setViewportSize({ width: 1366, height: 900 });
  await page.waitForTimeout(300); // the resize redraw
  await page.getByLabel('Time', { exact: true }).evaluate((el) => {
    el.value = '1.2';
    el.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await page.screenshot({ path: out });
  if (problems.length) throw new Error(problems.join('\n'));
  await context.close();
} finally {
  await env.close();
}
