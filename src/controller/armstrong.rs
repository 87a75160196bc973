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
