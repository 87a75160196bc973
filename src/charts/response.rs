//! Joint angles q_i(t) (rad) against time (s), one panel per joint, one curve per step, each
//! step's target q_d,i(t) as a thin dashed line in the step's colour (paper Figs. 3–4, 7–8, 12–13;
//! a staircase for SPEC §11's double pulse).

use super::layout::{Layout, Panel};
use super::style::{self, Axes, Dash, LegendItem, Scratch, Sizes, Stroke, Swatch};
use super::{ChartError, Options};
use crate::experiment::ExperimentResult;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Draws the response chart and returns its panels (one per joint drawn).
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
    let d = result.experiment.study.direction;
    let title = format!(
        "Steps q_d = q0 + m·({}, {}) — {} mode{}",
        signed(d[0]),
        signed(d[1]),
        mode.name(),
        style::single_law_suffix(result)
    );
    let mut legend = style::shared_legend(result, options);
    legend.push(LegendItem {
        swatch: Swatch::Line(Stroke {
            color: style::MUTED,
            width: 1.0,
            dash: Dash::Dashed,
        }),
        label: "target q_d".into(),
    });
    let panels = style::frame(root, &sizes, &title, &legend, joints.len())?;
    let x = time_range(result);
    let mut scratch = Scratch::default();
    let mut layout = Layout::default();
    for (area, &j) in panels.iter().zip(&joints) {
        let y = style::padded_range(
            result.runs.iter().flat_map(|r| {
                r.result.q[j]
                    .iter()
                    .copied()
                    .chain(std::iter::once(r.scenario.target[j]))
            }),
            0.06,
        );
        let axes = Axes {
            title: style::joint_label(mode, j).to_string(),
            x_desc: "t (s)".into(),
            y_desc: format!("q{} (rad)", j + 1),
            x: x.clone(),
            y,
        };
        let chart = style::linear_panel(area, &sizes, &axes)?;
        layout.panels.push(Panel::of(&chart).for_joint(j));
        // Targets first, once per step, under the curves.
        let mut drawn: Vec<usize> = Vec::new();
        for (index, run) in style::indexed_runs(result) {
            if drawn.contains(&index) {
                continue;
            }
            drawn.push(index);
            let line: Vec<_> = target_path(&run.scenario, j, x.start, x.end)
                .into_iter()
                .map(|p| style::clamp_point(&chart, p))
                .collect();
            let stroke = Stroke {
                color: style::step_color(index),
                width: 1.0,
                dash: Dash::Dashed,
            };
            style::draw_points(&chart, &sizes, &line, stroke)?;
        }
        for (index, run) in style::indexed_runs(result) {
            let stroke = style::run_stroke(result, run, index);
            let (t, q) = (&run.result.t, &run.result.q[j]);
            style::draw_series(&chart, &sizes, t, q, stroke, &mut scratch)?;
        }
        if result.runs.is_empty() {
            style::note(&chart, &sizes, "no runs to show")?;
        }
    }
    Ok(layout)
}

/// The target q_d,j(t) from `t0` to `t1` as a path (s, rad): a level line for a step, a
/// staircase with a vertical edge at each of the reference's jumps (SPEC §11's double pulse).
pub fn target_path(scenario: &crate::Scenario, j: usize, t0: f64, t1: f64) -> Vec<(f64, f64)> {
    let at = |t: f64| scenario.reference_at(t)[j];
    let mut path = vec![(t0, at(t0))];
    for jump in scenario.reference.jumps() {
        if jump > t0 && jump < t1 {
            let before = path[path.len() - 1].1;
            path.push((jump, before));
            path.push((jump, at(jump)));
        }
    }
    path.push((t1, at(t1)));
    path
}

/// "+1", "−1", "0.5": a direction component.
pub(crate) fn signed(v: f64) -> String {
    if v > 0.0 {
        format!("+{}", style::number(v))
    } else if v < 0.0 {
        format!("−{}", style::number(-v))
    } else {
        "0".into()
    }
}

/// The time axis: 0 to the longest run's end (or the experiment's t_end).
pub(crate) fn time_range(result: &ExperimentResult) -> std::ops::Range<f64> {
    let end = result
        .runs
        .iter()
        .filter_map(|r| r.result.t.last().copied())
        .filter(|t| t.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    let end = if end > 0.0 {
        end
    } else {
        result.experiment.study.base.t_end
    };
    let start = result
        .runs
        .iter()
        .filter_map(|r| r.result.t.first().copied())
        .filter(|t| t.is_finite())
        .fold(0.0, f64::min);
    if end.is_finite() && end > start {
        start..end
    } else {
        0.0..1.0
    }
}

#[cfg(test)]
mod tests {
    use super::target_path;
    use crate::robot::Mode;
    use crate::scenario::{Reference, Scenario};

    #[test]
    fn a_steps_target_is_one_level_line_and_a_double_pulses_a_staircase() {
        let mut s = Scenario::new(Mode::Parallel, [0.5, 1.0]);
        s.q0 = [0.0, 2.0];
        assert_eq!(target_path(&s, 1, 0.0, 10.0), [(0.0, 1.0), (10.0, 1.0)]);
        // On for [0, 1) and [1.5, 2.5): the corners at the three jumps, back at q0 after them.
        s.reference = Reference::DoublePulse {
            width: 1.0,
            gap: 0.5,
        };
        let expected = [
            (0.0, 0.5),
            (1.0, 0.5),
            (1.0, 0.0),
            (1.5, 0.0),
            (1.5, 0.5),
            (2.5, 0.5),
            (2.5, 0.0),
            (10.0, 0.0),
        ];
        assert_eq!(target_path(&s, 0, 0.0, 10.0), expected);
        // A window that ends inside the second pulse keeps only the jumps inside it.
        assert_eq!(
            target_path(&s, 0, 0.0, 2.0),
            expected[..5]
                .iter()
                .copied()
                .chain([(2.0, 0.5)])
                .collect::<Vec<_>>()
        );
    }
}
