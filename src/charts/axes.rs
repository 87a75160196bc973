//! Axes: data ranges (padded linear, positive log), tick values (1, 2, 2.5, 5 × 10ⁿ on a
//! linear axis; 1-2-5 mantissas or whole decades on a log axis), tick labels, and the panels
//! (linear, or linear x with log y) with their grid, ticks and axis descriptions. Sizes are CSS
//! pixels multiplied by [`super::Options::scale`].

use super::style::{Sizes, GRID, INK, MUTED};
use super::text::{number, one_line};
use super::ChartError;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::ops::Range;

/// Data range of `values` with some padding; a flat or empty series gets a sensible span.
pub fn padded_range(values: impl IntoIterator<Item = f64>, pad: f64) -> Range<f64> {
    let (lo, hi) = values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if lo > hi {
        return 0.0..1.0;
    }
    let span = hi - lo;
    if span <= 1e-9 * lo.abs().max(hi.abs()) || span < 1e-12 {
        let half = (0.1 * lo.abs()).max(0.1);
        return lo - half..hi + half;
    }
    lo - pad * span..hi + pad * span
}

/// Positive data range of `values` for a log axis: from the smallest positive value (but no more
/// than `decades` below the largest) to the largest, padded by 4 % of the span in log terms.
pub fn log_range(values: impl IntoIterator<Item = f64>, decades: f64) -> Range<f64> {
    let (lo, hi) = values
        .into_iter()
        .filter(|v| v.is_finite() && *v > 0.0)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if lo > hi {
        return 0.1..10.0;
    }
    let lo = lo.max(hi * 10f64.powf(-decades));
    if hi <= lo * 1.01 {
        return lo / 1.5..hi * 1.5;
    }
    let f = (hi / lo).powf(0.04);
    (lo / f).max(f64::MIN_POSITIVE)..(hi * f).min(f64::MAX)
}

/// About `count` round tick values in `range` (steps of 1, 2, 2.5 or 5 × 10ⁿ).
pub fn linear_ticks(range: &Range<f64>, count: usize) -> Vec<f64> {
    let (lo, hi) = (range.start, range.end);
    let span = hi - lo;
    if !span.is_finite() || span <= 0.0 {
        return vec![lo];
    }
    let raw = span / count.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last.min(first + 50))
        .map(|i| {
            let v = i as f64 * step;
            if v.abs() < step * 1e-9 {
                0.0
            } else {
                v
            }
        })
        .collect()
}

/// Tick values for a log axis over `range` (positive), at most about `count` of them:
/// 1-2-5 mantissas over few decades, whole decades (every n-th) over many.
pub fn log_ticks(range: &Range<f64>, count: usize) -> Vec<f64> {
    let (lo, hi) = (range.start, range.end);
    if !(lo > 0.0 && hi > lo && hi.is_finite()) {
        return vec![];
    }
    let decades = (hi / lo).log10();
    let first = lo.log10().floor() as i32;
    let last = hi.log10().ceil() as i32;
    let in_range = |v: &f64| *v >= lo * (1.0 - 1e-9) && *v <= hi * (1.0 + 1e-9);
    for mantissas in [
        &[1.0, 1.2, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0][..],
        &[1.0, 1.5, 2.0, 3.0, 5.0, 7.0],
        &[1.0, 2.0, 5.0],
        &[1.0, 3.0],
    ] {
        if decades > 4.0 {
            break;
        }
        let ticks: Vec<f64> = (first..=last)
            .flat_map(|d| mantissas.iter().map(move |m| m * 10f64.powi(d)))
            .filter(in_range)
            .collect();
        if ticks.len() <= count && ticks.len() >= 2 {
            return ticks;
        }
    }
    let every = ((decades / count.max(1) as f64).ceil() as i32).max(1);
    let first = first + (every - first.rem_euclid(every)) % every;
    (first..=last)
        .step_by(every as usize)
        .map(|d| 10f64.powi(d))
        .filter(in_range)
        .collect()
}

