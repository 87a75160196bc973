"""`sepa.simulate` computes what `sepa simulate` computes, bit for bit, in SPEC §6's shape with
NumPy arrays: every mode, every law, the inputs of §11, the sampled controller of §12, a batch."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sepa
from same import assert_same

# Short grids keep the debug CLI quick; each scenario still runs its whole integration.
SCENARIOS = {
    "parallel-npd": {"mode": "parallel", "target": [1.0, 0.5], "samples": 201},
    "redundant-npd": {"mode": "redundant", "target": [1.0, 0.57], "samples": 201},
    "serial-pd": {"mode": "serial", "controller": "pd", "target": [-0.4, 2.0], "samples": 101},
    "serial-kick-tight": {
        "mode": "serial", "target": [0.3, 1.2], "qdot0": [2, -3], "friction": [0.3, 0.1],
        "rtol": 1e-10, "atol": 1e-12, "samples": 257, "tEnd": 7.5,
    },
    "parallel-pid": {"mode": "parallel", "controller": "pid", "target": [0.8, 1.9], "samples": 151},
    "redundant-seraji": {"mode": "redundant", "controller": "seraji", "target": [0.5, 2.0], "samples": 151},
    "serial-armstrong": {"mode": "serial", "controller": "armstrong", "target": [1.0, 0.5], "samples": 151},
    "parallel-lewis": {"mode": "parallel", "controller": "lewis", "target": [-0.5, 1.0], "samples": 151},
    "inputs": {
        "mode": "serial", "target": [1.0, 0.5], "samples": 301, "tEnd": 6,
        "reference": {"kind": "doublePulse", "width": 1.5, "gap": 0.5},
        # The last pulse ends 0.1 s before tEnd: no time to recover (a null recoveryTime).
        "disturbances": [
            {"t": 4.0, "duration": 0.2, "torque": [3.0, -2.0]},
            {"t": 5.7, "duration": 0.2, "torque": [6.0, 6.0]},
        ],
        "load": [0.5, 0.0],
    },
    "sampled": {
        "mode": "redundant", "target": [1.0, 0.57], "samples": 201,
        "controlRate": 200, "delay": 1, "encoder": 4096, "velocityFilterHz": 40,
        "torqueLimit": [2.5, 2.5, 2.5],
    },
}


# An event's recoveryTime is NaN where the JSON has null (a joint not back in its band).
NULLS = frozenset({"recoveryTime"})


@pytest.mark.parametrize("name", list(SCENARIOS))
def test_simulate_equals_the_cli_bit_for_bit(name, sepa_cli):
    scenario = SCENARIOS[name]
    want = sepa_cli.answer("simulate", "-", value=scenario)
    assert_same(sepa.simulate(scenario), want, nan_is_null=NULLS)
    if name == "inputs":
        times = [t for e in want["events"] for t in e["recoveryTime"]]
        assert None in times and any(t is not None for t in times), "both kinds of event"


def test_a_batch_equals_the_cli_bit_for_bit_in_order(sepa_cli):
    batch = [SCENARIOS["sampled"], SCENARIOS["inputs"], SCENARIOS["serial-pd"]]
    got = sepa.simulate(batch)
    assert isinstance(got, list) and len(got) == 3
    assert_same(got, sepa_cli.answer("simulate", "-", value=batch), nan_is_null=NULLS)


def test_the_series_have_spec_shapes_joint_first():
    n = 201
    r = sepa.simulate(SCENARIOS["parallel-npd"])
    assert r["t"].shape == (n,) and r["t"][0] == 0.0 and r["t"][-1] == 10.0
    for key in ("q", "qdot", "e", "u", "omega"):
        assert r[key].shape == (2, n) and r[key].dtype == np.float64, key
    assert r["lyapunov"].shape == (n,)
    assert sorted(r["motors"]) == ["A", "B", "C"] and all(m.shape == (n,) for m in r["motors"].values())
    # Row i is joint i + 1: e = q_d − q row by row, and q starts at q0 = (0, π/2).
    target = np.array(SCENARIOS["parallel-npd"]["target"])[:, None]
    assert np.array_equal(r["e"], target - r["q"])
    assert (r["q"][0, 0], r["q"][1, 0]) == (0.0, math.pi / 2)
    assert len(r["metrics"]) == 2 and set(r["metrics"][0]) == {"overshootPct", "peakTime", "riseTime", "settlingTime"}
    assert isinstance(r["stats"]["rhsEvals"], int)


def test_numpy_arrays_and_tuples_are_the_same_input_as_lists():
    plain = {"mode": "serial", "target": [0.7, -0.2], "kp": [12, 7.5], "samples": 51}
    given = {
        "mode": "serial",
        "target": np.array([0.7, -0.2]),
        "kp": (np.int64(12), np.float64(7.5)),
        "samples": np.int32(51),
    }
    assert_same(sepa.simulate(given), to_json_like(sepa.simulate(plain)))


def test_results_are_fresh_arrays_the_caller_owns():
    r = sepa.simulate(SCENARIOS["serial-pd"])
    before = r["q"].copy()
    r["q"][0, 0] = 99.0  # writable, and not shared with a later call
    again = sepa.simulate(SCENARIOS["serial-pd"])
    assert np.array_equal(again["q"], before)


def to_json_like(value):
    """A result with its arrays as nested lists, as `json.loads` would read it."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, dict):
        return {k: to_json_like(v) for k, v in value.items()}
    if isinstance(value, list):
        return [to_json_like(v) for v in value]
    return value
