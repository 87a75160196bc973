//! One cell of the uniformity map by the lean path: a run reduced on the fly to its worst
//! overshoot, settling time, peak torque and extra crossings, without storing its series.
//!
//! **The run stops once no later sample can change these numbers.** On this path the law is PD
//! or NPD with a constant target, no load, disturbance or real-time condition, so V = ½ q̇ᵀMq̇ +
//! ½ eᵀKp e never increases (paper, §4: dV/dt = −q̇ᵀ(Kv·Ω + B)q̇ ≤ 0 with Ω ≥ 1). From a
//! sample where V = V_k on, every |e_i| stays within E_i = √(2V_k/Kp_i) and |q̇|₂ within
//! √(2V_k/λ_min(M)). When that leaves every stepped joint's |r − 1| = |e_i|/|m_i| inside the
//! settling band and r below its running maximum, bounds the motor torques below the peak so
//! far, and keeps d = q2 − q1 away from every multiple of π (no flat rhombus left to cross),
//! the cell is final ([`final_at`]); the bounds are taken from 1.25·V_k, far above what the
//! integration's error could add to V. Such a cell has the numbers of the whole run, bit for
//! bit (tests/sweep.rs compares it with [`crate::simulate`] and with the run to the end over
//! whole maps), and only its integrator work (`stats`) is smaller: a PD response that settles
//! at 2.5 s of 10 stops soon after, instead of integrating the settled tail.

use super::*;
use crate::controller::{KP, KV};

/// The three numbers of one cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cell {
    /// Worst overshoot of the stepped joints (%).
    pub overshoot_pct: f64,
    /// Later settling time of the stepped joints (s); `None` if one has not settled.
    pub settling_time: Option<f64>,
    /// Largest |τ| of any motor (N·m).
    pub peak_torque: f64,
    /// `crossings − pathCrossings` of the run ([`crate::linkage::Singularity::extra`]).
    pub extra_crossings: i64,
    /// Integrator work.
    pub stats: Stats,
}

impl Cell {
    /// The numbers a failed cell stands with in its map: NaN overshoot and peak torque, no
    /// settling time, no extra crossings, no work counted.
    pub const FAILED: Cell = Cell {
        overshoot_pct: f64::NAN,
        settling_time: None,
        peak_torque: f64::NAN,
        extra_crossings: 0,
        stats: Stats {
            rhs_evals: 0,
            accepted_steps: 0,
            rejected_steps: 0,
        },
    };
}

/// Why one cell failed.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum CellError {
    /// The integrator failed.
    #[error("integration failed: {0}")]
    Numerical(IntegrationError),
    /// A motor torque is not finite at sample time `t`.
    #[error("torque is not finite at t = {t} s")]
    NonFinite {
        /// Sample time (s).
        t: f64,
    },
}

/// The cell values of one scenario by the lean path (on `scenario.grid()`); equal to the
/// corresponding reductions of [`crate::simulate`]'s metrics and torque peaks.
///
/// # Errors
/// [`CellError`] when the run fails; the scenario is assumed valid.
pub fn cell(scenario: &Scenario) -> Result<Cell, CellError> {
    cell_on(scenario, &scenario.grid())
}

/// Per joint: the running maximum of r and the last sample outside the settling band.
#[derive(Clone, Copy)]
pub(super) struct JointTrack {
    pub(super) step: f64,
    response: Response,
    pub(super) r_max: f64,
    last_out: Option<usize>,
}

impl JointTrack {
    /// The tracks of `scenario`'s two joints, nothing seen yet.
    pub(super) fn of(scenario: &Scenario) -> [JointTrack; 2] {
        [0, 1].map(|i| {
            let step = scenario.target[i] - scenario.q0[i];
            JointTrack {
                step,
                response: Response::new(scenario.q0[i], step),
                r_max: f64::NEG_INFINITY,
                last_out: None,
            }
        })
    }

