//! The charts through the SVG backend: what each figure must show (SPEC §3, §8), read back from
//! the SVG: the phase plane's switching line lies on y = −λx in data terms (data ↔ pixel from
//! the tick labels), the shaded region is the desirable one, the legend names every step, the
//! torque chart has a panel per acting motor only, Ω is on a log axis, and nothing degenerate
//! panics or writes NaN.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::charts::{self, style, Chart, ChartError, Options};
use sepa::controller::Law;
use sepa::experiment::{Experiment, ExperimentResult};
use sepa::robot::Mode;
use std::sync::OnceLock;

fn default_result(mode: Mode) -> &'static ExperimentResult {
    static RESULTS: OnceLock<Vec<ExperimentResult>> = OnceLock::new();
    let all = RESULTS.get_or_init(|| {
        Mode::ALL
            .iter()
            .map(|&m| Experiment::playground_default(m).run().unwrap())
            .collect()
    });
    &all[Mode::ALL.iter().position(|&m| m == mode).unwrap()]
}

fn svg(chart: Chart, result: &ExperimentResult, joint: Option<usize>) -> String {
    let options = Options {
        joint,
        ..Options::default()
    };
    charts::svg(chart, result, (900, 500), &options).unwrap()
}

/// The value of attribute `name` in one tag's text.
fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    let len = tag[start..].find('"')?;
    Some(&tag[start..start + len])
}

/// Every element `<name ...>` as its tag text.
fn tags<'a>(svg: &'a str, name: &str) -> Vec<&'a str> {
    let open = format!("<{name} ");
    svg.match_indices(&open)
        .map(|(i, _)| &svg[i..i + svg[i..].find('>').unwrap()])
        .collect()
}

/// (x, y, anchor, content) of every `<text>`.
fn texts(svg: &str) -> Vec<(f64, f64, String, String)> {
    svg.match_indices("<text ")
        .map(|(i, _)| {
            let rest = &svg[i..];
            let tag_end = rest.find('>').unwrap();
            let tag = &rest[..tag_end];
            let body = &rest[tag_end + 1..rest.find("</text>").unwrap()];
            (
                attr(tag, "x").unwrap().parse().unwrap(),
                attr(tag, "y").unwrap().parse().unwrap(),
                attr(tag, "text-anchor").unwrap().to_string(),
                body.trim().to_string(),
            )
        })
        .collect()
}

fn points(tag: &str) -> Vec<(f64, f64)> {
    attr(tag, "points")
        .unwrap()
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect()
}

fn tick_value(s: &str) -> Option<f64> {
    s.replace('−', "-").parse().ok()
}

/// A linear map pixel → data fitted through the first and last tick (pixel, value).
fn fit(ticks: &[(f64, f64)]) -> impl Fn(f64) -> f64 {
    assert!(ticks.len() >= 2, "need two ticks, got {ticks:?}");
    let (p0, v0) = ticks[0];
    let (p1, v1) = ticks[ticks.len() - 1];
    let slope = (v1 - v0) / (p1 - p0);
    move |p| v0 + (p - p0) * slope
}

/// Pixel → data maps of a one-panel chart from its tick labels: x ticks are centred under the
/// plot, y ticks right-aligned beside it.
fn axes_maps(svg: &str) -> (impl Fn(f64) -> f64, impl Fn(f64) -> f64) {
    let texts = texts(svg);
    let mut x_ticks: Vec<(f64, f64)> = Vec::new();
    let mut y_ticks: Vec<(f64, f64)> = Vec::new();
    let bottom = texts
        .iter()
        .filter(|t| t.2 == "middle" && tick_value(&t.3).is_some())
        .map(|t| t.1)
        .fold(f64::NEG_INFINITY, f64::max);
    for (x, y, anchor, body) in &texts {
        if let Some(v) = tick_value(body) {
            if anchor == "middle" && *y == bottom {
                x_ticks.push((*x, v));
            } else if anchor == "end" {
                y_ticks.push((*y, v));
            }
        }
    }
    (fit(&x_ticks), fit(&y_ticks))
}

