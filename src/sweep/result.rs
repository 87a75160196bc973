//! What a sweep returns: one [`SweepMap`] per contender in a [`SweepResult`] (its failed cells
//! among them, [`FailedCell`]), or a [`SweepError`] for a refused or cancelled sweep.

use crate::controller::Law;
use crate::integrator::Stats;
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
    /// Integrator work summed over the cells that did not fail.
    pub stats: Stats,
    /// The contender's name (its label, or the law's name).
    pub contender: String,
    /// The cells whose run failed, in cell order (absent from the JSON when none did): their
    /// overshoot and peak torque are NaN (`null`), their settling time `None`, their extra
    /// crossings 0.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub failed: Vec<FailedCell>,
}

/// A cell whose run failed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FailedCell {
    /// Its flat index (row-major, as the map's arrays).
    pub index: usize,
    /// What failed, with the time reached (`integration failed: step limit of 50 reached at
    /// t = 0.61 s`).
    pub message: String,
}

impl SweepMap {
    /// The largest overshoot over the map (%), failed cells left out.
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
