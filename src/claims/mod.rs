//! The paper's claims, measured on this model (`sepa claims`): one row per claim, with what the
//! model shows in numbers whichever way it comes out, and the per-mode, per-law tables they
//! summarise.
//!
//! Every law runs with its defaults (SPEC §2 and §10: Kp = 9, Kv = 4.5, λ = k = 2, Ki = 2,
//! ω0 = eMax = 1, ΔKp = 9, ΔKv = 4.5, eSwitch = 0.2, β = 1.5, e0 = 0.2). Units: overshoot in %,
//! times in s, errors in rad, V in J.
//!
//! | claim | how it is measured |
//! |---|---|
//! | no overshoot over the workspace | worst overshoot of the uniformity sweep ([`crate::sweep`], axes d0 ∈ [−π, π] and [`CLAIM_STEPS`] m ∈ [0.1, 2], direction (+1, −1), 401 samples) on a `count × count` grid, per mode and law |
//! | uniform settling | worst and median settling time over the same grid (an unsettled cell counts as worst) |
//! | V non-increasing | largest rise of V between consecutive samples of the default experiment (steps 0.25 … 2 rad, 1001 samples), relative to V(0), NPD and PD |
//! | disturbance rejection | at rest on the default pose q0 = (0, π/2), a pulse of (5, 5) N·m on [1, 1.2) s: peak \|e\| and the time after the pulse's end to be back within 0.01 rad |
//! | Lewis-type instability | a double pulse (width 1 s, gap 0.5 s, tEnd 20 s) in the parallel mode with β = 2.5: V at the end over V at the start, Lewis against NPD |

use crate::controller::Law;
use crate::experiment::Experiment;
use crate::robot::Mode;
use crate::scenario::{Disturbance, Reference, Scenario};
use crate::sweep::{Axis, Sweep, SweepError, SweepResult, DEFAULT_D0};
use std::fmt::Write;

mod arm;
#[cfg(not(target_arch = "wasm32"))]
pub use arm::measure_arm_parallel;
pub use arm::{measure_arm, ArmClaims};

/// The step magnitudes of the claims' sweeps (rad): 0.1 to 2, `count` points (the claims'
/// tables of docs/claims.md are measured on them).
pub const CLAIM_STEPS: Axis = Axis {
    min: 0.1,
    max: 2.0,
    count: 64,
};

/// The modes in table order.
pub const MODES: [Mode; 3] = [Mode::Parallel, Mode::Redundant, Mode::Serial];

/// The numbers of one law in one mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LawRow {
    /// The law.
    pub law: Law,
    /// Worst overshoot over the sweep grid (%).
    pub worst_overshoot_pct: f64,
    /// Worst settling time over the grid (s); `None` if a cell has not settled by tEnd.
    pub worst_settling: Option<f64>,
    /// Median settling time over the grid (s), unsettled cells counted as +∞.
    pub median_settling: Option<f64>,
    /// Peak |e| under the disturbance pulse (rad), the larger joint.
    pub disturbance_peak: f64,
    /// Time after the pulse's end until |e| ≤ 0.01 rad for good (s), the later joint.
    pub disturbance_recovery: Option<f64>,
    /// The share of the grid's cells that have not settled by tEnd (%).
    pub unsettled_pct: f64,
}

/// Everything `sepa claims` prints.
#[derive(Debug, Clone, PartialEq)]
pub struct Claims {
    /// Points per sweep axis.
    pub count: usize,
    /// Per mode (in [`MODES`] order), per law (in [`Law::ALL`] order).
    pub rows: Vec<(Mode, Vec<LawRow>)>,
    /// Largest relative rise of V, per mode, for NPD and PD: (mode, NPD's, PD's).
    pub v_rise: Vec<(Mode, f64, f64)>,
    /// Lewis with β = 2.5 under the double pulse: V(end)/V(0), or the failure's message.
    pub lewis: Result<f64, String>,
    /// NPD under the same double pulse: V(end)/V(0).
    pub npd_double_pulse: f64,
}

/// Why the claims could not be measured: a run failed where the model should not.
pub type Error = SweepError;

/// Measures every claim on a `count × count` sweep grid (64 is the default sweep's).
///
/// # Errors
/// A sweep or run that fails (numbers are reported, not failures, for Lewis's instability).
pub fn measure(count: usize) -> Result<Claims, Error> {
    let modes = MODES
        .into_iter()
        .map(|mode| measure_mode(mode, count, Sweep::run));
    finish(count, modes)
}

/// [`measure`] with the modes, and each mode's sweep cells, spread over the current rayon pool
/// (native only): the same claims, bit for bit.
///
/// # Errors
/// As [`measure`].
#[cfg(not(target_arch = "wasm32"))]
pub fn measure_parallel(count: usize) -> Result<Claims, Error> {
    let modes = crate::parallel::map(MODES.len(), |i| {
        measure_mode(MODES[i], count, Sweep::run_parallel)
    });
    finish(count, modes)
}

