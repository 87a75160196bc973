//! The controller as it would run on the robot (SPEC §12): motor torque limits with PID's
//! back-calculation anti-windup, a sampled law with a zero-order hold and a delay, an encoder
//! and a filtered velocity estimate. All off by default; the runs that use any of them go
//! through [`crate::segments`]'s piecewise path ([`crate::sampled`] when sampled).
//!
//! Units: torques in N·m, rates in Hz, angles in rad (an encoder count is Δ = 2π/counts rad),
//! times in s.
//!
//! # Torque limits
//! The law's generalised forces u go to the motors through the mode's split of SPEC §1
//! ([`crate::robot::Mode::motor_torques`]: redundant the minimum-norm split); each motor torque
//! is clipped to ±limit, and the u the plant receives is what the clipped torques make
//! ([`crate::robot::Mode::generalised_forces`]). When no motor is past its limit, u is passed on
//! untouched (the round trip through the split is not exact in f64), so a limit that never
//! binds changes nothing, bit for bit.
//!
//! In the continuous case the clip makes u a continuous but non-smooth function of the state (a
//! kink where a motor reaches its limit). Like NPD's |e| and |q̇|, the kinks are left to the
//! step control: the embedded error estimate rejects the steps across a kink until they are
//! short enough, and tests/realtime/limits.rs measures the self-convergence that gives.
//!
//! # Sampling
//! With a `controlRate` the law is evaluated at t_k = k/rate (k = 0, 1, … while t_k < tEnd)
//! from the measurement at t_k, and its torque, clipped, is held on [t_k, t_k+1) `delay` periods
//! later (zero before the first arrives). The plant is integrated between the instants by
//! [`crate::sampled`], one held period after the other, the step size carried across them
//! ([`crate::integrator::integrate_held`]). PID's integral is then the discrete
//! z_k = z_k−1 + T·e_k (T = 1/rate), with the back-calculation term T·(u_applied,k − u_k)/(Ki·Tt)
//! under a limit, where u_applied,k is the clip of u_k (the torque it becomes, whenever it
//! arrives).
//!
//! # Measurement
//! An encoder rounds q to its counts ([`quantise`]); with a rate, q̇ is the backward difference
//! of the measured q, low-pass filtered ([`VelocityEstimator`]). Without a rate the measured q̇
//! is exact (a tachometer), and so it is without an encoder.
//!
//! # The sampled law
//! [`SampledLaw`] is the controller of a sampled run as it would run on the robot: at each
//! instant it takes the plant's q and q̇, measures them, evaluates the law with PID's discrete
//! integral and clips. The simulation's sampled loop holds its torques; `sepa export`'s golden
//! vectors are its inputs and outputs ([`crate::export`]).

use crate::controller::{Controller, KP, KV};
use crate::robot::{Mode, Robot, MOTORS_MAX};
use crate::scenario::Scenario;
use std::f64::consts::TAU;

/// Largest `controlRate` (Hz).
pub const RATE_MAX: f64 = 1e5;
/// Largest number of control instants in a run: controlRate·tEnd ≤ this.
pub const INSTANTS_MAX: f64 = 1e5;
/// Largest `delay` (control periods).
pub const DELAY_MAX: u32 = 100;
/// Fewest `encoder` counts per revolution.
pub const ENCODER_MIN: u32 = 4;
/// Most `encoder` counts per revolution (2³⁰).
pub const ENCODER_MAX: u32 = 1 << 30;

/// The measured angle of an encoder of `counts` per revolution: Δ·round(q/Δ), Δ = 2π/counts
/// (rad); halves round away from zero.
pub fn quantise(q: f64, counts: u32) -> f64 {
    let delta = TAU / counts as f64;
    delta * (q / delta).round()
}

/// The first-order filter's α = 1 − exp(−2π·f/rate) for a corner `hz` at `rate` (both Hz);
/// `None` (no filter) is α = 1.
pub fn filter_alpha(hz: Option<f64>, rate: f64) -> f64 {
    match hz {
        Some(f) => 1.0 - (-TAU * f / rate).exp(),
        None => 1.0,
    }
}

