//! Phase planes (paper Fig. 1, Figs. 16–21; SPEC §3): per joint x = e_i (rad) against
//! y = ė_i = −q̇_i (rad/s), one trajectory per step with a marker at its start, the switching line
//! φ_i = 0, i.e. y = −λ_i x, drawn across the plot, and the desirable region between that line
//! and the e axis (sign y = −sign x, |y| ≤ λ_i|x|, where ψ_i ≥ 0) shaded.

use super::layout::{Layout, Panel};
use super::style::{self, Axes, Dash, LegendItem, Scratch, Sizes, Stroke, Swatch};
use super::{ChartError, Options};
use crate::experiment::ExperimentResult;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::ops::Range;

/// Draws the phase-plane chart and returns its panels (one per joint drawn; x is e, y is ė).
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
    let lambda = result.experiment.study.base.params[crate::controller::npd::LAMBDA];
    let title = format!(
        "Phase planes (e, ė = −q̇) — {} mode{}",
        mode.name(),
        style::single_law_suffix(result)
    );
    let mut legend = style::shared_legend(result, options);
    legend.extend([
        LegendItem {
            swatch: Swatch::Line(Stroke {
                color: style::SWITCHING_LINE,
                width: 1.5,
                dash: Dash::Solid,
            }),
            label: "switching line ė = −λe".into(),
        },
        LegendItem {
            swatch: Swatch::Patch(style::REGION, style::REGION_OPACITY * 2.0),
            label: "desirable (ψ ≥ 0)".into(),
        },
        LegendItem {
            swatch: Swatch::Marker(style::MUTED),
            label: "start".into(),
        },
    ]);
    let panels = style::frame(root, &sizes, &title, &legend, joints.len())?;
    let mut scratch = Scratch::default();
    let mut layout = Layout::default();
    for (area, &j) in panels.iter().zip(&joints) {
        let runs = &result.runs;
        let x = style::padded_range(
            runs.iter()
                .flat_map(|r| r.result.e[j].iter().copied())
                .chain([0.0]),
            0.08,
        );
        let y = style::padded_range(
            runs.iter()
                .flat_map(|r| r.result.qdot[j].iter().map(|v| -v))
                .chain([0.0]),
            0.08,
        );
        let axes = Axes {
            title: format!(
                "{}, λ{} = {} 1/s",
                style::joint_label(mode, j),
                j + 1,
                style::number(lambda[j])
            ),
            x_desc: format!("e{} (rad)", j + 1),
            y_desc: format!("ė{} (rad/s)", j + 1),
            x: x.clone(),
            y: y.clone(),
        };
        let chart = style::linear_panel(area, &sizes, &axes)?;
        layout.panels.push(Panel::of(&chart).for_joint(j));
        let plot = chart.plotting_area();
        for polygon in region(lambda[j], &x, &y) {
            plot.draw(&Polygon::new(
                polygon,
                style::REGION.mix(style::REGION_OPACITY).filled(),
            ))?;
        }
        // The axes through the origin (the e axis bounds the region).
        let axis = Stroke {
            color: style::MUTED,
            width: 1.0,
            dash: Dash::Solid,
        };
        style::draw_points(&chart, &sizes, &[(x.start, 0.0), (x.end, 0.0)], axis)?;
        style::draw_points(&chart, &sizes, &[(0.0, y.start), (0.0, y.end)], axis)?;
        if let Some(line) = switching_line(lambda[j], &x, &y) {
            let stroke = Stroke {
                color: style::SWITCHING_LINE,
                width: 1.5,
                dash: Dash::Solid,
            };
            style::draw_points(&chart, &sizes, &line, stroke)?;
        }
        for (index, run) in style::indexed_runs(result) {
            let points = style::zip(&run.result.e[j], &run.result.qdot[j]).map(|(e, v)| (e, -v));
            style::draw_curve(
                &chart,
                &sizes,
                points,
                style::run_stroke(result, run, index),
                &mut scratch,
            )?;
        }
        let mut marked: Vec<usize> = Vec::new();
        for (index, run) in style::indexed_runs(result) {
            let start = run.result.e[j].first().zip(run.result.qdot[j].first());
            if let (Some((&e, &v)), false) = (start, marked.contains(&index)) {
                marked.push(index);
                let p = style::clamp_point(&chart, (e, -v));
                plot.draw(&Circle::new(
                    p,
                    sizes.px(4.0),
                    style::step_color(index).filled(),
                ))?;
            }
        }
        if runs.is_empty() {
            style::note(&chart, &sizes, "no runs to show")?;
        }
    }
    Ok(layout)
}

