//! The uniformity map of a [`SweepResult`]: one heat map per law, side by side, of the worst
//! overshoot (%) of the two joints over the initial configuration d0 = q2 − q1 (rad, x axis)
//! and the step magnitude m (rad, y axis), on one shared colour scale with a colour bar.
//!
//! The paper's claim reads off it directly: fixed-gain PD (eq. 2) overshoots by an amount that
//! depends on d0 (M depends on nothing else), NPD (eq. 4) stays near zero everywhere.
//!
//! Colours are viridis (dark = no overshoot, yellow = the worst over all maps); the scale runs
//! from 0 to the largest overshoot rounded up to a round tick (about a tenth of the range), so
//! two maps in one figure compare by colour. Sizes are CSS pixels multiplied by `scale` (the device pixel ratio).
//!
//! # Reduced layout
//! An area below [`FULL_PANEL`] CSS px per map plus the bar's [`BAR_AREA`] in width, or below 200
//! CSS px in height (a phone, a narrow window), gets the compact layout instead of an error:
//! a one-line title, panel titles and axis descriptions in short words, smaller margins and label
//! areas, ticks farther apart, a narrower colour bar ([`COMPACT_BAR_AREA`]) headed "%". Only an
//! area below [`COMPACT_PANEL`] per map plus that bar, or 130 CSS px high, is
//! [`ChartError::TooSmall`].
//! The flat configurations of the linkage (SPEC §9, inferred from eq. 9) are marked on every
//! map: white dashed lines at d0 = 0 (the rhombus stretched, |P| = 2ℓ) and d0 = ±π (folded, P at
//! the base), where s = |sin d0| = 0, each labelled at the top of the map.

use super::style::{self, Axes, Dash, Sizes};
use super::{ChartError, Options};
use crate::controller::Law;
use crate::sweep::{SweepMap, SweepResult};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::ops::Range;

/// Viridis at nine evenly spaced points (matplotlib's table), interpolated linearly.
const VIRIDIS: [(u8, u8, u8); 9] = [
    (0x44, 0x01, 0x54),
    (0x48, 0x28, 0x78),
    (0x3e, 0x49, 0x89),
    (0x31, 0x68, 0x8e),
    (0x26, 0x82, 0x8e),
    (0x1f, 0x9e, 0x89),
    (0x35, 0xb7, 0x79),
    (0x6e, 0xce, 0x58),
    (0xfd, 0xe7, 0x25),
];

/// Width of the colour-bar strip with its labels (CSS pixels).
pub const BAR_AREA: f64 = 96.0;
/// The colour bar's width in the compact layout (CSS pixels).
pub const COMPACT_BAR_AREA: f64 = 50.0;
/// Least width of one heat map in the full layout (CSS pixels).
pub const FULL_PANEL: f64 = 160.0;
/// Least width of one heat map in the compact layout (CSS pixels).
pub const COMPACT_PANEL: f64 = 90.0;

/// The viridis colour of `x` in [0, 1] (clamped; NaN is the low end).
pub fn viridis(x: f64) -> RGBColor {
    let x = if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) };
    let pos = x * (VIRIDIS.len() - 1) as f64;
    let i = (pos.floor() as usize).min(VIRIDIS.len() - 2);
    let f = pos - i as f64;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    let mix = |p: u8, q: u8| (p as f64 + f * (q as f64 - p as f64)).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The shared colour scale: 0 to the worst overshoot of all maps, rounded up to a round tick
/// (0 to 1 % when nothing overshoots).
pub fn colour_range(sweep: &SweepResult) -> Range<f64> {
    let worst = sweep
        .maps
        .iter()
        .map(SweepMap::worst_overshoot_pct)
        .fold(0.0, f64::max);
    if worst <= 0.0 || !worst.is_finite() {
        return 0.0..1.0;
    }
    // Round up to a tick of about ten over the range, so little of the scale is unused.
    let ticks = style::linear_ticks(&(0.0..worst), 10);
    let step = match ticks.as_slice() {
        [a, b, ..] => b - a,
        _ => worst,
    };
    0.0..(worst / step).ceil() * step
}