    /// Takes in grid sample `j`, where the joints are at `q` (rad).
    pub(super) fn see(tracks: &mut [JointTrack; 2], j: usize, q: [f64; 2]) {
        for (i, jt) in tracks.iter_mut().enumerate() {
            if jt.step != 0.0 {
                let r = jt.response.at(q[i]);
                if r > jt.r_max {
                    jt.r_max = r;
                }
                if (r - 1.0).abs() > metrics::SETTLING_BAND {
                    jt.last_out = Some(j);
                }
            }
        }
    }
}

/// The relative margin of [`crate::controller::Controller::force_bound`] over the computed
/// torques: each is a few roundings (≲ 1e-15 relative) from the exact value the bound bounds.
pub(super) const BOUND_MARGIN: f64 = 1e-9;

/// [`cell`] on a given output grid (`scenario.grid()` computed once per map).
///
/// # Errors
/// As [`cell`].
pub fn cell_on(scenario: &Scenario, grid: &[f64]) -> Result<Cell, CellError> {
    if crate::segments::needed(scenario) {
        return cell_piecewise(scenario, grid);
    }
    let system = ClosedLoop::new(scenario);
    let mode = scenario.mode;
    let target = scenario.target;
    let mut joints = JointTrack::of(scenario);
    let mut peak_torque = 0.0_f64;
    let mut flat = linkage::Crossings::default();
    let mut non_finite: Option<f64> = None;
    let x0 = [
        scenario.q0[0],
        scenario.q0[1],
        scenario.qdot0[0],
        scenario.qdot0[1],
    ];
    let floor = EnergyFloor::new(&system, &scenario.options());
    let stats = integrate_while(&system, x0, grid, &scenario.options(), |j, t, x| {
        let e = [target[0] - x[0], target[1] - x[1]];
        let qdot = [x[2], x[3]];
        // A sample whose torques cannot raise the peak so far skips the law's exponentials: a
        // bound (with a margin far above the rounding of u and τ) below the peak leaves the
        // peak, and the cell, bit for bit what the exact torques give (the bound is finite, so
        // are they).
        let below_peak = system.controller.force_bound(e, qdot).is_some_and(|bound| {
            (bound + floor.gravity_bound) * (1.0 + BOUND_MARGIN) < peak_torque
        });
        if !below_peak {
            let (u, _, _) = system.forces([x[0], x[1]], qdot);
            for tau in mode.motor_torques(u) {
                if !tau.is_finite() && non_finite.is_none() {
                    non_finite = Some(t);
                }
                peak_torque = peak_torque.max(tau.abs());
            }
        }
        flat.push(floor.geometry.det_j_sign([x[0], x[1]]));
        JointTrack::see(&mut joints, j, [x[0], x[1]]);
        // Go on unless the cell is final (looked at every few samples: a cosine each time).
        j % FINAL_EVERY != 0 || non_finite.is_some() || !floor.final_at(x, &joints, peak_torque)
    })
    .map_err(CellError::Numerical)?;
    if let Some(t) = non_finite {
        return Err(CellError::NonFinite { t });
    }
    let extra = flat.count as i64 - path_crossings(scenario);
    Ok(reduce(&joints, grid, peak_torque, extra, stats))
}

/// How often (in samples) a cell looks whether it is final.
pub(super) const FINAL_EVERY: usize = 8;

/// The factor on V of the bounds of [`EnergyFloor::final_at`]: V never increases along the
/// exact solution; along the integrated one it may by the integration's error, far below this.
pub(super) const V_MARGIN: f64 = 1.25;

/// What [`EnergyFloor::final_at`] needs of a closed loop: its gains and target, and the least
/// eigenvalue of M(q) over all q.
struct EnergyFloor<'a> {
    system: &'a ClosedLoop,
    /// min over q of λ_min(M) (kg·m²): the SEPA's (a + b)/2 − √(((a − b)/2)² + c²), at
    /// |cos d| = 1 ([`crate::robot::Robot::least_inertia`]).
    m_min: f64,
    /// The largest |G_1| + |G_2| the compensated law adds (N·m; 0 for the SEPA): with the
    /// law's bound, the most a motor torque can be.
    gravity_bound: f64,
    /// Whether V is a Lyapunov function of the run: not for an arm whose gravity is left
    /// uncompensated (its equilibrium is off target, and V may rise).
    applies: bool,
    geometry: linkage::Geometry,
    /// Per joint, the least bound on |e_i| that counts (rad). The arm's is the integrator's
    /// tolerance on q_i, atol + rtol·|q_d,i|: below it V's decrease is the integration's error
    /// (an NPD cell 5e-12 rad from its target overshot further after a bound this small). The
    /// SEPA's is 0: its cells stopped on smaller bounds equal the whole runs over every map of
    /// tests/sweep.rs.
    tolerance: [f64; 2],
}

