//! Step experiments (SPEC §4): one base scenario run for a set of step magnitudes m, with
//! target = q0 + m·direction, under each contender of a line-up. This is what the page shows
//! and what `sepa figures` draws.
//!
//! Its spec ([`parse`]) is the page's state as JSON (camelCase, unknown fields refused); its
//! errors name the same paths as a scenario's (`kp[1]`, `steps[3]`).

use crate::contender::Contender;
use crate::controller::Law;
use crate::robot::Mode;
use crate::scenario::table::{Entry, Layout, Slot};
use crate::scenario::{self, Scenario, ScenarioError};
use crate::simulation::{self, simulate, SimResult};
use crate::study::{self, Kind, Spec, Study};
use serde::Serialize;
use std::sync::OnceLock;
use thiserror::Error;

/// Largest number of step magnitudes in one experiment: a view stays interactive.
pub const STEPS_MAX: usize = 20;

/// The playground default steps m ∈ {0.25, 0.5, 1, 1.5, 2} rad.
pub const DEFAULT_STEPS: [f64; 5] = [0.25, 0.5, 1.0, 1.5, 2.0];
/// The playground default direction (+1, −1).
pub const DEFAULT_DIRECTION: [f64; 2] = study::DEFAULT_DIRECTION;
/// The line-up of a spec that names none: NPD, then PD.
pub const DEFAULT_LAWS: [Law; 2] = [Law::Npd, Law::Pd];

/// Why an experiment produced no result.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// The experiment was refused (CLI exit code 2), with the field path (`steps[2]`, `kp[1]`).
    #[error(transparent)]
    Invalid(#[from] ScenarioError),
    /// A run failed (CLI exit code 1), named as the page and the table name it:
    /// `PD, step 4 rad: integration failed: step limit of 1000000 reached at t = 702.5 s`.
    #[error(
        "{}, step {} rad: {source}",
        law.name().to_ascii_uppercase(),
        scenario::format_number(*step)
    )]
    Run {
        /// The run's law.
        law: Law,
        /// Its step magnitude m (rad).
        step: f64,
        /// Why it failed: [`simulation::Error::Numerical`] or [`simulation::Error::NonFinite`].
        source: simulation::Error,
    },
}

impl Error {
    /// The refusal of the input, if that is what the error is (its field path, rule, value).
    pub fn refusal(&self) -> Option<&ScenarioError> {
        match self {
            Error::Invalid(e) => Some(e),
            Error::Run { .. } => None,
        }
    }
}

/// A step experiment in Rust terms: a [`Study`] run for a set of step magnitudes from its
/// base's q0.
#[derive(Debug, Clone, PartialEq)]
pub struct Experiment {
    /// Gains, mode, q0 and numerics shared by every run (its `target` and `controller` are
    /// replaced per run), the line-up and the direction.
    pub study: Study,
    /// Step magnitudes m (rad).
    pub steps: Vec<f64>,
}

/// One run of an experiment.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Run {
    /// The law of this run.
    pub law: Law,
    /// The contender's name (its label, or the law's name).
    pub contender: String,
    /// The contender's position in the line-up (0-based): its line style in the charts.
    #[serde(skip)]
    pub contender_index: usize,
    /// The step magnitude m (rad).
    pub step: f64,
    /// The scenario that was simulated.
    #[serde(skip)]
    pub scenario: Scenario,
    /// Its result.
    pub result: SimResult,
}

/// Every run of an experiment, line-up-major then step order.
#[derive(Debug, Clone, PartialEq)]
pub struct ExperimentResult {
    /// The experiment that was run.
    pub experiment: Experiment,
    /// Runs in line-up × `steps` order.
    pub runs: Vec<Run>,
}

impl Experiment {
    /// SPEC §4's default experiment for `base`, under its controller (its `target` is ignored).
    pub fn new(base: Scenario) -> Self {
        let law = base.controller;
        Experiment {
            study: Study::of_laws(base, &[law]),
            steps: DEFAULT_STEPS.to_vec(),
        }
    }

    /// The playground's default view for `mode`: paper gains, NPD and PD, default steps.
    pub fn playground_default(mode: Mode) -> Self {
        let mut e = Experiment::new(Scenario::new(mode, [0.0, 0.0]));
        e.study.set_laws(&DEFAULT_LAWS);
        e
    }

