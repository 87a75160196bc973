//! What every chart shares: colours, sizes scaled by the device pixel ratio, the figure frame
//! (title, legend, panels), axes with chosen ticks (linear and log), and curve drawing with
//! decimation to about one point per pixel column.
//!
//! All sizes here are CSS pixels at `scale` = 1 and are multiplied by [`Options::scale`]; the
//! drawing backend works in device pixels.

use super::{ChartError, Options};
use crate::controller::Law;
use crate::experiment::{ExperimentResult, Run};
use crate::robot::Mode;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::ops::Range;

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

/// "0.25", "1", "1.5": the shortest form of a magnitude as typed, or 4 significant digits for
/// values that do not print short (0.30000000000000004 → "0.3").
pub fn number(v: f64) -> String {
    let plain = format!("{v}");
    if plain.len() <= 7 {
        return plain;
    }
    let fixed = format!("{v:.4}");
    let trimmed = fixed.trim_end_matches('0').trim_end_matches('.');
    if trimmed.is_empty() || trimmed == "-0" || trimmed == "0" {
        format!("{v:.3e}")
    } else {
        trimmed.to_string()
    }
}

/// The legend text of a step: "m = 0.25 rad".
pub fn step_label(m: f64) -> String {
    format!("m = {} rad", number(m))
}

/// Joint names per mode (SPEC §1): "q1 = θ1, link AC" and so on.
pub fn joint_label(mode: Mode, joint: usize) -> &'static str {
    match (mode, joint) {
        (Mode::Serial, 0) => "q1 = θ1, links AC & BD",
        (Mode::Serial, _) => "q2 = θ3, links CP & DP",
        (_, 0) => "q1 = θ1, link AC",
        (_, _) => "q2 = θ2, link BD",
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

/// Estimated advance of `c` in em. The classes follow DejaVu Sans, which is wider than Arial,
/// Liberation Sans and Helvetica, so text laid out with these estimates fits with any of them.
fn char_em(c: char) -> f64 {
    match c {
        '\u{0300}'..='\u{036f}' => 0.0,
        ' ' | '.' | ',' | ':' | ';' | '\'' | '!' | '|' | 'i' | 'j' | 'l' | '·' => 0.32,
        'f' | 't' | 'r' | '(' | ')' | '[' | ']' | '/' | '-' | 'I' | 'J' | 'ᵀ' => 0.42,
        '=' | '+' | '−' | '<' | '>' | '≥' | '≤' | '≡' | '~' | '×' | '±' => 0.84,
        'm' | 'w' | 'M' | 'W' | '—' | '…' | '%' | '@' | '½' => 1.0,
        c if c.is_uppercase() => 0.76,
        _ => 0.64,
    }
}

/// Bold text is this much wider than regular.
const BOLD: f64 = 1.1;

/// Estimated width of `text` at `font` pixels (regular weight). Layout uses this instead of
/// asking the backend: in the browser plotters measures each string through the DOM, which is
/// slow, and layout only needs a generous estimate.
pub fn text_width(text: &str, font: f64) -> i32 {
    (text.chars().map(char_em).sum::<f64>() * font).ceil() as i32
}

/// Text broken into lines that fit a width, and the font size they were fitted at.
#[derive(Debug, Clone, PartialEq)]
pub struct Fitted {
    /// The lines, top to bottom.
    pub lines: Vec<String>,
    /// Font size in device pixels (at most the size asked for).
    pub font: f64,
}

/// How [`fit_text`] may make a text fit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fit {
    /// Font size wanted (device pixels).
    pub font: f64,
    /// Smallest font size allowed (device pixels).
    pub min_font: f64,
    /// Most lines allowed (at least 1).
    pub max_lines: usize,
    /// Bold text (wider).
    pub bold: bool,
}

/// Fits `text` into `width` device pixels: on one line if it fits; else wrapped onto up to
/// [`Fit::max_lines`] lines, breaking preferably at " — ", then after a comma or colon, then at
/// any space; else at smaller font sizes down to [`Fit::min_font`]; else, as a last resort, the
/// last line is cut with "…". Widths are [`text_width`] estimates.
pub fn fit_text(text: &str, width: i32, fit: Fit) -> Fitted {
    let weight = if fit.bold { BOLD } else { 1.0 };
    let measure = |s: &str, font: f64| (text_width(s, font) as f64 * weight).ceil() as i32;
    let min_font = fit.min_font.min(fit.font);
    let mut font = fit.font;
    loop {
        if let Some(lines) = wrap(text, width, fit.max_lines, &|s| measure(s, font)) {
            return Fitted { lines, font };
        }
        if font <= min_font {
            break;
        }
        font = (font * 0.92).max(min_font);
    }
    let fits = |s: &str| measure(s, font) <= width;
    let lines = greedy(text, fit.max_lines.max(1), &fits)
        .iter()
        .map(|line| ellipsize(line, &fits))
        .collect();
    Fitted { lines, font }
}