/// The cell edges of a uniform axis: midpoints between values, half a spacing beyond the ends
/// (a one-point axis gets a width of 0.2 rad).
fn edges(values: &[f64]) -> Vec<f64> {
    let n = values.len();
    let h = if n > 1 {
        (values[n - 1] - values[0]) / (n - 1) as f64
    } else {
        0.2
    };
    let mut e: Vec<f64> = values.iter().map(|v| v - 0.5 * h).collect();
    e.push(values.last().map_or(0.5 * h, |v| v + 0.5 * h));
    e
}

fn law_title(law: Law) -> &'static str {
    match law {
        Law::Pd => "PD, eq. 2",
        Law::Npd => "NPD, eq. 4",
        Law::Pid => "PID",
        Law::Seraji => "Seraji",
        Law::Armstrong => "Armstrong",
        Law::Lewis => "Lewis",
    }
}

/// Where one heat map landed: its law and the absolute pixel ranges of its plotting area, whose
/// edges are the outer cell edges of the d0 axis (x) and of the step axis (y, increasing upwards).
/// The page uses it to find the cell under the pointer.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MapLayout {
    /// The map's law.
    pub controller: Law,
    /// Pixel columns of the plotting area, left to right.
    pub x: Range<i32>,
    /// Pixel rows of the plotting area, top to bottom.
    pub y: Range<i32>,
}

/// Draws the uniformity map of `sweep` onto `root` (cleared first): a title, one heat map per
/// map in `sweep.maps` order, and the colour bar on the right. Returns where each map landed.
///
/// # Errors
/// [`ChartError::Scale`] for a scale that is not finite or outside (0, 16],
/// [`ChartError::TooSmall`] for an area that cannot hold the panels, [`ChartError::Drawing`]
/// when the backend fails.
pub fn draw_uniformity<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    sweep: &SweepResult,
    scale: f64,
) -> Result<Vec<MapLayout>, ChartError> {
    if !(scale.is_finite() && scale > 0.0 && scale <= 16.0) {
        return Err(ChartError::Scale(scale));
    }
    let options = Options {
        scale,
        ..Options::default()
    };
    let sizes = Sizes::new(&options);
    let panels = sweep.maps.len().max(1);
    let (w, h) = root.dim_in_pixel();
    let need = |panel: f64, bar: f64, height: f64| {
        (
            (panel * scale) as u32 * panels as u32 + (bar * scale) as u32,
            (height * scale) as u32,
        )
    };
    let full = need(FULL_PANEL, BAR_AREA, 200.0);
    let compact = w < full.0 || h < full.1;
    let least = need(COMPACT_PANEL, COMPACT_BAR_AREA, 130.0);
    if w < least.0 || h < least.1 {
        return Err(ChartError::TooSmall {
            size: (w, h),
            need: least,
        });
    }
    let d = sweep.direction;
    let (sx, sy) = (super::response::signed(d[0]), super::response::signed(d[1]));
    let title = if compact {
        format!(
            "Worst overshoot, {} mode, step m·({sx}, {sy})",
            sweep.mode.name()
        )
    } else {
        format!(
            "Worst overshoot of q1, q2 over the workspace — {} mode, q0 = (0, d0), q_d = q0 + m·({sx}, {sy})",
            sweep.mode.name()
        )
    };
    let body = style::frame(root, &sizes, &title, &[], 1)?.remove(0);
    let (bw, _) = body.dim_in_pixel();
    let bar_css = if compact { COMPACT_BAR_AREA } else { BAR_AREA };
    let bar_w = sizes.px(bar_css).min(bw as i32 / 3) as u32;
    let (maps_area, bar_area) = body.split_horizontally(bw - bar_w);
    let colours = colour_range(sweep);
    let span = colours.end - colours.start;
    let x_edges = edges(&sweep.d0);
    let y_edges = edges(&sweep.steps);
    let x = x_edges[0]..*x_edges.last().unwrap_or(&1.0);
    let y = y_edges[0]..*y_edges.last().unwrap_or(&1.0);
    let mut plot_rows: Option<Range<i32>> = None;
    let mut layout = Vec::with_capacity(sweep.maps.len());
    for (area, map) in maps_area.split_evenly((1, panels)).iter().zip(&sweep.maps) {
        let worst = style::number((map.worst_overshoot_pct() * 100.0).round() / 100.0);
        let axes = if compact {
            Axes {
                title: format!("{}: {worst} %", map.controller.name().to_uppercase()),
                x_desc: "d0 (rad)".into(),
                y_desc: "m (rad)".into(),
                x: x.clone(),
                y: y.clone(),
            }
        } else {
            Axes {
                title: format!("{}: worst {worst} %", law_title(map.controller)),
                x_desc: "d0 = q2 − q1 at the start (rad)".into(),
                y_desc: "step magnitude m (rad)".into(),
                x: x.clone(),
                y: y.clone(),
            }
        };
        let mut chart = if compact {
            super::axes::compact_linear_panel(area, &sizes, &axes)?
        } else {
            style::linear_panel(area, &sizes, &axes)?
        };
        let cols = sweep.d0.len();
        chart.draw_series(map.overshoot_pct.iter().enumerate().map(|(k, &os)| {
            let (i, j) = (k / cols.max(1), k % cols.max(1));
            let colour = viridis((os - colours.start) / span);
            Rectangle::new(
                [(x_edges[j], y_edges[i]), (x_edges[j + 1], y_edges[i + 1])],
                colour.filled(),
            )
        }))?;
        flat_marks(&chart, &sizes)?;
        // The grid lines under the cells are hidden; redraw the frame of the plotting area.
        chart.draw_series(std::iter::once(Rectangle::new(
            [(x.start, y.start), (x.end, y.end)],
            ShapeStyle::from(&style::MUTED).stroke_width(sizes.stroke(1.0)),
        )))?;
        let (px, py) = chart.plotting_area().get_pixel_range();
        plot_rows.get_or_insert(py.clone());
        layout.push(MapLayout {
            controller: map.controller,
            x: px,
            y: py,
        });
    }
    if sweep.maps.is_empty() {
        maps_area.draw(&Text::new(
            "no maps to show",
            (sizes.px(20.0), sizes.px(40.0)),
            sizes.text(12.0, &style::MUTED),
        ))?;
    }
    let rows = plot_rows.unwrap_or_else(|| {
        let (_, bh) = body.dim_in_pixel();
        sizes.px(30.0)..bh as i32 - sizes.px(50.0)
    });
    colour_bar(&bar_area, &sizes, &colours, rows, compact)?;
    Ok(layout)
}

