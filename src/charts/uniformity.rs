//! The uniformity map of a [`SweepResult`]: one heat map per contender (its label as the
//! panel's title), of the worst overshoot (%) of the two joints over the initial configuration
//! d0 = q2 − q1 (rad, x axis) and the rows of the sweep (y axis): the step magnitude m (rad), or
//! the control rate (Hz), the encoder's counts per revolution or the torque limit (N·m) of a
//! [`crate::sweep::YAxis`], on a log axis when its values span 10× or more.
//!
//! The paper's claim reads off it directly: fixed-gain PD (eq. 2) overshoots by an amount that
//! depends on d0 (M depends on nothing else), NPD (eq. 4) stays near zero everywhere; over a
//! control-rate axis, where the sampled law stops being overshoot-free.
//!
//! Colours are viridis (dark = no overshoot, yellow = the worst), on one scale shared by every
//! map with one colour bar (maps compare by colour), or one scale and bar per map
//! ([`ColourScale`]: a map that barely overshoots still shows where); a scale runs from 0 to the
//! worst overshoot rounded up to a round tick (about a tenth of the range). Sizes are CSS
//! pixels multiplied by `scale` (the device pixel ratio).
//!
//! # Panels and the reduced layout
//! The maps fill a grid of columns × rows in `sweep.maps` order, the arrangement whose panels
//! hold the largest square ([`arrange`]), each at least [`FULL_PANEL`] CSS px wide (plus its bar
//! when per map) and 200 CSS px a row, the shared bar's [`BAR_AREA`] beside them. An area too
//! small for that (a phone, a narrow window) gets the compact layout instead of an error: a
//! one-line title, panel titles and axis descriptions in short words, smaller margins and label
//! areas, ticks farther apart, narrower colour bars ([`COMPACT_BAR_AREA`]) headed "%", at least
//! [`COMPACT_PANEL`] wide and 130 CSS px a row. Only an area that cannot hold even that is
//! [`ChartError::TooSmall`].
//!
//! The flat configurations of the linkage (SPEC §9, inferred from eq. 9) are marked on every
//! map: white dashed lines at d0 = 0 (the rhombus stretched, |P| = 2ℓ) and d0 = ±π (folded, P at
//! the base), where s = |sin d0| = 0, each labelled at the top of the map.

use super::colour_scale::colour_bar;
pub use super::colour_scale::{colour_range, colour_ranges, viridis, ColourScale};
use super::style::{self, Axes, Dash, Sizes};
use super::{ChartError, Options};
use crate::controller::Law;
use crate::sweep::{Quantity, SweepMap, SweepResult};
use plotters::coord::ranged1d::Ranged;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::ops::Range;

/// Width of the shared colour-bar strip with its labels (CSS pixels).
pub const BAR_AREA: f64 = 96.0;
/// Width of a map's own colour bar with its labels, per map (CSS pixels).
pub const MAP_BAR_AREA: f64 = 58.0;
/// A colour bar's width in the compact layout (CSS pixels).
pub const COMPACT_BAR_AREA: f64 = 50.0;
/// Least width of one heat map in the full layout (CSS pixels).
pub const FULL_PANEL: f64 = 160.0;
/// Least width of one heat map in the compact layout (CSS pixels).
pub const COMPACT_PANEL: f64 = 90.0;
/// Least height of a row of heat maps in the full layout (CSS pixels).
const FULL_ROW: f64 = 200.0;
/// Least height of a row of heat maps in the compact layout (CSS pixels).
const COMPACT_ROW: f64 = 130.0;

/// How the map is drawn: the device pixel ratio and the colour scale.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MapOptions {
    /// CSS pixel → device pixel factor, in (0, 16].
    pub scale: f64,
    /// One colour scale for every map, or one per map.
    pub colours: ColourScale,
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

