//! Unit tests of the uniformity map: panels per contender, colour scales, axes, flat marks.

use super::*;
use crate::robot::Mode;
use crate::sweep::{Axis, Sweep};

fn small() -> SweepResult {
    small_sweep().run().unwrap()
}

#[test]
fn flat_configurations_are_marked_where_d0_is_0_and_plus_minus_pi() {
    let sweep = Sweep {
        d0: Axis {
            min: -std::f64::consts::PI,
            max: std::f64::consts::PI,
            count: 5,
        },
        steps: Axis {
            min: 0.5,
            max: 1.0,
            count: 2,
        },
        ..Sweep::new(Mode::Parallel)
    }
    .run()
    .unwrap();
    let mut layout = Vec::new();
    let svg = super::super::render_svg((900, 400), |root| {
        layout = draw_uniformity(root, &sweep, 1.0)?;
        Ok(())
    })
    .unwrap();
    // The cells' edges run half a cell beyond ±π: the data range of the map's columns.
    let edges = edges(&sweep.d0);
    let (lo, hi) = (edges[0], edges[edges.len() - 1]);
    let mut columns: Vec<f64> = svg
        .match_indices("<polyline ")
        .map(|(i, _)| &svg[i..i + svg[i..].find('>').unwrap()])
        .filter(|tag| tag.contains("stroke=\"#FFFFFF\""))
        .filter_map(|tag| {
            let start = tag.find("points=\"").unwrap() + 8;
            let points = &tag[start..start + tag[start..].find('"').unwrap()];
            let xs: Vec<f64> = points
                .split_whitespace()
                .map(|p| p.split_once(',').unwrap().0.parse().unwrap())
                .collect();
            xs.windows(2).all(|w| w[0] == w[1]).then(|| xs[0])
        })
        .collect();
    columns.sort_by(f64::total_cmp);
    columns.dedup();
    let expected: Vec<f64> = layout
        .iter()
        .flat_map(|m| {
            FLAT.iter().map(move |&(d0, _)| {
                let width = f64::from(m.x.end - 1 - m.x.start);
                f64::from(m.x.start) + (d0 - lo) / (hi - lo) * width
            })
        })
        .collect();
    assert_eq!(columns.len(), expected.len(), "{columns:?} vs {expected:?}");
    for (c, e) in columns.iter().zip(&expected) {
        assert!(
            (c - e).abs() <= 1.0,
            "a flat line at column {c}, expected {e}"
        );
    }
    assert_eq!(
        svg.matches("flat: stretched").count(),
        2,
        "one label per map"
    );
    assert_eq!(svg.matches("folded").count(), 4);
    // Wide maps: all three labels, inside the map, none over another.
    for m in &layout {
        let texts: Vec<&str> = m.labels.iter().map(|l| l.text.as_str()).collect();
        assert_eq!(texts, ["folded", "flat: stretched", "folded"]);
        labels_apart_and_inside(m);
    }
}

/// A map's labels: each box inside the plotting area and wide enough for its text, no two meeting.
fn labels_apart_and_inside(m: &MapLayout) {
    for (i, a) in m.labels.iter().enumerate() {
        assert!(
            a.x.start >= m.x.start && a.x.end <= m.x.end && a.y.start >= m.y.start,
            "{a:?} inside {m:?}"
        );
        assert!(a.x.end - a.x.start >= super::super::text::text_width(&a.text, 10.0));
        for b in &m.labels[i + 1..] {
            assert!(
                a.x.end <= b.x.start || b.x.end <= a.x.start,
                "{a:?} meets {b:?}"
            );
        }
    }
}

#[test]
fn narrow_maps_drop_or_shorten_labels_rather_than_overlap_them() {
    let sweep = Sweep {
        d0: Axis {
            min: -std::f64::consts::PI,
            max: std::f64::consts::PI,
            count: 8,
        },
        ..small_sweep()
    }
    .run()
    .unwrap();
    // A phone's map (334 × 250 CSS px), and narrower, down to the compact layout's least.
    for width in [334, 300, 260, 240] {
        let (_, layout) = layout_of(&sweep, (width, 250), ColourScale::Shared);
        assert_eq!(layout.len(), 2, "at {width} px");
        for m in &layout {
            labels_apart_and_inside(m);
            // Its label kept whenever the map is wide enough for "stretched".
            if m.x.end - m.x.start >= super::super::text::text_width("stretched", 10.0) + 4 {
                assert!(
                    m.labels.iter().any(|l| l.text.ends_with("stretched")),
                    "at {width} px the stretched configuration keeps its label: {:?}",
                    m.labels
                );
            }
        }
    }
}

