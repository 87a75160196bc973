//! The set-point controllers of the paper (§2–3; SPEC §2).
//!
//! Error e = q_d − q (rad), so ė = −q̇ for a constant target. Gravity G(q) = 0 in the horizontal
//! plane, so both laws are pure feedback:
//!
//! - [`Law::Pd`], eq. 2: u = Kp e − Kv q̇;
//! - [`Law::Npd`], eq. 4: u = Kp e − Ω(e, q̇) Kv q̇, with Ω = diag(1 + exp(−k_i ψ_i)) and
//!   ψ_i = λ_i |e_i| − |q̇_i|.
//!
//! ψ_i ≥ 0 inside the desirable region of the phase plane (between the switching line
//! q̇_i = λ_i e_i and the e axis, SPEC §3); there Ω_i ∈ (1, 2]. Past the line ψ_i < 0 and Ω grows
//! exponentially. The exponent −k_i ψ_i is clamped at [`MAX_EXPONENT`] so that Ω stays finite:
//! at the clamp the damping is already about 1.7·10³⁰⁰ times Kv, and u stays finite too for
//! every accepted scenario (Kv ≤ 10⁴, |q̇| ≤ 100 at the start, so |Ω Kv q̇| ≤ 1.7·10³⁰⁶).

use serde::{Deserialize, Serialize};

/// Largest exponent −kψ passed to `exp`: exp(691) ≈ 1.7e300, which leaves a factor 10⁸ below
/// f64::MAX ≈ 1.8e308 for the product Ω·Kv·|q̇| of eq. 4. (The clamp used to be 700, where
/// Ω ≈ 1e304 and Kv = 10⁴ with |q̇| = 100 made u = ∞ at t = 0 for a valid scenario.)
pub const MAX_EXPONENT: f64 = 691.0;

/// Which control law drives the robot.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Law {
    /// The nonlinear PD controller of eq. 4.
    Npd,
    /// Fixed-gain PD of eq. 2.
    Pd,
}

impl Law {
    /// The name used in JSON, the CLI and the page.
    pub fn name(self) -> &'static str {
        match self {
            Law::Npd => "npd",
            Law::Pd => "pd",
        }
    }
}

/// Per-joint gains. Kp, λ, k > 0 and Kv ≥ 0 (validated in [`crate::scenario`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    /// Proportional gains Kp (N·m/rad).
    pub kp: [f64; 2],
    /// Derivative gains Kv (N·m·s/rad); for NPD the smallest damping, multiplied by Ω ≥ 1.
    pub kv: [f64; 2],
    /// Slopes λ of the switching lines φ_i = λ_i e_i − q̇_i = 0 (1/s), eq. 3.
    pub lambda: [f64; 2],
    /// Sharpness k of the exponential modulation (s/rad).
    pub k: [f64; 2],
}

impl Gains {
    /// The paper's simulation gains (§5.2): Kp = 9, Kv = 4.5, λ = 2, k = 2 on both joints.
    pub const PAPER: Gains = Gains {
        kp: [9.0; 2],
        kv: [4.5; 2],
        lambda: [2.0; 2],
        k: [2.0; 2],
    };
}

impl Gains {
    /// Kv_i = 2·√(Kp_i·M_ii): PD damping that is critical for each joint at the centre of the
    /// workspace, where cos d = 0 and M = diag(a, b) decouples the joints (paper §1: "average
    /// gains … approximate critical damping at the centre").
    pub fn critically_damped_kv(mode: crate::robot::Mode, kp: [f64; 2]) -> [f64; 2] {
        let (a, b) = mode.inertias();
        [2.0 * (kp[0] * a).sqrt(), 2.0 * (kp[1] * b).sqrt()]
    }
}

impl Default for Gains {
    fn default() -> Self {
        Gains::PAPER
    }
}

/// A control law with its gains.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controller {
    /// PD or NPD.
    pub law: Law,
    /// Per-joint gains.
    pub gains: Gains,
}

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

impl Controller {
    /// The generalised forces u and the damping modulation Ω (diagonal; all 1 for PD) at error
    /// `e` = q_d − q and velocity `qdot`.
    // Inlined into the right-hand side in wasm only: there it is −5 % of an integration-bound
    // run (rtol 1e-10), natively +2 µs of a default one (interleaved A/B, benches/README.md).
    #[cfg_attr(target_arch = "wasm32", inline(always))]
    pub fn evaluate(&self, e: [f64; 2], qdot: [f64; 2]) -> ([f64; 2], [f64; 2]) {
        let om = [0, 1].map(|i| self.omega_at(i, e[i], qdot[i]));
        let u = [0, 1].map(|i| self.force(i, e[i], qdot[i], om[i]));
        (u, om)
    }

    /// Ω_i of joint `i` at error `e` and velocity `qdot`: eq. 4's modulation for NPD, 1 for PD.
    #[inline]
    pub fn omega_at(&self, i: usize, e: f64, qdot: f64) -> f64 {
        match self.law {
            Law::Npd => omega(self.gains.k[i], psi(self.gains.lambda[i], e, qdot)),
            Law::Pd => 1.0,
        }
    }

    /// Ω_i of joint `i` at every sample of `e` and `qdot` (as many as the shorter has):
    /// [`Controller::omega_at`] at each, in a loop without branches that the compiler vectorises.
    pub fn omega_series(&self, i: usize, e: &[f64], qdot: &[f64]) -> Vec<f64> {
        let (k, lambda) = (self.gains.k[i], self.gains.lambda[i]);
        match self.law {
            Law::Npd => e
                .iter()
                .zip(qdot)
                .map(|(&e, &qdot)| omega(k, psi(lambda, e, qdot)))
                .collect(),
            Law::Pd => vec![1.0; e.len().min(qdot.len())],
        }
    }