/// The cell edges of increasing `values` spaced any way: midpoints between neighbours, half the
/// neighbouring spacing beyond the ends; a lone value gets ±20 % of itself.
fn uneven_edges(values: &[f64]) -> Vec<f64> {
    match values {
        [] => vec![0.0, 1.0],
        [v] => vec![v - 0.2 * v.abs().max(0.5), v + 0.2 * v.abs().max(0.5)],
        _ => {
            let n = values.len();
            let mut e = vec![values[0] - 0.5 * (values[1] - values[0])];
            e.extend(values.windows(2).map(|w| 0.5 * (w[0] + w[1])));
            e.push(values[n - 1] + 0.5 * (values[n - 1] - values[n - 2]));
            e
        }
    }
}

/// Whether the rows of `sweep` are drawn on a log axis: a quantity other than the step whose
/// values span 10× or more.
pub fn log_rows(sweep: &SweepResult) -> bool {
    let v = &sweep.y_axis.values;
    sweep.y_axis.quantity != Quantity::Step
        && v.first().is_some_and(|&lo| lo > 0.0)
        && v.last()
            .zip(v.first())
            .is_some_and(|(hi, lo)| hi / lo >= 10.0)
}

/// The row edges of `sweep` in data units: linear midpoints, or geometric ones on a log axis.
fn row_edges(sweep: &SweepResult) -> Vec<f64> {
    let v = &sweep.y_axis.values;
    if log_rows(sweep) {
        let logs: Vec<f64> = v.iter().map(|x| x.ln()).collect();
        uneven_edges(&logs).into_iter().map(f64::exp).collect()
    } else if sweep.y_axis.quantity == Quantity::Step {
        edges(v)
    } else {
        uneven_edges(v)
    }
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

/// A map's panel title: its contender's label (the law's name with its equation when it has no
/// label of its own) and its worst overshoot.
fn panel_title(map: &SweepMap, compact: bool) -> String {
    let worst = style::number((map.worst_overshoot_pct() * 100.0).round() / 100.0);
    let labelled = map.contender != map.controller.name();
    match (compact, labelled) {
        (_, true) => format!(
            "{}: {}{worst} %",
            map.contender,
            ["worst ", ""][compact as usize]
        ),
        (true, false) => format!("{}: {worst} %", map.controller.name().to_uppercase()),
        (false, false) => format!("{}: worst {worst} %", law_title(map.controller)),
    }
}

/// Where one heat map landed: its contender and the absolute pixel ranges of its plotting area,
/// whose edges are the outer cell edges of the d0 axis (x) and of the rows (y, increasing
/// upwards), and the pixel row of every row edge. The page uses it to find the cell under the
/// pointer.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MapLayout {
    /// The map's law.
    pub controller: Law,
    /// The map's contender (its label, or the law's name).
    pub contender: String,
    /// Pixel columns of the plotting area, left to right.
    pub x: Range<i32>,
    /// Pixel rows of the plotting area, top to bottom.
    pub y: Range<i32>,
    /// The pixel row of each edge between the sweep's rows, from the bottom edge of row 0 to
    /// the top edge of the last row (rows of a log or uneven axis differ in height).
    pub rows: Vec<i32>,
}

/// How the maps are laid out: `columns` × `rows` panels, full or compact.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Arrangement {
    /// Panels per row.
    pub columns: usize,
    /// Rows of panels.
    pub rows: usize,
    /// The compact layout (see the module doc).
    pub compact: bool,
}

/// The arrangement of `n` maps in an area of `width` × `height` CSS px: the full layout if any
/// arrangement fits it, else the compact one; among those that fit, the one whose panels hold
/// the largest square (ties: the fewest empty places, then the fewest rows). `None` if not even the compact layout fits.
pub fn arrange(n: usize, width: f64, height: f64, colours: ColourScale) -> Option<Arrangement> {
    let n = n.max(1);
    [false, true].into_iter().find_map(|compact| {
        let (panel, row, bar) = if compact {
            (COMPACT_PANEL, COMPACT_ROW, COMPACT_BAR_AREA)
        } else {
            (FULL_PANEL, FULL_ROW, BAR_AREA)
        };
        let (shared, per) = match colours {
            ColourScale::Shared => (bar, 0.0),
            ColourScale::PerMap => (0.0, if compact { bar } else { MAP_BAR_AREA }),
        };
        (1..=n)
            .filter_map(|columns| {
                let rows = n.div_ceil(columns);
                let w = (width - shared) / columns as f64 - per;
                let h = height / rows as f64;
                (w >= panel && h >= row).then_some((columns, rows, w.min(h)))
            })
            // The largest square; then the fewest empty places; then the fewest rows.
            .max_by(|a, b| {
                let empty = |c: &(usize, usize, f64)| c.0 * c.1 - n;
                a.2.total_cmp(&b.2)
                    .then(empty(b).cmp(&empty(a)))
                    .then(a.0.cmp(&b.0))
            })
            .map(|(columns, rows, _)| Arrangement {
                columns,
                rows,
                compact,
            })
    })
}