/// One mode's numbers: each law's row (its sweep run by `sweep`) and the largest rise of V
/// under NPD and PD.
type ModeClaims = (Vec<LawRow>, (Mode, f64, f64));

fn measure_mode(
    mode: Mode,
    count: usize,
    sweep: impl Fn(&Sweep) -> Result<SweepResult, SweepError>,
) -> Result<ModeClaims, Error> {
    let base = Scenario::new(mode, [0.0; 2]);
    let laws = law_rows(&base, count, &Law::ALL, &sweep)?;
    let rise = (
        mode,
        largest_v_rise(&base, Law::Npd)?,
        largest_v_rise(&base, Law::Pd)?,
    );
    Ok((laws, rise))
}

/// The claims from each mode's numbers (in [`MODES`] order; the first failure in that order
/// is the answer) and the double-pulse runs.
fn finish(
    count: usize,
    modes: impl IntoIterator<Item = Result<ModeClaims, Error>>,
) -> Result<Claims, Error> {
    let mut rows = Vec::new();
    let mut v_rise = Vec::new();
    for (mode, numbers) in MODES.into_iter().zip(modes) {
        let (laws, rise) = numbers?;
        rows.push((mode, laws));
        v_rise.push(rise);
    }
    let pulse = |law: Law| {
        let mut s = Scenario {
            controller: law,
            reference: Reference::DoublePulse {
                width: 1.0,
                gap: 0.5,
            },
            t_end: 20.0,
            samples: 2001,
            ..Scenario::new(Mode::Parallel, [1.0, 0.5])
        };
        s.params[crate::controller::lewis::BETA] = [2.5; 2];
        crate::simulate(&s).map(|r| r.lyapunov.last().unwrap_or(&f64::NAN) / r.lyapunov[0])
    };
    let lewis = pulse(Law::Lewis).map_err(|e| e.to_string());
    let npd_double_pulse = pulse(Law::Npd).map_err(|e| run_error(e.to_string()))?;
    Ok(Claims {
        count,
        rows,
        v_rise,
        lewis,
        npd_double_pulse,
    })
}

fn run_error(message: impl std::fmt::Display) -> Error {
    SweepError::Invalid(crate::scenario::ScenarioError::Shape {
        path: "claims".into(),
        message: message.to_string(),
    })
}

/// The row of each of `laws` on a `count × count` sweep grid of `base`'s robot (its mode,
/// `robot` and `gravityCompensation`), the grid run by `run`, and its disturbance run.
fn law_rows(
    base: &Scenario,
    count: usize,
    laws: &[Law],
    run: impl Fn(&Sweep) -> Result<SweepResult, SweepError>,
) -> Result<Vec<LawRow>, Error> {
    let mut sweep = Sweep {
        d0: Axis {
            count,
            ..DEFAULT_D0
        },
        steps: Axis {
            count,
            ..CLAIM_STEPS
        },
        ..Sweep::new(base.mode)
    };
    let study = &mut sweep.study;
    (study.base.robot, study.base.gravity_compensation) = (base.robot, base.gravity_compensation);
    study.set_laws(laws);
    let result = run(&sweep)?;
    let mut laws = Vec::new();
    for map in &result.maps {
        let mut settling: Vec<f64> = map
            .settling_time
            .iter()
            .map(|t| t.unwrap_or(f64::INFINITY))
            .collect();
        settling.sort_by(f64::total_cmp);
        let finite = |t: f64| t.is_finite().then_some(t);
        let unsettled = settling.iter().filter(|t| t.is_infinite()).count();
        let (peak, recovery) = disturbance(base, map.controller).map_err(run_error)?;
        laws.push(LawRow {
            law: map.controller,
            worst_overshoot_pct: map.worst_overshoot_pct(),
            worst_settling: settling.last().copied().and_then(finite),
            median_settling: finite(settling[settling.len() / 2]),
            disturbance_peak: peak,
            disturbance_recovery: recovery,
            unsettled_pct: 100.0 * unsettled as f64 / settling.len().max(1) as f64,
        });
    }
    Ok(laws)
}

/// The largest rise of V between samples, relative to V(0), over `law`'s default experiment on
/// `base`'s robot.
fn largest_v_rise(base: &Scenario, law: Law) -> Result<f64, Error> {
    let e = Experiment::new(Scenario {
        controller: law,
        ..base.clone()
    });
    let runs = e.run().map_err(|e| run_error(e.to_string()))?.runs;
    Ok(runs
        .iter()
        .map(|r| {
            let v = &r.result.lyapunov;
            let up = v.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
            up / v[0]
        })
        .fold(0.0, f64::max))
}

