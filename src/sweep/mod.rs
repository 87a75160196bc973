//! The uniformity map: the worst overshoot, the settling time and the peak motor torque of a step
//! response over the whole workspace and a range of step magnitudes, per contender (PD and NPD
//! by default) — or, with a [`YAxis`], over the workspace and a range of control rates, encoder
//! resolutions or torque limits at one step magnitude (from which rate down does the paper's
//! claim stop holding?).
//!
//! M(q) depends on q only through d = q2 − q1, so a configuration is one number d0 and q1 = 0
//! costs no generality: the cell (d0, m) is the scenario with q0 = (0, d0), q̇0 = 0 and
//! target = q0 + m·direction, under the sweep's mode, law, gains and numerics. Angles in rad,
//! times in s, torques in N·m; e = q_d − q.
//!
//! # Per cell
//! Over the joints whose step s_i = target_i − q0_i is non-zero (SPEC §5 metrics on the output
//! grid):
//! - `overshootPct`: the larger of the two joints' overshoots (%);
//! - `settlingTime`: the later of the two joints' settling times (s), `null` if either joint has
//!   not settled at `tEnd`;
//! - `peakTorque`: the largest |τ| of any motor A, B, C over the run (N·m);
//! - `extraCrossings`: the run's flat-rhombus crossings that its path did not need,
//!   `crossings − pathCrossings` of [`crate::linkage::Singularity`] (the linkage inferred from
//!   eq. 9; one run per cell, so "worst over the joints" is that run's): > 0 where the response
//!   (overshoot) carried the linkage through d ≡ 0 or π mod 2π, < 0 where a needed crossing was
//!   not made by `tEnd`. The lean path counts them from [`crate::linkage::det_j_sign`], a
//!   multiply and a rounding per sample (no `sincos`) that gives the same count as the single
//!   run's det J.
//!
//! # The lean path and what the coarse grid costs
//! A cell integrates the same [`ClosedLoop`] with the same [`integrate`] as [`crate::simulate`],
//! so at the same `samples` its values equal those of `simulate` exactly; it only skips the
//! series it does not need (no allocation per sample; one time grid per sweep). The default
//! output grid is [`DEFAULT_SAMPLES`] = 401 points over `tEnd` = 10 s, Δt = 25 ms, instead of
//! `simulate`'s 1001. The integration itself is unchanged (dense output), so the grid only
//! limits where the response is *looked at*:
//! - the overshoot is a maximum taken on the grid, so it can miss the true peak by at most
//!   ½·|q̈|·(Δt/2)² ≈ (ω·Δt)²/8 of the overshoot itself (ω the loop's natural frequency, ≈ 2.3
//!   rad/s with the paper's gains: about 0.2 % of the overshoot value, never of the step);
//! - the settling time is reported at the first grid point of the final settled stretch, so it
//!   is late by less than Δt;
//! - the peak torque of a step from rest is at t = 0 (Kp·e with q̇ = 0, and for NPD Ω·Kv·q̇ stays
//!   smaller), which is always a grid point.
//!
//! Measured against 2001 samples over the default 64 × 64 grids (parallel and serial, PD and
//! NPD): overshoot within 0.009 percentage points (≤ 0.1 % of its value), settling times late by
//! at most 0.02 s, peak torques identical. The cost of a cell is about 500–600 right-hand-side
//! evaluations plus one controller evaluation per sample, so samples matter: natively a 64 × 64
//! map takes ~0.15–0.2 s at 401 samples and ~0.38 s at 2001.
//!
//! # Caps
//! | field | rule |
//! |---|---|
//! | `d0` | `min ≤ max` within ±2π rad (one period each way) |
//! | `steps` | `0 < min ≤ max ≤ 2π` rad |
//! | `count` (each axis) | ≥ 1, and `min < max` when ≥ 2 (count 1 gives `min`) |
//! | cells | `d0.count · steps.count ≤` [`CELLS_MAX`] (= 128 × 128) per law |
//! | `samples` | 2 to [`SAMPLES_MAX`] |
//! | `tEnd` | ≤ [`T_END_MAX`] s |
//! | `direction` | each within ±10, not both zero |
//! | `rows` (optional) | `stride ≥ 1`, `start < stride` and `start <` the number of rows |
//! | `yAxis` (optional) | see [`YAxis`]: replaces `steps`, the step is then `step` (default 1 rad, `0 < step ≤ 2π`) |
//! | `maxSteps` (optional) | 1 to [`scenario::MAX_STEPS`] (the default): each cell's cap on attempted integrator steps |
//!
//! and every rule of a scenario (gains, tolerances); the line-up ([`crate::study`]) is 1 to 6
//! contenders, each a law with its own gains ([`crate::contender`]; a spec's legacy
//! `controllers`, 1 to 6 of the laws each once, is read as one contender per law). So an accepted sweep does at most 6 · 16384 bounded runs. Laws other
//! than NPD and PD take the piecewise path of [`crate::segments`] (PID's six states, Armstrong's
//! located switches), with the same reductions.
//!
//! # A failed cell
//! A cell whose run fails (the integrator's step cap, a step size that underflows, a torque
//! that overflows) is recorded as failed and the sweep goes on: its map lists it in
//! [`SweepMap::failed`] with the message of its failure, its overshoot and peak torque are NaN
//! (JSON `null`), its settling time `None` and its extra crossings 0. `maxSteps` lowers the
//! cap of every cell, so a map can be bounded in work (and a failing cell made on purpose).
//!
//! # A subset of the rows
//! With `rows: {start, stride}` only the rows (step magnitudes) i = start, start + stride, … are
//! computed, and the result's `steps` and maps hold those rows alone, in order. Each cell is
//! computed exactly as in the full sweep, so the subsets `start = 0 … stride − 1`, interleaved
//! back (row r of subset `start` is row start + r·stride), are the full sweep bit for bit: the
//! page splits a map across workers this way.

