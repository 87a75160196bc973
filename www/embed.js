// One chart alone: `view=NAME` (SPEC §14) shows that chart (or the robot, or the map) filling the
// window, the controls and the other charts hidden, with a small "Open in the playground" link
// carrying the same parameters minus view and embed. `embed=1` (with or without view=) hides the
// controls and keeps the status line short (no timings). A hidden canvas has no width, so
// plots.js never draws it.
import { $ } from './dom.js';
import { toQuery } from './url.js';

/** The element `view=name` shows: the chart's figure, the robot's, or the map's section. */
function target(name) {
  if (name === 'map') return $('uniformity');
  const canvas = name === 'robot' ? document.querySelector('canvas[aria-label*="robot" i]') : $(name);
  return canvas ? canvas.closest('figure') ?? canvas.parentElement : null;
}

/** The address of view state `state` without view= and embed=: the full playground showing it. */
export function fullLink(state) {
  return `${location.pathname}${toQuery({ ...state, embed: false, view: null })}`;
}

/**
 * Lays the page out for the view state's `embed` and `view` (a name the link gave that is not a
 * view was refused when it was read: src/permalink); returns a message for the general message
 * line (a view not on this page), or ''.
 */
export function applyView(state) {
  if (state.embed) document.body.classList.add('embed');
  const name = state.view;
  if (name == null) return '';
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
  link.href = fullLink(state);
  $('status').before(link);
  return message;
}

/** Keeps the link's parameters those of the view shown (after a compute). */
export function followLink(state) {
  const link = $('open-full');
  if (link) link.href = fullLink(state);
}
