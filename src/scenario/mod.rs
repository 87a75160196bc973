//! The scenario of SPEC §6: what to simulate, as it arrives from JSON (CLI) or a JS value (wasm),
//! and its validation.
//!
//! Both front ends hand a `serde_json::Value` to [`parse`], so the CLI and the page give the same
//! messages. A message names the field path and the value, with the array index first for a batch:
//! `[3].kp[1] must be > 0, got -3`.
//!
//! Units: angles in rad, velocities in rad/s, gains Kp in N·m/rad, Kv and friction in N·m·s/rad,
//! λ in 1/s, k in s/rad, times in s.
//!
//! # Caps
//! Every accepted scenario must finish quickly with bounded memory (SPEC §7), so besides the
//! physical rules (Kp, λ, k > 0; Kv, friction ≥ 0) these caps apply:
//!
//! | field | cap | why |
//! |---|---|---|
//! | `tEnd` | ≤ [`T_END_MAX`] s | a run is a transient, not a soak |
//! | `samples` | ≤ [`SAMPLES_MAX`], and ≤ [`BATCH_SAMPLES_MAX`] over a batch | memory is ~150 bytes a sample |
//! | `rtol` | ≥ [`RTOL_MIN`] (100 ε) and ≤ 1 | below ~100 ε, f64 round-off swamps the error test |
//! | gains, friction | ≤ [`GAIN_MAX`] | beyond, the closed loop is so stiff no explicit step survives |
//! | `q0`, `target` | \|·\| ≤ [`ANGLE_MAX`] rad | |
//! | `qdot0` | \|·\| ≤ [`SPEED_MAX`] rad/s | |
//!
//! The integrator's step cap ([`MAX_STEPS`]) bounds the time of what remains; a run that reaches
//! it ends with an error naming the time reached.

use crate::controller::{Controller, Law, ParamId, Params};
use crate::integrator::Options;
use crate::robot::{Mode, Robot};
use serde::{Deserialize, Deserializer, Serialize};
use std::f64::consts::FRAC_PI_2;
use thiserror::Error;

/// Largest `tEnd` (s).
pub const T_END_MAX: f64 = 1000.0;
/// Largest `samples`.
pub const SAMPLES_MAX: usize = 100_001;
/// `samples` of a scenario (and an experiment) that gives none.
pub const DEFAULT_SAMPLES: usize = 1001;
/// Smallest `rtol`: 100 machine epsilons.
pub const RTOL_MIN: f64 = 100.0 * f64::EPSILON;
/// Largest Kp, Kv, λ, k and friction coefficient.
pub const GAIN_MAX: f64 = 1e4;
/// Largest |q0_i| and |target_i| (rad).
pub const ANGLE_MAX: f64 = 100.0;
/// Largest |qdot0_i| (rad/s).
pub const SPEED_MAX: f64 = 100.0;
/// Cap on integrator steps (accepted + rejected) per run.
pub const MAX_STEPS: u64 = 1_000_000;

/// One simulation request (SPEC §6). Build it from JSON with [`parse`], or in Rust with
/// [`Scenario::new`] and struct update syntax; run it with [`crate::simulate`].
///
/// Its JSON fields are declared once, in `src/scenario/fields.rs` (camelCase; an unknown field
/// is an error), the law parameters among them coming from the registry of
/// [`crate::controller`]: `params[KP]`, `params[npd::LAMBDA]`, … are the JSON's `kp`,
/// `lambda`, ….
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Operating mode of the robot.
    pub mode: Mode,
    /// Control law (default NPD).
    pub controller: Law,
    /// Every law's parameters (default SPEC §2's and §10's): Kp > 0, Kv ≥ 0 and each law's own,
    /// each within its [`crate::controller::Parameter::rule`]. A law reads Kp, Kv and its own.
    pub params: Params,
    /// Viscous friction B = diag (N·m·s/rad), ≥ 0.
    pub friction: [f64; 2],
    /// Initial joint angles (rad).
    pub q0: [f64; 2],
    /// Initial joint velocities (rad/s).
    pub qdot0: [f64; 2],
    /// Constant set point q_d (rad).
    pub target: [f64; 2],
    /// Final time (s), > 0.
    pub t_end: f64,
    /// Number of output points on the uniform grid from 0 to tEnd inclusive, ≥ 2.
    pub samples: usize,
    /// Relative tolerance of the integrator.
    pub rtol: f64,
    /// Absolute tolerance of the integrator.
    pub atol: f64,
    /// The reference q_d(t) (SPEC §11; default a step to `target` at t = 0).
    pub reference: Reference,
    /// Generalised-force pulses added to the plant's input (SPEC §11), at most
    /// [`DISTURBANCES_MAX`].
    pub disturbances: Vec<Disturbance>,
    /// Constant generalised force (N·m) added to the plant's input, [0, 0] by default.
    pub load: [f64; 2],
    /// Motor torque limits [τA, τB, τC] (N·m), each > 0, or null: unbounded (SPEC §12).
    pub torque_limit: Option<[f64; 3]>,
    /// The rate at which the law is sampled and held (Hz), or null: continuous (SPEC §12).
    pub control_rate: Option<f64>,
    /// Whole control periods between a measurement and its torque (default 0); with a
    /// `controlRate` only.
    pub delay: u32,
    /// Encoder counts per revolution, or null: q measured exactly (SPEC §12).
    pub encoder: Option<u32>,
    /// Corner of the first-order filter on the encoder's velocity estimate (Hz), or null: no
    /// filter; with an `encoder` and a `controlRate` only.
    pub velocity_filter_hz: Option<f64>,
}

