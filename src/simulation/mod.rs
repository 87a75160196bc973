//! Scenario in, trajectory out: the closed loop of [`crate::robot`] and [`crate::controller`]
//! integrated by [`crate::integrator`], sampled on the scenario's grid, with the derived signals
//! and metrics of SPEC §5–6.
//!
//! State x = (q1, q2, q̇1, q̇2); e = q_d − q; all signals in rad, rad/s, N·m, J.

use crate::controller::Controller;
use crate::integrator::{self, IntegrationError, Seconds, Stats, System};
use crate::linkage::Singularity;
use crate::metrics::{self, Motors, Response, StepMetrics, TorqueStats};
use crate::robot::Robot;
use crate::scenario::{self, Input, Scenario, ScenarioError};
use crate::segments::{self, Event, Hold};
use serde::Serialize;
use thiserror::Error;

/// The robot under a controller, regulating to a constant target: ẋ = f(x).
#[derive(Debug, Clone, Copy)]
pub struct ClosedLoop {
    /// Robot model.
    pub robot: Robot,
    /// Control law and gains.
    pub controller: Controller,
    /// Set point q_d (rad).
    pub target: [f64; 2],
    /// Whether u adds G(q) (SPEC §17: the arm's gravity compensation; never for the SEPA,
    /// whose G is 0).
    pub compensate: bool,
}

impl ClosedLoop {
    /// The closed loop of `scenario`.
    pub fn new(scenario: &Scenario) -> Self {
        ClosedLoop {
            robot: scenario.robot(),
            controller: scenario.controller(),
            target: scenario.target,
            compensate: scenario.compensates(),
        }
    }

    fn error(&self, q: [f64; 2]) -> [f64; 2] {
        [self.target[0] - q[0], self.target[1] - q[1]]
    }

    /// Lyapunov function of eq. 6: V = ½ q̇ᵀ M(q) q̇ + ½ eᵀ Kp e (J).
    pub fn lyapunov(&self, q: [f64; 2], qdot: [f64; 2]) -> f64 {
        self.lyapunov_at(libm::cos(self.robot.shape_angle(q)), self.error(q), qdot)
    }

    /// The generalised forces of the law at q and q̇ (N·m), with G(q) added when compensating,
    /// and Ω; and G(q) (0 when not compensating: the plant then computes its own).
    #[inline]
    pub fn forces(&self, q: [f64; 2], qdot: [f64; 2]) -> ([f64; 2], [f64; 2], [f64; 2]) {
        let (u, omega) = self.controller.evaluate(self.error(q), qdot);
        if self.compensate {
            let g = self.robot.gravity(q);
            ([u[0] + g[0], u[1] + g[1]], omega, g)
        } else {
            (u, omega, [0.0; 2])
        }
    }

    /// V of [`ClosedLoop::lyapunov`] from the cosine of the shape angle and the error e.
    #[inline]
    fn lyapunov_at(&self, cos_d: f64, e: [f64; 2], qdot: [f64; 2]) -> f64 {
        let kp = self.controller.params[crate::controller::KP];
        self.robot.kinetic_energy_at(cos_d, qdot)
            + 0.5 * (kp[0] * e[0] * e[0] + kp[1] * e[1] * e[1])
    }
}

impl System<4> for ClosedLoop {
    // As `Controller::evaluate`: inlined into the integrator's stages in wasm only.
    #[cfg_attr(target_arch = "wasm32", inline(always))]
    fn derivative(&self, _t: f64, x: &[f64; 4], dx: &mut [f64; 4]) {
        let (q, qdot) = ([x[0], x[1]], [x[2], x[3]]);
        let qddot = if self.compensate {
            let (u, _, g) = self.forces(q, qdot);
            self.robot.acceleration_with_gravity(q, qdot, u, g)
        } else {
            let (u, _) = self.controller.evaluate(self.error(q), qdot);
            self.robot.acceleration(q, qdot, u)
        };
        *dx = [qdot[0], qdot[1], qddot[0], qddot[1]];
    }
}

