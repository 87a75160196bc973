//! A sampled law's run (SPEC §12): the law evaluated at every control instant t_k = k/rate from
//! the measurement there, its clipped torque held `delay` periods later (zero before the first
//! arrives), and the plant integrated from instant to instant — and across the jumps of SPEC §11
//! in between — by [`crate::integrator::integrate_held`], which carries its step size and error
//! history across the instants instead of starting afresh at each.
//!
//! State x = (q1, q2, q̇1, q̇2) and, for PID, (z1, z2), held between instants (z changes only at
//! an instant: z_k = z_k−1 + T·e_k). Angles in rad, velocities in rad/s, torques in N·m, times
//! in s; e = q_d − q.

use crate::integrator::{integrate_held, Carry, IntegrationError, Stats, System};
use crate::realtime::{self, SampledLaw};
use crate::robot::MOTORS_MAX;
use crate::scenario::Scenario;
use crate::segments::{segments, state_of, Hold, Plant, State};

/// What an observer of a sampled run sees at a grid sample besides the state: the torques
/// already decided for the periods to come.
#[derive(Debug, Clone, Copy)]
pub struct Queue<'a> {
    /// The index k of the period [t_k, t_k+1) the sample is in.
    pub k: usize,
    /// The u held on it (N·m).
    pub held: [f64; 2],
    /// The (u, motor torques) computed at t_k+1−d … t_k and waiting out the delay: applied from
    /// t_k+1 on, one period each, in order. With k + 1 < d the first d − k − 1 periods to come
    /// hold zero before them ([`Queue::zeros_first`]).
    pub waiting: &'a [([f64; 2], [f64; MOTORS_MAX])],
    /// Whether zero torques are still to be held before `waiting` (the first torque has not
    /// arrived by t_k+1).
    pub zeros_first: bool,
    /// The largest |τ| of any motor held so far, t_0 … t_k (N·m).
    pub peak: f64,
}

/// What a sampled run keeps besides what its observer sees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOptions {
    /// Whether the run records its [`Hold`] (a map cell needs only the peak).
    pub record_hold: bool,
}

/// What a sampled run returns besides what its observer saw.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledRun {
    /// Integrator work.
    pub stats: Stats,
    /// The state at each segment's start (of those reached).
    pub starts: Vec<State>,
    /// The hold of the instants reached (empty unless [`RunOptions::record_hold`]).
    pub hold: Hold,
    /// The largest |τ| of any motor held at the instants reached (N·m).
    pub peak: f64,
    /// The first instant whose held motor torques are not all finite (s), if any.
    pub non_finite: Option<f64>,
}

