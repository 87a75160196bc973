// The robot view: the linkage inferred from eq. 9 (SPEC §9), or the two-link arm (SPEC §17), with
// the view's own robot parameters, drawn to scale by the core once per result (`Playground.drawRobot`: base, start pose faint, target pose dashed, end-effector paths,
// the focused contender in full and the others ghosted), and on its overlay the linkage posed at
// the cursor time for the focused run, with the other contenders of the same step ghosted. Dragging the end effector P sets q0 by inverse kinematics (the elbow side kept), writes
// q0 1 / q0 2 into the form and lets the page recompute (view.js schedule: at most one
// recompute per animation frame while the pointer moves).
import { inverseKinematics, linkagePose } from './pkg/sepa_lite.js';
import { $ } from './dom.js';
import { cursor, focusedRun, onCursor, sampleAt, setTime } from './cursor.js';
import { canvasPoint, clearedContext, columnOf, dirty, overlayOf, rowOf, stepColor, valueAtColumn, valueAtRow } from './overlay.js';
import { chartLegends } from './legend.js';
import { defineChart, isStale, layouts, redraw } from './plots.js';

/** The drag in progress, and its records for the benches: ms from a pointermove to the plots it caused. */
export const drag = { active: false, since: null, target: null, stats: [] };

let drawnFocus = null; // the contender the robot chart was last drawn for
let page = null; // the page's context (app.js): its engine and the view shown

/** Draws the robot chart of the kept result (now, or once on screen), the focused run's contender in full. */
export function drawRobotChart() {
  redraw('robot');
}

/**
 * The robot chart with `focus` in full. An edit draws it before the time cursor has read the new
 * runs (followFocus then redraws it if the focus moved), so `focus` may be an index from the old
 * line-up, beyond the new one: the first contender is drawn then.
 */
function drawWithFocus(canvas, dpr, focus) {
  const pg = page.engine;
  drawnFocus = focus < pg.contenderCount() ? focus : 0;
  return pg.drawRobot(canvas, dpr, drawnFocus, chartLegends());
}

/** After a compute, once the cursor has read the new runs: redraws the robot if its focus moved. */
export function followFocus() {
  if ((focusedRun()?.contenderIndex ?? 0) !== drawnFocus) drawRobotChart();
}

const at = (panel, [x, y]) => [columnOf(panel, x), rowOf(panel, y)];

/** The pose of the view's robot (`state`: its mode and robot parameters) at `q`. */
const poseOf = (state, q) => linkagePose(state.mode, q, state.robot);

/** The linkage at joint angles `q` on the overlay: links, joints, motors, P. */
function drawPose(ctx, canvas, panel, state, q, { color, ghost }) {
  const { mode } = state;
  const pose = poseOf(state, q);
  const dpr = window.devicePixelRatio || 1;
  const [A, C, D, P] = [pose.A, pose.C, pose.D, pose.P].map((p) => at(panel, p));
  // The serial mode and the arm: one chain A–C–P (the arm's base, elbow, tip).
  const chain = mode === 'serial' || mode === 'arm';
  const links = chain ? [[A, C], [C, P]] : [[A, C], [C, P], [A, D], [D, P]];
  ctx.lineCap = 'round';
  ctx.strokeStyle = ghost ? 'rgba(90, 90, 90, 0.45)' : '#222';
  ctx.lineWidth = (ghost ? 3 : 4) * dpr;
  ctx.beginPath();
  for (const [a, b] of links) { ctx.moveTo(...a); ctx.lineTo(...b); }
  ctx.stroke();
  const joint = ([x, y], r, fill, stroke) => {
    ctx.beginPath();
    ctx.arc(x, y, r * dpr, 0, 2 * Math.PI);
    ctx.fillStyle = fill;
    ctx.fill();
    ctx.lineWidth = 1.5 * dpr;
    ctx.strokeStyle = stroke;
    ctx.stroke();
  };
  if (!ghost) {
    // Motors A, B at the base (active); C active except in parallel, where it is passive. The
    // arm's motors: the shoulder at the base, the elbow at C.
    joint(A, 6, '#222', '#fff');
    joint(C, 5, mode === 'parallel' ? '#fff' : '#222', '#222');
    if (!chain) joint(D, 4, '#fff', '#222');
  }
  joint(P, ghost ? 4 : 6, ghost ? 'rgba(255, 255, 255, 0.6)' : color, ghost ? 'rgba(90, 90, 90, 0.6)' : '#111');
  const xs = [A, C, D, P].map((p) => p[0]);
  const ys = [A, C, D, P].map((p) => p[1]);
  const pad = 8 * dpr;
  dirty(canvas, Math.min(...xs) - pad, Math.min(...ys) - pad, Math.max(...xs) - Math.min(...xs) + 2 * pad, Math.max(...ys) - Math.min(...ys) + 2 * pad);
  return P;
}

