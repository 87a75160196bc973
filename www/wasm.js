// The page's two wasm modules, each compiled once (scripts/tools.sh build_www builds both from
// the same crate):
// - the first-load module, pkg/sepa_lite.js: simulate, the canvas charts, the permalink, the
//   schema and the linkage; `initWasm()` compiles and instantiates it before the first plot;
// - the full module, pkg/sepa.js: the same and the sweep, the design, the map's drawing and the
//   files (SVG, the exported controller); `fullWasm()` compiles and instantiates it on the main
//   thread when first needed, and `withWasm(worker)` sends its compiled WebAssembly.Module as a
//   worker's first message (worker-wasm.js receives it), so no map or design worker fetches or
//   compiles it again, and V8 shares the module's compiled code between the page and every worker.
// The single file (scripts/bundle.mjs) holds the full module alone, and both names load it.
import initLite from './pkg/sepa_lite.js';
import initFull from './pkg/sepa.js';

let inlined = null; // the single file's one module, compiled once for both names

/** Compiles the module of `file` (beside pkg/sepa.js), or the single file's inlined wasm. */
async function compile(file) {
  // The single file (scripts/bundle.mjs) defines __wasmBytes(), its inlined wasm.
  // eslint-disable-next-line no-undef
  if (typeof __wasmBytes === 'function') return (inlined ??= __wasmBytes().then((bytes) => WebAssembly.compile(bytes)));
  const response = fetch(new URL(`./pkg/${file}`, import.meta.url));
  try {
    return await WebAssembly.compileStreaming(response);
  } catch (e) {
    // A server that does not send application/wasm: compile from the bytes instead.
    if (!(e instanceof TypeError)) throw e;
    return WebAssembly.compile(await (await response).arrayBuffer());
  }
}

let full = null; // the full module's compiled WebAssembly.Module, once asked for

/** Compiles and instantiates the first-load module; its exports work once this resolves. */
export async function initWasm() {
  await initLite({ module_or_path: await compile('sepa_lite_bg.wasm') });
}

/** The full module compiled (once). */
function fullModule() {
  // A failed fetch is not kept: the next map, worker or file asks again.
  full ??= compile('sepa_bg.wasm').catch((e) => {
    full = null;
    throw e;
  });
  return full;
}

/** Instantiates the full module on this thread (once); pkg/sepa.js's exports work once this resolves. */
export async function fullWasm() {
  await initFull({ module_or_path: await fullModule() });
}

/**
 * `worker`, sent the full module's compiled wasm first (call right after `new Worker`): what is
 * posted to it before the module is compiled waits and follows in order.
 */
export function withWasm(worker) {
  const post = worker.postMessage.bind(worker);
  const waiting = [];
  worker.postMessage = (...message) => waiting.push(message);
  const fail = (message) => worker.dispatchEvent(new ErrorEvent('error', { message }));
  fullModule().then((module) => {
    post({ sepaWasmModule: module });
    delete worker.postMessage; // the Worker's own again
    for (const message of waiting) {
      try {
        post(...message);
      } catch (e) {
        fail(`a message to the worker could not be sent: ${e.message}`); // as postMessage would throw
      }
    }
  }, (e) => fail(`the page's wasm did not load: ${e.message}`));
  return worker;
}
