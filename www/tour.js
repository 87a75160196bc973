// The tour (SPEC §16): `Start here` opens the built-in tour (tour-paper.js), `tour=PATH` in a
// link an instructor's (tour-file.js), in the region named `Tour` with Back, Next and Close. Each
// step opens its query through the page's own link path (link.js: refused parameters at their
// defaults, their messages beside their fields), unfolds the groups it sets (folds.js), and
// explains the view. Keyboard: the region takes the focus when it opens; Escape closes it and
// gives the focus back to `Start here`. The address keeps tour= while the tour is open.
import { $ } from './dom.js';
import { unfold, unfoldFor, unfoldMessages } from './folds.js';
import { openLink } from './link.js';
import { readTourFile } from './tour-file.js';
import { PAPER_TOUR } from './tour-paper.js';
import { fromQuery, setPageParam } from './url.js';

/** The view state's fields that lay the page out, kept from the view on screen unless a step sets them. */
const KEPT = ['mapScale', 'mapDirection', 'mapAxis'];

const tour = { data: null, at: 0, page: null, general: null };

/** Writes the region for the step `tour.at` (or the refusal `message`). */
function render(message = '') {
  const region = $('tour');
  region.hidden = false;
  const { data, at } = tour;
  $('tour-title').textContent = data ? `Tour: ${data.title}` : 'Tour';
  $('tour-step-title').textContent = data ? `Step ${at + 1} of ${data.steps.length}: ${data.steps[at].title}` : '';
  $('tour-text').textContent = data ? data.steps[at].text : '';
  $('tour-error').textContent = message;
  $('tour-back').disabled = !data || at === 0;
  $('tour-next').disabled = !data || at === data.steps.length - 1;
}

/** Shows step `i`: its view through the link path, then its explanation. */
function show(i) {
  tour.at = i;
  const step = tour.data.steps[i];
  const { page, general } = tour;
  const reading = fromQuery(step.query);
  const shown = page.view.get();
  for (const key of KEPT) if (!(key in reading.given) && shown) reading.state[key] = shown[key];
  general.textContent = '';
  page.view.set(reading.state);
  unfoldFor(reading.given);
  if (step.open) unfold(step.open);
  openLink(page, reading, general);
  unfoldMessages();
  render();
}

/** Opens the tour `name` ('paper' or a file's path); a refused file's reason shows in the region. */
async function openTour(name) {
  tour.data = null;
  setPageParam('tour', name);
  try {
    tour.data = name === 'paper' ? PAPER_TOUR : await readTourFile(name);
  } catch (e) {
    render(`Tour not opened: ${e.message}.`);
    $('tour').focus();
    return;
  }
  show(0);
  $('tour').focus();
}

function closeTour() {
  $('tour').hidden = true;
  tour.data = null;
  setPageParam('tour', null);
  $('start-here').focus();
}

/**
 * Wires `Start here` and the region's buttons; `page` is the page's context (app.js), `general`
 * the general message's element, `own` the link's page parameters (url.js): its tour= opens now.
 */
export function wireTour(page, general, own) {
  tour.page = page;
  tour.general = general;
  $('start-here').addEventListener('click', () => openTour('paper'));
  $('tour-back').addEventListener('click', () => { if (tour.data && tour.at > 0) show(tour.at - 1); });
  $('tour-next').addEventListener('click', () => { if (tour.data && tour.at < tour.data.steps.length - 1) show(tour.at + 1); });
  $('tour-close').addEventListener('click', closeTour);
  $('tour').addEventListener('keydown', (e) => {
    if (e.key === 'Escape') {
      e.preventDefault();
      closeTour();
    }
  });
  if (own.tour != null) return openTour(own.tour);
  return Promise.resolve();
}
