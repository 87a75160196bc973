//! The set-point controllers (SPEC §2 and §10): the paper's NPD and PD, and the rival designs
//! its introduction argues against, with PID beside them.
//!
//! Error e = q_d − q (rad), so ė = −q̇ for a constant target. Gravity G(q) = 0 in the horizontal
//! plane, so every law is pure feedback, joint by joint:
//!
//! | law | module | u_i | what `omega` reports |
//! |---|---|---|---|
//! | [`Law::Npd`] (eq. 4) | [`npd`] | Kp e − Ω Kv q̇, Ω = 1 + exp(−k ψ) | Ω |
//! | [`Law::Pd`] (eq. 2) | — | Kp e − Kv q̇ | 1 |
//! | [`Law::Pid`] | [`pid`] | Kp e + Ki z − Kv q̇, ż = e | 1 |
//! | [`Law::Seraji`] | [`seraji`] | g(e)·(Kp e − Kv q̇) | g |
//! | [`Law::Armstrong`] | [`armstrong`] | (Kp + ΔKp s) e − (Kv + ΔKv s) q̇ | (Kv + ΔKv s)/Kv |
//! | [`Law::Lewis`] | [`lewis`] | Kp e − Kv·ℓ(e) q̇, ℓ = 2 − β(1 − e^(−\|e\|/e0)) | ℓ |
//!
//! `omega` is, for every law, the factor by which the law's damping exceeds Kv at that instant
//! (1 where a law has no such factor, and for Armstrong's law when Kv = 0). For NPD it is the Ω
//! of eq. 4; for the others it is only comparable with it, not the same construction.
//!
//! The four rival laws are *representative forms* of the families the paper describes in words
//! (§1); each module says which form it is and why. Their parameters are [`Params`].

use serde::{Deserialize, Serialize};

pub mod armstrong;
pub mod lewis;
pub mod npd;
pub mod pid;
pub mod seraji;

pub use npd::{omega, psi, MAX_EXPONENT, NEGLIGIBLE_EXPONENT};

/// Which control law drives the robot.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Law {
    /// The nonlinear PD controller of eq. 4.
    Npd,
    /// Fixed-gain PD of eq. 2.
    Pd,
    /// PD with integral action ([`pid`]).
    Pid,
    /// Seraji's nonlinear gain in cascade with PD ([`seraji`]).
    Seraji,
    /// Armstrong's switched gains ([`armstrong`]).
    Armstrong,
    /// Lewis's nonlinear servomechanism ([`lewis`]).
    Lewis,
}

impl Law {
    /// Every law, in the order of SPEC §10.
    pub const ALL: [Law; 6] = [
        Law::Npd,
        Law::Pd,
        Law::Pid,
        Law::Seraji,
        Law::Armstrong,
        Law::Lewis,
    ];

    /// The name used in JSON, the CLI and the page.
    pub fn name(self) -> &'static str {
        match self {
            Law::Npd => "npd",
            Law::Pd => "pd",
            Law::Pid => "pid",
            Law::Seraji => "seraji",
            Law::Armstrong => "armstrong",
            Law::Lewis => "lewis",
        }
    }

    /// Whether the law carries a state of its own (PID's integral z): its runs integrate
    /// six states instead of four.
    pub fn has_integral(self) -> bool {
        self == Law::Pid
    }

    /// Whether u is not smooth where |e_i| crosses a threshold (Armstrong's switch, a jump in
    /// u; Seraji's clamp at eMax, a kink): its runs locate each crossing and restart the
    /// integrator there.
    pub fn switches(self) -> bool {
        matches!(self, Law::Armstrong | Law::Seraji)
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
        Gains::critically_damped_kv_of(&crate::robot::Robot::new(mode), kp)
    }

    /// [`Gains::critically_damped_kv`] for `robot` with its own parameters: Kv_i =
    /// 2·√(Kp_i·M_ii) with M's diagonal at the centre ([`crate::robot::Robot::centre_inertias`];
    /// the arm's at q2 = π/2, where M is not diagonal: an estimate there).
    pub fn critically_damped_kv_of(robot: &crate::robot::Robot, kp: [f64; 2]) -> [f64; 2] {
        let [a, b] = robot.centre_inertias();
        [2.0 * (kp[0] * a).sqrt(), 2.0 * (kp[1] * b).sqrt()]
    }
}

impl Default for Gains {
    fn default() -> Self {
        Gains::PAPER
    }
}

