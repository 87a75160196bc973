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
// V8 starts in its baseline tier and tiers up hot functions later, and wasm has no on-stack
// replacement: a call that is already running stays in baseline code until it returns, which
// can show as a first scenario two to three times slower than the rest.
import { readFileSync } from 'node:fs';
import { WASI } from 'node:wasi';

const [wasm, ...args] = process.argv.slice(2);
if (!wasm) throw new Error('usage: node --no-liftoff benches/wasm_wasi.mjs WASM [ARGS...]');
if (!process.execArgv.includes('--no-liftoff')) throw new Error('run under node --no-liftoff (see the header)');
const wasi = new WASI({ version: 'preview1', args: ['native', ...args], returnOnExit: true });
const module = await WebAssembly.compile(readFileSync(wasm));
const code = wasi.start(await WebAssembly.instantiate(module, wasi.getImportObject()));
if (code !== 0) throw new Error(`${wasm} exited with ${code}`);
