//! NPD, eq. 4 of the paper (SPEC §2): u = Kp e − Ω(e, q̇) Kv q̇, Ω = diag(1 + exp(−k_i ψ_i)),
//! ψ_i = λ_i |e_i| − |q̇_i|. This is the paper's own law, exactly as written (not a
//! representative form).
//!
//! ψ_i ≥ 0 inside the desirable region of the phase plane (between the switching line
//! q̇_i = λ_i e_i and the e axis, SPEC §3); there Ω_i ∈ (1, 2]. Past the line ψ_i < 0 and Ω grows
//! exponentially. The exponent −k_i ψ_i is clamped at [`MAX_EXPONENT`] so that Ω stays finite:
//! at the clamp the damping is already about 1.7·10³⁰⁰ times Kv, and u stays finite too for
//! every accepted scenario (Kv ≤ 10⁴, |q̇| ≤ 100 at the start, so |Ω Kv q̇| ≤ 1.7·10³⁰⁶).

use super::{damped_force, damped_force_bound, ControlLaw, Description, JointState};
use super::{Law, ParamId, Parameter, Params};
use crate::scenario::{Rule, GAIN_MAX};

/// Largest exponent −kψ passed to `exp`: exp(691) ≈ 1.7e300, which leaves a factor 10⁸ below
/// f64::MAX ≈ 1.8e308 for the product Ω·Kv·|q̇| of eq. 4. (At 700, Ω ≈ 1e304, and Kv = 10⁴
/// with |q̇| = 100 would make u = ∞ at t = 0 for a valid scenario.)
pub const MAX_EXPONENT: f64 = 691.0;

/// ψ_i = λ_i |e_i| − |q̇_i| of eq. 4: the signed distance (in velocity units) from the switching
/// line, positive inside the desirable region.
#[inline]
pub fn psi(lambda: f64, e: f64, qdot: f64) -> f64 {
    lambda * e.abs() - qdot.abs()
}

/// Exponents −kψ below this are raised to it: e^−40 < 2^−57, so 1 + e^z is exactly 1 for every
/// z ≤ −40 and the clamp changes no Ω; it keeps z where [`crate::exp::exp_in_range`] is exp.
pub const NEGLIGIBLE_EXPONENT: f64 = -40.0;

/// Ω_i = 1 + exp(−k_i ψ_i) of eq. 4, with the exponent clamped at [`MAX_EXPONENT`] so it is
/// always finite and ≥ 1 (a NaN exponent clamps to it too).
///
/// The exponent is also raised to [`NEGLIGIBLE_EXPONENT`], which changes no result, so that
/// it always lies where the branch-free [`crate::exp::exp_in_range`] equals `exp`: a loop of
/// `omega`s has no branch and vectorises ([`Controller::omega_series`]).
#[inline]
pub fn omega(k: f64, psi: f64) -> f64 {
    // Comparisons rather than `f64::min`/`max` (the same results, and NaN goes to the upper
    // clamp): wasm has no instruction for min's NaN rule, so `min` is a call to `fmin` there.
    let z = -k * psi;
    let z = if z < MAX_EXPONENT { z } else { MAX_EXPONENT };
    let z = if z > NEGLIGIBLE_EXPONENT {
        z
    } else {
        NEGLIGIBLE_EXPONENT
    };
    1.0 + crate::exp::exp_in_range(z)
}

/// λ_i, the slope of the switching line (1/s).
pub const LAMBDA: ParamId = ParamId::of(Law::Npd, "lambda");
/// k_i, the sharpness of the modulation (s/rad).
pub const K: ParamId = ParamId::of(Law::Npd, "k");

/// The law of eq. 4.
pub struct Npd;

impl ControlLaw for Npd {
    const LAW: Description = Description {
        name: "npd",
        label: "NPD",
        legend: "NPD, eq. 4",
        equation: "u_i = Kp_i e_i − Ω_i Kv_i q̇_i, Ω_i = 1 + exp(−k_i ψ_i), ψ_i = λ_i |e_i| − |q̇_i|",
        omega: "Ω of eq. 4",
        doc: "The paper's nonlinear PD: damping that grows exponentially past the switching line.",
        paper: true,
        parameters: &[
            Parameter {
                name: "lambda",
                label: "λ",
                unit: "1/s",
                default: [2.0; 2],
                rule: Rule::Positive(GAIN_MAX),
                bounds: (0.1, 20.0),
                per_joint: true,
                doc: "Slope of the switching line φ = λ e − q̇ = 0 (eq. 3).",
            },
            Parameter {
                name: "k",
                label: "k",
                unit: "s/rad",
                default: [2.0; 2],
                rule: Rule::Positive(GAIN_MAX),
                bounds: (0.05, 20.0),
                per_joint: true,
                doc: "Sharpness of the exponential modulation of the damping.",
            },
        ],
    };
    const CLOSED_LOOP: bool = true;

    #[inline]
    fn omega(p: &Params, i: usize, e: f64, qdot: f64) -> f64 {
        omega(p[K][i], psi(p[LAMBDA][i], e, qdot))
    }

    #[inline]
    fn force(p: &Params, i: usize, e: f64, qdot: f64, _joint: JointState) -> f64 {
        damped_force(p, i, e, qdot, Self::omega(p, i, e, qdot))
    }

    fn omega_series(p: &Params, i: usize, e: &[f64], qdot: &[f64]) -> Vec<f64> {
        let (k, lambda) = (p[K][i], p[LAMBDA][i]);
        e.iter()
            .zip(qdot)
            .map(|(&e, &qdot)| omega(k, psi(lambda, e, qdot)))
            .collect()
    }

    /// 2·(Kp|e| + Kv|q̇|) summed while both joints are inside the desirable region (ψ_i ≥ 0,
    /// so Ω_i ≤ 2).
    #[inline]
    fn force_bound(p: &Params, e: [f64; 2], qdot: [f64; 2]) -> Option<f64> {
        (psi(p[LAMBDA][0], e[0], qdot[0]) >= 0.0 && psi(p[LAMBDA][1], e[1], qdot[1]) >= 0.0)
            .then(|| damped_force_bound(p, e, qdot, 2.0))
    }

    /// Ω_i ≤ 1 + e^(k_i·q̇max), since ψ_i ≥ −|q̇_i|; ∞ once k_i·q̇max > 50 (far from rest the
    /// bound is huge, and e^z would overflow).
    fn omega_bound(p: &Params, i: usize, qdot_max: f64) -> f64 {
        let k = p[K][i];
        if k * qdot_max > 50.0 {
            f64::INFINITY
        } else {
            1.0 + crate::exp::exp(k * qdot_max)
        }
    }
}