    /// u_i = Kp_i e − Ω_i Kv_i q̇ of joint `i` (eq. 4; eq. 2 with Ω = 1).
    #[inline]
    pub fn force(&self, i: usize, e: f64, qdot: f64, omega: f64) -> f64 {
        self.gains.kp[i] * e - omega * self.gains.kv[i] * qdot
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn npd() -> Controller {
        Controller {
            law: Law::Npd,
            gains: Gains::PAPER,
        }
    }

    #[test]
    fn pd_is_eq_2() {
        let c = Controller {
            law: Law::Pd,
            gains: Gains::PAPER,
        };
        let (u, om) = c.evaluate([0.5, -1.0], [0.2, 3.0]);
        assert_eq!(om, [1.0, 1.0]);
        assert_relative_eq!(u[0], 9.0 * 0.5 - 4.5 * 0.2);
        assert_relative_eq!(u[1], -9.0 - 4.5 * 3.0);
    }

    #[test]
    fn omega_on_the_switching_line_is_two() {
        // |q̇| = λ|e| ⇒ ψ = 0 ⇒ Ω = 2, whatever the signs.
        for (e, qd) in [(0.5, 1.0), (-0.5, 1.0), (0.5, -1.0)] {
            let (_, om) = npd().evaluate([e, e], [qd, qd]);
            assert_relative_eq!(om[0], 2.0, epsilon = 1e-15);
        }
    }

    #[test]
    fn omega_by_hand() {
        // e = 1, q̇ = 0.5: ψ = 2·1 − 0.5 = 1.5, Ω = 1 + e^{−3}.
        let (u, om) = npd().evaluate([1.0, 0.0], [0.5, 0.0]);
        assert_relative_eq!(om[0], 1.0 + (-3.0f64).exp(), epsilon = 1e-15);
        assert_relative_eq!(u[0], 9.0 - om[0] * 4.5 * 0.5, epsilon = 1e-14);
        // e = 0, q̇ = 0: ψ = 0, Ω = 2 (joint 2 here).
        assert_relative_eq!(om[1], 2.0);
        // Past the line: e = 0.1, q̇ = 1.2 ⇒ ψ = −1, Ω = 1 + e².
        let (_, om) = npd().evaluate([0.1, 0.0], [1.2, 0.0]);
        assert_relative_eq!(om[0], 1.0 + 2f64.exp(), epsilon = 1e-13);
    }

    #[test]
    fn omega_never_overflows() {
        let om = omega(20.0, -1e6);
        assert!(om.is_finite() && om > 1e300);
        assert_eq!(omega(20.0, 1e6), 1.0);
        assert_eq!(omega(1.0, f64::MAX), 1.0);
        assert!(omega(1.0, -f64::MAX).is_finite());
    }

    #[test]
    fn omega_is_one_plus_exp_of_the_clamped_exponent() {
        // The definition before the lower clamp, 1 + exp(min(−kψ, 691)) with the full `exp`:
        // the same bits for every exponent, across the neglected tail below −40, the common
        // range, the clamp at 691 and beyond, ±∞ and NaN.
        let reference = |k: f64, psi: f64| {
            let z = -k * psi;
            1.0 + crate::exp::exp(if z < MAX_EXPONENT { z } else { MAX_EXPONENT })
        };
        let mut psis = vec![
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.0,
            -0.0,
            1e-300,
        ];
        psis.extend((0..200_001).map(|j| -1000.0 + 0.01 * j as f64 + 1e-9 * j as f64));
        for k in [2.0, 0.3, 40.0] {
            for &p in &psis {
                assert_eq!(
                    omega(k, p).to_bits(),
                    reference(k, p).to_bits(),
                    "k {k}, ψ {p}"
                );
            }
        }
    }

    #[test]
    fn omega_series_is_omega_at_each_sample() {
        let e: Vec<f64> = (0..1001).map(|j| (j as f64 * 0.37).sin() * 3.0).collect();
        let qdot: Vec<f64> = (0..1001).map(|j| (j as f64 * 0.11).cos() * 20.0).collect();
        for law in [Law::Npd, Law::Pd] {
            let c = Controller {
                law,
                gains: Gains::PAPER,
            };
            for i in 0..2 {
                let want: Vec<f64> = (0..1001).map(|j| c.omega_at(i, e[j], qdot[j])).collect();
                assert_eq!(c.omega_series(i, &e, &qdot), want, "{law:?} joint {i}");
            }
            assert_eq!(c.omega_series(0, &e, &qdot[..10]).len(), 10);
        }
    }

    #[test]
    fn critical_kv_by_hand() {
        // Serial: a = 3.156, b = 1.164; Kp = 9 → Kv = 6·√a, 6·√b.
        let kv = Gains::critically_damped_kv(crate::robot::Mode::Serial, [9.0, 4.0]);
        assert_relative_eq!(kv[0], 6.0 * 3.156f64.sqrt());
        assert_relative_eq!(kv[1], 4.0 * 1.164f64.sqrt());
    }

    #[test]
    fn damping_is_small_far_inside_the_region() {
        // Far from the line inside the region, Ω → 1: the smallest damping Kv.
        assert_relative_eq!(omega(2.0, 10.0), 1.0, epsilon = 1e-8);
    }
}
