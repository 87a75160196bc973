//! The uniformity map's colour scales: viridis over 0 to a round worst overshoot (%), one scale
//! shared by every heat map or one per map, and the colour bar that reads a scale. Sizes are
//! CSS pixels multiplied by the scale of [`Sizes`].

use super::style::{self, Sizes};
use super::ChartError;
use crate::sweep::{SweepMap, SweepResult};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::ops::Range;
use std::str::FromStr;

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

/// Whether the heat maps share one colour scale or each has its own.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ColourScale {
    /// One scale over every map, so maps compare by colour (one colour bar).
    #[default]
    Shared,
    /// A scale per map from 0 to its own worst cell (a colour bar per map), so a map that
    /// barely overshoots still shows where it does.
    PerMap,
}

impl FromStr for ColourScale {
    type Err = ChartError;

    /// `shared` or `per` (the page's `mapScale=`).
    fn from_str(s: &str) -> Result<Self, ChartError> {
        match s {
            "shared" => Ok(ColourScale::Shared),
            "per" => Ok(ColourScale::PerMap),
            other => Err(ChartError::ColourScale(other.to_string())),
        }
    }
}

/// 0 to `worst` rounded up to a tick of about a tenth of the range (0 to 1 % when nothing
/// overshoots).
fn round_range(worst: f64) -> Range<f64> {
    if worst <= 0.0 || !worst.is_finite() {
        return 0.0..1.0;
    }
    let ticks = style::linear_ticks(&(0.0..worst), 10);
    let step = match ticks.as_slice() {
        [a, b, ..] => b - a,
        _ => worst,
    };
    0.0..(worst / step).ceil() * step
}

/// The shared colour scale: 0 to the worst overshoot of all maps, rounded up to a round tick
/// (0 to 1 % when nothing overshoots).
pub fn colour_range(sweep: &SweepResult) -> Range<f64> {
    round_range(
        sweep
            .maps
            .iter()
            .map(SweepMap::worst_overshoot_pct)
            .fold(0.0, f64::max),
    )
}

/// The colour scale of each map in `sweep.maps` order: all [`colour_range`] when shared, each
/// map's own worst cell rounded up when per map.
pub fn colour_ranges(sweep: &SweepResult, scale: ColourScale) -> Vec<Range<f64>> {
    match scale {
        ColourScale::Shared => vec![colour_range(sweep); sweep.maps.len()],
        ColourScale::PerMap => sweep
            .maps
            .iter()
            .map(|m| round_range(m.worst_overshoot_pct()))
            .collect(),
    }
}

/// Draws the colour bar of `colours` in `area`, spanning the absolute pixel rows `rows` of the
/// heat maps it reads, headed `heading`.
///
/// # Errors
/// A backend failure.
pub fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    sizes: &Sizes,
    colours: &Range<f64>,
    rows: Range<i32>,
    compact: bool,
    heading: &str,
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
    let ticks = style::linear_ticks(colours, if height < sizes.px(90.0) { 3 } else { 5 });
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
        heading.to_string(),
        (0, top - sizes.px(8.0)),
        sizes
            .text(12.0, &style::INK)
            .pos(Pos::new(HPos::Left, VPos::Bottom)),
    ))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viridis_ends_and_clamps() {
        assert_eq!(viridis(0.0), RGBColor(0x44, 0x01, 0x54));
        assert_eq!(viridis(1.0), RGBColor(0xfd, 0xe7, 0x25));
        assert_eq!(viridis(-1.0), viridis(0.0));
        assert_eq!(viridis(f64::NAN), viridis(0.0));
        assert_eq!(viridis(0.5), RGBColor(0x26, 0x82, 0x8e));
    }

    #[test]
    fn ranges_round_up_to_a_tick_of_about_a_tenth() {
        // 3.19 %: ticks of 0.5 over 0..3.19, so the scale ends at 3.5; 19.4 %: ticks of 2 → 20.
        assert_eq!(round_range(3.19), 0.0..3.5);
        assert_eq!(round_range(19.4), 0.0..20.0);
        assert_eq!(round_range(0.0), 0.0..1.0);
        assert_eq!("per".parse::<ColourScale>().unwrap(), ColourScale::PerMap);
        assert!("both".parse::<ColourScale>().is_err());
    }
}