/// The switching line y = −λx clipped to the box `x` × `y`: its two end points, or `None` if it
/// misses the box (or λ is not a positive number).
pub fn switching_line(lambda: f64, x: &Range<f64>, y: &Range<f64>) -> Option<[(f64, f64); 2]> {
    if !(lambda.is_finite() && lambda > 0.0) {
        return None;
    }
    // −λx ≤ y.end ⇔ x ≥ −y.end/λ; −λx ≥ y.start ⇔ x ≤ −y.start/λ.
    let from = x.start.max(-y.end / lambda);
    let to = x.end.min(-y.start / lambda);
    (from < to).then(|| [(from, -lambda * from), (to, -lambda * to)])
}

/// The desirable region inside the box `x` × `y`: the triangles between y = −λx and the e axis
/// in quadrants 4 (x > 0, y < 0) and 2 (x < 0, y > 0), each clipped to the box; empty parts are
/// left out.
pub fn region(lambda: f64, x: &Range<f64>, y: &Range<f64>) -> Vec<Vec<(f64, f64)>> {
    if !(lambda.is_finite() && lambda > 0.0) {
        return Vec::new();
    }
    // Far enough that the clip, not the triangle, bounds the region.
    let far = x.start.abs().max(x.end.abs()) + y.start.abs().max(y.end.abs()) / lambda + 1.0;
    [1.0, -1.0]
        .into_iter()
        .map(|s: f64| {
            let triangle = vec![(0.0, 0.0), (s * far, 0.0), (s * far, -lambda * s * far)];
            clip(triangle, x, y)
        })
        .filter(|p| p.len() >= 3)
        .collect()
}

/// Sutherland–Hodgman: `polygon` clipped to the box `x` × `y`.
fn clip(polygon: Vec<(f64, f64)>, x: &Range<f64>, y: &Range<f64>) -> Vec<(f64, f64)> {
    // Each edge as (inside test, intersection of the segment with the edge).
    type Inside = fn((f64, f64), f64) -> bool;
    let edges: [(Inside, f64, bool); 4] = [
        (|p, v| p.0 >= v, x.start, true),
        (|p, v| p.0 <= v, x.end, true),
        (|p, v| p.1 >= v, y.start, false),
        (|p, v| p.1 <= v, y.end, false),
    ];
    let mut poly = polygon;
    for (inside, v, vertical) in edges {
        if poly.is_empty() {
            break;
        }
        let cross = |a: (f64, f64), b: (f64, f64)| {
            if vertical {
                let t = (v - a.0) / (b.0 - a.0);
                (v, a.1 + t * (b.1 - a.1))
            } else {
                let t = (v - a.1) / (b.1 - a.1);
                (a.0 + t * (b.0 - a.0), v)
            }
        };
        let mut out = Vec::with_capacity(poly.len() + 2);
        for i in 0..poly.len() {
            let (a, b) = (poly[(i + poly.len() - 1) % poly.len()], poly[i]);
            match (inside(a, v), inside(b, v)) {
                (true, true) => out.push(b),
                (true, false) => out.push(cross(a, b)),
                (false, true) => {
                    out.push(cross(a, b));
                    out.push(b);
                }
                (false, false) => {}
            }
        }
        poly = out;
    }
    poly
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn switching_line_ends_on_the_box_and_on_the_line() {
        let [a, b] = switching_line(2.0, &(-1.0..3.0), &(-2.0..1.0)).unwrap();
        // x from max(−1, −0.5) = −0.5 to min(3, 1) = 1.
        assert_eq!(a, (-0.5, 1.0));
        assert_eq!(b, (1.0, -2.0));
        assert_eq!(switching_line(2.0, &(1.0..2.0), &(0.5..1.0)), None);
    }

    #[test]
    fn region_is_the_clipped_quadrant_triangles() {
        let parts = region(2.0, &(-1.0..3.0), &(-2.0..1.0));
        assert_eq!(parts.len(), 2);
        // Quadrant 4: (0,0), (3,0), (3,−2), (1,−2): area 3·2 − ½·1·2 = 5.
        let area = |p: &[(f64, f64)]| {
            0.5 * (0..p.len())
                .map(|i| {
                    let (a, b) = (p[i], p[(i + 1) % p.len()]);
                    a.0 * b.1 - b.0 * a.1
                })
                .sum::<f64>()
                .abs()
        };
        assert!((area(&parts[0]) - 5.0).abs() < 1e-12, "{:?}", parts[0]);
        // Quadrant 2: (0,0), (−0.5,1), (−1,1), (−1,0): area 1 − ½·0.5·1 = 0.75.
        assert!((area(&parts[1]) - 0.75).abs() < 1e-12, "{:?}", parts[1]);
        // A box right of the origin and above the e axis holds none of it.
        assert!(region(2.0, &(0.5..1.0), &(0.5..1.0)).is_empty());
    }
}
