//! Gain design over the workspace (SPEC §13): the gains of one law that minimise the worst
//! settling time over a grid of the uniformity map's cells, subject to a worst overshoot bound
//! and, optionally, a peak motor torque bound.
//!
//! A cell (d0, m) is the sweep's ([`crate::sweep`]): q0 = (0, d0) at rest, target = q0 +
//! m·direction; its numbers come from the sweep's lean path ([`crate::sweep::cell_on`]) on one
//! output grid (401 samples by default, as the sweep). Angles in rad, times in s, torques in N·m.
//!
//! # The spec (JSON, camelCase, unknown fields are an error)
//! | field | default | rule |
//! |---|---|---|
//! | `mode` | — (required) | `serial`, `parallel`, `redundant` |
//! | `law` | `npd` | one of SPEC §10's laws |
//! | `free` | every parameter of the law, tied, with the bounds of [`default_bounds`] | `{name: {min, max, tied}}`, names of the law's parameters ([`law_parameters`]), `min ≤ max`, both within the scenario's rules; `tied` (default true): one value for both joints, else one per joint |
//! | `d0`, `steps` | d0 ∈ [−π, π] with 12 points, m ∈ [0.1, 2] rad with 8 ([`DESIGN_STEPS`]) | as in a sweep spec |
//! | `direction` | (+1, −1) | as in a sweep spec |
//! | `overshootPct` | 0.5 | ≥ 0 (%) |
//! | `peakTorque` | none | > 0 (N·m), the largest \|τ\| of any motor |
//! | `conditions` | `{}` | a scenario without `mode`, `controller`, `q0`, `qdot0`, `target`: the gains that are not free, friction, `tEnd`, `samples` (default 401), tolerances and every other scenario field (SPEC §11–§12), passed to each cell's scenario |
//! | `budget` | 300 | 1 to [`BUDGET_MAX`] evaluations |
//! | `seed` | 1 | an integer ≥ 0 |
//!
//! The design grid has at most [`DESIGN_CELLS_MAX`] cells. The verification grid
//! ([`Design::verification`]) is the map's grid over the design's ranges, [`VERIFY_COUNT`]
//! points per axis: d0 uniform over the design's d0 range, m = k·m_max/64 for k = 1…64 with
//! m_max the design's largest step ([`sweep::map_steps`]); for the default design that is the
//! default map grid of `sepa sweep` and the page (SPEC §15), so the verified worst is what the
//! default map shows for the designed gains. An axis of one point stays that point.
//!
//! The answer's `atBounds` lists every free value within [`AT_BOUND_RELATIVE`] (relative) of
//! its search bound: what limits the design.
//!
//! # The search ([`search`])
//! Nelder–Mead (argmin) in a normalised space: each free value is u ∈ [0, 1], mapped
//! logarithmically between its bounds (linearly when `min` is 0). The first evaluation is the
//! starting point: the law's defaults (the paper's gains, SPEC §10's parameters) clipped into the
//! bounds, so a budget of 1 returns it. Constraints follow a feasibility-first rule written as a
//! penalty: a feasible candidate (every cell settles, worst overshoot ≤ bound, peak torque ≤
//! bound) scores its worst settling time, which is < `tEnd`; an infeasible one scores
//! `tEnd·(1 + v)` with v > 0 the violation ([`objective`]), so every feasible candidate beats
//! every infeasible one. When the simplex collapses the search restarts from the best point with
//! a fresh simplex drawn from the seed, until the budget is spent. Deterministic: the same spec
//! and seed give the same answer bit for bit.

pub mod search;
// The CLI's table (native wall times; the page never calls it, so it adds nothing to its wasm).
pub mod table;

use crate::controller::{Law, ParamId};
use crate::robot::Mode;
use crate::scenario::{self, Scenario, ScenarioError};
use crate::sweep::{self, Axis, Sweep};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use thiserror::Error;

#[cfg(not(target_arch = "wasm32"))]
pub use search::design_parallel;
pub use search::{design, design_with_progress, objective};

