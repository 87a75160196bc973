//! The sampled controller taken to the robot (SPEC §18): `sepa export` writes a scenario's law,
//! gains, control rate, velocity filter, torque limits, motor split and, for the two-link arm,
//! its gravity compensation G(q) (SPEC §17) as a header-only C99 file
//! ([`c`]) or a `#![no_std]`-compatible Rust module ([`rust`]), and the golden vectors the
//! exported code must reproduce ([`golden`]).
//!
//! One source of truth: the golden vectors are the decisions of the simulator's own sampled
//! law ([`crate::realtime::SampledLaw`]) along the scenario's sampled run, and `tests/export/`
//! compiles the exported code and runs it against them for every law and mode, so a change of a
//! law that the export does not follow fails there. Every constant is written as the shortest
//! decimal that reads back to the simulator's f64 (Rust's `{:?}`), and the derived ones (the
//! period, the filter's α, PID's Ki·Tt) are computed here by the simulator's own functions.
//!
//! Units: rad, rad/s, N·m, s, Hz; e = q_ref − q.

use crate::controller::armstrong::{DKP, DKV, E_SWITCH};
use crate::controller::lewis::{BETA, E0};
use crate::controller::npd::{K, LAMBDA};
use crate::controller::pid::KI;
use crate::controller::seraji::{E_MAX, OMEGA0};
use crate::controller::{Law, KP, KV};
use crate::integrator::IntegrationError;
use crate::realtime;
use crate::robot::{Mode, Model};
use crate::scenario::{Scenario, ScenarioError};
use thiserror::Error;

pub mod c;
pub mod golden;
pub mod rust;

/// The language of the exported controller.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Lang {
    /// `sepa_controller.h`: C99, header-only.
    C,
    /// `sepa_controller.rs`: Rust, `core` and `libm` only.
    Rust,
}

impl Lang {
    /// The file the controller is written to.
    pub fn file_name(self) -> &'static str {
        match self {
            Lang::C => "sepa_controller.h",
            Lang::Rust => "sepa_controller.rs",
        }
    }
}

/// The file holding the golden vectors.
pub const GOLDEN_FILE: &str = "golden.csv";

/// Why a scenario was not exported.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ExportError {
    /// The scenario cannot be exported (no `controlRate`), or is invalid.
    #[error(transparent)]
    Invalid(#[from] ScenarioError),
    /// The sampled run behind the golden vectors failed.
    #[error("the golden run failed: {0}")]
    Numerical(#[from] IntegrationError),
}

/// What is exported of a scenario: the law with the parameters it reads, the motors, the rate
/// and the measurement, and the conditions the loop must provide. Built by [`Plan::new`].
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The law.
    pub law: Law,
    /// The mode (its motors and split, SPEC §1).
    pub mode: Mode,
    /// The parameters the law reads, in the order of SPEC §10: (JSON name, per joint, unit).
    pub params: Vec<(&'static str, [f64; 2], &'static str)>,
    /// The control rate (Hz).
    pub rate: f64,
    /// T = 1/rate (s), as the simulator computes it.
    pub period: f64,
    /// The velocity filter's corner (Hz) and α = 1 − exp(−2π·f/rate), if any.
    pub filter: Option<(f64, f64)>,
    /// The motor torque limits (N·m), one per motor of the mode, if any.
    pub limit: Option<Vec<f64>>,
    /// The arm's gravity compensation: [g1, g2] of G(q) = [g1·cos q1 + g2·cos(q1 + q2),
    /// g2·cos(q1 + q2)] (N·m), added to u at the measured q; `None` for the SEPA (its G is 0)
    /// or with `gravityCompensation: false`.
    pub gravity: Option<[f64; 2]>,
    /// PID under a limit: Ki·Tt per joint (N·m/rad; 0 where Ki = 0, whose z has no effect),
    /// the divisor of the back-calculation term.
    pub ki_tt: Option<[f64; 2]>,
    /// The scenario's encoder (counts per revolution): the loop's, stated in the header.
    pub encoder: Option<u32>,
    /// The scenario's delay (control periods): the loop's, stated in the header.
    pub delay: u32,
}

