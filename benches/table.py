#!/usr/bin/env python3
"""Joins the outputs of benches/run.sh (in DIR) into markdown tables on stdout: the timings,
then the two ratio targets read as bounds on the native time (JS call ≤ 1.5× native needs
native ≥ B/(1.5 − r); SciPy ≥ 200× native needs native ≤ SciPy/200), then the call taken apart
and the browser.

  python3 benches/table.py target/bench-run

native.jsonl, wasi.jsonl, wasm.jsonl and scipy.jsonl hold one line per scenario per round (run.sh's ROUNDS,
taken in turn): every figure is the median over the rounds, and every ratio the median of the
per-round ratios, so that a ratio divides figures measured minutes apart, not a whole run apart.
"""
import glob
import json
import os
import statistics
import sys

out = sys.argv[1] if len(sys.argv) > 1 else "target/bench-run"
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def lines(name):
    path = os.path.join(out, name)
    if not os.path.exists(path):
        return {}
    rows = [json.loads(l) for l in open(path) if l.startswith("{")]
    return {r.get("name", i): r for i, r in enumerate(rows)}


def rounds(name):
    """{scenario: [row of round 1, row of round 2, ...]}"""
    path = os.path.join(out, name)
    by_name = {}
    if os.path.exists(path):
        for l in open(path):
            if l.startswith("{"):
                r = json.loads(l)
                by_name.setdefault(r["name"], []).append(r)
    return by_name


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def paired(a, b):
    """The rounds of two harnesses, round by round. run.sh runs every harness once per round, so
    the lists have the same length; if one is shorter (a failed round), zip would pair round k
    of one harness with round k+1 of the other, and the ratios would compare the wrong minutes.
    A harness with no output at all (not run) pairs with nothing: its columns read "—"."""
    if a and b and len(a) != len(b):
        sys.exit(f"table.py: {len(a)} rounds against {len(b)}: a harness failed a round; re-run benches/run.sh")
    return zip(a, b)


def column(harness, name, key):
    """Field `key` of scenario `name` in each round of `harness`."""
    return [row.get(key) for row in harness.get(name, [])]


criterion = {}  # the newest estimate per benchmark id (old layouts may linger in target/criterion)
found = glob.glob(os.path.join(root, "target/criterion/simulate/**/new/estimates.json"), recursive=True)
for e in sorted(found, key=os.path.getmtime):
    meta = json.load(open(os.path.join(os.path.dirname(e), "benchmark.json")))
    criterion[meta["full_id"].removeprefix("simulate/")] = json.load(open(e))["median"]["point_estimate"] / 1e3

native, wasi, wasm = rounds("native.jsonl"), rounds("wasi.jsonl"), rounds("wasm.jsonl")
scipy = rounds("scipy.jsonl")
names = [n["name"] for n in json.load(open(os.path.join(root, "benches/scenarios.json")))]
fmt = lambda v, d=1: "—" if v is None else f"{v:,.{d}f}"
ratio = lambda a, b: None if a is None or b is None else a / b

print("| scenario | rhs evals | native µs (criterion) | native µs (plain) | core as wasm µs (WASI) "
      "| core wasm/native | JS call µs (Node) | JS call/native | SciPy RK45 µs | SciPy/native "
      "| max \\|Δq\\| vs SciPy (rad) |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")

per_round = lambda a, b: median([ratio(x, y) for x, y in paired(a, b)])
for name in names:
    plain, wasi_us = column(native, name, "simulateUs"), column(wasi, name, "simulateUs")
    wasm_us, scipy_us = column(wasm, name, "wasmUs"), column(scipy, name, "medianUs")
    evals = native[name][0].get("rhsEvals", "—") if native.get(name) else "—"
    diff = max((r["maxAbsDiffQ"] for r in scipy.get(name, []) if "maxAbsDiffQ" in r), default=None)
    print(f"| {name} | {evals} | {fmt(criterion.get(name))} | {fmt(median(plain))} "
          f"| {fmt(median(wasi_us))} | {fmt(per_round(wasi_us, plain), 2)} "
          f"| {fmt(median(wasm_us))} | {fmt(per_round(wasm_us, plain), 2)} | {fmt(median(scipy_us), 0)} "
          f"| {fmt(per_round(scipy_us, plain), 0)} | {'—' if diff is None else format(diff, '.1e')} |")
rounds_run = max((len(v) for v in native.values()), default=0)
print()
print(f"Medians over {rounds_run} round(s); the ratios are medians of the per-round ratios "
      "(plain native harness in the denominator).")
load_path = os.path.join(out, "load.txt")
if os.path.exists(load_path):
    print("Machine: " + "; ".join(l.strip() for l in open(load_path) if l.strip()) + ".")

