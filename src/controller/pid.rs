//! PID: u_i = Kp e_i + Ki z_i − Kv q̇_i with ż_i = e_i, z_i(0) = 0 (SPEC §10).
//!
//! The representative form is the textbook parallel PID with the derivative taken on the
//! measurement (−Kv q̇, as the paper's PD of eq. 2) rather than on the error: a reference jump
//! then kicks only the proportional term, as it does for PD, so the two stay comparable under
//! the double pulse of SPEC §11. The integral is what PD lacks against a constant load: at rest
//! Kp e + Ki z = −load can hold with e = 0. z (rad·s) is part of the integrated state, so a PID
//! run integrates six states, (q1, q2, q̇1, q̇2, z1, z2); it is not reset at a reference jump.

use super::{ControlLaw, Description, JointState, Law, ParamId, Parameter, Params, KP, KV};
use crate::scenario::{Rule, GAIN_MAX};

/// u of one joint: Kp e + Ki z − Kv q̇ (N·m).
#[inline]
pub fn force(kp: f64, kv: f64, ki: f64, e: f64, qdot: f64, z: f64) -> f64 {
    kp * e + ki * z - kv * qdot
}

/// Ki_i, the integral gain (N·m/(rad·s)).
pub const KI: ParamId = ParamId::of(Law::Pid, "ki");

/// PID with the derivative on the measurement.
pub struct Pid;

impl ControlLaw for Pid {
    const LAW: Description = Description {
        name: "pid",
        label: "PID",
        legend: "PID",
        equation: "u_i = Kp_i e_i + Ki_i z_i − Kv_i q̇_i, ż_i = e_i, z_i(0) = 0",
        omega: "1",
        doc:
            "Textbook parallel PID, derivative on the measurement; z is integrated with the state.",
        paper: false,
        parameters: &[Parameter {
            name: "ki",
            label: "Ki",
            unit: "N·m/(rad·s)",
            default: [2.0; 2],
            rule: Rule::NonNegative(GAIN_MAX),
            bounds: (0.01, 20.0),
            per_joint: true,
            doc: "Integral gain: what holds a constant load with e = 0.",
        }],
    };
    const INTEGRAL: bool = true;

    #[inline]
    fn omega(_p: &Params, _i: usize, _e: f64, _qdot: f64) -> f64 {
        1.0
    }

    #[inline]
    fn force(p: &Params, i: usize, e: f64, qdot: f64, joint: JointState) -> f64 {
        force(p[KP][i], p[KV][i], p[KI][i], e, qdot, joint.z)
    }

    fn omega_series(_p: &Params, _i: usize, e: &[f64], qdot: &[f64]) -> Vec<f64> {
        vec![1.0; e.len().min(qdot.len())]
    }

    #[inline]
    fn integral_gain(p: &Params, i: usize) -> f64 {
        p[KI][i]
    }
}
