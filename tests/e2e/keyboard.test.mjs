// The page by keyboard alone (Debian's Chromium): the skip links are the first Tab stops, shown
// when focused, and each moves focus to its target (the plots, the map, the design panel), so
// that the next Tab is that part's first control; Time is two Tabs and an Enter away.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open } from './browser.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

const focused = (page) => page.evaluate(() => {
  const el = document.activeElement;
  const r = el.getBoundingClientRect();
  return { id: el.id, text: el.textContent.trim().slice(0, 40), tag: el.tagName, box: { x: r.x, y: r.y, width: r.width, height: r.height } };
});

const LINKS = [
  ['Skip to the plots', 'time-cursor', 'time'],
  // The map's intro defines d0 with its glossary button: the map's first stop.
  ['Skip to the map', 'uniformity', 'What is d0?'],
  ['Skip to the design panel', 'design-summary', null],
];

for (const [width, height] of [[1366, 768], [390, 844]]) {
  test(`at ${width} × ${height} the skip links come first, show when focused and move focus to their targets`, async () => {
    const { page, problems, context } = await open(env.browser, env.base);
    await page.setViewportSize({ width, height });
    for (const [i, [name, target, next]] of LINKS.entries()) {
      if (i > 0) {
        // Afresh, so that Tab starts from the top of the page again.
        await page.goto(env.base);
        await page.waitForFunction(() => /^Computed:/.test(document.getElementById('status').textContent));
      }
      for (let k = 0; k <= i; k += 1) await page.keyboard.press('Tab');
      const link = await focused(page);
      assert.equal(link.text, name, `Tab ${i + 1} focuses "${name}"`);
      assert.ok(link.box.y >= 0 && link.box.y + link.box.height <= height && link.box.width > 20, `"${name}" is shown while focused (${JSON.stringify(link.box)})`);
      await page.keyboard.press('Enter');
      await page.waitForFunction((id) => document.activeElement?.id === id, target);
      const at = await focused(page);
      assert.ok(at.box.y < height && at.box.y + at.box.height > 0, `${target} scrolled into view (y = ${at.box.y})`);
      if (next) {
        await page.keyboard.press('Tab');
        const reached = await focused(page);
        assert.equal(reached.id || reached.text, next, `after "${name}", Tab reaches ${next}`);
      }
      // Unfocused, the link is off screen.
      const hidden = await page.getByRole('link', { name }).evaluate((a) => a.getBoundingClientRect().bottom);
      assert.ok(hidden <= 0 || hidden > window.innerHeight, `"${name}" hidden when not focused`);
    }
    // The design panel's summary opens it with Enter.
    assert.equal(await page.locator('#design').evaluate((d) => d.open), false);
    await page.keyboard.press('Enter');
    assert.equal(await page.locator('#design').evaluate((d) => d.open), true);
    assert.deepEqual(problems, []);
    await context.close();
  });
}
