//! The subtitle every figure carries under its panels, so that a figure pasted into a slide still
//! says what it shows (SPEC §15): the mode, the line-up, and every setting that differs from the
//! defaults — the gains and the laws' parameters (the paper's Kp = 9, Kv = 4.5, λ = 2, k = 2 and
//! SPEC §10's), friction, the start, the reference, the load, the disturbances, t end, the
//! conditions of SPEC §12 and the numerics — e.g. `serial mode · NPD and PD · the paper's gains ·
//! 500 Hz, delay 1, encoder 4096, filter 50 Hz, limit 20 N·m`. A parameter is listed only when a
//! law of the line-up reads it (λ and k for NPD, Ki for PID, …), a contender's own values after
//! its name (`PD, Kv·2: Kv = 9`).
//!
//! The subtitle is a list of groups ([`groups`]), made by the functions of [`GROUPS`] in order;
//! a new setting is one more function there. It wraps onto as many lines as the figure's width
//! needs ([`lines`], breaking between groups first: [`text::wrap_groups`]), and the panels above
//! give up the height ([`band`]), so it is never cut.

use super::style::{self, Sizes, MUTED};
use super::text;
use super::ChartError;
use crate::controller::ParamId;
use crate::experiment::{self, Experiment, ExperimentResult};
use crate::scenario::{self, Reference, Scenario};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// A function that writes some groups of the subtitle (none when its settings are the defaults).
pub type Group = fn(&Experiment) -> Vec<String>;

/// The subtitle's groups in order: mode, line-up, gains, friction, start, reference, load,
/// disturbances, t end, the controller as on the robot (SPEC §12), numerics.
pub const GROUPS: &[Group] = &[
    mode,
    lineup,
    gains,
    friction,
    start,
    reference,
    load,
    disturbances,
    t_end,
    realtime,
    numerics,
];

/// The subtitle's groups for `e` (see [`GROUPS`]).
pub fn groups(e: &Experiment) -> Vec<String> {
    GROUPS.iter().flat_map(|group| group(e)).collect()
}

/// The subtitle of `result`'s figures on one line: its groups joined by " · ".
pub fn subtitle(result: &ExperimentResult) -> String {
    groups(&result.experiment).join(" · ")
}

/// The subtitle of `result` broken into lines that each fit a figure `width` device pixels wide
/// (less a margin on each side) by the charts' text measure ([`text::text_width`]).
pub fn lines(result: &ExperimentResult, width: u32, sizes: &Sizes) -> Vec<String> {
    let font = font(sizes);
    let room = width as i32 - 2 * sizes.px(MARGIN);
    text::wrap_groups(&groups(&result.experiment), room, &|s| {
        text::text_width(s, font)
    })
}

/// Space kept free on each side of a subtitle line (CSS px).
pub const MARGIN: f64 = 6.0;

/// The subtitle's font size (device pixels).
pub fn font(sizes: &Sizes) -> f64 {
    sizes.font(10.5)
}

/// The distance between two subtitle lines (device pixels).
fn line_height(sizes: &Sizes) -> i32 {
    sizes.px(13.0)
}

/// Height of the subtitle band of `count` lines (device pixels).
pub fn band(sizes: &Sizes, count: usize) -> u32 {
    let more = count.saturating_sub(1) as i32 * line_height(sizes);
    (sizes.px(16.0) + more).max(1) as u32
}

/// Draws the subtitle `lines` centred in `area` (the band under the panels, [`band`] high).
///
/// # Errors
/// [`ChartError::Drawing`] when the backend fails.
pub fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    sizes: &Sizes,
    lines: &[String],
) -> Result<(), ChartError> {
    let (w, _) = area.dim_in_pixel();
    let style = ("sans-serif", font(sizes))
        .into_font()
        .color(&MUTED)
        .pos(Pos::new(HPos::Center, VPos::Center));
    let first = band(sizes, 1) as i32 / 2;
    for (i, line) in lines.iter().enumerate() {
        let at = (w as i32 / 2, first + i as i32 * line_height(sizes));
        area.draw(&Text::new(line.clone(), at, style.clone()))?;
    }
    Ok(())
}

