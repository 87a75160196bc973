#!/usr/bin/env python3
"""At what control rate does the paper's claim still hold over the whole workspace?

Runs `sepa sweep` on a 64 × 64 grid (d0 ∈ [−π, π], m ∈ [0.1, 2] rad, the grid its table was
measured on; direction (1, −1), 401 samples over 10 s, the paper's gains) for NPD and PD, continuous and at each control
rate of RATES, with ideal sensors and with a 4096-count encoder and a 50 Hz velocity filter, and
prints a Markdown table: per mode and law the continuous worst overshoot, and the lowest rate from
which every higher rate keeps the worst overshoot within 0.5 percentage points of the continuous
value (with each rate's worst overshoot, %). A 50 Hz filter needs a rate above 100 Hz (Nyquist),
so 50 and 100 Hz are refused there. Also prints the mean wall time per cell at 1 kHz.

Usage: scripts/rate_table.py [--sepa target/release/sepa] [--modes parallel,serial] [--count 64]
                             [--sensors ideal,encoder]
       scripts/rate_table.py --cost   (the median CPU time of one cell at 1 kHz and continuous)
"""
import argparse
import json
import resource
import subprocess
import sys
import time

RATES = [50, 100, 200, 500, 1000, 2000]
BAND = 0.5  # percentage points


def sweep(sepa, spec):
    """The worst overshoot per contender (%), and the wall time (s), or None if refused."""
    t0 = time.perf_counter()
    p = subprocess.run([sepa, "sweep", "-"], input=json.dumps(spec), capture_output=True, text=True)
    dt = time.perf_counter() - t0
    if p.returncode == 2:
        return None, dt
    if p.returncode != 0:
        print(f"sepa sweep failed: {p.stderr.strip()}", file=sys.stderr)
        return "failed", dt
    r = json.loads(p.stdout)
    return {m["contender"]: max(m["overshootPct"]) for m in r["maps"]}, dt


def lowest(worst, continuous):
    """The lowest rate from which every higher rate stays within BAND of `continuous`."""
    best = None
    for rate in reversed(RATES):
        w = worst[rate]
        if not isinstance(w, float) or abs(w - continuous) > BAND:
            break
        best = rate
    return best


def cpu_of(sepa, spec):
    """CPU seconds (user + sys) of one `sepa sweep` child process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([sepa, "sweep", "-"], input=json.dumps(spec), capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def cost(sepa, runs=31):
    """Median CPU µs of one cell (parallel, d0 = π/2, step 1 rad along (1, −1), 401 samples over
    10 s) per law, at 1 kHz and continuous, less a refused spec's (the process and JSON cost)."""
    med = lambda xs: sorted(xs)[len(xs) // 2]
    overhead = med([cpu_of(sepa, {"mode": "parallel", "kp": [-1, 1]}) for _ in range(runs)])
    one = {"mode": "parallel", "d0": {"min": 1.5707963267948966, "max": 1.5707963267948966, "count": 1},
           "steps": {"min": 1, "max": 1, "count": 1}}
    # A continuous cell (~0.1 ms) is below the resolution of a process's CPU time: its mean
    # over an 8 × 8 map instead.
    grid = {"d0": {"min": -3, "max": 3, "count": 8}, "steps": {"min": 0.25, "max": 2, "count": 8}}
    for law in ["npd", "pd"]:
        spec = {**one, "contenders": [{"law": law}], "controlRate": 1000}
        us = (med([cpu_of(sepa, spec) for _ in range(runs)]) - overhead) * 1e6
        print(f"{law} at 1 kHz: {us:.0f} µs per cell (median CPU time of {runs} runs)")
        spec = {**one, **grid, "contenders": [{"law": law}]}
        us = (med([cpu_of(sepa, spec) for _ in range(5)]) - overhead) * 1e6 / 64
        print(f"{law} continuous: {us:.0f} µs per cell (mean over an 8 × 8 map, median of 5)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sepa", default="target/release/sepa")
    ap.add_argument("--modes", default="parallel")
    ap.add_argument("--count", type=int, default=64)
    ap.add_argument("--sensors", default="ideal,encoder", help="ideal, encoder or both")
    ap.add_argument("--cost", action="store_true", help="only the cost of a cell at 1 kHz")
    a = ap.parse_args()
    if a.cost:
        return cost(a.sepa)
    laws = ["npd", "pd"]
    every = {"ideal": {}, "encoder": {"encoder": 4096, "velocityFilterHz": 50}}
    sensors = {k: every[k] for k in a.sensors.split(",")}
    rows = []
    for mode in a.modes.split(","):
        base = {
            "mode": mode,
            "contenders": [{"law": law} for law in laws],
            "d0": {"min": -3.141592653589793, "max": 3.141592653589793, "count": a.count},
            "steps": {"min": 0.1, "max": 2, "count": a.count},
        }
        continuous, _ = sweep(a.sepa, base)
        worst = {}
        cell_ms = float("nan")
        for name, extra in sensors.items():
            for rate in RATES:
                w, dt = sweep(a.sepa, {**base, **extra, "controlRate": rate})
                worst[(name, rate)] = w
                if name == "ideal" and rate == 1000 and isinstance(w, dict):
                    cell_ms = dt / (len(laws) * a.count * a.count) * 1e3
                print(f"{mode} {name} {rate} Hz: {w} ({dt:.1f} s)", file=sys.stderr)
        for law in laws:
            c = continuous[law]
            cells = []
            for name in sensors:
                per = {r: (w if not isinstance(w, dict) else w[law]) for r, w in ((r, worst[(name, r)]) for r in RATES)}
                low = lowest(per, c)
                listed = ", ".join(f"{r}: {'refused' if v is None else v if isinstance(v, str) else f'{v:.2f}'}" for r, v in per.items())
                cells.append(f"**{low} Hz** ({listed})" if low else f"none ({listed})")
            rows.append(f"| {mode} | {law} | {c:.2f} % | " + " | ".join(cells) + " |")
        print(f"{mode}: {cell_ms:.2f} ms per cell at 1 kHz (mean over the map, wall time)", file=sys.stderr)
    heads = {"ideal": "lowest rate, ideal sensors", "encoder": "lowest rate, 4096 counts + 50 Hz filter"}
    print("| mode | law | continuous worst overshoot | " + " | ".join(heads[k] for k in sensors) + " |")
    print("|---|---|---|" + "---|" * len(sensors))
    print("\n".join(rows))


if __name__ == "__main__":
    main()