use crate::controller::Law;
use crate::integrator::{integrate_while, IntegrationError, Stats};
use crate::linkage;
use crate::metrics::{self, Response};
use crate::robot::Mode;
use crate::scenario::{self, Scenario, ScenarioError};
use crate::simulation::ClosedLoop;
use crate::study::Study;
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};
use thiserror::Error;

/// Largest number of cells (`d0.count · steps.count`) of one map.
pub const CELLS_MAX: usize = 16_384;
/// Largest `samples` of a sweep: the cost per cell grows with the grid.
pub const SAMPLES_MAX: usize = 2_001;
/// Largest `tEnd` of a sweep (s).
pub const T_END_MAX: f64 = 100.0;
/// Default output points per cell: Δt = 25 ms over the default 10 s (see the module doc).
pub const DEFAULT_SAMPLES: usize = 401;
/// Default number of points on each axis.
pub const DEFAULT_COUNT: usize = 64;
/// The largest step magnitude of the default map (rad).
pub const DEFAULT_STEP_MAX: f64 = 2.0;
/// Default step magnitudes, the default map grid's rows (SPEC §15): m = k·2/64 rad for
/// k = 1…64, from 0.03125 to 2 rad (every value exact in binary).
pub const DEFAULT_STEPS: Axis = map_steps(DEFAULT_STEP_MAX, DEFAULT_COUNT);
/// Default initial configurations: d0 from −π to π.
pub const DEFAULT_D0: Axis = Axis {
    min: -PI,
    max: PI,
    count: DEFAULT_COUNT,
};

/// The rows of a map with `count` step magnitudes up to `max` (rad): m = k·max/count for
/// k = 1…count, the page's map with `Largest step` = `max` and `Resolution` = `count`.
pub const fn map_steps(max: f64, count: usize) -> Axis {
    Axis {
        min: max / count as f64,
        max,
        count,
    }
}

/// The step magnitude of a map whose rows are another quantity (rad): [`YAxis`].
pub const DEFAULT_STEP: f64 = 1.0;
/// The line-up of a spec that names none: PD, then NPD.
pub const DEFAULT_LAWS: [Law; 2] = [Law::Pd, Law::Npd];

/// The rows of a sweep to compute: i = start, start + stride, … below `steps.count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rows {
    /// The first row (step index), `< stride`.
    #[serde(deserialize_with = "scenario::integer")]
    pub start: usize,
    /// The distance between rows, ≥ 1.
    #[serde(deserialize_with = "scenario::integer")]
    pub stride: usize,
}