#[test]
fn the_scale_is_shared_and_covers_the_worst_cell() {
    let sweep = small();
    let range = colour_range(&sweep);
    let worst = sweep.maps[0].worst_overshoot_pct();
    assert_eq!(range.start, 0.0);
    assert!(
        range.end >= worst && range.end < 1.5 * worst,
        "{range:?} {worst}"
    );
}

#[test]
fn svg_has_a_cell_per_map_entry_titles_and_the_colour_bar() {
    let sweep = small();
    let svg = svg(&sweep, (1100, 480), 1.0).unwrap();
    assert!(svg.contains("PD, eq. 2: worst") && svg.contains("NPD, eq. 4: worst"));
    assert!(svg.contains("overshoot (%)") && svg.contains("step magnitude m (rad)"));
    // The worst PD cell is drawn in the top colour of the scale or close to it.
    let top = viridis(sweep.maps[0].worst_overshoot_pct() / colour_range(&sweep).end);
    let hex = format!("#{:02X}{:02X}{:02X}", top.0, top.1, top.2);
    assert!(svg.to_uppercase().contains(&hex), "{hex}");
    let rects = svg.matches("<rect").count();
    assert!(rects >= 2 * 12, "{rects} rects");
}

/// A small serial sweep of `laws`, each labelled "<law> #<i>" when `labelled`.
fn lineup(laws: &[Law], labelled: bool) -> SweepResult {
    use crate::contender::Contender;
    let contenders = laws
        .iter()
        .enumerate()
        .map(|(i, &law)| {
            let mut c = Contender::of(law);
            c.label = labelled.then(|| format!("{} #{i}", law.name()));
            c
        })
        .collect();
    let mut sweep = small_sweep();
    sweep.study.base = crate::Scenario {
        samples: 101,
        t_end: 5.0,
        ..Sweep::new(Mode::Serial).study.base
    };
    sweep.study.lineup = contenders;
    sweep.run().unwrap()
}

fn small_sweep() -> Sweep {
    Sweep {
        d0: Axis {
            min: -3.0,
            max: 3.0,
            count: 4,
        },
        steps: Axis {
            min: 0.5,
            max: 2.0,
            count: 3,
        },
        ..Sweep::new(Mode::Serial)
    }
}

fn layout_of(
    sweep: &SweepResult,
    size: (u32, u32),
    colours: ColourScale,
) -> (String, Vec<MapLayout>) {
    let mut layout = Vec::new();
    let options = MapOptions {
        scale: 1.0,
        colours,
    };
    let svg = super::super::render_svg(size, |root| {
        layout = draw_uniformity_with(root, sweep, &options)?;
        Ok(())
    })
    .unwrap();
    (svg, layout)
}

#[test]
fn one_panel_per_contender_titled_by_its_label_wrapping_into_rows() {
    let three = lineup(&[Law::Npd, Law::Pd, Law::Pid], true);
    let (svg, layout) = layout_of(&three, (1100, 480), ColourScale::Shared);
    assert_eq!(layout.len(), 3);
    for (m, l) in three.maps.iter().zip(&layout) {
        assert_eq!(l.contender, m.contender);
        assert!(
            svg.contains(&format!("{}: worst", m.contender)),
            "{}",
            m.contender
        );
    }
    // Three side by side in one row, left to right.
    assert!(layout
        .windows(2)
        .all(|w| w[0].x.end <= w[1].x.start && w[0].y == w[1].y));
    // Six wrap into two rows of three (panels holding a larger square than one row of six).
    let six = lineup(&Law::ALL[..6], false);
    let (svg, layout) = layout_of(&six, (1100, 480), ColourScale::Shared);
    assert_eq!(layout.len(), 6);
    assert!(svg.contains("Lewis: worst") && svg.contains("NPD, eq. 4: worst"));
    assert_eq!(layout[0].y, layout[2].y);
    assert!(layout[2].y.end <= layout[3].y.start, "{layout:?}");
    assert_eq!(layout[0].x, layout[3].x);
    assert_eq!(
        arrange(6, 1100.0, 480.0, ColourScale::Shared),
        Some(Arrangement {
            columns: 3,
            rows: 2,
            compact: false
        })
    );
    // A phone keeps the compact layout.
    let phone = arrange(2, 336.0, 252.0, ColourScale::Shared).unwrap();
    assert_eq!((phone.columns, phone.compact), (2, true));
    // The row edges of each map run from its bottom to its top, one per row boundary.
    for l in &layout {
        assert_eq!(l.rows.len(), six.steps.len() + 1);
        assert_eq!(
            (l.rows[0], *l.rows.last().unwrap()),
            (l.y.end - 1, l.y.start)
        );
    }
}

