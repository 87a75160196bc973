//! NPD, eq. 4 of the paper (SPEC §2): u = Kp e − Ω(e, q̇) Kv q̇, Ω = diag(1 + exp(−k_i ψ_i)),
//! ψ_i = λ_i |e_i| − |q̇_i|. This is the paper's own law, exactly as written (not a
//! representative form).
//!
//! ψ_i ≥ 0 inside the desirable region of the phase plane (between the switching line
//! q̇_i = λ_i e_i and the e axis, SPEC §3); there Ω_i ∈ (1, 2]. Past the line ψ_i < 0 and Ω grows
//! exponentially. The exponent −k_i ψ_i is clamped at [`MAX_EXPONENT`] so that Ω stays finite:
//! at the clamp the damping is already about 1.7·10³⁰⁰ times Kv, and u stays finite too for
//! every accepted scenario (Kv ≤ 10⁴, |q̇| ≤ 100 at the start, so |Ω Kv q̇| ≤ 1.7·10³⁰⁶).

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
