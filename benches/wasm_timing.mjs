// What benches/wasm_node.mjs and benches/wasm_call_parts.mjs share: loading the nodejs build of
// the wasm, and the batch timing of benches/native.rs (warm up, then batches of ~BATCH_MS each;
// the median and the fastest batch's time per call).
import { createRequire } from 'node:module';
import { existsSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

/** The exports of `wasm-pack build --target nodejs` in `pkg`. */
export function loadWasm(pkg) {
  // wasm-pack's nodejs target is CommonJS; the repository's package.json says "type": "module".
  if (!existsSync(join(pkg, 'package.json'))) writeFileSync(join(pkg, 'package.json'), '{"type": "commonjs"}\n');
  return createRequire(import.meta.url)(join(pkg, 'sepa.js'));
}

/** [median, min] over `batches` batches of the time per call of `f`, in µs. */
export function batchMedianUs(f, { warmUpMs, batches, batchMs = 2 }) {
  let calls = 0;
  const start = performance.now();
  while (performance.now() - start < warmUpMs) { f(); calls += 1; }
  const batch = Math.max(1, Math.ceil(batchMs / (warmUpMs / calls)));
  const times = [];
  for (let b = 0; b < batches; b += 1) {
    const t0 = performance.now();
    for (let i = 0; i < batch; i += 1) f();
    times.push(((performance.now() - t0) * 1e3) / batch);
  }
  times.sort((x, y) => x - y);
  return [times[batches >> 1], times[0]];
}

/** The median of `values` (the upper one of an even count). */
export const median = (values) => { const s = [...values].sort((a, b) => a - b); return s[s.length >> 1]; };
