// The form's advanced groups, folded until wanted: `Reference, load and disturbance` and
// `Real-time controller` (each a <details class="group"> around its fieldset) and the design
// panel start folded; a link that sets any field of a group unfolds it, as does a message
// beside one of its fields (a refused value is never hidden).

/** Each folded group's element id and the link parameters (the core's permalink names) of its fields. */
export const GROUPS = {
  'inputs-group': ['reference', 'width', 'gap', 'load', 'disturbances'],
  'realtime-group': ['torqueLimit', 'controlRate', 'delay', 'encoder', 'velocityFilterHz'],
  design: [],
};

/**
 * Folds every group but those a link's parameters set (`given`: the parameters as the link wrote
 * them, url.js's fromQuery), which it unfolds.
 */
export function foldFor(given) {
  for (const [id, names] of Object.entries(GROUPS)) {
    const group = document.getElementById(id);
    if (group) group.open = names.some((name) => name in given);
  }
}

/** Unfolds the group holding a field with a message (after a link's refusals are shown). */
export function unfoldMessages() {
  for (const id of Object.keys(GROUPS)) {
    const group = document.getElementById(id);
    if (group && !group.open && [...group.querySelectorAll('.error')].some((e) => e.textContent)) group.open = true;
  }
}

/** Unfolds the group `id` (the tour's step for the design panel). */
export function unfold(id) {
  const group = document.getElementById(id);
  if (group) group.open = true;
}

/** Unfolds the groups whose fields a link's parameters (`given`) set, leaving the others as they are. */
export function unfoldFor(given) {
  for (const [id, names] of Object.entries(GROUPS)) {
    if (names.some((name) => name in given)) unfold(id);
  }
}