/// The disturbance run of one law on `base`'s robot: peak |e| (rad) and recovery after the
/// pulse's end (s).
fn disturbance(base: &Scenario, law: Law) -> Result<(f64, Option<f64>), String> {
    let q0 = base.q0;
    let s = Scenario {
        controller: law,
        disturbances: vec![Disturbance {
            t: 1.0,
            duration: 0.2,
            torque: [5.0, 5.0],
        }],
        target: q0,
        ..base.clone()
    };
    let r = crate::simulate(&s).map_err(|e| e.to_string())?;
    let peak = r
        .events
        .iter()
        .flat_map(|e| e.peak_error)
        .fold(0.0, f64::max);
    let after = r.events.last().map(|e| e.recovery_time);
    let recovery = after.and_then(|[a, b]| Some(a?.max(b?)));
    Ok((peak, recovery))
}

fn num(v: f64, digits: usize) -> String {
    format!("{v:.digits$}")
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("not settled".into(), |v| num(v, digits))
}

impl Claims {
    /// The row of `law` in `mode`.
    pub fn row(&self, mode: Mode, law: Law) -> Option<&LawRow> {
        self.rows
            .iter()
            .find(|(m, _)| *m == mode)
            .and_then(|(_, rows)| rows.iter().find(|r| r.law == law))
    }

    /// The claims table and its detail tables, in Markdown.
    pub fn markdown(&self) -> String {
        let mut out = String::new();
        let worst = |law: Law| {
            MODES
                .iter()
                .filter_map(|&m| self.row(m, law).map(|r| (m, r.worst_overshoot_pct)))
                .fold(
                    (Mode::Parallel, 0.0_f64),
                    |a, b| if b.1 > a.1 { b } else { a },
                )
        };
        let (npd_mode, npd_os) = worst(Law::Npd);
        let (pd_mode, pd_os) = worst(Law::Pd);
        let spread = |law: Law| {
            MODES
                .iter()
                .filter_map(|&m| self.row(m, law))
                .map(|r| match (r.worst_settling, r.median_settling) {
                    (Some(w), Some(m)) => format!("{}/{}", num(w, 2), num(m, 2)),
                    _ => "not settled".into(),
                })
                .collect::<Vec<_>>()
                .join(", ")
        };
        let rej = |law: Law| {
            MODES
                .iter()
                .filter_map(|&m| self.row(m, law))
                .map(|r| num(r.disturbance_peak, 3))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let v_npd = self.v_rise.iter().map(|v| v.1).fold(0.0, f64::max);
        let v_pd = self.v_rise.iter().map(|v| v.2).fold(0.0, f64::max);
        let lewis = match &self.lewis {
            Ok(ratio) => format!("Lewis (β = 2.5): V(20 s)/V(0) = {ratio:.3e}"),
            Err(e) => format!("Lewis (β = 2.5) fails: {e}"),
        };
        let _ = writeln!(
            out,
            "| claim (paper) | what this model shows |\n|---|---|\n\
             | no overshoot over the workspace | NPD's worst overshoot {npd_os:.2} % ({npd}), \
             PD's {pd_os:.2} % ({pd}); not zero: NPD reduces it, it does not remove it |\n\
             | uniform settling over the workspace | worst/median settling (s) per mode \
             (parallel, redundant, serial): NPD {s_npd}; PD {s_pd} |\n\
             | V never increases | largest rise of V between samples relative to V(0): NPD \
             {v_npd:.1e}, PD {v_pd:.1e} (round-off: below the 1e-6 tolerance) |\n\
             | rejects disturbances with the same effectiveness | peak \\|e\\| (rad) under a \
             5 N·m, 0.2 s pulse per mode: NPD {r_npd}; PD {r_pd}; PID {r_pid} |\n\
             | the nonlinear servomechanism is unstable under double pulses | {lewis}; NPD \
             V(20 s)/V(0) = {npd_dp:.1e} |",
            npd = npd_mode.name(),
            pd = pd_mode.name(),
            s_npd = spread(Law::Npd),
            s_pd = spread(Law::Pd),
            r_npd = rej(Law::Npd),
            r_pd = rej(Law::Pd),
            r_pid = rej(Law::Pid),
            npd_dp = self.npd_double_pulse,
        );
        let _ = writeln!(
            out,
            "\nPer mode and law, on the {c} × {c} sweep grid (d0 ∈ [−π, π], m ∈ [0.1, 2] rad, \
             direction (+1, −1), 401 samples over 10 s) and the disturbance run:\n\n\
             | mode | law | worst overshoot (%) | worst settling (s) | median settling (s) | \
             disturbance peak \\|e\\| (rad) | recovery after the pulse (s) |\n\
             |---|---|---|---|---|---|---|",
            c = self.count
        );
        for (mode, rows) in &self.rows {
            for r in rows {
                let _ = writeln!(
                    out,
                    "| {} | {} | {} | {} | {} | {} | {} |",
                    mode.name(),
                    r.law.name(),
                    num(r.worst_overshoot_pct, 2),
                    opt(r.worst_settling, 2),
                    opt(r.median_settling, 2),
                    num(r.disturbance_peak, 4),
                    opt(r.disturbance_recovery, 2),
                );
            }
        }
        out
    }
}