/// A tick label: plain for moderate magnitudes, "1e-6" style otherwise; decimals enough to tell
/// neighbouring ticks apart.
pub fn tick_label(v: f64, step: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-3..1e5).contains(&a) {
        let exp = a.log10().floor() as i32;
        let mantissa = v / 10f64.powi(exp);
        let m = number((mantissa * 100.0).round() / 100.0);
        return if m == "1" {
            format!("1e{exp}")
        } else if m == "-1" {
            format!("-1e{exp}")
        } else {
            format!("{m}e{exp}")
        };
    }
    let decimals = if step > 0.0 && step.is_finite() {
        (-(step.log10().floor()) as i32).clamp(0, 6) as usize + usize::from(is_quarter(step))
    } else {
        3
    };
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

fn is_quarter(step: f64) -> bool {
    let mag = 10f64.powf(step.log10().floor());
    ((step / mag) - 2.5).abs() < 1e-9
}

/// Formats log ticks: each label as precise as needed.
pub fn log_tick_label(v: f64) -> String {
    tick_label(v, v / 10.0)
}

/// What a panel's axes show.
#[derive(Debug, Clone)]
pub struct Axes {
    /// Panel title above the plot.
    pub title: String,
    /// x axis description with unit.
    pub x_desc: String,
    /// y axis description with unit.
    pub y_desc: String,
    /// x data range.
    pub x: Range<f64>,
    /// y data range (positive for a log axis).
    pub y: Range<f64>,
}

/// A coordinate with chosen tick values and no light grid lines. (plotters' `WithKeyPoints`
/// would do, but it drops the label formatter that `configure_mesh` needs.)
#[derive(Clone)]
pub struct Ticked<R> {
    inner: R,
    ticks: Vec<f64>,
}

impl<R: Ranged<ValueType = f64>> Ranged for Ticked<R> {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.inner.map(value, limit)
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.ticks.clone()
        }
    }

    fn range(&self) -> Range<f64> {
        self.inner.range()
    }

    fn axis_pixel_range(&self, limit: (i32, i32)) -> Range<i32> {
        self.inner.axis_pixel_range(limit)
    }
}

/// A panel with linear axes.
pub type LinearChart<'a, DB> =
    ChartContext<'a, DB, Cartesian2d<Ticked<RangedCoordf64>, Ticked<RangedCoordf64>>>;
/// A panel with a linear x and a log y axis.
pub type LogChart<'a, DB> =
    ChartContext<'a, DB, Cartesian2d<Ticked<RangedCoordf64>, Ticked<LogCoord<f64>>>>;

fn linear(range: &Range<f64>, ticks: Vec<f64>) -> Ticked<RangedCoordf64> {
    Ticked {
        inner: range.clone().into(),
        ticks,
    }
}

fn builder<'a, 'b, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    sizes: &Sizes,
    axes: &Axes,
    compact: bool,
) -> Result<ChartBuilder<'a, 'b, DB>, ChartError> {
    let (w, _) = area.dim_in_pixel();
    let font = sizes.font(if compact { 11.0 } else { 13.0 });
    let top = (font * if compact { 1.5 } else { 1.7 }).round() as i32;
    let title = one_line(&axes.title, w as i32 - sizes.px(8.0), font, sizes.font(9.0));
    area.draw(&Text::new(
        title.lines.concat(),
        (w as i32 / 2, sizes.px(4.0)),
        ("sans-serif", title.font)
            .into_font()
            .color(&INK)
            .pos(Pos::new(HPos::Center, VPos::Top)),
    ))?;
    let mut b = ChartBuilder::on(area);
    // Compact: room for the tick labels and a one-line axis description, no more.
    let (y_area, x_area, right) = if compact {
        (
            sizes.px(44.0).min(w as i32 / 3),
            sizes.px(30.0),
            sizes.px(6.0),
        )
    } else {
        (
            sizes.px(62.0).min(w as i32 / 4),
            sizes.px(40.0),
            sizes.px(14.0),
        )
    };
    b.margin_top(top)
        .margin_left(sizes.px(4.0))
        .margin_right(right)
        .margin_bottom(sizes.px(if compact { 2.0 } else { 4.0 }))
        .x_label_area_size(x_area)
        .y_label_area_size(y_area);
    Ok(b)
}

/// Builds a panel with linear axes and draws its grid, ticks and axis descriptions.
///
/// # Errors
/// A backend failure.
pub fn linear_panel<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    sizes: &Sizes,
    axes: &Axes,
) -> Result<LinearChart<'a, DB>, ChartError> {
    linear_panel_sized(area, sizes, axes, false)
}

