// One chart alone: `view=NAME` (SPEC §14) shows that chart (or the robot, or the map) filling the
// window, the controls and the other charts hidden, with a small "Open in the playground" link
// carrying the same parameters minus view and embed. `embed=1` (with or without view=) hides the
// controls and keeps the status line short (no timings). A hidden canvas has no width, so
// plots.js never draws it.
import { $ } from './dom.js';

/** The names `view=` accepts, in the page's order. */
export const VIEWS = ['response', 'torque', 'phase', 'omega', 'lyapunov', 'robot', 'map'];

/** The element `view=name` shows: the chart's figure, the robot's, or the map's section. */
function target(name) {
  if (name === 'map') return $('uniformity');
  const canvas = name === 'robot' ? document.querySelector('canvas[aria-label*="robot" i]') : $(name);
  return canvas ? canvas.closest('figure') ?? canvas.parentElement : null;
}

/** The view's address without view= and embed=: the full playground showing the same state. */
export function fullLink(search = location.search) {
  const params = new URLSearchParams(search);
  params.delete('view');
  params.delete('embed');
  const query = params.toString();
  return `${location.pathname}${query ? `?${query}` : ''}`;
}

/**
 * Reads embed= and view= from the address and lays the page out for them; returns a message for
 * the general message line (an unknown view, a view not on this page), or ''.
 */
export function applyView() {
  const params = new URLSearchParams(location.search);
  const embed = params.get('embed') === '1';
  const name = params.get('view');
  if (embed) document.body.classList.add('embed');
  if (name === null) return '';
  if (!VIEWS.includes(name)) return `view=“${name.slice(0, 40)}” is not one of ${VIEWS.join(', ')}; showing the whole playground`;
  let shown = target(name);
  let message = '';
  if (!shown) {
    message = `The ${name} view is not part of this page yet; showing the joint angles instead`;
    shown = target('response');
  }
  shown.classList.add('chosen');
  document.body.classList.add('embed', 'single');
  document.body.dataset.view = shown.id === 'uniformity' ? 'map' : name;
  const link = document.createElement('a');
  link.id = 'open-full';
  link.target = '_top';
  link.textContent = 'Open in the playground';
  link.href = fullLink();
  $('status').before(link);
  return message;
}

/** Keeps the link's parameters those of the view shown (after the address is rewritten). */
export function followLink() {
  const link = $('open-full');
  if (link) link.href = fullLink();
}