/// Draws the uniformity map of `sweep` onto `root` (cleared first) on one shared colour scale:
/// [`draw_uniformity_with`] with [`ColourScale::Shared`].
///
/// # Errors
/// As [`draw_uniformity_with`].
pub fn draw_uniformity<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    sweep: &SweepResult,
    scale: f64,
) -> Result<Vec<MapLayout>, ChartError> {
    let options = MapOptions {
        scale,
        colours: ColourScale::Shared,
    };
    draw_uniformity_with(root, sweep, &options)
}

/// The figure's title: the mode and the step, and what the rows vary.
fn figure_title(sweep: &SweepResult, compact: bool) -> String {
    let d = sweep.direction;
    let (sx, sy) = (super::response::signed(d[0]), super::response::signed(d[1]));
    let mode = sweep.mode.name();
    let quantity = sweep.y_axis.quantity;
    if quantity == Quantity::Step {
        return if compact {
            format!("Worst overshoot, {mode} mode, step m·({sx}, {sy})")
        } else {
            format!(
                "Worst overshoot of q1, q2 over the workspace — {mode} mode, q0 = (0, d0), q_d = q0 + m·({sx}, {sy})"
            )
        };
    }
    let m = style::number(sweep.steps.first().copied().unwrap_or(f64::NAN));
    let noun = match quantity {
        Quantity::ControlRate => "control rate",
        Quantity::Encoder => "encoder resolution",
        Quantity::TorqueLimit => "torque limit",
        Quantity::Step => "step",
    };
    if compact {
        format!("Worst overshoot by {noun}, {mode}, step {m}·({sx}, {sy})")
    } else {
        format!(
            "Worst overshoot of q1, q2 over the workspace and the {noun} — {mode} mode, q0 = (0, d0), q_d = q0 + {m}·({sx}, {sy}) rad"
        )
    }
}

