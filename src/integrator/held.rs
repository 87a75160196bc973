//! The stepper of a sampled law's held periods (SPEC §12): the plant under a force that is
//! constant on each period and jumps at every control instant.
//!
//! # Why not DOPRI5 here
//! Across an instant the right-hand side changes, so DOPRI5's last stage (f at the new state,
//! reused as the next step's first: FSAL) is the derivative of the *old* period and cannot start
//! the next one: every period pays its first stage anew, and DOPRI5 costs 7 evaluations a period
//! plus, started afresh, Hairer's starting step (another evaluation, and logarithms) — at 1 kHz
//! the periods are far shorter than the step the tolerance allows, so that restart was the cost
//! of the run. What stays valid across an instant is the state (q, q̇ and PID's z are continuous),
//! the step size the controller last proposed and its error history, and [`Carry`] carries them.
//!
//! # The pair: classical RK4 with an embedded third-order FSAL formula
//! A period takes one step of the classical fourth-order Runge–Kutta method (b = 1/6, 1/3, 1/3,
//! 1/6), whose fifth stage k5 = f(x_new) is the error estimate's and the dense output's (and, in
//! a period of several steps, the next step's first stage). The embedded third-order weights
//! b̂ = (1/6, 1/3, 1/3, 0, 1/6) solve the four order conditions Σb̂ = 1, Σb̂c = ½, Σb̂c² = ⅓,
//! Σb̂ac = ⅙ with c = (0, ½, ½, 1, 1) (Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.4: the
//! "first same as last" stage of an embedded pair), so the estimate is
//! err = h·(k4 − k5)/6 = O(h⁴), the fourth-order solution is propagated (local extrapolation),
//! and a period costs 5 evaluations: 1 for its first stage, 4 for the step.
//!
//! The dense output is the cubic Hermite interpolant of (x, k1) and (x_new, k5), third order,
//! the continuous extension that matches the pair's order.
//!
//! Error control as [`super::integrate`]'s (the same weighted RMS norm, ≤ 1 accepts), with the
//! PI controller's exponent for a third-order estimate: fac = err^(¼ − 0.75β)·fac_old^−β.
//!
//! # The tolerances: [`TIGHTER`] times the run's
//! A sampled loop with a delay amplifies the local errors over the run (at 10 Hz with a delay
//! of two periods, a run at rtol 1e-6 held to rtol itself ends 5e-5 rad from a tight run of the
//! same scenario, 1e-3 rad for Lewis's law in the serial mode), and the pair's estimate bounds
//! its third-order solution, not the fourth-order one propagated. So the periods are held to
//! rtol·[`TIGHTER`] and atol·[`TIGHTER`] (rtol no tighter than 100 ε). Where the period, not
//! the tolerance, caps the step (at the default tolerance from about 200 Hz up: one step a
//! period) this costs nothing; at 10 Hz it costs two to five times the evaluations of a run held
//! to rtol (still below a tenth of a 1 kHz run's) and keeps such runs within 1.3e-6 rad of a
//! tight one (docs/performance.md).

use super::{initial_step, step_allowed, IntegrationError, Options, Stats, Stop, System};
use super::{BETA, FAC_MAX, FAC_MIN, LN_FAC_MIN, SAFETY};
use crate::exp::exp;

/// The step-size state carried from one held period to the next.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Carry {
    /// The step size the controller proposed last (s); `None` before the first period, which
    /// starts with Hairer's starting step.
    h: Option<f64>,
    /// ln of the last accepted error (floored), the PI controller's history.
    ln_fac_old: f64,
}

impl Default for Carry {
    fn default() -> Self {
        Carry {
            h: None,
            ln_fac_old: LN_FAC_MIN,
        }
    }
}

/// 1/(order of the error estimate + 1): err ∝ h⁴.
const ALPHA: f64 = 0.25 - 0.75 * BETA;

/// A mean square error below which, with the error history at its floor (`LN_FAC_MIN`), an
/// accepted step grows by `FAC_MAX` and leaves the history at the floor: err ≤ 3.2e-6 is below
/// both 1e-4 (the floor) and the 3.3e-6 at which SAFETY·e^(β·LN_FAC_MIN)·err^−α reaches
/// `FAC_MAX`. Most held periods are such steps (the period, not the tolerance, bounds them).
const SATURATED: f64 = 1e-11;

