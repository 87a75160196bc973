//! The robot chart (`Chart::Robot`, SPEC §9) through the SVG backend: it draws in every mode
//! with the inferred-geometry caption and metre axes, the start pose has the mode's links (four
//! in the rhombus modes, two in `serial`), motor C is hollow (passive) in `parallel` only, every
//! run's end-effector path is in its step colour (the unfocused law as a ghost), and the layout
//! it returns has equal axis scaling and places the start pose's joints where they are drawn.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::charts::{self, robot, style, Chart, Options};
use sepa::controller::Law;
use sepa::experiment::{Experiment, ExperimentResult};
use sepa::linkage;
use sepa::robot::Mode;

fn result(mode: Mode, laws: Vec<Law>) -> ExperimentResult {
    let mut e = Experiment::playground_default(mode);
    e.study.set_laws(&laws);
    e.steps = vec![0.5, 1.5];
    e.study.base.samples = 301;
    e.run().unwrap()
}

fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    let len = tag[start..].find('"')?;
    Some(&tag[start..start + len])
}

fn tags<'a>(svg: &'a str, name: &str) -> Vec<&'a str> {
    let open = format!("<{name} ");
    svg.match_indices(&open)
        .map(|(i, _)| &svg[i..i + svg[i..].find('>').unwrap()])
        .collect()
}

fn hex(c: plotters::style::RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

fn number(tag: &str, name: &str) -> f64 {
    attr(tag, name).unwrap().parse().unwrap()
}

#[test]
fn the_robot_draws_its_mode_with_the_caption_and_metre_axes() {
    for mode in Mode::ALL {
        let r = result(mode, vec![Law::Npd, Law::Pd]);
        let svg = charts::svg(Chart::Robot, &r, (760, 720), &Options::default()).unwrap();
        assert!(svg.contains("linkage inferred from eq. 9"), "{mode:?}");
        assert!(svg.contains("x (m)") && svg.contains("y (m)"));
        assert!(svg.contains(mode.name()));
        // The start pose's links: 4 px wide, in the start colour (the legend's swatch is 3 px).
        let start = hex(robot::START);
        let links = tags(&svg, "polyline")
            .into_iter()
            .filter(|t| attr(t, "stroke") == Some(start.as_str()))
            .filter(|t| attr(t, "stroke-width") == Some("4"))
            .count();
        let want = if mode == Mode::Serial { 2 } else { 4 };
        assert_eq!(links, want, "{mode:?} links");
        // Motors: filled squares for active ones, a hollow one for motor C in parallel only.
        let hollow = tags(&svg, "rect")
            .into_iter()
            .filter(|t| attr(t, "fill") == Some("none"))
            .filter(|t| attr(t, "stroke") == Some(hex(style::INK).as_str()))
            .count();
        let active = mode.active_motors();
        assert_eq!(hollow, usize::from(!active[2]), "{mode:?} motor C");
        // Every run's end-effector path in its step colour; PD (not focused) as a ghost.
        for i in 0..2 {
            let colour = hex(style::step_color(i));
            let solid = tags(&svg, "polyline")
                .into_iter()
                .filter(|t| attr(t, "stroke") == Some(colour.as_str()))
                .filter(|t| attr(t, "stroke-width") == Some("2"))
                .count();
            assert!(
                solid >= 2,
                "{mode:?} step {i}: the path and the legend swatch"
            );
        }
    }
}

#[test]
fn the_layout_has_equal_scaling_and_maps_the_joints_where_they_are_drawn() {
    for mode in Mode::ALL {
        let r = result(mode, vec![Law::Npd]);
        for (size, scale) in [((760, 720), 1.0), ((1100, 520), 1.0), ((1200, 1000), 2.0)] {
            let options = Options {
                scale,
                ..Options::default()
            };
            let mut layout = None;
            let svg = charts::render_svg(size, |root| {
                layout = Some(charts::draw_with_layout(root, Chart::Robot, &r, &options)?);
                Ok(())
            })
            .unwrap();
            let panel = layout.unwrap().panels[0];
            let mx = (panel.x_range[1] - panel.x_range[0]) / f64::from(panel.width);
            let my = (panel.y_range[1] - panel.y_range[0]) / f64::from(panel.height);
            assert!(
                (mx / my - 1.0).abs() < 1e-9,
                "{mode:?} {size:?}: {mx} vs {my} m/px"
            );
            // The whole workspace |P| ≤ 2 m is inside the plot.
            assert!(panel.x_range[0] <= -2.0 && panel.x_range[1] >= 2.0);
            assert!(panel.y_range[0] <= -2.0 && panel.y_range[1] >= 2.0);
            // The motor squares are centred on A and C of the start pose.
            let pose = linkage::pose(mode, r.experiment.study.base.q0);
            let squares: Vec<(f64, f64)> = tags(&svg, "rect")
                .into_iter()
                .filter(|t| attr(t, "fill") == Some("#FFFFFF"))
                .filter(|t| number(t, "width") < 40.0)
                .map(|t| {
                    let (w, h) = (number(t, "width"), number(t, "height"));
                    (number(t, "x") + w / 2.0, number(t, "y") + h / 2.0)
                })
                .collect();
            for joint in [pose.a, pose.c] {
                let (px, py) = panel.to_pixel((joint[0], joint[1]));
                assert!(
                    squares
                        .iter()
                        .any(|&(x, y)| (x - px).abs() <= 1.0 && (y - py).abs() <= 1.0),
                    "{mode:?} {size:?}: no square at ({px}, {py}) among {squares:?}"
                );
            }
        }
    }
}

#[test]
fn every_chart_reports_its_panels_and_robot_is_a_chart_name() {
    let r = result(Mode::Parallel, vec![Law::Npd]);
    for chart in Chart::ALL {
        let mut layout = None;
        charts::render_svg((900, 500), |root| {
            layout = Some(charts::draw_with_layout(
                root,
                chart,
                &r,
                &Options::default(),
            )?);
            Ok(())
        })
        .unwrap();
        let n = layout.unwrap().panels.len();
        // Parallel: two joints, two acting motors (A, B), one V panel, one robot.
        let expected = match chart {
            Chart::Lyapunov | Chart::Robot => 1,
            _ => 2,
        };
        assert_eq!(n, expected, "{chart}");
    }
    assert_eq!("robot".parse::<Chart>().unwrap(), Chart::Robot);
    assert!("nyquist"
        .parse::<Chart>()
        .unwrap_err()
        .to_string()
        .ends_with("lyapunov, robot"));
}
