//! The design table of docs/design.md: the default design ([`Design::new`]) of each law
//! in each mode, one Markdown row per design, then how NPD's best compares with PD's per mode.
//! Times in s, overshoot in %, torques in N·m.
//!
//! "Best" is the worst settling time over the design grid of a design that meets its bounds
//! there (the objective the search minimises); NPD is `(t_PD − t_NPD)/t_PD` faster than PD (a
//! negative fraction: slower).

use super::{design, Design, DesignError, DesignResult};
use crate::controller::Law;
use crate::robot::Mode;
use std::time::Instant;

/// One design of the table: its mode, its answer and its native wall time.
#[derive(Debug, Clone)]
pub struct Row {
    /// The mode designed for.
    pub mode: Mode,
    /// The answer (its law is the row's law).
    pub answer: DesignResult,
    /// Wall time of the design, verification included (s).
    pub seconds: f64,
}

/// Runs the default design of every law of `laws` in every mode of `modes` with `budget`
/// evaluations, in that order (modes outer).
///
/// # Errors
/// The first design that fails ([`design`]).
pub fn run(modes: &[Mode], laws: &[Law], budget: usize) -> Result<Vec<Row>, DesignError> {
    designs(modes, laws)
        .map(|(mode, law)| row(mode, law, budget, design))
        .collect()
}

/// [`run`] with the designs, and each candidate's cells, spread over the current rayon pool
/// (native only): the same answers, bit for bit, in the same order; each row's `seconds` is
/// then its wall time beside the designs running with it.
///
/// # Errors
/// As [`run`].
#[cfg(not(target_arch = "wasm32"))]
pub fn run_parallel(modes: &[Mode], laws: &[Law], budget: usize) -> Result<Vec<Row>, DesignError> {
    let designs: Vec<(Mode, Law)> = designs(modes, laws).collect();
    crate::parallel::map(designs.len(), |i| {
        let (mode, law) = designs[i];
        row(mode, law, budget, super::design_parallel)
    })
    .into_iter()
    .collect()
}

/// Every (mode, law) pair, modes outer.
fn designs<'a>(modes: &'a [Mode], laws: &'a [Law]) -> impl Iterator<Item = (Mode, Law)> + 'a {
    modes
        .iter()
        .flat_map(move |&mode| laws.iter().map(move |&law| (mode, law)))
}

/// The row of the default design of `law` in `mode` with `budget` evaluations, searched by
/// `search` and timed.
fn row(
    mode: Mode,
    law: Law,
    budget: usize,
    search: impl Fn(&Design) -> Result<DesignResult, DesignError>,
) -> Result<Row, DesignError> {
    let spec = Design {
        budget,
        ..Design::new(mode, law)
    };
    let t0 = Instant::now();
    let answer = search(&spec)?;
    Ok(Row {
        mode,
        answer,
        seconds: t0.elapsed().as_secs_f64(),
    })
}

/// How much faster NPD's best `npd` is than PD's best `pd`: `(pd − npd)/pd` (negative when
/// slower), or `None` when either has no best (it never met its bounds) or `pd` is not > 0.
pub fn npd_faster(npd: Option<f64>, pd: Option<f64>) -> Option<f64> {
    match (npd, pd) {
        (Some(n), Some(p)) if p > 0.0 => Some((p - n) / p),
        _ => None,
    }
}

/// A fraction of [`npd_faster`] in words: `NPD 24.1 % faster`, `NPD 9.8 % slower`, `equal`, or
/// why there is no comparison.
pub fn describe(fraction: Option<f64>) -> String {
    match fraction {
        None => "no comparison (a law met no bound)".into(),
        Some(f) if f.abs() < 5e-4 => "equal".into(),
        Some(f) if f > 0.0 => format!("NPD {:.1} % faster", 100.0 * f),
        Some(f) => format!("NPD {:.1} % slower", -100.0 * f),
    }
}

/// A design's best: its worst settling time on the design grid if it met its bounds there.
pub fn best(answer: &DesignResult) -> Option<f64> {
    answer.worst.settling_time.filter(|_| answer.feasible)
}

fn mode_name(mode: Mode) -> String {
    serde_json::to_value(mode)
        .ok()
        .and_then(|v| v.as_str().map(String::from))
        .unwrap_or_default()
}

/// The rows as a Markdown table, then, for each mode with both an NPD and a PD row, a second
/// table: NPD's best, PD's best and [`describe`] of [`npd_faster`].
pub fn markdown(rows: &[Row]) -> String {
    let show = |t: Option<f64>| t.map_or("never".to_string(), |t| format!("{t:.3}"));
    let mut out = String::from(
        "| mode | law | worst settling (s), 12 × 8 | verified 64 × 64: settling (s) | overshoot (%) | peak τ (N·m) | feasible (design / verified) | gains | time (s) |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let a = &r.answer;
        out += &format!(
            "| {} | {} | {} | {} | {:.3} | {:.1} | {} / {} | `{}` | {:.1} |\n",
            mode_name(r.mode),
            a.law.name(),
            show(a.worst.settling_time),
            show(a.verified.settling_time),
            a.verified.overshoot_pct,
            a.verified.peak_torque,
            a.feasible,
            a.verified_feasible,
            serde_json::to_string(&a.gains).unwrap_or_default(),
            r.seconds
        );
    }
    let find = |mode: Mode, law: Law| {
        rows.iter()
            .find(|r| r.mode == mode && r.answer.law == law)
            .map(|r| best(&r.answer))
    };
    let mut modes: Vec<Mode> = Vec::new();
    for r in rows {
        if !modes.contains(&r.mode) {
            modes.push(r.mode);
        }
    }
    let mut comparison = String::new();
    for mode in modes {
        if let (Some(n), Some(p)) = (find(mode, Law::Npd), find(mode, Law::Pd)) {
            comparison += &format!(
                "| {} | {} | {} | {} |\n",
                mode_name(mode),
                show(n),
                show(p),
                describe(npd_faster(n, p))
            );
        }
    }
    if !comparison.is_empty() {
        out += "\n| mode | NPD's best worst settling (s) | PD's best (s) | NPD against PD |\n|---|---|---|---|\n";
        out += &comparison;
    }
    out
}