/// The linkage's flat configurations d0 = −π, 0, π (s = |sin d0| = 0, SPEC §9) with their labels.
pub const FLAT: [(f64, &str); 3] = [
    (-std::f64::consts::PI, "folded"),
    (0.0, "flat: stretched"),
    (std::f64::consts::PI, "folded"),
];

/// Draws [`FLAT`]'s lines (white, dashed) across a map and labels each at the top, white on a
/// dark backing so that it reads on any colour of the scale.
fn flat_marks<DB: DrawingBackend>(
    chart: &style::LinearChart<'_, DB>,
    sizes: &Sizes,
) -> Result<(), ChartError> {
    let (x, y) = (chart.x_range(), chart.y_range());
    let plot = chart.plotting_area();
    let (columns, _) = plot.get_pixel_range();
    let stroke = style::Stroke {
        color: WHITE,
        width: 1.5,
        dash: Dash::Dashed,
    };
    let font = sizes.font(10.0);
    let pad = sizes.px(2.0);
    for (d0, label) in FLAT {
        if !(x.start..=x.end).contains(&d0) {
            continue;
        }
        style::draw_points(chart, sizes, &[(d0, y.start), (d0, y.end)], stroke)?;
        // Inside the map: to the right of the line, or to its left near the right edge.
        let width = style::text_width(label, font) + 2 * pad;
        let (column, _) = chart.backend_coord(&(d0, y.end));
        let left = if column + sizes.px(3.0) + width > columns.end {
            -sizes.px(3.0) - width
        } else {
            sizes.px(3.0)
        };
        // Kept inside the map (a narrow one, the compact layout, has little room beside a line);
        // a map narrower than the label shows the line alone.
        let (lo, hi) = (columns.start - column, columns.end - column - width);
        if hi < lo {
            continue;
        }
        let left = left.clamp(lo, hi);
        let top = sizes.px(3.0);
        let height = font.round() as i32 + 2 * pad;
        plot.draw(
            &(EmptyElement::at((d0, y.end))
                + Rectangle::new(
                    [(left, top), (left + width, top + height)],
                    style::INK.mix(0.6).filled(),
                )
                + Text::new(
                    label.to_string(),
                    (left + pad, top + pad),
                    sizes
                        .text(10.0, &WHITE)
                        .pos(Pos::new(HPos::Left, VPos::Top)),
                )),
        )?;
    }
    Ok(())
}