impl Plan {
    /// The export of a validated `scenario`.
    ///
    /// # Errors
    /// [`ScenarioError::Invalid`] naming `controlRate` when the scenario has none: the exported
    /// controller runs at a fixed rate.
    pub fn new(scenario: &Scenario) -> Result<Self, ScenarioError> {
        let Some(rate) = scenario.control_rate else {
            return Err(ScenarioError::Invalid {
                path: "controlRate".into(),
                rule: "a rate in Hz to export the controller (it runs once per period)".into(),
                value: "null".into(),
            });
        };
        let s = scenario;
        let params: Vec<(&'static str, [f64; 2], &'static str)> = match s.controller {
            Law::Npd => vec![
                ("kp", s.params[KP], "N·m/rad"),
                ("kv", s.params[KV], "N·m·s/rad"),
                ("lambda", s.params[LAMBDA], "1/s"),
                ("k", s.params[K], "s/rad"),
            ],
            Law::Pd => vec![
                ("kp", s.params[KP], "N·m/rad"),
                ("kv", s.params[KV], "N·m·s/rad"),
            ],
            Law::Pid => vec![
                ("kp", s.params[KP], "N·m/rad"),
                ("kv", s.params[KV], "N·m·s/rad"),
                ("ki", s.params[KI], "N·m/(rad·s)"),
            ],
            Law::Seraji => vec![
                ("kp", s.params[KP], "N·m/rad"),
                ("kv", s.params[KV], "N·m·s/rad"),
                ("omega0", s.params[OMEGA0], "1/rad"),
                ("eMax", s.params[E_MAX], "rad"),
            ],
            Law::Armstrong => vec![
                ("kp", s.params[KP], "N·m/rad"),
                ("kv", s.params[KV], "N·m·s/rad"),
                ("dkp", s.params[DKP], "N·m/rad"),
                ("dkv", s.params[DKV], "N·m·s/rad"),
                ("eSwitch", s.params[E_SWITCH], "rad"),
            ],
            Law::Lewis => vec![
                ("kp", s.params[KP], "N·m/rad"),
                ("kv", s.params[KV], "N·m·s/rad"),
                ("beta", s.params[BETA], ""),
                ("e0", s.params[E0], "rad"),
            ],
        };
        let ki_tt = (s.controller == Law::Pid && s.torque_limit.is_some()).then(|| {
            [0, 1].map(|i| {
                let ki = s.params[KI][i];
                if ki > 0.0 {
                    ki * realtime::tracking_time(s.params[KP][i], s.params[KV][i], ki)
                } else {
                    0.0
                }
            })
        });
        Ok(Plan {
            law: s.controller,
            mode: s.mode,
            params,
            rate,
            period: 1.0 / rate,
            filter: s
                .velocity_filter_hz
                .map(|f| (f, realtime::filter_alpha(Some(f), rate))),
            limit: s.torque_limit.clone(),
            gravity: match s.robot().model {
                Model::Arm(arm) if s.compensates() => Some(arm.gravity_coefficients()),
                _ => None,
            },
            ki_tt,
            encoder: s.encoder,
            delay: s.delay,
        })
    }

    /// The parameter `name` of the law (per joint).
    pub fn param(&self, name: &str) -> [f64; 2] {
        self.params
            .iter()
            .find(|p| p.0 == name)
            .map_or([0.0; 2], |p| p.1)
    }

