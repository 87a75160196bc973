"""`sepa.sweep` and `sepa.design` answer what `sepa sweep` and `sepa design` answer, bit for bit,
with the maps' flat row-major arrays as NumPy arrays (`settlingTime` NaN where the CLI writes
null)."""

from __future__ import annotations

import numpy as np
import sepa
from same import assert_same

# 1 s is too short for the larger steps to settle: the map has unsettled (null) cells.
SWEEP = {
    "mode": "parallel", "controllers": ["pd", "npd"], "tEnd": 1.5, "samples": 61,
    "d0": {"min": -1, "max": 1, "count": 3}, "steps": {"min": 0.2, "max": 1.5, "count": 4},
}


def test_sweep_equals_the_cli_bit_for_bit(sepa_cli):
    got = sepa.sweep(SWEEP)
    want = sepa_cli.answer("sweep", "-", value=SWEEP)
    assert_same(got, want, nan_is_null=frozenset({"settlingTime"}))
    settling = [t for m in want["maps"] for t in m["settlingTime"]]
    assert None in settling and any(t is not None for t in settling), "both kinds of cell"


def test_sweep_maps_are_row_major_one_row_per_step():
    got = sepa.sweep(SWEEP)
    rows, columns = len(got["steps"]), len(got["d0"])
    for m in got["maps"]:
        for key in ("overshootPct", "settlingTime", "peakTorque", "extraCrossings"):
            assert m[key].shape == (rows * columns,), key
        assert m["extraCrossings"].dtype == np.int64
    # Cell (step i, d0 j) is at i · len(d0) + j: the same cell computed alone.
    i, j = 2, 1
    one = dict(SWEEP, controllers=["npd"], d0={"min": got["d0"][j], "max": got["d0"][j], "count": 1},
               steps={"min": got["steps"][i], "max": got["steps"][i], "count": 1})
    alone = sepa.sweep(one)["maps"][0]
    npd = got["maps"][1]
    assert npd["controller"] == "npd"
    assert alone["peakTorque"][0] == npd["peakTorque"][i * columns + j]
    assert alone["overshootPct"][0] == npd["overshootPct"][i * columns + j]


def test_design_equals_the_cli_bit_for_bit(sepa_cli):
    spec = {
        "mode": "serial", "law": "pd", "budget": 12, "seed": 3,
        "free": {"kp": {"min": 2, "max": 40}, "kv": {"min": 1, "max": 20, "tied": False}},
        "d0": {"min": -1, "max": 1, "count": 2}, "steps": {"min": 0.5, "max": 1, "count": 2},
        "conditions": {"samples": 101},
    }
    got = sepa.design(spec)
    assert_same(got, sepa_cli.answer("design", "-", value=spec))
    assert got["history"].shape == (got["stats"]["evaluations"],)
    assert got["gains"]["kv"].shape == (2,)
