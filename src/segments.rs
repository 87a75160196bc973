//! Runs that are smooth only piecewise (SPEC §10–§11): any law, any reference, disturbances and
//! a load, integrated in segments the integrator never steps across.
//!
//! State x = (q1, q2, q̇1, q̇2) and, for PID, (z1, z2) with ż = e: four or six components, the
//! same [`crate::integrator`] generic over the size. Angles in rad, velocities in rad/s, forces
//! in N·m; e = q_d(t) − q.
//!
//! # Segments
//! The instants at which q_d or an external force jumps (the double pulse's edges, each pulse's
//! start and end inside (0, tEnd)) cut [0, tEnd] into segments. On each, q_d and the external
//! force (load plus the pulses acting) are constant, the closed loop is smooth, and the
//! integrator starts afresh at the segment's start from the state where the previous one ended
//! (q and q̇ are continuous across a force jump; so is z). Grid points are delivered by the
//! dense output of the segment that contains them, a point on a jump by the segment that ends
//! there (the state is continuous, so either side gives it); the sampled series are seamless.
//!
//! Armstrong's switch (a jump in u) and Seraji's clamp (a kink) are state-dependent: inside a
//! segment the switch is frozen and the integrator's switch functions |e_i| − threshold_i
//! locate every crossing on the dense output (bisection to ~2⁻⁶⁰ of a step,
//! [`integrate_segment`]); the integration restarts there with the switch flipped. (NPD's
//! and Lewis's |e| and |q̇| are kinks too, at e = 0 or q̇ = 0; they are left to the step control,
//! as the paper's NPD always was, and tests/laws.rs measures the convergence that gives.)
//!
//! # Caps (the work stays bounded)
//! - at most 3 reference jumps and 2·[`crate::scenario::DISTURBANCES_MAX`] = 40 force jumps, so
//!   ≤ 44 segments, each restart costing one starting step (2 right-hand sides);
//! - at most [`SWITCHES_MAX`] located switches per run;
//! - and [`crate::scenario::MAX_STEPS`] attempted steps over the whole run, all segments
//!   together.
//!
//! # What the derived series mean
//! `u` and the motor torques are the controller's force alone (what the motors produce); the
//! plant's input is u + load + the pulses acting. `lyapunov` is V = ½ q̇ᵀ M q̇ + ½ eᵀ Kp e with
//! the current e for every law: NPD's and PD's Lyapunov function (V̇ ≤ 0 for a constant q_d and
//! no external force), but not one for every law: Seraji's, Armstrong's and Lewis's laws and
//! PID have other energy functions, or none, and V may rise under them.

use crate::controller::{Controller, JointState, KP, KV};
use crate::integrator::{integrate_segment, IntegrationError, Stats, System};
use crate::realtime::{self, Decision, SampledLaw};
use crate::robot::Robot;
use crate::scenario::Scenario;
use serde::Serialize;

/// Largest number of located switches (Armstrong's) in one run.
pub const SWITCHES_MAX: usize = 10_000;

/// Band of recovery after a disturbance: |e_i| ≤ 0.01 rad (SPEC §11).
pub const DISTURBANCE_BAND: f64 = 0.01;
/// Band of recovery after a reference jump: |e_i| ≤ 2 % of the jump.
pub const REFERENCE_BAND: f64 = 0.02;

/// The closed loop on one segment: q_d and the external force constant, Armstrong's switch
/// frozen, and (SPEC §12) the torque limit, the encoder and, when sampled, the held force.
#[derive(Debug, Clone, Copy)]
pub struct Plant {
    /// The robot model.
    pub robot: Robot,
    /// Law, gains and parameters.
    pub controller: Controller,
    /// q_d on this segment (rad).
    pub target: [f64; 2],
    /// Load plus the pulses acting (N·m).
    pub force: [f64; 2],
    /// Armstrong's s per joint on this segment.
    pub switched: [bool; 2],
    /// Motor torque limits (N·m), continuous case: u is clipped through the motors.
    pub limit: Option<[f64; 3]>,
    /// Encoder counts per revolution, continuous case: the law sees the rounded q.
    pub encoder: Option<u32>,
    /// The held u (N·m) of a sampled law: the plant's input on the whole segment, z frozen.
    pub held: Option<[f64; 2]>,
    /// Whether PID's z takes the back-calculation term under a limit (always, but for the
    /// comparison of [`crate::simulation::simulate_without_anti_windup`]).
    pub anti_windup: bool,
}

