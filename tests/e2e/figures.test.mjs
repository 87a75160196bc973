// Figures that travel, in Chromium against www/ on 127.0.0.1: PNG at 3× the screen size, SVG
// from the same chart code, file names carrying mode, laws and a hash of the view, a CSV whose
// comment header reproduces the runs, the "Paper figures" list, a subtitle that carries the
// conditions (500 Hz …) in lines that fit the canvas, and PNGs whose pHYs says 96 dpi × the scale.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { start, open } from './browser.mjs';
import { crc32, pixelsPerMetre, readDensity } from '../../www/png.js';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

const grab = async (page, selector) => {
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
  return { name: dl.suggestedFilename(), bytes: readFileSync(await dl.path()) };
};

test('PNG at 3× the canvas size by default, SVG with the subtitle, names with mode, laws and a view hash', async () => {
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=redundant&controller=pd&kv=4.5,3.25&steps=0.5,1`);
  const css = await page.$eval('#phase', (c) => ({ w: c.clientWidth, h: c.clientHeight }));
  assert.equal(await page.getByLabel('PNG scale').inputValue(), '3');
  const png = await grab(page, 'button.png[data-chart="phase"]');
  assert.match(png.name, /^sepa-redundant-pd-[0-9a-f]{6}-phase\.png$/);
  // PNG: the IHDR chunk's width and height (big-endian, bytes 16–23).
  const size = (b) => [b.readUInt32BE(16), b.readUInt32BE(20)];
  assert.deepEqual(size(png.bytes), [3 * css.w, 3 * css.h], `3 × ${css.w} × ${css.h} CSS px`);
  await page.getByLabel('PNG scale').selectOption('1');
  assert.deepEqual(size((await grab(page, 'button.png[data-chart="phase"]')).bytes), [css.w, css.h]);
  const svg = await grab(page, 'button.svg[data-chart="phase"]');
  assert.equal(svg.name, png.name.replace('.png', '.svg'));
  const text = svg.bytes.toString('utf8');
  assert.match(text, new RegExp(`^<svg[^>]*width="${css.w}" height="${css.h}"`));
  assert.match(text, /redundant mode · PD · Kv2 = 3\.25/);
  // Another view, another hash.
  await page.getByLabel('Kv 2').fill('3');
  await page.waitForFunction(() => /kv=4.5,3&/.test(location.search));
  const other = await grab(page, 'button.png[data-chart="phase"]');
  assert.notEqual(other.name, png.name);
  assert.match(other.name, /^sepa-redundant-pd-[0-9a-f]{6}-phase\.png$/);
  assert.deepEqual(problems, []);
  await context.close();
});

test("the CSV's experiment line parses back into the experiment that computes the same CSV; every series column is simulate()'s", async () => {
  const link = `${env.base}?mode=serial&controller=both&kp=9,12&kv=4.5,4.5&q0=0.1,1.2&direction=1,-1&steps=0.5,1.25&tend=6`;
  const { page, context } = await open(env.browser, link);
  const csv = (await grab(page, '#download-csv')).bytes.toString('utf8').trim().split('\n');
  const comments = csv.filter((l) => l.startsWith('#'));
  const field = (name) => comments.find((l) => l.startsWith(`# ${name}: `)).slice(name.length + 4);
  const experiment = JSON.parse(field('experiment'));
  assert.deepEqual(experiment, {
    mode: 'serial', contenders: [{ law: 'npd' }, { law: 'pd' }], kp: [9, 12], kv: [4.5, 4.5], lambda: [2, 2], k: [2, 2],
    q0: [0.1, 1.2], direction: [1, -1], steps: [0.5, 1.25], tEnd: 6,
  });
  assert.equal(JSON.parse(field('view')).mode, 'serial');
  assert.equal(new URL(field('link')).search, new URL(page.url()).search);
  const body = csv.filter((l) => !l.startsWith('#'));
  const [header, ...rows] = body;
  const columns = header.split(',');
  assert.deepEqual(columns.slice(3, 5), ['q1_rad (links AC & BD)', 'q2_rad (links CP & DP)']);
  // The experiment line parsed back and computed again by a fresh engine: the same CSV, every
  // row and column.
  const again = await page.evaluate(async (e) => {
    const { Playground } = await import('./pkg/sepa_lite.js');
    const p = new Playground();
    p.compute(e);
    return p.csv().trim().split('\n');
  }, experiment);
  assert.equal(again.length, body.length);
  again.forEach((line, i) => assert.equal(line, body[i], `line ${i}`));
  // And each (law, step) run through simulate() from the experiment's scenario: the numbers of
  // all fifteen series columns, read by their headers.
  const runs = await page.evaluate(async (e) => {
    const { simulate } = await import('./pkg/sepa_lite.js');
    return e.contenders.map((c) => c.law).flatMap((law) => e.steps.map((m) => {
      const r = simulate({
        mode: e.mode, controller: law, kp: e.kp, kv: e.kv, lambda: e.lambda, k: e.k, q0: e.q0,
        target: e.q0.map((q, i) => q + m * e.direction[i]), tEnd: e.tEnd,
      });
      const series = [r.t, r.q[0], r.q[1], r.qdot[0], r.qdot[1], r.e[0], r.e[1], r.u[0], r.u[1],
        r.omega[0], r.omega[1], r.lyapunov, r.motors.A, r.motors.B, r.motors.C];
      return { law, m, series: series.map((s) => [...s]) };
    }));
  }, experiment);
  const names = ['t_s', 'q1_rad', 'q2_rad', 'qdot1_rad_s', 'qdot2_rad_s', 'e1_rad', 'e2_rad', 'u1_Nm', 'u2_Nm',
    'omega1', 'omega2', 'V_J', 'tauA_Nm', 'tauB_Nm', 'tauC_Nm'];
  const at = names.map((n) => columns.findIndex((c) => c === n || c.startsWith(`${n} (`)));
  assert.ok(at.every((c) => c > 0), `every series has its column: ${header}`);
  assert.equal(rows.length, runs.reduce((n, r) => n + r.series[0].length, 0));
  let i = 0;
  for (const run of runs) {
    for (let j = 0; j < run.series[0].length; j += 1, i += 1) {
      const cells = rows[i].split(',');
      assert.deepEqual([cells[0], Number(cells[1])], [run.law, run.m]);
      assert.deepEqual(at.map((c) => Number(cells[c])), run.series.map((s) => s[j]), `row ${i}`);
    }
  }
  await context.close();
});

