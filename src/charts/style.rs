//! What every chart shares in look: colours, sizes scaled by the device pixel ratio, and strokes.
//! The rest of the shared chart code lives by job beside it: [`super::text`] (text widths,
//! fitting, number formats, labels), [`super::axes`] (ranges, ticks, tick labels, panels),
//! [`super::legend`] (legend entries, the figure frame, which runs a figure shows) and
//! [`super::curves`] (curves with decimation to about one point per pixel column, notes).
//!
//! This module re-exports every public item of those four, so `style::fit_text`,
//! `style::frame`, `style::linear_panel` or `style::draw_curve` still resolve as they did when
//! they all lived here.
//!
//! All sizes here are CSS pixels at `scale` = 1 and are multiplied by [`Options::scale`]; the
//! drawing backend works in device pixels.

use super::Options;
use crate::experiment::{ExperimentResult, Run};
use plotters::prelude::*;

pub use super::axes::{
    linear_panel, linear_ticks, log_panel, log_range, log_tick_label, log_ticks, padded_range,
    tick_label, Axes, LinearChart, LogChart, Ticked,
};
pub use super::curves::{clamp_point, draw_curve, draw_points, draw_series, note, zip, Scratch};
pub use super::legend::{
    both_laws, contender_legend, contender_name, frame, indexed_runs, law_legend,
    several_contenders, shared_legend, single_law_suffix, step_entries, step_legend, LegendItem,
    Swatch,
};
pub use super::text::{fit_text, joint_label, number, step_label, text_width, Fit, Fitted};

/// Step colours, in step order (D3 category10), then each at 60 % intensity ([`step_color`]).
pub const PALETTE: [RGBColor; 10] = [
    RGBColor(0x1f, 0x77, 0xb4),
    RGBColor(0xff, 0x7f, 0x0e),
    RGBColor(0x2c, 0xa0, 0x2c),
    RGBColor(0xd6, 0x27, 0x28),
    RGBColor(0x94, 0x67, 0xbd),
    RGBColor(0x8c, 0x56, 0x4b),
    RGBColor(0xe3, 0x77, 0xc2),
    RGBColor(0x7f, 0x7f, 0x7f),
    RGBColor(0xbc, 0xbd, 0x22),
    RGBColor(0x17, 0xbe, 0xcf),
];

/// Text and axes.
pub const INK: RGBColor = RGBColor(0x22, 0x22, 0x22);
/// Secondary text (notes, law samples in the legend).
pub const MUTED: RGBColor = RGBColor(0x55, 0x55, 0x55);
/// Grid lines.
pub const GRID: RGBColor = RGBColor(0xe4, 0xe4, 0xe4);
/// The switching line y = −λx of the phase plane (SPEC §3).
pub const SWITCHING_LINE: RGBColor = RGBColor(0x11, 0x11, 0x11);
/// The desirable region of the phase plane, drawn with [`REGION_OPACITY`].
pub const REGION: RGBColor = RGBColor(0x4c, 0xaf, 0x50);
/// Opacity of the desirable region's fill.
pub const REGION_OPACITY: f64 = 0.16;

/// The colour of step number `index`: 20 distinct colours, then the cycle again. Steps 11 to 20
/// (an experiment has at most 20) take each [`PALETTE`] colour at 60 % of its intensity, so that
/// m = 0.1 and m = 1.1 of a 20-step view are told apart; all of these keep a contrast of at least
/// 5:1 on white (category20's light partners fall to 1.5:1).
pub fn step_color(index: usize) -> RGBColor {
    let n = PALETTE.len();
    let dim = |v: u8| ((u16::from(v) * 6 + 5) / 10) as u8; // 0.6 v, rounded
    match index % (2 * n) {
        i if i < n => PALETTE[i],
        i => {
            let RGBColor(r, g, b) = PALETTE[i - n];
            RGBColor(dim(r), dim(g), dim(b))
        }
    }
}

/// Sizes in device pixels for one `scale`.
#[derive(Debug, Clone, Copy)]
pub struct Sizes {
    /// The device pixel ratio.
    pub scale: f64,
}

impl Sizes {
    /// Sizes for `options` (its scale was checked by [`super::draw`]).
    pub fn new(options: &Options) -> Self {
        Sizes {
            scale: options.scale,
        }
    }

    /// `css` pixels in device pixels, at least 1.
    pub fn px(&self, css: f64) -> i32 {
        (css * self.scale).round().max(1.0) as i32
    }

    /// A stroke width of `css` pixels.
    pub fn stroke(&self, css: f64) -> u32 {
        self.px(css) as u32
    }

    /// A font of `css` pixels.
    pub fn font(&self, css: f64) -> f64 {
        css * self.scale
    }

    /// A text style of `css` pixels in `color`.
    pub fn text(&self, css: f64, color: &RGBColor) -> TextStyle<'static> {
        ("sans-serif", self.font(css)).into_font().color(color)
    }
}

/// A line's dash pattern. Each contender of a line-up has its own ([`contender_dash`]): the
/// colour stays the step's, so the pattern tells contenders apart.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Dash {
    /// Continuous.
    Solid,
    /// Dashes (PD's style when NPD comes first, the targets, the flat configurations).
    Dashed,
    /// Dots.
    Dotted,
    /// Dash, dot.
    DashDot,
    /// Long dashes.
    LongDash,
    /// Dash, dot, dot.
    DashDotDot,
}