/// The parameters of the laws of SPEC §10, per joint; a law reads only its own.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// PID's integral gain Ki ≥ 0 (N·m/(rad·s)).
    pub ki: [f64; 2],
    /// Seraji's ω0 > 0 (1/rad): g = cosh(ω0·min(|e|, eMax)).
    pub omega0: [f64; 2],
    /// Seraji's eMax > 0 (rad): the error beyond which g stops growing (the sector bound).
    pub e_max: [f64; 2],
    /// Armstrong's ΔKp ≥ 0 (N·m/rad), added to Kp beyond the switch.
    pub dkp: [f64; 2],
    /// Armstrong's ΔKv ≥ 0 (N·m·s/rad), added to Kv beyond the switch.
    pub dkv: [f64; 2],
    /// Armstrong's switching error eSwitch > 0 (rad).
    pub e_switch: [f64; 2],
    /// Lewis's β in [0, 3] (dimensionless): the damping falls from 2·Kv at rest towards
    /// (2 − β)·Kv at large error, negative when β > 2.
    pub beta: [f64; 2],
    /// Lewis's error scale e0 > 0 (rad).
    pub e0: [f64; 2],
}

impl Params {
    /// SPEC §10's defaults.
    pub const DEFAULT: Params = Params {
        ki: [2.0; 2],
        omega0: [1.0; 2],
        e_max: [1.0; 2],
        dkp: [9.0; 2],
        dkv: [4.5; 2],
        e_switch: [0.2; 2],
        beta: [1.5; 2],
        e0: [0.2; 2],
    };
}

impl Default for Params {
    fn default() -> Self {
        Params::DEFAULT
    }
}

/// A control law with its gains.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controller {
    /// Which law.
    pub law: Law,
    /// Per-joint gains Kp, Kv (and NPD's λ, k).
    pub gains: Gains,
    /// The other laws' parameters.
    pub params: Params,
}

/// What a law needs of joint i besides e and q̇: PID's integral and Armstrong's switch, both held
/// by the integration (the switch is frozen between located crossings).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct JointState {
    /// z_i = ∫ e_i dt (rad·s), PID only.
    pub z: f64,
    /// Whether |e_i| is past the law's threshold ([`Controller::threshold`]): Armstrong's s_i
    /// (the larger gains act), Seraji's clamp (g = cosh(ω0·eMax)).
    pub switched: bool,
}

impl Controller {
    /// The generalised forces u and the damping modulation Ω (diagonal; all 1 for PD) at error
    /// `e` = q_d − q and velocity `qdot`, for NPD and PD (eq. 4 and 2). The other laws go through
    /// [`Controller::force_at`], which also takes their state.
    // Inlined into the right-hand side in wasm only: there it shortens an integration-bound run
    // (rtol 1e-10), natively it lengthens a default one (an interleaved A/B of each build with
    // benches/wasm_wasi.mjs and benches/native.rs, docs/performance.md).
    #[cfg_attr(target_arch = "wasm32", inline(always))]
    pub fn evaluate(&self, e: [f64; 2], qdot: [f64; 2]) -> ([f64; 2], [f64; 2]) {
        let om = [0, 1].map(|i| self.omega_at(i, e[i], qdot[i]));
        let u = [0, 1].map(|i| self.force(i, e[i], qdot[i], om[i]));
        (u, om)
    }

    /// An upper bound on |u1| + |u2| at error `e` and velocity `qdot` that takes no
    /// exponential, where one is cheap: for PD (Ω = 1), and for NPD while both joints are on the
    /// low-damping side of the switching line (ψ_i ≥ 0, so Ω_i ≤ 2); `None` otherwise and for
    /// the other laws. No motor torque of [`crate::robot::Mode::motor_torques`] exceeds
    /// |u1| + |u2| in magnitude. The sweep's cells skip a sample's exact torques when this bound
    /// is below the peak so far ([`crate::sweep::cell_on`]).
    #[inline]
    pub fn force_bound(&self, e: [f64; 2], qdot: [f64; 2]) -> Option<f64> {
        let g = &self.gains;
        let omega_max = match self.law {
            Law::Pd => 1.0,
            Law::Npd
                if npd::psi(g.lambda[0], e[0], qdot[0]) >= 0.0
                    && npd::psi(g.lambda[1], e[1], qdot[1]) >= 0.0 =>
            {
                2.0
            }
            _ => return None,
        };
        let joint =
            |i: usize| g.kp[i].abs() * e[i].abs() + omega_max * g.kv[i].abs() * qdot[i].abs();
        Some(joint(0) + joint(1))
    }

    /// The `omega` of joint `i` at error `e` and velocity `qdot` (see the module doc): eq. 4's
    /// Ω for NPD, 1 for PD and PID, the damping multiplier of the others (Armstrong's switch
    /// taken from |e| itself).
    #[inline]
    pub fn omega_at(&self, i: usize, e: f64, qdot: f64) -> f64 {
        match self.law {
            Law::Npd => omega(self.gains.k[i], psi(self.gains.lambda[i], e, qdot)),
            Law::Pd | Law::Pid => 1.0,
            Law::Seraji => seraji::gain(self.params.omega0[i], self.params.e_max[i], e),
            Law::Armstrong => armstrong::damping_ratio(
                self.gains.kv[i],
                self.params.dkv[i],
                armstrong::switched(self.params.e_switch[i], e),
            ),
            Law::Lewis => lewis::damping_factor(self.params.beta[i], self.params.e0[i], e),
        }
    }

