//! A map cell under a sampled law (SPEC §12), and where it can stop before tEnd.
//!
//! The cell's numbers are [`super::cell_on`]'s reductions of the grid samples; its peak torque
//! is over the held motor torques (each is held on a grid sample or between two).
//!
//! # When a sampled cell is final
//! The continuous cell stops once V = ½ q̇ᵀMq̇ + ½ eᵀKp e, which never increases, bounds every
//! later sample inside its numbers ([`super::cell`]'s module doc). Under a hold, a delay and a
//! limit V can increase: the torque applied at t is not the law at x(t). What still holds, for
//! PD and NPD (Ω ≥ 1) on a step without load or disturbance, **without an encoder**:
//!
//! 1. V̇ = q̇ᵀ(u − Kp e) − q̇ᵀBq̇ (h is Coriolis: ½Ṁ − C skew). Write the applied u = u*(x(t)) + δ,
//!    u* the continuous law; then V̇ = −q̇ᵀ(ΩKv + B)q̇ + q̇ᵀδ ≤ −kv|q̇|² + |q̇||δ| ≤ |δ|²/(4kv),
//!    kv = min_i Kv_i > 0.
//! 2. A torque applied at t was computed from the state at most w = (delay + 1)/rate earlier.
//!    While V ≤ V*, |q̇_i| ≤ Q = √(2V*/λmin(M)), |e_i| ≤ E_i = √(2V*/Kp_i), |q̈|₂ ≤ A =
//!    (|u|₂ + c·Q² + b·Q)/λmin(M) (|h|₂ ≤ c|q̇|₂², friction b = max B_ii), so the state moves
//!    by at most w·Q in q and w·A in q̇ over w, and |δ_i| ≤ w·(Le_i·Q + Lv_i·A) = δL_i with the
//!    law's Lipschitz constants: PD Le = Kp, Lv = Kv; NPD (X = e^(kQ) ≥ e^(−kψ)) Le = Kp +
//!    Kv·Q·k·λ·X, Lv = Kv·(1 + X + Q·k·X).
//! 3. The torques already decided at t0 (the one held, those waiting out the delay: at most w
//!    of time) are known numbers U_j: on that window |δ| ≤ max_j |U_j − u*(x(t0))|₂ + |δL|₂.
//! 4. So while V ≤ V* on [t0, t], V(t) ≤ V(t0) + w·(δ_pipe + |δL|₂)²/(4kv) + (tEnd − t0)·
//!    |δL|₂²/(4kv). If that bound, with V(t0) taken as 1.25·V(t0) for the integration's error,
//!    is below V*, V never reaches V* before tEnd (at the first time it did, the bound would
//!    hold up to it, a contradiction): V ≤ V* to the end. V* starts at 1.25² V(t0) and is
//!    raised a few times towards the bound until it holds or the cell is not final.
//! 5. Within V ≤ V*: a future torque is the law of a state with V ≤ V*, |u_i| ≤ Kp_i·E_i +
//!    Kv_i·(1 + X_i)·Q, no motor above |u1| + |u2|; if that is below every motor's limit no clip
//!    acts (step 2 assumed the law applied as computed) and if below the peak held so far, and
//!    the waiting torques at most that peak, the peak is final. The errors within E_i settle the
//!    stepped joints, keep r below its running maximum and d off every multiple of π, as for the
//!    continuous cell ([`super::cell::settled_within`]).
//!
//! An encoder breaks step 2: the measured q is off by up to half a count and the velocity
//! estimate (a filtered backward difference) by up to α·Δ·rate (Δ = 2π/counts), which does not
//! vanish at rest — 0.36 rad/s at 4096 counts, 500 Hz and a 50 Hz filter — so δ does not shrink
//! with V and the bound grows with the horizon instead of closing. A cell with an encoder (or
//! another law, PID's integral, an input of SPEC §11) runs to tEnd.
//!
//! A stopped cell has the whole run's numbers bit for bit: the run is the same up to the stop,
//! and nothing after it could change them (tests/sweep_sampled.rs compares it with the run to
//! tEnd); only its `stats` are smaller.