/// Largest evaluation budget.
pub const BUDGET_MAX: usize = 2_000;
/// Default evaluation budget.
pub const DEFAULT_BUDGET: usize = 300;
/// Default overshoot bound (%).
pub const DEFAULT_OVERSHOOT_PCT: f64 = 0.5;
/// Default d0 points of the design grid.
pub const DEFAULT_D0_COUNT: usize = 12;
/// Default step-magnitude points of the design grid.
pub const DEFAULT_STEPS_COUNT: usize = 8;
/// Largest design grid (cells per evaluation).
pub const DESIGN_CELLS_MAX: usize = 1_024;
/// Points per axis of the verification grid.
pub const VERIFY_COUNT: usize = 64;
/// The design grid's default step magnitudes (rad): 0.1 to 2 with 8 points.
pub const DESIGN_STEPS: Axis = Axis {
    min: 0.1,
    max: 2.0,
    count: DEFAULT_STEPS_COUNT,
};
/// A free value this close to a search bound, relative to the bound (to the range's width when
/// the bound is 0), is at that bound.
pub const AT_BOUND_RELATIVE: f64 = 1e-6;

/// The parameters of `law` (Kp, Kv, then its own: [`Law::parameters`]), in the order of a
/// scenario: what a design may set free.
pub fn law_parameters(law: Law) -> Vec<ParamId> {
    law.parameters().collect()
}

/// The default search bounds `(min, max)` of the parameter called `name`: its
/// [`crate::controller::Parameter::bounds`] (Kp 1–100 N·m/rad, Kv 0.1–50 N·m·s/rad, …).
pub fn default_bounds(name: &str) -> Option<(f64, f64)> {
    ParamId::named(name).map(|id| id.parameter().bounds)
}

/// One free parameter: its bounds and whether both joints share one value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Free {
    /// Lower bound (the parameter's unit).
    pub min: f64,
    /// Upper bound.
    pub max: f64,
    /// One value for both joints (default true).
    #[serde(default = "yes")]
    pub tied: bool,
}

fn yes() -> bool {
    true
}

/// A design in Rust terms; build it with [`parse`] or [`Design::new`].
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    /// The grid and the conditions: `sweep.study.base` is every cell's scenario before its q0
    /// and target, its line-up the one law designed.
    pub sweep: Sweep,
    /// The law designed.
    pub law: Law,
    /// The free parameters in the order of [`law_parameters`], with their bounds.
    pub free: Vec<(ParamId, Free)>,
    /// Worst overshoot allowed (%).
    pub overshoot_pct: f64,
    /// Peak motor torque allowed (N·m), if bounded.
    pub peak_torque: Option<f64>,
    /// Objective evaluations.
    pub budget: usize,
    /// Seed of the simplex draws.
    pub seed: u64,
}

impl Design {
    /// The default design of `law` in `mode` (every documented default of the module doc).
    pub fn new(mode: Mode, law: Law) -> Self {
        let mut sweep = Sweep::new(mode);
        sweep.study.set_laws(&[law]);
        sweep.d0.count = DEFAULT_D0_COUNT;
        sweep.steps = DESIGN_STEPS;
        let free = law
            .parameters()
            .map(|id| {
                let (min, max) = id.parameter().bounds;
                (
                    id,
                    Free {
                        min,
                        max,
                        tied: true,
                    },
                )
            })
            .collect();
        Design {
            sweep,
            law,
            free,
            overshoot_pct: DEFAULT_OVERSHOOT_PCT,
            peak_torque: None,
            budget: DEFAULT_BUDGET,
            seed: 1,
        }
    }

    /// Dimensions of the search: one per tied parameter, two per untied one.
    pub fn dimensions(&self) -> usize {
        self.free
            .iter()
            .map(|(_, f)| if f.tied { 1 } else { 2 })
            .sum()
    }

    /// The verification sweep: the map's grid over the design's ranges (an axis of one point
    /// stays one point): d0 with [`VERIFY_COUNT`] points over the design's d0 range, m = k·max/64
    /// for k = 1…64 up to the design's largest step. The default design's is the default map
    /// grid ([`sweep::DEFAULT_D0`] × [`sweep::DEFAULT_STEPS`]).
    pub fn verification(&self) -> Sweep {
        let mut s = self.sweep.clone();
        if s.d0.count > 1 {
            s.d0.count = VERIFY_COUNT;
        }
        if s.steps.count > 1 {
            s.steps = sweep::map_steps(s.steps.max, VERIFY_COUNT);
        }
        s
    }

