//! The torque chart under the real-time controller of SPEC §12, read back from its SVG: a sampled
//! run is drawn as a staircase whose corners are at the control instants t_k = k/rate (not as
//! straight segments through the output grid), the staircase holds exactly the applied torques
//! the grid's `motors` carry, and a torque limit is drawn as ±limit lines labelled "limit"
//! where it binds.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::charts::{self, layout::Layout, torque, Chart, Options};
use sepa::controller::Law;
use sepa::experiment::{Experiment, ExperimentResult};
use sepa::robot::Mode;

fn run(configure: impl FnOnce(&mut Experiment)) -> ExperimentResult {
    let mut e = Experiment::playground_default(Mode::Parallel);
    configure(&mut e);
    e.run().unwrap()
}

/// The torque chart's SVG and its layout, at a width where one second is hundreds of pixels.
fn torque_svg(result: &ExperimentResult) -> (String, Layout) {
    let mut layout = None;
    let svg = charts::render_svg((1600, 500), |root| {
        layout = Some(charts::draw_with_layout(
            root,
            Chart::Torque,
            result,
            &Options::default(),
        )?);
        Ok(())
    })
    .unwrap();
    (svg, layout.unwrap())
}

/// The vertices (pixels) of every `<polyline>` stroked in `color` (e.g. "#1F77B4").
fn polylines(svg: &str, color: &str) -> Vec<Vec<(f64, f64)>> {
    svg.match_indices("<polyline ")
        .map(|(i, _)| &svg[i..i + svg[i..].find("/>").unwrap()])
        .filter(|tag| tag.contains(&format!("stroke=\"{color}\"")))
        .map(|tag| {
            let start = tag.find("points=\"").unwrap() + "points=\"".len();
            let end = start + tag[start..].find('"').unwrap();
            tag[start..end]
                .split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect()
        })
        .collect()
}

/// How many `<text>` elements read `content`.
fn count_texts(svg: &str, content: &str) -> usize {
    svg.split("<text ")
        .skip(1)
        .filter(|t| t[t.find('>').unwrap() + 1..t.find("</text>").unwrap()].trim() == content)
        .count()
}

/// The held value of a staircase at `t`: the value of the last period starting at or before `t`
/// (a staircase's even vertices start its periods).
fn held_at(stairs: &[(f64, f64)], t: f64) -> f64 {
    stairs
        .iter()
        .step_by(2)
        .take_while(|p| p.0 <= t)
        .last()
        .unwrap()
        .1
}

#[test]
fn a_sampled_run_is_drawn_as_steps_with_corners_at_the_control_instants() {
    // 20 Hz over 2 s: forty periods of 0.05 s, each ~18 px wide at this size, one step, PD
    // only (NPD's damping, held 50 ms, throws this arm off).
    let rate = 20.0;
    let result = run(|e| {
        e.study.set_laws(&[Law::Pd]);
        e.steps = vec![1.0];
        e.study.base.t_end = 2.0;
        e.study.base.control_rate = Some(rate);
    });
    let (svg, layout) = torque_svg(&result);
    // The one run's colour is the first step's (D3's #1f77b4).
    // (The legend's swatch is the two-point line.)
    let lines: Vec<_> = polylines(&svg, "#1F77B4")
        .into_iter()
        .filter(|l| l.len() > 2)
        .collect();
    assert_eq!(lines.len(), 2, "one curve per active motor (A, B)");
    for (panel, line) in layout.panels.iter().zip(&lines) {
        let [t0, t1] = panel.x_range;
        let seconds_per_px = (t1 - t0) / f64::from(panel.width);
        let mut verticals = 0;
        for w in line.windows(2) {
            let ((xa, ya), (xb, yb)) = (w[0], w[1]);
            // Every segment is horizontal or vertical: no straight line between grid samples.
            // The curve drawing simplifies a path to within SIMPLIFY_PX (half a device pixel),
            // so a run of one-pixel steps may become one segment one pixel out of level; a
            // straight line between grid samples would slope by more.
            assert!(xa == xb || (ya - yb).abs() <= 1.0, "a sloped segment {w:?}");
            verticals += usize::from(xa == xb && ya != yb);
        }
        assert!(
            verticals >= 5,
            "the held torque jumps at the instants ({verticals})"
        );
        for &(x, _) in line {
            let t = t0 + (x - f64::from(panel.x)) * seconds_per_px;
            let k = (t * rate).round();
            // plotters floors to the pixel column: within one pixel of k/rate (or tEnd).
            assert!(
                (t - k / rate).abs() <= 1.5 * seconds_per_px,
                "a corner at t = {t} s is not at a multiple of 1/rate"
            );
        }
    }
}

