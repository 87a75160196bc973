#!/usr/bin/env bash
# Every benchmark of benches/, side by side in one run, then one markdown table (benches/README.md):
#   native (criterion and the plain harness), the core as wasm (WASI) and the JS call under Node,
#   SciPy's RK45 on the same scenarios, and the page in headless Chromium.
#
#   bash benches/run.sh            # ~10 minutes on 2 cores
#   SKIP_BROWSER=1 ROUNDS=1 bash benches/run.sh
#   SKIP_WASI=1 bash benches/run.sh   # without the core as wasm under WASI (no wasm32-wasip1 target)
#
# The plain native harness, the WASI and Node harnesses and SciPy run ROUNDS times (default 3) in
# turn, so that each round's ratios compare figures taken minutes apart, not a whole run apart;
# table.py reports the median over the rounds of every figure and of every ratio.
#
# Outputs in target/bench-run/ (one JSON line per scenario per harness) and the table on stdout.
source "$(dirname "$0")/../scripts/tools.sh"
cd "$ROOT"
OUT="$ROOT/target/bench-run"
mkdir -p "$OUT"

# The load average is kept with the outputs (table.py prints it): this machine is shared.
load="load before: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
say "$load" && echo "$load" >"$OUT/load.txt"

# 1. Native: the CLI (SciPy's reference trajectories), criterion, the plain harness.
cargo build --release --quiet --bin sepa
say "cargo bench --bench simulate (criterion, ~40 s)"
cargo bench --quiet --bench simulate 2>&1 | grep -E '^simulate/|time:' >"$OUT/criterion.txt"

# 2. wasm under Node: the release build (opt-level 3) of the same crate, then wasm-opt -O3.
ensure_build_tools
say "wasm-pack build --release --target nodejs (target/pkg-node)"
wasm-pack --quiet build --release --target nodejs --out-dir target/pkg-node --no-pack --mode no-install
node_modules/.bin/wasm-opt "${WASM_OPT_FLAGS[@]}" target/pkg-node/sepa_bg.wasm -o target/pkg-node/sepa_bg.wasm

# 2b. The core alone as wasm: benches/native.rs built for wasm32-wasip1 (same release profile),
#     wasm-opt -O3, run by Node's WASI with no JS between the harness and `sepa::simulate`.
if [ -z "${SKIP_WASI:-}" ]; then
  ensure_wasm_target wasm32-wasip1
  say "cargo bench --no-run --target wasm32-wasip1 --bench native (target/native-wasi.wasm)"
  WASI_BENCH=$(cargo bench --no-run --quiet --target wasm32-wasip1 --bench native --message-format=json-render-diagnostics |
    python3 -c 'import json, sys; ms = [json.loads(l) for l in sys.stdin]; print(next(m["executable"] for m in ms if m.get("executable") and m["target"]["name"] == "native"))')
  node_modules/.bin/wasm-opt "${WASM_OPT_FLAGS[@]}" "$WASI_BENCH" -o target/native-wasi.wasm
fi

# 3. The peer: SciPy from PyPI in benches/.venv.
if [ ! -x benches/.venv/bin/python ]; then
  say "python3 -m venv benches/.venv && pip install -r benches/requirements.txt"
  python3 -m venv benches/.venv
  benches/.venv/bin/pip install --quiet -r benches/requirements.txt
fi

# Native (plain harness), wasm and SciPy side by side, ROUNDS times.
rm -f "$OUT/native.jsonl" "$OUT/wasm.jsonl" "$OUT/wasi.jsonl" "$OUT/scipy.jsonl"
for round in $(seq 1 "${ROUNDS:-3}"); do
  say "round $round: cargo bench --bench native, benches/wasm_wasi.mjs, benches/wasm_node.mjs, benches/scipy_peer.py"
  cargo bench --quiet --bench native >>"$OUT/native.jsonl"
  [ -n "${SKIP_WASI:-}" ] || node --no-liftoff --no-warnings benches/wasm_wasi.mjs target/native-wasi.wasm >>"$OUT/wasi.jsonl"
  node benches/wasm_node.mjs target/pkg-node >>"$OUT/wasm.jsonl"
  benches/.venv/bin/python benches/scipy_peer.py --sepa target/release/sepa >>"$OUT/scipy.jsonl"
done

# What one default wasm call spends where (fixed cost, per-sample work, V8's allocation).
say "node benches/wasm_call_parts.mjs (one default wasm call taken apart)"
node benches/wasm_call_parts.mjs target/pkg-node >"$OUT/wasm_parts.jsonl"
# The JS call as a fixed cost plus a cost per sample: a line through 2…4001 samples.
say "node benches/wasm_call_fit.mjs (fixed and per-sample cost of the JS call)"
node benches/wasm_call_fit.mjs target/pkg-node >"$OUT/wasm_fit.jsonl"

# 4. The page in headless Chromium, with the page's own build of the wasm.
rm -f "$OUT/browser.jsonl"
if [ -z "${SKIP_BROWSER:-}" ]; then
  build_www
  # The default and heaviest views (25 redraws each); at devicePixelRatio 2 also the 128 × 128
  # map, 3 times on one worker and 3 times on one per core.
  say "node benches/browser.mjs (25 redraws, devicePixelRatio 1 and 2; 128 × 128 maps)"
  node benches/browser.mjs 25 1 0 >>"$OUT/browser.jsonl"
  node benches/browser.mjs 25 2 3 128 >>"$OUT/browser.jsonl"
fi

load="load after: $(cut -d' ' -f1-3 /proc/loadavg)"
say "$load" && echo "$load" >>"$OUT/load.txt"
python3 benches/table.py "$OUT"
