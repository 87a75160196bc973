//! The Lyapunov function V(t) = ½ q̇ᵀ M(q) q̇ + ½ eᵀ Kp e of eq. 6 (J) against time (s) on a log
//! axis, one curve per step (each contender in its own dash): V never increases (paper §4),
//! and the log axis shows the decay over many decades. Values below the axis floor (12 decades
//! under the largest V; a zero step has V ≡ 0) are drawn on the floor.

use super::layout::{Layout, Panel};
use super::style::{self, Axes, Scratch, Sizes};
use super::{ChartError, Options};
use crate::experiment::ExperimentResult;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Decades shown below the largest V.
pub const DECADES: f64 = 12.0;

/// Draws the Lyapunov chart (one panel, log y; [`Options::joint`] does not apply) and returns
/// its panel.
///
/// # Errors
/// As [`super::draw`].
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    result: &ExperimentResult,
    options: &Options,
) -> Result<Layout, ChartError> {
    let sizes = Sizes::new(options);
    let mode = result.experiment.study.base.mode;
    let title = format!(
        "V(t) of eq. 6 — {} mode{}: never increases",
        mode.name(),
        style::single_law_suffix(result)
    );
    let legend = style::shared_legend(result, options);
    let panels = style::frame(root, &sizes, &title, &legend, 1)?;
    let x = super::response::time_range(result);
    let y = style::log_range(
        result
            .runs
            .iter()
            .flat_map(|r| r.result.lyapunov.iter().copied()),
        DECADES,
    );
    let axes = Axes {
        title: "V = ½ q̇ᵀM(q)q̇ + ½ eᵀKp e".into(),
        x_desc: "t (s)".into(),
        y_desc: "V (J, log scale)".into(),
        x,
        y,
    };
    let mut scratch = Scratch::default();
    let chart = style::log_panel(&panels[0], &sizes, &axes)?;
    let layout = Layout {
        panels: vec![Panel::of(&chart).log_y()],
        ..Layout::default()
    };
    for (index, run) in style::indexed_runs(result) {
        let (t, v) = (&run.result.t, &run.result.lyapunov);
        let stroke = style::run_stroke(result, run, index);
        style::draw_series(&chart, &sizes, t, v, stroke, &mut scratch)?;
    }
    if result.runs.is_empty() {
        style::note(&chart, &sizes, "no runs to show")?;
    } else if result
        .runs
        .iter()
        .all(|r| r.result.lyapunov.iter().all(|&v| v <= 0.0))
    {
        style::note(
            &chart,
            &sizes,
            "V ≡ 0: every run starts at rest on its target",
        )?;
    }
    Ok(layout)
}