    /// The scenario for `law` and step magnitude `m`, with the base's gains.
    pub fn scenario(&self, law: Law, m: f64) -> Scenario {
        let base = &self.study.base;
        Scenario {
            controller: law,
            target: self.study.target(base.q0, m),
            ..base.clone()
        }
    }

    /// Every scenario, in line-up × `steps` order, with its law and step.
    pub fn scenarios(&self) -> impl Iterator<Item = (Law, f64, Scenario)> + '_ {
        self.named_scenarios().map(|(c, m, s)| (c.law, m, s))
    }

    /// Every scenario, in line-up × `steps` order, with its contender and step.
    pub fn named_scenarios(&self) -> impl Iterator<Item = (&Contender, f64, Scenario)> + '_ {
        self.study.lineup.iter().flat_map(move |c| {
            self.steps.iter().map(move |&m| {
                let s = c.apply(&self.scenario(c.law, m));
                (c, m, s)
            })
        })
    }

    /// Validates every run and the experiment's own limits.
    ///
    /// # Errors
    /// The first broken rule; a target out of range is reported against `steps[i]`.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        let invalid = |path: String, rule: String, value: String| ScenarioError::Invalid {
            path,
            rule,
            value,
        };
        if self.steps.is_empty() || self.steps.len() > STEPS_MAX {
            return Err(invalid(
                "steps".into(),
                format!("1 to {STEPS_MAX} magnitudes"),
                self.steps.len().to_string(),
            ));
        }
        let base = &self.study.base;
        self.study.validate(&Scenario {
            target: base.q0,
            ..base.clone()
        })?;
        let runs = self.study.lineup.len() * self.steps.len();
        let total = runs * base.samples;
        if total > scenario::BATCH_SAMPLES_MAX {
            return Err(invalid(
                "samples".into(),
                format!(
                    "≤ {} for {} runs (an experiment holds at most {} samples in all)",
                    scenario::BATCH_SAMPLES_MAX / runs,
                    runs,
                    scenario::BATCH_SAMPLES_MAX
                ),
                base.samples.to_string(),
            ));
        }
        for (i, &m) in self.steps.iter().enumerate() {
            let target = self.study.target(base.q0, m);
            if !m.is_finite() || target.iter().any(|t| t.abs() > scenario::ANGLE_MAX) {
                return Err(invalid(
                    format!("steps[{i}]"),
                    format!(
                        "a finite magnitude with q0 + m·direction within ±{} rad",
                        scenario::ANGLE_MAX
                    ),
                    scenario::format_number(m),
                ));
            }
        }
        Ok(())
    }

    /// Validates, then simulates every run.
    ///
    /// # Errors
    /// [`Error::Invalid`] from [`Experiment::validate`], or [`Error::Run`] for the first run
    /// (in line-up × `steps` order) that fails, with its law and step.
    pub fn run(&self) -> Result<ExperimentResult, Error> {
        self.validate()?;
        let per_contender = self.steps.len();
        let runs = self
            .named_scenarios()
            .enumerate()
            .map(|(i, (c, step, scenario))| {
                let law = c.law;
                simulate(&scenario)
                    .map(|result| Run {
                        law,
                        contender: c.name(),
                        contender_index: i / per_contender,
                        step,
                        scenario,
                        result,
                    })
                    .map_err(|source| Error::Run { law, step, source })
            })
            .collect::<Result<_, _>>()?;
        Ok(ExperimentResult {
            experiment: self.clone(),
            runs,
        })
    }
}

/// The experiment's own fields of its spec: the page's state (and a figure request) as JSON is
/// a study spec ([`crate::study`]) with `q0`, `qdot0`, `direction` and `steps` after
/// `friction` and the inputs of SPEC §11 after the laws' parameters.
#[derive(Debug, Clone)]
pub(crate) struct Steps {
    steps: Vec<f64>,
}

impl Kind for Steps {
    const NAME: &'static str = "ExperimentSpec";
    const DEFAULT_LAWS: &'static [Law] = &DEFAULT_LAWS;
    const DEFAULT_SAMPLES: usize = scenario::DEFAULT_SAMPLES;

    fn start() -> Self {
        Steps {
            steps: DEFAULT_STEPS.to_vec(),
        }
    }