/// A whole number written as `3` or `3.0` (JS has only doubles), from 0 to 2³²−1.
fn whole_number<E: serde::de::Error>(v: f64) -> Result<u32, E> {
    if v.fract() == 0.0 && (0.0..=u32::MAX as f64).contains(&v) {
        Ok(v as u32)
    } else {
        Err(E::invalid_value(
            serde::de::Unexpected::Float(v),
            &"a whole number",
        ))
    }
}

pub(crate) fn whole<'de, D: Deserializer<'de>>(d: D) -> Result<u32, D::Error> {
    whole_number(f64::deserialize(d)?)
}

pub(crate) fn whole_or_null<'de, D: Deserializer<'de>>(d: D) -> Result<Option<u32>, D::Error> {
    Option::<f64>::deserialize(d)?.map(whole_number).transpose()
}

/// The reference q_d(t) of SPEC §11. JSON: `{"kind": "step"}` or
/// `{"kind": "doublePulse", "width": w, "gap": g}`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "camelCase", deny_unknown_fields)]
pub enum Reference {
    /// q_d = target for t ≥ 0.
    #[default]
    Step,
    /// q_d = target on [0, w) and on [w + g, 2w + g), q0 otherwise.
    DoublePulse {
        /// Pulse width w (s), > 0.
        width: f64,
        /// Gap g between the pulses (s), ≥ 0.
        gap: f64,
    },
}

impl Reference {
    /// The instants t > 0 at which q_d jumps (s), in order.
    pub fn jumps(&self) -> Vec<f64> {
        match *self {
            Reference::Step => Vec::new(),
            Reference::DoublePulse { width, gap } if gap > 0.0 => {
                vec![width, width + gap, 2.0 * width + gap]
            }
            // No gap: one pulse of 2w.
            Reference::DoublePulse { width, .. } => vec![2.0 * width],
        }
    }

    /// Whether q_d(t) is the target (rather than q0) at time `t` (s).
    pub fn on(&self, t: f64) -> bool {
        match *self {
            Reference::Step => true,
            Reference::DoublePulse { width, gap } => {
                t < width || (t >= width + gap && t < 2.0 * width + gap)
            }
        }
    }
}

/// A generalised-force pulse (SPEC §11): `torque` (N·m) added to the plant's input on
/// [t, t + duration).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Disturbance {
    /// Start time t0 (s), ≥ 0.
    pub t: f64,
    /// Duration T (s), > 0.
    pub duration: f64,
    /// The generalised force (u1, u2) (N·m).
    pub torque: [f64; 2],
}

impl Disturbance {
    /// Whether the pulse acts at time `t` (s).
    pub fn on(&self, t: f64) -> bool {
        t >= self.t && t < self.t + self.duration
    }
}

/// Largest number of `disturbances`.
pub const DISTURBANCES_MAX: usize = 20;
/// Largest ω0·eMax of Seraji's law ([`crate::controller::seraji::EXPONENT_MAX`]).
pub const SERAJI_EXPONENT_MAX: f64 = crate::controller::seraji::EXPONENT_MAX;
/// Largest |torque| of a disturbance and |load| (N·m), as large as a gain.
pub const FORCE_MAX: f64 = GAIN_MAX;
/// Largest Lewis β: beyond 3 the damping at large error is below −Kv.
pub const BETA_MAX: f64 = 3.0;

pub(crate) fn default_q0() -> [f64; 2] {
    [0.0, FRAC_PI_2]
}
pub(crate) fn default_t_end() -> f64 {
    10.0
}
pub(crate) fn default_samples() -> usize {
    DEFAULT_SAMPLES
}
pub(crate) fn default_rtol() -> f64 {
    1e-6
}
pub(crate) fn default_atol() -> f64 {
    1e-9
}