/// The held periods' tolerances as a fraction of the run's (see the module doc).
pub const TIGHTER: f64 = 1e-3;

/// `options` with the tolerances of a held period: rtol·[`TIGHTER`] (at least 100 ε, below which
/// round-off swamps the error test) and atol·[`TIGHTER`].
pub fn held_options(options: &Options) -> Options {
    Options {
        rtol: (options.rtol * TIGHTER).max(100.0 * f64::EPSILON),
        atol: options.atol * TIGHTER,
        max_steps: options.max_steps,
    }
}

/// One held period: integrates `system` (whose right-hand side is smooth on the period) from `x0`
/// at `t_start` to `t_end`, delivering `sample(t, x)` for the points of `grid` (increasing, all
/// after `t_start`) in (t_start, t_end] until one returns false; `carry` brings the step size
/// and the error history in from the previous period and takes them on to the next.
///
/// `stats` accumulates, and `options.max_steps` caps the attempts counted in it, as in
/// [`super::integrate_segment`]. `options` are the run's; the period is held to
/// [`held_options`] of them.
///
/// # Errors
/// As [`super::integrate`].
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn integrate_held<const N: usize, S, F>(
    system: &S,
    t_start: f64,
    x0: [f64; N],
    t_end: f64,
    grid: &[f64],
    options: &Options,
    stats: &mut Stats,
    carry: &mut Carry,
    mut sample: F,
) -> Result<Stop<N>, IntegrationError>
where
    S: System<N>,
    F: FnMut(f64, &[f64; N]) -> bool,
{
    let options = &held_options(options);
    let rhs = |t: f64, x: &[f64; N], dx: &mut [f64; N], stats: &mut Stats| {
        system.derivative(t, x, dx);
        stats.rhs_evals += 1;
    };
    let mut t = t_start;
    let mut x = x0;
    let mut k1 = [0.0; N];
    rhs(t, &x, &mut k1, stats);
    if !all_finite(&x) || !all_finite(&k1) {
        return Err(IntegrationError::NonFinite { t });
    }
    let h_max = t_end - t_start;
    let mut h = match carry.h {
        Some(h) => h,
        None => initial_step(&rhs, t, &x, &k1, h_max, options, stats),
    };
    let mut next = 0;
    let mut last_rejected = false;
    let mut last_non_finite = false;
    let (mut k2, mut k3, mut k4, mut k5) = ([0.0; N], [0.0; N], [0.0; N], [0.0; N]);
    let mut xs = [0.0; N];
    let mut x_new = [0.0; N];
    // The proposal to carry on: the controller's last, or the one a period's end cut short.
    let mut proposed = h;

    while t < t_end {
        step_allowed(t, h, stats, options, last_non_finite)?;
        let last = t + 1.01 * h >= t_end;
        let untruncated = h;
        if last {
            h = t_end - t;
        }
        let half = 0.5 * h;
        for i in 0..N {
            xs[i] = x[i] + half * k1[i];
        }
        rhs(t + half, &xs, &mut k2, stats);
        for i in 0..N {
            xs[i] = x[i] + half * k2[i];
        }
        rhs(t + half, &xs, &mut k3, stats);
        for i in 0..N {
            xs[i] = x[i] + h * k3[i];
        }
        let t_new = if last { t_end } else { t + h };
        rhs(t_new, &xs, &mut k4, stats);
        let sixth = h / 6.0;
        for i in 0..N {
            x_new[i] = x[i] + sixth * ((k1[i] + k4[i]) + 2.0 * (k2[i] + k3[i]));
        }
        rhs(t_new, &x_new, &mut k5, stats);

        let mut sum = 0.0;
        for i in 0..N {
            let (a, b) = (x[i].abs(), x_new[i].abs());
            let sk = options.atol + options.rtol * if a > b { a } else { b };
            let ei = sixth * (k4[i] - k5[i]);
            sum += (ei / sk) * (ei / sk);
        }
        let mean_square = sum / N as f64;
        let err = mean_square.sqrt();
        if !(err.is_finite() && all_finite(&x_new) && all_finite(&k5)) {
            stats.rejected_steps += 1;
            h *= 0.25;
            last_rejected = true;
            last_non_finite = true;
            continue;
        }
        last_non_finite = false;
        if err <= 1.0 {
            stats.accepted_steps += 1;
            if next < grid.len() && grid[next] <= t_new {
                // The cubic Hermite of (x, k1) and (x_new, k5), in DOPRI5's nested form.
                let mut r = [[0.0; N]; 3];
                for i in 0..N {
                    let dy = x_new[i] - x[i];
                    let bspl = h * k1[i] - dy;
                    r[0][i] = dy;
                    r[1][i] = bspl;
                    r[2][i] = dy - h * k5[i] - bspl;
                }
                while next < grid.len() && grid[next] <= t_new {
                    let tg = grid[next];
                    let xg = if tg == t_new {
                        x_new
                    } else {
                        let s = (tg - t) / h;
                        let s1 = 1.0 - s;
                        let mut xi = [0.0; N];
                        for i in 0..N {
                            xi[i] = x[i] + s * (r[0][i] + s1 * (r[1][i] + s * r[2][i]));
                        }
                        xi
                    };
                    next += 1;
                    if !sample(tg, &xg) {
                        carry.h = Some(proposed);
                        return Ok(Stop {
                            t: tg,
                            x: xg,
                            switched: false,
                            delivered: next,
                        });
                    }
                }
            }
            let mut h_new = if mean_square < SATURATED && carry.ln_fac_old == LN_FAC_MIN {
                // What the controller gives such an error, without its logarithm and exponential:
                // the growth clamped at FAC_MAX and the history at its floor.
                h * FAC_MAX
            } else {
                let ln_err = 0.5 * libm::log(mean_square);
                let grow = SAFETY * exp(BETA * carry.ln_fac_old - ALPHA * ln_err);
                carry.ln_fac_old = ln_err.max(LN_FAC_MIN);
                h * grow.clamp(FAC_MIN, FAC_MAX)
            };
            if last_rejected {
                h_new = h_new.min(h);
            }
            last_rejected = false;
            // A step the period's end cut short says little about the step size: its proposal
            // is kept if larger.
            proposed = if last && untruncated > h_new {
                untruncated
            } else {
                h_new
            };
            t = t_new;
            x = x_new;
            k1 = k5;
            h = h_new;
        } else {
            stats.rejected_steps += 1;
            let ln_err = 0.5 * libm::log(mean_square);
            h *= (SAFETY * exp(-ALPHA * ln_err)).max(FAC_MIN);
            last_rejected = true;
        }
    }
    carry.h = Some(proposed);
    Ok(Stop {
        t,
        x,
        switched: false,
        delivered: next,
    })
}

fn all_finite<const N: usize>(x: &[f64; N]) -> bool {
    x.iter().all(|v| v.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn below_saturated_the_controller_grows_by_fac_max_and_keeps_its_floor() {
        // The step-size controller's own arithmetic at the largest mean squares below SATURATED
        // (and far below): the growth clamps at FAC_MAX, the history stays at LN_FAC_MIN.
        let mut ms = SATURATED;
        for _ in 0..200 {
            ms = f64::from_bits(ms.to_bits() - 1);
            for m in [ms, ms * 1e-3, ms * 1e-30] {
                let ln_err = 0.5 * libm::log(m);
                let grow = SAFETY * exp(BETA * LN_FAC_MIN - ALPHA * ln_err);
                assert_eq!(grow.clamp(FAC_MIN, FAC_MAX), FAC_MAX, "{m:e}");
                assert_eq!(ln_err.max(LN_FAC_MIN), LN_FAC_MIN, "{m:e}");
            }
        }
        // And the margin is small: at 1.2e-11 the growth no longer clamps.
        let ln_err = 0.5 * libm::log(1.2e-11);
        assert!(SAFETY * exp(BETA * LN_FAC_MIN - ALPHA * ln_err) < FAC_MAX);
    }
}