    fn grid() -> Vec<Entry<Spec<Self>>> {
        vec![
            Entry::Base("q0"),
            Entry::Base("qdot0"),
            study::direction(),
            study::own(
                "steps",
                Slot::Numbers(|s| &mut s.kind.steps),
                "rad",
                "Step magnitudes m: one run per contender and step.",
            ),
        ]
    }

    fn inputs() -> Vec<Entry<Spec<Self>>> {
        vec![
            Entry::Base("reference"),
            Entry::Base("disturbances"),
            Entry::Base("load"),
        ]
    }

    fn layout() -> &'static Layout<Spec<Self>> {
        static LAYOUT: OnceLock<Layout<Spec<Steps>>> = OnceLock::new();
        LAYOUT.get_or_init(study::layout::<Steps>)
    }
}

/// Parses and validates an experiment spec from JSON: the page's state, a view file, a
/// permalink's spec. Its fields are a scenario's without `target` and `controller`, plus
/// `controllers` (legacy) or `contenders`, `direction` and `steps`.
///
/// # Errors
/// The first problem, with its field path.
pub fn parse(value: serde_json::Value) -> Result<Experiment, ScenarioError> {
    let spec: Spec<Steps> = Spec::read(value, "scenario")?;
    let (mut study, kind) = spec.study()?;
    study.base.target = study.base.q0;
    let experiment = Experiment {
        study,
        steps: kind.steps,
    };
    experiment.validate()?;
    Ok(experiment)
}

impl ExperimentResult {
    /// The trajectories as CSV in long form: a header, then one row per run and sample with
    /// `law, step, t, q1, q2, qdot1, qdot2, e1, e2, u1, u2, omega1, omega2, V, tauA, tauB, tauC,
    /// contender` (rad, rad/s, N·m, J; `contender` the run's contender name, quoted if it holds
    /// a comma or a quote). Each joint column names its link(s) in the mode (SPEC §1):
    /// `q1_rad (link AC)`, or `q1_rad (links AC & BD)` in the serial mode. Numbers use Rust's
    /// shortest round-trip formatting.
    pub fn to_csv(&self) -> String {
        use std::fmt::Write;
        let links = match self.experiment.study.base.mode {
            Mode::Serial => ["links AC & BD", "links CP & DP"],
            _ => ["link AC", "link BD"],
        };
        let mut out = String::from("law,step_rad,t_s");
        for (name, unit) in [("q", "rad"), ("qdot", "rad_s"), ("e", "rad")] {
            for (j, link) in links.iter().enumerate() {
                let _ = write!(out, ",{name}{}_{unit} ({link})", j + 1);
            }
        }
        out.push_str(",u1_Nm,u2_Nm,omega1,omega2,V_J,tauA_Nm,tauB_Nm,tauC_Nm,contender\n");
        for run in &self.runs {
            let r = &run.result;
            let name = csv_field(&run.contender);
            for j in 0..r.t.len() {
                let row = [
                    r.t[j],
                    r.q[0][j],
                    r.q[1][j],
                    r.qdot[0][j],
                    r.qdot[1][j],
                    r.e[0][j],
                    r.e[1][j],
                    r.u[0][j],
                    r.u[1][j],
                    r.omega[0][j],
                    r.omega[1][j],
                    r.lyapunov[j],
                    r.motors.a[j],
                    r.motors.b[j],
                    r.motors.c[j],
                ];
                let _ = write!(out, "{},{}", run.law.name(), run.step);
                for v in row {
                    let _ = write!(out, ",{v}");
                }
                let _ = write!(out, ",{name}");
                out.push('\n');
            }
        }
        out
    }
}

