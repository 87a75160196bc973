//! Data drawn in a panel: curves clamped to the panel's ranges and decimated to about one point
//! per pixel column, point paths (solid or in a dash pattern, [`super::dash`]), and a note
//! centred in an empty panel.

use super::dash::PatternPath;
use super::style::{dash_pattern, Sizes, Stroke, MUTED};
use super::text::one_line;
use super::ChartError;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::ops::Range;

/// Reusable point buffer for [`draw_curve`].
#[derive(Debug, Default)]
pub struct Scratch {
    points: Vec<(f64, f64)>,
    pixels: Vec<(i32, i32)>,
}

/// The points (x\[j\], y\[j\]) of two series.
pub fn zip<'a>(xs: &'a [f64], ys: &'a [f64]) -> impl Iterator<Item = (f64, f64)> + 'a {
    xs.iter().copied().zip(ys.iter().copied())
}

/// Draws the curve through `points` in `stroke`, clamped to the panel's ranges and decimated per
/// pixel column: of consecutive points in one column only the first, the lowest, the highest
/// and the last are kept, and runs along one pixel row become one segment (both draw the same
/// pixels). Non-finite points are skipped.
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

fn decimate<DB, X, Y>(
    chart: &ChartContext<'_, DB, Cartesian2d<X, Y>>,
    points: impl Iterator<Item = (f64, f64)>,
    scratch: &mut Scratch,
) where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    type Point = ((f64, f64), (i32, i32));
    /// Consecutive points in one pixel column: first, lowest, highest, last (with the order in
    /// which the extremes occurred).
    struct Column {
        first: Point,
        min: (Point, usize),
        max: (Point, usize),
        last: Point,
    }
    /// Appends `p` unless it repeats the last pixel; a middle point that lies between its
    /// neighbours on one pixel row or column is replaced (flat stretches become one segment).
    fn push(scratch: &mut Scratch, (p, px): Point) {
        let (out, pix) = (&mut scratch.points, &mut scratch.pixels);
        let n = pix.len();
        if n >= 1 && pix[n - 1] == px {
            return;
        }
        if n >= 2 {
            let (a, b) = (pix[n - 2], pix[n - 1]);
            let between = |a: i32, b: i32, c: i32| (b - a) * (c - b) >= 0;
            let row = a.1 == b.1 && b.1 == px.1 && between(a.0, b.0, px.0);
            let col = a.0 == b.0 && b.0 == px.0 && between(a.1, b.1, px.1);
            if row || col {
                out[n - 1] = p;
                pix[n - 1] = px;
                return;
            }
        }
        out.push(p);
        pix.push(px);
    }
    fn flush(c: &Column, scratch: &mut Scratch) {
        push(scratch, c.first);
        let (a, b) = if c.min.1 <= c.max.1 {
            (c.min.0, c.max.0)
        } else {
            (c.max.0, c.min.0)
        };
        push(scratch, a);
        push(scratch, b);
        push(scratch, c.last);
    }
    scratch.points.clear();
    scratch.pixels.clear();
    let mut column: Option<Column> = None;
    for (i, p) in points.enumerate() {
        if !(p.0.is_finite() && p.1.is_finite()) {
            continue;
        }
        let p = clamp_point(chart, p);
        let px = chart.backend_coord(&p);
        let point = (p, px);
        match column.as_mut() {
            Some(c) if c.first.1 .0 == px.0 => {
                if px.1 < c.min.0 .1 .1 {
                    c.min = (point, i);
                }
                if px.1 > c.max.0 .1 .1 {
                    c.max = (point, i);
                }
                c.last = point;
            }
            _ => {
                if let Some(c) = column.take() {
                    flush(&c, scratch);
                }
                column = Some(Column {
                    first: point,
                    min: (point, i),
                    max: (point, i),
                    last: point,
                });
            }
        }
    }
    if let Some(c) = column {
        flush(&c, scratch);
    }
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
