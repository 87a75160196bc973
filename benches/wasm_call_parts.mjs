// What one wasm call `simulate(scenario)` spends where, under Node: the default NPD scenario
// (parallel, rtol 1e-6) timed in full and with parts taken away, interleaved in one process so
// that the machine's load falls on every variant alike.
//
//   node benches/wasm_call_parts.mjs [PKG_DIR] [ROUNDS]    → one JSON line per variant
//
// Variants (µs per call; per round, 100 ms of warm-up, then the median over 51 batches of ~2 ms;
// reported: the median and the minimum over ROUNDS rounds, default 7):
//   full        the default call: 10 s, 1001 samples
//   samples2    the same integration, 2 samples: the full call less the per-sample work
//   fixed       tEnd 1e-9 s, 2 samples: scenario in, validation, result objects out
//   alloc       JS alone: new Float64Array(15 · 1001), the one buffer the result's series view
//   samples2Alloc  samples2, then the same allocation: what the buffer costs among wasm calls,
//               where V8 must also collect the buffers of earlier calls (less samples2)
//   stringify   JS alone: JSON.stringify(scenario), a yardstick for handling a small object
import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { batchMedianUs, loadWasm, median } from './wasm_timing.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const pkg = resolve(process.argv[2] ?? join(here, '..', 'target', 'pkg-node'));
const ROUNDS = Number(process.argv[3] ?? 7);
const { simulate } = loadWasm(pkg);

const base = JSON.parse(readFileSync(join(here, 'scenarios.json'), 'utf8'))
  .find((s) => s.name === 'npd/parallel/rtol1e-6').scenario;
const SERIES = 15;
let sink = 0;
const variants = {
  full: () => { sink += simulate(base).q[0][1]; },
  samples2: () => { sink += simulate({ ...base, samples: 2 }).q[0][1]; },
  fixed: () => { sink += simulate({ ...base, tEnd: 1e-9, samples: 2 }).q[0][1]; },
  alloc: () => { sink += new Float64Array(SERIES * base.samples).length; },
  samples2Alloc: () => {
    sink += simulate({ ...base, samples: 2 }).q[0][1] + new Float64Array(SERIES * base.samples).length;
  },
  stringify: () => { sink += JSON.stringify(base).length; },
};

const results = Object.fromEntries(Object.keys(variants).map((k) => [k, []]));
for (let r = 0; r < ROUNDS; r += 1) {
  for (const [name, f] of Object.entries(variants)) results[name].push(batchMedianUs(f, { warmUpMs: 100, batches: 51 })[0]);
}
if (!Number.isFinite(sink)) throw new Error('non-finite result');
for (const [name, us] of Object.entries(results)) {
  console.log(JSON.stringify({ variant: name, medianUs: median(us), minUs: Math.min(...us), rounds: ROUNDS }));
}
