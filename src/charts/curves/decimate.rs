//! The decimation of a curve for drawing: the samples reduced to their pixel columns, then
//! simplified to within [`SIMPLIFY_PX`] device pixels.

use super::{Scratch, NO_COLUMN, SIMPLIFY_PX};
use plotters::prelude::*;
use std::ops::Range;

/// [`decimate`] of the points (`xs`\[j\], `ys`\[j\]), with the x samples' pixel columns mapped
/// once for every series on the same `xs` in this chart ([`draw_series`]).
pub(super) fn decimate_series<DB, X, Y>(
    chart: &ChartContext<'_, DB, Cartesian2d<X, Y>>,
    xs: &[f64],
    ys: &[f64],
    scratch: &mut Scratch,
) where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    map_grid(chart, xs, scratch);
    let grid = std::mem::take(&mut scratch.grid.columns);
    let (y_lo, y_hi) = sorted(chart.y_range());
    let samples = grid.iter().zip(ys).filter_map(|(&(x, column), &y)| {
        (column != NO_COLUMN && y.is_finite()).then_some(((x, y.clamp(y_lo, y_hi)), column))
    });
    columns_from(chart, samples, scratch);
    scratch.grid.columns = grid;
    simplify(scratch, SIMPLIFY_PX);
}

/// Maps `xs` to clamped x and pixel columns into `scratch.grid`, unless it holds them already
/// for these samples in this chart's frame.
fn map_grid<DB, X, Y>(
    chart: &ChartContext<'_, DB, Cartesian2d<X, Y>>,
    xs: &[f64],
    scratch: &mut Scratch,
) where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let (x_spec, [x_limit, _]) = (chart.as_coord_spec().x_spec(), pixel_limits(chart));
    let frame = Some((chart.x_range(), x_limit));
    let grid = &mut scratch.grid;
    if grid.frame == frame && grid.xs == xs {
        return;
    }
    let (x_lo, x_hi) = sorted(chart.x_range());
    grid.columns.clear();
    grid.columns.extend(xs.iter().map(|&x| {
        if x.is_finite() {
            let x = x.clamp(x_lo, x_hi);
            (x, x_spec.map(&x, x_limit))
        } else {
            (x, NO_COLUMN)
        }
    }));
    grid.xs.clear();
    grid.xs.extend_from_slice(xs);
    grid.frame = frame;
}

/// The backend's pixel limits of the x and of the y axis, in the order the coordinate maps them
/// (a range's start maps onto its limit's first end): exactly what `backend_coord` uses.
fn pixel_limits<DB, X, Y>(chart: &ChartContext<'_, DB, Cartesian2d<X, Y>>) -> [(i32, i32); 2]
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let (x_range, y_range) = (chart.x_range(), chart.y_range());
    let start = chart.backend_coord(&(x_range.start, y_range.start));
    let end = chart.backend_coord(&(x_range.end, y_range.end));
    [(start.0, end.0), (start.1, end.1)]
}

/// Reduces the path through `points` for drawing, into `scratch.points` (data coordinates,
/// clamped into the chart's ranges; non-finite points skipped), in two passes:
///
/// 1. **Pixel columns.** Consecutive samples in one pixel column of the backend are replaced by
///    the column's first sample, its lowest and highest (in the order they occurred) and its
///    last: these draw the same pixels, so the path on the pixel grid is unchanged. The column
///    is found by mapping x alone; the extremes are found in data space (both axis maps are
///    monotone, linear or logarithmic), so y is mapped only for the kept samples.
/// 2. **Simplification.** Ramer–Douglas–Peucker on the kept pixels: a vertex within
///    [`SIMPLIFY_PX`] of the chord that replaces it is dropped (the chord's segment, not its
///    line, so a path that turns back keeps its turning point); the first and last are kept.
///
/// The path drawn is thus within [`SIMPLIFY_PX`] device pixels of the path through every
/// sample's pixel, and has at most four vertices per pixel column, far fewer where it is
/// smooth.
pub fn decimate<DB, X, Y>(
    chart: &ChartContext<'_, DB, Cartesian2d<X, Y>>,
    points: impl Iterator<Item = (f64, f64)>,
    scratch: &mut Scratch,
) where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    columns(chart, points, scratch);
    simplify(scratch, SIMPLIFY_PX);
}

/// A range's ends in increasing order.
fn sorted(r: Range<f64>) -> (f64, f64) {
    if r.start <= r.end {
        (r.start, r.end)
    } else {
        (r.end, r.start)
    }
}

