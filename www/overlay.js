// Overlays: a transparent canvas stacked exactly over a chart's canvas, for what moves over a
// chart without redrawing it (the time cursor, the robot's live pose). The overlay's backing
// store matches the chart canvas's (device pixels), so a chart's layout — each panel's plotting
// rectangle {x, y, width, height} in canvas pixels and its data ranges xRange, yRange (log10
// when yLog), as `Playground.draw` returns it — maps data to overlay pixels directly.

/** The overlay over `canvas` (made on first use: the canvas is wrapped in a positioned box). */
export function overlayOf(canvas) {
  if (canvas.overlay) return canvas.overlay;
  const stack = document.createElement('div');
  stack.className = 'stack';
  canvas.replaceWith(stack);
  const overlay = document.createElement('canvas');
  overlay.className = 'overlay';
  overlay.setAttribute('aria-hidden', 'true');
  stack.append(canvas, overlay);
  canvas.overlay = overlay;
  return overlay;
}

/**
 * The overlay's 2D context, with its backing store sized like `canvas`'s and what it last drew
 * cleared: only the rectangles noted with `dirty` since (the whole overlay after a resize), so
 * that a cursor frame invalidates a few columns of pixels, not the whole canvas (the browser
 * repaints only what changed; at devicePixelRatio 2 a full clear of five overlays per frame
 * halved the frame rate in software-rendered Chromium).
 */
export function clearedContext(canvas) {
  const overlay = overlayOf(canvas);
  const ctx = overlay.getContext('2d');
  if (overlay.width !== canvas.width || overlay.height !== canvas.height) {
    overlay.width = canvas.width; // clears it
    overlay.height = canvas.height;
  } else if (overlay.drawn) {
    for (const [x, y, w, h] of overlay.drawn) ctx.clearRect(x, y, w, h);
  } else {
    ctx.clearRect(0, 0, overlay.width, overlay.height);
  }
  overlay.drawn = [];
  return ctx;
}

/** Notes that the overlay of `canvas` drew within (x, y, w, h), padded by 2 pixels. */
export function dirty(canvas, x, y, w, h) {
  overlayOf(canvas).drawn.push([Math.floor(x) - 2, Math.floor(y) - 2, Math.ceil(w) + 4, Math.ceil(h) + 4]);
}

const axis = (v, log) => (log ? Math.log10(v) : v);

/** The canvas pixel column of data value `u` on `panel`'s x axis. */
export function columnOf(panel, u) {
  const [lo, hi] = panel.xRange;
  return panel.x + ((u - lo) / (hi - lo)) * panel.width;
}

/** The canvas pixel row of data value `v` on `panel`'s y axis. */
export function rowOf(panel, v) {
  const lo = axis(panel.yRange[0], panel.yLog);
  const hi = axis(panel.yRange[1], panel.yLog);
  return panel.y + panel.height * (1 - (axis(v, panel.yLog) - lo) / (hi - lo));
}

/** The data value of canvas pixel column `px` on `panel`'s x axis (not clamped). */
export function valueAtColumn(panel, px) {
  const [lo, hi] = panel.xRange;
  return lo + ((px - panel.x) / panel.width) * (hi - lo);
}

/** The data value of canvas pixel row `py` on `panel`'s (linear) y axis. */
export function valueAtRow(panel, py) {
  const [lo, hi] = panel.yRange;
  return lo + (1 - (py - panel.y) / panel.height) * (hi - lo);
}

/** A pointer event's position in `canvas`'s backing-store pixels. */
export function canvasPoint(canvas, event) {
  const box = canvas.getBoundingClientRect();
  return {
    x: ((event.clientX - box.left) / box.width) * canvas.width,
    y: ((event.clientY - box.top) / box.height) * canvas.height,
  };
}

/** Whether canvas point `p` lies within `panel`'s rectangle (widened by `slack` pixels). */
export function inside(panel, p, slack = 0) {
  return p.x >= panel.x - slack && p.x <= panel.x + panel.width + slack
    && p.y >= panel.y - slack && p.y <= panel.y + panel.height + slack;
}

/** The step colours of the core's charts (src/charts/style.rs PALETTE; steps 10–19 at 0.6). */
const PALETTE = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f', '#bcbd22', '#17becf'];

/** The colour of step `index`, as the charts draw it. */
export function stepColor(index) {
  const hex = PALETTE[index % PALETTE.length];
  if (index % (2 * PALETTE.length) < PALETTE.length) return hex;
  const dim = (i) => Math.floor((parseInt(hex.slice(i, i + 2), 16) * 6 + 5) / 10);
  return `rgb(${dim(1)}, ${dim(3)}, ${dim(5)})`;
}
