//! One cell of the uniformity map by the lean path: a run reduced on the fly to its worst
//! overshoot, settling time, peak torque and extra crossings, without storing its series.

use super::*;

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
struct JointTrack {
    step: f64,
    response: Response,
    r_max: f64,
    last_out: Option<usize>,
}

/// The relative margin of [`crate::controller::Controller::force_bound`] over the computed
/// torques: each is a few roundings (≲ 1e-15 relative) from the exact value the bound bounds.
const BOUND_MARGIN: f64 = 1e-9;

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
    let mut joints = [0, 1].map(|i| JointTrack {
        step: target[i] - scenario.q0[i],
        response: Response::new(scenario.q0[i], target[i] - scenario.q0[i]),
        r_max: f64::NEG_INFINITY,
        last_out: None,
    });
    let mut peak_torque = 0.0_f64;
    let mut flat = linkage::Crossings::default();
    let mut non_finite: Option<f64> = None;
    let x0 = [
        scenario.q0[0],
        scenario.q0[1],
        scenario.qdot0[0],
        scenario.qdot0[1],
    ];
    let stats = integrate(&system, x0, grid, &scenario.options(), |j, t, x| {
        let e = [target[0] - x[0], target[1] - x[1]];
        let qdot = [x[2], x[3]];
        // A sample whose torques cannot raise the peak so far skips the law's exponentials: a
        // bound (with a margin far above the rounding of u and τ) below the peak leaves the
        // peak, and the cell, bit for bit what the exact torques give (the bound is finite, so
        // are they).
        let below_peak = system
            .controller
            .force_bound(e, qdot)
            .is_some_and(|bound| bound * (1.0 + BOUND_MARGIN) < peak_torque);
        if !below_peak {
            let (u, _) = system.controller.evaluate(e, qdot);
            for tau in mode.motor_torques(u) {
                if !tau.is_finite() && non_finite.is_none() {
                    non_finite = Some(t);
                }
                peak_torque = peak_torque.max(tau.abs());
            }
        }
        flat.push(linkage::det_j_sign([x[0], x[1]]));
        for (i, jt) in joints.iter_mut().enumerate() {
            if jt.step != 0.0 {
                let r = jt.response.at(x[i]);
                if r > jt.r_max {
                    jt.r_max = r;
                }
                if (r - 1.0).abs() > metrics::SETTLING_BAND {
                    jt.last_out = Some(j);
                }
            }
        }
    })
    .map_err(CellError::Numerical)?;
    if let Some(t) = non_finite {
        return Err(CellError::NonFinite { t });
    }
    let extra = flat.count as i64 - path_crossings(scenario);
    Ok(reduce(&joints, grid, peak_torque, extra, stats))
}

/// The flat configurations the straight path from q0 to the target needs
/// ([`linkage::path_crossings`]).
fn path_crossings(scenario: &Scenario) -> i64 {
    let (q0, target) = (scenario.q0, scenario.target);
    linkage::path_crossings(q0[1] - q0[0], target[1] - target[0]) as i64
}

/// A cell's numbers from its joints' tracks, its peak torque and its extra crossings.
fn reduce(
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
/// with PID's z and Armstrong's s = |e| > eSwitch; under SPEC §12 the law sees the encoder's q,
/// its torques are clipped, and a sampled law's peak is over its held torques).
fn cell_piecewise(scenario: &Scenario, grid: &[f64]) -> Result<Cell, CellError> {
    let c = scenario.controller();
    let mode = scenario.mode;
    let mut joints = [0, 1].map(|i| JointTrack {
        step: scenario.target[i] - scenario.q0[i],
        response: Response::new(scenario.q0[i], scenario.target[i] - scenario.q0[i]),
        r_max: f64::NEG_INFINITY,
        last_out: None,
    });
    let mut peak_torque = 0.0_f64;
    let mut flat = linkage::Crossings::default();
    let mut non_finite: Option<f64> = None;
    let sampled = scenario.control_rate.is_some();
    let (stats, _, hold) = crate::segments::integrate_with_hold(scenario, grid, true, |j, t, s| {
        let q_d = scenario.reference_at(t);
        let u = [0, 1].map(|i| {
            let q = match scenario.encoder {
                Some(n) => crate::realtime::quantise(s.q[i], n),
                None => s.q[i],
            };
            let e = q_d[i] - q;
            let joint = c.joint_at(i, e, s.z[i]);
            c.force_at(i, e, s.qdot[i], joint)
        });
        let tau = match scenario.torque_limit {
            Some(limit) => crate::realtime::clip(mode, limit, u).1,
            None => mode.motor_torques(u),
        };
        // A sampled law's torques are the held ones, taken from the hold below.
        for tau in tau.into_iter().filter(|_| !sampled) {
            if !tau.is_finite() && non_finite.is_none() {
                non_finite = Some(t);
            }
            peak_torque = peak_torque.max(tau.abs());
        }
        flat.push(linkage::det_j_sign(s.q));
        for (i, jt) in joints.iter_mut().enumerate() {
            if jt.step != 0.0 {
                let r = jt.response.at(s.q[i]);
                if r > jt.r_max {
                    jt.r_max = r;
                }
                if (r - 1.0).abs() > metrics::SETTLING_BAND {
                    jt.last_out = Some(j);
                }
            }
        }
    })
    .map_err(CellError::Numerical)?;
    // Sampled (SPEC §12): the peak over every held torque (each is held on a grid sample or
    // between two).
    for tau in hold.iter().flat_map(|h| h.tau.iter().flatten()) {
        if !tau.is_finite() && non_finite.is_none() {
            non_finite = Some(0.0);
        }
        peak_torque = peak_torque.max(tau.abs());
    }
    if let Some(t) = non_finite {
        return Err(CellError::NonFinite { t });
    }
    let extra = flat.count as i64 - path_crossings(scenario);
    Ok(reduce(&joints, grid, peak_torque, extra, stats))
}
