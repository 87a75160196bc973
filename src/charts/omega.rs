//! The damping modulation Ω_i(t) = 1 + exp(−k_i ψ_i) of eq. 4 (dimensionless) against time (s)
//! on a log axis, one panel per joint, one curve per step. Only NPD runs: PD has Ω ≡ 1. Ω = 2 is
//! marked: below it the state is inside the desirable region (ψ_i > 0), above it outside, where
//! the damping grows exponentially.

use super::layout::{Layout, Panel};
use super::style::{self, Axes, Dash, LegendItem, Scratch, Sizes, Stroke, Swatch};
use super::{ChartError, Options};
use crate::controller::Law;
use crate::experiment::ExperimentResult;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Draws the Ω chart and returns its panels (one per joint drawn, log y).
///
/// # Errors
/// As [`super::draw`].
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    result: &ExperimentResult,
    options: &Options,
) -> Result<Layout, ChartError> {
    let sizes = Sizes::new(options);
    let joints = options.joints()?;
    let mode = result.experiment.study.base.mode;
    let has_npd = result.runs.iter().any(|r| r.law == Law::Npd);
    let title = format!("Ω(t) of eq. 4 — {} mode, NPD runs only", mode.name());
    let npd = || style::indexed_runs(result).filter(|(_, r)| r.law == Law::Npd);
    // The steps, and the NPD contenders' dashes when the line-up has several contenders.
    let mut legend: Vec<LegendItem> = if options.legend {
        let mut items = style::step_entries(result);
        items.extend(style::contender_legend(result, |c| c.law == Law::Npd));
        items
    } else {
        Vec::new()
    };
    legend.push(LegendItem {
        swatch: Swatch::Line(Stroke {
            color: style::MUTED,
            width: 1.0,
            dash: Dash::Dashed,
        }),
        label: "Ω = 2: on the switching line".into(),
    });
    let panels = style::frame(root, &sizes, &title, &legend, joints.len())?;
    let x = super::response::time_range(result);
    let mut scratch = Scratch::default();
    let mut layout = Layout::default();
    for (area, &j) in panels.iter().zip(&joints) {
        let values = npd().flat_map(|(_, r)| r.result.omega[j].iter().copied());
        let y = if has_npd {
            let r = style::log_range(values.chain([1.0, 2.0]), 300.0);
            1.0_f64.min(r.start)..r.end
        } else {
            0.5..4.0
        };
        let axes = Axes {
            title: format!("Ω{} (joint {})", j + 1, j + 1),
            x_desc: "t (s)".into(),
            y_desc: format!("Ω{} (log scale)", j + 1),
            x: x.clone(),
            y,
        };
        let chart = style::log_panel(area, &sizes, &axes)?;
        layout.panels.push(Panel::of(&chart).for_joint(j).log_y());
        let two = Stroke {
            color: style::MUTED,
            width: 1.0,
            dash: Dash::Dashed,
        };
        style::draw_points(&chart, &sizes, &[(x.start, 2.0), (x.end, 2.0)], two)?;
        for (index, run) in npd() {
            let stroke = style::run_stroke(result, run, index);
            let (t, omega) = (&run.result.t, &run.result.omega[j]);
            style::draw_series(&chart, &sizes, t, omega, stroke, &mut scratch)?;
        }
        if !has_npd {
            style::note(&chart, &sizes, "no NPD runs: PD has Ω ≡ 1")?;
        }
    }
    Ok(layout)
}