/// `text` on one line of regular weight in `width`: smaller (down to `min_font`) or cut if need be.
fn one_line(text: &str, width: i32, font: f64, min_font: f64) -> Fitted {
    fit_text(
        text,
        width.max(1),
        Fit {
            font,
            min_font,
            max_lines: 1,
            bold: false,
        },
    )
}

/// `text` on at most `max_lines` lines that each fit (`width` by `measure`), if possible.
fn wrap(
    text: &str,
    width: i32,
    max_lines: usize,
    measure: &dyn Fn(&str) -> i32,
) -> Option<Vec<String>> {
    if measure(text) <= width {
        return Some(vec![text.to_string()]);
    }
    if max_lines < 2 {
        return None;
    }
    // Two lines: the best single break; more lines: greedy.
    let mut best: Option<(u32, i32, Vec<String>)> = None;
    for (i, _) in text.match_indices(' ') {
        let (head, tail) = (&text[..i], &text[i + 1..]);
        let (first, second, rank) = if let Some(h) = head.strip_suffix(" —") {
            (h, tail, 0)
        } else if tail.starts_with("— ") {
            continue;
        } else if head.ends_with(',') || head.ends_with(':') {
            (head, tail, 1)
        } else {
            (head, tail, 2)
        };
        let (a, b) = (measure(first), measure(second));
        if first.is_empty() || second.is_empty() || a > width || b > width {
            continue;
        }
        let imbalance = (a - b).abs();
        if best
            .as_ref()
            .is_none_or(|(r, d, _)| (rank, imbalance) < (*r, *d))
        {
            best = Some((rank, imbalance, vec![first.to_string(), second.to_string()]));
        }
    }
    if let Some((_, _, lines)) = best {
        return Some(lines);
    }
    let fits = |s: &str| measure(s) <= width;
    let lines = greedy(text, usize::MAX, &fits);
    (lines.len() <= max_lines && lines.iter().all(|l| fits(l))).then_some(lines)
}

/// Greedy word wrap onto at most `max_lines` lines; the last line takes the rest.
fn greedy(text: &str, max_lines: usize, fits: &dyn Fn(&str) -> bool) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut current = String::new();
    let mut words = text.split(' ').peekable();
    while let Some(word) = words.next() {
        let candidate = if current.is_empty() {
            word.to_string()
        } else {
            format!("{current} {word}")
        };
        if !current.is_empty() && !fits(&candidate) && lines.len() + 1 < max_lines {
            lines.push(std::mem::take(&mut current));
            current = word.to_string();
        } else {
            current = candidate;
        }
        if words.peek().is_none() {
            lines.push(std::mem::take(&mut current));
        }
    }
    if lines.is_empty() {
        lines.push(String::new());
    }
    lines
}

/// `text` cut to fit, ending in "…" (just "…" if nothing else fits).
fn ellipsize(text: &str, fits: &dyn Fn(&str) -> bool) -> String {
    if fits(text) {
        return text.to_string();
    }
    let mut chars: Vec<char> = text.chars().collect();
    while !chars.is_empty() {
        chars.pop();
        let cut: String = chars.iter().collect();
        let candidate = format!("{}…", cut.trim_end());
        if fits(&candidate) {
            return candidate;
        }
    }
    "…".into()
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

/// A legend entry's sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Swatch {
    /// A short line.
    Line(Stroke),
    /// A filled patch of `color` at `opacity`.
    Patch(RGBColor, f64),
    /// A filled circle (trajectory start).
    Marker(RGBColor),
}

/// One legend entry.
#[derive(Debug, Clone, PartialEq)]
pub struct LegendItem {
    /// What it looks like.
    pub swatch: Swatch,
    /// What it means.
    pub label: String,
}

/// Curve style of a run: step colour; PD dashed when the result also has NPD runs.
pub fn run_stroke(run: &Run, step_index: usize, both_laws: bool) -> Stroke {
    Stroke {
        color: step_color(step_index),
        width: 2.0,
        dashed: both_laws && run.law == Law::Pd,
    }
}

/// Runs with their step index (position of the run's step in the experiment's list).
pub fn indexed_runs(result: &ExperimentResult) -> impl Iterator<Item = (usize, &Run)> {
    let steps = &result.experiment.steps;
    result.runs.iter().enumerate().map(move |(i, run)| {
        let index = steps.iter().position(|&m| m == run.step).unwrap_or(i);
        (index, run)
    })
}

