// A value the page's modules share, with listeners: the view state (app.js makes one store of
// it and hands it to the modules that read or change it). `get()` returns the value, which is
// replaced, never changed in place: `set(next)` (or `update(patch)`, a copy with `patch` over
// it) tells every listener after the change.

/** A store holding `initial`: { get, set, update, subscribe }. */
export function createStore(initial) {
  let value = initial;
  const listeners = new Set();
  return {
    get: () => value,
    set(next) {
      value = next;
      for (const listener of [...listeners]) listener(value);
    },
    update(patch) {
      this.set({ ...value, ...patch });
    },
    /** Calls `listener(value)` after every change; returns the function that stops it. */
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
  };
}
