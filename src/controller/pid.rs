//! PID: u_i = Kp e_i + Ki z_i − Kv q̇_i with ż_i = e_i, z_i(0) = 0 (SPEC §10).
//!
//! The representative form is the textbook parallel PID with the derivative taken on the
//! measurement (−Kv q̇, as the paper's PD of eq. 2) rather than on the error: a reference jump
//! then kicks only the proportional term, as it does for PD, so the two stay comparable under
//! the double pulse of SPEC §11. The integral is what PD lacks against a constant load: at rest
//! Kp e + Ki z = −load can hold with e = 0. z (rad·s) is part of the integrated state, so a PID
//! run integrates six states, (q1, q2, q̇1, q̇2, z1, z2); it is not reset at a reference jump.

/// u of one joint: Kp e + Ki z − Kv q̇ (N·m).
#[inline]
pub fn force(kp: f64, kv: f64, ki: f64, e: f64, qdot: f64, z: f64) -> f64 {
    kp * e + ki * z - kv * qdot
}