/// Whether the result holds runs of both laws.
pub fn both_laws(result: &ExperimentResult) -> bool {
    let has = |law| result.runs.iter().any(|r| r.law == law);
    has(Law::Npd) && has(Law::Pd)
}

/// ", NPD" or ", PD" for a title when the result holds one law only; empty when it holds both
/// (the legend then says which line style is which law).
pub fn single_law_suffix(result: &ExperimentResult) -> &'static str {
    let has = |law| result.runs.iter().any(|r| r.law == law);
    match (has(Law::Npd), has(Law::Pd)) {
        (true, false) => ", NPD",
        (false, true) => ", PD",
        _ => "",
    }
}

/// Legend entries for each distinct step, in step order, then the law styles when both laws are
/// shown.
pub fn step_legend(result: &ExperimentResult) -> Vec<LegendItem> {
    let mut items: Vec<LegendItem> = Vec::new();
    let mut seen: Vec<usize> = Vec::new();
    for (index, run) in indexed_runs(result) {
        if !seen.contains(&index) {
            seen.push(index);
            items.push(LegendItem {
                swatch: Swatch::Line(Stroke {
                    color: step_color(index),
                    width: 2.0,
                    dashed: false,
                }),
                label: step_label(run.step),
            });
        }
    }
    if both_laws(result) {
        items.extend(law_legend());
    }
    items
}

/// The two law entries: NPD solid, PD dashed.
pub fn law_legend() -> [LegendItem; 2] {
    let line = |dashed| {
        Swatch::Line(Stroke {
            color: MUTED,
            width: 2.0,
            dashed,
        })
    };
    [
        LegendItem {
            swatch: line(false),
            label: "NPD, eq. 4".into(),
        },
        LegendItem {
            swatch: line(true),
            label: "PD, eq. 2".into(),
        },
    ]
}

/// Checks that the area can hold `panels` side by side.
fn check_size<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    panels: usize,
) -> Result<(), ChartError> {
    let (w, h) = root.dim_in_pixel();
    let need = (80 * panels.max(1) as u32, 120);
    if w < need.0 || h < need.1 {
        return Err(ChartError::TooSmall { size: (w, h), need });
    }
    Ok(())
}

/// Clears `root`, draws the title and the legend, and returns `panels` areas side by side.
///
/// # Errors
/// [`ChartError::TooSmall`] if the area cannot hold the panels, or a backend failure.
pub fn frame<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    sizes: &Sizes,
    title: &str,
    legend: &[LegendItem],
    panels: usize,
) -> Result<Vec<DrawingArea<DB, Shift>>, ChartError> {
    check_size(root, panels)?;
    root.fill(&WHITE)?;
    let (w, _) = root.dim_in_pixel();
    let w = w as i32;
    let margin = sizes.px(8.0);
    let title = fit_text(
        title,
        w - 2 * margin,
        Fit {
            font: sizes.font(15.0),
            min_font: sizes.font(11.0),
            max_lines: 2,
            bold: true,
        },
    );
    let line_h = (title.font * 1.25).round() as i32;
    let title_style = ("sans-serif", title.font, FontStyle::Bold)
        .into_font()
        .color(&INK)
        .pos(Pos::new(HPos::Center, VPos::Top));
    for (i, line) in title.lines.iter().enumerate() {
        let at = (w / 2, margin + i as i32 * line_h);
        root.draw(&Text::new(line.clone(), at, title_style.clone()))?;
    }
    let mut y =
        margin + (title.lines.len() as i32 - 1) * line_h + (title.font * 1.45).round() as i32;
    y += draw_legend(root, sizes, legend, (margin, y), w - 2 * margin)?;
    let (_, rest) = root.split_vertically(y + sizes.px(2.0));
    Ok(rest.split_evenly((1, panels.max(1))))
}