impl Plant {
    /// A plant for `scenario` with q_d, the force and the switch still to set.
    pub fn new(scenario: &Scenario) -> Self {
        Plant {
            robot: scenario.robot(),
            controller: scenario.controller(),
            target: scenario.target,
            force: [0.0; 2],
            switched: [false; 2],
            limit: scenario.torque_limit,
            encoder: scenario.encoder,
            held: None,
            anti_windup: true,
        }
    }

    /// The error the law sees: q_d − q, q rounded to the encoder's counts if there is one.
    #[inline]
    fn measured_error(&self, x: &[f64]) -> [f64; 2] {
        match self.encoder {
            None => [self.target[0] - x[0], self.target[1] - x[1]],
            Some(n) => [0, 1].map(|i| self.target[i] - realtime::quantise(x[i], n)),
        }
    }

    /// Fills dx[..4] and returns ż (e, with the back-calculation term under a limit; 0 when
    /// held).
    #[inline]
    fn accelerate(&self, x: &[f64], z: [f64; 2], dx: &mut [f64]) -> [f64; 2] {
        let (q, qdot) = ([x[0], x[1]], [x[2], x[3]]);
        let (mut u, zdot) = match self.held {
            Some(held) => (held, [0.0; 2]),
            None => {
                let e = self.measured_error(x);
                let u = [0, 1].map(|i| {
                    let joint = JointState {
                        z: z[i],
                        switched: self.switched[i],
                    };
                    self.controller.force_at(i, e[i], qdot[i], joint)
                });
                match self.limit {
                    None => (u, e),
                    Some(limit) if self.anti_windup => {
                        let (applied, _) = realtime::clip(self.robot.mode, limit, u);
                        let (c, p) = (&self.controller, &self.controller.params);
                        let zdot = [0, 1].map(|i| {
                            e[i] + realtime::back_calculation(
                                p[KP][i],
                                p[KV][i],
                                c.integral_gain(i),
                                u[i],
                                applied[i],
                            )
                        });
                        (applied, zdot)
                    }
                    Some(limit) => (realtime::clip(self.robot.mode, limit, u).0, e),
                }
            }
        };
        // Added only when there is a force: u + 0 would turn a −0 force into +0.
        if self.force != [0.0; 2] {
            u[0] += self.force[0];
            u[1] += self.force[1];
        }
        let qddot = self.robot.acceleration(q, qdot, u);
        dx[..4].copy_from_slice(&[qdot[0], qdot[1], qddot[0], qddot[1]]);
        zdot
    }

    /// The switch functions g_i = |e_i| − threshold_i (Armstrong's eSwitch, Seraji's eMax), e
    /// as the law sees it.
    fn switch_functions(&self, x: &[f64]) -> [f64; 2] {
        let e = self.measured_error(x);
        [0, 1].map(|i| e[i].abs() - self.controller.threshold(i))
    }
}

impl System<4> for Plant {
    fn derivative(&self, _t: f64, x: &[f64; 4], dx: &mut [f64; 4]) {
        self.accelerate(x, [0.0; 2], dx);
    }
}

impl System<6> for Plant {
    fn derivative(&self, _t: f64, x: &[f64; 6], dx: &mut [f64; 6]) {
        let zdot = self.accelerate(x, [x[4], x[5]], dx);
        dx[4] = zdot[0];
        dx[5] = zdot[1];
    }
}

/// What jumped at an event.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum Jump {
    /// q_d (the double pulse's edges).
    Reference,
    /// A disturbance pulse started or ended.
    Disturbance,
}

/// One jump instant of SPEC §11 and the response on the segment after it.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Event {
    /// t_k (s).
    pub t: f64,
    /// What jumped there (both if both).
    pub what: Vec<Jump>,
    /// Per joint, the largest |e| on [t_k, t_k+1) (rad): over the state at t_k and the grid
    /// samples of the segment.
    pub peak_error: [f64; 2],
    /// Per joint, the time after t_k (s) from which |e| stays within the band to the end of the
    /// segment (2 % of the reference's jump for that joint, or 0.01 rad for a disturbance or a
    /// joint whose reference did not move), on the same samples; `None` if |e| is outside the
    /// band at the segment's last sample.
    pub recovery_time: [Option<f64>; 2],
}

/// A segment of the run: [start, end), with what jumped at `start` (nothing for the first).
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// Start (s).
    pub start: f64,
    /// End (s).
    pub end: f64,
    /// What jumped at `start`.
    pub what: Vec<Jump>,
}

