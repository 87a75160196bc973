#!/usr/bin/env python3
"""`sepa.simulate` from Python against the core in-process and against SciPy, in one run.

Per round, interleaved so that the machine's load falls on all three alike:

  * native: `sepa claims --count 1` (the release CLI) and its table "Cost of one default run":
    `sepa::simulate` timed inside the CLI's process, median of 200, per law;
  * python: `sepa.simulate(scenario)` of the installed package on the same default run
    (parallel, target (1, 0.5), 1001 samples), median of --calls calls per law, and the
    fixed cost of a call (2 samples, tEnd 1e-9 s);
  * scipy: benches/scipy_peer.py's `run` (solve_ivp RK45 at the same tolerances on the same
    grid, with the derived series) for NPD and PD, median of --scipy-calls calls.

Prints a Markdown table: per law the medians over the rounds (µs) and the median per-round ratios
python/native and scipy/python; and, as scipy_peer.py does, the largest |q_scipy − q_sepa|.

Usage:  target/venv/bin/python benches/python_call.py [--sepa target/release/sepa] [--rounds 5]
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import re
import statistics
import subprocess
import sys
import time

import numpy as np
import sepa

HERE = os.path.dirname(os.path.abspath(__file__))
LAWS = ["npd", "pd", "pid", "seraji", "armstrong", "lewis"]
PEER_LAWS = {"npd", "pd"}  # the laws scipy_peer.py models
DEFAULT = {"mode": "parallel", "target": [1.0, 0.5]}  # as `sepa claims` times it


def load_peer():
    spec = importlib.util.spec_from_file_location("scipy_peer", os.path.join(HERE, "scipy_peer.py"))
    peer = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(peer)
    return peer


def median_us(f, calls):
    f()  # warm-up
    times = []
    for _ in range(calls):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return statistics.median(times) * 1e6


def native_us(binary):
    """Per law, the µs per default run of `sepa claims`' cost table."""
    out = subprocess.run([binary, "claims", "--count", "1"], capture_output=True, text=True, check=True).stdout
    rows = dict(re.findall(r"^\| (\w+) \| ([0-9.]+) \| [0-9.]+ \|$", out, re.M))
    return {law: float(rows[law]) for law in LAWS}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--sepa", default=os.path.join(HERE, "..", "target", "release", "sepa"))
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--calls", type=int, default=200)
    p.add_argument("--scipy-calls", type=int, default=15)
    args = p.parse_args()
    peer = load_peer()
    scenarios = {law: dict(DEFAULT, controller=law) for law in LAWS}
    fixed = dict(DEFAULT, samples=2, tEnd=1e-9)

    diff = max(
        float(np.max(np.abs(peer.run(scenarios[law])[0].y[:2] - sepa.simulate(scenarios[law])["q"])))
        for law in PEER_LAWS
    )
    rounds = []
    for r in range(args.rounds):
        row = {"native": native_us(args.sepa)}
        row["python"] = {law: median_us(lambda s=scenarios[law]: sepa.simulate(s), args.calls) for law in LAWS}
        row["fixed"] = median_us(lambda: sepa.simulate(fixed), args.calls)
        row["scipy"] = {law: median_us(lambda s=scenarios[law]: peer.run(s), args.scipy_calls) for law in PEER_LAWS}
        rounds.append(row)
        print(f"# round {r + 1}: npd native {row['native']['npd']:.0f} µs, python {row['python']['npd']:.0f} µs, "
              f"scipy {row['scipy']['npd']:.0f} µs", file=sys.stderr, flush=True)

    def med(f):
        return statistics.median(f(row) for row in rounds)

    print(f"sepa {sepa.__version__}, numpy {np.__version__}, python {sys.version.split()[0]}; "
          f"{args.rounds} rounds; medians over the rounds, ratios the median of per-round ratios\n")
    print("| law | native µs (`sepa claims`) | `sepa.simulate` µs | python / native | SciPy µs | SciPy / python |")
    print("|---|---|---|---|---|---|")
    for law in LAWS:
        py = med(lambda row: row["python"][law])
        native = med(lambda row: row["native"][law])
        ratio = med(lambda row: row["python"][law] / row["native"][law])
        if law in PEER_LAWS:
            scipy = f"{med(lambda row: row['scipy'][law]):.0f}"
            vs = f"{med(lambda row: row['scipy'][law] / row['python'][law]):.0f}"
        else:
            scipy = vs = "—"
        print(f"| {law} | {native:.0f} | {py:.0f} | {ratio:.2f} | {scipy} | {vs} |")
    print(f"\nFixed cost of a call (2 samples, tEnd 1e-9 s): {med(lambda row: row['fixed']):.1f} µs. "
          f"Largest |q_scipy − q_sepa| (NPD, PD): {diff:.1e} rad.")


if __name__ == "__main__":
    main()