/// The dash of each contender, in line-up order: the first solid, so a single contender and NPD
/// in the paper's pair look as they always did. A line-up longer than this (one contender per
/// law, [`crate::contender::CONTENDERS_MAX`]) starts again from the first; the contenders'
/// colours still differ.
pub const CONTENDER_DASHES: [Dash; 6] = [
    Dash::Solid,
    Dash::Dashed,
    Dash::Dotted,
    Dash::DashDot,
    Dash::LongDash,
    Dash::DashDotDot,
];

/// The dash of contender number `index` (0-based; cycles past the last).
pub fn contender_dash(index: usize) -> Dash {
    CONTENDER_DASHES[index % CONTENDER_DASHES.len()]
}

impl Dash {
    /// The on/off lengths (CSS pixels, repeated from an "on") of a line `width` CSS pixels wide,
    /// or `None` for a solid line. Dots are as long as the line is wide, so they read as dots.
    pub fn pattern(self, width: f64) -> Option<Vec<f64>> {
        let thin = width < 1.5;
        let dot = width.max(1.0);
        match self {
            Dash::Solid => None,
            Dash::Dashed if thin => Some(vec![6.0, 4.0]),
            Dash::Dashed => Some(vec![8.0, 5.0]),
            Dash::Dotted => Some(vec![dot, 2.0 * dot]),
            Dash::DashDot => Some(vec![9.0, 3.5, dot, 3.5]),
            Dash::LongDash => Some(vec![18.0, 5.0]),
            Dash::DashDotDot => Some(vec![9.0, 3.0, dot, 3.0, dot, 3.0]),
        }
    }
}

/// How a curve is stroked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stroke {
    /// Colour.
    pub color: RGBColor,
    /// Width in CSS pixels.
    pub width: f64,
    /// Dash pattern ([`Dash::Dashed`] for targets; a contender's own, [`contender_dash`]).
    pub dash: Dash,
}

/// Above this many runs in one chart its curves are drawn [`THIN`] instead of [`WIDE`].
pub const MANY_RUNS: usize = 16;
/// The width (CSS px) of a run's curve among at most [`MANY_RUNS`].
pub const WIDE: f64 = 2.0;
/// The width (CSS px) of a run's curve among more than [`MANY_RUNS`]: 40 curves (20 steps, two
/// contenders) overlap less, and a browser without a GPU rasters a one-pixel line about ten
/// times faster than a two-pixel one (Skia's hairlines).
pub const THIN: f64 = 1.0;

/// Curve style of a run of `result`: its step's colour, its contender's dash ([`contender_dash`]:
/// the first contender solid, the second dashed, …), so two PD contenders with different gains
/// are told apart; [`WIDE`], or [`THIN`] among more than [`MANY_RUNS`] runs.
pub fn run_stroke(result: &ExperimentResult, run: &Run, step_index: usize) -> Stroke {
    Stroke {
        color: step_color(step_index),
        width: curve_width(result),
        dash: contender_dash(run.contender_index),
    }
}

/// The width (CSS px) of `result`'s curves, and of its legend's swatches: [`WIDE`], or [`THIN`]
/// among more than [`MANY_RUNS`] runs.
pub fn curve_width(result: &ExperimentResult) -> f64 {
    if result.runs.len() > MANY_RUNS {
        THIN
    } else {
        WIDE
    }
}

/// The pattern of `dash` for a line `width` CSS pixels wide, in device pixels (each at least 1).
pub fn dash_pattern(sizes: &Sizes, dash: Dash, width: f64) -> Option<Vec<i32>> {
    dash.pattern(width)
        .map(|p| p.into_iter().map(|v| sizes.px(v)).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_step_of_an_experiment_has_its_own_colour() {
        let colours: Vec<RGBColor> = (0..crate::experiment::STEPS_MAX).map(step_color).collect();
        for (i, a) in colours.iter().enumerate() {
            assert!(!colours[..i].contains(a), "step {i} repeats a colour");
        }
        assert_eq!(step_color(2 * PALETTE.len()), step_color(0));
    }

    #[test]
    fn six_contenders_have_six_distinct_dash_patterns_the_first_solid() {
        for width in [1.0, 2.0] {
            let patterns: Vec<Option<Vec<f64>>> =
                CONTENDER_DASHES.iter().map(|d| d.pattern(width)).collect();
            assert_eq!(patterns[0], None, "the first contender is solid");
            for (i, p) in patterns.iter().enumerate() {
                assert!(
                    !patterns[..i].contains(p),
                    "contender {i} repeats a pattern"
                );
                if let Some(p) = p {
                    // On/off pairs, every length positive: a pattern that draws and has gaps.
                    assert!(p.len() % 2 == 0 && p.iter().all(|&v| v > 0.0), "{p:?}");
                }
            }
        }
        assert_eq!(contender_dash(CONTENDER_DASHES.len()), Dash::Solid);
    }

    #[test]
    fn device_pixel_patterns_scale_with_the_pixel_ratio() {
        let at = |scale| dash_pattern(&Sizes { scale }, Dash::DashDot, 2.0).unwrap();
        assert_eq!(at(1.0), vec![9, 4, 2, 4]); // 3.5 rounds to 4
        assert_eq!(at(2.0), vec![18, 7, 4, 7]);
        assert_eq!(dash_pattern(&Sizes { scale: 2.0 }, Dash::Solid, 2.0), None);
    }
}
