//! Sizes and scales: line widths and fonts scale, every text lies inside the figure at the page's
//! sizes and on a phone, and long titles wrap, shrink and cut.

use crate::results::{custom, default_result};
use crate::svg_reading::{assert_texts_inside, attr, hex, span, styled_texts, tags};
use sepa::charts::{self, style, Chart, ChartError, Options};
use sepa::controller::Law;
use sepa::experiment::ExperimentResult;
use sepa::robot::Mode;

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
                for text in texts {
                    let (from, to, limit) = span(&text, (w, h));
                    let body = &text.6;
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
