//! An adaptive Dormand–Prince 5(4) integrator with dense output (Hairer, Nørsett & Wanner,
//! *Solving ODEs I*, §II.4–II.6, the `DOPRI5` code).
//!
//! The model is any [`System`]: a plain `derivative(t, &x, &mut dx)` on a fixed-size state. The
//! integrator owns its stage buffers (arrays on the stack, so no allocation per step) and knows
//! nothing of robots.
//!
//! Why a compact implementation rather than a crate: the playground needs, at once, output on a
//! caller-given grid through the 4th-order continuous extension, rejection and retry of a step
//! whose stages are not finite (Ω grows like exp(k|q̇|) in a velocity kick), a hard cap on steps
//! that ends in an error carrying the time reached, exact counters, fixed-size states with no heap
//! traffic, and a wasm32 build. The crates looked at (`ode_solvers`, `diffsol`) each miss one of
//! these (their steppers either store every step, panic or return bare flags on non-finite stages,
//! or pull in linear-algebra back ends the wasm does not need), and DOPRI5 is 150 lines.
//!
//! Error control: a step of size h is accepted when
//! `sqrt(mean_i((err_i / (atol + rtol·max(|x_i|, |x_new,i|)))²)) ≤ 1`, and the next h comes from
//! Hairer's PI controller (β = 0.04, safety 0.9, growth in [0.2, 10]).

use crate::exp::exp;
use thiserror::Error;

/// A first-order ODE system ẋ = f(t, x) on a state of `N` components.
pub trait System<const N: usize> {
    /// Writes f(t, x) into `dx`.
    fn derivative(&self, t: f64, x: &[f64; N], dx: &mut [f64; N]);
}

/// Tolerances and limits of one integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Relative tolerance, > 0.
    pub rtol: f64,
    /// Absolute tolerance, > 0.
    pub atol: f64,
    /// Cap on attempted steps (accepted + rejected); reaching it ends the run with
    /// [`IntegrationError::TooManySteps`].
    pub max_steps: u64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            rtol: 1e-6,
            atol: 1e-9,
            max_steps: 1_000_000,
        }
    }
}

/// Work counters of one integration.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Stats {
    /// Evaluations of the right-hand side f.
    pub rhs_evals: u64,
    /// Steps accepted by the error test.
    pub accepted_steps: u64,
    /// Steps rejected (error too large, or a stage not finite) and retried smaller.
    pub rejected_steps: u64,
}

/// Why an integration stopped before the end of its grid.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum IntegrationError {
    /// The attempted-step cap was reached.
    #[error("step limit of {max_steps} reached at t = {} s", Seconds(*.t))]
    TooManySteps {
        /// Time reached (s).
        t: f64,
        /// The cap.
        max_steps: u64,
    },
    /// The step size fell below what f64 can resolve at this time.
    #[error("step size underflow (h = {h:e} s) at t = {} s", Seconds(*.t))]
    StepSizeUnderflow {
        /// Time reached (s).
        t: f64,
        /// The step size that was too small (s).
        h: f64,
    },
    /// f is not finite at the current state, or in every step tried from it down to the smallest
    /// step f64 resolves (a wall where f overflows or turns NaN), so no step can be taken.
    #[error("the state or its derivative is not finite at t = {} s", Seconds(*.t))]
    NonFinite {
        /// Time reached (s).
        t: f64,
    },
    /// A law's switch was crossed more often than the cap allows (it chatters).
    #[error("switch limit of {max} reached at t = {} s (the law's switch chatters)", Seconds(*.t))]
    TooManySwitches {
        /// Time reached (s).
        t: f64,
        /// The cap.
        max: usize,
    },
}

/// A time in an error message, as a user reads it: `367.39`, `0.5`, `0`, and `5.1e-304` rather
/// than three hundred zeros.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Seconds(pub f64);

impl std::fmt::Display for Seconds {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let t = self.0;
        if t == 0.0 || !t.is_finite() || (1e-4..1e6).contains(&t.abs()) {
            write!(f, "{t}")
        } else {
            write!(f, "{t:e}")
        }
    }
}

/// Integrates `system` from `x0` at `grid[0]` over the increasing time `grid`, calling
/// `sample(i, t_i, x(t_i))` once per grid point in order (the first with `x0` itself).
///
/// # Errors
/// [`IntegrationError`] when the step cap is reached, the step size underflows, or f is not
/// finite at an accepted state. Samples before the failure have already been delivered.
///
/// # Panics
/// Never for finite input; `grid` must be non-empty and non-decreasing (the caller builds it).
pub fn integrate<const N: usize, S, F>(
    system: &S,
    x0: [f64; N],
    grid: &[f64],
    options: &Options,
    mut sample: F,
) -> Result<Stats, IntegrationError>
where
    S: System<N>,
    F: FnMut(usize, f64, &[f64; N]),
{
    integrate_while(system, x0, grid, options, |i, t, x| {
        sample(i, t, x);
        true
    })
}