/// Draws the uniformity map of `sweep` onto `root` (cleared first): a title, one heat map per
/// map in `sweep.maps` order (wrapped into rows, [`arrange`]), and the colour bar on the right
/// (shared) or one beside each map (per map). Returns where each map landed.
///
/// # Errors
/// [`ChartError::Scale`] for a scale that is not finite or outside (0, 16],
/// [`ChartError::TooSmall`] for an area that cannot hold the panels, [`ChartError::Drawing`]
/// when the backend fails.
pub fn draw_uniformity_with<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    sweep: &SweepResult,
    map_options: &MapOptions,
) -> Result<Vec<MapLayout>, ChartError> {
    let scale = map_options.scale;
    if !(scale.is_finite() && scale > 0.0 && scale <= 16.0) {
        return Err(ChartError::Scale(scale));
    }
    let options = Options {
        scale,
        ..Options::default()
    };
    let sizes = Sizes::new(&options);
    let per_map = map_options.colours == ColourScale::PerMap;
    let n = sweep.maps.len().max(1);
    let (w, h) = root.dim_in_pixel();
    let Some(arrangement) = arrange(n, w as f64 / scale, h as f64 / scale, map_options.colours)
    else {
        let bars = if per_map { n as f64 } else { 1.0 };
        return Err(ChartError::TooSmall {
            size: (w, h),
            need: (
                ((COMPACT_PANEL * n as f64 + COMPACT_BAR_AREA * bars) * scale) as u32,
                (COMPACT_ROW * scale) as u32,
            ),
        });
    };
    let compact = arrangement.compact;
    let body = style::frame(root, &sizes, &figure_title(sweep, compact), &[], 1)?.remove(0);
    let (bw, _) = body.dim_in_pixel();
    let bar_css = if compact { COMPACT_BAR_AREA } else { BAR_AREA };
    let (maps_area, shared_bar) = if per_map {
        (body.clone(), None)
    } else {
        let bar_w = sizes.px(bar_css).min(bw as i32 / 3) as u32;
        let (maps, bar) = body.split_horizontally(bw - bar_w);
        (maps, Some(bar))
    };
    let ranges = colour_ranges(sweep, map_options.colours);
    let x_edges = edges(&sweep.d0);
    let y_edges = row_edges(sweep);
    let quantity = sweep.y_axis.quantity;
    let axes = |map: &SweepMap| {
        let x = x_edges[0]..*x_edges.last().unwrap_or(&1.0);
        let y = y_edges[0]..*y_edges.last().unwrap_or(&1.0);
        let title = panel_title(map, compact);
        if compact {
            let (x_desc, y_desc) = ("d0 (rad)".into(), quantity.short().into());
            Axes {
                title,
                x_desc,
                y_desc,
                x,
                y,
            }
        } else {
            let x_desc = "d0 = q2 − q1 at the start (rad)".into();
            Axes {
                title,
                x_desc,
                y_desc: quantity.describe().into(),
                x,
                y,
            }
        }
    };
    let cells = maps_area.split_evenly((arrangement.rows, arrangement.columns));
    let mut layout = Vec::with_capacity(sweep.maps.len());
    for ((cell, map), colours) in cells.iter().zip(&sweep.maps).zip(&ranges) {
        let (area, bar) = if per_map {
            let (cw, _) = cell.dim_in_pixel();
            let map_bar = if compact {
                COMPACT_BAR_AREA
            } else {
                MAP_BAR_AREA
            };
            let bar_w = sizes.px(map_bar).min(cw as i32 / 3) as u32;
            let (a, b) = cell.split_horizontally(cw - bar_w);
            (a, Some(b))
        } else {
            (cell.clone(), None)
        };
        let axes = axes(map);
        let paint = Paint {
            sweep,
            map,
            x_edges: &x_edges,
            y_edges: &y_edges,
            colours,
            sizes: &sizes,
        };
        let (x, y, rows) = match (log_rows(sweep), compact) {
            (false, false) => paint.on(&mut style::linear_panel(&area, &sizes, &axes)?)?,
            (false, true) => paint.on(&mut super::axes::compact_linear_panel(
                &area, &sizes, &axes,
            )?)?,
            (true, c) => paint.on(&mut super::axes::log_panel_sized(&area, &sizes, &axes, c)?)?,
        };
        if let Some(bar) = bar {
            colour_bar(&bar, &sizes, colours, y.clone(), compact, "%")?;
        }
        layout.push(MapLayout {
            controller: map.controller,
            contender: map.contender.clone(),
            x,
            y,
            rows,
        });
    }
    if sweep.maps.is_empty() {
        maps_area.draw(&Text::new(
            "no maps to show",
            (sizes.px(20.0), sizes.px(40.0)),
            sizes.text(12.0, &style::MUTED),
        ))?;
    }
    if let Some(bar) = shared_bar {
        let rows = match (layout.first(), layout.last()) {
            (Some(first), Some(last)) => first.y.start..last.y.end,
            _ => {
                let (_, bh) = body.dim_in_pixel();
                sizes.px(30.0)..bh as i32 - sizes.px(50.0)
            }
        };
        let heading = if compact { "%" } else { "overshoot (%)" };
        let colours = ranges.first().cloned().unwrap_or(0.0..1.0);
        colour_bar(&bar, &sizes, &colours, rows, compact, heading)?;
    }
    Ok(layout)
}

/// Where a painted map landed: its pixel columns, its pixel rows, the pixel row of each row edge.
type Landed = (Range<i32>, Range<i32>, Vec<i32>);

/// What one heat map paints: its cells on its colour scale, the flat marks and the frame.
struct Paint<'a> {
    sweep: &'a SweepResult,
    map: &'a SweepMap,
    x_edges: &'a [f64],
    y_edges: &'a [f64],
    colours: &'a Range<f64>,
    sizes: &'a Sizes,
}

