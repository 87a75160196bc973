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
//! A failed cell (its run failed, [`SweepMap::failed`]) is grey and hatched, and left out of
//! the colour scale.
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
    law.description().legend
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
    /// The flat configurations' labels drawn on this map, each with its box (no two overlap).
    pub labels: Vec<MapLabel>,
}

/// A label drawn on a heat map: its text and the absolute pixel box of its dark backing, which
/// holds the text.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MapLabel {
    /// The label's text ("flat: stretched", "folded", …).
    pub text: String,
    /// Pixel columns of the box, left to right.
    pub x: Range<i32>,
    /// Pixel rows of the box, top to bottom.
    pub y: Range<i32>,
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
            let x_desc = match sweep.mode {
                crate::robot::Mode::Arm => "d0 = q2, elbow (rad)",
                _ => "d0 (rad)",
            };
            let (x_desc, y_desc) = (x_desc.into(), quantity.short().into());
            Axes {
                title,
                x_desc,
                y_desc,
                x,
                y,
            }
        } else {
            let x_desc = match sweep.mode {
                crate::robot::Mode::Arm => "d0 = q2, the elbow's start angle (rad)",
                _ => "d0 = q2 − q1 at the start (rad)",
            }
            .into();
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
        let (x, y, rows, labels) = match (log_rows(sweep), compact) {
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
            labels,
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

/// Where a painted map landed: its pixel columns, its pixel rows, the pixel row of each row edge,
/// and the labels drawn on it.
type Landed = (Range<i32>, Range<i32>, Vec<i32>, Vec<MapLabel>);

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
            let colour = if os.is_nan() {
                FAILED_FILL
            } else {
                viridis((os - self.colours.start) / span)
            };
            Rectangle::new([(xe[j], ye[i]), (xe[j + 1], ye[i + 1])], colour.filled())
        }))?;
        if !self.map.failed.is_empty() {
            self.hatch(chart)?;
        }
        let labels = flat_marks(chart, self.sizes, self.sweep.mode)?;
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
        Ok((px, py, rows, labels))
    }
}

impl Paint<'_> {
    /// Hatches the failed cells ([`SweepMap::failed`]): three diagonals across each, in ink on
    /// [`FAILED_FILL`], so that a cell without numbers reads apart from any colour of the scale.
    fn hatch<DB, Y>(
        &self,
        chart: &mut ChartContext<'_, DB, Cartesian2d<style::Ticked<RangedCoordf64>, Y>>,
    ) -> Result<(), ChartError>
    where
        DB: DrawingBackend,
        Y: Ranged<ValueType = f64>,
    {
        let (xe, ye) = (self.x_edges, self.y_edges);
        let cols = self.sweep.d0.len().max(1);
        let log = log_rows(self.sweep);
        let stroke = ShapeStyle::from(&style::INK).stroke_width(self.sizes.stroke(1.0));
        let lines = self.map.failed.iter().flat_map(|f| {
            let (i, j) = (f.index / cols, f.index % cols);
            let (x0, x1, y0, y1) = (xe[j], xe[j + 1], ye[i], ye[i + 1]);
            // The middle of the row as drawn: the geometric mean on a log axis.
            let ym = if log {
                (y0 * y1).sqrt()
            } else {
                0.5 * (y0 + y1)
            };
            let xm = 0.5 * (x0 + x1);
            [
                [(x0, y0), (x1, y1)],
                [(x0, ym), (xm, y1)],
                [(xm, y0), (x1, ym)],
            ]
            .map(|line| PathElement::new(line.to_vec(), stroke))
        });
        chart.draw_series(lines)?;
        Ok(())
    }
}

/// The fill of a failed cell, under its hatching.
pub const FAILED_FILL: RGBColor = RGBColor(222, 222, 222);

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

mod flat;
use flat::flat_marks;
pub use flat::FLAT;

#[cfg(test)]
mod tests;
