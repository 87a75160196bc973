//! The search of a [`Design`]: the objective over the design grid, argmin's Nelder–Mead in the
//! normalised space of the module doc of [`crate::design`], restarts until the budget is spent,
//! and the verification of the best point on the map's 64 × 64 grid.

use super::{Design, DesignError, DesignResult, DesignStats, Worst};
use crate::scenario::Scenario;
use crate::sweep::{self, Cell, CellError, Sweep};
use argmin::core::{CostFunction, Error as ArgminError, Executor};
use argmin::solver::neldermead::NelderMead;
use argmin_math::{ArgminAdd, ArgminMul, ArgminSub};
use std::cell::{Cell as Counter, RefCell};

/// How often (in evaluations) the progress callback is called; it is also called after the
/// last evaluation.
pub const PROGRESS_EVERY: usize = 5;
/// Simplex standard deviation of the costs (s) below which Nelder–Mead has converged and the
/// search restarts.
const SD_TOLERANCE: f64 = 1e-4;

/// A point of the normalised search space, u ∈ [0, 1] per dimension (argmin's vector
/// arithmetic implemented here so no random-number crate is pulled in).
#[derive(Debug, Clone, PartialEq)]
pub struct Point(pub Vec<f64>);

impl ArgminAdd<Point, Point> for Point {
    fn add(&self, other: &Point) -> Point {
        Point(self.0.iter().zip(&other.0).map(|(a, b)| a + b).collect())
    }
}
impl ArgminSub<Point, Point> for Point {
    fn sub(&self, other: &Point) -> Point {
        Point(self.0.iter().zip(&other.0).map(|(a, b)| a - b).collect())
    }
}
impl ArgminMul<f64, Point> for Point {
    fn mul(&self, other: &f64) -> Point {
        Point(self.0.iter().map(|a| a * other).collect())
    }
}

/// The score of a grid's worst values (s), lower is better. Feasible (every cell settled,
/// overshoot ≤ `overshoot_bound`, peak ≤ `peak_bound`): the worst settling time. Otherwise
/// `t_end·(1 + v)` with the violation v = (overshoot − bound)⁺ (percentage points) +
/// 100·(peak − bound)⁺/bound + 100·(unsettled cells)/(cells) + 1000·(failed cells)/(cells),
/// which is > 0, so any feasible candidate scores below any infeasible one.
pub fn objective(
    worst: &Worst,
    unsettled: usize,
    failed: usize,
    cells: usize,
    design: &Design,
) -> f64 {
    let t_end = design.sweep.study.base.t_end;
    let n = cells.max(1) as f64;
    let mut v = (worst.overshoot_pct - design.overshoot_pct).max(0.0);
    if let Some(p) = design.peak_torque {
        v += 100.0 * (worst.peak_torque - p).max(0.0) / p;
    }
    v += 100.0 * unsettled as f64 / n + 1000.0 * failed as f64 / n;
    match worst.settling_time {
        Some(t) if v == 0.0 && failed == 0 => t,
        _ => t_end * (1.0 + v.max(f64::MIN_POSITIVE)),
    }
}

/// The worst values of one candidate over a sweep's cells.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    /// Worst settling time (`None` if a cell never settled or failed), overshoot and peak
    /// torque over the cells.
    pub worst: Worst,
    /// Cells that never settled.
    pub unsettled: usize,
    /// Cells whose run failed.
    pub failed: usize,
    /// Cells run.
    pub cells: usize,
}

impl Grid {
    /// The grid of no cells, where a run starts: no overshoot or torque yet, and a
    /// settling time of 0 that the first cell's replaces (`None` as soon as one never settles).
    const EMPTY: Grid = Grid {
        worst: Worst {
            settling_time: Some(0.0),
            overshoot_pct: 0.0,
            peak_torque: 0.0,
        },
        unsettled: 0,
        failed: 0,
        cells: 0,
    };
}

