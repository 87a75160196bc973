// On a phone (≤ 600 px) the controls are a sheet over the bottom of the screen, under the charts:
// a "Controls" button opens and closes it (aria-expanded), so an edit in the sheet and the charts
// it changes are on one screen. The button floats over nothing: closed, it is in the page's flow
// above the results; open, it is the sheet's own header row, above the sheet's scrolling fields.
// Wider screens show the controls as a column and no button.
import { $ } from './dom.js';

export const PHONE = '(max-width: 600px)';

/** Wraps the form in the sheet with the Controls button as its head; the sheet starts closed. */
export function wireSheet() {
  const form = $('controls');
  const button = document.createElement('button');
  Object.assign(button, { type: 'button', id: 'controls-toggle', textContent: 'Controls' });
  button.setAttribute('aria-controls', form.id);
  const sheet = document.createElement('div');
  sheet.id = 'controls-sheet';
  form.before(sheet);
  sheet.append(button, form);
  const set = (open) => {
    button.setAttribute('aria-expanded', String(open));
    form.classList.toggle('sheet-open', open);
    sheet.classList.toggle('open', open);
  };
  set(false);
  button.addEventListener('click', () => {
    const open = button.getAttribute('aria-expanded') !== 'true';
    set(open);
    if (open) showCharts();
  });
  document.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && form.classList.contains('sheet-open') && matchMedia(PHONE).matches) {
      set(false);
      button.focus();
    }
  });
}

/** Scrolls the charts to the top of the screen, above the sheet, unless they are there already. */
function showCharts() {
  const plots = document.querySelector('.plots');
  const { top, bottom } = plots.getBoundingClientRect();
  if (top > 8 || bottom < 0) plots.scrollIntoView({ block: 'start' });
}
