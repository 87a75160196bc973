//! Seraji's nonlinear gain in cascade with PD (SPEC §10): u_i = g(e_i)·(Kp e_i − Kv q̇_i),
//! g(e) = cosh(ω0·min(|e|, eMax)).
//!
//! Seraji ("A new class of nonlinear PID controllers with robotic applications", 1998) puts a
//! sector-bounded, even nonlinear gain in front of a linear PD: the loop is stiffer at large
//! error and exactly the PD near the target (g(0) = 1), and the gain is bounded
//! (1 ≤ g ≤ cosh(ω0·eMax)) so the closed loop stays in a sector where PD's stability argument
//! applies. The hyperbolic cosine is one of the shapes he proposes; the clamp at eMax is the
//! sector bound. With eMax → 0, g → 1 and the law is PD. The clamp makes u only continuous
//! (a kink) at |e| = eMax: the integrator locates each crossing, as for Armstrong's switch, so
//! the result converges with the tolerance at full order (tests/laws.rs).
//!
//! Units: ω0 in 1/rad, eMax in rad; g is dimensionless and is what the result's `omega` reports
//! (it multiplies the damping, as it does the stiffness).

use super::{ControlLaw, Description, JointState, Law, ParamId, Parameter, Params, KP, KV};
use crate::scenario::{format_number, Rule, ScenarioError, ANGLE_MAX, GAIN_MAX};

/// g(e) = cosh(ω0·min(|e|, eMax)) ≥ 1.
#[inline]
pub fn gain(omega0: f64, e_max: f64, e: f64) -> f64 {
    let a = e.abs();
    libm::cosh(omega0 * if a < e_max { a } else { e_max })
}

/// u of one joint: g·(Kp e − Kv q̇) (N·m), with g = cosh(ω0·eMax) if `clamped`, else
/// cosh(ω0·e). The clamp is a kink in u at |e| = eMax; the simulation locates it as it does
/// Armstrong's switch and passes `clamped` frozen between crossings (so each piece is smooth).
#[inline]
pub fn force(kp: f64, kv: f64, omega0: f64, e_max: f64, clamped: bool, e: f64, qdot: f64) -> f64 {
    let g = libm::cosh(omega0 * if clamped { e_max } else { e });
    g * (kp * e - kv * qdot)
}

/// ω0_i (1/rad): g = cosh(ω0·min(|e|, eMax)).
pub const OMEGA0: ParamId = ParamId::of(Law::Seraji, "omega0");
/// eMax_i (rad): the error beyond which g stops growing (the sector bound).
pub const E_MAX: ParamId = ParamId::of(Law::Seraji, "eMax");

/// Largest ω0·eMax: g ≤ cosh(20) ≈ 2.4·10⁸, already a gain far past
/// [`crate::scenario::GAIN_MAX`]; beyond, g·Kp·e could overflow f64.
pub const EXPONENT_MAX: f64 = 20.0;

/// Seraji's sector-bounded gain in cascade with PD.
pub struct Seraji;

impl ControlLaw for Seraji {
    const LAW: Description = Description {
        name: "seraji",
        label: "Seraji",
        legend: "Seraji",
        equation: "u_i = g_i (Kp_i e_i − Kv_i q̇_i), g_i = cosh(ω0_i · min(|e_i|, eMax_i))",
        omega: "g",
        doc: "A sector-bounded nonlinear gain in cascade with PD: stiffer at large error.",
        paper: false,
        parameters: &[
            Parameter {
                name: "omega0",
                label: "ω0",
                unit: "1/rad",
                default: [1.0; 2],
                rule: Rule::Positive(GAIN_MAX),
                bounds: (0.05, 5.0),
                per_joint: true,
                doc: "How fast the gain g grows with the error.",
            },
            Parameter {
                name: "eMax",
                label: "eMax",
                unit: "rad",
                default: [1.0; 2],
                rule: Rule::Positive(ANGLE_MAX),
                bounds: (0.05, 3.0),
                per_joint: true,
                doc: "The error beyond which g stops growing (the sector bound).",
            },
        ],
    };
    const SWITCHES: bool = true;

    #[inline]
    fn omega(p: &Params, i: usize, e: f64, _qdot: f64) -> f64 {
        gain(p[OMEGA0][i], p[E_MAX][i], e)
    }

    #[inline]
    fn force(p: &Params, i: usize, e: f64, qdot: f64, joint: JointState) -> f64 {
        let (kp, kv) = (p[KP][i], p[KV][i]);
        force(kp, kv, p[OMEGA0][i], p[E_MAX][i], joint.switched, e, qdot)
    }

    fn threshold(p: &Params, i: usize) -> f64 {
        p[E_MAX][i]
    }

    /// ω0·eMax ≤ [`EXPONENT_MAX`] on each joint, blamed on ω0: g = cosh(ω0·min(|e|, eMax)) is
    /// bounded by cosh(ω0·eMax), which must stay a finite, sane gain.
    fn check(p: &Params) -> Result<(), ScenarioError> {
        for i in 0..2 {
            if p[OMEGA0][i] * p[E_MAX][i] > EXPONENT_MAX {
                return Err(ScenarioError::Invalid {
                    path: format!("omega0[{i}]"),
                    rule: format!(
                        "such that omega0·eMax ≤ {EXPONENT_MAX} (g = cosh(omega0·eMax) stays \
                         finite)"
                    ),
                    value: format_number(p[OMEGA0][i]),
                });
            }
        }
        Ok(())
    }
}
