"""The SEPA PD Playground's core from Python (SPEC §19).

The nonlinear PD controller of "A New Methodology for Designing PD Controllers" on the SEPA
robot, computed by the same Rust core as the `sepa` CLI and the page, through the same JSON
entry points, so every number equals the CLI's bit for bit:

- ``simulate(scenario)``: SPEC §6's result of one scenario (a dict) or a batch (a list), its
  series as NumPy arrays (``t`` (n,), ``q`` (2, n), ``motors["A"]`` (n,), ...);
- ``sweep(spec)``: the uniformity map of ``sepa sweep``, its maps as flat row-major arrays;
- ``design(spec)``: the gain design of SPEC §13, as ``sepa design`` answers it;
- ``schema()``: SPEC §20's one description of the laws and their parameters, the modes, every
  scenario field, the charts and the limits, as ``sepa schema`` writes it (plain dicts and lists);
- ``Widget(query="...")``: the playground's chart for a permalink query, in Jupyter.

Refused input raises ``InvalidInput`` (a ``ValueError``; its message names the field path
first, ``kp[1] must be > 0, got -3``, and ``path`` holds it); a run that fails numerically
raises ``NumericalError`` (a ``RuntimeError``, with ``t``, the time reached, and ``index``).
Units: rad, s, N·m; e = q_d − q. See docs/notebooks.md.
"""

import json
from typing import Any

from ._core import VERSION as __version__
from ._core import InvalidInput, NumericalError, design, schema_json, simulate, sweep
from .widget import Widget


def schema() -> dict[str, Any]:
    """SPEC §20's description: ``laws`` (name, label, equation, parameters with label, unit,
    default, rule, design bounds, per joint), ``modes``, ``fields`` (every scenario field with
    its type, default and unit), ``charts`` and ``limits``; what ``sepa schema`` writes, loaded
    as JSON (so its lists are lists, not arrays)."""
    loaded: dict[str, Any] = json.loads(schema_json())
    return loaded

__all__ = [
    "InvalidInput",
    "NumericalError",
    "Widget",
    "design",
    "schema",
    "simulate",
    "sweep",
]