/// Integrates the sampled `scenario` over `grid` (increasing from 0 to tEnd) under `law` (its
/// decision at each instant), calling `sample(j, t_j, state, queue)` once per grid point in
/// order until it returns false, where the run stops.
///
/// # Errors
/// What the integrator reports.
pub fn run_sampled<const N: usize, F>(
    scenario: &Scenario,
    grid: &[f64],
    x0: [f64; N],
    rate: f64,
    law: &mut SampledLaw,
    run: RunOptions,
    mut sample: F,
) -> Result<SampledRun, IntegrationError>
where
    Plant: System<N>,
    F: FnMut(usize, f64, &State, &Queue) -> bool,
{
    let mut stats = Stats::default();
    let options = scenario.options();
    let mut plant = Plant::new(scenario);
    // The sampled law does its own measuring and clipping; the plant only holds.
    (plant.limit, plant.encoder) = (None, None);
    let (t_end, delay) = (scenario.t_end, scenario.delay as usize);
    let inputs = scenario.has_inputs();
    let segs = segments(scenario);
    // The instants, as realtime::instants gives them, and the jumps between them: the cuts,
    // instants first on a tie, each time once.
    let count = realtime::instants_count(rate, t_end);
    let jumps: Vec<f64> = segs.iter().skip(1).map(|seg| seg.start).collect();

    // The torques computed at the instants base, base + 1, …: only the last delay + 1 are
    // ever read, so the older ones are dropped now and then.
    let mut computed: Vec<([f64; 2], [f64; MOTORS_MAX])> =
        Vec::with_capacity(KEEP_EXTRA + delay + 1);
    let mut base = 0usize;
    let capacity = if run.record_hold { count } else { 0 };
    let mut hold = Hold {
        instants: Vec::with_capacity(capacity),
        u: Vec::with_capacity(capacity),
        tau: Vec::with_capacity(capacity),
    };
    let mut peak = 0.0_f64;
    let mut non_finite: Option<f64> = None;
    let mut next = 0;
    let mut starts = Vec::with_capacity(segs.len());
    let mut x = x0;
    let mut carry = Carry::default();
    let mut u_held = [0.0; 2];
    let first = Queue {
        k: 0,
        held: u_held,
        waiting: &[],
        zeros_first: delay > 0,
        peak,
    };
    let done = |stats, starts, hold, peak, non_finite| SampledRun {
        stats,
        starts,
        hold,
        peak,
        non_finite,
    };
    if !sample(next, grid[0], &state_of(&x0), &first) {
        return Ok(done(stats, starts, hold, peak, non_finite));
    }
    next += 1;
    let (mut k, mut jump) = (0usize, 0usize);
    loop {
        // The next cut: instant k, or the next jump if it comes first.
        let t_instant = (k < count).then(|| k as f64 / rate);
        let (t, instant) = match (t_instant, jumps.get(jump)) {
            (Some(ti), Some(&tj)) if tj < ti => (tj, false),
            (Some(ti), Some(&tj)) => {
                if tj == ti {
                    jump += 1;
                }
                (ti, true)
            }
            (Some(ti), None) => (ti, true),
            (None, Some(&tj)) => (tj, false),
            (None, None) => break,
        };
        if !instant {
            jump += 1;
        }
        if inputs {
            plant.target = scenario.reference_at(t);
            plant.force = scenario.external_force_at(t);
        }
        if instant {
            let d = law.decide(t, [x[0], x[1]], [x[2], x[3]], plant.target);
            if computed.len() == KEEP_EXTRA + delay + 1 {
                computed.drain(..KEEP_EXTRA);
                base += KEEP_EXTRA;
            }
            computed.push((d.u, d.tau));
            let (held, tau_held) = match k.checked_sub(delay) {
                Some(from) => computed[from - base],
                None => ([0.0; 2], [0.0; 3]),
            };
            for m in tau_held {
                if !m.is_finite() && non_finite.is_none() {
                    non_finite = Some(t);
                }
                peak = peak.max(m.abs());
            }
            if run.record_hold {
                hold.instants.push(t);
                hold.u.push(held);
                hold.tau.push(tau_held);
            }
            u_held = held;
            plant.held = Some(held);
            if N >= 6 {
                [x[4], x[5]] = law.z();
            }
            k += 1;
        }
        if starts.len() < segs.len() && segs[starts.len()].start <= t {
            starts.push(state_of(&x));
        }
        let end = match (k < count, jumps.get(jump)) {
            (true, Some(&tj)) => tj.min(k as f64 / rate),
            (true, None) => k as f64 / rate,
            (false, Some(&tj)) => tj,
            (false, None) => t_end,
        };
        // The period the samples are in is the last instant's, k − 1.
        let queue = Queue {
            k: k.saturating_sub(1),
            held: u_held,
            waiting: waiting(&computed, base, k, delay),
            zeros_first: k < delay,
            peak,
        };
        let mut go = true;
        let stop = integrate_held(
            &plant,
            t,
            x,
            end,
            &grid[next..],
            &options,
            &mut stats,
            &mut carry,
            |t, x| {
                go = sample(next, t, &state_of(x), &queue);
                next += 1;
                go
            },
        )?;
        if !go {
            return Ok(done(stats, starts, hold, peak, non_finite));
        }
        x = stop.x;
    }
    // Every grid point is ≤ tEnd, the last cut's end; a rounding tie is delivered here.
    while next < grid.len() {
        let queue = Queue {
            k: k.saturating_sub(1),
            held: u_held,
            waiting: waiting(&computed, base, k, delay),
            zeros_first: k < delay,
            peak,
        };
        if !sample(next, grid[next], &state_of(&x), &queue) {
            break;
        }
        next += 1;
    }
    Ok(done(stats, starts, hold, peak, non_finite))
}

/// Torques kept in a run's list of computed ones beyond the delay + 1 it reads: the list is
/// cut by this many at a time.
const KEEP_EXTRA: usize = 64;

/// The torques computed at t_k+1−d … t_k (of `computed`, whose first is instant `base`), which
/// wait out the delay after instant k − 1 (`k` instants taken).
fn waiting(
    computed: &[([f64; 2], [f64; MOTORS_MAX])],
    base: usize,
    k: usize,
    delay: usize,
) -> &[([f64; 2], [f64; MOTORS_MAX])] {
    let from = (k + 1).saturating_sub(delay + 1).max(base) - base;
    &computed[from.min(computed.len())..]
}
