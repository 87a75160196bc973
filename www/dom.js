// The few DOM helpers every module uses: an element by id, a field's label, a canvas sized to
// its box in device pixels.

export const $ = (id) => document.getElementById(id);

/** The text of the label of input `id` ("Kp 2"), or the id when it has none. */
export function labelOf(id) {
  const label = document.querySelector(`label[for="${id}"]`);
  return label ? label.textContent : id;
}

/** Sizes `canvas` to its CSS box times the device pixel ratio; returns that ratio. */
export function sizeCanvas(canvas) {
  const dpr = window.devicePixelRatio || 1;
  const w = Math.max(1, Math.round(canvas.clientWidth * dpr));
  const h = Math.max(1, Math.round(canvas.clientHeight * dpr));
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  return dpr;
}

/**
 * Clears `canvas` and writes `text` on it, wrapped to its width: what a chart that could not be
 * drawn shows where it would be.
 */
export function writeOnCanvas(canvas, text, dpr = window.devicePixelRatio || 1) {
  const ctx = canvas.getContext('2d');
  ctx.save();
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.fillStyle = '#444';
  ctx.font = `${13 * dpr}px sans-serif`;
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  const pad = 8 * dpr;
  const lines = [];
  let line = '';
  for (const word of text.split(' ')) {
    const next = line ? `${line} ${word}` : word;
    if (line && ctx.measureText(next).width > canvas.width - 2 * pad) {
      lines.push(line);
      line = word;
    } else line = next;
  }
  lines.push(line);
  lines.forEach((l, i) => ctx.fillText(l, pad, pad + i * 17 * dpr));
  ctx.restore();
}
