// The JS call `simulate(scenario)` under Node as a fixed cost plus a cost per sample: the default
// NPD scenario (parallel, rtol 1e-6) at several `samples`, timed interleaved in one process, and a
// least-squares line through (samples, µs per call) for two horizons:
//   tEnd 1e-9 s  no integration to speak of: the intercept is the call's fixed cost (scenario
//                in, validation, result objects out), the slope the output's cost per sample
//                (dense output, the series' Float64Arrays)
//   tEnd 10 s    the default run: the intercept is the fixed cost plus the integration, the
//                slope the per-sample cost with a real trajectory behind it
//
//   node benches/wasm_call_fit.mjs [PKG_DIR] [ROUNDS]    → one JSON line per horizon
//
// Per round and point: 100 ms of warm-up, then the median over 31 batches of ~2 ms; each point's
// figure is the median over ROUNDS rounds (default 5).
import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { batchMedianUs, loadWasm, median } from './wasm_timing.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const pkg = resolve(process.argv[2] ?? join(here, '..', 'target', 'pkg-node'));
const ROUNDS = Number(process.argv[3] ?? 5);
const { simulate } = loadWasm(pkg);
const base = JSON.parse(readFileSync(join(here, 'scenarios.json'), 'utf8'))
  .find((s) => s.name === 'npd/parallel/rtol1e-6').scenario;
const SAMPLES = [2, 251, 501, 1001, 2001, 4001];
const HORIZONS = [1e-9, base.tEnd];

/** Least squares y = a + b·x; returns { a, b, r2 }. */
function fit(xs, ys) {
  const n = xs.length;
  const mx = xs.reduce((s, x) => s + x, 0) / n;
  const my = ys.reduce((s, y) => s + y, 0) / n;
  let sxx = 0; let sxy = 0; let syy = 0;
  xs.forEach((x, i) => { sxx += (x - mx) ** 2; sxy += (x - mx) * (ys[i] - my); syy += (ys[i] - my) ** 2; });
  const b = sxy / sxx;
  return { a: my - b * mx, b, r2: (sxy * sxy) / (sxx * syy) };
}

let sink = 0;
const times = new Map(); // "tEnd/samples" → [µs per round]
for (let r = 0; r < ROUNDS; r += 1) {
  for (const tEnd of HORIZONS) {
    for (const samples of SAMPLES) {
      const scenario = { ...base, tEnd, samples };
      const [us] = batchMedianUs(() => { sink += simulate(scenario).q[0][1]; }, { warmUpMs: 100, batches: 31 });
      const key = `${tEnd}/${samples}`;
      times.set(key, [...(times.get(key) ?? []), us]);
    }
  }
}
if (!Number.isFinite(sink)) throw new Error('non-finite result');
for (const tEnd of HORIZONS) {
  const us = SAMPLES.map((s) => median(times.get(`${tEnd}/${s}`)));
  const { a, b, r2 } = fit(SAMPLES, us);
  console.log(JSON.stringify({ tEnd, samples: SAMPLES, medianUs: us, fixedUs: a, perSampleUs: b, r2, rounds: ROUNDS }));
}
