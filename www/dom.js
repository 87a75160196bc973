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