/// [`linear_panel`] with smaller margins, title and label areas and ticks at least 50 CSS px
/// apart, for a figure that would not fit otherwise (the uniformity map on a phone).
///
/// # Errors
/// A backend failure.
pub fn compact_linear_panel<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    sizes: &Sizes,
    axes: &Axes,
) -> Result<LinearChart<'a, DB>, ChartError> {
    linear_panel_sized(area, sizes, axes, true)
}

fn linear_panel_sized<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    sizes: &Sizes,
    axes: &Axes,
    compact: bool,
) -> Result<LinearChart<'a, DB>, ChartError> {
    let (w, h) = area.dim_in_pixel();
    let (x_gap, y_gap) = if compact { (50.0, 30.0) } else { (70.0, 45.0) };
    let xt = linear_ticks(&axes.x, tick_count(w, sizes, x_gap));
    let yt = linear_ticks(&axes.y, tick_count(h, sizes, y_gap));
    let (xs, ys) = (tick_step(&xt), tick_step(&yt));
    let mut chart = builder(area, sizes, axes, compact)?
        .build_cartesian_2d(linear(&axes.x, xt), linear(&axes.y, yt))?;
    mesh(&mut chart, sizes, axes, &|v| tick_label(*v, xs), &|v| {
        tick_label(*v, ys)
    })?;
    Ok(chart)
}

/// Builds a panel with a log y axis and draws its grid, ticks and axis descriptions.
///
/// # Errors
/// A backend failure.
pub fn log_panel<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    sizes: &Sizes,
    axes: &Axes,
) -> Result<LogChart<'a, DB>, ChartError> {
    log_panel_sized(area, sizes, axes, false)
}

/// [`log_panel`], or with `compact` its reduced form (as [`compact_linear_panel`]).
///
/// # Errors
/// A backend failure.
pub fn log_panel_sized<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    sizes: &Sizes,
    axes: &Axes,
    compact: bool,
) -> Result<LogChart<'a, DB>, ChartError> {
    let (w, h) = area.dim_in_pixel();
    let (x_gap, y_gap) = if compact { (50.0, 24.0) } else { (70.0, 32.0) };
    let xt = linear_ticks(&axes.x, tick_count(w, sizes, x_gap));
    let yt = log_ticks(&axes.y, tick_count(h, sizes, y_gap));
    let xs = tick_step(&xt);
    let mut chart = builder(area, sizes, axes, compact)?.build_cartesian_2d(
        linear(&axes.x, xt),
        Ticked {
            inner: LogCoord::from(axes.y.clone().log_scale()),
            ticks: yt,
        },
    )?;
    mesh(&mut chart, sizes, axes, &|v| tick_label(*v, xs), &|v| {
        log_tick_label(*v)
    })?;
    Ok(chart)
}

fn tick_count(pixels: u32, sizes: &Sizes, css_spacing: f64) -> usize {
    ((pixels as f64 / (css_spacing * sizes.scale)).floor() as usize).clamp(2, 10)
}

fn tick_step(ticks: &[f64]) -> f64 {
    match ticks {
        [a, b, ..] => b - a,
        _ => 1.0,
    }
}

fn mesh<DB, X, Y>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<X, Y>>,
    sizes: &Sizes,
    axes: &Axes,
    x_fmt: &dyn Fn(&f64) -> String,
    y_fmt: &dyn Fn(&f64) -> String,
) -> Result<(), ChartError>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    chart
        .configure_mesh()
        .bold_line_style(ShapeStyle::from(&GRID).stroke_width(sizes.stroke(1.0)))
        .light_line_style(TRANSPARENT)
        .axis_style(ShapeStyle::from(&MUTED).stroke_width(sizes.stroke(1.0)))
        .set_all_tick_mark_size(sizes.px(4.0))
        .label_style(sizes.text(11.0, &INK))
        .axis_desc_style(sizes.text(12.0, &INK))
        .x_desc(axes.x_desc.as_str())
        .y_desc(axes.y_desc.as_str())
        .x_label_formatter(x_fmt)
        .y_label_formatter(y_fmt)
        .draw()?;
    Ok(())
}