/// Pass 1 of [`decimate`]: clamps and maps each finite point to its pixel column.
fn columns<DB, X, Y>(
    chart: &ChartContext<'_, DB, Cartesian2d<X, Y>>,
    points: impl Iterator<Item = (f64, f64)>,
    scratch: &mut Scratch,
) where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let (x_spec, [x_limit, _]) = (chart.as_coord_spec().x_spec(), pixel_limits(chart));
    let ((x_lo, x_hi), (y_lo, y_hi)) = (sorted(chart.x_range()), sorted(chart.y_range()));
    let samples = points
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .map(|(x, y)| {
            let p = (x.clamp(x_lo, x_hi), y.clamp(y_lo, y_hi));
            (p, x_spec.map(&p.0, x_limit))
        });
    columns_from(chart, samples, scratch);
}

/// Pass 1 of [`decimate`] on samples already clamped into the ranges, each with its pixel
/// column.
fn columns_from<DB, X, Y>(
    chart: &ChartContext<'_, DB, Cartesian2d<X, Y>>,
    samples: impl Iterator<Item = ((f64, f64), i32)>,
    scratch: &mut Scratch,
) where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    /// A sample: its index and its clamped data point.
    type Sample = (usize, (f64, f64));
    /// Consecutive samples in one pixel column: first, lowest, highest, last.
    struct Column {
        x: i32,
        first: Sample,
        min: Sample,
        max: Sample,
        last: Sample,
    }
    /// Appends `p` at pixel `px` unless it repeats the last pixel; a middle point that lies
    /// between its neighbours on one pixel row or column is replaced (a flat stretch becomes
    /// one segment).
    fn push(scratch: &mut Scratch, p: (f64, f64), px: (i32, i32)) {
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
    let (y_spec, [_, y_limit]) = (chart.as_coord_spec().y_spec(), pixel_limits(chart));
    let flush = |c: &Column, scratch: &mut Scratch| {
        let (a, b) = if c.min.0 <= c.max.0 {
            (c.min, c.max)
        } else {
            (c.max, c.min)
        };
        for (_, p) in [c.first, a, b, c.last] {
            push(scratch, p, (c.x, y_spec.map(&p.1, y_limit)));
        }
    };
    scratch.points.clear();
    scratch.pixels.clear();
    let mut column: Option<Column> = None;
    for (i, (p, px)) in samples.enumerate() {
        match column.as_mut() {
            Some(c) if c.x == px => {
                if p.1 < c.min.1 .1 {
                    c.min = (i, p);
                }
                if p.1 > c.max.1 .1 {
                    c.max = (i, p);
                }
                c.last = (i, p);
            }
            _ => {
                if let Some(c) = column.take() {
                    flush(&c, scratch);
                }
                column = Some(Column {
                    x: px,
                    first: (i, p),
                    min: (i, p),
                    max: (i, p),
                    last: (i, p),
                });
            }
        }
    }
    if let Some(c) = column {
        flush(&c, scratch);
    }
}

/// The squared distance from `p` to the segment `a`–`b` (pixels²).
fn segment_distance2(p: (i32, i32), a: (i32, i32), b: (i32, i32)) -> f64 {
    let (px, py) = (f64::from(p.0 - a.0), f64::from(p.1 - a.1));
    let (dx, dy) = (f64::from(b.0 - a.0), f64::from(b.1 - a.1));
    let len2 = dx * dx + dy * dy;
    let s = if len2 == 0.0 {
        0.0
    } else {
        ((px * dx + py * dy) / len2).clamp(0.0, 1.0)
    };
    let (ex, ey) = (px - s * dx, py - s * dy);
    ex * ex + ey * ey
}

/// Pass 2 of [`decimate`]: Ramer–Douglas–Peucker on `scratch.pixels` with `tolerance` pixels,
/// dropping the same entries of `scratch.points`.
fn simplify(scratch: &mut Scratch, tolerance: f64) {
    let n = scratch.pixels.len();
    if n < 3 {
        return;
    }
    let (pixels, keep, spans) = (&scratch.pixels, &mut scratch.keep, &mut scratch.spans);
    keep.clear();
    keep.resize(n, false);
    (keep[0], keep[n - 1]) = (true, true);
    spans.clear();
    spans.push((0, n - 1));
    while let Some((a, b)) = spans.pop() {
        let (mut far, mut worst) = (a, tolerance * tolerance);
        for i in a + 1..b {
            let d = segment_distance2(pixels[i], pixels[a], pixels[b]);
            if d > worst {
                (far, worst) = (i, d);
            }
        }
        if far != a {
            keep[far] = true;
            spans.push((a, far));
            spans.push((far, b));
        }
    }
    let mut kept = 0;
    for (i, _) in keep.iter().enumerate().filter(|(_, &k)| k) {
        scratch.points[kept] = scratch.points[i];
        scratch.pixels[kept] = scratch.pixels[i];
        kept += 1;
    }
    scratch.points.truncate(kept);
    scratch.pixels.truncate(kept);
}