/// The segments of `scenario` over [0, tEnd], in order.
pub fn segments(scenario: &Scenario) -> Vec<Segment> {
    let t_end = scenario.t_end;
    let mut cuts: Vec<(f64, Jump)> = scenario
        .reference
        .jumps()
        .into_iter()
        .map(|t| (t, Jump::Reference))
        .collect();
    for d in &scenario.disturbances {
        cuts.push((d.t, Jump::Disturbance));
        cuts.push((d.t + d.duration, Jump::Disturbance));
    }
    cuts.retain(|&(t, _)| t > 0.0 && t < t_end);
    cuts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out = vec![Segment {
        start: 0.0,
        end: t_end,
        what: Vec::new(),
    }];
    for (t, jump) in cuts {
        let last = out.last_mut().expect("one segment at least");
        if t == last.start {
            if !last.what.contains(&jump) {
                last.what.push(jump);
            }
            continue;
        }
        last.end = t;
        out.push(Segment {
            start: t,
            end: t_end,
            what: vec![jump],
        });
    }
    out
}

/// The sampled state of a run: q, q̇ and PID's z (zero for the other laws).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// Joint angles (rad).
    pub q: [f64; 2],
    /// Joint velocities (rad/s).
    pub qdot: [f64; 2],
    /// ∫ e dt (rad·s), PID only.
    pub z: [f64; 2],
}

/// Integrates `scenario` over `grid` (increasing from 0 to tEnd), segment by segment, calling
/// `sample(j, t_j, state)` once per grid point in order. Returns the work done and, per segment,
/// the state at its start.
///
/// # Errors
/// What the integrator reports, or [`IntegrationError::TooManySwitches`] past [`SWITCHES_MAX`].
pub fn integrate_scenario<F>(
    scenario: &Scenario,
    grid: &[f64],
    sample: F,
) -> Result<(Stats, Vec<State>), IntegrationError>
where
    F: FnMut(usize, f64, &State),
{
    integrate_with_hold(scenario, grid, true, sample).map(|(stats, starts, _)| (stats, starts))
}

/// The force a sampled law held (SPEC §12): per control instant t_k, the u and the motor
/// torques applied on [t_k, t_k+1) (after the delay and the clip; zero before the first torque
/// arrives).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Hold {
    /// t_k = k/rate (s).
    pub instants: Vec<f64>,
    /// The held u (N·m).
    pub u: Vec<[f64; 2]>,
    /// The held motor torques τA, τB, τC (N·m).
    pub tau: Vec<[f64; 3]>,
}

impl Hold {
    /// The index of the hold in force at `t` (s): the last t_k ≤ t (0 before the first).
    pub fn at(&self, t: f64) -> usize {
        self.instants.partition_point(|&s| s <= t).max(1) - 1
    }
}

/// [`integrate_scenario`], and the [`Hold`] of a sampled law (`None` when continuous).
/// `anti_windup` false leaves PID's back-calculation term out (for a comparison only).
///
/// # Errors
/// As [`integrate_scenario`].
pub fn integrate_with_hold<F>(
    scenario: &Scenario,
    grid: &[f64],
    anti_windup: bool,
    sample: F,
) -> Result<(Stats, Vec<State>, Option<Hold>), IntegrationError>
where
    F: FnMut(usize, f64, &State),
{
    let (q0, v0) = (scenario.q0, scenario.qdot0);
    let six = [q0[0], q0[1], v0[0], v0[1], 0.0, 0.0];
    let four = [q0[0], q0[1], v0[0], v0[1]];
    let integral = scenario.controller.has_integral();
    match scenario.control_rate {
        Some(rate) => {
            let mut law = SampledLaw::new(scenario, rate, anti_windup);
            if integral {
                run_sampled::<6, _>(scenario, grid, six, rate, &mut law, sample)
            } else {
                run_sampled::<4, _>(scenario, grid, four, rate, &mut law, sample)
            }
        }
        None if integral => {
            run::<6, _>(scenario, grid, six, anti_windup, sample).map(|(a, b)| (a, b, None))
        }
        None => run::<4, _>(scenario, grid, four, anti_windup, sample).map(|(a, b)| (a, b, None)),
    }
}