use super::cell::{
    path_crossings, reduce, settled_within, JointTrack, BOUND_MARGIN, FINAL_EVERY, V_MARGIN,
};
use super::*;
use crate::controller::{npd, KP, KV};
use crate::realtime::SampledLaw;
use crate::sampled::{run_sampled, Queue, RunOptions};
use crate::segments::State;

/// [`super::cell_on`] for a sampled scenario, its `controlRate` `rate` (Hz).
///
/// # Errors
/// As [`super::cell`].
pub(super) fn cell_sampled(
    scenario: &Scenario,
    grid: &[f64],
    rate: f64,
) -> Result<Cell, CellError> {
    let mut joints = JointTrack::of(scenario);
    let mut flat = linkage::Crossings::default();
    let geometry = linkage::Geometry::of(&scenario.robot());
    let floor = HoldFloor::new(scenario, rate);
    let observe = |j: usize, t: f64, s: &State, queue: &Queue| {
        flat.push(geometry.det_j_sign(s.q));
        JointTrack::see(&mut joints, j, s.q);
        j % FINAL_EVERY != 0
            || !floor
                .as_ref()
                .is_some_and(|f| f.final_at(t, s, queue, &joints))
    };
    let (q0, v0) = (scenario.q0, scenario.qdot0);
    let run = RunOptions { record_hold: false };
    let mut law = SampledLaw::new(scenario, rate, true);
    let r = if scenario.controller.has_integral() {
        let x0 = [q0[0], q0[1], v0[0], v0[1], 0.0, 0.0];
        run_sampled::<6, _>(scenario, grid, x0, rate, &mut law, run, observe)
    } else {
        let x0 = [q0[0], q0[1], v0[0], v0[1]];
        run_sampled::<4, _>(scenario, grid, x0, rate, &mut law, run, observe)
    }
    .map_err(CellError::Numerical)?;
    if let Some(t) = r.non_finite {
        return Err(CellError::NonFinite { t });
    }
    let extra = flat.count as i64 - path_crossings(scenario);
    Ok(reduce(&joints, grid, r.peak, extra, r.stats))
}

/// What the bound of the module doc needs of a sampled cell.
struct HoldFloor {
    /// The continuous loop of the same law and target (its V and u*).
    system: ClosedLoop,
    /// min over d of λ_min(M) (kg·m²).
    m_min: f64,
    /// The SEPA's coupling c: |h|₂ ≤ c·|q̇|₂² (kg·m²).
    coupling: f64,
    /// w = (delay + 1)/rate (s).
    window: f64,
    /// The largest viscous friction coefficient (N·m·s/rad).
    friction: f64,
    /// The smallest motor limit (N·m), ∞ without a limit.
    limit: f64,
    t_end: f64,
    geometry: linkage::Geometry,
}

/// How many times V* is raised towards the bound before a cell is called not final.
const RAISES: usize = 6;

impl HoldFloor {
    /// The floor of `scenario` at `rate`, or `None` where the module doc's bound does not hold.
    fn new(scenario: &Scenario, rate: f64) -> Option<Self> {
        // The SEPA's model only: the arm's h and G are bounded otherwise (not written here).
        let robot = scenario.robot();
        let crate::robot::Model::Sepa(sepa) = robot.model else {
            return None;
        };
        let applies = matches!(scenario.controller, Law::Npd | Law::Pd)
            && scenario.encoder.is_none()
            && !scenario.has_inputs()
            && scenario.params[KV].iter().all(|&kv| kv > 0.0);
        if !applies {
            return None;
        }
        Some(HoldFloor {
            system: ClosedLoop::new(scenario),
            m_min: robot.least_inertia(),
            coupling: sepa.coupling,
            window: (f64::from(scenario.delay) + 1.0) / rate,
            friction: scenario.friction[0].max(scenario.friction[1]),
            limit: scenario.torque_limit.as_ref().map_or(f64::INFINITY, |l| {
                l.iter().fold(f64::INFINITY, |m, &v| m.min(v))
            }),
            t_end: scenario.t_end,
            geometry: linkage::Geometry::of(&robot),
        })
    }

