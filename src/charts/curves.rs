//! Data drawn in a panel: curves clamped to the panel's ranges, decimated to the pixel grid and
//! simplified to within half a device pixel ([`decimate`]), point paths (solid or in a dash pattern, [`super::dash`]), and a
//! note centred in an empty panel. Coordinates are data units in, backend (device) pixels for
//! every tolerance.

use super::dash::PatternPath;
use super::style::{dash_pattern, Sizes, Stroke, MUTED};
use super::text::one_line;
use super::ChartError;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::ops::Range;

mod decimate;
pub use decimate::decimate;
use decimate::decimate_series;

/// Reusable point buffers for [`draw_curve`] and [`draw_series`], one per chart: the x columns
/// it keeps are keyed by the x range and pixel limits, not by the kind of axis, so a linear and
/// a logarithmic x axis over the same range must not share one.
#[derive(Debug, Default)]
pub struct Scratch {
    points: Vec<(f64, f64)>,
    pixels: Vec<(i32, i32)>,
    keep: Vec<bool>,
    spans: Vec<(usize, usize)>,
    grid: Grid,
}

/// The x samples [`draw_series`] last mapped, with the chart frame they were mapped in, and
/// each sample's clamped x and pixel column ([`NO_COLUMN`] for a non-finite x).
#[derive(Debug, Default)]
struct Grid {
    xs: Vec<f64>,
    frame: Option<(Range<f64>, (i32, i32))>,
    columns: Vec<(f64, i32)>,
}

/// The column of a sample whose x is not finite (it is skipped).
const NO_COLUMN: i32 = i32::MIN;

impl Scratch {
    /// The points (data coordinates) of the last [`decimate`]d path.
    pub fn points(&self) -> &[(f64, f64)] {
        &self.points
    }
}

/// How far (device pixels) [`decimate`]'s simplification may move the drawn path off the path
/// through every sample's pixel: half a pixel, under what a 1–2 px antialiased stroke shows.
pub const SIMPLIFY_PX: f64 = 0.5;

/// The points (x\[j\], y\[j\]) of two series.
pub fn zip<'a>(xs: &'a [f64], ys: &'a [f64]) -> impl Iterator<Item = (f64, f64)> + 'a {
    xs.iter().copied().zip(ys.iter().copied())
}

/// Draws the curve through `points` in `stroke`, clamped to the panel's ranges, decimated to the
/// pixel grid and simplified ([`decimate`]): within [`SIMPLIFY_PX`] device pixels of the path
/// through every sample, with at most a few vertices per pixel column instead of one per
/// sample. Non-finite points are skipped.
///
/// # Errors
/// A backend failure.
pub fn draw_curve<DB, X, Y>(
    chart: &ChartContext<'_, DB, Cartesian2d<X, Y>>,
    sizes: &Sizes,
    points: impl Iterator<Item = (f64, f64)>,
    stroke: Stroke,
    scratch: &mut Scratch,
) -> Result<(), ChartError>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    decimate(chart, points, scratch);
    draw_points(chart, sizes, &scratch.points, stroke)
}

/// Draws the curve through (`xs`\[j\], `ys`\[j\]) exactly as [`draw_curve`] would, mapping the x
/// samples to pixel columns once for every curve on the same samples in the same chart (an
/// experiment's runs share their time grid: the response, torque, Ω and V charts map 1001 times
/// once per panel instead of once per run).
///
/// # Errors
/// A backend failure.
pub fn draw_series<DB, X, Y>(
    chart: &ChartContext<'_, DB, Cartesian2d<X, Y>>,
    sizes: &Sizes,
    xs: &[f64],
    ys: &[f64],
    stroke: Stroke,
    scratch: &mut Scratch,
) -> Result<(), ChartError>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    decimate_series(chart, xs, ys, scratch);
    draw_points(chart, sizes, &scratch.points, stroke)
}

/// Draws `points` (data coordinates, already inside the ranges) as one path.
///
/// # Errors
/// A backend failure.
pub fn draw_points<DB, X, Y>(
    chart: &ChartContext<'_, DB, Cartesian2d<X, Y>>,
    sizes: &Sizes,
    points: &[(f64, f64)],
    stroke: Stroke,
) -> Result<(), ChartError>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    if points.len() < 2 {
        return Ok(());
    }
    let style = ShapeStyle::from(&stroke.color).stroke_width(sizes.stroke(stroke.width));
    let area = chart.plotting_area();
    match dash_pattern(sizes, stroke.dash, stroke.width) {
        Some(pattern) => area.draw(&PatternPath::new(points.iter().copied(), pattern, style))?,
        None => area.draw(&PathElement::new(points, style))?,
    }
    Ok(())
}

/// Clamps a point into the chart's ranges.
pub fn clamp_point<DB, X, Y>(
    chart: &ChartContext<'_, DB, Cartesian2d<X, Y>>,
    (x, y): (f64, f64),
) -> (f64, f64)
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let clamp = |v: f64, r: Range<f64>| {
        let (lo, hi) = if r.start <= r.end {
            (r.start, r.end)
        } else {
            (r.end, r.start)
        };
        v.clamp(lo, hi)
    };
    (clamp(x, chart.x_range()), clamp(y, chart.y_range()))
}

/// Draws a note (e.g. "no runs") centred in the chart's plotting area.
///
/// # Errors
/// A backend failure.
pub fn note<DB, X, Y>(
    chart: &ChartContext<'_, DB, Cartesian2d<X, Y>>,
    sizes: &Sizes,
    text: &str,
) -> Result<(), ChartError>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let shifted = chart.plotting_area().strip_coord_spec();
    let (w, h) = shifted.dim_in_pixel();
    let center = (w as i32 / 2, h as i32 / 2);
    let fitted = one_line(
        text,
        w as i32 - sizes.px(8.0),
        sizes.font(12.0),
        sizes.font(9.0),
    );
    shifted.draw(&Text::new(
        fitted.lines.concat(),
        center,
        ("sans-serif", fitted.font)
            .into_font()
            .color(&MUTED)
            .pos(Pos::new(HPos::Center, VPos::Center)),
    ))?;
    Ok(())
}

#[cfg(test)]
#[path = "curves_tests.rs"]
mod tests;
