//! PD, eq. 2 of the paper (SPEC §2): u_i = Kp_i e_i − Kv_i q̇_i, the fixed-gain law NPD is
//! compared with. It has no parameters of its own; its `omega` is 1.

use super::{damped_force, damped_force_bound, ControlLaw, Description, JointState, Params};

/// The law of eq. 2.
pub struct Pd;

impl ControlLaw for Pd {
    const LAW: Description = Description {
        name: "pd",
        label: "PD",
        legend: "PD, eq. 2",
        equation: "u_i = Kp_i e_i − Kv_i q̇_i",
        omega: "1",
        doc: "The paper's fixed-gain PD.",
        paper: true,
        parameters: &[],
    };
    const CLOSED_LOOP: bool = true;

    #[inline]
    fn omega(_p: &Params, _i: usize, _e: f64, _qdot: f64) -> f64 {
        1.0
    }

    #[inline]
    fn force(p: &Params, i: usize, e: f64, qdot: f64, _joint: JointState) -> f64 {
        damped_force(p, i, e, qdot, 1.0)
    }

    fn omega_series(_p: &Params, _i: usize, e: &[f64], qdot: &[f64]) -> Vec<f64> {
        vec![1.0; e.len().min(qdot.len())]
    }

    /// Kp|e| + Kv|q̇| summed over the joints: |u1| + |u2| itself.
    #[inline]
    fn force_bound(p: &Params, e: [f64; 2], qdot: [f64; 2]) -> Option<f64> {
        Some(damped_force_bound(p, e, qdot, 1.0))
    }

    fn omega_bound(_p: &Params, _i: usize, _qdot_max: f64) -> f64 {
        1.0
    }
}
