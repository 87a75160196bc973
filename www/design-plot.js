// The gain design's progress plot (design.js): the best objective so far against evaluations,
// one curve per design, on a plain 2D canvas with labelled axes (evaluations; seconds).
import { sizeCanvas } from './dom.js';

const COLOURS = ['#1f5fbf', '#c0392b', '#2e8b57', '#8e44ad', '#d35400', '#555'];
const upper = (law) => law.toUpperCase();

/** Nice tick values covering [0, hi]. */
function ticks(hi, count = 5) {
  const raw = hi / count;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((f) => f * mag).find((s) => s >= raw) ?? raw;
  const out = [];
  for (let v = 0; v <= hi + 1e-9 * hi; v += step) out.push(v);
  return out;
}

/**
 * The best objective so far against evaluations, one curve per design. A feasible best is the
 * worst settling time (s); an infeasible one (tEnd·(1 + violation)) is drawn grey on the top edge.
 * `jobs`: [{law, spec, total, points: [[evaluations, best], …]}].
 */
export function drawDesignProgress(canvas, jobs) {
  if (canvas.clientWidth === 0) return;
  const dpr = sizeCanvas(canvas);
  const ctx = canvas.getContext('2d');
  const { width, height } = canvas;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, width, height);
  if (!jobs.length) return;
  const tEnd = jobs[0].spec.conditions.tEnd;
  const feasible = jobs.flatMap((j) => j.points.map((p) => p[1])).filter((v) => v < tEnd);
  const yHi = feasible.length ? Math.min(tEnd, 1.1 * Math.max(...feasible)) : tEnd;
  const xHi = Math.max(...jobs.map((j) => j.total));
  const left = 52 * dpr, right = 12 * dpr, top = 22 * dpr, bottom = 34 * dpr;
  const w = width - left - right, h = height - top - bottom;
  const px = (x) => left + (x / xHi) * w;
  const py = (y) => top + h - (Math.min(y, yHi) / yHi) * h;
  ctx.font = `${11 * dpr}px sans-serif`;
  ctx.strokeStyle = '#bbb';
  ctx.fillStyle = '#333';
  ctx.lineWidth = dpr;
  ctx.strokeRect(left, top, w, h);
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  for (const x of ticks(xHi)) ctx.fillText(String(Math.round(x)), px(x), top + h + 4 * dpr);
  ctx.fillText('evaluations', left + w / 2, top + h + 17 * dpr);
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (const y of ticks(yHi)) ctx.fillText(y.toFixed(y >= 10 || Number.isInteger(y) ? 0 : 1), left - 4 * dpr, py(y));
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  ctx.fillText('best worst settling time (s); grey on the top edge: no feasible gains yet', left, 4 * dpr);
  jobs.forEach((job, n) => {
    if (!job.points.length) return;
    ctx.lineWidth = 2 * dpr;
    let prev = null;
    for (const [x, y] of job.points) {
      const ok = y < tEnd;
      ctx.strokeStyle = ok ? COLOURS[n % COLOURS.length] : '#999';
      ctx.beginPath();
      if (prev) ctx.moveTo(px(prev[0]), py(prev[1]));
      else ctx.moveTo(px(x - 1), py(y));
      ctx.lineTo(px(x), py(y));
      ctx.stroke();
      prev = [x, y];
    }
    if (jobs.length > 1 && prev) {
      ctx.fillStyle = COLOURS[n % COLOURS.length];
      ctx.textAlign = 'right';
      ctx.textBaseline = 'bottom';
      ctx.fillText(upper(job.law), px(prev[0]) - 2 * dpr, py(prev[1]) - 2 * dpr);
    }
  });
}
