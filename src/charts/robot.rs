//! The robot (SPEC §9, §14): the linkage of the experiment's mode drawn to scale in metres
//! with equal axis scaling — base, links AC, BD, CP, DP (in `serial` AC with BD and CP with DP
//! are clamped together: two links), joints, and the motors marked active (filled square) or
//! passive (hollow; motor C in `parallel`, [`Mode::active_motors`]). The start pose q0 is drawn
//! faint, each step's target pose dashed in its step colour, and the end-effector path P(t) of
//! every run in its step colour, with a cross where the run passes a flat configuration. The
//! flat configurations themselves are marked: the circle |P| = 2ℓ (stretched, d ≡ 0) and the
//! base point (folded, d ≡ π) — the flat rhombus in the parallel modes, the arm's boundary in
//! `serial`. **The linkage is inferred from eq. 9** ([`crate::linkage`]); the figure says so.
//!
//! When the line-up has several contenders, the focused contender's paths are drawn in full
//! and the others' are ghosts (lighter, thinner) of the same step colour, each in its
//! contender's dash ([`draw_contender`]; [`draw_focused`] focuses a law's first contender,
//! [`draw`] the first contender).
//! The figure returns its [`Layout`] (one panel), so that the page can pose the moving linkage
//! over it at the cursor time.

use super::layout::{self, Layout, Panel};
use super::style::{self, Axes, Dash, LegendItem, Scratch, Sizes, Stroke, Swatch};
use super::{ChartError, Options};
use crate::controller::Law;
use crate::experiment::ExperimentResult;
use crate::linkage::{self, Pose, LINK};
use crate::robot::Mode;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The start pose's links.
pub const START: RGBColor = RGBColor(0xbb, 0xbb, 0xbb);
/// The flat configurations: the circle |P| = 2ℓ and the base point.
pub const FLAT: RGBColor = RGBColor(0xb2, 0x22, 0x22);
/// Half the side of the square the figure must show at least (m): the workspace |P| ≤ 2ℓ and
/// a margin for the labels.
const HALF_SPAN: f64 = 2.25 * LINK;

/// The width (CSS px) of another contender's ghosted end-effector path among at most
/// [`style::MANY_RUNS`] runs (the focused contender's is [`style::WIDE`]).
const GHOST_WIDTH: f64 = 1.5;

/// Draws the robot chart with the first contender focused.
///
/// # Errors
/// As [`super::draw`].
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    result: &ExperimentResult,
    options: &Options,
) -> Result<Layout, ChartError> {
    draw_contender(root, result, options, 0)
}

/// `c` mixed with white: the ghost of a law not in focus.
fn ghost(c: RGBColor) -> RGBColor {
    let mix = |v: u8| ((u16::from(v) * 2 + 255 * 3 + 2) / 5) as u8; // 40 % colour, 60 % white
    RGBColor(mix(c.0), mix(c.1), mix(c.2))
}

/// The links of `pose` as segments: AC, BD, CP, DP, or in `serial` AC (= BD) and CP (= DP).
pub fn links(mode: Mode, pose: &Pose) -> Vec<[(f64, f64); 2]> {
    let seg = |a: [f64; 2], b: [f64; 2]| [(a[0], a[1]), (b[0], b[1])];
    match mode {
        Mode::Parallel | Mode::Redundant => vec![
            seg(pose.a, pose.c),
            seg(pose.b, pose.d),
            seg(pose.c, pose.p),
            seg(pose.d, pose.p),
        ],
        Mode::Serial => vec![seg(pose.a, pose.c), seg(pose.c, pose.p)],
    }
}

/// Draws the robot chart with the first contender of law `focus` in focus (the first contender
/// when none has that law).
///
/// # Errors
/// As [`super::draw`].
pub fn draw_focused<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    result: &ExperimentResult,
    options: &Options,
    focus: Law,
) -> Result<Layout, ChartError> {
    let index = result
        .experiment
        .study
        .lineup
        .iter()
        .position(|c| c.law == focus)
        .unwrap_or(0);
    draw_contender(root, result, options, index)
}

