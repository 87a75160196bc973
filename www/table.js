// The metrics table: one row per contender, step and joint, the contender named by the page's
// name for it (its label, else its law: contenders.js contenderNames) (SPEC §5's metrics, as the core returns them),
// with the run's closeness to a flat configuration (SPEC §9) on both of its joints' rows.
import { OnScreen, whenIdle } from './later.js';
import { short } from './parse.js';

const SATURATION = 8; // the column of the motors' time at their torque limit
const fmt = (v, digits = 3) => (v === null || v === undefined ? '—' : v.toFixed(digits));

/**
 * The run's closeness to a flat configuration of the linkage (SPEC §9): s_min, its time, and
 * whether the run crossed a flat rhombus that the straight path from q0 to the target did not
 * need (more sign changes of sin(q2 − q1) than the path's own: overshoot carried it through).
 */
function singularity(s) {
  if (!s) return ['—', '—', '—'];
  return [fmt(s.min, 3), fmt(s.tMin, 2), s.crossings > s.pathCrossings ? 'yes (overshoot)' : 'no'];
}

/**
 * The fraction of the run each motor spent at its torque limit (SPEC §12), "A 12.0 %, B 0 %";
 * a motor that never acts (C in the parallel mode) is left out; "—" without a limit.
 */
export function saturation(torque) {
  const s = torque.saturated;
  if (!s) return '—';
  const pct = (v) => (v === 0 ? '0 %' : `${(100 * v).toFixed(1)} %`);
  return Object.keys(s).filter((m) => s[m] > 0 || torque.peak[m] > 0).map((m) => `${m} ${pct(s[m])}`).join(', ') || '—';
}

let pending = null; // the rows not yet written, while the table is off screen
const onScreen = new OnScreen(200, () => writeTable());

/**
 * Fills the table with the rows of a computed experiment: now when the table is on screen, else
 * when it comes near the viewport or the page is idle (the heaviest view's 80 rows cost the
 * browser ~10 ms of style and layout per edit; table[data-stale] meanwhile).
 */
export function fillTable(rows, names = []) {
  const table = document.getElementById('metrics');
  onScreen.watch(table);
  const first = pending === null;
  pending = { rows, names };
  if (onScreen.isNear(table)) writeTable();
  else {
    table.dataset.stale = '';
    if (first) whenIdle(() => writeTable());
  }
}

/**
 * Writes the pending rows, if any, into the table's body (now: also before printing), reusing its
 * rows and cells and writing only the texts that changed (an edit changes the numbers, rarely the
 * rows: rebuilding the heaviest view's 80 rows × 12 cells laid the whole page out again).
 */
export function writeTable() {
  if (pending === null) return;
  const { rows, names } = pending;
  pending = null;
  const table = document.getElementById('metrics');
  delete table.dataset.stale;
  const body = table.tBodies[0];
  const lines = [];
  const perContender = rows.length / Math.max(1, names.length);
  rows.forEach((row, r) => {
    row.metrics.forEach((m, j) => {
      const peak = Math.max(...Object.values(row.torque.peak));
      // A joint without a step has no metrics; a response that never reaches 90 % or never
      // stays in the 2 % band says so. One that never passes its target (overshoot 0: r ≤ 1
      // throughout, src/metrics.rs) has no peak: SPEC §5's peak time is then where r is largest,
      // for an overdamped response t end, which would read like a late peak.
      const metric = (v, digits, never) => (m ? (v === null ? never : fmt(v, digits)) : '—');
      const name = names[Math.floor(r / perContender)] ?? row.contender ?? row.law.toUpperCase();
      lines.push([name, short(row.step), String(j + 1),
        m ? fmt(m.overshootPct, 2) : 'no step', m && m.overshootPct === 0 ? 'no peak' : metric(m?.peakTime, 2, '—'),
        metric(m?.riseTime, 3, 'not reached'), metric(m?.settlingTime, 3, 'not settled'), fmt(peak, 2),
        saturation(row.torque), ...singularity(row.singularity)]);
    });
  });
  while (body.rows.length > lines.length) body.lastElementChild.remove();
  lines.forEach((cells, i) => {
    const tr = body.rows[i] ?? body.appendChild(newRow(cells.length));
    cells.forEach((text, c) => {
      const td = tr.cells[c];
      if (td.textContent !== text) td.textContent = text;
    });
  });
}

/** An empty row of `n` cells; the saturation column's cell carries its class. */
function newRow(n) {
  const tr = document.createElement('tr');
  for (let c = 0; c < n; c += 1) {
    const td = tr.insertCell();
    if (c === SATURATION) td.className = 'saturated';
  }
  return tr;
}
