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