/// The colour bar in `area`, spanning the absolute pixel rows `rows` of the heat maps.
fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    sizes: &Sizes,
    colours: &Range<f64>,
    rows: Range<i32>,
    compact: bool,
) -> Result<(), ChartError> {
    let root = area;
    let base = area.get_base_pixel().1;
    let (top, bottom) = (rows.start - base, rows.end - base);
    let left = sizes.px(if compact { 4.0 } else { 6.0 });
    let right = left + sizes.px(if compact { 10.0 } else { 16.0 });
    let height = (bottom - top).max(1);
    let steps = height.min(256);
    for s in 0..steps {
        let y1 = bottom - s * height / steps;
        let y0 = bottom - (s + 1) * height / steps;
        let c = viridis((s as f64 + 0.5) / steps as f64);
        root.draw(&Rectangle::new([(left, y0), (right, y1)], c.filled()))?;
    }
    root.draw(&Rectangle::new(
        [(left, top), (right, bottom)],
        ShapeStyle::from(&style::MUTED).stroke_width(sizes.stroke(1.0)),
    ))?;
    let span = colours.end - colours.start;
    let ticks = style::linear_ticks(colours, 5);
    let step = match ticks.as_slice() {
        [a, b, ..] => b - a,
        _ => span,
    };
    let label = sizes
        .text(11.0, &style::INK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    for v in ticks {
        let y = bottom - ((v - colours.start) / span * height as f64).round() as i32;
        root.draw(&PathElement::new(
            [(right, y), (right + sizes.px(4.0), y)],
            ShapeStyle::from(&style::MUTED).stroke_width(sizes.stroke(1.0)),
        ))?;
        root.draw(&Text::new(
            style::tick_label(v, step),
            (right + sizes.px(6.0), y),
            label.clone(),
        ))?;
    }
    root.draw(&Text::new(
        if compact { "%" } else { "overshoot (%)" },
        (0, top - sizes.px(8.0)),
        sizes
            .text(12.0, &style::INK)
            .pos(Pos::new(HPos::Left, VPos::Bottom)),
    ))?;
    Ok(())
}

/// The uniformity map of `sweep` as an SVG document of `size` pixels (width, height).
///
/// # Errors
/// As [`draw_uniformity`].
pub fn svg(sweep: &SweepResult, size: (u32, u32), scale: f64) -> Result<String, ChartError> {
    super::render_svg(size, |root| draw_uniformity(root, sweep, scale).map(drop))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::Mode;
    use crate::sweep::{Axis, Sweep};

    fn small() -> SweepResult {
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
        .run()
        .unwrap()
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
    }

    #[test]
    fn viridis_ends_and_clamps() {
        assert_eq!(viridis(0.0), RGBColor(0x44, 0x01, 0x54));
        assert_eq!(viridis(1.0), RGBColor(0xfd, 0xe7, 0x25));
        assert_eq!(viridis(-1.0), viridis(0.0));
        assert_eq!(viridis(f64::NAN), viridis(0.0));
        assert_eq!(viridis(0.5), RGBColor(0x26, 0x82, 0x8e));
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

    #[test]
    fn bad_scale_and_tiny_areas_are_errors() {
        let sweep = small();
        assert_eq!(svg(&sweep, (900, 400), 0.0), Err(ChartError::Scale(0.0)));
        assert!(matches!(
            svg(&sweep, (200, 100), 1.0),
            Err(ChartError::TooSmall { .. })
        ));
    }
}