/// The scenario of every default for `e`'s mode.
fn defaults(e: &Experiment) -> Scenario {
    Scenario::new(e.study.base.mode, [0.0, 0.0])
}

/// `serial mode`.
fn mode(e: &Experiment) -> Vec<String> {
    vec![format!("{} mode", e.study.base.mode.name())]
}

/// `NPD and PD`: the line-up's names, as the legend writes them.
fn lineup(e: &Experiment) -> Vec<String> {
    let names: Vec<String> = e.study.lineup.iter().map(style::contender_name).collect();
    vec![match names.as_slice() {
        [init @ .., last] if !init.is_empty() => format!("{} and {last}", init.join(", ")),
        _ => names.concat(),
    }]
}

/// The shared gains that differ from the defaults and that a contender reads (`Kv2 = 3.25, k1 =
/// 8`), then each contender's own (`PD, Kv·2: Kv = 9`); `the paper's gains` when there are none.
fn gains(e: &Experiment) -> Vec<String> {
    let lineup = &e.study.lineup;
    let reads = |law: crate::controller::Law, id: ParamId| law.parameters().any(|p| p == id);
    let shared: Vec<String> = ParamId::all()
        .filter(|&id| {
            lineup
                .iter()
                .any(|c| reads(c.law, id) && c.get(id).is_none())
        })
        .flat_map(|id| {
            let p = id.parameter();
            changed(p.label, e.study.base.params[id], p.default)
        })
        .collect();
    let mut out = Vec::new();
    if !shared.is_empty() {
        out.push(shared.join(", "));
    }
    for c in lineup {
        let own: Vec<String> = ParamId::all()
            .filter(|&id| reads(c.law, id))
            .filter_map(|id| {
                c.get(id)
                    .map(|v| changed(id.parameter().label, v, id.parameter().default))
            })
            .flatten()
            .collect();
        if !own.is_empty() {
            out.push(format!("{}: {}", style::contender_name(c), own.join(", ")));
        }
    }
    if out.is_empty() {
        out.push("the paper's gains".into());
    }
    out
}

/// `Kv = 9` when both joints take one value other than the default, else `Kv2 = 3.25` for each
/// joint that differs (`e0 (q2) = 0.3` for a name ending in a digit); nothing when both are
/// the default.
fn changed(name: &str, given: [f64; 2], default: [f64; 2]) -> Vec<String> {
    let value = scenario::format_number;
    if given[0] == given[1] && given[0] != default[0] && given[1] != default[1] {
        return vec![format!("{name} = {}", value(given[0]))];
    }
    (0..2)
        .filter(|&j| given[j] != default[j])
        .map(|j| match name.ends_with(|c: char| c.is_ascii_digit()) {
            true => format!("{name} (q{}) = {}", j + 1, value(given[j])),
            false => format!("{name}{} = {}", j + 1, value(given[j])),
        })
        .collect()
}

/// A number with a true minus sign: `−1.5`.
fn signed(v: f64) -> String {
    text::number(v).replacen('-', "−", 1)
}

/// `(0.1, −1.2)`.
fn pair(v: [f64; 2]) -> String {
    format!("({}, {})", signed(v[0]), signed(v[1]))
}

/// `0.5 unit` when both joints share the value, else `(0.5, 0) unit`.
fn per_joint(v: [f64; 2], unit: &str) -> String {
    if v[0] == v[1] {
        format!("{} {unit}", signed(v[0]))
    } else {
        format!("{} {unit}", pair(v))
    }
}

/// `friction 0.5 N·m·s/rad`.
fn friction(e: &Experiment) -> Vec<String> {
    let b = e.study.base.friction;
    (b != defaults(e).friction)
        .then(|| format!("friction {}", per_joint(b, "N·m·s/rad")))
        .into_iter()
        .collect()
}