    /// Whether no grid sample after `t0` (state `s`, the torques decided in `queue`) can change
    /// the cell: the module doc's steps 1–5.
    fn final_at(&self, t0: f64, s: &State, queue: &Queue, joints: &[JointTrack; 2]) -> bool {
        if queue.zeros_first || self.m_min <= 0.0 {
            return false;
        }
        let system = &self.system;
        let c = &system.controller;
        let (kp, kv) = (c.params[KP], c.params[KV]);
        // V(t0) with the margin for the integration's error.
        let v0 = V_MARGIN * system.lyapunov(s.q, s.qdot);
        if !v0.is_finite() {
            return false;
        }
        // u* at t0, the torques decided, how far they are from it.
        let e = [0, 1].map(|i| system.target[i] - s.q[i]);
        let u0 = [0, 1].map(|i| c.force(i, e[i], s.qdot[i], c.omega_at(i, e[i], s.qdot[i])));
        let decided = std::iter::once(queue.held).chain(queue.waiting.iter().map(|w| w.0));
        let (mut delta_pipe, mut u_pipe) = (0.0_f64, [0.0_f64; 2]);
        for u in decided {
            delta_pipe = delta_pipe.max(((u[0] - u0[0]).powi(2) + (u[1] - u0[1]).powi(2)).sqrt());
            u_pipe = [0, 1].map(|i| u_pipe[i].max(u[i].abs()));
        }
        let waiting_within = queue
            .waiting
            .iter()
            .flat_map(|w| w.1)
            .all(|tau| tau.abs() <= queue.peak);
        if !(delta_pipe.is_finite() && waiting_within) {
            return false;
        }
        let kv_min = kv[0].min(kv[1]);
        let horizon = (self.t_end - t0).max(0.0);
        let mut v_star = V_MARGIN * v0;
        for _ in 0..RAISES {
            let Some((u_law, delta_l)) = self.bounds(v_star, u_pipe) else {
                return false;
            };
            let w = self.window;
            let growth =
                (w * (delta_pipe + delta_l).powi(2) + horizon * delta_l * delta_l) / (4.0 * kv_min);
            let reach = v0 + growth;
            if !reach.is_finite() {
                return false;
            }
            if reach < v_star {
                // No clip acts, and no torque to come reaches the peak held so far.
                let motors = (u_law[0] + u_law[1]) * (1.0 + BOUND_MARGIN);
                let e_max = [0, 1].map(|i| (2.0 * v_star / kp[i]).sqrt());
                return motors < self.limit
                    && motors < queue.peak
                    && settled_within(e_max, joints, system.target, &self.geometry);
            }
            v_star = 1.5 * reach;
        }
        false
    }

    /// Within V ≤ `v_star`: the bound on each joint's law torque |u_i| (N·m) and |δL|₂ (N·m) of
    /// the module doc's step 2, with `u_pipe` the largest decided |u_i|; `None` where NPD's Ω
    /// bound overflows (far from rest).
    fn bounds(&self, v_star: f64, u_pipe: [f64; 2]) -> Option<([f64; 2], f64)> {
        let c = &self.system.controller;
        let p = &c.params;
        let (kp, kv, k, lambda) = (p[KP], p[KV], p[npd::K], p[npd::LAMBDA]);
        let q = (2.0 * v_star / self.m_min).sqrt();
        let e_max = [0, 1].map(|i| (2.0 * v_star / kp[i]).sqrt());
        // X_i ≥ e^(−k_i ψ_i) (ψ ≥ −|q̇|); 0 for PD, whose Ω is 1.
        let mut x = [0.0; 2];
        if c.law == Law::Npd {
            if k.iter().any(|&k| k * q > 50.0) {
                return None;
            }
            x = k.map(|k| crate::exp::exp(k * q));
        }
        let u_law = [0, 1].map(|i| kp[i] * e_max[i] + kv[i] * (1.0 + x[i]) * q);
        let u = [0, 1].map(|i| u_law[i].max(u_pipe[i]));
        let accel =
            ((u[0] * u[0] + u[1] * u[1]).sqrt() + self.coupling * q * q + self.friction * q)
                / self.m_min;
        let delta = [0, 1].map(|i| {
            let le = kp[i] + kv[i] * q * k[i] * lambda[i] * x[i];
            let lv = kv[i] * (1.0 + x[i] + q * k[i] * x[i]);
            self.window * (le * q + lv * accel)
        });
        Some((u_law, (delta[0] * delta[0] + delta[1] * delta[1]).sqrt()))
    }
}
