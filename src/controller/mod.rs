//! The set-point controllers (SPEC §2 and §10): the paper's NPD and PD, and the rival designs
//! its introduction argues against, with PID beside them.
//!
//! Error e = q_d − q (rad), so ė = −q̇ for a constant target. Gravity G(q) = 0 in the horizontal
//! plane, so every law is pure feedback, joint by joint:
//!
//! | law | module | u_i | what `omega` reports |
//! |---|---|---|---|
//! | [`Law::Npd`] (eq. 4) | [`npd`] | Kp e − Ω Kv q̇, Ω = 1 + exp(−k ψ) | Ω |
//! | [`Law::Pd`] (eq. 2) | [`pd`] | Kp e − Kv q̇ | 1 |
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
//! (§1); each module says which form it is and why.
//!
//! # One description per law
//! Each law is declared once, in its own file: its names, equation and parameters (a
//! [`Description`]) and its u_i ([`ControlLaw`]). The list below is the registry, the only
//! other place a law is named; `docs/adding-a-law.md` shows how a law is added. Kp and Kv are
//! every law's ([`parameter::SHARED`]); the values of all parameters live in one [`Params`],
//! indexed by [`ParamId`].

pub mod armstrong;
pub mod lewis;
pub mod npd;
pub mod parameter;
pub mod pd;
pub mod pid;
mod registry;
pub mod seraji;

pub use npd::{omega, psi, MAX_EXPONENT, NEGLIGIBLE_EXPONENT};
pub use parameter::{ParamId, Parameter, Params, KP, KV, PARAMETERS, PARAMETER_COUNT};
pub use registry::{ControlLaw, Description};

registry::laws! {
    /// The nonlinear PD controller of eq. 4 ([`npd`]).
    Npd => npd::Npd,
    /// Fixed-gain PD of eq. 2 ([`pd`]).
    Pd => pd::Pd,
    /// PD with integral action ([`pid`]).
    Pid => pid::Pid,
    /// Seraji's nonlinear gain in cascade with PD ([`seraji`]).
    Seraji => seraji::Seraji,
    /// Armstrong's switched gains ([`armstrong`]).
    Armstrong => armstrong::Armstrong,
    /// Lewis's nonlinear servomechanism ([`lewis`]).
    Lewis => lewis::Lewis,
}

impl Law {
    /// The name used in JSON, the CLI and the page (`npd`).
    pub fn name(self) -> &'static str {
        self.description().name
    }

    /// The short name in titles and legends (`NPD`, `Seraji`).
    pub fn label(self) -> &'static str {
        self.description().label
    }

    /// The law called `name` in JSON ([`Law::name`]), if any.
    pub fn from_name(name: &str) -> Option<Law> {
        Law::ALL.into_iter().find(|law| law.name() == name)
    }
}

impl serde::Serialize for Law {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_unit_variant("Law", *self as u32, self.name())
    }
}

impl<'de> serde::Deserialize<'de> for Law {
    /// A law's name, as a unit variant: the messages are serde's for an enum
    /// (`unknown variant `pi`, expected one of `npd`, …`).
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use serde::de::{self, EnumAccess, VariantAccess};
        struct Name;
        impl<'de> de::Visitor<'de> for Name {
            type Value = Law;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("variant identifier")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Law, E> {
                Law::from_name(v).ok_or_else(|| E::unknown_variant(v, &Law::NAMES))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Law, E> {
                let n = Law::ALL.len() as u64;
                usize::try_from(v)
                    .ok()
                    .and_then(|i| Law::ALL.get(i).copied())
                    .ok_or_else(|| {
                        E::invalid_value(
                            de::Unexpected::Unsigned(v),
                            &format!("variant index 0 <= i < {n}").as_str(),
                        )
                    })
            }
        }
        impl<'de> de::DeserializeSeed<'de> for Name {
            type Value = Law;
            fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<Law, D::Error> {
                d.deserialize_identifier(self)
            }
        }
        struct Variant;
        impl<'de> de::Visitor<'de> for Variant {
            type Value = Law;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("enum Law")
            }
            fn visit_enum<A: EnumAccess<'de>>(self, data: A) -> Result<Law, A::Error> {
                let (law, variant) = data.variant_seed(Name)?;
                variant.unit_variant()?;
                Ok(law)
            }
        }
        d.deserialize_enum("Law", &Law::NAMES, Variant)
    }
}