/// `q0 = (0.1, 1.2) rad`, `q̇0 = (2, −1) rad/s`, `direction (1, 1)`: the start and the steps'
/// direction, each when not the default.
fn start(e: &Experiment) -> Vec<String> {
    let default = defaults(e);
    let mut out = Vec::new();
    if e.study.base.q0 != default.q0 {
        out.push(format!("q0 = {} rad", pair(e.study.base.q0)));
    }
    if e.study.base.qdot0 != default.qdot0 {
        out.push(format!("q̇0 = {} rad/s", pair(e.study.base.qdot0)));
    }
    if e.study.direction != experiment::DEFAULT_DIRECTION {
        out.push(format!("direction {}", pair(e.study.direction)));
    }
    out
}

/// `double pulse 0.5 s, gap 0.5 s` (SPEC §11).
fn reference(e: &Experiment) -> Vec<String> {
    match e.study.base.reference {
        Reference::Step => Vec::new(),
        Reference::DoublePulse { width, gap } => vec![format!(
            "double pulse {} s, gap {} s",
            text::number(width),
            text::number(gap)
        )],
    }
}

/// `load (1, 0) N·m` (SPEC §11).
fn load(e: &Experiment) -> Vec<String> {
    let l = e.study.base.load;
    (l != defaults(e).load)
        .then(|| format!("load {}", per_joint(l, "N·m")))
        .into_iter()
        .collect()
}

/// `pulse (5, 0) N·m at 1 s for 0.2 s`, one group per disturbance (SPEC §11).
fn disturbances(e: &Experiment) -> Vec<String> {
    e.study
        .base
        .disturbances
        .iter()
        .map(|d| {
            format!(
                "pulse {} N·m at {} s for {} s",
                pair(d.torque),
                text::number(d.t),
                text::number(d.duration)
            )
        })
        .collect()
}

/// `t end 4 s`.
fn t_end(e: &Experiment) -> Vec<String> {
    (e.study.base.t_end != defaults(e).t_end)
        .then(|| format!("t end {} s", text::number(e.study.base.t_end)))
        .into_iter()
        .collect()
}

/// `500 Hz, delay 1, encoder 4096, filter 50 Hz, limit 20 N·m` (SPEC §12), what is set of it.
fn realtime(e: &Experiment) -> Vec<String> {
    let s = &e.study.base;
    let mut items = Vec::new();
    if let Some(rate) = s.control_rate {
        items.push(format!("{} Hz", text::number(rate)));
    }
    if s.delay != 0 {
        items.push(format!("delay {}", s.delay));
    }
    if let Some(counts) = s.encoder {
        items.push(format!("encoder {counts}"));
    }
    if let Some(hz) = s.velocity_filter_hz {
        items.push(format!("filter {} Hz", text::number(hz)));
    }
    if let Some([a, b, c]) = s.torque_limit {
        let values = if a == b && b == c {
            text::number(a)
        } else {
            format!(
                "({}, {}, {})",
                text::number(a),
                text::number(b),
                text::number(c)
            )
        };
        items.push(format!("limit {values} N·m"));
    }
    (!items.is_empty())
        .then(|| items.join(", "))
        .into_iter()
        .collect()
}

/// `2001 samples, rtol 1e-8, atol 1e-12`: the integrator's settings, when not the defaults.
fn numerics(e: &Experiment) -> Vec<String> {
    let (s, default) = (&e.study.base, defaults(e));
    let mut items = Vec::new();
    if s.samples != default.samples {
        items.push(format!("{} samples", s.samples));
    }
    if s.rtol != default.rtol {
        items.push(format!("rtol {}", scenario::format_number(s.rtol)));
    }
    if s.atol != default.atol {
        items.push(format!("atol {}", scenario::format_number(s.atol)));
    }
    (!items.is_empty())
        .then(|| items.join(", "))
        .into_iter()
        .collect()
}

#[cfg(test)]
#[path = "subtitle_tests.rs"]
mod tests;
