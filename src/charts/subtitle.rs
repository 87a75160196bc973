//! The subtitle line every figure carries under its panels, so that a figure pasted into a slide
//! still says what it shows: the mode, the law(s), and the gains that differ from the paper's
//! (Kp = 9, Kv = 4.5, λ = 2, k = 2 per joint), e.g. `redundant mode · NPD and PD · Kv2 = 3.25`
//! or `serial mode · PD · the paper's gains`. A law's own parameters (λ and k of NPD, Ki of PID,
//! …, by the registry's labels) are listed only when a law of the line-up reads them, so a
//! PD-only figure does not list λ and k.

use super::style::{self, Sizes, MUTED};
use super::ChartError;
use crate::controller::ParamId;
use crate::experiment::ExperimentResult;
use crate::scenario;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The subtitle of `result`'s figures.
pub fn subtitle(result: &ExperimentResult) -> String {
    let e = &result.experiment;
    let base = &e.study.base;
    let lineup = &e.study.lineup;
    let laws: Vec<String> = lineup.iter().map(style::contender_name).collect();
    // Kp and Kv, then the own parameters of each law in the line-up (the registry's order),
    // by the registry's labels.
    let read: Vec<ParamId> = ParamId::all()
        .filter(|id| {
            id.owner()
                .is_none_or(|law| lineup.iter().any(|c| c.law == law))
        })
        .collect();
    let changed: Vec<String> = read
        .iter()
        .flat_map(|&id| {
            let (p, given) = (id.parameter(), base.params[id]);
            (0..2)
                .filter(move |&j| given[j] != p.default[j])
                .map(move |j| {
                    format!(
                        "{}{} = {}",
                        p.label,
                        j + 1,
                        scenario::format_number(given[j])
                    )
                })
        })
        .collect();
    let gains = if changed.is_empty() {
        "the paper's gains".to_string()
    } else {
        changed.join(", ")
    };
    let names = match laws.as_slice() {
        [init @ .., last] if !init.is_empty() => format!("{} and {last}", init.join(", ")),
        _ => laws.concat(),
    };
    format!("{} mode · {names} · {gains}", base.mode.name())
}

/// Height of the subtitle band (device pixels).
pub fn band(sizes: &Sizes) -> u32 {
    sizes.px(16.0).max(1) as u32
}

/// Draws the subtitle of `result` centred in `area` (the band under the panels).
///
/// # Errors
/// [`ChartError::Drawing`] when the backend fails.
pub fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    sizes: &Sizes,
    result: &ExperimentResult,
) -> Result<(), ChartError> {
    area.fill(&WHITE)?;
    let (w, h) = area.dim_in_pixel();
    let style = ("sans-serif", sizes.font(10.5))
        .into_font()
        .color(&MUTED)
        .pos(Pos::new(HPos::Center, VPos::Center));
    area.draw(&Text::new(
        subtitle(result),
        (w as i32 / 2, h as i32 / 2),
        style,
    ))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::Experiment;
    use crate::robot::Mode;

    fn result_of(e: Experiment) -> ExperimentResult {
        ExperimentResult {
            experiment: e,
            runs: Vec::new(),
        }
    }

    #[test]
    fn names_the_mode_the_laws_and_only_the_gains_that_differ() {
        let paper = result_of(Experiment::playground_default(Mode::Parallel));
        assert_eq!(
            subtitle(&paper),
            "parallel mode · NPD and PD · the paper's gains"
        );
        let mut e = Experiment::playground_default(Mode::Redundant);
        e.study.base.params[crate::controller::KV] = [4.5, 3.25];
        e.study.base.params[crate::controller::npd::K] = [8.0, 2.0];
        assert_eq!(
            subtitle(&result_of(e.clone())),
            "redundant mode · NPD and PD · Kv2 = 3.25, k1 = 8"
        );
        // PD has no λ or k: a changed k is not PD's gain.
        e.study.set_laws(&[crate::controller::Law::Pd]);
        assert_eq!(subtitle(&result_of(e)), "redundant mode · PD · Kv2 = 3.25");
    }
}