# The two ratio targets as bounds on the native time n. The JS call is the core as wasm with its
# JSON input (WASI's jsonUs, = r·n) plus what the JS side adds (B = JS call − jsonUs), which is
# about the same whatever the native time (the table prints B per scenario). So, for B > 0,
#   JS call ≤ 1.5·n  ⇔  n ≥ B / (1.5 − r)  (never, for r ≥ 1.5),   and   SciPy ≥ 200·n  ⇔  n ≤ SciPy / 200.
# Printed with r at its measured value and with r = 1, the core as fast in wasm as natively: the
# most favourable case, as long as no part of the core runs faster in wasm than natively. The
# bounds are computed from the medians of B, r and SciPy/200, not as medians of per-round bounds.
print()
print("The ratio targets (JS call ≤ 1.5× native, SciPy ≥ 200× native) as bounds on the native time, µs: "
      "B is the JS call less the core as wasm with its JSON input (WASI `jsonUs`), r that core's "
      "time over native; each the median of its per-round values, and the bounds computed from those medians.")
print()
print("| scenario | native µs | B µs | r | JS target: native ≥ B/(1.5−r) | the same at r = 1 | SciPy target: native ≤ SciPy/200 | both reachable |")
print("|---|---:|---:|---:|---:|---:|---:|---|")
for name in names:
    plain, json_us = column(native, name, "simulateUs"), column(wasi, name, "jsonUs")
    call_us, scipy_us = column(wasm, name, "wasmUs"), column(scipy, name, "medianUs")
    b = median([None if x is None or y is None else x - y for x, y in paired(call_us, json_us)])
    r = median([ratio(x, y) for x, y in paired(json_us, plain)])
    upper = median([None if x is None else x / 200 for x in scipy_us])
    if None in (b, r, upper) or not plain:
        continue
    lower = b / (1.5 - r) if r < 1.5 else float("inf")
    reachable = "yes" if b > 0 and lower <= upper else "no"
    print(f"| {name} | {fmt(median(plain))} | {fmt(b)} | {fmt(r, 2)} | {fmt(lower)} | {fmt(2 * b)} "
          f"| {fmt(upper)} | {reachable} |")

parts_path = os.path.join(out, "wasm_parts.jsonl")
if os.path.exists(parts_path):
    parts = [json.loads(l) for l in open(parts_path) if l.strip()]
    print()
    print("One default wasm call (npd/parallel/rtol1e-6) taken apart, µs, median (min) over rounds: "
          + "; ".join(f"{p['variant']} {p['medianUs']:.1f} ({p['minUs']:.1f})" for p in parts) + ".")
    for where, harness in (("Natively, the same scenario", native), ("The core as wasm (WASI)", wasi)):
        two = [r["twoSamplesUs"] for r in harness.get("npd/parallel/rtol1e-6", []) if "twoSamplesUs" in r]
        if two:
            print(f"{where} with 2 samples: {median(two):.1f} µs (median over rounds).")

browser = lines("browser.jsonl")
for b in browser.values():
    print()
    print(f"Browser (headless Chromium {b['chromium']}, 1400×1000 at devicePixelRatio {b['dpr']}), "
          f"over {b['redraws']} redraws of each view (ms; the page's own compute and draw times):")
    print()
    print("| view | first plot (navigation → status) | compute median | draw median | draw p95 | compute + draw median | compute + draw p95 |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for v in [b] + ([b["heavy"]] if "heavy" in b else []):
        print(f"| {v['view']} | {v['firstPlotMs']:.0f} | {v['medianComputeMs']:.1f} | {v['medianDrawMs']:.1f} "
              f"| {v.get('p95DrawMs', float('nan')):.1f} | {v['medianTotalMs']:.1f} | {v.get('p95TotalMs', float('nan')):.1f} |")
    if b.get("mapOneWorker"):
        print()
        n = b["mapN"]
        print(f"Uniformity map, {n} × {n} cells per law, {b['mapSimulations']} simulations, "
              f"median of {b['maps']} ({b['cores']} cores):")
        print()
        print("| workers | start → merged result ms (median, best) | slowest worker's sweep() ms | click → drawn ms | cells/s in total | cells/s per worker |")
        print("|---:|---:|---:|---:|---:|---:|")
        for m in (b["mapOneWorker"], b["mapParallel"]):
            print(f"| {m['workers']} | {m['medianMapMs']:.0f} ({m['minMapMs']:.0f}) | {m['medianSweepMs']:.0f} "
                  f"| {m['medianMapRoundTripMs']:.0f} | {m['cellsPerSecond']:,.0f} | {m['cellsPerSecondPerWorker']:,.0f} |")
    elif b.get("maps"):
        print()
        print(f"Uniformity map, {b['mapSimulations']} simulations in the page's worker: "
              f"sweep() median {b['medianMapMs']:.0f} ms, best {b['minMapMs']:.0f} ms over {b['maps']} runs"
              + (f"; click to map drawn, median {b['medianMapRoundTripMs']:.0f} ms." if "medianMapRoundTripMs" in b else "."))
