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
