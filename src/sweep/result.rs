//! What a sweep returns: one [`SweepMap`] per contender in a [`SweepResult`], or a
//! [`SweepError`] naming the failing cell.

use crate::controller::Law;
use crate::integrator::{IntegrationError, Stats};
use crate::robot::Mode;
use crate::scenario::ScenarioError;
use serde::Serialize;
use thiserror::Error;

use super::YAxis;

/// The uniformity map of one law. Every array is row-major with one row per step magnitude and
/// one column per d0: the cell (step i, d0 j) is at `i · d0.len() + j`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SweepMap {
    /// The control law.
    pub controller: Law,
    /// Worst overshoot of the two joints (%).
    pub overshoot_pct: Vec<f64>,
    /// Later settling time of the two joints (s); `None` (JSON `null`) where a joint has not
    /// settled by `tEnd`.
    pub settling_time: Vec<Option<f64>>,
    /// Largest |τ| of any motor over the run (N·m).
    pub peak_torque: Vec<f64>,
    /// Flat-rhombus crossings the move did not need, `crossings − pathCrossings` of the cell's
    /// run (see the module doc).
    pub extra_crossings: Vec<i64>,
    /// Integrator work summed over the cells.
    pub stats: Stats,
    /// The contender's name (its label, or the law's name).
    pub contender: String,
}

impl SweepMap {
    /// The largest overshoot over the map (%).
    pub fn worst_overshoot_pct(&self) -> f64 {
        self.overshoot_pct.iter().copied().fold(0.0, f64::max)
    }

    /// `settling_time` with NaN for unsettled cells, for a typed array.
    pub fn settling_time_or_nan(&self) -> Vec<f64> {
        self.settling_time
            .iter()
            .map(|t| t.unwrap_or(f64::NAN))
            .collect()
    }
}

/// What a sweep computed: the axes and one map per law, in the order asked.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SweepResult {
    /// Operating mode.
    pub mode: Mode,
    /// Step direction.
    pub direction: [f64; 2],
    /// Final time of every run (s).
    pub t_end: f64,
    /// Output points per run.
    pub samples: usize,
    /// The d0 axis (rad): the columns.
    pub d0: Vec<f64>,
    /// The step magnitude of each row (rad): the rows of a plain map, all equal to the sweep's
    /// `step` when the rows are another quantity.
    pub steps: Vec<f64>,
    /// The rows' quantity and values (for a plain map: `step` and the step magnitudes).
    pub y_axis: YAxis,
    /// One map per law.
    pub maps: Vec<SweepMap>,
}

impl SweepResult {
    /// The map of the contender named `name`, if it was computed.
    pub fn map_named(&self, name: &str) -> Option<&SweepMap> {
        self.maps.iter().find(|m| m.contender == name)
    }

    /// The (first) map of `law`, if it was computed.
    pub fn map(&self, law: Law) -> Option<&SweepMap> {
        self.maps.iter().find(|m| m.controller == law)
    }

    /// Flat index of the cell (step `i`, d0 `j`).
    pub fn index(&self, i: usize, j: usize) -> usize {
        i * self.d0.len() + j
    }
}

/// Why a sweep produced no result.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SweepError {
    /// The input was refused (CLI exit code 2).
    #[error(transparent)]
    Invalid(#[from] ScenarioError),
    /// A cell's integration failed (CLI exit code 1).
    #[error("{} cell d0 = {d0} rad, step = {step} rad{row}: integration failed: {source}", law.name())]
    Numerical {
        /// Law of the cell.
        law: Law,
        /// Its initial configuration (rad).
        d0: f64,
        /// Its step magnitude (rad).
        step: f64,
        /// The row's quantity and value when the rows are a [`YAxis`] (`, controlRate = 200`),
        /// else empty.
        row: String,
        /// What the integrator reported, with the time reached.
        source: IntegrationError,
    },
    /// A motor torque overflowed although the state stayed finite (CLI exit code 1).
    #[error("{} cell d0 = {d0} rad, step = {step} rad{row}: torque is not finite at t = {t} s", law.name())]
    NonFinite {
        /// Law of the cell.
        law: Law,
        /// Its initial configuration (rad).
        d0: f64,
        /// Its step magnitude (rad).
        step: f64,
        /// As in [`SweepError::Numerical`].
        row: String,
        /// Sample time (s).
        t: f64,
    },
    /// The progress callback asked to stop.
    #[error("sweep cancelled after {done} of {total} cells")]
    Cancelled {
        /// Cells done.
        done: usize,
        /// Cells asked for.
        total: usize,
    },
}

impl SweepError {
    /// The refusal of the input, if that is what the error is (its field path, rule, value).
    pub fn refusal(&self) -> Option<&ScenarioError> {
        match self {
            SweepError::Invalid(e) => Some(e),
            _ => None,
        }
    }
}
