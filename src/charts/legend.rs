//! The figure frame and its legend: the title (fitted on up to two lines), the legend's entries
//! (one per step, then each contender's line style when the line-up has several) in centred
//! rows, and the panels side by side below; and which runs a figure shows (step indices,
//! contenders) for its legend and title. [`super::Options::legend`] false leaves the steps' and
//! contenders' entries out (the page shows them once, above every chart). Sizes are CSS pixels
//! multiplied by [`super::Options::scale`].

use super::dash::PatternPath;
use super::style::{
    contender_dash, curve_width, dash_pattern, step_color, Dash, Sizes, Stroke, INK, MUTED,
};
use super::text::{ellipsize, fit_text, step_label, text_width, Fit};
use super::{ChartError, Options};
use crate::contender::Contender;
use crate::controller::Law;
use crate::experiment::{ExperimentResult, Run};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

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

/// Whether the result's line-up has more than one contender (each then has its own dash).
pub fn several_contenders(result: &ExperimentResult) -> bool {
    result.experiment.study.lineup.len() > 1
}

/// A law as a figure's legend names it, with the paper's equation where it has one: "NPD, eq.
/// 4", "PD, eq. 2", "PID", "Seraji", "Armstrong", "Lewis" ([`crate::controller::Description::legend`]).
pub fn law_label(law: Law) -> &'static str {
    law.description().legend
}

/// A contender's name in a title or legend: its label, else its law's short name ("NPD", "PD",
/// "PID", "Seraji", "Armstrong", "Lewis": [`Law::label`]).
pub fn contender_name(contender: &Contender) -> String {
    contender
        .label
        .clone()
        .unwrap_or_else(|| contender.law.label().to_string())
}

/// ", NPD", ", PD" or ", <label>" for a title when the line-up has one contender; empty when it
/// has several (the legend then says which line style is which contender).
pub fn single_law_suffix(result: &ExperimentResult) -> String {
    match result.experiment.study.lineup.as_slice() {
        [only] => format!(", {}", contender_name(only)),
        _ => String::new(),
    }
}

/// Legend entries for each distinct step, in step order.
pub fn step_entries(result: &ExperimentResult) -> Vec<LegendItem> {
    let mut items: Vec<LegendItem> = Vec::new();
    let mut seen: Vec<usize> = Vec::new();
    for (index, run) in indexed_runs(result) {
        if !seen.contains(&index) {
            seen.push(index);
            items.push(LegendItem {
                swatch: Swatch::Line(Stroke {
                    color: step_color(index),
                    width: curve_width(result),
                    dash: Dash::Solid,
                }),
                label: step_label(run.step),
            });
        }
    }
    items
}

/// One entry per contender that `keep` accepts, in line-up order, with its dash in grey: the
/// unlabelled paper laws as "NPD, eq. 4" and "PD, eq. 2", the others by [`contender_name`].
/// Empty for a line-up of one (its name is in the title).
pub fn contender_legend(
    result: &ExperimentResult,
    keep: impl Fn(&Contender) -> bool,
) -> Vec<LegendItem> {
    let lineup = &result.experiment.study.lineup;
    if lineup.len() < 2 {
        return Vec::new();
    }
    lineup
        .iter()
        .enumerate()
        .filter(|(_, c)| keep(c))
        .map(|(i, c)| LegendItem {
            swatch: Swatch::Line(Stroke {
                color: MUTED,
                width: curve_width(result),
                dash: contender_dash(i),
            }),
            label: match &c.label {
                None if c.law.description().paper => law_label(c.law).to_string(),
                _ => contender_name(c),
            },
        })
        .collect()
}

/// Legend entries for each distinct step, in step order, then the contenders' line styles when
/// the line-up has several.
pub fn step_legend(result: &ExperimentResult) -> Vec<LegendItem> {
    let mut items = step_entries(result);
    items.extend(contender_legend(result, |_| true));
    items
}

/// [`step_legend`], or nothing when `options.legend` is false (the page's one legend shows it).
pub fn shared_legend(result: &ExperimentResult, options: &Options) -> Vec<LegendItem> {
    if options.legend {
        step_legend(result)
    } else {
        Vec::new()
    }
}

/// The two law entries: NPD solid, PD dashed.
pub fn law_legend() -> [LegendItem; 2] {
    let line = |dash| {
        Swatch::Line(Stroke {
            color: MUTED,
            width: 2.0,
            dash,
        })
    };
    [
        LegendItem {
            swatch: line(Dash::Solid),
            label: law_label(Law::Npd).into(),
        },
        LegendItem {
            swatch: line(Dash::Dashed),
            label: law_label(Law::Pd).into(),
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
    // The legend folds when the panels would get less than ~110 CSS px (or half the figure).
    let (_, h) = root.dim_in_pixel();
    let least = sizes.px(110.0).min(h as i32 / 2);
    let width = w - 2 * margin;
    let fits = |items: &[LegendItem]| {
        let height = draw_legend(root, sizes, items, (margin, y), width, false).unwrap_or(0);
        h as i32 - y - height >= least
    };
    let legend = folded(legend, fits);
    y += draw_legend(root, sizes, &legend, (margin, y), width, true)?;
    let (_, rest) = root.split_vertically(y + sizes.px(2.0));
    Ok(rest.split_evenly((1, panels.max(1))))
}

/// The legend `items` as drawn in a figure too small for all of them, the first that `fits`:
/// every item; the leading run of step entries (solid lines in a step colour) folded to its first
/// and its last ("… m = 2 rad (20 steps)"); the other entries alone; nothing.
pub fn folded(items: &[LegendItem], fits: impl Fn(&[LegendItem]) -> bool) -> Vec<LegendItem> {
    if fits(items) {
        return items.to_vec();
    }
    let steps = items
        .iter()
        .take_while(
            |i| matches!(i.swatch, Swatch::Line(s) if s.dash == Dash::Solid && s.color != MUTED),
        )
        .count();
    let rest = &items[steps..];
    if steps > 2 {
        let last = &items[steps - 1];
        let mut short = vec![
            items[0].clone(),
            LegendItem {
                swatch: last.swatch,
                label: format!("… {} ({steps} steps)", last.label),
            },
        ];
        short.extend_from_slice(rest);
        if fits(&short) {
            return short;
        }
    }
    if steps > 0 && !rest.is_empty() && fits(rest) {
        return rest.to_vec();
    }
    Vec::new()
}

/// Draws the legend as centred rows starting at `origin`, wrapping at `width`; returns its height
/// (and only measures it when `paint` is false). An entry wider than `width` makes the whole
/// legend's font smaller (down to 9 CSS px), and a label that still does not fit is cut with "…".
fn draw_legend<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    sizes: &Sizes,
    items: &[LegendItem],
    origin: (i32, i32),
    width: i32,
    paint: bool,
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
    if !paint {
        return Ok(rows.len() as i32 * row_h);
    }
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
            match dash_pattern(sizes, stroke.dash, stroke.width) {
                Some(pattern) => root.draw(&PatternPath::new(points, pattern, style))?,
                None => root.draw(&PathElement::new(points, style))?,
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