/// [`integrate`], stopping after the first sample for which `sample` returns false (the later
/// grid points are not delivered, and the integration's work stops there). Up to that sample
/// the states and the work are [`integrate`]'s, operation for operation.
///
/// # Errors
/// As [`integrate`], for the part integrated.
pub fn integrate_while<const N: usize, S, F>(
    system: &S,
    x0: [f64; N],
    grid: &[f64],
    options: &Options,
    mut sample: F,
) -> Result<Stats, IntegrationError>
where
    S: System<N>,
    F: FnMut(usize, f64, &[f64; N]) -> bool,
{
    let mut stats = Stats::default();
    let Some((&t_start, rest)) = grid.split_first() else {
        return Ok(stats);
    };
    if !sample(0, t_start, &x0) {
        return Ok(stats);
    }
    let t_end = *rest.last().unwrap_or(&t_start);
    if rest.is_empty() || t_end <= t_start {
        for (i, &t) in rest.iter().enumerate() {
            if !sample(i + 1, t, &x0) {
                break;
            }
        }
        return Ok(stats);
    }
    let mut index = 1;
    integrate_segment(
        system,
        t_start,
        x0,
        t_end,
        rest,
        options,
        &mut stats,
        None::<&fn(&[f64; N]) -> [f64; 2]>,
        |t, x| {
            index += 1;
            sample(index - 1, t, x)
        },
    )?;
    Ok(stats)
}

/// Where [`integrate_segment`] stopped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stop<const N: usize> {
    /// Time reached (s): the segment's end, or the located switch.
    pub t: f64,
    /// The state there.
    pub x: [f64; N],
    /// Whether a switch function changed sign (and `t` is where).
    pub switched: bool,
    /// How many points of the grid slice were delivered.
    pub delivered: usize,
}

/// Where a segment stopped because its `sample` asked to: at grid time `t`, state `x`, with
/// `delivered` grid points delivered.
fn halted<const N: usize>(t: f64, x: [f64; N], delivered: usize) -> Stop<N> {
    Stop {
        t,
        x,
        switched: false,
        delivered,
    }
}

/// Bisection steps that locate a switch on a step's dense output: 2⁻⁶⁰ of a step, below an ulp
/// of t for every step the integrator takes.
const SWITCH_BISECTIONS: u32 = 60;