/// Where the search gets a candidate's grid from: [`Here`] computes it in this thread,
/// [`Cores`] on the rayon pool.
pub trait Evaluator {
    /// The design grid of the free values `x` (a failed cell counted, not an error).
    fn search(&mut self, design: &Design, x: &[f64]) -> Result<Grid, DesignError>;
    /// The verification grid of `x`.
    fn verify(&mut self, design: &Design, x: &[f64]) -> Result<Grid, DesignError>;
}

impl<E: Evaluator + ?Sized> Evaluator for &mut E {
    fn search(&mut self, design: &Design, x: &[f64]) -> Result<Grid, DesignError> {
        (**self).search(design, x)
    }
    fn verify(&mut self, design: &Design, x: &[f64]) -> Result<Grid, DesignError> {
        (**self).verify(design, x)
    }
}

/// Computes every grid in this thread.
pub struct Here;

impl Evaluator for Here {
    fn search(&mut self, design: &Design, x: &[f64]) -> Result<Grid, DesignError> {
        Ok(run_grid(&design.sweep, &design.with_values(x)))
    }
    fn verify(&mut self, design: &Design, x: &[f64]) -> Result<Grid, DesignError> {
        Ok(run_grid(&design.verification(), &design.with_values(x)))
    }
}

/// Computes every grid with its cells spread over the current rayon pool (native only): the
/// same grids as [`Here`], bit for bit.
#[cfg(not(target_arch = "wasm32"))]
pub struct Cores;

#[cfg(not(target_arch = "wasm32"))]
impl Evaluator for Cores {
    fn search(&mut self, design: &Design, x: &[f64]) -> Result<Grid, DesignError> {
        Ok(run_grid_parallel(&design.sweep, &design.with_values(x)))
    }
    fn verify(&mut self, design: &Design, x: &[f64]) -> Result<Grid, DesignError> {
        Ok(run_grid_parallel(
            &design.verification(),
            &design.with_values(x),
        ))
    }
}

/// Runs every cell of `sweep` (of its rows, if it names some) with the law and gains of `base`;
/// a cell whose run fails is counted in `failed` (and makes the grid's settling time `None`).
fn run_grid(sweep: &Sweep, base: &Scenario) -> Grid {
    let grid = base.grid();
    fold_cells(cell_scenarios(sweep, base).map(|s| sweep::cell_on(&s, &grid)))
}

/// [`run_grid`] with the cells computed on the current rayon pool, then folded in the same
/// order: the same grid, bit for bit.
#[cfg(not(target_arch = "wasm32"))]
fn run_grid_parallel(sweep: &Sweep, base: &Scenario) -> Grid {
    let grid = base.grid();
    let scenarios: Vec<_> = cell_scenarios(sweep, base).collect();
    let cells = crate::parallel::map(scenarios.len(), |k| sweep::cell_on(&scenarios[k], &grid));
    fold_cells(cells.into_iter())
}

/// The cells' scenarios of `sweep` (of its rows) in row-major order, with the law and gains of
/// `base`.
fn cell_scenarios<'a>(sweep: &'a Sweep, base: &'a Scenario) -> impl Iterator<Item = Scenario> + 'a {
    sweep
        .row_indices()
        .map(|j| sweep.steps.value(j))
        .flat_map(move |m| {
            sweep.d0.values().into_iter().map(move |d0| {
                let mut s = sweep.scenario(base.controller, d0, m);
                copy_gains(&mut s, base);
                s
            })
        })
}

/// The grid of the cells' outcomes, absorbed in the order given; a failed cell is counted.
fn fold_cells(cells: impl Iterator<Item = Result<Cell, CellError>>) -> Grid {
    let mut g = Grid::EMPTY;
    for outcome in cells {
        g.cells += 1;
        match outcome {
            Ok(c) => absorb(&mut g, &c),
            Err(CellError::Numerical(_) | CellError::NonFinite { .. }) => g.failed += 1,
        }
    }
    if g.failed > 0 {
        g.worst.settling_time = None;
    }
    g
}