#[test]
fn the_staircase_holds_the_applied_torques_of_the_grid_and_the_delay() {
    // 20 Hz, two periods of delay: zero on [0, 0.1), then the law's torque of two periods before.
    let rate = 20.0;
    let result = run(|e| {
        e.study.set_laws(&[Law::Pd]);
        e.steps = vec![0.5];
        e.study.base.t_end = 1.0;
        e.study.base.control_rate = Some(rate);
        e.study.base.delay = 2;
    });
    let r = &result.runs[0].result;
    let hold = r.hold.as_ref().expect("a sampled run keeps its hold");
    assert_eq!(hold.instants.len(), 20);
    for (m, motor) in [&r.motors.a, &r.motors.b].into_iter().enumerate() {
        let stairs: Vec<_> = torque::staircase(hold, m, 1.0).collect();
        assert_eq!(stairs.first(), Some(&(0.0, 0.0)));
        assert_eq!(
            stairs[1],
            (2.0 / rate, 0.0),
            "the delayed start is one flat stretch"
        );
        assert_eq!(stairs.last().unwrap().0, 1.0);
        for &(t, _) in &stairs {
            assert_eq!(t, (t * rate).round() / rate, "corner at {t} s");
        }
        for (&t, &tau) in r.t.iter().zip(motor) {
            assert_eq!(held_at(&stairs, t), tau, "motor {m} at t = {t} s");
        }
    }
    // A continuous run has no hold: its curve is the grid's.
    let continuous = run(|e| e.steps = vec![0.5]);
    assert!(continuous.runs.iter().all(|r| r.result.hold.is_none()));
}

#[test]
fn a_binding_limit_is_drawn_and_labelled_in_each_panel() {
    // The paper's gains drive the default steps past 5 N·m: the limit binds.
    let limited = run(|e| e.study.base.torque_limit = Some([5.0, 5.0, 5.0]));
    let (svg, layout) = torque_svg(&limited);
    let labels = count_texts(&svg, "limit");
    assert_eq!(
        labels, 4,
        "±limit in each of the parallel mode's two panels"
    );
    assert_eq!(
        svg.matches("limit ±5 N·m").count(),
        2,
        "named in each title"
    );
    for panel in &layout.panels {
        let [lo, hi] = panel.y_range;
        assert!(
            lo < -5.0 && hi > 5.0,
            "{:?} shows both limits",
            panel.y_range
        );
    }
    // The limit lines lie at ±5 N·m: their pixel rows, mapped back through the layout.
    let dashes = polylines(&svg, "#9A1B1B");
    assert!(!dashes.is_empty());
    for line in &dashes {
        let y = line[0].1;
        assert!(line.iter().all(|p| p.1 == y), "a limit line is horizontal");
        let panel = layout
            .panels
            .iter()
            .find(|p| (line[0].0 as i32) >= p.x && (line[0].0 as i32) <= p.x + p.width)
            .unwrap();
        let [lo, hi] = panel.y_range;
        let v = lo + (f64::from(panel.y + panel.height) - y) / f64::from(panel.height) * (hi - lo);
        let px = (hi - lo) / f64::from(panel.height);
        assert!((v.abs() - 5.0).abs() <= 1.5 * px, "a limit line at {v} N·m");
    }
    // A limit far above the torques keeps the panels' scale and says so.
    let far = run(|e| e.study.base.torque_limit = Some([1e4, 1e4, 1e4]));
    let (svg, layout) = torque_svg(&far);
    assert_eq!(count_texts(&svg, "limit"), 0);
    assert_eq!(svg.matches("(off scale)").count(), 2);
    assert!(layout.panels.iter().all(|p| p.y_range[1] < 1e3));
    // No limit, no lines.
    let (svg, _) = torque_svg(&run(|_| {}));
    assert!(count_texts(&svg, "limit") == 0 && !svg.contains("#9A1B1B"));
}
