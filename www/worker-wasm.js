// A worker's wasm: the page's compiled module, which the page sends as the worker's first
// message (wasm.js's withWasm), instantiated here. Imported before the worker's own code sets
// `onmessage`, so this listener runs first and keeps that message from the worker's handler.
import init from './pkg/sepa.js';

/** Resolves once the page's module has come and this worker's instance is ready. */
export const wasmReady = new Promise((resolve, reject) => {
  self.addEventListener('message', function first(event) {
    if (!event.data?.sepaWasmModule) return;
    event.stopImmediatePropagation();
    self.removeEventListener('message', first);
    init({ module_or_path: event.data.sepaWasmModule }).then(resolve, reject);
  });
});