fn copy_gains(s: &mut Scenario, from: &Scenario) {
    s.params = from.params;
}

fn absorb(g: &mut Grid, c: &Cell) {
    let w = &mut g.worst;
    w.overshoot_pct = w.overshoot_pct.max(c.overshoot_pct);
    w.peak_torque = w.peak_torque.max(c.peak_torque);
    match (w.settling_time, c.settling_time) {
        (Some(a), Some(b)) => w.settling_time = Some(a.max(b)),
        (_, None) => {
            g.unsettled += 1;
            w.settling_time = None;
        }
        (None, Some(_)) => {}
    }
}

/// The natural value of dimension `u` ∈ [0, 1] between `min` and `max`: logarithmic when
/// `min` > 0, linear when `min` is 0. `libm`'s pow and log (here and in [`to_unit`]), not the
/// platform's: the CLI and the page then search the same points and give the same answer, bit
/// for bit (std's `powf` differed in the last digit between native and wasm).
pub fn from_unit(u: f64, min: f64, max: f64) -> f64 {
    let u = u.clamp(0.0, 1.0);
    if max <= min {
        min
    } else if min > 0.0 {
        (min * libm::pow(max / min, u)).clamp(min, max)
    } else {
        min + u * (max - min)
    }
}

/// The inverse of [`from_unit`] for `x` clipped into [min, max].
pub fn to_unit(x: f64, min: f64, max: f64) -> f64 {
    let x = x.clamp(min, max);
    if max <= min {
        0.0
    } else if min > 0.0 {
        libm::log(x / min) / libm::log(max / min)
    } else {
        (x - min) / (max - min)
    }
}

/// The objective of the natural values `x` (one per dimension, in [`Design::free`]'s order)
/// on the design grid: what the search minimises, for comparing optimisers.
pub fn score(design: &Design, x: &[f64]) -> f64 {
    let g = run_grid(&design.sweep, &design.with_values(x));
    objective(&g.worst, g.unsettled, g.failed, g.cells, design)
}

/// The bounds of each search dimension, in order.
pub fn dimension_bounds(design: &Design) -> Vec<(f64, f64)> {
    design
        .free
        .iter()
        .flat_map(|(_, f)| std::iter::repeat_n((f.min, f.max), if f.tied { 1 } else { 2 }))
        .collect()
}

/// The starting point: the base's values (the paper's gains and SPEC §10's defaults unless the
/// conditions say otherwise) clipped into the bounds, joint 1's value for a tied parameter.
pub fn start(design: &Design) -> Vec<f64> {
    let base = &design.sweep.study.base;
    let mut out = Vec::new();
    for &(id, f) in &design.free {
        let v = base.params[id];
        let joints = if f.tied { 1 } else { 2 };
        for &x in &v[..joints] {
            out.push(x.clamp(f.min, f.max));
        }
    }
    out
}

/// splitmix64: the seeded draws of the simplex (a few numbers per restart; no crate needed).
struct SplitMix(u64);

impl SplitMix {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A simplex around `u0` (its first vertex, evaluated first): one vertex per dimension, moved
/// by a seeded size in [`scale`/2, `scale`] towards whichever side stays inside [0, 1].
fn simplex(u0: &[f64], scale: f64, rng: &mut SplitMix) -> Vec<Point> {
    let mut vertices = vec![Point(u0.to_vec())];
    for i in 0..u0.len() {
        let step = scale * (0.5 + 0.5 * rng.unit());
        let mut v = u0.to_vec();
        let up = if u0[i] + step > 1.0 {
            false
        } else if u0[i] - step < 0.0 {
            true
        } else {
            rng.unit() < 0.5
        };
        v[i] = if up { u0[i] + step } else { u0[i] - step };
        vertices.push(Point(v));
    }
    vertices
}

/// The objective as argmin sees it, with the bookkeeping of every evaluation.
struct Problem<'a, P, E> {
    design: &'a Design,
    bounds: &'a [(f64, f64)],
    state: &'a RefCell<Bookkeeping<P>>,
    evaluator: &'a RefCell<E>,
    /// Cost calls in this Nelder–Mead run (the first n + 1 are its simplex).
    calls: Counter<usize>,
}