    /// The `omega` of joint `i` at every sample of `e` and `qdot` (as many as the shorter has):
    /// [`Controller::omega_at`] at each; for NPD a loop without branches that the compiler
    /// vectorises.
    pub fn omega_series(&self, i: usize, e: &[f64], qdot: &[f64]) -> Vec<f64> {
        let (k, lambda) = (self.gains.k[i], self.gains.lambda[i]);
        match self.law {
            Law::Npd => e
                .iter()
                .zip(qdot)
                .map(|(&e, &qdot)| omega(k, psi(lambda, e, qdot)))
                .collect(),
            Law::Pd | Law::Pid => vec![1.0; e.len().min(qdot.len())],
            _ => e
                .iter()
                .zip(qdot)
                .map(|(&e, &qdot)| self.omega_at(i, e, qdot))
                .collect(),
        }
    }

    /// u_i = Kp_i e − Ω_i Kv_i q̇ of joint `i` (eq. 4; eq. 2 with Ω = 1): NPD's and PD's force.
    #[inline]
    pub fn force(&self, i: usize, e: f64, qdot: f64, omega: f64) -> f64 {
        self.gains.kp[i] * e - omega * self.gains.kv[i] * qdot
    }

    /// The error threshold of joint `i` at which the law switches ([`Law::switches`]):
    /// Armstrong's eSwitch, Seraji's eMax; ∞ for the others.
    pub fn threshold(&self, i: usize) -> f64 {
        match self.law {
            Law::Armstrong => self.params.e_switch[i],
            Law::Seraji => self.params.e_max[i],
            _ => f64::INFINITY,
        }
    }

    /// The law's state of joint `i` at error `e` with integral `z`, the switch taken from |e|
    /// itself (|e| > [`Controller::threshold`]): what a sample of a run evaluates.
    pub fn joint_at(&self, i: usize, e: f64, z: f64) -> JointState {
        JointState {
            z,
            switched: e.abs() > self.threshold(i),
        }
    }

    /// u_i of joint `i` under any law, at error `e`, velocity `qdot` and the law's own state
    /// `joint` (SPEC §10's table). For NPD and PD it is [`Controller::force`] with
    /// [`Controller::omega_at`], the same arithmetic.
    #[inline]
    pub fn force_at(&self, i: usize, e: f64, qdot: f64, joint: JointState) -> f64 {
        let (kp, kv, p) = (self.gains.kp[i], self.gains.kv[i], &self.params);
        match self.law {
            Law::Npd | Law::Pd => self.force(i, e, qdot, self.omega_at(i, e, qdot)),
            Law::Pid => pid::force(kp, kv, p.ki[i], e, qdot, joint.z),
            Law::Seraji => seraji::force(kp, kv, p.omega0[i], p.e_max[i], joint.switched, e, qdot),
            Law::Armstrong => armstrong::force(kp, kv, p.dkp[i], p.dkv[i], joint.switched, e, qdot),
            Law::Lewis => lewis::force(kp, kv, p.beta[i], p.e0[i], e, qdot),
        }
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
            params: Params::DEFAULT,
        }
    }

    #[test]
    fn the_force_bound_holds_wherever_it_is_given_and_only_where_omega_is_at_most_two() {
        let pd = Controller {
            law: Law::Pd,
            ..npd()
        };
        let seraji = Controller {
            law: Law::Seraji,
            ..npd()
        };
        // A grid of errors and velocities on both sides of the switching lines (λ = 2), over
        // six decades, both signs.
        let values = [-3.0, -1e-3, 0.0, 2e-6, 0.4, 1.7, 40.0];
        let (mut given, mut refused) = (0, 0);
        for &e0 in &values {
            for &e1 in &values {
                for &v0 in &values {
                    for &v1 in &values {
                        let (e, v) = ([e0, e1], [v0, v1]);
                        assert!(seraji.force_bound(e, v).is_none());
                        for c in [npd(), pd] {
                            let (u, om) = c.evaluate(e, v);
                            match c.force_bound(e, v) {
                                Some(b) => {
                                    given += 1;
                                    assert!(om.iter().all(|&o| o <= 2.0), "{e:?} {v:?}");
                                    assert!(u[0].abs() + u[1].abs() <= b, "{e:?} {v:?}");
                                }
                                None => {
                                    refused += 1;
                                    assert!(om.iter().any(|&o| o > 2.0), "{e:?} {v:?}");
                                }
                            }
                        }
                    }
                }
            }
        }
        assert!(
            given > 1000 && refused > 100,
            "{given} given, {refused} refused"
        );
    }

    #[test]
    fn pd_is_eq_2() {
        let c = Controller {
            law: Law::Pd,
            gains: Gains::PAPER,
            params: Params::DEFAULT,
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
                params: Params::DEFAULT,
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