    /// The motors' names, in the order of the exported torques (A, B, C; the arm's shoulder,
    /// elbow).
    pub fn motors(&self) -> &'static [&'static str] {
        self.mode.motors()
    }

    /// The limits as prose: `|tauA| <= 20, |tauB| <= 20, |tauC| <= 20`.
    fn limit_text(&self, limit: &[f64]) -> String {
        self.motors()
            .iter()
            .zip(limit)
            .map(|(m, &l)| format!("|tau{}| <= {}", motor_suffix(m), number(l)))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The comment header both files carry, as plain ASCII lines: the law, its gains, the
    /// conditions, and what the loop must do.
    pub fn header(&self, lang: Lang) -> Vec<String> {
        let (step, with_velocity) = match lang {
            Lang::C => (
                "sepa_controller_step(&c, q, q_ref, tau)",
                "sepa_controller_step_with_velocity(&c, q, qdot, q_ref, tau)",
            ),
            Lang::Rust => (
                "tau = c.step(q, q_ref)",
                "tau = c.step_with_velocity(q, qdot, q_ref)",
            ),
        };
        let mut h = vec![
            format!(
                "The {} controller of {}, sampled at {} Hz,",
                law_label(self.law),
                robot_text(self.mode),
                number(self.rate)
            ),
            format!(
                "exported by `sepa export` (SEPA PD Playground {}).",
                env!("CARGO_PKG_VERSION")
            ),
            String::new(),
            format!("Law: {}", law_equation(self.law)),
            "Gains (joint 1, joint 2):".into(),
        ];
        for (name, v, unit) in &self.params {
            let unit = if unit.is_empty() {
                String::new()
            } else {
                format!(" {}", ascii(unit))
            };
            h.push(format!(
                "  {name} = [{}, {}]{unit}",
                number(v[0]),
                number(v[1])
            ));
        }
        h.push(format!(
            "Motors: {} ({})",
            self.motors().join(", "),
            split_text(self.mode)
        ));
        if self.mode == Mode::Arm {
            h.push(match self.gravity {
                Some([g1, g2]) => format!(
                    "Gravity compensation: u += G(q) at the measured q, G = [g1*cos(q1) + g2*cos(q1 + q2), g2*cos(q1 + q2)], g1 = {} N*m, g2 = {} N*m",
                    number(g1),
                    number(g2)
                ),
                None => "Gravity compensation: none (u is the law's alone; under gravity the arm rests off target)".into(),
            });
        }
        h.push(match &self.limit {
            Some(l) => format!(
                "Torque limits: {} N*m (each motor clipped; u is what the clipped torques make{})",
                self.limit_text(l),
                if self.ki_tt.is_some() {
                    ", and PID's integral takes the back-calculation term T*(u_applied - u)/(Ki*Tt)"
                } else {
                    ""
                }
            ),
            None => "Torque limits: none (the torques are not clipped)".into(),
        });
        h.push(format!(
            "Velocity estimate of step(): the backward difference of q times {} Hz (0 at the first call){}",
            number(self.rate),
            match self.filter {
                Some((f, _)) => format!(", then a first-order filter at {} Hz", number(f)),
                None => ", unfiltered".into(),
            }
        ));
        h.push(String::new());
        h.push("The loop must:".into());
        h.push(format!(
            "- call {step} once every T = {} s (or {with_velocity}",
            number(self.period)
        ));
        h.push(
            "  with a measured velocity, used as given), with q the measured joint angles (rad)"
                .into(),
        );
        h.push("  and q_ref the reference (rad), and apply tau (N*m) to the motors in the order above;".into());
        h.push(match self.encoder {
            Some(n) => format!(
                "- read q from the encoder: the scenario's has {n} counts per revolution (q quantised to 2*pi/{n} rad);"
            ),
            None => "- read q: the scenario measured it exactly (no encoder);".into(),
        });
        h.push(match self.delay {
            0 => "- apply tau at once: the scenario has no delay (any delay is the loop's, not the controller's).".into(),
            d => format!(
                "- hold tau for one period: the scenario applies each torque {d} period{} after its measurement (the loop's delay, not the controller's).",
                if d == 1 { "" } else { "s" }
            ),
        });
        h.push(format!(
            "golden.csv holds the scenario's sampled run: every tau within 1e-12 N*m by {}.",
            if self.encoder.is_some() {
                "step (an encoder's q)"
            } else {
                "step_with_velocity (its qdot columns)"
            }
        ));
        h
    }

    /// A few lines for the page's download: the conditions the exported files assume.
    pub fn note(&self) -> String {
        let mut parts = vec![format!(
            "{} in the {} mode at {} Hz",
            law_label(self.law),
            self.mode.name(),
            number(self.rate)
        )];
        if let Some((f, _)) = self.filter {
            parts.push(format!("velocity filter {} Hz", number(f)));
        }
        if self.gravity.is_some() {
            parts.push("gravity compensated (u + G(q))".into());
        } else if self.mode == Mode::Arm {
            parts.push("no gravity compensation".into());
        }
        if let Some(l) = &self.limit {
            let values: Vec<String> = l.iter().map(|&v| number(v)).collect();
            parts.push(format!("torque limits {} N·m", values.join(", ")));
        }
        parts.push(match self.encoder {
            Some(n) => format!("q from a {n}-count encoder (the loop's)"),
            None => "q measured exactly".into(),
        });
        if self.delay > 0 {
            parts.push(format!("delay {} period(s) (the loop's)", self.delay));
        }
        parts.join("; ")
    }
}

