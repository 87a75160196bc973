//! The subtitle line every figure carries under its panels, so that a figure pasted into a slide
//! still says what it shows: the mode, the law(s), and the gains that differ from the paper's
//! (Kp = 9, Kv = 4.5, λ = 2, k = 2 per joint), e.g. `redundant mode · NPD and PD · Kv2 = 3.25`
//! or `serial mode · PD · the paper's gains`. λ and k only matter to NPD, so a PD-only figure
//! does not list them. The robot's parameters that differ from the mode's defaults follow
//! (SPEC §17: `· link = 1.2 m`, `· masses = 2, 1 kg, G not compensated`).

use super::style::{self, Sizes, MUTED};
use super::ChartError;
use crate::controller::Law;
use crate::experiment::ExperimentResult;
use crate::scenario::{self, Scenario};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The subtitle of `result`'s figures.
pub fn subtitle(result: &ExperimentResult) -> String {
    let e = &result.experiment;
    let paper = Scenario::new(e.base.mode, [0.0, 0.0]);
    let lineup = e.lineup();
    let laws: Vec<String> = lineup.iter().map(style::contender_name).collect();
    let mut gains: Vec<(&str, [f64; 2], [f64; 2])> =
        vec![("Kp", e.base.kp, paper.kp), ("Kv", e.base.kv, paper.kv)];
    if lineup.iter().any(|c| c.law == Law::Npd) {
        gains.push(("λ", e.base.lambda, paper.lambda));
        gains.push(("k", e.base.k, paper.k));
    }
    let changed: Vec<String> = gains
        .iter()
        .flat_map(|&(name, given, paper)| {
            (0..2)
                .filter(move |&j| given[j] != paper[j])
                .map(move |j| format!("{name}{} = {}", j + 1, scenario::format_number(given[j])))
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
    let robot = robot_changes(&e.base);
    if robot.is_empty() {
        format!("{} mode · {names} · {gains}", e.base.mode.name())
    } else {
        let robot = robot.join(", ");
        format!("{} mode · {names} · {gains} · {robot}", e.base.mode.name())
    }
}

/// The robot parameters of `base` that differ from its mode's defaults, as `name = value unit`,
/// and `G not compensated` for an arm whose gravity is left to the law.
pub fn robot_changes(base: &Scenario) -> Vec<String> {
    let given = base.robot.model_unchecked(base.mode);
    let default = crate::robot::Model::default_for(base.mode);
    let n = scenario::format_number;
    let pair = |name: &str, v: [f64; 2], d: [f64; 2], unit: &str| {
        (v != d).then(|| format!("{name} = {}, {} {unit}", n(v[0]), n(v[1])))
    };
    let one = |name: &str, v: f64, d: f64, unit: &str| {
        (v != d).then(|| format!("{name} = {} {unit}", n(v)))
    };
    let mut out: Vec<String> = match (given, default) {
        (crate::robot::Model::Sepa(s), crate::robot::Model::Sepa(d)) => [
            pair("inertia", s.inertia, d.inertia, "kg·m²"),
            one("coupling", s.coupling, d.coupling, "kg·m²"),
            one("link", s.link, d.link, "m"),
        ]
        .into_iter()
        .flatten()
        .collect(),
        (crate::robot::Model::Arm(a), crate::robot::Model::Arm(d)) => {
            let (a, d) = (a.params, d.params);
            [
                pair("masses", a.masses, d.masses, "kg"),
                pair("lengths", a.lengths, d.lengths, "m"),
                pair("com", a.com, d.com, "m"),
                pair("inertias", a.inertias, d.inertias, "kg·m²"),
                one("g", a.gravity, d.gravity, "m/s²"),
            ]
            .into_iter()
            .flatten()
            .collect()
        }
        _ => Vec::new(),
    };
    if base.mode == crate::robot::Mode::Arm && !base.compensates() && !base.robot().is_weightless()
    {
        out.push("G not compensated".into());
    }
    out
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
        e.base.kv = [4.5, 3.25];
        e.base.k = [8.0, 2.0];
        assert_eq!(
            subtitle(&result_of(e.clone())),
            "redundant mode · NPD and PD · Kv2 = 3.25, k1 = 8"
        );
        // PD has no λ or k: a changed k is not PD's gain.
        e.laws = vec![Law::Pd];
        assert_eq!(subtitle(&result_of(e)), "redundant mode · PD · Kv2 = 3.25");
    }
}