    /// Every free value of `x` (natural units, one per dimension) within [`AT_BOUND_RELATIVE`]
    /// of its search bound, in [`Design::free`]'s order (a tied value once, `joint` `None`).
    pub fn at_bounds(&self, x: &[f64]) -> Vec<AtBound> {
        let near = |v: f64, b: f64, width: f64| {
            let scale = if b == 0.0 { width } else { b.abs() };
            (v - b).abs() <= AT_BOUND_RELATIVE * scale
        };
        let mut out = Vec::new();
        let mut i = 0;
        for &(id, f) in &self.free {
            let joints: &[Option<usize>] = if f.tied { &[None] } else { &[Some(1), Some(2)] };
            for &joint in joints {
                let v = x[i];
                i += 1;
                for (bound, b) in [(Bound::Lower, f.min), (Bound::Upper, f.max)] {
                    if near(v, b, f.max - f.min) {
                        out.push(AtBound {
                            name: id.name(),
                            joint,
                            bound,
                            value: b,
                        });
                    }
                }
            }
        }
        out
    }

    /// Checks the grid, the bounds and every scenario rule at both ends of every free range.
    ///
    /// # Errors
    /// The first broken rule, naming its field (`free.kp.min`, `conditions.kp[1]`, `budget`).
    pub fn validate(&self) -> Result<(), ScenarioError> {
        let invalid = |path: String, rule: String, value: f64| ScenarioError::Invalid {
            path,
            rule,
            value: scenario::format_number(value),
        };
        self.sweep.validate().map_err(|e| {
            let p = e.path();
            if p.starts_with("d0") || p.starts_with("steps") || p.starts_with("direction") {
                e
            } else {
                e.under("conditions")
            }
        })?;
        if self.sweep.cells() > DESIGN_CELLS_MAX {
            return Err(invalid(
                "d0.count".into(),
                format!("such that d0.count · steps.count ≤ {DESIGN_CELLS_MAX}"),
                self.sweep.d0.count as f64,
            ));
        }
        if !(1..=BUDGET_MAX).contains(&self.budget) {
            return Err(invalid(
                "budget".into(),
                format!("from 1 to {BUDGET_MAX}"),
                self.budget as f64,
            ));
        }
        if !(self.overshoot_pct.is_finite() && self.overshoot_pct >= 0.0) {
            return Err(invalid(
                "overshootPct".into(),
                "≥ 0".into(),
                self.overshoot_pct,
            ));
        }
        if let Some(p) = self.peak_torque {
            if !(p.is_finite() && p > 0.0) {
                return Err(invalid("peakTorque".into(), "> 0".into(), p));
            }
        }
        if self.free.is_empty() {
            return Err(ScenarioError::Invalid {
                path: "free".into(),
                rule: "at least one parameter".into(),
                value: "{}".into(),
            });
        }
        for &(id, f) in &self.free {
            let path = |end: &str| format!("free.{}.{end}", id.name());
            for (end, v) in [("min", f.min), ("max", f.max)] {
                if !v.is_finite() || v < 0.0 {
                    return Err(invalid(path(end), "finite and ≥ 0".into(), v));
                }
            }
            if f.max < f.min {
                return Err(invalid(path("max"), format!("≥ min ({})", f.min), f.max));
            }
            for (end, v) in [("min", f.min), ("max", f.max)] {
                let mut probe = self.sweep.scenario(self.law, 0.0, 0.1);
                probe.params[id] = [v; 2];
                if let Err(ScenarioError::Invalid { rule, .. }) = probe.validate() {
                    return Err(invalid(path(end), rule, v));
                }
            }
        }
        Ok(())
    }

    /// The base scenario with the free values `x` (in [`Design::free`]'s order, one per
    /// dimension, natural units) written in.
    pub fn with_values(&self, x: &[f64]) -> Scenario {
        let mut s = self.sweep.study.base.clone();
        let mut i = 0;
        for &(id, f) in &self.free {
            if f.tied {
                s.params[id] = [x[i]; 2];
                i += 1;
            } else {
                s.params[id] = [x[i], x[i + 1]];
                i += 2;
            }
        }
        s
    }

    /// The law's gains in a scenario (`kp`, `kv`, … of [`law_parameters`]).
    pub fn gains_of(&self, s: &Scenario) -> Gains {
        Gains(self.law.parameters().map(|id| (id, s.params[id])).collect())
    }
}

/// The designed law's parameters (Kp, Kv and its own, in the registry's order), named as in a
/// scenario (JSON `{"kp": [..], "kv": [..], …}`), so the object can be merged into a scenario or
/// a contender.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Gains(pub Vec<(ParamId, [f64; 2])>);