/// The exported files of a scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct Exported {
    /// What was exported.
    pub plan: Plan,
    /// The controller's source ([`Lang::file_name`]).
    pub source: String,
    /// `golden.csv`.
    pub golden: String,
}

/// The controller of `scenario` in `lang` and its golden vectors.
///
/// # Errors
/// [`ExportError::Invalid`] without a `controlRate` ([`Plan::new`]), [`ExportError::Numerical`]
/// if the golden run fails.
pub fn export(scenario: &Scenario, lang: Lang) -> Result<Exported, ExportError> {
    let plan = Plan::new(scenario)?;
    let source = source(&plan, lang);
    let golden = golden::csv(scenario)?;
    Ok(Exported {
        plan,
        source,
        golden,
    })
}

/// The controller of `plan` in `lang`.
pub fn source(plan: &Plan, lang: Lang) -> String {
    match lang {
        Lang::C => c::source(plan),
        Lang::Rust => rust::source(plan),
    }
}

/// An f64 as the shortest decimal that reads back to it, valid in C and Rust (`9.0`, `1e-7`).
pub(crate) fn literal(v: f64) -> String {
    format!("{v:?}")
}

/// A number for prose: `9`, `0.5`, `1e-7`.
fn number(v: f64) -> String {
    crate::scenario::format_number(v)
}

/// Units and symbols in ASCII (C compilers for small targets may refuse UTF-8 even in comments).
fn ascii(text: &str) -> String {
    text.replace('·', "*")
}

/// `A` → `A`, `shoulder` → `_shoulder`: the motor in `tauA`, `tau_shoulder`.
fn motor_suffix(motor: &str) -> String {
    if motor.len() == 1 {
        motor.into()
    } else {
        format!("_{motor}")
    }
}

fn robot_text(mode: Mode) -> String {
    match mode {
        Mode::Arm => "the two-link arm".into(),
        m => format!("the SEPA robot in its {} mode", m.name()),
    }
}

fn law_label(law: Law) -> &'static str {
    match law {
        Law::Npd => "NPD (the paper's nonlinear PD)",
        Law::Pd => "PD",
        Law::Pid => "PID",
        Law::Seraji => "Seraji (nonlinear gain in cascade with PD)",
        Law::Armstrong => "Armstrong (switched gains)",
        Law::Lewis => "Lewis (nonlinear servomechanism)",
    }
}

fn law_equation(law: Law) -> &'static str {
    match law {
        Law::Npd => "u_i = kp_i*e_i - Omega_i*kv_i*qdot_i, Omega_i = 1 + exp(-k_i*psi_i), psi_i = lambda_i*|e_i| - |qdot_i| (eq. 4; exponent clamped to [-40, 691], [-40, 70] in float)",
        Law::Pd => "u_i = kp_i*e_i - kv_i*qdot_i (eq. 2)",
        Law::Pid => "u_i = kp_i*e_i + ki_i*z_i - kv_i*qdot_i, z_k = z_k-1 + T*e_k (z starts at 0)",
        Law::Seraji => "u_i = g_i*(kp_i*e_i - kv_i*qdot_i), g_i = cosh(omega0_i*min(|e_i|, eMax_i))",
        Law::Armstrong => "u_i = (kp_i + s_i*dkp_i)*e_i - (kv_i + s_i*dkv_i)*qdot_i, s_i = 1 if |e_i| > eSwitch_i else 0",
        Law::Lewis => "u_i = kp_i*e_i - l_i*kv_i*qdot_i, l_i = 2 - beta_i*(1 - exp(-|e_i|/e0_i))",
    }
}

