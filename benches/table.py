#!/usr/bin/env python3
"""Joins the outputs of benches/run.sh (in DIR) into one markdown table on stdout.

  python3 benches/table.py target/bench-run
"""
import glob
import json
import os
import sys

out = sys.argv[1] if len(sys.argv) > 1 else "target/bench-run"
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def lines(name):
    path = os.path.join(out, name)
    if not os.path.exists(path):
        return {}
    rows = [json.loads(l) for l in open(path) if l.startswith("{")]
    return {r.get("name", i): r for i, r in enumerate(rows)}


criterion = {}  # the newest estimate per benchmark id (old layouts may linger in target/criterion)
found = glob.glob(os.path.join(root, "target/criterion/simulate/**/new/estimates.json"), recursive=True)
for e in sorted(found, key=os.path.getmtime):
    meta = json.load(open(os.path.join(os.path.dirname(e), "benchmark.json")))
    criterion[meta["full_id"].removeprefix("simulate/")] = json.load(open(e))["median"]["point_estimate"] / 1e3

native, wasm, scipy = lines("native.jsonl"), lines("wasm.jsonl"), lines("scipy.jsonl")
names = [n["name"] for n in json.load(open(os.path.join(root, "benches/scenarios.json")))]
fmt = lambda v, d=1: "—" if v is None else f"{v:,.{d}f}"
ratio = lambda a, b: None if a is None or b is None else a / b

print("| scenario | rhs evals | native µs (criterion) | native µs (plain) | wasm µs (Node) | wasm/native "
      "| SciPy RK45 µs | SciPy/native | max \\|Δq\\| vs SciPy (rad) |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
for name in names:
    n, w, s = native.get(name, {}), wasm.get(name, {}), scipy.get(name, {})
    plain, crit = n.get("simulateUs"), criterion.get(name)
    print(f"| {name} | {n.get('rhsEvals', '—')} | {fmt(crit)} | {fmt(plain)} | {fmt(w.get('wasmUs'))} "
          f"| {fmt(ratio(w.get('wasmUs'), plain), 2)} | {fmt(s.get('medianUs'), 0)} "
          f"| {fmt(ratio(s.get('medianUs'), crit), 0)} | "
          f"{'—' if 'maxAbsDiffQ' not in s else format(s['maxAbsDiffQ'], '.1e')} |")

browser = lines("browser.jsonl")
for b in browser.values():
    print()
    print(f"Browser (headless Chromium {b['chromium']}, 1400×1000 at devicePixelRatio {b['dpr']}, "
          f"default view: {b['view']}), over {b['redraws']} redraws:")
    print()
    print("| first plot (navigation → status) | median compute | median draw | median compute + draw | best compute + draw |")
    print("|---:|---:|---:|---:|---:|")
    print(f"| {b['firstPlotMs']:.0f} ms | {b['medianComputeMs']:.1f} ms | {b['medianDrawMs']:.1f} ms "
          f"| {b['medianTotalMs']:.1f} ms | {b['minTotalMs']:.1f} ms |")