impl Gains {
    /// The designed values of parameter `id`, if the law has it.
    pub fn get(&self, id: ParamId) -> Option<[f64; 2]> {
        self.0.iter().find(|(p, _)| *p == id).map(|&(_, v)| v)
    }
}

impl Serialize for Gains {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (id, v) in &self.0 {
            map.serialize_entry(id.name(), v)?;
        }
        map.end()
    }
}

/// Which end of a search range.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum Bound {
    /// `min`.
    Lower,
    /// `max`.
    Upper,
}

/// A designed value at one of its search bounds: the search would have gone further.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct AtBound {
    /// The parameter (`kp`, `kv`, … as in a scenario).
    pub name: &'static str,
    /// The joint (1 or 2) of an untied parameter; `None` (JSON null) for a tied one.
    pub joint: Option<usize>,
    /// Which bound.
    pub bound: Bound,
    /// The bound's value (the parameter's unit).
    pub value: f64,
}

/// Worst values over a grid's cells.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Worst {
    /// The latest settling time (s); `None` (JSON null) if a cell never settles.
    pub settling_time: Option<f64>,
    /// The largest overshoot (%).
    pub overshoot_pct: f64,
    /// The largest |τ| of any motor (N·m).
    pub peak_torque: f64,
}

/// Work done by a design.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct DesignStats {
    /// Objective evaluations (≤ budget).
    pub evaluations: usize,
    /// Cells run on the design grid.
    pub cells: usize,
    /// Cells whose run failed (each scores as infeasible).
    pub failed_cells: usize,
    /// Nelder–Mead restarts after the simplex collapsed.
    pub restarts: usize,
    /// Cells run on the verification grid.
    pub verified_cells: usize,
    /// Cells of the verification grid whose run failed (absent from the JSON when none did):
    /// the answer is then not `verifiedFeasible`.
    #[serde(skip_serializing_if = "is_zero")]
    pub verified_failed_cells: usize,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

/// The answer of a design.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct DesignResult {
    /// The law designed.
    pub law: Law,
    /// The best gains found.
    pub gains: Gains,
    /// Their worst values on the design grid.
    pub worst: Worst,
    /// Whether they meet every bound on the design grid (all cells settle too).
    pub feasible: bool,
    /// Their worst values on the verification grid ([`Design::verification`]).
    pub verified: Worst,
    /// Whether they meet every bound on the verification grid.
    pub verified_feasible: bool,
    /// Every designed value at a search bound ([`Design::at_bounds`]).
    pub at_bounds: Vec<AtBound>,
    /// The best objective so far after each evaluation (s; the worst settling time while
    /// feasible, `tEnd·(1 + violation)` before).
    pub history: Vec<f64>,
    /// Work done.
    pub stats: DesignStats,
}

/// Why a design failed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DesignError {
    /// The spec was refused.
    #[error(transparent)]
    Invalid(#[from] ScenarioError),
    /// The optimiser itself failed (not expected; its message).
    #[error("optimiser: {0}")]
    Optimiser(String),
    /// The progress callback asked to stop.
    #[error("design cancelled after {done} of {total} evaluations")]
    Cancelled {
        /// Evaluations done.
        done: usize,
        /// The budget.
        total: usize,
    },
}

impl DesignError {
    /// The refusal of the input, if that is what the error is (its field path, rule, value).
    pub fn refusal(&self) -> Option<&ScenarioError> {
        match self {
            DesignError::Invalid(e) => Some(e),
            _ => None,
        }
    }
}

/// A design spec as JSON (see the module doc's table).
#[derive(Debug, Clone, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct DesignSpec {
    /// Operating mode.
    pub mode: Mode,
    /// The law designed (default NPD).
    #[serde(default = "npd")]
    pub law: Law,
    /// Free parameters with bounds (default: every parameter of the law).
    #[serde(default)]
    pub free: Option<BTreeMap<String, Free>>,
    /// The d0 axis (default −π..π, 12 points).
    #[serde(default)]
    pub d0: Option<Axis>,
    /// The step axis (default [`DESIGN_STEPS`]: 0.1..2 rad, 8 points).
    #[serde(default)]
    pub steps: Option<Axis>,
    /// Step direction.
    #[serde(default)]
    pub direction: Option<[f64; 2]>,
    /// Overshoot bound (%).
    #[serde(default = "default_overshoot")]
    pub overshoot_pct: f64,
    /// Peak torque bound (N·m).
    #[serde(default)]
    pub peak_torque: Option<f64>,
    /// The conditions: a scenario without mode, controller, q0, qdot0, target.
    #[serde(default)]
    pub conditions: Option<serde_json::Value>,
    /// Evaluations.
    #[serde(default = "default_budget", deserialize_with = "scenario::integer")]
    pub budget: usize,
    /// Seed.
    #[serde(default = "default_seed", deserialize_with = "scenario::integer")]
    pub seed: usize,
}