fn hex(c: plotters::style::RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

fn custom(mode: Mode, lambda: [f64; 2], steps: Vec<f64>, laws: Vec<Law>) -> ExperimentResult {
    let mut e = Experiment::playground_default(mode);
    e.study.base.params[sepa::controller::npd::LAMBDA] = lambda;
    e.steps = steps;
    e.study.set_laws(&laws);
    e.run().unwrap()
}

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

fn svg_of(chart: Chart, result: &ExperimentResult) -> String {
    svg(chart, result, None)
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

#[test]
fn no_chart_writes_nan_or_infinity() {
    let zero = custom(Mode::Serial, [2.0; 2], vec![0.0], vec![Law::Npd, Law::Pd]);
    for mode in Mode::ALL {
        for chart in Chart::ALL {
            for result in [default_result(mode), &zero] {
                for scale in [1.0, 2.0] {
                    let options = Options {
                        scale,
                        joint: None,
                        legend: true,
                    };
                    let svg = charts::svg(chart, result, (1100, 520), &options).unwrap();
                    // The robot's caption says "inferred"; no number is written as "inf".
                    let numbers = svg.replace("inferred", "");
                    assert!(
                        !numbers.contains("NaN") && !numbers.contains("inf"),
                        "{mode:?} {chart}"
                    );
                    assert!(svg.contains("</svg>"));
                }
            }
        }
    }
}

#[test]
fn degenerate_results_still_draw() {
    // A single zero step: flat responses, V ≡ 0, the phase trajectory a point.
    let zero = custom(Mode::Parallel, [2.0; 2], vec![0.0], vec![Law::Npd]);
    let mut empty = zero.clone();
    empty.runs.clear();
    let only_pd = custom(Mode::Redundant, [2.0; 2], vec![0.5], vec![Law::Pd]);
    for result in [&zero, &empty, &only_pd] {
        for chart in Chart::ALL {
            for joint in [None, Some(0), Some(1)] {
                let svg = svg(chart, result, joint);
                assert!(svg.contains("</svg>"), "{chart}");
            }
        }
    }
    assert!(svg_of(Chart::Response, &zero).contains("m = 0 rad"));
    assert!(svg_of(Chart::Omega, &only_pd).contains("no NPD runs"));
    assert!(svg_of(Chart::Lyapunov, &zero).contains("V ≡ 0"));
    assert!(svg_of(Chart::Phase, &empty).contains("no runs to show"));
}

#[test]
fn bad_options_and_tiny_areas_are_errors_not_panics() {
    let result = default_result(Mode::Parallel);
    let with = |scale, joint| Options {
        scale,
        joint,
        legend: true,
    };
    assert_eq!(
        charts::svg(Chart::Phase, result, (800, 400), &with(1.0, Some(2))),
        Err(ChartError::NoSuchJoint(2))
    );
    for scale in [0.0, -1.0, f64::NAN, f64::INFINITY, 100.0] {
        assert!(matches!(
            charts::svg(Chart::Response, result, (800, 400), &with(scale, None)),
            Err(ChartError::Scale(_))
        ));
    }
    for size in [(0, 0), (10, 10), (150, 100), (100, 600)] {
        for chart in Chart::ALL {
            match charts::svg(chart, result, size, &Options::default()) {
                Ok(svg) => assert!(svg.contains("</svg>")),
                Err(e) => assert!(matches!(e, ChartError::TooSmall { .. }), "{e}"),
            }
        }
    }
    // Big scale on a small canvas: margins may eat the plot, but nothing panics.
    for chart in Chart::ALL {
        let _ = charts::svg(chart, result, (300, 200), &with(16.0, None));
    }
}

#[test]
fn scale_multiplies_line_widths_and_fonts() {
    let result = default_result(Mode::Parallel);
    let at = |scale| {
        charts::svg(
            Chart::Response,
            result,
            (900, 500),
            &Options {
                scale,
                joint: None,
                legend: true,
            },
        )
        .unwrap()
    };
    let (one, two) = (at(1.0), at(2.0));
    let curve = hex(style::step_color(0));
    let widths = |svg: &str| -> Vec<String> {
        tags(svg, "polyline")
            .into_iter()
            .filter(|t| attr(t, "stroke") == Some(curve.as_str()))
            .map(|t| attr(t, "stroke-width").unwrap().to_string())
            .collect()
    };
    // Curves 2 CSS px, targets 1 CSS px.
    let has = |svg: &str, w: &str| widths(svg).iter().any(|x| x == w);
    assert!(has(&one, "1") && has(&one, "2") && !has(&one, "4"));
    assert!(!has(&two, "1") && has(&two, "2") && has(&two, "4"));
    let title_size = |svg: &str| -> f64 {
        attr(tags(svg, "text")[0], "font-size")
            .unwrap()
            .parse()
            .unwrap()
    };
    assert!((title_size(&two) / title_size(&one) - 2.0).abs() < 1e-9);
}

/// Every `<text>` as (x, y, anchor, font size, bold, rotated, content with entities decoded).
#[allow(clippy::type_complexity)]
fn styled_texts(svg: &str) -> Vec<(f64, f64, String, f64, bool, bool, String)> {
    svg.match_indices("<text ")
        .map(|(i, _)| {
            let rest = &svg[i..];
            let tag_end = rest.find('>').unwrap();
            let tag = &rest[..tag_end];
            let body = rest[tag_end + 1..rest.find("</text>").unwrap()]
                .trim()
                .replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&amp;", "&");
            (
                attr(tag, "x").unwrap().parse().unwrap(),
                attr(tag, "y").unwrap().parse().unwrap(),
                attr(tag, "text-anchor").unwrap().to_string(),
                attr(tag, "font-size").unwrap().parse().unwrap(),
                attr(tag, "font-weight") == Some("bold"),
                attr(tag, "transform").is_some(),
                body,
            )
        })
        .collect()
}

#[test]
fn every_text_fits_inside_the_figure() {
    // The page's canvases (~620×350 and 474×267 CSS px at devicePixelRatio 2, 360×200 on a
    // phone), SVG exports at 960×540, and a small SVG. Widths are the layout's own generous
    // estimates, so this checks that titles, legends, panel titles and notes are wrapped,
    // shrunk or cut to fit, and that nothing is placed off the figure.
    let sizes = [
        ((1240, 700), 2.0),
        ((948, 534), 2.0),
        ((720, 400), 2.0),
        ((960, 540), 1.0),
        ((480, 300), 1.0),
    ];
    let single = custom(Mode::Redundant, [2.0; 2], vec![0.5, 1.0], vec![Law::Pd]);
    let results: Vec<&ExperimentResult> = Mode::ALL
        .iter()
        .map(|&m| default_result(m))
        .chain([&single])
        .collect();
    for result in results {
        for chart in Chart::ALL {
            for &((w, h), scale) in &sizes {
                let options = Options {
                    scale,
                    joint: None,
                    legend: true,
                };
                let svg = charts::svg(chart, result, (w, h), &options).unwrap();
                let texts = styled_texts(&svg);
                assert!(texts.len() > 5, "{chart} {w}×{h}");
                for (x, y, anchor, font, bold, rotated, body) in texts {
                    let width =
                        style::text_width(&body, font) as f64 * if bold { 1.1 } else { 1.0 };
                    let (centre, limit) = if rotated { (y, h) } else { (x, w) };
                    let (from, to) = match anchor.as_str() {
                        "start" => (centre, centre + width),
                        "end" => (centre - width, centre),
                        _ => (centre - width / 2.0, centre + width / 2.0),
                    };
                    assert!(
                        from >= -0.5 && to <= limit as f64 + 0.5,
                        "{:?} {chart} {w}×{h} @{scale}: {body:?} spans {from:.0}..{to:.0} of {limit}",
                        result.experiment.study.base.mode
                    );
                }
            }
        }
    }
}

/// Asserts that every text of `svg` (a figure of `w` × `h` px) lies inside it, by the layout's
/// own generous width estimates.
fn assert_texts_inside(svg: &str, (w, h): (u32, u32), what: &str) {
    let texts = styled_texts(svg);
    assert!(texts.len() > 5, "{what}: {} texts", texts.len());
    for (x, y, anchor, font, bold, rotated, body) in texts {
        let width = style::text_width(&body, font) as f64 * if bold { 1.1 } else { 1.0 };
        let (centre, limit) = if rotated { (y, h) } else { (x, w) };
        let (from, to) = match anchor.as_str() {
            "start" => (centre, centre + width),
            "end" => (centre - width, centre),
            _ => (centre - width / 2.0, centre + width / 2.0),
        };
        assert!(
            from >= -0.5 && to <= limit as f64 + 0.5,
            "{what}: {body:?} spans {from:.0}..{to:.0} of {limit}"
        );
        let across = if rotated { x } else { y };
        let other = if rotated { w } else { h };
        assert!(
            (0.0..=other as f64).contains(&across),
            "{what}: {body:?} at {across} of {other}"
        );
    }
}

#[test]
fn every_chart_draws_at_320_css_px_wide_with_its_texts_inside() {
    // A 320 px wide window: the page's plots are the width less the page's padding (~290 CSS px)
    // at 3:4 (style.css below 600 px), and 16:9 in an embed; at devicePixelRatio 1, 2 and 3.
    let twenty: Vec<f64> = (1..=20).map(|i| 0.1 * i as f64).collect();
    let heavy = custom(Mode::Serial, [2.0; 2], twenty, vec![Law::Npd, Law::Pd]);
    let results = [
        default_result(Mode::Parallel),
        default_result(Mode::Serial),
        &heavy,
    ];
    for (css, scale) in [
        ((290, 387), 1.0),
        ((290, 387), 2.0),
        ((290, 387), 3.0),
        ((320, 180), 1.0),
    ] {
        let size = ((css.0 as f64 * scale) as u32, (css.1 as f64 * scale) as u32);
        for (k, result) in results.iter().enumerate() {
            for chart in Chart::ALL {
                let options = Options {
                    scale,
                    joint: None,
                    legend: true,
                };
                let what = format!("{chart} result {k} at {}×{} @{scale}", size.0, size.1);
                let svg = charts::svg(chart, result, size, &options)
                    .unwrap_or_else(|e| panic!("{what}: {e}"));
                assert_texts_inside(&svg, size, &what);
            }
        }
    }
}

#[test]
fn the_uniformity_map_draws_reduced_on_a_phone_with_its_cells_and_texts_inside() {
    use sepa::charts::uniformity::{self, draw_uniformity};
    use sepa::sweep::{Axis, Sweep};
    let sweep = Sweep {
        d0: Axis {
            min: -3.0,
            max: 3.0,
            count: 6,
        },
        steps: Axis {
            min: 0.5,
            max: 2.0,
            count: 4,
        },
        ..Sweep::new(Mode::Serial)
    }
    .run()
    .unwrap();
    // 300 × 240 CSS px; a 390 px phone's map (336 × 252 CSS px) at devicePixelRatio 2; an 801 px
    // window's (about 460 × 197); the desktop's full layout for comparison.
    for (size, scale) in [
        ((300, 240), 1.0),
        ((672, 504), 2.0),
        ((920, 394), 2.0),
        ((1100, 480), 1.0),
    ] {
        let what = format!("map at {}×{} @{scale}", size.0, size.1);
        let mut layout = Vec::new();
        let svg = charts::render_svg(size, |root| {
            layout = draw_uniformity(root, &sweep, scale)?;
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{what}: {e}"));
        assert_eq!(layout.len(), 2, "{what}");
        for area in &layout {
            // Each heat map has room for its 6 × 4 cells, at least 4 px each way, on the canvas.
            assert!(
                area.x.start >= 0 && area.x.end <= size.0 as i32,
                "{what}: {area:?}"
            );
            assert!(
                area.y.start >= 0 && area.y.end <= size.1 as i32,
                "{what}: {area:?}"
            );
            assert!(area.x.end - area.x.start >= 6 * 4, "{what}: {area:?}");
            assert!(area.y.end - area.y.start >= 4 * 4, "{what}: {area:?}");
        }
        assert!(layout[0].x.end <= layout[1].x.start, "{what}: side by side");
        // Every cell (and the bar's strips) lies inside the figure.
        let fill = uniformity::viridis(0.0);
        let mut cells = 0;
        for tag in tags(&svg, "rect") {
            let num = |k| attr(tag, k).unwrap().parse::<f64>().unwrap();
            let (x, y, w, h) = (num("x"), num("y"), num("width"), num("height"));
            assert!(x >= 0.0 && y >= 0.0, "{what}: {tag}");
            assert!(
                x + w <= size.0 as f64 && y + h <= size.1 as f64,
                "{what}: {tag}"
            );
            cells += usize::from(attr(tag, "fill") != Some("#FFFFFF"));
        }
        assert!(cells >= 2 * 24, "{what}: {cells} filled rects");
        let _ = fill;
        assert_texts_inside(&svg, size, &what);
    }
    // Below the compact layout's least size the map is refused, not drawn off the canvas.
    assert!(matches!(
        uniformity::svg(&sweep, (200, 100), 1.0),
        Err(ChartError::TooSmall { .. })
    ));
}

#[test]
fn long_titles_wrap_then_shrink_then_cut() {
    let fit = style::Fit {
        font: 15.0,
        min_font: 11.0,
        max_lines: 2,
        bold: false,
    };
    let title = "Steps q_d = q0 + m·(+1, −1) — parallel mode";
    let one = style::fit_text(title, 1000, fit);
    assert_eq!(
        (one.lines.as_slice(), one.font),
        (&[title.to_string()][..], 15.0)
    );
    // Narrower: two lines at the em dash, same size.
    let two = style::fit_text(title, style::text_width(title, 15.0) * 2 / 3, fit);
    assert_eq!(two.lines, ["Steps q_d = q0 + m·(+1, −1)", "parallel mode"]);
    assert_eq!(two.font, 15.0);
    // Narrower still: smaller, then cut with an ellipsis; every line fits.
    for width in [150, 120, 60, 10] {
        let f = style::fit_text(title, width, fit);
        assert!(
            f.lines.len() <= 2 && f.font >= 11.0 && f.font <= 15.0,
            "{f:?}"
        );
        for line in &f.lines {
            assert!(
                style::text_width(line, f.font) <= width || line == "…",
                "{f:?}"
            );
        }
        if width <= 60 {
            assert!(f.lines.iter().any(|l| l.ends_with('…')), "{f:?}");
        }
    }
}

#[test]
fn chart_names_round_trip() {
    for chart in Chart::ALL {
        assert_eq!(chart.name().parse::<Chart>(), Ok(chart));
        assert_eq!(Chart::from_name(chart.name()), Some(chart));
    }
    assert_eq!(
        "bode".parse::<Chart>(),
        Err(ChartError::UnknownChart("bode".into()))
    );
}

/// `cargo test --release --test charts -- --ignored --nocapture draw_time`: median time to draw
/// every chart of the default view (parallel mode, 5 steps × 2 laws × 1001 samples) as SVG text
/// (the native backend; the page's canvas backend does the same work minus the text formatting).
#[test]
#[ignore = "timing, run by hand in release"]
fn draw_time_of_the_default_view() {
    let result = default_result(Mode::Parallel);
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    for (size, scale) in [((900, 420), 1.0), ((1800, 840), 2.0)] {
        let options = Options {
            scale,
            joint: None,
            legend: true,
        };
        let mut svg = Vec::new();
        for _ in 0..50 {
            let t = std::time::Instant::now();
            for chart in Chart::ALL {
                std::hint::black_box(charts::svg(chart, result, size, &options).unwrap());
            }
            svg.push(t.elapsed().as_secs_f64() * 1e3);
        }
        for chart in Chart::ALL {
            let mut v = Vec::new();
            for _ in 0..30 {
                let t = std::time::Instant::now();
                let out = charts::svg(chart, result, size, &options).unwrap();
                v.push(t.elapsed().as_secs_f64() * 1e3);
                if v.len() == 1 {
                    println!(
                        "  {chart}: {} bytes, {} polylines",
                        out.len(),
                        out.matches("<polyline").count()
                    );
                }
            }
            println!("  {chart}: {:.2} ms", median(v));
        }
        println!(
            "{size:?} scale {scale}: all 5 charts into SVG strings, median of 50: {:.2} ms",
            median(svg)
        );
    }
}