impl<'a> EnergyFloor<'a> {
    fn new(system: &'a ClosedLoop, options: &crate::integrator::Options) -> Self {
        let robot = &system.robot;
        let tolerance = match robot.mode {
            Mode::Arm => system.target.map(|q| options.atol + options.rtol * q.abs()),
            _ => [0.0; 2],
        };
        EnergyFloor {
            system,
            m_min: robot.least_inertia(),
            gravity_bound: if system.compensate {
                robot.gravity_bound()
            } else {
                0.0
            },
            applies: system.compensate || robot.is_weightless(),
            geometry: linkage::Geometry::of(robot),
            tolerance,
        }
    }

    /// Whether no sample after state `x` can change the cell (see the module doc): with
    /// V ≤ 1.25·V(x) from here on, every stepped joint stays settled and below its running
    /// maximum of r, no motor torque reaches `peak_torque`, and d = q2 − q1 crosses no multiple
    /// of π. Only for PD and NPD (the laws of this path).
    fn final_at(&self, x: &[f64; 4], joints: &[JointTrack; 2], peak_torque: f64) -> bool {
        let system = self.system;
        let c = &system.controller;
        let (kp, kv) = (c.params[KP], c.params[KV]);
        if !self.applies {
            return false;
        }
        let v = V_MARGIN * system.lyapunov([x[0], x[1]], [x[2], x[3]]);
        if !(v.is_finite() && self.m_min > 0.0) {
            return false;
        }
        let e_max = [0, 1].map(|i| (2.0 * v / kp[i]).sqrt());
        if e_max.iter().zip(self.tolerance).any(|(e, tol)| *e < tol) {
            return false;
        }
        if !settled_within(e_max, joints, system.target, &self.geometry) {
            return false;
        }
        // |q̇_i| ≤ |q̇|₂ ≤ √(2V/λ_min(M)), and the law bounds Ω_i there (Controller::omega_bound:
        // 1 + e^(k_i·|q̇_i|) for NPD, as ψ_i ≥ −|q̇_i|; ∞, never final, far from rest).
        let qdot_max = (2.0 * v / self.m_min).sqrt();
        let force = |i: usize| {
            let omega = c.omega_bound(i, qdot_max);
            kp[i] * e_max[i] + kv[i] * omega * qdot_max
        };
        // No motor torque exceeds |u1| + |u2| (Controller::force_bound), plus G when compensated.
        let bound = (force(0) + force(1) + self.gravity_bound) * (1.0 + BOUND_MARGIN);
        !(bound.is_nan() || bound >= peak_torque)
    }
}

/// Whether errors within `e_max` (rad, per joint) of `target` leave every stepped joint's
/// |r − 1| inside the settling band and r at or below its running maximum, and keep the shape
/// angle off every multiple of π (the SEPA's d = d_target − e2 + e1 stays within
/// e_max[0] + e_max[1] of d_target; the arm's q2 within e_max[1] of its target).
pub(super) fn settled_within(
    e_max: [f64; 2],
    joints: &[JointTrack; 2],
    target: [f64; 2],
    geometry: &linkage::Geometry,
) -> bool {
    for (jt, e) in joints.iter().zip(e_max) {
        if jt.step != 0.0 {
            let spread = e / jt.step.abs(); // |r − 1| ≤ spread from here on
            if !(spread < metrics::SETTLING_BAND && 1.0 + spread <= jt.r_max) {
                return false;
            }
        }
    }
    let d = geometry.shape(target);
    let spread = match geometry {
        linkage::Geometry::Sepa { .. } => e_max[0] + e_max[1],
        linkage::Geometry::Arm { .. } => e_max[1],
    };
    let (lo, hi) = ((d - spread) / PI, (d + spread) / PI);
    lo.floor() == hi.floor() && lo - lo.floor() > 1e-6 && hi.ceil() - hi > 1e-6
}