/// Draws the legend as centred rows starting at `origin`, wrapping at `width`; returns its height.
/// An entry wider than `width` makes the whole legend's font smaller (down to 9 CSS px), and a
/// label that still does not fit is cut with "…".
fn draw_legend<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    sizes: &Sizes,
    items: &[LegendItem],
    origin: (i32, i32),
    width: i32,
) -> Result<i32, ChartError> {
    if items.is_empty() {
        return Ok(0);
    }
    let swatch_w = sizes.px(26.0);
    let pad = sizes.px(5.0);
    let gap = sizes.px(16.0);
    let room = (width - swatch_w - pad).max(1);
    let widest = items
        .iter()
        .map(|item| text_width(&item.label, 1.0))
        .max()
        .unwrap_or(1)
        .max(1);
    let font = (room as f64 / widest as f64)
        .floor()
        .clamp(sizes.font(9.0), sizes.font(12.0));
    let fits = |s: &str| text_width(s, font) <= room;
    let labels: Vec<String> = items.iter().map(|i| ellipsize(&i.label, &fits)).collect();
    let row_h = (font * 1.6).round() as i32;
    let entry_w = |label: &str| swatch_w + pad + text_width(label, font);
    // Greedy rows.
    let mut rows: Vec<(usize, usize, i32)> = Vec::new();
    let (mut start, mut row_w) = (0, 0);
    for (i, label) in labels.iter().enumerate() {
        let e = entry_w(label);
        let next = if i == start { e } else { row_w + gap + e };
        if next > width && i > start {
            rows.push((start, i, row_w));
            start = i;
            row_w = e;
        } else {
            row_w = next;
        }
    }
    rows.push((start, items.len(), row_w));
    let style = ("sans-serif", font)
        .into_font()
        .color(&INK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    for (r, &(from, to, row_w)) in rows.iter().enumerate() {
        let cy = origin.1 + r as i32 * row_h + row_h / 2;
        let mut x = origin.0 + ((width - row_w) / 2).max(0);
        for (item, label) in items[from..to].iter().zip(&labels[from..to]) {
            draw_swatch(root, sizes, item.swatch, (x, cy), swatch_w)?;
            let tx = x + swatch_w + pad;
            root.draw(&Text::new(label.clone(), (tx, cy), style.clone()))?;
            x += entry_w(label) + gap;
        }
    }
    Ok(rows.len() as i32 * row_h)
}

fn draw_swatch<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    sizes: &Sizes,
    swatch: Swatch,
    (x, cy): (i32, i32),
    w: i32,
) -> Result<(), ChartError> {
    match swatch {
        Swatch::Line(stroke) => {
            let style = ShapeStyle::from(&stroke.color).stroke_width(sizes.stroke(stroke.width));
            let points = [(x, cy), (x + w, cy)];
            if stroke.dashed {
                let (dash, space) = dash_pattern(sizes, stroke.width);
                root.draw(&DashedPathElement::new(points, dash, space, style))?;
            } else {
                root.draw(&PathElement::new(points, style))?;
            }
        }
        Swatch::Patch(color, opacity) => {
            let h = sizes.px(6.0);
            root.draw(&Rectangle::new(
                [(x, cy - h), (x + w, cy + h)],
                color.mix(opacity).filled(),
            ))?;
        }
        Swatch::Marker(color) => {
            root.draw(&Circle::new((x + w / 2, cy), sizes.px(4.0), color.filled()))?;
        }
    }
    Ok(())
}

/// Dash and gap lengths (device pixels) for a line `width` CSS pixels wide.
pub fn dash_pattern(sizes: &Sizes, width: f64) -> (i32, i32) {
    if width < 1.5 {
        (sizes.px(6.0), sizes.px(4.0))
    } else {
        (sizes.px(8.0), sizes.px(5.0))
    }
}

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
) -> Result<ChartBuilder<'a, 'b, DB>, ChartError> {
    let (w, _) = area.dim_in_pixel();
    let font = sizes.font(13.0);
    let top = (font * 1.7).round() as i32;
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
    let y_area = sizes.px(62.0).min(w as i32 / 4);
    b.margin_top(top)
        .margin_left(sizes.px(4.0))
        .margin_right(sizes.px(14.0))
        .margin_bottom(sizes.px(4.0))
        .x_label_area_size(sizes.px(40.0))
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
    let (w, h) = area.dim_in_pixel();
    let xt = linear_ticks(&axes.x, tick_count(w, sizes, 70.0));
    let yt = linear_ticks(&axes.y, tick_count(h, sizes, 45.0));
    let (xs, ys) = (tick_step(&xt), tick_step(&yt));
    let mut chart =
        builder(area, sizes, axes)?.build_cartesian_2d(linear(&axes.x, xt), linear(&axes.y, yt))?;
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
    let (w, h) = area.dim_in_pixel();
    let xt = linear_ticks(&axes.x, tick_count(w, sizes, 70.0));
    let yt = log_ticks(&axes.y, tick_count(h, sizes, 32.0));
    let xs = tick_step(&xt);
    let mut chart = builder(area, sizes, axes)?.build_cartesian_2d(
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
    if stroke.dashed {
        let (dash, space) = dash_pattern(sizes, stroke.width);
        area.draw(&DashedPathElement::new(
            points.iter().copied(),
            dash,
            space,
            style,
        ))?;
    } else {
        area.draw(&PathElement::new(points, style))?;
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
