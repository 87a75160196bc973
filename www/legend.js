// The figures' one legend: above the plots, each step's colour and each contender's
// line style, drawn as small inline SVG swatches from the charts' own styles (the step palette of
// overlay.js, the dash patterns the core gives: `contenderDash`). The charts on the page are then
// drawn without those entries (`Playground.draw(…, false)`); their own entries (targets, the
// switching line, …) stay in each chart. A chart alone (view=NAME) keeps its own legend instead.
import { contenderDash } from './pkg/sepa_lite.js';
import { $ } from './dom.js';
import { contenderNames } from './contenders.js';
import { stepColor } from './overlay.js';
import { short } from './parse.js';

const SVG = 'http://www.w3.org/2000/svg';
const MUTED = '#555555'; // the charts' MUTED (src/charts/style.rs)
const MANY_RUNS = 16; // the charts' MANY_RUNS: beyond it their curves are 1 px wide, not 2

/** Whether each chart draws its own steps and contenders: a chart alone (view=NAME) does. */
export function chartLegends() {
  return document.body.classList.contains('single');
}

/** A 28 × 10 px line swatch in `color`, `width` px wide, dashed by `dash` (CSS px on/off lengths, or none). */
function swatch(color, dash, width) {
  const svg = document.createElementNS(SVG, 'svg');
  svg.setAttribute('width', '28');
  svg.setAttribute('height', '10');
  svg.setAttribute('aria-hidden', 'true');
  const line = document.createElementNS(SVG, 'line');
  for (const [k, v] of Object.entries({ x1: 1, y1: 5, x2: 27, y2: 5, stroke: color, 'stroke-width': width })) line.setAttribute(k, String(v));
  if (dash) line.setAttribute('stroke-dasharray', dash.join(' '));
  svg.append(line);
  return svg;
}

function entry(color, dash, width, text, data) {
  const li = document.createElement('li');
  Object.assign(li.dataset, data);
  li.append(swatch(color, dash, width), document.createTextNode(text));
  return li;
}

/** Fills the legend for a computed view state: its steps, then its contenders. */
export function fillLegend(state) {
  const box = $('figure-legend');
  if (!box) return;
  // An edit of a gain leaves the steps and the line-up as they were: nothing to rebuild (a new
  // legend would lay the page out again).
  const names = contenderNames(state.contenders ?? []);
  // The charts' curve width (charts::style::curve_width), so that a swatch is its curve.
  const width = state.steps.length * Math.max(1, names.length) > MANY_RUNS ? 1 : 2;
  const key = JSON.stringify([state.steps, names, width]);
  if (box.dataset.key === key) return;
  box.dataset.key = key;
  const steps = document.createElement('ul');
  steps.className = 'legend-steps';
  steps.setAttribute('aria-label', 'Colour of each step');
  state.steps.forEach((m, i) => steps.append(entry(stepColor(i), null, width, `m = ${short(m)} rad`, { step: String(i) })));
  const lineup = document.createElement('ul');
  lineup.className = 'legend-contenders';
  lineup.setAttribute('aria-label', 'Line style of each contender');
  names.forEach((name, i) => {
    const dash = contenderDash(i, width);
    lineup.append(entry(MUTED, dash ? [...dash] : null, width, name, { contender: String(i), dash: dash ? [...dash].join(',') : 'solid' }));
  });
  box.replaceChildren(steps, lineup);
}
