// The metrics table: one row per law, step and joint (SPEC §5's metrics, as the core returns them),
// with the run's closeness to a flat configuration (SPEC §9) on both of its joints' rows.
import { short } from './parse.js';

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

/** Replaces the table's body with the rows of a computed experiment. */
export function fillTable(rows) {
  const body = document.querySelector('#metrics tbody');
  const fragment = document.createDocumentFragment();
  for (const row of rows) {
    row.metrics.forEach((m, j) => {
      const tr = document.createElement('tr');
      const peak = Math.max(row.torque.peak.A, row.torque.peak.B, row.torque.peak.C);
      // A joint without a step has no metrics; a response that never reaches 90 % or never
      // stays in the 2 % band says so. One that never passes its target (overshoot 0: r ≤ 1
      // throughout, src/metrics.rs) has no peak: SPEC §5's peak time is then where r is largest,
      // for an overdamped response t end, which would read like a late peak.
      const metric = (v, digits, never) => (m ? (v === null ? never : fmt(v, digits)) : '—');
      const cells = [row.law.toUpperCase(), short(row.step), String(j + 1),
        m ? fmt(m.overshootPct, 2) : 'no step', m && m.overshootPct === 0 ? 'no peak' : metric(m?.peakTime, 2, '—'),
        metric(m?.riseTime, 3, 'not reached'), metric(m?.settlingTime, 3, 'not settled'), fmt(peak, 2),
        ...singularity(row.singularity)];
      for (const text of cells) {
        const td = document.createElement('td');
        td.textContent = text;
        tr.append(td);
      }
      fragment.append(tr);
    });
  }
  body.replaceChildren(fragment);
}
