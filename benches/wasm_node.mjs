// Times the wasm export `simulate(scenario)` under Node on the scenarios of benches/scenarios.json,
// in the style of benches/native.rs: warm up, then the median over batches of the time per call.
// A call includes everything a JS caller pays: the scenario object into Rust (serde-wasm-bindgen),
// validation, the simulation, and the result back as an object of Float64Arrays.
//
//   wasm-pack build --release --target nodejs --out-dir target/pkg-node --no-pack --mode no-install
//   node_modules/.bin/wasm-opt -O3 --enable-reference-types --enable-multivalue --enable-bulk-memory \
//     --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals \
//     target/pkg-node/sepa_bg.wasm -o target/pkg-node/sepa_bg.wasm      (optional, benches/run.sh does it)
//   node benches/wasm_node.mjs [PKG_DIR] [FILTER]      → one JSON line per scenario
import { createRequire } from 'node:module';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const pkg = resolve(process.argv[2] ?? join(here, '..', 'target', 'pkg-node'));
const filter = process.argv[3] ?? '';
// wasm-pack's nodejs target is CommonJS; the repository's package.json says "type": "module".
if (!existsSync(join(pkg, 'package.json'))) writeFileSync(join(pkg, 'package.json'), '{"type": "commonjs"}\n');
const { simulate } = createRequire(import.meta.url)(join(pkg, 'sepa.js'));

const BATCHES = 101;   // as benches/native.rs
const BATCH_MS = 2;
const WARM_UP_MS = 300;

function medianUs(f) {
  let calls = 0;
  const start = performance.now();
  while (performance.now() - start < WARM_UP_MS) { f(); calls += 1; }
  const batch = Math.max(1, Math.ceil(BATCH_MS / (WARM_UP_MS / calls)));
  const times = [];
  for (let b = 0; b < BATCHES; b += 1) {
    const t0 = performance.now();
    for (let i = 0; i < batch; i += 1) f();
    times.push(((performance.now() - t0) * 1e3) / batch);
  }
  times.sort((x, y) => x - y);
  return [times[BATCHES >> 1], times[0]];
}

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