/// The velocity estimate of one joint from encoder readings at a fixed rate: the backward
/// difference x_k = (q_k − q_k−1)·rate (x_0 = 0), filtered by y_k = y_k−1 + α(x_k − y_k−1),
/// y_−1 = 0 (SPEC §12); without a filter y_k = x_k exactly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VelocityEstimator {
    rate: f64,
    alpha: Option<f64>,
    last_q: Option<f64>,
    y: f64,
}

impl VelocityEstimator {
    /// An estimator at `rate` (Hz) with corner `filter_hz` (Hz, `None`: no filter).
    pub fn new(rate: f64, filter_hz: Option<f64>) -> Self {
        VelocityEstimator {
            rate,
            alpha: filter_hz.map(|f| filter_alpha(Some(f), rate)),
            last_q: None,
            y: 0.0,
        }
    }

    /// The estimate y_k (rad/s) after the reading `q` (rad) at the next instant.
    pub fn next(&mut self, q: f64) -> f64 {
        let x = match self.last_q {
            Some(prev) => (q - prev) * self.rate,
            None => 0.0,
        };
        self.last_q = Some(q);
        self.y = match self.alpha {
            Some(alpha) => self.y + alpha * (x - self.y),
            None => x,
        };
        self.y
    }
}

/// The motor torques of `mode` for the law's `u`, each clipped to ±`limit` (N·m), and the u they
/// make. When no motor is past its limit, (u, τ) are returned as the split gives them, u
/// untouched.
pub fn clip(mode: Mode, limit: [f64; 3], u: [f64; 2]) -> ([f64; 2], [f64; 3]) {
    let tau = mode.motor_torques(u);
    if (0..3).all(|m| tau[m].abs() <= limit[m]) {
        return (u, tau);
    }
    let clipped = [0, 1, 2].map(|m| tau[m].clamp(-limit[m], limit[m]));
    (mode.generalised_forces(clipped), clipped)
}

/// The tracking time Tt of back-calculation anti-windup (s): √(Kv/Ki) = √(Ti·Td), or Kp/Ki when
/// Kv = 0 (Ki > 0).
pub fn tracking_time(kp: f64, kv: f64, ki: f64) -> f64 {
    if kv > 0.0 {
        (kv / ki).sqrt()
    } else {
        kp / ki
    }
}

/// The back-calculation term (u_applied − u)/(Ki·Tt) of one joint (rad): 0 when Ki = 0 (z has
/// no effect then) or when nothing was clipped.
pub fn back_calculation(kp: f64, kv: f64, ki: f64, u: f64, applied: f64) -> f64 {
    if ki > 0.0 && applied != u {
        (applied - u) / (ki * tracking_time(kp, kv, ki))
    } else {
        0.0
    }
}

/// What a [`SampledLaw`] measured and decided at one control instant t_k.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decision {
    /// t_k (s).
    pub t: f64,
    /// q as measured: rounded to the encoder's counts if there is one (rad).
    pub q: [f64; 2],
    /// q̇ as measured: the filtered backward difference with an encoder, else exact (rad/s).
    pub qdot: [f64; 2],
    /// q_d at t_k (rad).
    pub target: [f64; 2],
    /// The generalised forces the clipped motor torques make (N·m): the law's u if no motor
    /// is past its limit.
    pub u: [f64; 2],
    /// The motor torques, clipped (N·m), in the mode's motor slots (τA, τB, τC; the arm's
    /// shoulder, elbow and an empty slot).
    pub tau: [f64; MOTORS_MAX],
}

/// The sampled controller of SPEC §12 at rate `rate` (Hz): the measurement (encoder and
/// velocity estimate), the law with PID's z_k = z_k−1 + T·e_k and its back-calculation, the
/// motor split and the clip. The delay and the hold are the loop's.
#[derive(Debug, Clone)]
pub struct SampledLaw {
    controller: Controller,
    mode: Mode,
    /// The robot whose G(q measured) the law adds when `compensate` (SPEC §17).
    robot: Robot,
    compensate: bool,
    /// Per motor slot (∞ for a slot the mode has no motor in; [`Scenario::motor_limits`]).
    limit: Option<[f64; MOTORS_MAX]>,
    encoder: Option<u32>,
    period: f64,
    anti_windup: bool,
    estimators: [VelocityEstimator; 2],
    z: [f64; 2],
    trace: Option<Vec<Decision>>,
}

