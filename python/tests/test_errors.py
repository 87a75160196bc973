"""Refused input raises `sepa.InvalidInput` (a ValueError) with the CLI's message, field path
first, and the path alone in `.path`; a run that fails numerically raises
`sepa.NumericalError` (a RuntimeError, not a ValueError) with the CLI's message, the time
reached and the batch position."""

from __future__ import annotations

import re

import pytest
import sepa

GOOD = {"mode": "serial", "target": [0.5, 1.0], "samples": 51}

REFUSED = {
    "batch-kp": ([GOOD, dict(GOOD, kp=[-3, 9])], "[1].kp[0]"),
    "tEnd": (dict(GOOD, tEnd=0), "tEnd"),
    "unknown-field": (dict(GOOD, bogus=1), "bogus"),
    "batch-mode": ([GOOD, dict(GOOD, mode="x")], "[1].mode"),
    "no-target": ({"mode": "serial"}, "scenario"),
    "samples": (dict(GOOD, samples=1), "samples"),
    "reference": (dict(GOOD, reference={"kind": "doublePulse", "width": -1, "gap": 0}), "reference.width"),
    "rtol": (dict(GOOD, rtol=1e-20), "rtol"),
}

# Large gains and a velocity kick: Ω grows like exp(k|q̇|) and the step size underflows.
FAILING = {
    "mode": "redundant", "target": [1.0, 0.57], "k": [1e4, 1e4], "kv": [1e4, 1e4],
    "qdot0": [-100, 60], "tEnd": 5, "rtol": 1e-9, "atol": 1e-11,
}


@pytest.mark.parametrize("name", list(REFUSED))
def test_refused_input_raises_value_error_with_the_cli_message(name, sepa_cli):
    value, path = REFUSED[name]
    code, line = sepa_cli.failure("simulate", "-", value=value)
    assert code == 2
    with pytest.raises(ValueError) as caught:
        sepa.simulate(value)
    assert isinstance(caught.value, sepa.InvalidInput)
    assert str(caught.value) == line
    assert caught.value.path == path and line.startswith(path)


def test_a_numerical_failure_raises_runtime_error_with_the_time_reached(sepa_cli):
    code, line = sepa_cli.failure("simulate", "-", value=FAILING)
    assert code == 1
    with pytest.raises(RuntimeError) as caught:
        sepa.simulate(FAILING)
    e = caught.value
    assert isinstance(e, sepa.NumericalError) and not isinstance(e, ValueError)
    assert str(e) == line
    # The message prints the time reached; `t` is the same number, unrounded.
    shown = float(re.search(r"at t = (\S+) s", line).group(1))
    assert e.t == pytest.approx(shown, rel=1e-3) and 0 <= e.t < FAILING["tEnd"]
    assert e.index is None


def test_a_numerical_failure_in_a_batch_names_its_index(sepa_cli):
    batch = [GOOD, FAILING]
    _, line = sepa_cli.failure("simulate", "-", value=batch)
    with pytest.raises(sepa.NumericalError) as caught:
        sepa.simulate(batch)
    assert str(caught.value) == line and line.startswith("[1]: ")
    assert caught.value.index == 1


@pytest.mark.parametrize(
    ("value", "path"),
    [
        (dict(GOOD, kp=[float("nan"), 9]), "kp[0]"),
        ([GOOD, dict(GOOD, tEnd=float("inf"))], "[1].tEnd"),
        (dict(GOOD, target=[2**1100, 0]), "target[0]"),
    ],
)
def test_floats_json_cannot_hold_are_refused_with_their_path(value, path):
    # The CLI never sees these (its input is JSON text); the package refuses them in the
    # core's words rather than sending null.
    with pytest.raises(sepa.InvalidInput) as caught:
        sepa.simulate(value)
    assert caught.value.path == path
    assert str(caught.value).startswith(f"{path} must be a finite number")


@pytest.mark.parametrize(
    ("value", "where"),
    [
        (dict(GOOD, kp={9, 9}), "kp: set has no JSON form"),
        ({"mode": "serial", "target": [0, 1], 3: 1}, "scenario: keys must be strings"),
        ([GOOD, dict(GOOD, q0=[0, object()])], "[1].q0[1]: object has no JSON form"),
    ],
)
def test_objects_without_a_json_form_raise_type_error_naming_the_field(value, where):
    with pytest.raises(TypeError, match=re.escape(where)):
        sepa.simulate(value)


def test_sweep_and_design_refusals_carry_the_cli_message(sepa_cli):
    sweep = {"mode": "parallel", "kp": [9, -3]}
    _, line = sepa_cli.failure("sweep", "-", value=sweep)
    with pytest.raises(sepa.InvalidInput, match=re.escape(line)) as caught:
        sepa.sweep(sweep)
    assert str(caught.value) == line == "kp[1] must be > 0, got -3"
    design = {"mode": "parallel", "free": {"kp": {"min": 5, "max": 2}}}
    _, line = sepa_cli.failure("design", "-", value=design)
    with pytest.raises(sepa.InvalidInput) as caught:
        sepa.design(design)
    assert str(caught.value) == line and caught.value.path == "free.kp.max"