/// A sweep in Rust terms. Build it with [`Sweep::new`] and struct update syntax, or from JSON
/// with [`parse`]; run it with [`Sweep::run`].
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    /// Mode, gains, friction, `tEnd`, `samples` and tolerances shared by every cell (its
    /// `controller`, `q0`, `qdot0` and `target` are replaced per cell), the line-up (one map
    /// per contender) and the step direction: target = q0 + m·direction.
    pub study: Study,
    /// Initial configurations d0 = q2 − q1 (rad): the columns of a map.
    pub d0: Axis,
    /// Step magnitudes m (rad): the rows of a map (unless `y_axis` is set).
    pub steps: Axis,
    /// Another quantity for the rows (control rate, encoder, torque limit), the step then being
    /// `step`; `None`: the rows are `steps`.
    pub y_axis: Option<YAxis>,
    /// The step magnitude of every cell when `y_axis` is set (rad).
    pub step: f64,
    /// The rows to compute, `None` for all (see the module doc).
    pub rows: Option<Rows>,
}

impl Sweep {
    /// The default sweep for `mode`: paper gains, both laws (PD first), direction (+1, −1),
    /// the default map grid (SPEC §15): 64 × 64 cells over d0 ∈ [−π, π] and m = k·2/64 rad
    /// (k = 1…64), tEnd = 10 s, 401 samples.
    pub fn new(mode: Mode) -> Self {
        let base = Scenario {
            samples: DEFAULT_SAMPLES,
            ..Scenario::new(mode, [0.0, 0.0])
        };
        Sweep {
            study: Study::of_laws(base, &DEFAULT_LAWS),
            d0: DEFAULT_D0,
            steps: DEFAULT_STEPS,
            y_axis: None,
            step: DEFAULT_STEP,
            rows: None,
        }
    }

    /// The number of rows: `steps.count`, or the `y_axis` values.
    pub fn row_count(&self) -> usize {
        self.y_axis
            .as_ref()
            .map_or(self.steps.count, |a| a.values.len())
    }

    /// The row axis as computed in full: `steps` as a step axis, or `y_axis`.
    pub fn row_axis(&self) -> YAxis {
        self.y_axis.clone().unwrap_or_else(|| YAxis {
            quantity: Quantity::Step,
            values: self.steps.values(),
        })
    }

    /// The step magnitude m of row `i` (rad): `steps`'s value, or the fixed `step` (or the
    /// row's value of a step `y_axis`).
    pub fn row_step(&self, i: usize) -> f64 {
        match &self.y_axis {
            None => self.steps.value(i),
            Some(YAxis {
                quantity: Quantity::Step,
                values,
            }) => values[i],
            Some(_) => self.step,
        }
    }

    /// The scenario of cell (row `i`, `d0`) under `law`: [`Sweep::scenario`] at the row's step,
    /// with the row's quantity set.
    pub fn row_scenario(&self, law: Law, d0: f64, i: usize) -> Scenario {
        let mut s = self.scenario(law, d0, self.row_step(i));
        if let Some(a) = &self.y_axis {
            a.quantity.apply(&mut s, a.values[i]);
        }
        s
    }

    /// The step indices computed, in order: every row, or those of [`Sweep::rows`].
    pub fn row_indices(&self) -> impl Iterator<Item = usize> {
        let Rows { start, stride } = self.rows.unwrap_or(Rows {
            start: 0,
            stride: 1,
        });
        (start..self.row_count()).step_by(stride.max(1))
    }

    /// Cells per map: `d0.count` times the number of rows.
    pub fn cells(&self) -> usize {
        self.d0.count * self.row_count()
    }

    /// The scenario of one cell: q0 = (0, d0), at rest, target = q0 + m·direction.
    pub fn scenario(&self, law: Law, d0: f64, m: f64) -> Scenario {
        let q0 = [0.0, d0];
        Scenario {
            controller: law,
            q0,
            qdot0: [0.0; 2],
            target: self.study.target(q0, m),
            ..self.study.base.clone()
        }
    }