/// Every decision of the sampled law of `scenario` (SPEC §12, §18): its measured q and q̇, q_d
/// and the clipped motor torques at each control instant t_k = k/rate of the run, before the
/// delay; empty without a `controlRate`.
///
/// # Errors
/// As [`integrate_scenario`].
pub fn control_trace(scenario: &Scenario) -> Result<Vec<Decision>, IntegrationError> {
    let Some(rate) = scenario.control_rate else {
        return Ok(Vec::new());
    };
    let (q0, v0) = (scenario.q0, scenario.qdot0);
    let grid = scenario.grid();
    let mut law = SampledLaw::new(scenario, rate, true).recording();
    let ignore = |_: usize, _: f64, _: &State| {};
    if scenario.controller.has_integral() {
        let x0 = [q0[0], q0[1], v0[0], v0[1], 0.0, 0.0];
        run_sampled::<6, _>(scenario, &grid, x0, rate, &mut law, ignore)?;
    } else {
        let x0 = [q0[0], q0[1], v0[0], v0[1]];
        run_sampled::<4, _>(scenario, &grid, x0, rate, &mut law, ignore)?;
    }
    Ok(law.trace())
}

/// A sampled law (SPEC §12): the law evaluated at every control instant from the measurement
/// there, its clipped torque held `delay` periods later, the plant integrated from instant to
/// instant (and across the jumps of SPEC §11 in between), restarting at each.
fn run_sampled<const N: usize, F>(
    scenario: &Scenario,
    grid: &[f64],
    x0: [f64; N],
    rate: f64,
    law: &mut SampledLaw,
    mut sample: F,
) -> Result<(Stats, Vec<State>, Option<Hold>), IntegrationError>
where
    Plant: System<N>,
    F: FnMut(usize, f64, &State),
{
    let mut stats = Stats::default();
    let options = scenario.options();
    let mut plant = Plant::new(scenario);
    // The sampled law does its own measuring and clipping; the plant only holds.
    (plant.limit, plant.encoder) = (None, None);
    let (t_end, delay) = (scenario.t_end, scenario.delay as usize);
    let instants = realtime::instants(rate, t_end);
    let segs = segments(scenario);
    // Every instant and every jump, instants first on a tie, each time once.
    let mut cuts: Vec<(f64, Option<usize>)> = instants
        .iter()
        .enumerate()
        .map(|(k, &t)| (t, Some(k)))
        .collect();
    cuts.extend(segs.iter().skip(1).map(|seg| (seg.start, None)));
    cuts.sort_by(|a, b| a.0.total_cmp(&b.0).then(b.1.is_some().cmp(&a.1.is_some())));
    cuts.dedup_by(|later, earlier| later.0 == earlier.0);

    let mut computed: Vec<([f64; 2], [f64; 3])> = Vec::with_capacity(instants.len());
    let mut hold = Hold {
        instants: Vec::with_capacity(instants.len()),
        u: Vec::with_capacity(instants.len()),
        tau: Vec::with_capacity(instants.len()),
    };
    let mut next = 0;
    let mut deliver = |t: f64, x: &[f64; N], next: &mut usize| {
        sample(*next, t, &state_of(x));
        *next += 1;
    };
    deliver(grid[0], &x0, &mut next);
    let mut starts = Vec::with_capacity(segs.len());
    let mut x = x0;
    for (j, &(t, k)) in cuts.iter().enumerate() {
        let end = cuts.get(j + 1).map_or(t_end, |c| c.0);
        plant.target = scenario.reference_at(t);
        plant.force = scenario.external_force_at(t);
        if let Some(k) = k {
            let d = law.decide(t, [x[0], x[1]], [x[2], x[3]], plant.target);
            computed.push((d.u, d.tau));
            let (u_held, tau_held) = match k.checked_sub(delay) {
                Some(from) => computed[from],
                None => ([0.0; 2], [0.0; 3]),
            };
            hold.instants.push(t);
            hold.u.push(u_held);
            hold.tau.push(tau_held);
            plant.held = Some(u_held);
            if N >= 6 {
                [x[4], x[5]] = law.z();
            }
        }
        if starts.len() < segs.len() && segs[starts.len()].start <= t {
            starts.push(state_of(&x));
        }
        let stop = integrate_segment(
            &plant,
            t,
            x,
            end,
            &grid[next..],
            &options,
            &mut stats,
            None::<&fn(&[f64; N]) -> [f64; 2]>,
            |t, x| {
                deliver(t, x, &mut next);
                true
            },
        )?;
        x = stop.x;
    }
    while next < grid.len() {
        deliver(grid[next], &x, &mut next);
    }
    Ok((stats, starts, Some(hold)))
}

fn state_of<const N: usize>(x: &[f64; N]) -> State {
    State {
        q: [x[0], x[1]],
        qdot: [x[2], x[3]],
        z: if N >= 6 { [x[4], x[5]] } else { [0.0; 2] },
    }
}

