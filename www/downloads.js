// Downloads: each chart as PNG (drawn again off screen at the chosen scale, 3× the screen size by
// default, its pHYs chunk saying 96 dpi × that scale) or SVG (the same chart code as `sepa
// figures`), the runs as CSV (SPEC §7) headed by comment lines holding the experiment and the
// permalink, the view's first contender exported as sepa_controller.h and sepa_controller.rs
// (SPEC §18, with a note of their conditions), and the view's link copied. Every chart or CSV
// file is named by mode, laws and a short hash of the view: sepa-parallel-npd-pd-3fa2c1-phase.png.
// The SVG and the exported controller are in the page's full module (wasm.js): its own engine
// computes the view shown again there, the same numbers as the page's engine.
import { Playground as FullPlayground } from './pkg/sepa.js';
import { focusedRun } from './cursor.js';
import { $ } from './dom.js';
import { withDensity } from './png.js';
import { spec } from './state.js';
import { toQuery } from './url.js';
import { fullWasm } from './wasm.js';

let page = null; // the page's context (app.js): the view shown and its engine
const files = { engine: null, spec: null }; // the full module's engine and the spec it holds

/**
 * The full module's engine holding what the page's engine holds (the spec it computed last,
 * `page.computed`, read at the click): instantiated and computed when first asked.
 */
async function filesEngine(computed) {
  await fullWasm();
  files.engine ??= new FullPlayground();
  if (files.spec !== computed) {
    files.engine.compute(computed);
    files.spec = computed;
  }
  return files.engine;
}

/** Saves `blob` as a file called `name`. */
export function download(name, blob) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

/** Six hex digits of the FNV-1a hash of `text`. */
export function shortHash(text) {
  let h = 2166136261;
  for (let i = 0; i < text.length; i += 1) h = Math.imul(h ^ text.charCodeAt(i), 16777619) >>> 0;
  return h.toString(16).padStart(8, '0').slice(0, 6);
}

/** The file name stem of the view on screen: sepa-MODE-LAWS-HASH. */
export function baseName(state = page.shown()) {
  if (!state) return 'sepa-view';
  const laws = state.contenders.map((c) => c.law).join('-');
  return `sepa-${state.mode}-${laws}-${shortHash(toQuery(state))}`;
}

/** The chosen PNG scale: the select's value, 3 when there is none (an embed). */
export function pngScale() {
  const v = Number($('png-scale')?.value);
  return Number.isFinite(v) && v > 0 ? v : 3;
}

/**
 * A canvas of `css` size (CSS pixels) × `scale`, drawn by `paint(canvas, scale)`, as a PNG blob
 * whose pHYs chunk says 96 dpi × `scale` (so it prints at the screen's size). Off screen: the
 * canvas on the page keeps its size.
 */
export async function pngAt(css, scale, paint) {
  const canvas = document.createElement('canvas');
  canvas.width = Math.round(css.width * scale);
  canvas.height = Math.round(css.height * scale);
  paint(canvas, scale);
  const blob = await new Promise((resolve) => canvas.toBlob(resolve, 'image/png'));
  const bytes = withDensity(new Uint8Array(await blob.arrayBuffer()), scale);
  return new Blob([bytes], { type: 'image/png' });
}

/** The CSV of the kept result, after `#` lines: the experiment as JSON and the permalink. */
export function csvText() {
  const state = page.shown();
  const query = toQuery(state);
  const link = `${location.origin === 'null' ? location.href.split('?')[0] : location.origin + location.pathname}${query}`;
  return [
    '# SEPA PD Playground trajectories (long form: one row per law, step and sample)',
    `# experiment: ${JSON.stringify(spec(state))}`,
    `# view: ${JSON.stringify(state)}`,
    `# link: ${link}`,
    page.engine.csv(),
  ].join('\n');
}

/** The "PNG scale" select above the charts (made here: the charts' markup stays as it is). */
function addScaleSelect() {
  const tools = document.createElement('p');
  tools.className = 'figure-tools';
  const label = document.createElement('label');
  label.htmlFor = 'png-scale';
  label.textContent = 'PNG scale';
  const select = document.createElement('select');
  select.id = 'png-scale';
  for (const s of [1, 2, 3, 4]) select.add(new Option(`${s}× the screen size`, String(s), s === 3, s === 3));
  const note = document.createElement('span');
  note.className = 'unit';
  note.textContent = 'for every PNG button; SVG is drawn at the screen size and scales in print';
  tools.append(label, ' ', select, ' ', note);
  document.querySelector('.plots').before(tools);
}

/**
 * Export controller: the kept view's first contender as sepa_controller.h and
 * sepa_controller.rs, and the conditions they assume in the note beside the buttons (a view
 * without a control rate is refused there, naming controlRate).
 */
async function exportController() {
  let exported;
  try {
    exported = (await filesEngine(page.computed)).exportController();
  } catch (e) {
    $('copy-note').textContent = `Export controller: ${e.message}`;
    return;
  }
  download('sepa_controller.h', new Blob([exported.c], { type: 'text/x-c' }));
  download('sepa_controller.rs', new Blob([exported.rust], { type: 'text/x-rust' }));
  $('copy-note').textContent = `Exported sepa_controller.h and sepa_controller.rs: ${exported.note}. `
    + 'Their golden vectors: sepa export (docs/export.md).';
}

/** The PNG and SVG buttons, the PNG scale, the CSV button, Export controller and Copy link. */
export function wireDownloads(context) {
  page = context;
  addScaleSelect();
  for (const b of document.querySelectorAll('button.png')) {
    const chart = b.dataset.chart;
    b.addEventListener('click', async () => {
      const canvas = $(chart);
      const scale = pngScale();
      const blob = await pngAt({ width: canvas.clientWidth, height: canvas.clientHeight }, scale,
        // The robot as on screen: the focused contender in full (the legend back in the figure).
        (off, s) => (chart === 'robot'
          ? page.engine.drawRobot(off, s, focusedRun()?.contenderIndex ?? 0, true)
          : page.engine.draw(chart, off, s)));
      download(`${baseName()}-${chart}.png`, blob);
    });
    // SVG beside each PNG button: the same chart at the canvas's CSS size, scale 1.
    const svg = document.createElement('button');
    svg.type = 'button';
    svg.className = 'svg';
    svg.dataset.chart = chart;
    svg.disabled = b.disabled;
    svg.textContent = 'SVG';
    svg.setAttribute('aria-label', b.getAttribute('aria-label').replace('PNG', 'SVG'));
    svg.addEventListener('click', async () => {
      const canvas = $(chart);
      const [width, height, name, computed] = [canvas.clientWidth, canvas.clientHeight, `${baseName()}-${chart}.svg`, page.computed];
      let text;
      try {
        text = (await filesEngine(computed)).svg(chart, width, height);
      } catch (e) {
        $('copy-note').textContent = `SVG not written: ${e.message}`;
        return;
      }
      download(name, new Blob([text], { type: 'image/svg+xml' }));
    });
    b.after(svg);
  }
  $('download-csv').addEventListener('click', () => download(`${baseName()}.csv`, new Blob([csvText()], { type: 'text/csv' })));
  $('export-controller').addEventListener('click', exportController);
  $('copy-link').addEventListener('click', async () => {
    try {
      await navigator.clipboard.writeText(location.href);
      $('copy-note').textContent = 'Link copied.';
    } catch {
      $('copy-note').textContent = `Link: ${location.href}`;
    }
  });
}
