//! The layout every chart returns (`charts::draw_with_layout`, what the page's time cursor draws
//! by): one panel per joint or motor, each rectangle inside the drawing area and the panels left
//! to right without overlap, the time axis spanning [0, t_end], a y range that holds every value
//! drawn, log axes flagged, and the pixel mapping of `Panel::to_pixel` landing on the vertices
//! the SVG backend actually drew (within a pixel), on a linear and on a log axis.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::charts::layout::{Layout, Panel};
use sepa::charts::torque::Motor;
use sepa::charts::{self, style, Chart, Options};
use sepa::controller::Law;
use sepa::experiment::{Experiment, ExperimentResult};
use sepa::robot::Mode;

const SIZE: (u32, u32) = (900, 500);

fn run(mode: Mode, steps: Vec<f64>, laws: Vec<Law>) -> ExperimentResult {
    let mut e = Experiment::playground_default(mode);
    e.steps = steps;
    e.study.set_laws(&laws);
    e.run().unwrap()
}

/// The SVG document and the layout of `chart`.
fn drawn(chart: Chart, result: &ExperimentResult, joint: Option<usize>) -> (String, Layout) {
    let options = Options {
        joint,
        ..Options::default()
    };
    let mut layout = Layout::default();
    let svg = charts::render_svg(SIZE, |root| {
        layout = charts::draw_with_layout(root, chart, result, &options)?;
        Ok(())
    })
    .unwrap();
    (svg, layout)
}

fn inside_canvas(p: &Panel) -> bool {
    p.x >= 0
        && p.y >= 0
        && p.width > 0
        && p.height > 0
        && p.x + p.width <= SIZE.0 as i32
        && p.y + p.height <= SIZE.1 as i32
}

fn assert_left_to_right(panels: &[Panel]) {
    for pair in panels.windows(2) {
        assert!(
            pair[0].x + pair[0].width < pair[1].x,
            "panels overlap or are out of order: {pair:?}"
        );
    }
}

#[test]
fn time_charts_span_zero_to_t_end_with_one_panel_per_joint_or_motor() {
    let result = run(Mode::Serial, vec![0.5, 1.0], vec![Law::Npd, Law::Pd]);
    let t_end = result.experiment.study.base.t_end;
    for chart in [
        Chart::Response,
        Chart::Torque,
        Chart::Omega,
        Chart::Lyapunov,
    ] {
        let (_, layout) = drawn(chart, &result, None);
        let expected = match chart {
            Chart::Torque => 3, // serial: motors A, B and C act
            Chart::Lyapunov => 1,
            _ => 2,
        };
        assert_eq!(layout.panels.len(), expected, "{chart}");
        for p in &layout.panels {
            assert!(inside_canvas(p), "{chart}: {p:?} outside {SIZE:?}");
            assert_eq!(p.x_range, [0.0, t_end], "{chart}");
            assert_eq!(p.y_log, matches!(chart, Chart::Omega | Chart::Lyapunov));
        }
        assert_left_to_right(&layout.panels);
    }
}

#[test]
fn panels_name_their_joint_or_motor() {
    for mode in Mode::ALL {
        let result = run(mode, vec![1.0], vec![Law::Npd]);
        let (_, torque) = drawn(Chart::Torque, &result, None);
        let motors: Vec<_> = torque.panels.iter().map(|p| p.motor.unwrap()).collect();
        let active: Vec<_> = Motor::active(mode).into_iter().map(Motor::name).collect();
        assert_eq!(motors, active, "{mode:?}");
        assert!(torque.panels.iter().all(|p| p.joint.is_none()));
        for chart in [Chart::Response, Chart::Phase, Chart::Omega] {
            let (_, both) = drawn(chart, &result, None);
            let joints: Vec<_> = both.panels.iter().map(|p| p.joint).collect();
            assert_eq!(joints, [Some(0), Some(1)], "{chart}");
            let (_, one) = drawn(chart, &result, Some(1));
            assert_eq!(one.panels.len(), 1);
            assert_eq!(one.panels[0].joint, Some(1), "{chart}, joint 2 alone");
        }
    }
}