/// A CSV field: as is, or quoted with quotes doubled if it holds a comma, a quote or a newline.
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn a_failing_run_is_named_by_its_law_and_step() {
        // tests/cli.rs's failing scenario (k = Kv = 10⁴ and a velocity kick at tight
        // tolerances, where NPD's step size underflows) as the second law of an experiment,
        // after a PD run that gets through.
        let mut e = Experiment::playground_default(Mode::Redundant);
        e.study.set_laws(&[Law::Pd, Law::Npd]);
        e.steps = vec![1.0];
        e.study.base.params[crate::controller::npd::K] = [1e4; 2];
        e.study.base.params[crate::controller::KV] = [1e4; 2];
        e.study.base.qdot0 = [-100.0, 60.0];
        e.study.base.t_end = 5.0;
        e.study.base.rtol = 1e-9;
        e.study.base.atol = 1e-11;
        let err = e.run().unwrap_err();
        assert!(
            matches!(err, Error::Run { law: Law::Npd, step, .. } if step == 1.0),
            "{err:?}"
        );
        let text = err.to_string();
        assert!(
            text.starts_with("NPD, step 1 rad: integration failed: step size underflow"),
            "{text}"
        );
    }

    #[test]
    fn scenarios_are_law_major_with_targets_from_q0_and_direction() {
        let mut e = Experiment::playground_default(Mode::Serial);
        e.steps = vec![0.5, 1.0];
        let all: Vec<_> = e.scenarios().collect();
        assert_eq!(all.len(), 4);
        assert_eq!((all[0].0, all[0].1), (Law::Npd, 0.5));
        assert_eq!((all[3].0, all[3].1), (Law::Pd, 1.0));
        let q0 = e.study.base.q0;
        assert_eq!(all[1].2.target, [q0[0] + 1.0, q0[1] - 1.0]);
        assert_eq!(all[2].2.controller, Law::Pd);
    }

    #[test]
    fn spec_errors_name_the_field() {
        let err = parse(json!({"mode": "serial", "steps": [0.5, 1e9]})).unwrap_err();
        assert!(err.to_string().starts_with("steps[1] must be"), "{err}");
        let err = parse(json!({"mode": "serial", "kv": [1, -1]})).unwrap_err();
        assert_eq!(err.to_string(), "kv[1] must be ≥ 0, got -1");
        let err = parse(json!({"mode": "serial", "steps": []})).unwrap_err();
        assert_eq!(err.to_string(), "steps must be 1 to 20 magnitudes, got 0");
    }

    #[test]
    fn csv_has_one_row_per_run_and_sample() {
        let mut e = Experiment::playground_default(Mode::Parallel);
        e.steps = vec![0.5];
        e.study.base.samples = 11;
        let csv = e.run().unwrap().to_csv();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 1 + 2 * 11);
        assert!(lines[1].starts_with("npd,0.5,0,0,"));
        assert!(lines[12].starts_with("pd,0.5,0,"));
        assert!(lines.iter().all(|l| l.split(',').count() == 18));
        assert!(lines[1].ends_with(",npd") && lines[12].ends_with(",pd"));
        assert!(lines[0].starts_with("law,step_rad,t_s,q1_rad (link AC),q2_rad (link BD),"));
        e.study.base.mode = Mode::Serial;
        let serial = e.run().unwrap().to_csv();
        assert!(serial.starts_with(
            "law,step_rad,t_s,q1_rad (links AC & BD),q2_rad (links CP & DP),\
             qdot1_rad_s (links AC & BD),qdot2_rad_s (links CP & DP),e1_rad (links AC & BD),"
        ));
    }

    #[test]
    fn csv_names_each_contender_on_each_of_its_rows() {
        let e = parse(json!({"mode": "parallel", "steps": [0.5, 1], "samples": 5,
            "contenders": [{"law": "pd", "label": "soft, \"Kv\" 3", "kv": [3, 3]},
                           {"law": "pd", "label": "stiff", "kv": [9, 9]}, {"law": "lewis"}]}))
        .unwrap();
        let result = e.run().unwrap();
        let csv = result.to_csv();
        let rows: Vec<&str> = csv.lines().skip(1).collect();
        assert_eq!(rows.len(), 3 * 2 * 5);
        // Contender-major, then step: 10 rows each, law first and name last (quoted as CSV).
        for (k, row) in rows.iter().enumerate() {
            let (law, name) = match k / 10 {
                0 => ("pd", "\"soft, \"\"Kv\"\" 3\""),
                1 => ("pd", "stiff"),
                _ => ("lewis", "lewis"),
            };
            assert!(row.starts_with(&format!("{law},")), "row {k}: {row}");
            assert!(row.ends_with(&format!(",{name}")), "row {k}: {row}");
        }
        let index: Vec<usize> = result.runs.iter().map(|r| r.contender_index).collect();
        assert_eq!(index, [0, 0, 1, 1, 2, 2]);
    }
}