/// The flat configurations the straight path from q0 to the target needs
/// ([`linkage::Geometry::path_crossings`]).
pub(super) fn path_crossings(scenario: &Scenario) -> i64 {
    let geometry = linkage::Geometry::of(&scenario.robot());
    geometry.path_crossings(scenario.q0, scenario.target) as i64
}

/// A cell's numbers from its joints' tracks, its peak torque and its extra crossings.
pub(super) fn reduce(
    joints: &[JointTrack; 2],
    grid: &[f64],
    peak_torque: f64,
    extra_crossings: i64,
    stats: Stats,
) -> Cell {
    let mut overshoot_pct = 0.0_f64;
    let mut settling_time = Some(grid[0]);
    for jt in joints.iter().filter(|jt| jt.step != 0.0) {
        overshoot_pct = overshoot_pct.max(metrics::overshoot_pct(jt.r_max));
        let settled = metrics::settling_time(grid, jt.last_out);
        settling_time = match (settling_time, settled) {
            (Some(a), Some(b)) => Some(a.max(b)),
            _ => None,
        };
    }
    Cell {
        overshoot_pct,
        settling_time,
        peak_torque,
        extra_crossings,
        stats,
    }
}

/// [`cell_on`] for the laws and inputs of [`crate::segments`]: the same reductions of the same
/// samples, through the piecewise integration (u from [`crate::controller::Controller::force_at`]
/// with PID's z and Armstrong's s = |e| > eSwitch; under SPEC §12 the law sees the encoder's q
/// and its torques are clipped). A sampled law's cell is [`super::sampled_cell`]'s.
fn cell_piecewise(scenario: &Scenario, grid: &[f64]) -> Result<Cell, CellError> {
    if let Some(rate) = scenario.control_rate {
        return super::sampled_cell::cell_sampled(scenario, grid, rate);
    }
    let c = scenario.controller();
    let mode = scenario.mode;
    let robot = scenario.robot();
    let geometry = linkage::Geometry::of(&robot);
    let (compensate, limit) = (scenario.compensates(), scenario.motor_limits());
    let mut joints = JointTrack::of(scenario);
    let mut peak_torque = 0.0_f64;
    let mut flat = linkage::Crossings::default();
    let mut non_finite: Option<f64> = None;
    let (stats, _) = crate::segments::integrate_scenario(scenario, grid, |j, t, s| {
        let q_d = scenario.reference_at(t);
        let q_m = [0, 1].map(|i| match scenario.encoder {
            Some(n) => crate::realtime::quantise(s.q[i], n),
            None => s.q[i],
        });
        let mut u = [0, 1].map(|i| {
            let e = q_d[i] - q_m[i];
            let joint = c.joint_at(i, e, s.z[i]);
            c.force_at(i, e, s.qdot[i], joint)
        });
        if compensate {
            let g = robot.gravity(q_m);
            u = [u[0] + g[0], u[1] + g[1]];
        }
        let tau = match limit {
            Some(limit) => crate::realtime::clip(mode, limit, u).1,
            None => mode.motor_torques(u),
        };
        for tau in tau {
            if !tau.is_finite() && non_finite.is_none() {
                non_finite = Some(t);
            }
            peak_torque = peak_torque.max(tau.abs());
        }
        flat.push(geometry.det_j_sign(s.q));
        JointTrack::see(&mut joints, j, s.q);
    })
    .map_err(CellError::Numerical)?;
    if let Some(t) = non_finite {
        return Err(CellError::NonFinite { t });
    }
    let extra = flat.count as i64 - path_crossings(scenario);
    Ok(reduce(&joints, grid, peak_torque, extra, stats))
}
