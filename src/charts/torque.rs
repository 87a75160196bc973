//! Motor torques τA, τB, τC (N·m) against time (s): one panel per motor that acts in the mode
//! ([`Mode::active_motors`]; motor C is passive in the parallel mode), one curve per step
//! (paper Figs. 5–6, 9–11, 14–15).

use super::layout::{Layout, Panel};
use super::style::{self, Axes, Scratch, Sizes};
use super::{ChartError, Options};
use crate::experiment::{ExperimentResult, Run};
use crate::robot::Mode;
use plotters::coord::Shift;
use plotters::prelude::*;

/// One of the three motors.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Motor {
    /// Motor A.
    A,
    /// Motor B.
    B,
    /// Motor C.
    C,
}

impl Motor {
    /// A, B, C.
    pub const ALL: [Motor; 3] = [Motor::A, Motor::B, Motor::C];

    /// "A", "B" or "C".
    pub fn name(self) -> &'static str {
        match self {
            Motor::A => "A",
            Motor::B => "B",
            Motor::C => "C",
        }
    }

    /// The motors that apply torque in `mode`, in A, B, C order.
    pub fn active(mode: Mode) -> Vec<Motor> {
        Motor::ALL
            .into_iter()
            .zip(mode.active_motors())
            .filter_map(|(m, on)| on.then_some(m))
            .collect()
    }

    fn series(self, run: &Run) -> &[f64] {
        let m = &run.result.motors;
        match self {
            Motor::A => &m.a,
            Motor::B => &m.b,
            Motor::C => &m.c,
        }
    }
}

/// Draws the torque chart, every active motor of the mode, and returns its panels.
///
/// # Errors
/// As [`super::draw`].
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    result: &ExperimentResult,
    options: &Options,
) -> Result<Layout, ChartError> {
    draw_motors(
        root,
        result,
        options,
        &Motor::active(result.experiment.base.mode),
    )
}

/// Draws one panel per motor in `motors` (for per-motor figures) and returns them.
///
/// # Errors
/// As [`super::draw`].
pub fn draw_motors<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    result: &ExperimentResult,
    options: &Options,
    motors: &[Motor],
) -> Result<Layout, ChartError> {
    let sizes = Sizes::new(options);
    let mode = result.experiment.base.mode;
    let note = match mode {
        Mode::Parallel => " (C passive)",
        Mode::Redundant => " (min-norm split)",
        Mode::Serial => " (τA = τB)",
    };
    let title = format!(
        "Motor torques — {} mode{note}{}",
        mode.name(),
        style::single_law_suffix(result)
    );
    let legend = style::shared_legend(result, options);
    let panels = style::frame(root, &sizes, &title, &legend, motors.len())?;
    let x = super::response::time_range(result);
    let mut scratch = Scratch::default();
    let mut layout = Layout::default();
    for (area, &motor) in panels.iter().zip(motors) {
        let y = style::padded_range(
            result
                .runs
                .iter()
                .flat_map(|r| motor.series(r).iter().copied())
                .chain([0.0]),
            0.06,
        );
        let axes = Axes {
            title: format!("motor {}", motor.name()),
            x_desc: "t (s)".into(),
            y_desc: format!("τ{} (N·m)", motor.name()),
            x: x.clone(),
            y,
        };
        let chart = style::linear_panel(area, &sizes, &axes)?;
        layout
            .panels
            .push(Panel::of(&chart).for_motor(motor.name()));
        for (index, run) in style::indexed_runs(result) {
            style::draw_curve(
                &chart,
                &sizes,
                style::zip(&run.result.t, motor.series(run)),
                style::run_stroke(run, index),
                &mut scratch,
            )?;
        }
        if result.runs.is_empty() {
            style::note(&chart, &sizes, "no runs to show")?;
        }
    }
    Ok(layout)
}
