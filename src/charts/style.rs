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
use crate::controller::Law;
use crate::experiment::Run;
use plotters::prelude::*;

pub use super::axes::{
    linear_panel, linear_ticks, log_panel, log_range, log_tick_label, log_ticks, padded_range,
    tick_label, Axes, LinearChart, LogChart, Ticked,
};
pub use super::curves::{clamp_point, draw_curve, draw_points, note, zip, Scratch};
pub use super::legend::{
    both_laws, frame, indexed_runs, law_legend, single_law_suffix, step_legend, LegendItem, Swatch,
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

/// How a curve is stroked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stroke {
    /// Colour.
    pub color: RGBColor,
    /// Width in CSS pixels.
    pub width: f64,
    /// Dashed (PD when both laws are shown, targets), else solid.
    pub dashed: bool,
}

/// Curve style of a run: step colour; PD dashed when the result also has NPD runs.
pub fn run_stroke(run: &Run, step_index: usize, both_laws: bool) -> Stroke {
    Stroke {
        color: step_color(step_index),
        width: 2.0,
        dashed: both_laws && run.law == Law::Pd,
    }
}

/// Dash and gap lengths (device pixels) for a line `width` CSS pixels wide.
pub fn dash_pattern(sizes: &Sizes, width: f64) -> (i32, i32) {
    if width < 1.5 {
        (sizes.px(6.0), sizes.px(4.0))
    } else {
        (sizes.px(8.0), sizes.px(5.0))
    }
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
}
