"""The stubs (sepa/_core.pyi) describe the installed module: mypy's stubtest finds every name
and signature, and the TypedDicts name exactly the keys of real answers."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import sepa
from sepa import _core

HERE = Path(__file__).resolve().parent
STUB = Path(_core.__file__).with_name("_core.pyi")


def test_stubtest_finds_the_stubs_consistent_with_the_module(tmp_path):
    out = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "sepa", "--allowlist", str(HERE / "stubtest-allowlist.txt")],
        cwd=tmp_path,  # the installed package, not the source tree
        capture_output=True,
        text=True,
        check=False,
    )
    assert out.returncode == 0, out.stdout + out.stderr


def typed_dicts() -> dict[str, tuple[set[str], set[str]]]:
    """Each TypedDict of the stub: (required keys, optional keys), bases included."""
    tree = ast.parse(STUB.read_text(encoding="utf-8"))
    own: dict[str, tuple[list[str], set[str], bool]] = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            total = not any(k.arg == "total" and isinstance(k.value, ast.Constant) and k.value.value is False
                            for k in node.keywords)
            keys = {n.target.id for n in node.body if isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name)}
            own[node.name] = ([b.id for b in node.bases if isinstance(b, ast.Name)], keys, total)

    def collect(name: str) -> tuple[set[str], set[str]]:
        bases, keys, total = own[name]
        required, optional = (set(keys), set()) if total else (set(), set(keys))
        for b in bases:
            if b in own:
                r, o = collect(b)
                required |= r
                optional |= o
        return required, optional

    return {name: collect(name) for name, (bases, _, _) in own.items() if "TypedDict" in bases or
            any(b in own for b in bases)}


def check(value: dict, name: str, types: dict) -> None:
    required, optional = types[name]
    keys = set(value)
    assert required <= keys, f"{name}: the answer lacks {required - keys}"
    assert keys <= required | optional, f"{name}: the stub lacks {keys - required - optional}"


def test_the_typed_dicts_name_every_key_of_the_answers():
    types = typed_dicts()
    r = sepa.simulate({
        "mode": "serial", "target": [1.0, 0.5], "samples": 101, "torqueLimit": [4, 4, 4],
        "disturbances": [{"t": 2.0, "duration": 0.2, "torque": [3.0, -2.0]}],
    })
    check(r, "SimResult", types)
    check(r["metrics"][0], "StepMetrics", types)
    check(r["motors"], "MotorSeries", types)
    check(r["torque"], "TorqueStats", types)
    assert "saturated" in r["torque"]
    check(r["torque"]["peak"], "MotorValues", types)
    check(r["stats"], "Stats", types)
    check(r["endEffector"], "EndEffector", types)
    check(r["singularity"], "Singularity", types)
    check(r["events"][0], "Event", types)
    s = sepa.sweep({"mode": "parallel", "samples": 51, "d0": {"min": 0, "max": 1, "count": 2},
                    "steps": {"min": 0.5, "max": 1, "count": 2}})
    check(s, "SweepResult", types)
    check(s["maps"][0], "SweepMap", types)
    check(s["yAxis"], "YAxis", types)
    d = sepa.design({"mode": "serial", "law": "pd", "budget": 2, "d0": {"min": 0.5, "max": 0.5, "count": 1},
                     "steps": {"min": 0.5, "max": 0.5, "count": 1}})
    check(d, "DesignResult", types)
    check(d["worst"], "Worst", types)
    check(d["verified"], "Worst", types)
    check(d["stats"], "DesignStats", types)