    /// Checks the grid, the caps of the module doc and every scenario rule.
    ///
    /// # Errors
    /// The first broken rule, as [`ScenarioError::Invalid`] naming the field
    /// (`d0.count`, `steps.min`, `kp[1]`, …).
    pub fn validate(&self) -> Result<(), ScenarioError> {
        let invalid = |path: &str, rule: String, value: String| ScenarioError::Invalid {
            path: path.into(),
            rule,
            value,
        };
        // Gains and tolerances; q0 and target are in range by the axis caps.
        self.study.validate(&Scenario {
            q0: [0.0; 2],
            qdot0: [0.0; 2],
            target: [0.0; 2],
            ..self.study.base.clone()
        })?;
        if self.study.direction == [0.0, 0.0] {
            return Err(invalid("direction", "non-zero".into(), "[0, 0]".into()));
        }
        self.d0.validate("d0", -TAU, TAU, false)?;
        if let Some(axis) = &self.y_axis {
            if !(self.step > 0.0 && self.step <= TAU) {
                return Err(invalid(
                    "step",
                    format!("> 0 and ≤ {TAU:.6}"),
                    scenario::format_number(self.step),
                ));
            }
            axis.validate(&self.study.base, self.d0.count)?;
        } else {
            self.steps.validate("steps", 0.0, TAU, true)?;
        }
        let cells = self.d0.count.saturating_mul(self.steps.count);
        if self.y_axis.is_none() && cells > CELLS_MAX {
            return Err(invalid(
                "steps.count",
                format!("such that d0.count · steps.count ≤ {CELLS_MAX}"),
                format!("{} (× {} = {cells})", self.steps.count, self.d0.count),
            ));
        }
        if let Some(Rows { start, stride }) = self.rows {
            if stride == 0 {
                return Err(invalid("rows.stride", "≥ 1".into(), "0".into()));
            }
            if start >= stride || start >= self.row_count() {
                let rows = match self.y_axis {
                    None => "steps.count",
                    Some(_) => "the number of yAxis.values",
                };
                return Err(invalid(
                    "rows.start",
                    format!(
                        "< rows.stride ({stride}) and < {rows} ({})",
                        self.row_count()
                    ),
                    start.to_string(),
                ));
            }
        }
        let base = &self.study.base;
        if !(1..=scenario::MAX_STEPS).contains(&base.max_steps) {
            return Err(invalid(
                "maxSteps",
                format!("an integer from 1 to {}", scenario::MAX_STEPS),
                base.max_steps.to_string(),
            ));
        }
        if !(2..=SAMPLES_MAX).contains(&base.samples) {
            return Err(invalid(
                "samples",
                format!("an integer from 2 to {SAMPLES_MAX}"),
                base.samples.to_string(),
            ));
        }
        if base.t_end > T_END_MAX {
            return Err(invalid(
                "tEnd",
                format!("≤ {T_END_MAX}"),
                scenario::format_number(base.t_end),
            ));
        }
        Ok(())
    }
}

mod axis;
mod cell;
mod result;
mod run;
mod sampled_cell;
mod spec;
mod y_axis;

pub use axis::Axis;
pub use cell::{cell, cell_on, Cell, CellError};
pub use result::{FailedCell, SweepError, SweepMap, SweepResult};
pub use spec::{parse, run_json};
pub use y_axis::{Quantity, YAxis, YAxisSpec};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_steps_are_k_times_two_over_64() {
        let v = DEFAULT_STEPS.values();
        assert_eq!(v.len(), 64);
        for (k, m) in v.iter().enumerate() {
            assert_eq!(*m, (k + 1) as f64 * 2.0 / 64.0, "row {k}");
        }
    }

    #[test]
    fn cell_scenario_starts_at_rest_at_d0() {
        let s = Sweep::new(Mode::Redundant).scenario(Law::Pd, 0.7, 0.5);
        assert_eq!(
            (s.q0, s.qdot0, s.target, s.controller),
            ([0.0, 0.7], [0.0; 2], [0.5, 0.7 - 0.5], Law::Pd)
        );
        assert_eq!(s.samples, DEFAULT_SAMPLES);
    }
}
