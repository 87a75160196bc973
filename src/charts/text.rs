//! Text laid out without asking the backend: estimated widths, fitting a text into a width
//! (one line, wrapped, smaller, or cut with "…"), and the number formats and labels the figures
//! print. Widths and font sizes are device pixels.

use crate::robot::Mode;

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
pub(super) fn one_line(text: &str, width: i32, font: f64, min_font: f64) -> Fitted {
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
pub(super) fn ellipsize(text: &str, fits: &dyn Fn(&str) -> bool) -> String {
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

/// `groups` on as many lines as they need, each line at most `width` by `measure`: the groups
/// joined by " · " and packed greedily, a line breaking between groups; a group wider than a line
/// breaks after its commas, a piece still wider at its spaces, and a word still wider between
/// characters. Nothing is cut or shrunk, so every line fits unless one character alone does not.
pub fn wrap_groups(groups: &[String], width: i32, measure: &dyn Fn(&str) -> i32) -> Vec<String> {
    let fits = |s: &str| measure(s) <= width;
    // (piece, joiner before it): " · " between groups, " " inside one, "" inside a word.
    let mut pieces: Vec<(String, &str)> = Vec::new();
    for (i, group) in groups.iter().enumerate() {
        let mut joiner = if i == 0 { "" } else { " · " };
        for piece in split_to_fit(group, &fits) {
            pieces.push((piece.0, joiner));
            joiner = piece.1;
        }
    }
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for (piece, joiner) in pieces {
        let candidate = format!("{line}{joiner}{piece}");
        if line.is_empty() || fits(&candidate) {
            line = candidate;
        } else {
            lines.push(std::mem::replace(&mut line, piece));
        }
    }
    if !line.is_empty() || lines.is_empty() {
        lines.push(line);
    }
    lines
}

/// `text` as pieces that each fit where possible, with the joiner that follows each: the whole
/// text; else its pieces after each ", " (the comma kept); a piece that still does not fit by
/// its words; a word that still does not fit by runs of characters.
fn split_to_fit(text: &str, fits: &dyn Fn(&str) -> bool) -> Vec<(String, &'static str)> {
    if fits(text) {
        return vec![(text.to_string(), " ")];
    }
    let mut out = Vec::new();
    for clause in text.split_inclusive(", ") {
        let clause = clause.strip_suffix(' ').unwrap_or(clause);
        if fits(clause) {
            out.push((clause.to_string(), " "));
            continue;
        }
        for word in clause.split(' ').filter(|w| !w.is_empty()) {
            if fits(word) {
                out.push((word.to_string(), " "));
                continue;
            }
            let mut run = String::new();
            for c in word.chars() {
                let longer = format!("{run}{c}");
                if !run.is_empty() && !fits(&longer) {
                    out.push((std::mem::take(&mut run), ""));
                    run.push(c);
                } else {
                    run = longer;
                }
            }
            out.push((run, " "));
        }
    }
    out
}