impl SampledLaw {
    /// The sampled law of `scenario` at `rate` (Hz); `anti_windup` false leaves PID's
    /// back-calculation term out (for a comparison only).
    pub fn new(scenario: &Scenario, rate: f64, anti_windup: bool) -> Self {
        SampledLaw {
            controller: scenario.controller(),
            mode: scenario.mode,
            robot: scenario.robot(),
            compensate: scenario.compensates(),
            limit: scenario.motor_limits(),
            encoder: scenario.encoder,
            period: 1.0 / rate,
            anti_windup,
            estimators: [0, 1].map(|_| VelocityEstimator::new(rate, scenario.velocity_filter_hz)),
            z: [0.0; 2],
            trace: None,
        }
    }

    /// The same law, keeping every [`Decision`] ([`SampledLaw::trace`]).
    pub fn recording(mut self) -> Self {
        self.trace = Some(Vec::new());
        self
    }

    /// PID's integral z_k after the last decision (rad·s; zero for the other laws).
    pub fn z(&self) -> [f64; 2] {
        self.z
    }

    /// The decisions kept by a [`SampledLaw::recording`] law, in order (empty otherwise).
    pub fn trace(self) -> Vec<Decision> {
        self.trace.unwrap_or_default()
    }

    /// The decision at instant `t` (s) from the plant's `q` (rad) and `qdot` (rad/s) with
    /// q_d = `target` (rad).
    pub fn decide(&mut self, t: f64, q: [f64; 2], qdot: [f64; 2], target: [f64; 2]) -> Decision {
        let c = &self.controller;
        let q_m = match self.encoder {
            Some(n) => [0, 1].map(|i| quantise(q[i], n)),
            None => q,
        };
        let qdot_m = match self.encoder {
            Some(_) => [0, 1].map(|i| self.estimators[i].next(q_m[i])),
            None => qdot,
        };
        let e = [0, 1].map(|i| target[i] - q_m[i]);
        let integral = c.law.has_integral();
        if integral {
            self.z = [0, 1].map(|i| self.z[i] + self.period * e[i]);
        }
        let z = self.z;
        let mut u = [0, 1].map(|i| c.force_at(i, e[i], qdot_m[i], c.joint_at(i, e[i], z[i])));
        if self.compensate {
            let g = self.robot.gravity(q_m);
            u = [u[0] + g[0], u[1] + g[1]];
        }
        let (applied, tau) = match self.limit {
            Some(limit) => clip(self.mode, limit, u),
            None => (u, self.mode.motor_torques(u)),
        };
        if integral && self.anti_windup && self.limit.is_some() {
            let p = &c.params;
            self.z = [0, 1].map(|i| {
                z[i] + self.period
                    * back_calculation(p[KP][i], p[KV][i], c.integral_gain(i), u[i], applied[i])
            });
        }
        let decision = Decision {
            t,
            q: q_m,
            qdot: qdot_m,
            target,
            u: applied,
            tau,
        };
        if let Some(trace) = &mut self.trace {
            trace.push(decision);
        }
        decision
    }
}

/// The control instants t_k = k/rate in [0, tEnd) (s).
pub fn instants(rate: f64, t_end: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let mut k = 0u64;
    loop {
        let t = k as f64 / rate;
        if t >= t_end {
            return out;
        }
        out.push(t);
        k += 1;
    }
}

/// The number of control instants in [0, tEnd): the length of [`instants`], without building it.
pub fn instants_count(rate: f64, t_end: f64) -> usize {
    let mut n = (t_end * rate).ceil().max(0.0) as usize;
    while n > 0 && (n - 1) as f64 / rate >= t_end {
        n -= 1;
    }
    while (n as f64 / rate) < t_end {
        n += 1;
    }
    n
}

