//! What each figure shows: the phase plane's switching line and shaded region, the response's
//! legend and joint names, PD's dash, the torque panels and Ω's log axis.

use crate::results::{custom, default_result, svg, svg_of};
use crate::svg_reading::{attr, axes_maps, hex, points, tags, texts, tick_value};
use sepa::charts::{style, Chart};
use sepa::controller::Law;
use sepa::experiment::ExperimentResult;
use sepa::robot::Mode;

#[test]
fn switching_line_lies_on_y_equals_minus_lambda_x_and_spans_the_plot() {
    let lambda = [3.0, 1.5];
    let result = custom(
        Mode::Redundant,
        lambda,
        vec![0.5, 1.2],
        vec![Law::Npd, Law::Pd],
    );
    for (j, &lambda) in lambda.iter().enumerate() {
        let svg = svg(Chart::Phase, &result, Some(j));
        let (to_x, to_y) = axes_maps(&svg);
        let color = hex(style::SWITCHING_LINE);
        // The legend swatch is horizontal; the line itself is not.
        let lines: Vec<Vec<(f64, f64)>> = tags(&svg, "polyline")
            .into_iter()
            .filter(|t| attr(t, "stroke") == Some(color.as_str()))
            .map(points)
            .filter(|p| p.len() == 2 && p[0].1 != p[1].1)
            .collect();
        assert_eq!(
            lines.len(),
            1,
            "joint {j}: one switching line, got {lines:?}"
        );
        let [a, b] = [lines[0][0], lines[0][1]];
        // Down and to the right on screen: y decreases with x in data terms.
        assert!(
            (b.0 - a.0) * (b.1 - a.1) > 0.0,
            "joint {j}: slope sign {a:?} {b:?}"
        );
        let x_px_per_unit = 1.0 / (to_x(1.0) - to_x(0.0)).abs();
        let y_px_per_unit = 1.0 / (to_y(1.0) - to_y(0.0)).abs();
        for p in [a, b] {
            let (x, y) = (to_x(p.0), to_y(p.1));
            // Endpoints are rounded to whole pixels: allow 1.5 px in y plus λ · 1.5 px in x.
            let tol = 1.5 / y_px_per_unit + lambda * 1.5 / x_px_per_unit;
            assert!(
                (y + lambda * x).abs() <= tol,
                "joint {j}: endpoint ({x}, {y}) is off y = −{}x by {} (tol {tol})",
                lambda,
                (y + lambda * x).abs()
            );
        }
        // It runs across the plot: long, not a stub.
        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        assert!(len > 200.0, "joint {j}: line only {len} px long");
    }
}

#[test]
fn shaded_region_is_between_the_switching_line_and_the_e_axis() {
    let lambda = [3.0, 1.5];
    let result = custom(Mode::Parallel, lambda, vec![0.5, 1.2], vec![Law::Npd]);
    for (j, &lambda) in lambda.iter().enumerate() {
        let svg = svg(Chart::Phase, &result, Some(j));
        let (to_x, to_y) = axes_maps(&svg);
        let fill = hex(style::REGION);
        let polygons: Vec<Vec<(f64, f64)>> = tags(&svg, "polygon")
            .into_iter()
            .filter(|t| attr(t, "fill") == Some(fill.as_str()))
            .map(points)
            .collect();
        assert!(!polygons.is_empty(), "joint {j}: no shaded region");
        let px = (to_x(1.0) - to_x(0.0))
            .abs()
            .max((to_y(1.0) - to_y(0.0)).abs());
        let tol = 2.0 * px * (1.0 + lambda);
        for polygon in &polygons {
            assert!(polygon.len() >= 3);
            for &(u, v) in polygon {
                let (x, y) = (to_x(u), to_y(v));
                // sign(y) = −sign(x) (or on an axis), |y| ≤ λ|x|, up to pixel rounding.
                assert!(
                    x * y <= tol,
                    "joint {j}: vertex ({x}, {y}) in quadrant 1 or 3"
                );
                assert!(
                    y.abs() <= lambda * x.abs() + tol,
                    "joint {j}: vertex ({x}, {y}) beyond the switching line"
                );
            }
        }
    }
}

#[test]
fn response_legend_lists_every_step() {
    let svg = svg(Chart::Response, default_result(Mode::Parallel), None);
    let labels: Vec<String> = texts(&svg).into_iter().map(|t| t.3).collect();
    for m in ["0.25", "0.5", "1", "1.5", "2"] {
        let want = format!("m = {m} rad");
        assert!(labels.contains(&want), "missing {want:?} in {labels:?}");
    }
    assert!(
        labels.iter().any(|l| l.starts_with("NPD")) && labels.iter().any(|l| l.starts_with("PD"))
    );
    // A custom set is what is listed, nothing else.
    let result = custom(Mode::Serial, [2.0; 2], vec![0.3, 0.75], vec![Law::Npd]);
    let labels: Vec<String> = texts(&svg_of(Chart::Response, &result))
        .into_iter()
        .map(|t| t.3)
        .collect();
    let steps: Vec<&String> = labels.iter().filter(|l| l.starts_with("m = ")).collect();
    assert_eq!(steps, ["m = 0.3 rad", "m = 0.75 rad"]);
    // One law only: no law entries.
    assert!(!labels.iter().any(|l| l.starts_with("PD")));
}

