//! A nonlinear servomechanism after Lewis (SPEC §10): u_i = Kp e_i − Kv·ℓ(e_i)·q̇_i with
//! ℓ(e) = 2 − β(1 − exp(−|e|/e0)).
//!
//! Lewis ("Phase-plane analysis of servomechanisms", 1953) and the nonlinear servomechanisms
//! after him make the damping fall with the error: little damping far from the target for speed,
//! full damping near it to stop without overshoot. The paper's introduction reports instability
//! of such designs for double-pulse inputs. The representative form matches NPD at rest
//! (ℓ(0) = 2, NPD's Ω on the switching line) and lets the damping fall smoothly to (2 − β)·Kv at
//! large error, over the error scale e0: for β > 2 it is *negative* there, the loop pumps energy
//! in at large error, and a second pulse that arrives while the first swing is large can make
//! the motion grow (tests/laws.rs measures it). With β = 0 the law is PD with damping 2·Kv.
//!
//! The result's `omega` is ℓ (dimensionless, in [2 − β, 2]).

use super::{ControlLaw, Description, JointState, Law, ParamId, Parameter, Params, KP, KV};
use crate::scenario::{Rule, ANGLE_MAX, BETA_MAX};

/// ℓ(e) = 2 − β(1 − exp(−|e|/e0)).
#[inline]
pub fn damping_factor(beta: f64, e0: f64, e: f64) -> f64 {
    2.0 - beta * (1.0 - crate::exp::exp(-(e.abs() / e0)))
}

/// u of one joint: Kp e − (ℓ(e)·Kv)·q̇ (N·m).
#[inline]
pub fn force(kp: f64, kv: f64, beta: f64, e0: f64, e: f64, qdot: f64) -> f64 {
    kp * e - (damping_factor(beta, e0, e) * kv) * qdot
}

/// β_i in [0, 3] (dimensionless): the damping falls from 2·Kv at rest towards (2 − β)·Kv at
/// large error, negative when β > 2.
pub const BETA: ParamId = ParamId::of(Law::Lewis, "beta");
/// e0_i > 0 (rad), the error scale.
pub const E0: ParamId = ParamId::of(Law::Lewis, "e0");

/// Damping that falls with the error.
pub struct Lewis;

impl ControlLaw for Lewis {
    const LAW: Description = Description {
        name: "lewis",
        label: "Lewis",
        legend: "Lewis",
        equation: "u_i = Kp_i e_i − Kv_i ℓ_i q̇_i, ℓ_i = 2 − β_i (1 − exp(−|e_i|/e0_i))",
        omega: "ℓ",
        doc: "A nonlinear servomechanism: full damping at rest, less (negative if β > 2) far away.",
        paper: false,
        parameters: &[
            Parameter {
                name: "beta",
                label: "β",
                unit: "",
                default: [1.5; 2],
                rule: Rule::Between(0.0, BETA_MAX),
                bounds: (0.0, 2.0),
                per_joint: true,
                doc: "How far the damping falls at large error: to (2 − β)·Kv.",
            },
            Parameter {
                name: "e0",
                label: "e0",
                unit: "rad",
                default: [0.2; 2],
                rule: Rule::Positive(ANGLE_MAX),
                bounds: (0.01, 2.0),
                per_joint: true,
                doc: "The error scale over which the damping falls.",
            },
        ],
    };

    #[inline]
    fn omega(p: &Params, i: usize, e: f64, _qdot: f64) -> f64 {
        damping_factor(p[BETA][i], p[E0][i], e)
    }

    #[inline]
    fn force(p: &Params, i: usize, e: f64, qdot: f64, _joint: JointState) -> f64 {
        force(p[KP][i], p[KV][i], p[BETA][i], p[E0][i], e, qdot)
    }
}
