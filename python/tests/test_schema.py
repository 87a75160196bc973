"""`sepa.schema()` is what `sepa schema` writes (SPEC §20), keys in the same order, as plain
JSON objects: the laws with their parameters, the modes, the fields, the charts, the limits."""

from __future__ import annotations

import json

import sepa


def key_orders(value, path="schema"):
    """Every object's keys in order, by path, so that two values compare in their order too."""
    if isinstance(value, dict):
        yield path, list(value)
        for k, v in value.items():
            yield from key_orders(v, f"{path}.{k}")
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from key_orders(v, f"{path}[{i}]")


def test_the_schema_is_the_clis_in_its_order(sepa_cli):
    out = sepa_cli.run("schema", value=None)
    assert out.returncode == 0, out.stderr
    want = json.loads(out.stdout)
    got = sepa.schema()
    assert got == want
    assert dict(key_orders(got)) == dict(key_orders(want))


def test_the_schema_describes_the_laws_the_package_runs():
    s = sepa.schema()
    assert list(s) == ["laws", "modes", "fields", "charts", "limits"]
    names = [law["name"] for law in s["laws"]]
    assert names == ["npd", "pd", "pid", "seraji", "armstrong", "lewis"]
    # Each law runs with its parameters at their defaults, given explicitly.
    for law in s["laws"]:
        scenario = {"mode": "serial", "target": [0.5, 1.0], "samples": 21, "controller": law["name"]}
        for p in law["parameters"]:
            if p["perJoint"]:
                scenario[p["name"]] = p["default"]
        r = sepa.simulate(scenario)
        assert r["t"].shape == (21,)
    # Lists stay lists (a description, not a series).
    kp = next(p for p in s["laws"][0]["parameters"] if p["name"] == "kp")
    assert isinstance(kp["default"], list)
