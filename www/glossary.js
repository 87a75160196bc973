// The glossary: a `What is TERM?` button where each term appears (a placeholder
// <span data-glossary="TERM"> in index.html), which shows and hides its short definition beside
// it (SPEC §16). The definitions follow docs/SPEC.md §1–§5 and §9.

/** Each term's button name and definition, by its placeholder's data-glossary. */
export const GLOSSARY = {
  d0: ['d0', 'd0 = q2 − q1 at the start (rad): the angle between the two links when the run begins. '
    + 'The SEPA\'s inertia matrix M depends on d = q2 − q1 alone, so d0 is the configuration: '
    + 'the map runs over d0 from −π to π with q0 = (0, d0); d0 = ±π/2 is square, 0 and ±π are flat.'],
  m: ['m', 'm, the step magnitude (rad): each joint\'s target is q0 + m·direction, so m = 1 with '
    + 'direction (1, −1) moves joint 1 by +1 rad and joint 2 by −1 rad. Steps lists one m per run; '
    + 'the map\'s rows run over m.'],
  omega: ['Ω', 'Ω = 1 + exp(−k(λ|e| − |q̇|)), per joint (dimensionless): NPD\'s damping is Kv·Ω. '
    + 'Far from the target and slow (λ|e| > |q̇|, inside the phase plane\'s switching line) Ω is '
    + 'near 1, PD\'s damping; fast near the target (|q̇| > λ|e|) it grows exponentially and brakes '
    + 'the joint. At rest on the target Ω = 2.'],
  V: ['V', 'V = ½ q̇ᵀ M(q) q̇ + ½ eᵀ Kp e (J): the robot\'s kinetic energy plus the energy stored in '
    + 'the controller\'s springs Kp, the Lyapunov function of the paper\'s §4. Along every run '
    + 'dV/dt = −q̇ᵀ Ω Kv q̇ − q̇ᵀ B q̇ ≤ 0 (Ω = 1 for PD): V never increases, so the robot comes to '
    + 'rest on the target.'],
  smin: ['s_min', 's_min, the least |sin d| along the run, d = q2 − q1 (dimensionless): how close the '
    + 'linkage came to a flat configuration. 1 = the links square, 0 = flat (stretched or folded), '
    + 'where the parallel linkage is singular; the table gives it and the time t it occurred.'],
  overshoot: ['overshoot', 'Overshoot (%): how far a joint passes its target, in per cent of its step '
    + 's = target − q0: 100 · max(0, max r − 1) with r = (q − q0)/s. 0 % means it never passed '
    + 'the target.'],
  settling: ['settling time', 'Settling time (s): the earliest time after which the joint stays within '
    + '±2 % of its step around the target (|r − 1| ≤ 0.02) to the end of the run; “not settled” '
    + 'when it is still outside at t end.'],
};

/** Fills each placeholder with its button and its definition (hidden until the button is pressed). */
export function wireGlossary() {
  for (const spot of document.querySelectorAll('[data-glossary]')) {
    const [name, text] = GLOSSARY[spot.dataset.glossary];
    const button = document.createElement('button');
    button.type = 'button';
    button.className = 'glossary-button';
    button.textContent = `What is ${name}?`;
    const definition = document.createElement('span');
    definition.className = 'definition';
    definition.id = `glossary-${spot.dataset.glossary}`;
    definition.setAttribute('role', 'note');
    definition.hidden = true;
    definition.textContent = text;
    button.setAttribute('aria-expanded', 'false');
    button.setAttribute('aria-controls', definition.id);
    button.addEventListener('click', () => {
      definition.hidden = !definition.hidden;
      button.setAttribute('aria-expanded', String(!definition.hidden));
    });
    spot.replaceChildren(button);
    // In a chart's caption the definition goes last, on a line of its own under the caption.
    const caption = spot.closest('figcaption');
    if (caption) caption.append(definition);
    else spot.after(definition);
  }
}
