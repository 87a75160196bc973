// Where each heat map is worst (SPEC §15, "The map says where"): the cell of largest overshoot
// per contender, named in the map's status (`NPD 3.19 % at d0 = −2.64 rad, m = 0.375 rad`),
// ringed on its panel, and a `Load worst case of LABEL` button per contender. No state: map.js
// gives it the merged result and the layout the core drew it with.
import { MAP_AXES } from './map-spec.js';
import { short } from './parse.js';

/** A map's name: its contender's label, or its law in capitals (NPD, PD, …), as in the legend. */
export const nameOf = (m) => (m.contender && m.contender !== m.controller ? m.contender : m.controller.toUpperCase());

/** A signed number with a true minus sign and `digits` decimals. */
const signed = (v, digits) => v.toFixed(digits).replace(/^-/, '\u2212');

/**
 * Per map of `result`: its worst cell `{ name, value, i, j, index }` (row i, d0 index j, the first
 * of equal maxima, a failed cell's NaN left out), or `{ name, value: null }` when every cell failed.
 */
export function worstCells(result) {
  const cols = result.d0.length;
  return result.maps.map((m) => {
    let index = -1;
    m.overshootPct.forEach((v, k) => {
      if (v === v && (index < 0 || v > m.overshootPct[index])) index = k;
    });
    if (index < 0) return { name: nameOf(m), value: null };
    return { name: nameOf(m), value: m.overshootPct[index], i: Math.floor(index / cols), j: index % cols, index };
  });
}

/** Where cell (i, j) of `result` is: `d0 = −2.64 rad, m = 0.375 rad` (or the row's quantity). */
export function whereText(result, i, j) {
  const q = result.yAxis?.quantity ?? 'step';
  const row = q === 'step'
    ? `m = ${short(result.steps[i])} rad`
    : `${MAP_AXES[q].label} = ${short(result.yAxis.values[i])} ${MAP_AXES[q].unit}`;
  return `d0 = ${signed(result.d0[j], 2)} rad, ${row}`;
}

/** The status's worst overshoot: `NPD 3.19 % at d0 = −2.64 rad, m = 0.375 rad; PD …`. */
export function worstText(result, worst) {
  return worst.map((w) => (w.value == null
    ? `${w.name}: every cell failed`
    : `${w.name} ${w.value.toFixed(2)} % at ${whereText(result, w.i, w.j)}`)).join('; ');
}

/** The rectangle of cell (i, j) in one panel of `layout` (canvas pixels): { left, top, w, h }. */
export function cellRect(panel, result, i, j) {
  const { x, y, rows } = panel;
  const w = (x.end - x.start) / result.d0.length;
  const n = result.steps.length;
  // Rows of a log (or uneven) axis differ in height: their edges come with the layout.
  const [bottom, top] = rows
    ? [rows[i] + 1, rows[i + 1]]
    : [y.end - i * ((y.end - y.start) / n), y.end - (i + 1) * ((y.end - y.start) / n)];
  return { left: x.start + j * w, top, w, h: bottom - top };
}

/** Rings each panel's worst cell (a black circle with a white one inside) on `canvas`. */
export function ringWorst(canvas, result, layout, worst, dpr) {
  const ctx = canvas.getContext('2d');
  ctx.save();
  layout.forEach((panel, k) => {
    const w = worst[k];
    if (!w || w.value == null) return;
    const r = cellRect(panel, result, w.i, w.j);
    const radius = Math.max(r.w, r.h) / 2 + 4 * dpr;
    for (const [width, colour] of [[3 * dpr, '#000'], [dpr, '#fff']]) {
      ctx.beginPath();
      ctx.arc(r.left + r.w / 2, r.top + r.h / 2, radius, 0, 2 * Math.PI);
      ctx.lineWidth = width;
      ctx.strokeStyle = colour;
      ctx.stroke();
    }
  });
  ctx.restore();
}

/** One `Load worst case of LABEL` button per map with a worst cell, in `container`; `load(w)` on a click. */
export function worstButtons(container, worst, load) {
  container.replaceChildren(...worst.filter((w) => w.value != null).map((w) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = `Load worst case of ${w.name}`;
    b.addEventListener('click', () => load(w));
    return b;
  }));
}