/// The result of one scenario (SPEC §6). Per-joint series are `[joint][sample]`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SimResult {
    /// Sample times (s).
    pub t: Vec<f64>,
    /// Joint angles (rad).
    pub q: [Vec<f64>; 2],
    /// Joint velocities (rad/s).
    pub qdot: [Vec<f64>; 2],
    /// Errors e = q_d − q (rad).
    pub e: [Vec<f64>; 2],
    /// Generalised forces u (N·m).
    pub u: [Vec<f64>; 2],
    /// Ω diagonal (1 for PD).
    pub omega: [Vec<f64>; 2],
    /// V(t) of eq. 6 (J).
    pub lyapunov: Vec<f64>,
    /// Motor torques (N·m), by the mode's motor names (τA, τB, τC; the arm's shoulder, elbow).
    pub motors: Motors<Vec<f64>>,
    /// Step metrics per joint (`None` for a zero step).
    pub metrics: [Option<StepMetrics>; 2],
    /// Peak torque per motor and effort (the effort saturates at `f64::MAX` ≈ 1.8e308).
    pub torque: TorqueStats,
    /// Integrator work.
    pub stats: Stats,
    /// The end effector P(t) of the linkage inferred from eq. 9, or the arm's tip (m,
    /// [`crate::linkage`]).
    pub end_effector: EndEffector,
    /// How close the run came to a flat rhombus (SPEC §9), or to the arm's stretched or folded
    /// pose (SPEC §17).
    pub singularity: Singularity,
    /// Per jump of q_d or of an external force (SPEC §11): its time, what jumped, and per joint
    /// the peak |e| and the recovery time on the segment after it. Empty for a step without
    /// disturbances.
    pub events: Vec<Event>,
    /// A sampled law's held force per control instant t_k = k/rate (SPEC §12): the u and motor
    /// torques applied on [t_k, t_k+1), after the delay and the clip; `None` when continuous.
    /// The grid's `motors` are these, read at each sample; the torque chart draws them as steps
    /// from here, since the grid may be coarser than the control period. Not serialised.
    #[serde(skip)]
    pub hold: Option<Hold>,
}

/// The end-effector path P(t) = (x, y) (m), one value per sample.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EndEffector {
    /// x (m).
    pub x: Vec<f64>,
    /// y (m).
    pub y: Vec<f64>,
}

/// Why a run produced no result.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// The input was refused (CLI exit code 2).
    #[error(transparent)]
    Invalid(#[from] ScenarioError),
    /// The integration failed (CLI exit code 1). `index` is the position in a batch.
    #[error("{}integration failed: {source}", prefix(*.index))]
    Numerical {
        /// Position in a batch, if the input was an array.
        index: Option<usize>,
        /// What the integrator reported, with the time reached.
        source: IntegrationError,
    },
    /// A derived signal overflowed although the state stayed finite (CLI exit code 1).
    #[error("{}{field} is not finite at t = {} s", prefix(*.index), Seconds(*.t))]
    NonFinite {
        /// Position in a batch, if the input was an array.
        index: Option<usize>,
        /// The result field.
        field: &'static str,
        /// Sample time (s).
        t: f64,
    },
}

fn prefix(index: Option<usize>) -> String {
    index.map(|i| format!("[{i}]: ")).unwrap_or_default()
}

impl Error {
    /// The refusal of the input, if that is what the error is (its field path, rule, value).
    pub fn refusal(&self) -> Option<&ScenarioError> {
        match self {
            Error::Invalid(e) => Some(e),
            _ => None,
        }
    }

    /// The same error for the run at position `index` of a batch.
    pub fn at(self, index: usize) -> Self {
        match self {
            Error::Numerical { source, .. } => Error::Numerical {
                index: Some(index),
                source,
            },
            Error::NonFinite { field, t, .. } => Error::NonFinite {
                index: Some(index),
                field,
                t,
            },
            invalid => invalid,
        }
    }
}

/// Simulates one validated scenario.
///
/// # Errors
/// [`Error::Numerical`] when the integrator fails (with the time reached), [`Error::NonFinite`]
/// if any output value is not finite (never returned as data): a series, or the overshoot of a
/// step too small to resolve (5e-324 rad). The effort ∫Στ² dt saturates at `f64::MAX` instead
/// of overflowing. The scenario is assumed valid ([`Scenario::validate`]); [`run`] validates
/// first.
///
/// ```
/// use sepa::{robot::Mode, Scenario};
/// let r = sepa::simulate(&Scenario::new(Mode::Parallel, [0.5, 1.0])).unwrap();
/// let settled = r.metrics[0].unwrap().settling_time.unwrap();
/// assert!(settled < 5.0 && (r.q[0].last().unwrap() - 0.5).abs() < 1e-3);
/// ```
pub fn simulate(scenario: &Scenario) -> Result<SimResult, Error> {
    let mut out = if segments::needed(scenario) {
        piecewise(scenario, true)?
    } else {
        simulate_closed_loop(scenario)?
    };
    finish(scenario, &mut out)?;
    Ok(out)
}

/// NPD or PD on a step without inputs: the four-state [`ClosedLoop`] in one integration.
fn simulate_closed_loop(scenario: &Scenario) -> Result<SimResult, Error> {
    let system = ClosedLoop::new(scenario);
    // Every series is allocated once, at its final length: the integration pushes the sampled
    // states, and the derived signals are collected from them afterwards.
    let t = scenario.grid();
    let n = t.len();
    let mut q = [Vec::with_capacity(n), Vec::with_capacity(n)];
    let mut qdot = [Vec::with_capacity(n), Vec::with_capacity(n)];
    let x0 = [
        scenario.q0[0],
        scenario.q0[1],
        scenario.qdot0[0],
        scenario.qdot0[1],
    ];
    let stats = integrator::integrate(&system, x0, &t, &scenario.options(), |_, _, x| {
        // The samples arrive once each, in order.
        q[0].push(x[0]);
        q[1].push(x[1]);
        qdot[0].push(x[2]);
        qdot[1].push(x[3]);
    })
    .map_err(|source| Error::Numerical {
        index: None,
        source,
    })?;
    debug_assert!(q[0].len() == n);
    let mut out = SimResult::derive(&system, scenario.q0, t, q, qdot);
    out.stats = stats;
    Ok(out)
}