/// One segment of a piecewise-smooth integration: from `x0` at `t_start` to `t_end`, starting the
/// integrator afresh (its own first step), delivering `sample(t, x)` for the points of `grid`
/// (increasing, all > `t_start`) that fall in (t_start, t_stop], where t_stop is where it stops:
/// the end, a switch, or the first point for which `sample` returns false.
///
/// `switches`, when given, are switch functions g(x): after every accepted step they are looked
/// at on the step's dense output at ¼, ½, ¾ and 1 of the step, and at the first point where a
/// component's sign (g > 0 or not) differs from its sign at the step's start the crossing is
/// located by bisection on the dense output ([`SWITCH_BISECTIONS`] halvings); the segment stops
/// there (at the bracket's far end, where the sign has already changed), and the caller
/// restarts with its system switched. The system itself must be smooth (the switch frozen)
/// along the segment, so each step, and its dense output up to the crossing, is as accurate as
/// the error test makes it. Two crossings within a quarter step, the grazing case, are not seen.
/// Without switches this is exactly the loop of [`integrate`], operation for operation.
///
/// `stats` accumulates, and `options.max_steps` caps the attempts counted in it, so a caller
/// that chains segments keeps one cap for the whole run.
///
/// # Errors
/// As [`integrate`].
#[allow(clippy::too_many_arguments)]
pub fn integrate_segment<const N: usize, S, G, F>(
    system: &S,
    t_start: f64,
    x0: [f64; N],
    t_end: f64,
    grid: &[f64],
    options: &Options,
    stats: &mut Stats,
    switches: Option<&G>,
    mut sample: F,
) -> Result<Stop<N>, IntegrationError>
where
    S: System<N>,
    G: Fn(&[f64; N]) -> [f64; 2],
    F: FnMut(f64, &[f64; N]) -> bool,
{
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
    let mut h = initial_step(&rhs, t, &x, &k1, h_max, options, stats);
    // ln of the previous accepted error (floored at 1e-4), for the PI controller's fac_old^β.
    let mut ln_fac_old = LN_FAC_MIN;
    let mut next = 0; // next grid index to deliver
    let mut last_rejected = false;
    // Whether the last attempt was rejected for a non-finite stage (not for its error).
    let mut last_non_finite = false;
    // The switch functions' signs at the current state.
    let side = |x: &[f64; N]| switches.map(|g| g(x).map(|v| v > 0.0));
    let mut side_now = side(&x);

    let (mut k2, mut k3, mut k4, mut k5, mut k6, mut k7) =
        ([0.0; N], [0.0; N], [0.0; N], [0.0; N], [0.0; N], [0.0; N]);
    let mut xs = [0.0; N];
    let mut x_new = [0.0; N];

    while t < t_end {
        step_allowed(t, h, stats, options, last_non_finite)?;
        let last = t + 1.01 * h >= t_end;
        if last {
            h = t_end - t;
        }

        // Each stage's state is the part known in advance plus (h·a)·k of the stage just
        // evaluated, so that a stage waits on one multiply-add after the last right-hand side,
        // not on the whole weighted sum: a shorter dependency chain per step.
        for i in 0..N {
            xs[i] = x[i] + h * A21 * k1[i];
        }
        rhs(t + C2 * h, &xs, &mut k2, stats);
        for i in 0..N {
            xs[i] = (x[i] + h * (A31 * k1[i])) + (h * A32) * k2[i];
        }
        rhs(t + C3 * h, &xs, &mut k3, stats);
        for i in 0..N {
            xs[i] = (x[i] + h * (A41 * k1[i] + A42 * k2[i])) + (h * A43) * k3[i];
        }
        rhs(t + C4 * h, &xs, &mut k4, stats);
        for i in 0..N {
            xs[i] = (x[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i])) + (h * A54) * k4[i];
        }
        rhs(t + C5 * h, &xs, &mut k5, stats);
        for i in 0..N {
            let known = x[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i]);
            xs[i] = known + (h * A65) * k5[i];
        }
        let t_new = if last { t_end } else { t + h };
        rhs(t_new, &xs, &mut k6, stats);
        for i in 0..N {
            let known = x[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i]);
            x_new[i] = known + (h * A76) * k6[i];
        }
        rhs(t_new, &x_new, &mut k7, stats);

        // Error estimate; a non-finite stage makes it NaN and the step is rejected.
        let mut sum = 0.0;
        for i in 0..N {
            // max(|x|, |x_new|) by a comparison: `f64::max` is a call to `fmax` in wasm. (A NaN
            // x_new now gives a NaN weight where `max` gave |x|; such a step is rejected below
            // either way, for its non-finite x_new.)
            let (a, b) = (x[i].abs(), x_new[i].abs());
            let sk = options.atol + options.rtol * if a > b { a } else { b };
            let ei =
                h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
            sum += (ei / sk) * (ei / sk);
        }
        let mean_square = sum / N as f64;
        let err = mean_square.sqrt();
        let finite = err.is_finite() && all_finite(&x_new) && all_finite(&k7);

        if !finite {
            stats.rejected_steps += 1;
            h *= 0.25;
            last_rejected = true;
            last_non_finite = true;
            continue;
        }
        last_non_finite = false;

        // The next step's size waits on this arithmetic, so it is kept short: ln err from the
        // mean square (no square root on the way), and err^(0.2 − 0.75β)·fac_old^−β of the PI
        // controller as one exp of a sum of logarithms, multiplied into h (no division).
        // Step-size control has no use for the last-ulp accuracy of `pow`s and quotients.
        let ln_err = 0.5 * libm::log(mean_square);
        if err <= 1.0 {
            stats.accepted_steps += 1;
            let dense = || {
                let mut r = [[0.0; N]; 5];
                for i in 0..N {
                    let dy = x_new[i] - x[i];
                    let bspl = h * k1[i] - dy;
                    r[0][i] = x[i];
                    r[1][i] = dy;
                    r[2][i] = bspl;
                    r[3][i] = dy - h * k7[i] - bspl;
                    r[4][i] = h
                        * (D1 * k1[i]
                            + D3 * k3[i]
                            + D4 * k4[i]
                            + D5 * k5[i]
                            + D6 * k6[i]
                            + D7 * k7[i]);
                }
                r
            };
            let at = |r: &[[f64; N]; 5], s: f64| {
                let s1 = 1.0 - s;
                let mut xi = [0.0; N];
                for i in 0..N {
                    xi[i] = r[0][i] + s * (r[1][i] + s1 * (r[2][i] + s * (r[3][i] + s1 * r[4][i])));
                }
                xi
            };
            // A switch inside the step: where, as a fraction of it, and the state there.
            let mut crossing: Option<(f64, [f64; N])> = None;
            if let Some(before) = side_now {
                let r = dense();
                let mut lo = 0.0;
                for hi in [0.25, 0.5, 0.75, 1.0] {
                    let x_hi = if hi == 1.0 { x_new } else { at(&r, hi) };
                    if side(&x_hi) != Some(before) {
                        let (mut lo, mut hi, mut x_at) = (lo, hi, x_hi);
                        for _ in 0..SWITCH_BISECTIONS {
                            let mid = 0.5 * (lo + hi);
                            if mid <= lo || mid >= hi {
                                break;
                            }
                            let x_mid = at(&r, mid);
                            if side(&x_mid) != Some(before) {
                                (hi, x_at) = (mid, x_mid);
                            } else {
                                lo = mid;
                            }
                        }
                        crossing = Some((hi, x_at));
                        break;
                    }
                    lo = hi;
                }
            }
            if let Some((fraction, x_at)) = crossing {
                let t_at = if fraction == 1.0 {
                    t_new
                } else {
                    t + fraction * h
                };
                let r = dense();
                while next < grid.len() && grid[next] <= t_at {
                    let tg = grid[next];
                    let s = (tg - t) / h;
                    let xg = if tg == t_at { x_at } else { at(&r, s) };
                    next += 1;
                    if !sample(tg, &xg) {
                        return Ok(halted(tg, xg, next));
                    }
                }
                return Ok(Stop {
                    t: t_at,
                    x: x_at,
                    switched: true,
                    delivered: next,
                });
            }
            // Dense output for the grid points inside (t, t_new].
            if next < grid.len() && grid[next] <= t_new {
                let r = dense();
                while next < grid.len() && grid[next] <= t_new {
                    let tg = grid[next];
                    let xg = if tg == t_new {
                        x_new
                    } else {
                        at(&r, (tg - t) / h)
                    };
                    next += 1;
                    if !sample(tg, &xg) {
                        return Ok(halted(tg, xg, next));
                    }
                }
            }
            // Lund-stabilised (PI) step-size control: h·SAFETY/fac, fac = err^(0.2 − 0.75β) /
            // fac_old^β, the factor kept within [FAC_MIN, FAC_MAX].
            let grow = SAFETY * exp(BETA * ln_fac_old - (0.2 - BETA * 0.75) * ln_err);
            let mut h_new = h * grow.clamp(FAC_MIN, FAC_MAX);
            if last_rejected {
                h_new = h_new.min(h);
            }
            ln_fac_old = ln_err.max(LN_FAC_MIN);
            last_rejected = false;
            t = t_new;
            x = x_new;
            k1 = k7;
            h = h_new.min(h_max);
            if side_now.is_some() {
                side_now = side(&x);
            }
        } else {
            stats.rejected_steps += 1;
            h *= (SAFETY * exp(-(0.2 - BETA * 0.75) * ln_err)).max(FAC_MIN);
            last_rejected = true;
        }
    }
    Ok(Stop {
        t,
        x,
        switched: false,
        delivered: next,
    })
}

/// Whether a step of size `h` may be tried at `t`: not past `options.max_steps` attempts, and
/// `h` not below the rounding of t (shrinking only because f kept overflowing says so:
/// [`IntegrationError::NonFinite`], not "step size underflow").
pub(super) fn step_allowed(
    t: f64,
    h: f64,
    stats: &Stats,
    options: &Options,
    last_non_finite: bool,
) -> Result<(), IntegrationError> {
    if stats.accepted_steps + stats.rejected_steps >= options.max_steps {
        return Err(IntegrationError::TooManySteps {
            t,
            max_steps: options.max_steps,
        });
    }
    if h <= 10.0 * f64::EPSILON * t.abs() || h < f64::MIN_POSITIVE {
        return Err(if last_non_finite {
            IntegrationError::NonFinite { t }
        } else {
            IntegrationError::StepSizeUnderflow { t, h }
        });
    }
    Ok(())
}

fn all_finite<const N: usize>(x: &[f64; N]) -> bool {
    x.iter().all(|v| v.is_finite())
}

mod held;
mod initial_step;
mod tableau;

pub use held::{integrate_held, Carry};

use initial_step::initial_step;
use tableau::*;

#[cfg(test)]
mod tests;