/// Accepts an integer written as `1001` or `1001.0` (JS has only doubles); rejects 1000.5.
/// Every spec that reads a `samples` reads it this way (the scenario's table).
pub(crate) fn integer<'de, D: Deserializer<'de>>(d: D) -> Result<usize, D::Error> {
    use serde::de::{Error, Unexpected};
    let v = f64::deserialize(d)?;
    if v.fract() == 0.0 && (0.0..=u32::MAX as f64).contains(&v) {
        Ok(v as usize)
    } else {
        let expected = format!("an integer from 2 to {SAMPLES_MAX}");
        Err(D::Error::invalid_value(
            Unexpected::Float(v),
            &expected.as_str(),
        ))
    }
}

impl Scenario {
    /// A scenario with every default of SPEC §6 for `mode` and `target`.
    pub fn new(mode: Mode, target: [f64; 2]) -> Self {
        Scenario {
            mode,
            controller: Law::Npd,
            params: Params::DEFAULT,
            friction: [0.0; 2],
            q0: default_q0(),
            qdot0: [0.0; 2],
            target,
            t_end: default_t_end(),
            samples: default_samples(),
            rtol: default_rtol(),
            atol: default_atol(),
            reference: Reference::Step,
            disturbances: Vec::new(),
            load: [0.0; 2],
            torque_limit: None,
            control_rate: None,
            delay: 0,
            encoder: None,
            velocity_filter_hz: None,
        }
    }

    /// Whether the scenario uses the real-time controller of SPEC §12 (a torque limit, a control
    /// rate or an encoder; a delay or a velocity filter alone changes nothing).
    pub fn has_realtime(&self) -> bool {
        self.torque_limit.is_some() || self.control_rate.is_some() || self.encoder.is_some()
    }

    /// The robot model this scenario drives.
    pub fn robot(&self) -> Robot {
        Robot {
            mode: self.mode,
            friction: self.friction,
        }
    }

    /// The controller with this scenario's law and parameters.
    pub fn controller(&self) -> Controller {
        Controller {
            law: self.controller,
            params: self.params,
        }
    }

    /// This scenario with law parameter `id` set to `value` (`Scenario::new(…).with(KV, [9.0;
    /// 2])`).
    pub fn with(mut self, id: ParamId, value: [f64; 2]) -> Self {
        self.params[id] = value;
        self
    }

    /// Whether the scenario uses an input of SPEC §11 (a reference other than a step, a
    /// disturbance, a load).
    pub fn has_inputs(&self) -> bool {
        self.reference != Reference::Step || !self.disturbances.is_empty() || self.load != [0.0; 2]
    }

    /// q_d at time `t` (s): the target while the reference is on, q0 otherwise.
    pub fn reference_at(&self, t: f64) -> [f64; 2] {
        if self.reference.on(t) {
            self.target
        } else {
            self.q0
        }
    }

    /// The external generalised force at time `t` (N·m): the load plus every pulse acting.
    pub fn external_force_at(&self, t: f64) -> [f64; 2] {
        let mut f = self.load;
        for d in self.disturbances.iter().filter(|d| d.on(t)) {
            f[0] += d.torque[0];
            f[1] += d.torque[1];
        }
        f
    }

    /// Integrator options from `rtol`, `atol` and [`MAX_STEPS`].
    pub fn options(&self) -> Options {
        Options {
            rtol: self.rtol,
            atol: self.atol,
            max_steps: MAX_STEPS,
        }
    }

    /// The uniform output grid t_j = j·tEnd/(samples − 1), ending exactly at tEnd.
    pub fn grid(&self) -> Vec<f64> {
        let n = self.samples;
        let last = (n - 1) as f64;
        // (n − 1)·tEnd/(n − 1) is tEnd only up to rounding (≈ 1 grid in 10 is an ulp off), so
        // the last point is set, not computed.
        (0..n)
            .map(|j| {
                if j + 1 == n {
                    self.t_end
                } else {
                    j as f64 * self.t_end / last
                }
            })
            .collect()
    }
}

pub(crate) mod fields;
mod input;
mod rules;
pub(crate) mod table;
mod validate;

pub use input::{deserialize_with_path, parse, Input, BATCH_MAX, BATCH_SAMPLES_MAX};
pub(crate) use rules::{check_direction, check_laws};
pub use rules::{format_number, Rule, ScenarioError};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_is_uniform_and_ends_at_t_end() {
        let s = Scenario {
            t_end: 0.3,
            samples: 4,
            ..Scenario::new(Mode::Parallel, [0.0, 0.0])
        };
        let grid = s.grid();
        assert_eq!(grid.len(), 4);
        assert_eq!((grid[0], grid[3]), (0.0, 0.3));
        for (j, t) in grid.iter().enumerate() {
            assert!((t - 0.1 * j as f64).abs() < 1e-16, "{t}");
        }
    }
}
