// Times the wasm export `simulate(scenario)` under Node on the scenarios of benches/scenarios.json,
// in the style of benches/native.rs: warm up, then the median over batches of the time per call.
// A call includes everything a JS caller pays: the scenario object into Rust (JSON.stringify, then
// the CLI's parser), validation, the simulation, and the result back as an object of
// Float64Arrays. benches/wasm_wasi.mjs times the same core as wasm without the JS boundary.
//
//   wasm-pack build --release --target nodejs --out-dir target/pkg-node --no-pack --mode no-install
//   node_modules/.bin/wasm-opt -O3 --enable-reference-types --enable-multivalue --enable-bulk-memory \
//     --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals \
//     target/pkg-node/sepa_bg.wasm -o target/pkg-node/sepa_bg.wasm      (optional, benches/run.sh does it)
//   node benches/wasm_node.mjs [PKG_DIR] [FILTER]      → one JSON line per scenario
import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { batchMedianUs, loadWasm } from './wasm_timing.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const pkg = resolve(process.argv[2] ?? join(here, '..', 'target', 'pkg-node'));
const filter = process.argv[3] ?? '';
const { simulate } = loadWasm(pkg);

// As benches/native.rs: 0.3 s of warm-up, 101 batches of ~2 ms.
const medianUs = (f) => batchMedianUs(f, { warmUpMs: 300, batches: 101 });

let sink = 0;
for (const { name, scenario } of JSON.parse(readFileSync(join(here, 'scenarios.json'), 'utf8'))) {
  if (!name.includes(filter)) continue;
  const r = simulate(scenario);
  if (!(r.q[0] instanceof Float64Array) || r.q[0].length !== scenario.samples) {
    throw new Error(`${name}: the result is not ${scenario.samples} samples of Float64Array`);
  }
  // Touch the result so that nothing can be skipped.
  const [median, min] = medianUs(() => { sink += simulate(scenario).q[0][1000]; });
  console.log(JSON.stringify({ name, wasmUs: median, wasmMinUs: min, rhsEvals: r.stats.rhsEvals,
    qEnd: [r.q[0][r.q[0].length - 1], r.q[1][r.q[1].length - 1]] }));
}
if (!Number.isFinite(sink)) throw new Error('non-finite result');