#[test]
fn y_ranges_hold_every_value_drawn() {
    let result = run(Mode::Parallel, vec![0.25, 2.0], vec![Law::Npd, Law::Pd]);
    let (_, response) = drawn(Chart::Response, &result, None);
    let (_, phase) = drawn(Chart::Phase, &result, None);
    for j in 0..2 {
        let [lo, hi] = response.panels[j].y_range;
        let [elo, ehi] = phase.panels[j].x_range;
        let [vlo, vhi] = phase.panels[j].y_range;
        for r in &result.runs {
            assert!(r.result.q[j].iter().all(|&q| lo <= q && q <= hi));
            assert!(lo <= r.scenario.target[j] && r.scenario.target[j] <= hi);
            assert!(r.result.e[j].iter().all(|&e| elo <= e && e <= ehi));
            // The phase plane's y is ė = −q̇.
            assert!(r.result.qdot[j].iter().all(|&v| vlo <= -v && -v <= vhi));
        }
    }
}

/// The vertices of the longest polyline drawn in `color` 2 px wide (a run's curve, not its
/// legend swatch).
fn longest_curve(svg: &str, color: plotters::style::RGBColor) -> Vec<(f64, f64)> {
    let stroke = format!("stroke=\"#{:02X}{:02X}{:02X}\"", color.0, color.1, color.2);
    svg.match_indices("<polyline ")
        .map(|(i, _)| &svg[i..i + svg[i..].find('>').unwrap()])
        .filter(|tag| tag.contains(&stroke) && tag.contains("stroke-width=\"2\""))
        .map(|tag| {
            let start = tag.find("points=\"").unwrap() + 8;
            let len = tag[start..].find('"').unwrap();
            tag[start..start + len]
                .split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect::<Vec<(f64, f64)>>()
        })
        .max_by_key(Vec::len)
        .unwrap()
}

fn assert_near(drawn: (f64, f64), mapped: (f64, f64), what: &str) {
    assert!(
        (drawn.0 - mapped.0).abs() <= 1.0 && (drawn.1 - mapped.1).abs() <= 1.0,
        "{what}: drawn at {drawn:?}, the layout maps it to {mapped:?}"
    );
}

#[test]
fn the_layout_maps_data_onto_the_pixels_drawn_on_linear_and_log_axes() {
    let result = run(Mode::Redundant, vec![1.5], vec![Law::Npd]);
    let r = &result.runs[0].result;
    let last = r.t.len() - 1;
    let color = style::step_color(0);
    // Response, joint 2 alone: the curve starts at (0, q0) and ends at (t_end, q(t_end)).
    let (svg, layout) = drawn(Chart::Response, &result, Some(1));
    let curve = longest_curve(&svg, color);
    let panel = layout.panels[0];
    assert_near(curve[0], panel.to_pixel((r.t[0], r.q[1][0])), "q2 at t = 0");
    assert_near(
        curve[curve.len() - 1],
        panel.to_pixel((r.t[last], r.q[1][last])),
        "q2 at t_end",
    );
    // Lyapunov, log y: V(0) > 0 for a step, and V at its end.
    let (svg, layout) = drawn(Chart::Lyapunov, &result, None);
    let curve = longest_curve(&svg, color);
    let panel = layout.panels[0];
    assert!(panel.y_log && panel.y_range[0] > 0.0);
    assert_near(curve[0], panel.to_pixel((0.0, r.lyapunov[0])), "V(0)");
    // Phase plane, joint 1: the curve starts at (e(0), −q̇(0)).
    let (svg, layout) = drawn(Chart::Phase, &result, Some(0));
    let curve = longest_curve(&svg, color);
    assert_near(
        curve[0],
        layout.panels[0].to_pixel((r.e[0][0], -r.qdot[0][0])),
        "(e1, ė1) at t = 0",
    );
}
