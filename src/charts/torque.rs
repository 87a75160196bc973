//! Motor torques τA, τB, τC (N·m) against time (s): one panel per motor that acts in the mode
//! ([`Mode::active_motors`]; motor C is passive in the parallel mode), one curve per step
//! (paper Figs. 5–6, 9–11, 14–15).
//!
//! With the real-time controller of SPEC §12: a `torqueLimit` draws ±limit in each panel as a
//! thin dashed line labelled "limit" (and names it in the panel's title); a sampled run
//! (`controlRate`) draws its applied torques as a staircase from the control instants t_k =
//! k/rate ([`staircase`]: the torque held on [t_k, t_k+1) is flat there and jumps at t_k+1),
//! not as straight segments through the output grid, which may be coarser than the period.

use super::layout::{Layout, Panel};
use super::style::{self, Axes, Scratch, Sizes};
use super::{ChartError, Options};
use crate::experiment::{ExperimentResult, Run};
use crate::robot::Mode;
use crate::segments::Hold;
use plotters::coord::Shift;
use plotters::prelude::*;

/// One of the three motors.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Motor {
    /// Motor A.
    A,
    /// Motor B.
    B,
    /// Motor C.
    C,
}

impl Motor {
    /// A, B, C.
    pub const ALL: [Motor; 3] = [Motor::A, Motor::B, Motor::C];

    /// "A", "B" or "C".
    pub fn name(self) -> &'static str {
        match self {
            Motor::A => "A",
            Motor::B => "B",
            Motor::C => "C",
        }
    }

    /// The motors that apply torque in `mode`, in A, B, C order.
    pub fn active(mode: Mode) -> Vec<Motor> {
        Motor::ALL
            .into_iter()
            .zip(mode.active_motors())
            .filter_map(|(m, on)| on.then_some(m))
            .collect()
    }

    fn series(self, run: &Run) -> &[f64] {
        let m = &run.result.motors;
        match self {
            Motor::A => &m.a,
            Motor::B => &m.b,
            Motor::C => &m.c,
        }
    }

    /// The index of this motor in [τA, τB, τC].
    fn index(self) -> usize {
        self as usize
    }
}

/// The colour of the ±limit lines (a dark red, 7:1 on white).
const LIMIT: RGBColor = RGBColor(0x9a, 0x1b, 0x1b);

/// The held torque of motor `m` (0 = A, 1 = B, 2 = C) of a sampled run as a staircase:
/// (t_k, τ_k), (t_k+1, τ_k), (t_k+1, τ_k+1), … — flat on each control period [t_k, t_k+1),
/// vertical at each instant, the last period held to `t_end` (s). Every vertex's time is a
/// control instant t_k = k/rate or `t_end`; periods in a row that hold the same torque (e.g.
/// zero before a delayed torque arrives) are one flat stretch. Lazy: a run at the cap of 10⁵
/// instants is drawn without a copy of its 2·10⁵ vertices.
pub fn staircase(hold: &Hold, m: usize, t_end: f64) -> impl Iterator<Item = (f64, f64)> + '_ {
    let n = hold.instants.len().min(hold.tau.len());
    let mut k = 0;
    std::iter::from_fn(move || {
        if k >= n {
            return None;
        }
        let (start, value) = (hold.instants[k], hold.tau[k][m]);
        let mut next = k + 1;
        while next < n && hold.tau[next][m] == value {
            next += 1;
        }
        k = next;
        let end = hold.instants.get(next).copied().unwrap_or(t_end);
        Some([(start, value), (end, value)])
    })
    .flatten()
}

/// The torques `motor` takes in `run` (N·m): the held ones of a sampled run (the grid's are
/// among them), else the grid's.
fn values(run: &Run, motor: Motor) -> impl Iterator<Item = f64> + '_ {
    let hold = run.result.hold.as_ref();
    let grid = if hold.is_some() {
        &[][..]
    } else {
        motor.series(run)
    };
    let held = hold.into_iter().flat_map(move |h| h.tau.iter());
    held.map(move |tau| tau[motor.index()])
        .chain(grid.iter().copied())
}

/// Whether ±`limit` is drawn in a panel whose torques reach `peak` (N·m): when it binds or
/// nearly does (within 2× of the peak), else the panel's scale is kept for the torques and the
/// title says the limit is off scale.
fn limit_on_scale(limit: f64, peak: f64) -> bool {
    limit <= 2.0 * peak
}

/// Draws the torque chart, every active motor of the mode, and returns its panels.
///
/// # Errors
/// As [`super::draw`].
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    result: &ExperimentResult,
    options: &Options,
) -> Result<Layout, ChartError> {
    draw_motors(
        root,
        result,
        options,
        &Motor::active(result.experiment.study.base.mode),
    )
}

