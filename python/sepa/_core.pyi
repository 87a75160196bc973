# Types of the extension sepa._core, which `sepa` re-exports (python/sepa/__init__.py). The
# answers are the CLI's JSON as dicts (keys in the JSON's order, camelCase as in SPEC §6 and §13)
# with their numeric arrays as NumPy arrays; more keys may appear, none is renamed. The
# TypedDicts exist for type checkers only (`if TYPE_CHECKING: from sepa._core import SimResult`).
from collections.abc import Mapping, Sequence
from typing import Any, Final, Literal, TypedDict, overload, type_check_only

import numpy as np
from numpy.typing import NDArray

VERSION: Final[str]
ELEMENT_PATH: Final[str]

__all__ = [
    "ELEMENT_PATH",
    "InvalidInput",
    "NumericalError",
    "VERSION",
    "design",
    "element_module",
    "schema_json",
    "simulate",
    "sweep",
]

_Floats = NDArray[np.float64]
_Ints = NDArray[np.int64]
_Scenario = Mapping[str, Any]

class InvalidInput(ValueError):
    """Input the core refuses; the message names the field path first, `path` holds it."""

    path: str

class NumericalError(RuntimeError):
    """A run that failed numerically; `t` is the time reached (s), `index` the batch position."""

    t: float
    index: int | None

@type_check_only
class StepMetrics(TypedDict):
    overshootPct: float
    peakTime: float
    riseTime: float | None
    settlingTime: float | None

@type_check_only
class MotorSeries(TypedDict):
    A: _Floats
    B: _Floats
    C: _Floats

@type_check_only
class MotorValues(TypedDict):
    A: float
    B: float
    C: float

@type_check_only
class _TorqueStats(TypedDict):
    peak: MotorValues
    effort: float

@type_check_only
class TorqueStats(_TorqueStats, total=False):
    # Only with a `torqueLimit`: per motor, the fraction of the run at its limit.
    saturated: MotorValues

@type_check_only
class Stats(TypedDict):
    rhsEvals: int
    acceptedSteps: int
    rejectedSteps: int

@type_check_only
class EndEffector(TypedDict):
    x: _Floats
    y: _Floats

@type_check_only
class Singularity(TypedDict):
    min: float
    tMin: float
    crossings: int
    pathCrossings: int

@type_check_only
class Event(TypedDict):
    t: float
    what: list[Literal["reference", "disturbance"]]
    peakError: _Floats  # (2,)
    recoveryTime: _Floats  # (2,), NaN where the joint has not recovered

@type_check_only
class SimResult(TypedDict):
    """SPEC §6's result; per-joint series are (2, n) arrays, row 0 joint 1."""

    t: _Floats  # (n,)
    q: _Floats  # (2, n)
    qdot: _Floats  # (2, n)
    e: _Floats  # (2, n)
    u: _Floats  # (2, n)
    omega: _Floats  # (2, n)
    lyapunov: _Floats  # (n,)
    motors: MotorSeries  # each (n,)
    metrics: list[StepMetrics | None]  # per joint; None for a zero step
    torque: TorqueStats
    stats: Stats
    endEffector: EndEffector
    singularity: Singularity
    events: list[Event]

@type_check_only
class SweepMap(TypedDict):
    """One law's map; every array is row-major, cell (step i, d0 j) at i · len(d0) + j."""

    controller: str
    overshootPct: _Floats
    settlingTime: _Floats  # NaN where the cell has not settled by tEnd
    peakTorque: _Floats
    extraCrossings: _Ints
    stats: Stats
    contender: str

@type_check_only
class YAxis(TypedDict):
    quantity: Literal["step", "controlRate", "encoder", "torqueLimit"]
    values: _Floats

@type_check_only
class SweepResult(TypedDict):
    mode: Literal["parallel", "redundant", "serial"]
    direction: _Floats  # (2,)
    tEnd: float
    samples: int
    d0: _Floats  # the columns
    steps: _Floats  # the rows' step magnitudes
    yAxis: YAxis
    maps: list[SweepMap]

@type_check_only
class Worst(TypedDict):
    settlingTime: float | None  # None if a cell never settles
    overshootPct: float
    peakTorque: float

@type_check_only
class DesignStats(TypedDict):
    evaluations: int
    cells: int
    failedCells: int
    restarts: int
    verifiedCells: int

@type_check_only
class AtBound(TypedDict):
    name: str  # the parameter, as in a scenario (kp)
    joint: int | None  # 1 or 2 for an untied parameter, None for a tied one
    bound: str  # "lower" or "upper"
    value: float  # the bound

@type_check_only
class DesignResult(TypedDict):
    law: str
    gains: dict[str, _Floats]  # the law's parameters, each (2,), as in a scenario
    worst: Worst
    feasible: bool
    verified: Worst
    verifiedFeasible: bool
    atBounds: list[AtBound]  # every value within 1e-6 (relative) of its search bound
    history: _Floats  # best objective after each evaluation
    stats: DesignStats

@overload
def simulate(scenario: _Scenario) -> SimResult:
    """SPEC §6: one scenario (a dict) → its result, as `sepa simulate` computes it."""

@overload
def simulate(scenario: Sequence[_Scenario]) -> list[SimResult]:
    """A batch (a list of scenarios) → the results in order."""

def sweep(spec: Mapping[str, Any]) -> SweepResult:
    """The uniformity map of a sweep spec, as `sepa sweep` computes it."""

def design(spec: Mapping[str, Any]) -> DesignResult:
    """SPEC §13's gain design of a spec, as `sepa design` answers it."""

def schema_json() -> str:
    """SPEC §20's description as the JSON `sepa schema` writes (`sepa.schema()` loads it)."""

def element_module() -> str | None:
    """The bundled element module's text, or None if the extension was built without it."""