#[test]
fn response_joint_names_follow_the_mode() {
    let parallel = svg_of(Chart::Response, default_result(Mode::Parallel));
    assert!(parallel.contains("q1 = θ1, link AC") && parallel.contains("q2 = θ2, link BD"));
    let serial = svg_of(Chart::Response, default_result(Mode::Serial));
    assert!(
        serial.contains("q1 = θ1, links AC &amp; BD") || serial.contains("q1 = θ1, links AC & BD")
    );
    assert!(serial.contains("q2 = θ3, links CP"));
    assert!(!serial.contains("θ2"));
}

#[test]
fn pd_is_dashed_only_when_both_laws_are_shown() {
    // Curves are 2 px wide in the step colour; a dashed curve is many short polylines.
    let count = |svg: &str| {
        let color = hex(style::step_color(0));
        tags(svg, "polyline")
            .into_iter()
            .filter(|t| attr(t, "stroke") == Some(color.as_str()))
            .filter(|t| attr(t, "stroke-width") == Some("2"))
            .count()
    };
    let npd = custom(Mode::Parallel, [2.0; 2], vec![1.0], vec![Law::Npd]);
    let pd = custom(Mode::Parallel, [2.0; 2], vec![1.0], vec![Law::Pd]);
    let both = custom(Mode::Parallel, [2.0; 2], vec![1.0], vec![Law::Npd, Law::Pd]);
    let one_panel = |r: &ExperimentResult| svg(Chart::Response, r, Some(0));
    // Legend swatch + the curve.
    assert_eq!(count(&one_panel(&npd)), 2);
    assert_eq!(count(&one_panel(&pd)), 2);
    assert!(
        count(&one_panel(&both)) > 20,
        "PD not dashed: {}",
        count(&one_panel(&both))
    );
}

#[test]
fn torque_panels_are_the_modes_acting_motors() {
    for (mode, has_c) in [
        (Mode::Parallel, false),
        (Mode::Redundant, true),
        (Mode::Serial, true),
    ] {
        let svg = svg_of(Chart::Torque, default_result(mode));
        let labels: Vec<String> = texts(&svg).into_iter().map(|t| t.3).collect();
        for motor in ["A", "B"] {
            assert!(
                labels.contains(&format!("motor {motor}")),
                "{mode:?}: no motor {motor}"
            );
            assert!(labels.contains(&format!("τ{motor} (N·m)")));
        }
        assert_eq!(labels.contains(&"motor C".to_string()), has_c, "{mode:?}");
        assert_eq!(labels.contains(&"τC (N·m)".to_string()), has_c, "{mode:?}");
    }
}

#[test]
fn omega_is_on_a_log_axis_and_npd_only() {
    let result = default_result(Mode::Redundant);
    let svg = svg(Chart::Omega, result, Some(0));
    let ticks: Vec<(f64, f64)> = texts(&svg)
        .into_iter()
        .filter(|t| t.2 == "end")
        .filter_map(|t| tick_value(&t.3).map(|v| (t.1, v)))
        .collect();
    assert!(ticks.len() >= 3, "{ticks:?}");
    // Pixel position is linear in log Ω, not in Ω.
    let per_log: Vec<f64> = ticks[1..]
        .iter()
        .map(|(p, v)| (p - ticks[0].0) / (v.ln() - ticks[0].1.ln()))
        .collect();
    let per_lin: Vec<f64> = ticks[1..]
        .iter()
        .map(|(p, v)| (p - ticks[0].0) / (v - ticks[0].1))
        .collect();
    let spread = |v: &[f64]| {
        let (lo, hi) = v
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(*x), b.max(*x)));
        (hi - lo) / hi.abs()
    };
    assert!(spread(&per_log) < 0.03, "not log: {ticks:?}");
    assert!(spread(&per_lin) > 0.1, "looks linear: {ticks:?}");
    assert!(svg.contains("NPD runs only"));
    // Only NPD curves: one solid 2 px polyline per step in the panel, plus its legend swatch.
    let color = hex(style::step_color(0));
    let n = tags(&svg, "polyline")
        .into_iter()
        .filter(|t| attr(t, "stroke") == Some(color.as_str()))
        .count();
    assert_eq!(n, 2);
}
