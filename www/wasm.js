// The page's wasm, compiled once and shared with its workers. The page compiles the module
// (from the single file's inlined bytes, else fetched beside pkg/sepa.js) and instantiates it;
// `withWasm(worker)` sends the compiled WebAssembly.Module as a worker's first message
// (worker-wasm.js receives it), so no map or design worker fetches or compiles the megabyte of
// wasm again, and V8 shares the module's compiled code, tiered up by whichever thread ran it
// hot, between the page and every worker.
import init from './pkg/sepa.js';

let compiled = null;

/** The page's wasm module, compiled. */
async function compile() {
  // The single file (scripts/bundle.mjs) defines __wasmBytes(), its inlined wasm.
  // eslint-disable-next-line no-undef
  if (typeof __wasmBytes === 'function') return WebAssembly.compile(await __wasmBytes());
  const response = fetch(new URL('./pkg/sepa_bg.wasm', import.meta.url));
  try {
    return await WebAssembly.compileStreaming(response);
  } catch (e) {
    // A server that does not send application/wasm: compile from the bytes instead.
    if (!(e instanceof TypeError)) throw e;
    return WebAssembly.compile(await (await response).arrayBuffer());
  }
}

/** Compiles and instantiates the page's wasm; the page's exports work once this resolves. */
export async function initWasm() {
  compiled = await compile();
  await init({ module_or_path: compiled });
}

/** `worker`, sent the page's compiled wasm module first (call right after `new Worker`). */
export function withWasm(worker) {
  worker.postMessage({ sepaWasmModule: compiled });
  return worker;
}