fn run<const N: usize, F>(
    scenario: &Scenario,
    grid: &[f64],
    x0: [f64; N],
    anti_windup: bool,
    mut sample: F,
) -> Result<(Stats, Vec<State>), IntegrationError>
where
    Plant: System<N>,
    F: FnMut(usize, f64, &State),
{
    let mut stats = Stats::default();
    let options = scenario.options();
    let mut plant = Plant::new(scenario);
    plant.anti_windup = anti_windup;
    let switches = scenario.controller.switches();
    let mut next = 0;
    let mut deliver = |t: f64, x: &[f64; N], next: &mut usize| {
        sample(*next, t, &state_of(x));
        *next += 1;
    };
    deliver(grid[0], &x0, &mut next);
    let mut starts = Vec::new();
    let mut x = x0;
    let mut located = 0;
    for seg in segments(scenario) {
        plant.target = scenario.reference_at(seg.start);
        plant.force = scenario.external_force_at(seg.start);
        starts.push(state_of(&x));
        let mut t = seg.start;
        loop {
            let g = |x: &[f64; N]| plant.switch_functions(x);
            if switches {
                plant.switched = g(&x).map(|v| v > 0.0);
            }
            let frozen = plant;
            let g = |x: &[f64; N]| frozen.switch_functions(x);
            let stop = integrate_segment(
                &frozen,
                t,
                x,
                seg.end,
                &grid[next..],
                &options,
                &mut stats,
                switches.then_some(&g),
                |t, x| {
                    deliver(t, x, &mut next);
                    true
                },
            )?;
            (t, x) = (stop.t, stop.x);
            if !stop.switched {
                break;
            }
            located += 1;
            if located > SWITCHES_MAX {
                return Err(IntegrationError::TooManySwitches {
                    t,
                    max: SWITCHES_MAX,
                });
            }
        }
    }
    // Every grid point is ≤ tEnd, the last segment's end; a rounding tie is delivered here.
    while next < grid.len() {
        deliver(grid[next], &x, &mut next);
    }
    Ok((stats, starts))
}

/// The events of SPEC §11 from the sampled run: `e` the error series ([joint][sample]) on grid
/// `t`, `starts` the state at each segment's start (from [`integrate_scenario`]).
pub fn events(scenario: &Scenario, t: &[f64], e: &[Vec<f64>; 2], starts: &[State]) -> Vec<Event> {
    let segs = segments(scenario);
    let mut out = Vec::new();
    for (k, seg) in segs.iter().enumerate().skip(1) {
        let q_d = scenario.reference_at(seg.start);
        let before = scenario.reference_at(segs[k - 1].start);
        let lo = t.partition_point(|&s| s < seg.start);
        let hi = if k + 1 == segs.len() {
            t.len()
        } else {
            t.partition_point(|&s| s < seg.end)
        };
        let start = starts.get(k).copied();
        let mut peak_error = [0.0; 2];
        let mut recovery_time = [None; 2];
        for i in 0..2 {
            let jump = (q_d[i] - before[i]).abs();
            let band = if seg.what.contains(&Jump::Reference) && jump > 0.0 {
                REFERENCE_BAND * jump
            } else {
                DISTURBANCE_BAND
            };
            // The state at t_k first, then the segment's samples.
            let first = start.map(|s| (seg.start, (q_d[i] - s.q[i]).abs()));
            let points = first
                .into_iter()
                .chain((lo..hi).map(|j| (t[j], e[i][j].abs())));
            let mut peak: f64 = 0.0;
            // The start of the current stretch inside the band, if the last point is inside.
            let mut inside_since = None;
            for (tj, a) in points {
                peak = peak.max(a);
                if a > band {
                    inside_since = None;
                } else if inside_since.is_none() {
                    inside_since = Some(tj);
                }
            }
            peak_error[i] = peak;
            recovery_time[i] = inside_since.map(|s: f64| s - seg.start);
        }
        out.push(Event {
            t: seg.start,
            what: seg.what.clone(),
            peak_error,
            recovery_time,
        });
    }
    out
}

/// Whether a scenario needs this module's path rather than the four-state closed loop of
/// [`crate::simulation::ClosedLoop`]: a law other than NPD and PD, an input of SPEC §11, or
/// the real-time controller of SPEC §12.
pub fn needed(scenario: &Scenario) -> bool {
    !scenario.controller.closed_loop() || scenario.has_inputs() || scenario.has_realtime()
}