struct Bookkeeping<P> {
    evaluations: usize,
    cells: usize,
    failed: usize,
    /// The best score, its free values and its grid.
    best: Option<(f64, Vec<f64>, Grid)>,
    history: Vec<f64>,
    stop: Option<DesignError>,
    progress: P,
}

impl<P: FnMut(usize, usize, f64) -> bool, E: Evaluator> Problem<'_, P, E> {
    /// Natural values of the clipped point.
    fn values(&self, u: &[f64]) -> Vec<f64> {
        u.iter()
            .zip(self.bounds)
            .map(|(&u, &(lo, hi))| from_unit(u, lo, hi))
            .collect()
    }

    fn evaluate(&self, u: &[f64]) -> f64 {
        let design = self.design;
        let x = self.values(u);
        let g = match self.evaluator.borrow_mut().search(design, &x) {
            Ok(g) => g,
            Err(e) => {
                self.state.borrow_mut().stop = Some(e);
                return f64::INFINITY;
            }
        };
        let score = objective(&g.worst, g.unsettled, g.failed, g.cells, design);
        let mut st = self.state.borrow_mut();
        st.evaluations += 1;
        st.cells += design.sweep.cells();
        st.failed += g.failed;
        if st.best.as_ref().is_none_or(|(b, _, _)| score < *b) {
            st.best = Some((score, x, g));
        }
        let best = st.best.as_ref().map_or(score, |b| b.0);
        st.history.push(best);
        let (done, total) = (st.evaluations, design.budget);
        if (done % PROGRESS_EVERY == 0 || done == total) && !(st.progress)(done, total, best) {
            st.stop = Some(DesignError::Cancelled { done, total });
        }
        // Outside the box, the clipped point's score plus the distance, so the simplex comes back.
        let outside: f64 = u.iter().map(|&v| (v - v.clamp(0.0, 1.0)).abs()).sum();
        score + design.sweep.study.base.t_end * outside
    }
}

impl<P: FnMut(usize, usize, f64) -> bool, E: Evaluator> CostFunction for Problem<'_, P, E> {
    type Param = Point;
    type Output = f64;

    fn cost(&self, p: &Point) -> Result<f64, ArgminError> {
        let calls = self.calls.get() + 1;
        self.calls.set(calls);
        let exhausted = {
            let st = self.state.borrow();
            st.stop.is_some() || st.evaluations >= self.design.budget
        };
        if !exhausted {
            Ok(self.evaluate(&p.0))
        } else if calls <= self.bounds.len() + 1 {
            // argmin's Nelder–Mead unwraps the costs of its first simplex, so no error there:
            // an infinite cost, and the error at the next iteration's first evaluation.
            Ok(f64::INFINITY)
        } else {
            Err(ArgminError::msg("budget spent"))
        }
    }
}

/// [`design_with_progress`] without a callback.
///
/// # Errors
/// As [`design_with_progress`].
pub fn design(design: &Design) -> Result<DesignResult, DesignError> {
    design_with_progress(design, |_, _, _| true)
}

/// Searches the best gains of `design` and verifies them. `progress(evaluations, budget,
/// best so far)` is called every [`PROGRESS_EVERY`] evaluations and after the last; returning
/// `false` cancels.
///
/// # Errors
/// [`DesignError::Invalid`] for a design that breaks a rule, [`DesignError::Cancelled`]. A
/// cell whose run fails, on either grid, makes its candidate infeasible (the objective's
/// violation counts it; the answer's `feasible` or `verifiedFeasible` is then false).
pub fn design_with_progress<P>(design: &Design, progress: P) -> Result<DesignResult, DesignError>
where
    P: FnMut(usize, usize, f64) -> bool,
{
    search_with(design, progress, &mut Here)
}