/// Kv_i = 2·√(Kp_i·M_ii): PD damping that is critical for each joint at the centre of the
/// workspace, where cos d = 0 and M = diag(a, b) decouples the joints (paper §1: "average
/// gains … approximate critical damping at the centre").
pub fn critically_damped_kv(mode: crate::robot::Mode, kp: [f64; 2]) -> [f64; 2] {
    let (a, b) = mode.inertias();
    [2.0 * (kp[0] * a).sqrt(), 2.0 * (kp[1] * b).sqrt()]
}

/// A control law with its parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controller {
    /// Which law.
    pub law: Law,
    /// Every law's parameters; the law reads Kp, Kv and its own.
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

/// u_i = Kp_i e − Ω_i Kv_i q̇ of joint `i` (eq. 4; eq. 2 with Ω = 1): the force of the laws of
/// the closed loop ([`ControlLaw::CLOSED_LOOP`]).
#[inline]
pub fn damped_force(p: &Params, i: usize, e: f64, qdot: f64, omega: f64) -> f64 {
    p[KP][i] * e - omega * p[KV][i] * qdot
}

/// Σ_i Kp_i |e_i| + Ω_max Kv_i |q̇_i|: a bound on |u1| + |u2| of [`damped_force`] where every
/// Ω_i ≤ `omega_max`.
#[inline]
pub fn damped_force_bound(p: &Params, e: [f64; 2], qdot: [f64; 2], omega_max: f64) -> f64 {
    let joint = |i: usize| p[KP][i].abs() * e[i].abs() + omega_max * p[KV][i].abs() * qdot[i].abs();
    joint(0) + joint(1)
}

impl Controller {
    /// The generalised forces u and the damping modulation Ω (diagonal; all 1 for PD) at error
    /// `e` = q_d − q and velocity `qdot`, for NPD and PD (eq. 4 and 2). The other laws go through
    /// [`Controller::force_at`], which also takes their state.
    // Inlined into the right-hand side in wasm only: there it shortens an integration-bound run
    // (rtol 1e-10), natively it lengthens a default one (an interleaved A/B of the two builds
    // with benches/wasm_wasi.mjs and benches/native.rs shows both).
    #[cfg_attr(target_arch = "wasm32", inline(always))]
    pub fn evaluate(&self, e: [f64; 2], qdot: [f64; 2]) -> ([f64; 2], [f64; 2]) {
        let om = [0, 1].map(|i| self.omega_at(i, e[i], qdot[i]));
        let u = [0, 1].map(|i| self.force(i, e[i], qdot[i], om[i]));
        (u, om)
    }

    /// u_i = Kp_i e − Ω_i Kv_i q̇ of joint `i` (eq. 4; eq. 2 with Ω = 1): NPD's and PD's force.
    #[inline]
    pub fn force(&self, i: usize, e: f64, qdot: f64, omega: f64) -> f64 {
        damped_force(&self.params, i, e, qdot, omega)
    }

    /// The law's state of joint `i` at error `e` with integral `z`, the switch taken from |e|
    /// itself (|e| > [`Controller::threshold`]): what a sample of a run evaluates.
    pub fn joint_at(&self, i: usize, e: f64, z: f64) -> JointState {
        JointState {
            z,
            switched: e.abs() > self.threshold(i),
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
        let kv = critically_damped_kv(crate::robot::Mode::Serial, [9.0, 4.0]);
        assert_relative_eq!(kv[0], 6.0 * 3.156f64.sqrt());
        assert_relative_eq!(kv[1], 4.0 * 1.164f64.sqrt());
    }

    #[test]
    fn damping_is_small_far_inside_the_region() {
        // Far from the line inside the region, Ω → 1: the smallest damping Kv.
        assert_relative_eq!(omega(2.0, 10.0), 1.0, epsilon = 1e-8);
    }
}