/// Draws the robot chart with contender number `focus` (0-based, in line-up order) in focus and
/// every other contender's paths ghosted.
///
/// # Errors
/// As [`super::draw`].
pub fn draw_contender<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    result: &ExperimentResult,
    options: &Options,
    focus: usize,
) -> Result<Layout, ChartError> {
    options.check()?;
    let sizes = Sizes::new(options);
    let mode = result.experiment.study.base.mode;
    let lineup = &result.experiment.study.lineup;
    let several = lineup.len() > 1;
    let title = format!(
        "Robot — {} mode, end-effector paths{} (linkage inferred from eq. 9)",
        mode.name(),
        style::single_law_suffix(result)
    );
    let mut legend = if options.legend {
        style::step_entries(result)
    } else {
        Vec::new()
    };
    if several && options.legend {
        // Each contender in its dash: the focused one in full, the others as ghosts.
        for (i, mut item) in style::contender_legend(result, |_| true)
            .into_iter()
            .enumerate()
        {
            if let Swatch::Line(stroke) = &mut item.swatch {
                if i != focus {
                    stroke.color = ghost(style::MUTED);
                    stroke.width = 1.5;
                }
            }
            if i == focus {
                item.label = format!("{} (focused)", item.label);
            }
            legend.push(item);
        }
    }
    let flat_label = match mode {
        Mode::Serial => "stretched/folded boundary",
        _ => "flat rhombus (d ≡ 0, π)",
    };
    legend.extend([
        LegendItem {
            swatch: Swatch::Line(Stroke {
                color: START,
                width: 3.0,
                dash: Dash::Solid,
            }),
            label: "start pose q0".into(),
        },
        LegendItem {
            swatch: Swatch::Line(Stroke {
                color: style::MUTED,
                width: 1.5,
                dash: Dash::Dashed,
            }),
            label: "target pose".into(),
        },
        LegendItem {
            swatch: Swatch::Line(Stroke {
                color: FLAT,
                width: 1.0,
                dash: Dash::Dashed,
            }),
            label: flat_label.into(),
        },
    ]);
    let panels = style::frame(root, &sizes, &title, &legend, 1)?;
    let area = &panels[0];
    let motors = mode.active_motors();
    let axes = |x: f64, y: f64| Axes {
        title: format!(
            "ℓ = {} m per link; motors ■ active, □ passive{}",
            style::number(LINK),
            if motors[2] { "" } else { " (C)" }
        ),
        x_desc: "x (m)".into(),
        y_desc: "y (m)".into(),
        x: -x..x,
        y: -y..y,
    };
    // Equal scaling: the plotting rectangle's size does not depend on the ranges, so a dry run
    // on a throw-away document gives it, and the ranges are then widened to its aspect.
    let probe = layout::dry_run(area.dim_in_pixel(), |a| {
        let chart = style::linear_panel(a, &sizes, &axes(HALF_SPAN, HALF_SPAN))?;
        Ok(Panel::of(&chart))
    })?;
    let (w, h) = (
        f64::from(probe.width.max(1)),
        f64::from(probe.height.max(1)),
    );
    let metres_per_px = (2.0 * HALF_SPAN / w).max(2.0 * HALF_SPAN / h);
    let chart = style::linear_panel(
        area,
        &sizes,
        &axes(0.5 * w * metres_per_px, 0.5 * h * metres_per_px),
    )?;
    let plot = chart.plotting_area();

    // The flat configurations.
    let ring: Vec<(f64, f64)> = (0..=180)
        .map(|i| {
            let a = f64::from(i) * std::f64::consts::TAU / 180.0;
            (2.0 * LINK * libm::cos(a), 2.0 * LINK * libm::sin(a))
        })
        .collect();
    let flat = Stroke {
        color: FLAT,
        width: 1.0,
        dash: Dash::Dashed,
    };
    style::draw_points(&chart, &sizes, &ring, flat)?;
    plot.draw(&Circle::new(
        (0.0, 0.0),
        sizes.px(7.0),
        ShapeStyle::from(&FLAT).stroke_width(sizes.stroke(1.0)),
    ))?;
    let label = |text: &str, at: (f64, f64), pos: Pos, color: &RGBColor| {
        plot.draw(&Text::new(
            text.to_string(),
            at,
            ("sans-serif", sizes.font(11.0))
                .into_font()
                .color(color)
                .pos(pos),
        ))
    };
    let stretched = match mode {
        Mode::Serial => "stretched arm, |P| = 2 m",
        _ => "stretched, |P| = 2 m",
    };
    label(
        stretched,
        (0.0, 2.0 * LINK + 0.04),
        Pos::new(HPos::Center, VPos::Bottom),
        &FLAT,
    )?;
    label(
        "folded: P at the base",
        (0.0, -0.12),
        Pos::new(HPos::Center, VPos::Top),
        &FLAT,
    )?;

    // The start pose, faint, under everything else.
    let start = linkage::pose(mode, result.experiment.study.base.q0);
    let link_style =
        |color: &RGBColor, width: f64| ShapeStyle::from(color).stroke_width(sizes.stroke(width));
    for seg in links(mode, &start) {
        plot.draw(&PathElement::new(seg, link_style(&START, 4.0)))?;
    }

    // Each step's target pose, dashed, once per step.
    let mut seen: Vec<usize> = Vec::new();
    for (index, run) in style::indexed_runs(result) {
        if seen.contains(&index) {
            continue;
        }
        seen.push(index);
        let target = linkage::pose(mode, run.scenario.target);
        let stroke = Stroke {
            color: style::step_color(index),
            width: 1.5,
            dash: Dash::Dashed,
        };
        for seg in links(mode, &target) {
            style::draw_points(&chart, &sizes, &seg, stroke)?;
        }
    }

    // The end-effector paths: ghosts first, the focused contender on top, with its crossings.
    let mut scratch = Scratch::default();
    let runs: Vec<_> = style::indexed_runs(result).collect();
    for ghosts in [true, false] {
        for &(index, run) in &runs {
            let focused = !several || run.contender_index == focus;
            if focused == ghosts {
                continue;
            }
            let color = style::step_color(index);
            // Among more than MANY_RUNS runs every path is thin, as the other charts' curves.
            let width = match (result.runs.len() > style::MANY_RUNS, focused) {
                (true, _) => style::THIN,
                (false, true) => style::WIDE,
                (false, false) => GHOST_WIDTH,
            };
            let stroke = Stroke {
                color: if focused { color } else { ghost(color) },
                width,
                dash: style::contender_dash(run.contender_index),
            };
            let p = &run.result.end_effector;
            style::draw_curve(&chart, &sizes, style::zip(&p.x, &p.y), stroke, &mut scratch)?;
            if focused {
                for (x, y) in flat_points(run) {
                    plot.draw(&Cross::new(
                        (x, y),
                        sizes.px(5.0),
                        ShapeStyle::from(&color).stroke_width(sizes.stroke(2.0)),
                    ))?;
                }
            }
        }
    }

    // Joints and motors of the start pose.
    for j in [start.c, start.d, start.p] {
        plot.draw(&Circle::new(
            (j[0], j[1]),
            sizes.px(3.5),
            style::INK.filled(),
        ))?;
    }
    let motor = |at: [f64; 2], active: bool| -> Result<(), ChartError> {
        let c = chart.backend_coord(&(at[0], at[1]));
        let r = sizes.px(6.0);
        let corners = [(c.0 - r, c.1 - r), (c.0 + r, c.1 + r)];
        let root = plot.strip_coord_spec();
        let base = root.get_base_pixel();
        let corners = corners.map(|(x, y)| (x - base.0, y - base.1));
        root.draw(&Rectangle::new(corners, WHITE.filled()))?;
        let style = if active {
            style::INK.filled()
        } else {
            link_style(&style::INK, 1.5)
        };
        root.draw(&Rectangle::new(corners, style))?;
        Ok(())
    };
    motor(start.a, motors[0] && motors[1])?;
    motor(start.c, motors[2])?;
    let off = 0.1 * LINK;
    let names: Vec<(&str, [f64; 2])> = match mode {
        Mode::Serial => vec![("A, B", start.a), ("C = D", start.c), ("P", start.p)],
        _ => vec![
            ("A, B", start.a),
            ("C", start.c),
            ("D", start.d),
            ("P", start.p),
        ],
    };
    for (name, at) in names {
        label(
            name,
            (at[0] + off, at[1] + off),
            Pos::new(HPos::Left, VPos::Bottom),
            &style::INK,
        )?;
    }
    if result.runs.is_empty() {
        style::note(&chart, &sizes, "no runs to show")?;
    }
    Ok(Layout {
        panels: vec![Panel::of(&chart)],
        ..Layout::default()
    })
}

/// Where a run passes a flat configuration: the end effector at the first sample after each
/// sign change of sin(q2 − q1) (the changes [`linkage::crossings`] counts).
pub fn flat_points(run: &crate::experiment::Run) -> Vec<(f64, f64)> {
    let r = &run.result;
    let mut out = Vec::new();
    let mut last = 0.0_f64;
    for j in 0..r.t.len() {
        let v = linkage::det_j([r.q[0][j], r.q[1][j]]);
        if v != 0.0 {
            if last * v < 0.0 {
                out.push((r.end_effector.x[j], r.end_effector.y[j]));
            }
            last = v;
        }
    }
    out
}