test('the Paper figures list links each of Figs. 3–21 to its mode and chart alone', async () => {
  const { page, problems, context } = await open(env.browser, env.base);
  await page.getByText('Paper figures').click();
  const links = page.locator('#paper-figures a');
  assert.equal(await links.count(), 19);
  const fig16 = page.getByRole('link', { name: 'Fig. 16. Phase plane of link BD (Normal Parallel Mode)' });
  assert.equal(await fig16.getAttribute('href'), '?mode=parallel&view=phase');
  await fig16.click();
  // The click navigates: until the new page has its status, there is none to read.
  await page.waitForURL(/view=phase/);
  await page.waitForFunction(() => /^Computed:/.test(document.getElementById('status')?.textContent ?? ''));
  assert.equal(await page.locator('#phase').isVisible(), true);
  assert.equal(await page.locator('#response').isVisible(), false);
  assert.deepEqual(problems, []);
  await context.close();
});

test("the subtitle at 500 Hz names the conditions on lines that fit the canvas; the PNG's pHYs reads back 96 dpi × the scale", async () => {
  const realtime = 'controlRate=500&delay=1&encoder=4096&velocityFilterHz=50&torqueLimit=20,20,20';
  const { page, problems, context } = await open(env.browser, `${env.base}?mode=serial&c1=npd&c2=pd&c3=pid&c4=seraji&c5=armstrong&c6=lewis&tend=4&${realtime}`);
  for (const chart of ['response', 'phase', 'robot']) {
    await page.waitForFunction((c) => !('stale' in document.getElementById(c).dataset), chart);
    const { description, widths, width } = await page.$eval(`#${chart}`, (canvas) => {
      const dpr = window.devicePixelRatio;
      const ctx = document.createElement('canvas').getContext('2d');
      ctx.font = `${10.5 * dpr}px sans-serif`;
      const lines = canvas.getAttribute('aria-description') ?? '';
      return { description: lines, widths: [ctx.measureText(lines).width], width: canvas.width };
    });
    assert.match(description, /500 Hz, delay 1, encoder 4096, filter 50 Hz, limit 20 N·m/, `${chart}: ${description}`);
    assert.match(description, /serial mode · NPD, PD, PID, Seraji, Armstrong and Lewis · the paper's gains/);
    assert.match(description, /t end 4 s/);
    assert.ok(widths[0] > width, `${chart}: six contenders and the conditions take more than one line`);
  }
  // Each line the core drew, measured by the browser's own font: within the canvas.
  const lines = await page.evaluate(async () => {
    const { Playground } = await import('./pkg/sepa_lite.js');
    const canvas = document.getElementById('phase');
    const dpr = window.devicePixelRatio;
    const p = new Playground();
    const link = new URLSearchParams(location.search);
    const contenders = [1, 2, 3, 4, 5, 6].map((i) => ({ law: link.get(`c${i}`) }));
    p.compute({ mode: 'serial', contenders, tEnd: 4, controlRate: 500, delay: 1, encoder: 4096, velocityFilterHz: 50, torqueLimit: [20, 20, 20] });
    const off = document.createElement('canvas');
    off.width = canvas.width;
    off.height = canvas.height;
    const { subtitle } = p.draw('phase', off, dpr, false);
    const ctx = off.getContext('2d');
    ctx.font = `${10.5 * dpr}px sans-serif`;
    return subtitle.map((line) => ({ line, width: ctx.measureText(line).width, room: off.width }));
  });
  assert.ok(lines.length > 1, JSON.stringify(lines));
  for (const { line, width, room } of lines) assert.ok(width <= room, `${line}: ${width} px of ${room}`);
  assert.equal(
    (await page.$eval('#phase', (c) => c.getAttribute('aria-description'))),
    lines.map((l) => l.line).join(' '),
    "the page's canvas carries the lines drawn",
  );
  // The PNG at 3× and at 1×: a pHYs chunk right after IHDR, 96 dpi × the scale, its CRC right.
  for (const scale of ['3', '1']) {
    await page.getByLabel('PNG scale').selectOption(scale);
    const { bytes } = await grab(page, 'button.png[data-chart="phase"]');
    const density = readDensity(bytes);
    assert.deepEqual(density, { x: pixelsPerMetre(Number(scale)), y: pixelsPerMetre(Number(scale)), unit: 1, dpi: density.dpi, crcOk: true });
    // Whole pixels per metre: within half of one (0.0127 dpi) of 96 dpi × the scale.
    assert.ok(Math.abs(density.dpi - 96 * Number(scale)) < 0.013, `${density.dpi} dpi at ${scale}×`);
    assert.equal(bytes.toString('latin1', 37, 41), 'pHYs', 'right after IHDR');
    // Every chunk's CRC holds, and Chromium decodes the file at its size.
    for (let at = 8; at < bytes.length;) {
      const length = bytes.readUInt32BE(at);
      assert.equal(bytes.readUInt32BE(at + 8 + length), crc32(bytes.subarray(at + 4, at + 8 + length)), `chunk at ${at}`);
      at += 12 + length;
    }
    const decoded = await page.evaluate(async (b) => {
      const image = await createImageBitmap(new Blob([new Uint8Array(b)], { type: 'image/png' }));
      return [image.width, image.height];
    }, [...bytes]);
    assert.deepEqual(decoded, [bytes.readUInt32BE(16), bytes.readUInt32BE(20)]);
  }
  assert.deepEqual(problems, []);
  await context.close();
});
