#!/usr/bin/env python3
"""The peer: the same closed loop in NumPy/SciPy, timed on the same scenarios.

The scenarios are those of benches/scenarios.json (the default 10-s step of SPEC §4 per mode, NPD
at rtol 1e-6 and 1e-10, PD at 1e-6). For each, this script

  * integrates SPEC §1–2 — M(q) q̈ + h(q, q̇) = u with u = Kp e − Ω Kv q̇ (eq. 4),
    Ω_i = 1 + exp(min(−k_i ψ_i, 691)), ψ_i = λ_i|e_i| − |q̇_i| (Ω = 1 for PD) — with
    `scipy.integrate.solve_ivp(method='RK45', rtol, atol, t_eval=grid)`, the same Dormand–Prince
    5(4) pair with dense output as the native core, on the same 1001-point grid;
  * derives the same series as `sepa::simulate` (e, u, Ω, V, motor torques) with NumPy, so the
    timed work matches (it is ~1 % of the SciPy time);
  * times it: the median wall time over --repeats calls (after one warm-up call);
  * checks it is the same problem: q on the grid against `sepa simulate` (the release CLI) at the
    same tolerances. At rtol 1e-10 both are within ~1e-9 rad of the exact solution, so agreement to
    ~1e-6 rad or better proves the model, the controller and the grid are the same.

Prints one JSON object per scenario on stdout:
  {"name", "medianUs", "minUs", "nfev", "nativeRhsEvals", "maxAbsDiffQ"}

Usage:  benches/.venv/bin/python benches/scipy_peer.py [--sepa target/release/sepa] [--repeats 7]
Install: python3 -m venv benches/.venv && benches/.venv/bin/pip install -r benches/requirements.txt

OPENBLAS_CORETYPE / OPENBLAS_L2_SIZE may be set on this machine; they tune NumPy's BLAS, which
this scalar-heavy code (4-component states) never reaches.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import time

import numpy as np
import scipy
from scipy.integrate import solve_ivp

HERE = os.path.dirname(os.path.abspath(__file__))
COUPLING = 0.996
MAX_EXPONENT = 691.0  # the clamp of src/controller.rs (exp(691) ≈ 1.7e300)
INERTIAS = {"parallel": (1.66, 1.66), "redundant": (1.66, 2.16), "serial": (3.156, 1.164)}
PAPER = {"kp": [9.0, 9.0], "kv": [4.5, 4.5], "lambda": [2.0, 2.0], "k": [2.0, 2.0]}


def closed_loop(s):
    """f(t, x) of the scenario `s` (SPEC §1–2), x = (q1, q2, q̇1, q̇2): scalar math, as a careful
    SciPy user would write a 4-state right-hand side."""
    a, b = INERTIAS[s["mode"]]
    kp1, kp2 = s.get("kp", PAPER["kp"])
    kv1, kv2 = s.get("kv", PAPER["kv"])
    l1, l2 = s.get("lambda", PAPER["lambda"])
    k1, k2 = s.get("k", PAPER["k"])
    b1, b2 = s.get("friction", [0.0, 0.0])
    qd1, qd2 = s["target"]
    npd = s.get("controller", "npd") == "npd"
    exp, sin, cos = math.exp, math.sin, math.cos

    def f(_t, x):
        q1, q2, v1, v2 = x
        e1, e2 = qd1 - q1, qd2 - q2
        if npd:
            o1 = 1.0 + exp(min(-k1 * (l1 * abs(e1) - abs(v1)), MAX_EXPONENT))
            o2 = 1.0 + exp(min(-k2 * (l2 * abs(e2) - abs(v2)), MAX_EXPONENT))
        else:
            o1 = o2 = 1.0
        u1 = kp1 * e1 - o1 * kv1 * v1
        u2 = kp2 * e2 - o2 * kv2 * v2
        d = q2 - q1
        m12, sd = COUPLING * cos(d), COUPLING * sin(d)
        r1 = u1 + sd * v2 * v2 - b1 * v1  # u − h − B q̇
        r2 = u2 - sd * v1 * v1 - b2 * v2
        det = a * b - m12 * m12
        return [v1, v2, (b * r1 - m12 * r2) / det, (a * r2 - m12 * r1) / det]

    return f


def derived(s, y):
    """e, u, Ω, V and the motor torques on the grid, vectorised (what sepa::simulate returns)."""
    a, b = INERTIAS[s["mode"]]
    kp = np.array(s.get("kp", PAPER["kp"]))[:, None]
    kv = np.array(s.get("kv", PAPER["kv"]))[:, None]
    lam = np.array(s.get("lambda", PAPER["lambda"]))[:, None]
    k = np.array(s.get("k", PAPER["k"]))[:, None]
    q, v = y[:2], y[2:]
    e = np.array(s["target"])[:, None] - q
    if s.get("controller", "npd") == "npd":
        omega = 1.0 + np.exp(np.minimum(-k * (lam * np.abs(e) - np.abs(v)), MAX_EXPONENT))
    else:
        omega = np.ones_like(e)
    u = kp * e - omega * kv * v
    m12 = COUPLING * np.cos(q[1] - q[0])
    lyapunov = 0.5 * (a * v[0] ** 2 + 2 * m12 * v[0] * v[1] + b * v[1] ** 2) + 0.5 * (kp * e * e).sum(0)
    mode = s["mode"]
    if mode == "parallel":
        motors = (u[0], u[1], np.zeros_like(u[0]))
    elif mode == "redundant":
        motors = ((2 * u[0] + u[1]) / 3, (u[0] + 2 * u[1]) / 3, (u[0] - u[1]) / 3)
    else:
        shared = 0.5 * (u[0] + u[1])
        motors = (shared, shared, u[1])
    return e, u, omega, lyapunov, motors


def run(s):
    t_end, n = s.get("tEnd", 10.0), s.get("samples", 1001)
    grid = np.arange(n) * (t_end / (n - 1))
    grid[-1] = t_end
    x0 = list(s.get("q0", [0.0, math.pi / 2])) + list(s.get("qdot0", [0.0, 0.0]))
    sol = solve_ivp(
        closed_loop(s), (0.0, t_end), x0, method="RK45", t_eval=grid,
        rtol=s.get("rtol", 1e-6), atol=s.get("atol", 1e-9),
    )
    if not sol.success:
        raise RuntimeError(sol.message)
    return sol, derived(s, sol.y)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--sepa", default=os.path.join(HERE, "..", "target", "release", "sepa"))
    p.add_argument("--scenarios", default=os.path.join(HERE, "scenarios.json"))
    p.add_argument("--repeats", type=int, default=7)
    p.add_argument("--filter", default="")
    args = p.parse_args()

    named = [n for n in json.load(open(args.scenarios)) if args.filter in n["name"]]
    native = json.loads(subprocess.run(
        [args.sepa, "simulate", "-"], input=json.dumps([n["scenario"] for n in named]),
        capture_output=True, text=True, check=True).stdout)
    print(f"# scipy {scipy.__version__}, numpy {np.__version__}, python {sys.version.split()[0]}; "
          f"OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE', '-')} "
          f"OPENBLAS_L2_SIZE={os.environ.get('OPENBLAS_L2_SIZE', '-')}", file=sys.stderr)
    for n, ref in zip(named, native):
        s = n["scenario"]
        sol, _ = run(s)  # warm-up, and the trajectory to compare
        diff = float(np.max(np.abs(sol.y[:2] - np.array(ref["q"]))))
        times = []
        for _ in range(args.repeats):
            t0 = time.perf_counter()
            run(s)
            times.append(time.perf_counter() - t0)
        times.sort()
        print(json.dumps({
            "name": n["name"],
            "medianUs": times[len(times) // 2] * 1e6,
            "minUs": times[0] * 1e6,
            "nfev": int(sol.nfev),
            "nativeRhsEvals": ref["stats"]["rhsEvals"],
            "maxAbsDiffQ": diff,
        }), flush=True)


if __name__ == "__main__":
    main()