/** The cursor's robot: the focused run posed at sample i, the other contenders of its step ghosted. */
function drawRobotPose(i) {
  const canvas = $('robot');
  const ctx = clearedContext(canvas);
  const panel = layouts.robot?.panels?.[0];
  const run = focusedRun();
  const shown = page.shown();
  if (!panel || !run || !shown || isStale(canvas)) return;
  const state = shown;
  const others = cursor.runs.filter((r) => r !== run && r.stepIndex === run.stepIndex);
  ctx.save();
  ctx.beginPath();
  ctx.rect(panel.x, panel.y, panel.width, panel.height);
  ctx.clip();
  for (const other of others) drawPose(ctx, canvas, panel, state, other.at(i).q, { ghost: true });
  drawPose(ctx, canvas, panel, state, run.at(i).q, { color: stepColor(run.stepIndex) });
  // The drag handle: P of the start pose q0, a ring whatever the cursor time.
  const dpr = window.devicePixelRatio || 1;
  const [hx, hy] = at(panel, poseOf(shown, shown.q0).P);
  ctx.strokeStyle = '#0b5cad';
  ctx.lineWidth = 2 * dpr;
  ctx.setLineDash([3 * dpr, 2 * dpr]);
  ctx.beginPath();
  ctx.arc(hx, hy, 8 * dpr, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.setLineDash([]);
  dirty(canvas, hx - 10 * dpr, hy - 10 * dpr, 20 * dpr, 20 * dpr);
  if (drag.active && drag.target) {
    const [x, y] = drag.target;
    ctx.strokeStyle = '#0b5cad';
    ctx.lineWidth = 1.5 * dpr;
    ctx.beginPath();
    ctx.arc(x, y, 9 * dpr, 0, 2 * Math.PI);
    ctx.stroke();
    dirty(canvas, x - 11 * dpr, y - 11 * dpr, 22 * dpr, 22 * dpr);
  }
  ctx.restore();
}

/** Where P of the start pose q0 is, in client (CSS) pixels: the drag handle. */
export function handlePoint() {
  const canvas = $('robot');
  const panel = layouts.robot?.panels?.[0];
  const shown = page?.shown();
  if (!panel || !shown) return null;
  const [x, y] = at(panel, poseOf(shown, shown.q0).P);
  const box = canvas.getBoundingClientRect();
  return { x: box.left + (x / canvas.width) * box.width, y: box.top + (y / canvas.height) * box.height };
}

/** Sets q0 so that P lands at the pointer: inverse kinematics, the elbow side of the current q0. */
function dragTo(event) {
  const canvas = $('robot');
  const panel = layouts.robot?.panels?.[0];
  const shown = page.shown();
  if (!panel || !shown) return;
  const p = canvasPoint(canvas, event);
  drag.target = [p.x, p.y];
  const point = [valueAtColumn(panel, p.x), valueAtRow(panel, p.y)];
  const near = [Number($('q01').value), Number($('q02').value)];
  const ik = inverseKinematics(shown.mode, point, near.every(Number.isFinite) ? near : shown.q0, shown.robot);
  $('q01').value = String(Number(ik.q[0].toFixed(4)));
  $('q02').value = String(Number(ik.q[1].toFixed(4)));
  drag.since ??= event.timeStamp;
  $('q02').dispatchEvent(new Event('input', { bubbles: true })); // the form schedules the recompute (at most one per frame)
}

/** Wires the robot view: its overlay, the pose at the cursor, the drag of P. */
export function wireRobot(context) {
  page = context;
  const canvas = $('robot');
  // No steps or contenders in its legend: the page's one legend above the charts has them.
  defineChart('robot', (c, dpr) => drawWithFocus(c, dpr, focusedRun()?.contenderIndex ?? 0));
  const overlay = overlayOf(canvas);
  overlay.classList.add('drag');
  onCursor((_, i) => drawRobotPose(i));
  $('focus').addEventListener('change', () => {
    drawRobotChart(); // the focused run's contender in full
    drawRobotPose(sampleAt());
  });
  overlay.addEventListener('pointerdown', (event) => {
    const handle = handlePoint();
    if (!handle) return;
    if (Math.hypot(event.clientX - handle.x, event.clientY - handle.y) > 16) return; // CSS px
    overlay.setPointerCapture(event.pointerId);
    drag.active = true;
    setTime(0); // the robot shows q0 while it is dragged
    event.preventDefault();
  });
  overlay.addEventListener('pointermove', (event) => {
    if (drag.active && overlay.hasPointerCapture(event.pointerId)) dragTo(event);
  });
  const end = () => { drag.active = false; drag.target = null; };
  overlay.addEventListener('pointerup', end);
  overlay.addEventListener('pointercancel', end);
}

/** After a compute: the drag's time from its first pending move to these plots. */
export function followDrag() {
  if (drag.since !== null) {
    drag.stats.push(performance.now() - drag.since);
    drag.since = null;
  }
}