impl Paint<'_> {
    /// Paints onto `chart` (linear or log rows); returns the plotting area's pixel columns and
    /// rows and the pixel row of each row edge.
    fn on<DB, Y>(
        &self,
        chart: &mut ChartContext<'_, DB, Cartesian2d<style::Ticked<RangedCoordf64>, Y>>,
    ) -> Result<Landed, ChartError>
    where
        DB: DrawingBackend,
        Y: Ranged<ValueType = f64>,
    {
        let (xe, ye) = (self.x_edges, self.y_edges);
        let span = self.colours.end - self.colours.start;
        let cols = self.sweep.d0.len().max(1);
        chart.draw_series(self.map.overshoot_pct.iter().enumerate().map(|(k, &os)| {
            let (i, j) = (k / cols, k % cols);
            let colour = viridis((os - self.colours.start) / span);
            Rectangle::new([(xe[j], ye[i]), (xe[j + 1], ye[i + 1])], colour.filled())
        }))?;
        flat_marks(chart, self.sizes)?;
        // The grid lines under the cells are hidden; redraw the frame of the plotting area.
        let (x, y) = (chart.x_range(), chart.y_range());
        chart.draw_series(std::iter::once(Rectangle::new(
            [(x.start, y.start), (x.end, y.end)],
            ShapeStyle::from(&style::MUTED).stroke_width(self.sizes.stroke(1.0)),
        )))?;
        let (px, py) = chart.plotting_area().get_pixel_range();
        let rows = ye
            .iter()
            .map(|&e| chart.backend_coord(&(xe[0], e)).1)
            .collect();
        Ok((px, py, rows))
    }
}

/// The linkage's flat configurations d0 = −π, 0, π (s = |sin d0| = 0, SPEC §9) with their labels.
pub const FLAT: [(f64, &str); 3] = [
    (-std::f64::consts::PI, "folded"),
    (0.0, "flat: stretched"),
    (std::f64::consts::PI, "folded"),
];

/// Draws [`FLAT`]'s lines (white, dashed) across a map and labels each at the top, white on a
/// dark backing so that it reads on any colour of the scale.
fn flat_marks<DB, Y>(
    chart: &ChartContext<'_, DB, Cartesian2d<style::Ticked<RangedCoordf64>, Y>>,
    sizes: &Sizes,
) -> Result<(), ChartError>
where
    DB: DrawingBackend,
    Y: Ranged<ValueType = f64>,
{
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

/// The uniformity map of `sweep` as an SVG document of `size` pixels (width, height).
///
/// # Errors
/// As [`draw_uniformity`].
pub fn svg(sweep: &SweepResult, size: (u32, u32), scale: f64) -> Result<String, ChartError> {
    super::render_svg(size, |root| draw_uniformity(root, sweep, scale).map(drop))
}

/// [`svg`] with a choice of colour scale.
///
/// # Errors
/// As [`draw_uniformity_with`].
pub fn svg_with(
    sweep: &SweepResult,
    size: (u32, u32),
    options: &MapOptions,
) -> Result<String, ChartError> {
    super::render_svg(size, |root| {
        draw_uniformity_with(root, sweep, options).map(drop)
    })
}

#[cfg(test)]
mod tests {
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
            .map(|(i, &law)| Contender {
                label: labelled.then(|| format!("{} #{i}", law.name())),
                ..Contender::of(law)
            })
            .collect();
        Sweep {
            contenders,
            ..Sweep {
                base: crate::Scenario {
                    samples: 101,
                    t_end: 5.0,
                    ..Sweep::new(Mode::Serial).base
                },
                ..small_sweep()
            }
        }
        .run()
        .unwrap()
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
        let six = lineup(
            &[
                Law::Npd,
                Law::Pd,
                Law::Pid,
                Law::Seraji,
                Law::Armstrong,
                Law::Lewis,
            ],
            false,
        );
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
            base: crate::Scenario {
                samples: 101,
                t_end: 3.0,
                ..Sweep::new(Mode::Parallel).base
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
}