fn split_text(mode: Mode) -> &'static str {
    match mode {
        Mode::Parallel => "tauA = u1, tauB = u2, tauC = 0: motor C passive",
        Mode::Redundant => {
            "the minimum-norm split tauA = (2*u1 + u2)/3, tauB = (u1 + 2*u2)/3, tauC = (u1 - u2)/3"
        }
        Mode::Serial => "tauA = tauB = (u1 + u2)/2, tauC = u2",
        Mode::Arm => "tau_shoulder = u1, tau_elbow = u2",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scenario_without_a_control_rate_is_refused_with_the_field() {
        let s = Scenario::new(Mode::Parallel, [0.5, 1.0]);
        let e = export(&s, Lang::C).unwrap_err();
        assert_eq!(
            e.to_string(),
            "controlRate must be a rate in Hz to export the controller (it runs once per period), got null"
        );
        let ExportError::Invalid(inner) = e else {
            panic!("a refusal");
        };
        assert_eq!(inner.path(), "controlRate");
    }

    #[test]
    fn the_arm_exports_its_two_motors_and_its_gravity_unless_switched_off() {
        let s = Scenario {
            control_rate: Some(500.0),
            torque_limit: Some(vec![40.0, 15.0]),
            ..Scenario::new(Mode::Arm, [0.5, 1.0])
        };
        let p = Plan::new(&s).unwrap();
        assert_eq!(p.motors(), ["shoulder", "elbow"]);
        let Model::Arm(arm) = s.robot().model else {
            panic!("the arm's model");
        };
        assert_eq!(p.gravity, Some(arm.gravity_coefficients()));
        let text = p.header(Lang::C).join("\n");
        assert!(text.is_ascii(), "{text}");
        for part in [
            "the two-link arm",
            "|tau_shoulder| <= 40, |tau_elbow| <= 15",
            "g1 = ",
        ] {
            assert!(text.contains(part), "{part} in {text}");
        }
        let off = Plan::new(&Scenario {
            gravity_compensation: Some(false),
            ..s
        })
        .unwrap();
        assert_eq!(off.gravity, None);
        assert!(
            off.note().contains("no gravity compensation"),
            "{}",
            off.note()
        );
    }

    #[test]
    fn the_derived_constants_are_the_simulators() {
        let s = Scenario {
            controller: Law::Pid,
            control_rate: Some(300.0),
            velocity_filter_hz: Some(40.0),
            torque_limit: Some(vec![5.0, 5.0, 5.0]),
            ..Scenario::new(Mode::Serial, [0.5, 1.0])
        }
        .with(KI, [2.0, 0.0])
        .with(KV, [4.5, 0.0]);
        let p = Plan::new(&s).unwrap();
        assert_eq!(p.period, 1.0 / 300.0);
        assert_eq!(
            p.filter,
            Some((40.0, realtime::filter_alpha(Some(40.0), 300.0)))
        );
        // Ki·Tt = 2·√(4.5/2) = 3; joint 2 has no integral.
        assert_eq!(p.ki_tt, Some([3.0, 0.0]));
        assert_eq!(p.param("ki"), [2.0, 0.0]);
        for v in [p.period, p.filter.unwrap().1, 1e-7, 0.1, 12345.678] {
            assert_eq!(literal(v).parse::<f64>().unwrap(), v);
        }
    }

    #[test]
    fn the_header_is_ascii_and_names_the_conditions() {
        let s = Scenario {
            controller: Law::Npd,
            control_rate: Some(500.0),
            encoder: Some(4096),
            velocity_filter_hz: Some(50.0),
            torque_limit: Some(vec![20.0, 20.0, 20.0]),
            delay: 1,
            ..Scenario::new(Mode::Redundant, [0.5, 1.0])
        };
        let p = Plan::new(&s).unwrap();
        let text = p.header(Lang::C).join("\n");
        assert!(text.is_ascii(), "{text}");
        for part in [
            "500 Hz",
            "4096 counts",
            "50 Hz",
            "|tauA| <= 20",
            "1 period after",
            "lambda = [2, 2]",
        ] {
            assert!(text.contains(part), "{part} in {text}");
        }
        assert!(p.note().contains("velocity filter 50 Hz"), "{}", p.note());
    }
}