#[test]
fn per_map_scales_cover_each_maps_worst_cell_and_show_it_bright() {
    let sweep = lineup(&[Law::Pd, Law::Npd], false);
    let shared = colour_ranges(&sweep, ColourScale::Shared);
    let per = colour_ranges(&sweep, ColourScale::PerMap);
    let worst: Vec<f64> = sweep
        .maps
        .iter()
        .map(SweepMap::worst_overshoot_pct)
        .collect();
    assert!(worst[1] > 0.0 && worst[1] < worst[0] / 3.0, "{worst:?}");
    for (k, w) in worst.iter().enumerate() {
        assert!(
            per[k].start == 0.0 && per[k].end >= *w && per[k].end < 1.5 * w,
            "{per:?}"
        );
        assert_eq!(shared[k], colour_range(&sweep));
    }
    // NPD's worst cell: dark on the shared scale, near the top of its own.
    let hex = |c: RGBColor| format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2);
    let npd_per = viridis(worst[1] / per[1].end);
    let npd_shared = viridis(worst[1] / shared[1].end);
    assert!(worst[1] / per[1].end > 0.66 && worst[1] / shared[1].end < 0.34);
    let (per_svg, _) = layout_of(&sweep, (1100, 480), ColourScale::PerMap);
    let (shared_svg, _) = layout_of(&sweep, (1100, 480), ColourScale::Shared);
    assert!(per_svg.to_uppercase().contains(&hex(npd_per)));
    assert!(shared_svg.to_uppercase().contains(&hex(npd_shared)));
    assert!(!shared_svg.to_uppercase().contains(&hex(npd_per)));
    // One bar per map, headed "%"; the shared one headed in words.
    assert_eq!(per_svg.matches(">\n%\n</text>").count(), 2);
    assert_eq!(shared_svg.matches("overshoot (%)").count(), 1);
}

#[test]
fn a_rate_axis_is_labelled_and_drawn_on_a_log_scale() {
    use crate::sweep::{Quantity, YAxis};
    let sweep = Sweep {
        y_axis: Some(YAxis {
            quantity: Quantity::ControlRate,
            values: vec![50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0],
        }),
        study: crate::study::Study {
            base: crate::Scenario {
                samples: 101,
                t_end: 3.0,
                ..Sweep::new(Mode::Parallel).study.base
            },
            ..Sweep::new(Mode::Parallel).study
        },
        d0: Axis {
            min: -3.0,
            max: 3.0,
            count: 3,
        },
        ..Sweep::new(Mode::Parallel)
    }
    .run()
    .unwrap();
    assert!(log_rows(&sweep));
    let (svg, layout) = layout_of(&sweep, (1100, 480), ColourScale::Shared);
    assert!(svg.contains("control rate (Hz)") && svg.contains("and the control rate"));
    // Row edges at the geometric means of neighbours: rows 0, 1, 4, 5 span a factor 2 each,
    // rows 2 and 3 a factor √5, so they are ln √5 / ln 2 = 1.16 times as tall.
    let r = &layout[0].rows;
    let h: Vec<f64> = r.windows(2).map(|w| f64::from(w[0] - w[1])).collect();
    for k in [1, 4, 5] {
        assert!((h[k] - h[0]).abs() <= 1.0, "{h:?}");
    }
    let expected = 5f64.sqrt().ln() / 2f64.ln();
    for k in [2, 3] {
        assert!((h[k] / h[0] - expected).abs() < 0.04, "{h:?}");
    }
    // A step axis stays linear whatever its span.
    assert!(!log_rows(&small()));
}

#[test]
fn bad_scale_and_tiny_areas_are_errors() {
    let sweep = small();
    assert_eq!(svg(&sweep, (900, 400), 0.0), Err(ChartError::Scale(0.0)));
    assert!(matches!(
        svg(&sweep, (200, 100), 1.0),
        Err(ChartError::TooSmall { .. })
    ));
}
