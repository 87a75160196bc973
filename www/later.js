// Work that only matters once it can be seen: whether an element is on screen (within a margin
// of the viewport, as an IntersectionObserver last said) and a callback for when the page is
// idle. plots.js draws the charts on screen with the update that changed them and the others
// when they come near or the page is idle; table.js does the same for the metrics table.

/** Watches elements' distance to the viewport; calls `onNear(element)` when one comes within `margin` CSS px. */
export class OnScreen {
  constructor(margin, onNear) {
    this.near = new Map(); // element → within the margin, as last reported
    this.observer = 'IntersectionObserver' in window
      ? new IntersectionObserver((entries) => {
        for (const entry of entries) {
          this.near.set(entry.target, entry.isIntersecting);
          if (entry.isIntersecting) onNear(entry.target);
        }
      }, { rootMargin: `${margin}px` })
      : null;
  }

  /** Starts watching `element` (again: no effect). */
  watch(element) {
    if (this.observer && !this.near.has(element)) {
      this.near.set(element, true); // on screen until the observer says otherwise
      this.observer.observe(element);
    }
  }

  /** Whether `element` is within the margin of the viewport (unwatched or not yet reported: yes). */
  isNear(element) {
    return this.near.get(element) ?? true;
  }
}

/**
 * Calls `run(deadline)` when the page is next idle, at the latest after `timeout` ms; `deadline`
 * has `timeRemaining()` (ms of the idle period left; 0 without requestIdleCallback).
 */
export function whenIdle(run, timeout = 1000) {
  if (window.requestIdleCallback) requestIdleCallback(run, { timeout });
  else setTimeout(() => run({ timeRemaining: () => 0 }), 50);
}
