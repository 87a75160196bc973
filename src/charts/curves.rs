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

/// [`decimate`] of the points (`xs`\[j\], `ys`\[j\]), with the x samples' pixel columns mapped
/// once for every series on the same `xs` in this chart ([`draw_series`]).
fn decimate_series<DB, X, Y>(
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
mod tests {
    //! The decimated path against the path through every sample, both in the backend's pixels
    //! (as `backend_coord` maps them, which is what plotters draws).
    use super::*;
    use plotters::coord::ranged1d::AsRangedCoord;
    use plotters::coord::Shift;

    /// The distance from `p` to the polyline `path` (pixels).
    fn to_path(p: (f64, f64), path: &[(i32, i32)]) -> f64 {
        let at = |q: (i32, i32)| (f64::from(q.0), f64::from(q.1));
        path.windows(2)
            .map(|w| {
                let (a, b) = (at(w[0]), at(w[1]));
                let (dx, dy) = (b.0 - a.0, b.1 - a.1);
                let len2 = dx * dx + dy * dy;
                let s = if len2 == 0.0 {
                    0.0
                } else {
                    (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / len2).clamp(0.0, 1.0)
                };
                (p.0 - a.0 - s * dx).hypot(p.1 - a.1 - s * dy)
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// The largest distance from any point of polyline `a` (its vertices and points every
    /// 0.25 px along its segments) to polyline `b`.
    fn farthest(a: &[(i32, i32)], b: &[(i32, i32)]) -> f64 {
        let mut worst: f64 = 0.0;
        for w in a.windows(2) {
            let (p, q) = (w[0], w[1]);
            let len = f64::from(q.0 - p.0).hypot(f64::from(q.1 - p.1));
            let steps = (len * 4.0).ceil().max(1.0) as usize;
            for k in 0..=steps {
                let s = k as f64 / steps as f64;
                let x = f64::from(p.0) + s * f64::from(q.0 - p.0);
                let y = f64::from(p.1) + s * f64::from(q.1 - p.1);
                worst = worst.max(to_path((x, y), b));
            }
        }
        worst
    }

    /// Decimates `samples` on a `width` × 200 px chart over `x` × `y` and checks the result
    /// against the full path both ways; returns (samples drawn, vertices kept).
    fn check<X, Y>(width: u32, x: X, y: Y, samples: &[(f64, f64)]) -> (usize, usize)
    where
        X: AsRangedCoord,
        Y: AsRangedCoord,
        X::CoordDescType: Ranged<ValueType = f64>,
        Y::CoordDescType: Ranged<ValueType = f64>,
    {
        let mut svg = String::new();
        let root: DrawingArea<SVGBackend<'_>, Shift> =
            SVGBackend::with_string(&mut svg, (width, 200)).into_drawing_area();
        let chart = ChartBuilder::on(&root)
            .margin(7)
            .build_cartesian_2d(x, y)
            .unwrap();
        let mut scratch = Scratch::default();
        decimate(&chart, samples.iter().copied(), &mut scratch);
        let full: Vec<(i32, i32)> = samples
            .iter()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .map(|&p| chart.backend_coord(&clamp_point(&chart, p)))
            .collect();
        let kept: Vec<(i32, i32)> = scratch
            .points()
            .iter()
            .map(|p| chart.backend_coord(p))
            .collect();
        assert_eq!(
            kept.first(),
            full.first(),
            "the first sample is kept exactly"
        );
        assert_eq!(kept.last(), full.last(), "the last sample is kept exactly");
        let (there, back) = (farthest(&kept, &full), farthest(&full, &kept));
        // Half a device pixel: the simplification's tolerance, the columns' pass being exact.
        assert!(
            there <= 0.5 + 1e-9 && back <= 0.5 + 1e-9,
            "decimated path {there:.3} px from the full path, full path {back:.3} px from it"
        );
        (full.len(), kept.len())
    }

    /// A lightly damped step response with a 30 % overshoot, sampled like a run (1001 samples
    /// over 10 s).
    fn response(n: usize) -> Vec<(f64, f64)> {
        (0..n)
            .map(|i| {
                let t = 10.0 * i as f64 / (n - 1) as f64;
                (t, 1.0 - (-0.4 * t).exp() * (3.0 * t).cos())
            })
            .collect()
    }

    #[test]
    fn a_step_response_is_drawn_within_half_a_pixel_with_far_fewer_vertices() {
        let samples = response(1001);
        for width in [180, 457, 914] {
            let (drawn, kept) = check(width, 0.0..10.0, -0.1..1.5, &samples);
            assert_eq!(drawn, 1001);
            // At most four vertices per pixel column, and the smooth tail folds into few.
            assert!(
                kept <= 4 * width as usize && kept < drawn / 2,
                "{width} px: {kept}"
            );
        }
    }

    #[test]
    fn series_on_a_shared_grid_decimate_exactly_as_points_do() {
        // Runs share their time grid: the second and later series reuse its pixel columns. Each
        // must give the very points `decimate` gives, across a change of chart (new frame) and
        // of grid, with non-finite samples in x and in y.
        let mut t: Vec<f64> = (0..1001).map(|i| 10.0 * f64::from(i) / 1000.0).collect();
        let series: Vec<Vec<f64>> = (1..=4)
            .map(|k| {
                let m = f64::from(k);
                t.iter()
                    .map(|&t| m * (1.0 - (-0.4 * t).exp() * (3.0 * t).cos()))
                    .collect()
            })
            .collect();
        let mut svg = String::new();
        let root: DrawingArea<SVGBackend<'_>, Shift> =
            SVGBackend::with_string(&mut svg, (457, 300)).into_drawing_area();
        let (left, right) = root.split_horizontally(200);
        let mut shared = Scratch::default();
        for (area, y_max) in [(&left, 2.5), (&right, 6.0)] {
            let chart = ChartBuilder::on(area)
                .margin(7)
                .build_cartesian_2d(0.0..10.0, -0.1..y_max)
                .unwrap();
            for ys in &series {
                let mut alone = Scratch::default();
                decimate(&chart, zip(&t, ys), &mut alone);
                decimate_series(&chart, &t, ys, &mut shared);
                assert_eq!(shared.points(), alone.points());
            }
        }
        t[17] = f64::NAN;
        let mut ys = series[1].clone();
        ys[400] = f64::INFINITY;
        let chart = ChartBuilder::on(&left)
            .build_cartesian_2d(0.0..10.0, -0.1..2.5)
            .unwrap();
        let mut alone = Scratch::default();
        decimate(&chart, zip(&t, &ys), &mut alone);
        decimate_series(&chart, &t, &ys, &mut shared);
        assert_eq!(shared.points(), alone.points());
        assert!(alone.points().len() > 10);
    }

    #[test]
    fn a_log_axis_and_clamped_excursions_keep_the_bound() {
        // Ω-like: 1 + exp(-k(...)) over decades, with a spike beyond the range (clamped).
        let samples: Vec<(f64, f64)> = (0..1001)
            .map(|i| {
                let t = 10.0 * i as f64 / 1000.0;
                let v = 1.0 + 50.0 * (-2.0 * t).exp() * (1.0 + (7.0 * t).sin());
                (t, if i == 500 { 1e9 } else { v })
            })
            .collect();
        check(457, 0.0..10.0, (1.0..200.0).log_scale(), &samples);
    }

    #[test]
    fn a_phase_plane_spiral_that_turns_back_and_noise_keep_the_bound() {
        // The spiral's x is not monotone: columns are left and entered again.
        let spiral: Vec<(f64, f64)> = (0..1001)
            .map(|i| {
                let t = 10.0 * i as f64 / 1000.0;
                let r = (-0.3 * t).exp();
                (r * (4.0 * t).cos(), -r * (4.0 * t).sin())
            })
            .collect();
        check(300, -1.1..1.1, -1.1..1.1, &spiral);
        // Deterministic noise, several samples per column, with non-finite samples skipped.
        let mut state = 1u64;
        let noisy: Vec<(f64, f64)> = (0..600)
            .map(|i| {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let v = (state >> 11) as f64 / (1u64 << 53) as f64;
                let y = if i % 97 == 0 { f64::NAN } else { v };
                (i as f64, y)
            })
            .collect();
        // A band a tenth of the panel tall: several samples per column, short segments.
        check(200, 0.0..600.0, -4.5..5.5, &noisy);
    }
}