/// Draws one panel per motor in `motors` (for per-motor figures) and returns them.
///
/// # Errors
/// As [`super::draw`].
pub fn draw_motors<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    result: &ExperimentResult,
    options: &Options,
    motors: &[Motor],
) -> Result<Layout, ChartError> {
    let sizes = Sizes::new(options);
    let mode = result.experiment.study.base.mode;
    let note = match mode {
        Mode::Parallel => " (C passive)",
        Mode::Redundant => " (min-norm split)",
        Mode::Serial => " (τA = τB)",
    };
    let title = format!(
        "Motor torques — {} mode{note}{}",
        mode.name(),
        style::single_law_suffix(result)
    );
    let legend = style::shared_legend(result, options);
    let panels = style::frame(root, &sizes, &title, &legend, motors.len())?;
    let x = super::response::time_range(result);
    let mut scratch = Scratch::default();
    let mut layout = Layout::default();
    let t_end = result.experiment.study.base.t_end;
    let limits = result.experiment.study.base.torque_limit;
    for (area, &motor) in panels.iter().zip(motors) {
        let all = || result.runs.iter().flat_map(|r| values(r, motor));
        let peak = all()
            .map(f64::abs)
            .filter(|v| v.is_finite())
            .fold(0.0, f64::max);
        let limit = limits.map(|l| l[motor.index()]);
        let drawn_limit = limit.filter(|&l| limit_on_scale(l, peak));
        let y = style::padded_range(
            all()
                .chain([0.0])
                .chain(drawn_limit.into_iter().flat_map(|l| [l, -l])),
            0.06,
        );
        let title = match limit {
            Some(l) if drawn_limit.is_some() => {
                format!("motor {}, limit ±{} N·m", motor.name(), style::number(l))
            }
            Some(l) => format!(
                "motor {}, limit ±{} N·m (off scale)",
                motor.name(),
                style::number(l)
            ),
            None => format!("motor {}", motor.name()),
        };
        let axes = Axes {
            title,
            x_desc: "t (s)".into(),
            y_desc: format!("τ{} (N·m)", motor.name()),
            x: x.clone(),
            y,
        };
        let chart = style::linear_panel(area, &sizes, &axes)?;
        layout
            .panels
            .push(Panel::of(&chart).for_motor(motor.name()));
        if let Some(l) = drawn_limit {
            draw_limit(&chart, &sizes, &axes.x, l)?;
        }
        for (index, run) in style::indexed_runs(result) {
            let stroke = style::run_stroke(result, run, index);
            match &run.result.hold {
                Some(hold) => style::draw_curve(
                    &chart,
                    &sizes,
                    staircase(hold, motor.index(), t_end),
                    stroke,
                    &mut scratch,
                )?,
                None => {
                    let (t, tau) = (&run.result.t, motor.series(run));
                    style::draw_series(&chart, &sizes, t, tau, stroke, &mut scratch)?;
                }
            }
        }
        if result.runs.is_empty() {
            style::note(&chart, &sizes, "no runs to show")?;
        }
    }
    Ok(layout)
}

/// Draws ±`limit` (N·m) across the panel, each labelled "limit" at its right end, inside the
/// band between the lines.
fn draw_limit<DB, X, Y>(
    chart: &ChartContext<'_, DB, Cartesian2d<X, Y>>,
    sizes: &Sizes,
    x: &std::ops::Range<f64>,
    limit: f64,
) -> Result<(), ChartError>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    let stroke = style::Stroke {
        color: LIMIT,
        width: 1.0,
        dash: style::Dash::Dashed,
    };
    for (v, upper) in [(limit, true), (-limit, false)] {
        let vpos = if upper { VPos::Top } else { VPos::Bottom };
        style::draw_points(chart, sizes, &[(x.start, v), (x.end, v)], stroke)?;
        let root = chart.plotting_area().strip_coord_spec();
        let base = root.get_base_pixel();
        let (px, py) = chart.backend_coord(&(x.end, v));
        let (px, py) = (px - base.0, py - base.1);
        let gap = sizes.px(3.0);
        let at = (px - gap, if upper { py + gap } else { py - gap });
        root.draw(&Text::new(
            "limit",
            at,
            sizes.text(10.0, &LIMIT).pos(Pos::new(HPos::Right, vpos)),
        ))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn staircase_by_hand() {
        // Three periods of 0.5 s: 0, then 1 held twice (one flat stretch), run to tEnd = 1.4 s.
        let hold = Hold {
            instants: vec![0.0, 0.5, 1.0],
            u: vec![[0.0; 2]; 3],
            tau: vec![[0.0, 2.0, 0.0], [1.0, 2.0, 0.0], [1.0, -2.0, 0.0]],
        };
        let stairs = |m| staircase(&hold, m, 1.4).collect::<Vec<_>>();
        assert_eq!(stairs(0), [(0.0, 0.0), (0.5, 0.0), (0.5, 1.0), (1.4, 1.0)]);
        assert_eq!(
            stairs(1),
            [(0.0, 2.0), (1.0, 2.0), (1.0, -2.0), (1.4, -2.0)]
        );
        assert_eq!(stairs(2), [(0.0, 0.0), (1.4, 0.0)]);
        assert!(limit_on_scale(20.0, 10.0) && !limit_on_scale(20.1, 10.0));
    }
}
