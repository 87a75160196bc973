//! Switched gains (SPEC §10): u_i = (Kp + ΔKp·s_i) e_i − (Kv + ΔKv·s_i) q̇_i, with s_i = 1 if
//! |e_i| > eSwitch_i, else 0.
//!
//! Armstrong, Neevel and Kusik ("New results in NPID control: tracking, integral control,
//! friction compensation and experimental results", 2001) and the gain-scheduling practice before
//! them switch between gain sets by the size of the error. The representative form here has two
//! sets, the larger at large error (fast approach, gentle arrival), and a hard switch: u is
//! discontinuous where |e_i| crosses eSwitch_i. The simulation does not let the integrator step
//! across it: s is frozen along each step, every crossing is located on the step's dense output
//! (the [`crate::integrator`]'s switch functions |e_i| − eSwitch_i) and the integration restarts
//! there with s flipped. With ΔKp = ΔKv = 0 the law is PD.
//!
//! The result's `omega` is (Kv + ΔKv·s)/Kv, the damping multiplier (1 where Kv = 0).

use super::{ControlLaw, Description, JointState, Law, ParamId, Parameter, Params, KP, KV};
use crate::scenario::{Rule, ANGLE_MAX, GAIN_MAX};

/// s of the law at error `e`: whether |e| > eSwitch.
#[inline]
pub fn switched(e_switch: f64, e: f64) -> bool {
    e.abs() > e_switch
}

/// (Kv + ΔKv·s)/Kv: how many times Kv the damping is (1 if Kv = 0, where the ratio is undefined).
#[inline]
pub fn damping_ratio(kv: f64, dkv: f64, switched: bool) -> f64 {
    if switched && kv > 0.0 {
        (kv + dkv) / kv
    } else {
        1.0
    }
}

/// u of one joint with switch state `switched` (N·m).
#[inline]
pub fn force(kp: f64, kv: f64, dkp: f64, dkv: f64, switched: bool, e: f64, qdot: f64) -> f64 {
    if switched {
        (kp + dkp) * e - (kv + dkv) * qdot
    } else {
        kp * e - kv * qdot
    }
}

/// ΔKp_i ≥ 0 (N·m/rad), added to Kp beyond the switch.
pub const DKP: ParamId = ParamId::of(Law::Armstrong, "dkp");
/// ΔKv_i ≥ 0 (N·m·s/rad), added to Kv beyond the switch.
pub const DKV: ParamId = ParamId::of(Law::Armstrong, "dkv");
/// eSwitch_i > 0 (rad), the switching error.
pub const E_SWITCH: ParamId = ParamId::of(Law::Armstrong, "eSwitch");

/// Two gain sets switched by the size of the error.
pub struct Armstrong;

impl ControlLaw for Armstrong {
    const LAW: Description = Description {
        name: "armstrong",
        label: "Armstrong",
        legend: "Armstrong",
        equation: "u_i = (Kp_i + ΔKp_i s_i) e_i − (Kv_i + ΔKv_i s_i) q̇_i, s_i = 1 if |e_i| > eSwitch_i else 0",
        omega: "(Kv + ΔKv·s)/Kv",
        doc: "Switched gains, larger at large error: fast approach, gentle arrival.",
        paper: false,
        parameters: &[
            Parameter {
                name: "dkp",
                label: "ΔKp",
                unit: "N·m/rad",
                default: [9.0; 2],
                rule: Rule::NonNegative(GAIN_MAX),
                bounds: (0.01, 100.0),
                per_joint: true,
                doc: "Added to Kp while |e| > eSwitch.",
            },
            Parameter {
                name: "dkv",
                label: "ΔKv",
                unit: "N·m·s/rad",
                default: [4.5; 2],
                rule: Rule::NonNegative(GAIN_MAX),
                bounds: (0.01, 50.0),
                per_joint: true,
                doc: "Added to Kv while |e| > eSwitch.",
            },
            Parameter {
                name: "eSwitch",
                label: "eSwitch",
                unit: "rad",
                default: [0.2; 2],
                rule: Rule::Positive(ANGLE_MAX),
                bounds: (0.01, 1.0),
                per_joint: true,
                doc: "The error at which the gains switch.",
            },
        ],
    };
    const SWITCHES: bool = true;

    #[inline]
    fn omega(p: &Params, i: usize, e: f64, _qdot: f64) -> f64 {
        damping_ratio(p[KV][i], p[DKV][i], switched(p[E_SWITCH][i], e))
    }

    #[inline]
    fn force(p: &Params, i: usize, e: f64, qdot: f64, joint: JointState) -> f64 {
        let (kp, kv) = (p[KP][i], p[KV][i]);
        force(kp, kv, p[DKP][i], p[DKV][i], joint.switched, e, qdot)
    }

    fn threshold(p: &Params, i: usize) -> f64 {
        p[E_SWITCH][i]
    }
}
