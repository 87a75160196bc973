// The core compiled to wasm, with no JS in the loop: benches/native.rs built for wasm32-wasip1
// and run under Node's WASI, so that V8 runs the same harness, the same `sepa::simulate` and the
// same Rust vectors as the native run. Against benches/wasm_node.mjs (the JS call `simulate`,
// scenario in and Float64Arrays out) the difference is the cost of the JS boundary; against the
// native harness it is the cost of running the core as wasm.
//
//   rustup target add wasm32-wasip1
//   cargo bench --no-run --target wasm32-wasip1 --bench native    (prints the .wasm's path)
//   node --no-liftoff --no-warnings benches/wasm_wasi.mjs WASM [ARGS...]   → native.rs's JSON lines
//
// --no-liftoff compiles every function with V8's optimising tier (TurboFan) at once. Without it
// the first scenario can be timed partly in the baseline tier (163 µs against 65 µs once tiered
// up, in one run), because tier-up is decided per function while the harness runs.
import { readFileSync } from 'node:fs';
import { WASI } from 'node:wasi';

const [wasm, ...args] = process.argv.slice(2);
if (!wasm) throw new Error('usage: node benches/wasm_wasi.mjs WASM [ARGS...]');
const wasi = new WASI({ version: 'preview1', args: ['native', ...args], returnOnExit: true });
const module = await WebAssembly.compile(readFileSync(wasm));
const code = wasi.start(await WebAssembly.instantiate(module, wasi.getImportObject()));
if (code !== 0) throw new Error(`${wasm} exited with ${code}`);