/// [`simulate`] through [`crate::segments`]'s piecewise path whatever the scenario (which
/// [`simulate`] takes only for laws other than NPD and PD or for the inputs of SPEC §11): for
/// tests that compare the two paths.
///
/// # Errors
/// As [`simulate`].
pub fn simulate_piecewise(scenario: &Scenario) -> Result<SimResult, Error> {
    let mut out = piecewise(scenario, true)?;
    finish(scenario, &mut out)?;
    Ok(out)
}

/// [`simulate`] through the piecewise path with PID's back-calculation anti-windup left out
/// (SPEC §12): under a torque limit z then integrates e alone and winds up. For the comparison
/// in tests/realtime/limits.rs; the scenario's own runs always have the anti-windup.
///
/// # Errors
/// As [`simulate`].
pub fn simulate_without_anti_windup(scenario: &Scenario) -> Result<SimResult, Error> {
    let mut out = piecewise(scenario, false)?;
    finish(scenario, &mut out)?;
    Ok(out)
}

/// Any law under any input: [`crate::segments`]'s piecewise integration, its derived series and
/// its events.
fn piecewise(scenario: &Scenario, anti_windup: bool) -> Result<SimResult, Error> {
    let t = scenario.grid();
    let mut states = Vec::with_capacity(t.len());
    let (stats, starts, hold) =
        segments::integrate_with_hold(scenario, &t, anti_windup, |_, _, s| states.push(*s))
            .map_err(|source| Error::Numerical {
                index: None,
                source,
            })?;
    let mut out = SimResult::derive_piecewise(scenario, t, &states, hold.as_ref());
    out.stats = stats;
    out.events = segments::events(scenario, &out.t, &out.e, &starts);
    out.hold = hold;
    Ok(out)
}

/// The checks and metrics every result gets: finiteness, SPEC §5's step metrics against the
/// first target (on the samples before q_d first leaves it), the effort's saturation.
fn finish(scenario: &Scenario, out: &mut SimResult) -> Result<(), Error> {
    if let Some((field, t)) = out.first_non_finite() {
        return Err(Error::NonFinite {
            index: None,
            field,
            t,
        });
    }
    // The first target's response: up to the reference's first jump (all of a step's run).
    let first = match scenario.reference.jumps().first() {
        Some(&t1) => out.t.partition_point(|&t| t < t1).max(1),
        None => out.t.len(),
    };
    for i in 0..2 {
        let (q0, target) = (scenario.q0[i], scenario.target[i]);
        out.metrics[i] = metrics::step_metrics(&out.t[..first], &out.q[i][..first], q0, target);
        // A step below f64's resolution (e.g. 5e-324 rad) makes r = (q − q0)/s overflow.
        if out.metrics[i].is_some_and(|m| !m.overshoot_pct.is_finite()) {
            let response = Response::new(q0, target - q0);
            let j = out.q[i].iter().position(|&q| !response.at(q).is_finite());
            return Err(Error::NonFinite {
                index: None,
                field: "metrics",
                t: out.t[j.unwrap_or(0)],
            });
        }
    }
    // τ² overflows once a torque passes ~1.3e154 N·m (Ω at its clamp in a velocity kick) while
    // the trajectory is fine: the effort saturates at f64::MAX, a documented lower bound, as Ω
    // saturates at its clamp. (JSON has no ∞; serde_json would write null.)
    if !out.torque.effort.is_finite() {
        out.torque.effort = f64::MAX;
    }
    Ok(())
}

/// Results in the shape of their [`Input`]: one object or an array.
// One value per call, moved once: boxing `One` would only change the public pattern
// `Output::One(r)` that the facades match on.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Output {
    /// The result of a single scenario.
    One(SimResult),
    /// Results of a batch, in input order.
    Many(Vec<SimResult>),
}

/// Runs parsed input, keeping its shape and order.
///
/// # Errors
/// The first failing scenario's [`Error`], with its batch index.
pub fn run(input: &Input) -> Result<Output, Error> {
    match input {
        Input::One(s) => simulate(s).map(Output::One),
        Input::Many(v) => v
            .iter()
            .enumerate()
            .map(|(i, s)| simulate(s).map_err(|e| e.at(i)))
            .collect::<Result<_, _>>()
            .map(Output::Many),
    }
}

/// The one path from JSON to results, shared by the CLI and the wasm facade: [`scenario::parse`]
/// then [`run`].
///
/// # Errors
/// [`Error::Invalid`] for refused input, otherwise as [`run`].
pub fn run_json(value: serde_json::Value) -> Result<Output, Error> {
    run(&scenario::parse(value)?)
}

mod derive;
