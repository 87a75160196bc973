// A range slider beside each gain's number field (Kp, Kv, λ, k per joint): a drag explores, the
// field types an exact value. The field stays the one source of the value (readForm reads it);
// the slider writes the field and recomputes through the same schedule() as typing, and follows
// the field after every edit, preset, link or map click (whatever wrote the field).
import { $, labelOf } from './dom.js';
import { parseNumber } from './parse.js';
import { markEdited } from './form.js';
import { afterCompute, schedule } from './view.js';

/** Each gain's slider range: the paper's values sit well inside. */
export const SLIDER_RANGES = {
  kp: { min: 0.5, max: 40, step: 0.5 },
  kv: { min: 0.1, max: 20, step: 0.1 },
  lambda: { min: 0.1, max: 10, step: 0.1 },
  k: { min: 0.1, max: 10, step: 0.1 },
};

const pairs = []; // [field, slider]

/** Puts the slider beside each gain field and keeps the two in sync both ways. */
export function wireSliders() {
  for (const [name, range] of Object.entries(SLIDER_RANGES)) {
    for (const joint of [1, 2]) {
      const field = $(`${name}${joint}`);
      const slider = document.createElement('input');
      Object.assign(slider, { type: 'range', id: `${field.id}-slider`, className: 'gain-slider', ...range });
      // Not "Kp 1 …": getByLabel('Kp 1') and a screen reader's label search find the field alone.
      const [law, index] = labelOf(field.id).split(' ');
      slider.setAttribute('aria-label', `${law} slider, joint ${index}`);
      slider.tabIndex = -1; // the field is the keyboard's control; the slider is for a pointer
      field.after(slider);
      field.closest('.field').classList.add('with-slider');
      slider.addEventListener('input', (e) => {
        e.stopPropagation(); // the form's listener would take the slider for the edited field
        field.value = slider.value;
        field.removeAttribute('aria-invalid');
        markEdited(field.id);
        schedule();
      });
      slider.addEventListener('change', (e) => e.stopPropagation());
      field.addEventListener('input', () => follow(field, slider));
      pairs.push([field, slider]);
    }
  }
  afterCompute(followFields);
  followFields();
}

/** Moves `slider` to `field`'s value when it is a number (the slider clamps it to its range). */
function follow(field, slider) {
  const v = parseNumber(field.value);
  if (Number.isFinite(v)) slider.value = String(v);
}

/** Every slider to its field (after a compute: a preset, a link or a map cell wrote the fields). */
export function followFields() {
  for (const [field, slider] of pairs) follow(field, slider);
}
