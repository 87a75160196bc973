//! The charts of a line-up (SPEC §10): one dash per contender (the first solid), the same dash
//! for every step of a contender, titles naming a lone contender, the subtitle naming the
//! line-up, and `Options::legend` false leaving the steps' and contenders' entries out of every
//! chart while each chart's own entries stay. Read back from the SVG backend.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use plotters::style::RGBColor;
use sepa::charts::{self, style, style::Dash, Chart, Options};
use sepa::experiment::{self, ExperimentResult};
use serde_json::json;

fn run(spec: serde_json::Value) -> ExperimentResult {
    experiment::parse(spec).unwrap().run().unwrap()
}

fn six() -> ExperimentResult {
    run(
        json!({"mode": "parallel", "steps": [0.5, 1], "samples": 101, "tEnd": 4,
        "contenders": [{"law": "npd"}, {"law": "pd"}, {"law": "pd", "kv": [9, 9], "label": "PD, Kv·2"},
                       {"law": "pid"}, {"law": "seraji"}, {"law": "lewis"}]}),
    )
}

fn svg(chart: Chart, result: &ExperimentResult, legend: bool) -> String {
    let options = Options {
        legend,
        ..Options::default()
    };
    charts::svg(chart, result, (1000, 700), &options).unwrap()
}

/// The height (px) of the chart's first plotting panel at 500 × 700 (its legend in rows).
fn plot_height(chart: Chart, result: &ExperimentResult, legend: bool) -> i32 {
    let options = Options {
        legend,
        ..Options::default()
    };
    let mut height = 0;
    charts::render_svg((500, 700), |root| {
        height = charts::draw_with_layout(root, chart, result, &options)?.panels[0].height;
        Ok(())
    })
    .unwrap();
    height
}

#[test]
fn more_than_many_runs_draw_thin_curves_in_the_svg_too() {
    // 2 contenders × 8 steps = 16 runs: wide; × 9 steps = 18: thin. The SVG's curves (its
    // polylines in a step's colour) and the legend's step swatches carry the width.
    for (steps, width) in [(8, style::WIDE), (9, style::THIN)] {
        let steps: Vec<f64> = (1..=steps).map(|i| 0.2 * f64::from(i)).collect();
        let result = run(json!({"mode": "parallel", "steps": steps, "samples": 51, "tEnd": 2}));
        assert_eq!(result.runs.len() > style::MANY_RUNS, width == style::THIN);
        for (step, run) in style::indexed_runs(&result) {
            assert_eq!(style::run_stroke(&result, run, step).width, width);
        }
        let svg = svg(Chart::Response, &result, true); // its legend swatches as wide as the curves
        let RGBColor(r, g, b) = style::step_color(0);
        let colour = format!("#{r:02X}{g:02X}{b:02X}");
        let stroke = |w: f64| format!(r#"stroke="{colour}" stroke-width="{}""#, w as u32);
        assert!(
            svg.contains(&stroke(width)),
            "no {} in the SVG",
            stroke(width)
        );
        // The step's target is a 1 px line in its colour: only the wide curves are 2 px.
        assert_eq!(svg.contains(&stroke(style::WIDE)), width == style::WIDE);
    }
}

#[test]
fn each_contender_has_its_own_dash_on_every_step() {
    let result = six();
    let mut dashes: Vec<Vec<Dash>> = vec![Vec::new(); 6];
    for (step, run) in style::indexed_runs(&result) {
        let stroke = style::run_stroke(&result, run, step);
        assert_eq!(
            stroke.color,
            style::step_color(step),
            "colour is the step's"
        );
        assert_eq!(stroke.width, style::WIDE, "12 runs: wide curves");
        dashes[run.contender_index].push(stroke.dash);
    }
    for (i, d) in dashes.iter().enumerate() {
        assert_eq!(d.len(), 2, "contender {i} has a run per step");
        assert_eq!(d[0], d[1], "contender {i}: one dash for all its steps");
        assert!(
            !dashes[..i].iter().any(|other| other[0] == d[0]),
            "contender {i} repeats a dash"
        );
    }
    assert_eq!(dashes[0][0], Dash::Solid);
    // The two PD contenders (different Kv) are told apart.
    assert_ne!(dashes[1][0], dashes[2][0]);
}

#[test]
fn the_legend_names_each_contender_and_can_be_left_to_the_page() {
    let result = six();
    for chart in [
        Chart::Response,
        Chart::Torque,
        Chart::Phase,
        Chart::Lyapunov,
        Chart::Robot,
    ] {
        let with = svg(chart, &result, true);
        for name in [
            "m = 0.5 rad",
            "NPD, eq. 4",
            "PD, eq. 2",
            "PD, Kv·2",
            "PID",
            "Seraji",
            "Lewis",
        ] {
            assert!(with.contains(name), "{chart}: legend names {name}");
        }
        let without = svg(chart, &result, false);
        // (The subtitle under the panels names the line-up either way.)
        for name in ["m = 0.5 rad", "m = 1 rad", "NPD, eq. 4", "PD, eq. 2"] {
            assert!(!without.contains(name), "{chart} without legend: no {name}");
        }
        // The room the legend took goes to the panels.
        let (tall, short) = (
            plot_height(chart, &result, false),
            plot_height(chart, &result, true),
        );
        assert!(
            tall > short,
            "{chart}: panels {tall} px tall without the legend, {short} with"
        );
    }
    // Each chart's own entries stay.
    assert!(svg(Chart::Phase, &result, false).contains("switching line"));
    assert!(svg(Chart::Response, &result, false).contains("target q_d"));
    assert!(svg(Chart::Robot, &result, false).contains("start pose q0"));
    // Ω is NPD's only: its legend lists the NPD contender alone.
    let omega = svg(Chart::Omega, &result, true);
    assert!(omega.contains("m = 1 rad") && omega.contains("NPD, eq. 4"));
    assert!(!omega.contains("PD, eq. 2"));
}

#[test]
fn a_lone_contender_is_named_in_every_title_and_the_line_up_in_the_subtitle() {
    let alone = run(
        json!({"mode": "serial", "steps": [1], "samples": 101, "tEnd": 4,
        "contenders": [{"law": "pd", "kv": [9, 9], "label": "PD, Kv·2"}]}),
    );
    for chart in Chart::ALL.into_iter().filter(|&c| c != Chart::Omega) {
        assert!(
            svg(chart, &alone, true).contains(", PD, Kv·2"),
            "{chart}: the title names the contender"
        );
    }
    let seraji = run(
        json!({"mode": "serial", "steps": [1], "samples": 101, "tEnd": 4,
        "contenders": [{"law": "seraji"}]}),
    );
    assert!(svg(Chart::Response, &seraji, true).contains("serial mode, Seraji"));
    assert_eq!(
        charts::subtitle::subtitle(&six()),
        "parallel mode · NPD, PD, PD, Kv·2, PID, Seraji and Lewis · PD, Kv·2: Kv = 9 · t end 4 s \
         · 101 samples"
    );
}
