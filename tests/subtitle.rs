//! A figure carries its conditions (SPEC §15): every chart, with one to six contenders and the
//! controller as on the robot, from a narrow figure to a wide one, writes every subtitle line
//! inside the figure, below its panels, each line no wider than the figure by the charts' text
//! measure, and all of them together the whole subtitle; the SVG's white background covers the
//! whole document. Read back from the SVG backend.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::charts::layout::Layout;
use sepa::charts::style::{text_width, Sizes};
use sepa::charts::{self, subtitle, Chart, Options};
use sepa::contender::{Contender, CONTENDERS_MAX};
use sepa::controller::{Law, KV};
use sepa::experiment::{Experiment, ExperimentResult};
use sepa::robot::Mode;

/// Serial mode at 500 Hz with a delay, an encoder, a filter and a limit, `count` contenders
/// (the second with its own Kv and a label), one step, a short run.
fn crowded(count: usize) -> ExperimentResult {
    let mut e = Experiment::playground_default(Mode::Serial);
    e.study.base.control_rate = Some(500.0);
    e.study.base.delay = 1;
    e.study.base.encoder = Some(4096);
    e.study.base.velocity_filter_hz = Some(50.0);
    e.study.base.torque_limit = Some([20.0, 20.0, 10.0]);
    e.study.base.friction = [0.5, 0.0];
    e.study.base.load = [1.0, -1.0];
    e.study.base.t_end = 2.0;
    e.study.base.samples = 101;
    e.steps = vec![0.5];
    e.study.lineup = Law::ALL[..count]
        .iter()
        .map(|&l| Contender::of(l))
        .collect();
    if count > 1 {
        e.study.lineup[1] = Contender::of(Law::Pd)
            .with(KV, [9.0, 9.0])
            .labelled("PD, Kv·2");
    }
    e.run().unwrap()
}

/// The `<text>` elements of `svg` with their `y` and font size (entities decoded).
fn texts(svg: &str) -> Vec<(String, f64, f64)> {
    let attr = |tag: &str, name: &str| -> Option<f64> {
        let at = tag.find(&format!(" {name}=\""))? + name.len() + 3;
        tag[at..at + tag[at..].find('"')?].parse().ok()
    };
    svg.split("<text ")
        .skip(1)
        .filter_map(|t| {
            let (tag, rest) = t.split_once('>')?;
            let body = rest.split("</text>").next()?.trim();
            let body = body.replace("&apos;", "'").replace("&amp;", "&");
            Some((body, attr(tag, "y")?, attr(tag, "font-size")?))
        })
        .collect()
}

/// `s` without spaces and middle dots: what the lines of a wrapped subtitle keep in order.
fn ink(s: &str) -> String {
    s.chars().filter(|&c| c != ' ' && c != '·').collect()
}

#[test]
fn every_line_of_the_subtitle_is_inside_the_figure_below_its_panels_at_every_width() {
    let options = Options::default();
    let sizes = Sizes::new(&options);
    let margin = sizes.px(subtitle::MARGIN);
    for count in 1..=CONTENDERS_MAX {
        let result = crowded(count);
        let whole = subtitle::subtitle(&result);
        assert!(
            whole.contains("500 Hz, delay 1, encoder 4096, filter 50 Hz"),
            "{whole}"
        );
        for chart in Chart::ALL {
            for width in [240, 390, 640, 1000] {
                let size = (width, (width * 3 / 4).max(360));
                let mut layout = Layout::default();
                let svg = charts::render_svg(size, |root| {
                    layout = charts::draw_with_layout(root, chart, &result, &options)?;
                    Ok(())
                })
                .unwrap();
                let at = format!("{chart}, {count} contenders, {size:?}");
                let lines = &layout.subtitle;
                assert_eq!(
                    ink(&lines.concat()),
                    ink(&whole),
                    "{at}: the whole subtitle"
                );
                let band = subtitle::band(&sizes, lines.len()) as f64;
                let top = f64::from(size.1) - band;
                for p in &layout.panels {
                    assert!(
                        f64::from(p.y + p.height) < top,
                        "{at}: {p:?} above the band"
                    );
                }
                let drawn = texts(&svg);
                for line in lines {
                    let w = text_width(line, subtitle::font(&sizes));
                    assert!(w <= width as i32 - 2 * margin, "{at}: {line:?} is {w} px");
                    let (_, y, font) = drawn
                        .iter()
                        .find(|(t, y, _)| t == line && *y > top)
                        .unwrap_or_else(|| panic!("{at}: {line:?} drawn in the band"));
                    assert!(
                        y + font / 2.0 <= f64::from(size.1),
                        "{at}: {line:?} at y = {y}"
                    );
                }
                if width <= 390 {
                    assert!(lines.len() > 1, "{at}: wraps: {lines:?}");
                }
                let background = format!(
                    "<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" opacity=\"1\" fill=\"#FFFFFF\"",
                    size.0, size.1
                );
                assert!(svg.lines().nth(1).unwrap().starts_with(&background), "{at}");
            }
        }
    }
}

#[test]
fn a_default_figure_keeps_its_one_line_subtitle_and_band() {
    let result = Experiment::playground_default(Mode::Parallel)
        .run()
        .unwrap();
    let mut layout = Layout::default();
    let svg = charts::render_svg((900, 500), |root| {
        layout = charts::draw_with_layout(root, Chart::Phase, &result, &Options::default())?;
        Ok(())
    })
    .unwrap();
    assert_eq!(
        layout.subtitle,
        ["parallel mode · NPD and PD · the paper's gains"]
    );
    let (_, y, _) = texts(&svg)
        .into_iter()
        .find(|(t, _, _)| t == &layout.subtitle[0])
        .unwrap();
    assert_eq!(y, 492.0, "centred in the 16 px band");
}