fn npd() -> Law {
    Law::Npd
}
fn default_overshoot() -> f64 {
    DEFAULT_OVERSHOOT_PCT
}
fn default_budget() -> usize {
    DEFAULT_BUDGET
}
fn default_seed() -> usize {
    1
}

const SET_BY_DESIGN: [&str; 5] = ["mode", "controller", "q0", "qdot0", "target"];

/// Parses and validates a design spec from JSON (the CLI's file, the page's JS object).
///
/// # Errors
/// The first problem, with its field path:
///
/// ```
/// let v = serde_json::json!({"mode": "parallel", "free": {"kp": {"min": 5, "max": 2}}});
/// assert_eq!(
///     sepa::design::parse(v).unwrap_err().to_string(),
///     "free.kp.max must be ≥ min (5), got 2"
/// );
/// ```
pub fn parse(value: serde_json::Value) -> Result<Design, ScenarioError> {
    let shape = |path: &str, message: &str| ScenarioError::Shape {
        path: path.into(),
        message: message.into(),
    };
    if !value.is_object() {
        return Err(shape("design", "expected an object"));
    }
    let spec: DesignSpec = scenario::deserialize_with_path(value).map_err(|e| match e {
        ScenarioError::Shape { path, message } if path == "scenario" => ScenarioError::Shape {
            path: "design".into(),
            message,
        },
        other => other,
    })?;
    let mut d = Design::new(spec.mode, spec.law);
    let mut conditions = match spec.conditions {
        None => serde_json::Map::new(),
        Some(serde_json::Value::Object(m)) => m,
        Some(_) => return Err(shape("conditions", "expected an object")),
    };
    if let Some(key) = SET_BY_DESIGN.iter().find(|k| conditions.contains_key(**k)) {
        return Err(shape(
            &format!("conditions.{key}"),
            "set by the design (its mode, its law and the grid's cells), not a condition",
        ));
    }
    conditions.insert(
        "mode".into(),
        serde_json::to_value(spec.mode).unwrap_or_default(),
    );
    conditions.insert("controller".into(), spec.law.name().into());
    conditions.insert("target".into(), serde_json::json!([0.0, 0.0]));
    conditions
        .entry("samples")
        .or_insert(sweep::DEFAULT_SAMPLES.into());
    let base: Scenario = scenario::deserialize_with_path(serde_json::Value::Object(conditions))
        .map_err(|e| e.under("conditions"))?;
    d.sweep.study.base = base;
    if let Some(free) = spec.free {
        let names: Vec<&str> = spec.law.parameters().map(ParamId::name).collect();
        if let Some(bad) = free.keys().find(|k| !names.contains(&k.as_str())) {
            return Err(shape(
                &format!("free.{bad}"),
                &format!(
                    "not a parameter of {}; expected one of {}",
                    spec.law.name(),
                    names.join(", ")
                ),
            ));
        }
        d.free = spec
            .law
            .parameters()
            .filter_map(|id| free.get(id.name()).map(|f| (id, *f)))
            .collect();
    }
    if let Some(a) = spec.d0 {
        d.sweep.d0 = a;
    }
    if let Some(a) = spec.steps {
        d.sweep.steps = a;
    }
    if let Some(dir) = spec.direction {
        d.sweep.study.direction = dir;
    }
    d.overshoot_pct = spec.overshoot_pct;
    d.peak_torque = spec.peak_torque;
    d.budget = spec.budget;
    d.seed = spec.seed as u64;
    d.validate()?;
    Ok(d)
}

/// [`parse`] then [`design`]: the one path from JSON to an answer for the CLI and the facade.
///
/// # Errors
/// [`DesignError::Invalid`] for a refused spec, otherwise as [`design`].
pub fn run_json(value: serde_json::Value) -> Result<DesignResult, DesignError> {
    design(&parse(value)?)
}