/// [`design`] with each candidate's cells spread over the current rayon pool (native only):
/// the search stays one sequence of candidates, so the answer is [`design`]'s, bit for bit.
///
/// # Errors
/// As [`design_with_progress`].
#[cfg(not(target_arch = "wasm32"))]
pub fn design_parallel(design: &Design) -> Result<DesignResult, DesignError> {
    search_with(design, |_, _, _| true, &mut Cores)
}

/// The search and the verification of `design` with the grids from `evaluator`.
///
/// # Errors
/// As [`design_with_progress`].
fn search_with<P, E>(
    design: &Design,
    progress: P,
    evaluator: &mut E,
) -> Result<DesignResult, DesignError>
where
    P: FnMut(usize, usize, f64) -> bool,
    E: Evaluator,
{
    design.validate()?;
    let bounds = dimension_bounds(design);
    let u0: Vec<f64> = start(design)
        .iter()
        .zip(&bounds)
        .map(|(&x, &(lo, hi))| to_unit(x, lo, hi))
        .collect();
    let state = RefCell::new(Bookkeeping {
        evaluations: 0,
        cells: 0,
        failed: 0,
        best: None,
        history: Vec::new(),
        stop: None,
        progress,
    });
    let cell = RefCell::new(evaluator);
    let mut rng = SplitMix(design.seed);
    let mut restarts = 0;
    let mut from = u0;
    let mut scale = 0.25;
    loop {
        let solver = NelderMead::new(simplex(&from, scale, &mut rng))
            .with_sd_tolerance(SD_TOLERANCE)
            .map_err(|e| DesignError::Optimiser(e.to_string()))?;
        let problem = Problem {
            design,
            bounds: &bounds,
            state: &state,
            evaluator: &cell,
            calls: Counter::new(0),
        };
        let run = Executor::new(problem, solver)
            .configure(|s| s.max_iters(u64::MAX))
            .timer(false)
            .run();
        let st = state.borrow();
        if let Some(e) = &st.stop {
            return Err(e.clone());
        }
        if st.evaluations >= design.budget {
            break;
        }
        if let Err(e) = run {
            return Err(DesignError::Optimiser(e.to_string()));
        }
        restarts += 1;
        from = st.best.as_ref().map_or(from.clone(), |(_, x, _)| {
            x.iter()
                .zip(&bounds)
                .map(|(&x, &(lo, hi))| to_unit(x, lo, hi))
                .collect()
        });
        scale = 0.05 + 0.2 * rng.unit();
    }
    let st = state.into_inner();
    let Some((_, x, on_grid)) = st.best else {
        return Err(DesignError::Optimiser("no evaluation".into()));
    };
    let verified = cell.into_inner().verify(design, &x)?;
    let best = design.with_values(&x);
    let feasible_of = |g: &Grid| {
        g.failed == 0
            && g.unsettled == 0
            && g.worst.overshoot_pct <= design.overshoot_pct
            && design.peak_torque.is_none_or(|p| g.worst.peak_torque <= p)
    };
    Ok(DesignResult {
        law: design.law,
        gains: design.gains_of(&best),
        worst: on_grid.worst,
        feasible: feasible_of(&on_grid),
        verified: verified.worst,
        verified_feasible: feasible_of(&verified),
        at_bounds: design.at_bounds(&x),
        history: st.history,
        stats: DesignStats {
            evaluations: st.evaluations,
            cells: st.cells,
            failed_cells: st.failed,
            restarts,
            verified_cells: design.verification().cells(),
            verified_failed_cells: verified.failed,
        },
    })
}