/// Per motor, the fraction of the run at its limit, on the output grid: the total length of the
/// grid intervals [t_j, t_j+1) whose left sample has |τ| = limit (clipped torques are exactly
/// ±limit), over tEnd. Dimensionless, in [0, 1].
pub fn saturated_fraction(t: &[f64], tau: &[f64], limit: f64) -> f64 {
    let n = t.len().min(tau.len());
    if n < 2 {
        return 0.0;
    }
    // A fold from +0: std's `sum` of no f64 is −0.0, which the JSON would print as `-0.0`.
    let at = (0..n - 1)
        .filter(|&j| tau[j].abs() >= limit)
        .map(|j| t[j + 1] - t[j])
        .fold(0.0, |sum, dt| sum + dt);
    at / (t[n - 1] - t[0])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_motor_never_at_its_limit_is_saturated_a_positive_zero_of_the_time() {
        let t = [0.0, 0.5, 1.0];
        let f = saturated_fraction(&t, &[1.0, -2.0, 3.0], 5.0);
        assert_eq!(f, 0.0);
        assert!(f.is_sign_positive(), "{f:?} would print as -0.0");
        assert_eq!(saturated_fraction(&t, &[5.0, -2.0, 9.0], 5.0), 0.5);
    }

    #[test]
    fn quantise_by_hand() {
        // 8 counts: Δ = π/4. 0.5 rad is 0.6366 Δ → 1 count; −0.3 rad is −0.38 Δ → 0.
        let d = std::f64::consts::FRAC_PI_4;
        assert_eq!(quantise(0.5, 8), d);
        assert_eq!(quantise(-0.3, 8), 0.0);
        assert_eq!(quantise(-0.5, 8), -d);
        assert_eq!(quantise(3.0 * d, 8), 3.0 * d);
    }

    #[test]
    fn velocity_estimator_against_its_recurrence() {
        let rate = 100.0;
        let qs = [0.0, 0.01, 0.03, 0.03, 0.02];
        let alpha = 1.0 - (-TAU * 10.0 / rate).exp();
        let mut est = VelocityEstimator::new(rate, Some(10.0));
        let mut y: f64 = 0.0;
        for (k, &q) in qs.iter().enumerate() {
            let x = if k == 0 { 0.0 } else { (q - qs[k - 1]) * rate };
            y += alpha * (x - y);
            assert!((est.next(q) - y).abs() < 1e-15, "k {k}");
        }
        let mut raw = VelocityEstimator::new(rate, None);
        assert_eq!(raw.next(0.2), 0.0);
        assert_eq!(raw.next(0.25), (0.25 - 0.2) * rate);
    }

    #[test]
    fn clip_redundant_is_split_then_clip() {
        // u = (3, 0): split (2, 1, 1); limit 1.5 on A → (1.5, 1, 1) → u = (2.5, 0).
        let (u, tau) = clip(Mode::Redundant, [1.5, 5.0, 5.0], [3.0, 0.0]);
        assert_eq!(tau, [1.5, 1.0, 1.0]);
        assert_eq!(u, [2.5, 0.0]);
        // Within the limits: untouched.
        let (u, _) = clip(Mode::Redundant, [10.0; 3], [0.1, 0.7]);
        assert_eq!(u, [0.1, 0.7]);
    }

    #[test]
    fn tracking_time_by_hand() {
        assert_eq!(tracking_time(9.0, 4.5, 2.0), 1.5);
        assert_eq!(tracking_time(9.0, 0.0, 2.0), 4.5);
        assert_eq!(back_calculation(9.0, 4.5, 0.0, 1.0, 0.5), 0.0);
        assert_eq!(back_calculation(9.0, 4.5, 2.0, 4.0, 1.0), -1.0);
    }

    #[test]
    fn instants_stop_before_t_end() {
        assert_eq!(instants(4.0, 1.0), vec![0.0, 0.25, 0.5, 0.75]);
        assert_eq!(instants(3.0, 1.0).len(), 3);
        for (rate, t_end) in [
            (4.0, 1.0),
            (3.0, 1.0),
            (1000.0, 10.0),
            (7.0, 0.3),
            (200.0, 4.0),
        ] {
            assert_eq!(instants_count(rate, t_end), instants(rate, t_end).len());
        }
    }

    #[test]
    fn saturated_fraction_by_hand() {
        let t = [0.0, 1.0, 2.0, 4.0];
        assert_eq!(saturated_fraction(&t, &[2.0, -2.0, 1.0, 2.0], 2.0), 0.5);
    }
}
