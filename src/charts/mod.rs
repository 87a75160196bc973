//! The figures of a step experiment, written once and generic over the plotters
//! [`DrawingBackend`]: the page draws them on a `<canvas>`, `sepa figures` writes SVG.
//!
//! | chart | shows | paper |
//! |---|---|---|
//! | [`Chart::Response`] | joint angles q_i(t) (rad), targets dashed | Figs. 3–4, 7–8, 12–13 |
//! | [`Chart::Torque`] | the mode's active motors τ(t) (N·m) | Figs. 5–6, 9–11, 14–15 |
//! | [`Chart::Phase`] | e_i against ė_i = −q̇_i, switching line y = −λ_i x, desirable region | Figs. 16–21 |
//! | [`Chart::Omega`] | Ω_i(t) of eq. 4 on a log axis, NPD runs only | — |
//! | [`Chart::Lyapunov`] | V(t) of eq. 6 (J) on a log axis | — |
//! | [`Chart::Robot`] | the linkage (inferred from eq. 9) to scale in metres, start and target poses, end-effector paths, flat configurations | — |
//!
//! One colour per step magnitude and one dash per contender of the line-up (the first solid,
//! the second dashed, then dotted, dash-dot, long dashes, dash-dot-dot: [`style::contender_dash`]),
//! so the paper's pair draws NPD solid and PD dashed.
//! Sign convention e = q_d − q, so ė = −q̇ for the constant targets here. Sizes are CSS pixels
//! multiplied by [`Options::scale`] (the device pixel ratio), so a canvas sized in device pixels
//! stays crisp.
//!
//! ```
//! use sepa::{charts::{self, Chart, Options}, robot::Mode, Experiment};
//!
//! let result = Experiment::playground_default(Mode::Parallel).run().unwrap();
//! let svg = charts::svg(Chart::Phase, &result, (900, 420), &Options::default()).unwrap();
//! assert!(svg.contains("m = 0.25 rad") && svg.contains("<polygon"));
//! ```

use crate::experiment::ExperimentResult;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::fmt;
use std::str::FromStr;
use thiserror::Error;

pub mod axes;
pub mod colour_scale;
pub mod curves;
pub mod dash;
pub mod layout;
pub mod legend;
pub mod lyapunov;
pub mod omega;
pub mod paper;
pub mod phase;
pub mod response;
pub mod robot;
pub mod style;
pub mod subtitle;
pub mod text;
pub mod torque;
pub mod uniformity;

/// Which figure to draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Chart {
    /// Joint angles against time, one panel per joint.
    Response,
    /// The mode's active motor torques against time, one panel per motor.
    Torque,
    /// One phase plane (e, ė) per joint.
    Phase,
    /// Ω_i(t) of the NPD runs, log scale, one panel per joint.
    Omega,
    /// V(t) of eq. 6, log scale.
    Lyapunov,
    /// The linkage of SPEC §9 to scale, with the end-effector paths.
    Robot,
}

impl Chart {
    /// Every chart, in the order the page and `sepa figures` show them.
    pub const ALL: [Chart; 6] = [
        Chart::Response,
        Chart::Torque,
        Chart::Phase,
        Chart::Omega,
        Chart::Lyapunov,
        Chart::Robot,
    ];

    /// The name used by the page and in file names: `response`, `torque`, `phase`, `omega`,
    /// `lyapunov`, `robot`.
    pub fn name(self) -> &'static str {
        match self {
            Chart::Response => "response",
            Chart::Torque => "torque",
            Chart::Phase => "phase",
            Chart::Omega => "omega",
            Chart::Lyapunov => "lyapunov",
            Chart::Robot => "robot",
        }
    }

    /// The chart called `name` (as [`Chart::name`]), if any.
    pub fn from_name(name: &str) -> Option<Chart> {
        Chart::ALL.into_iter().find(|c| c.name() == name)
    }

    /// Whether the chart has one panel per joint (so [`Options::joint`] selects one).
    pub fn is_per_joint(self) -> bool {
        matches!(self, Chart::Response | Chart::Phase | Chart::Omega)
    }
}

impl fmt::Display for Chart {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Chart {
    type Err = ChartError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Chart::from_name(s).ok_or_else(|| ChartError::UnknownChart(s.to_string()))
    }
}

/// Per-figure options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Device pixel ratio: font sizes, line widths, margins and markers are multiplied by it.
    /// Must be finite and in (0, 16].
    pub scale: f64,
    /// The joint (0 or 1) of a per-joint chart; `None` draws both side by side. Ignored by
    /// [`Chart::Torque`], [`Chart::Lyapunov`] and [`Chart::Robot`].
    pub joint: Option<usize>,
    /// Whether each chart's legend lists the steps and the contenders (true: a figure file, an
    /// export). The page draws its charts with false and shows those entries once, above all of
    /// them; the entries of one chart alone (targets, the switching line, …) stay either way.
    pub legend: bool,
}

impl Default for Options {
    /// Scale 1, both joints, with the legend.
    fn default() -> Self {
        Options {
            scale: 1.0,
            joint: None,
            legend: true,
        }
    }
}

impl Options {
    /// The joints to draw: the chosen one, or both.
    ///
    /// # Errors
    /// [`ChartError::NoSuchJoint`] for a joint other than 0 or 1.
    pub fn joints(&self) -> Result<Vec<usize>, ChartError> {
        match self.joint {
            None => Ok(vec![0, 1]),
            Some(j) if j < 2 => Ok(vec![j]),
            Some(j) => Err(ChartError::NoSuchJoint(j)),
        }
    }

    fn check(&self) -> Result<(), ChartError> {
        if !(self.scale.is_finite() && self.scale > 0.0 && self.scale <= 16.0) {
            return Err(ChartError::Scale(self.scale));
        }
        self.joints().map(|_| ())
    }
}

/// Why a chart was not drawn.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ChartError {
    /// The drawing backend failed (its message).
    #[error("drawing failed: {0}")]
    Drawing(String),
    /// A chart name that does not exist.
    #[error(
        "unknown chart {0:?}: expected one of response, torque, phase, omega, lyapunov, robot"
    )]
    UnknownChart(String),
    /// [`Options::joint`] out of range.
    #[error("joint must be 0 or 1, got {0}")]
    NoSuchJoint(usize),
    /// [`Options::scale`] not finite or outside (0, 16].
    #[error("scale must be a finite number in (0, 16], got {0}")]
    Scale(f64),
    /// A colour scale of the uniformity map other than `shared` or `per`.
    #[error("colour scale must be shared or per, got {0:?}")]
    ColourScale(String),
    /// The drawing area cannot hold the figure.
    #[error("drawing area {}×{} px is too small: need at least {}×{} px", .size.0, .size.1, .need.0, .need.1)]
    TooSmall {
        /// The area's size (device pixels).
        size: (u32, u32),
        /// The least size for this figure.
        need: (u32, u32),
    },
}

impl<E: std::error::Error + Send + Sync> From<DrawingAreaErrorKind<E>> for ChartError {
    fn from(e: DrawingAreaErrorKind<E>) -> Self {
        ChartError::Drawing(e.to_string())
    }
}

/// Draws `chart` of `result` onto `root` (cleared first), with the subtitle line of
/// [`subtitle::subtitle`] under its panels.
///
/// # Errors
/// [`ChartError::Scale`] / [`ChartError::NoSuchJoint`] for bad options,
/// [`ChartError::TooSmall`] for an area that cannot hold the panels, [`ChartError::Drawing`]
/// when the backend fails. Empty results, zero steps and flat series draw (with notes), they
/// are not errors.
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: Chart,
    result: &ExperimentResult,
    options: &Options,
) -> Result<(), ChartError> {
    draw_with_layout(root, chart, result, options).map(|_| ())
}

/// [`draw`], returning where the chart's panels landed ([`layout::Layout`]: plotting
/// rectangles in the backend's pixels, their data ranges, and the joint or motor each shows),
/// for what the page draws over a chart without redrawing it (the time cursor).
///
/// # Errors
/// As [`draw`].
pub fn draw_with_layout<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: Chart,
    result: &ExperimentResult,
    options: &Options,
) -> Result<layout::Layout, ChartError> {
    options.check()?;
    let (layout, subtitle) = with_subtitle(root, result, options, |root| match chart {
        Chart::Response => response::draw(root, result, options),
        Chart::Torque => torque::draw(root, result, options),
        Chart::Phase => phase::draw(root, result, options),
        Chart::Omega => omega::draw(root, result, options),
        Chart::Lyapunov => lyapunov::draw(root, result, options),
        Chart::Robot => robot::draw(root, result, options),
    })?;
    Ok(layout::Layout { subtitle, ..layout })
}

/// Clears `root`, runs `paint` on it less a band at the bottom, then writes `result`'s subtitle
/// (mode, laws and every setting other than the defaults: [`subtitle::groups`]) in that band, on
/// as many lines as the root's width needs; the band grows by a line for each and `paint`'s area
/// shrinks. The band is below `paint`'s area, so the pixel coordinates `paint` reports are the
/// root's. Returns what `paint` returns and the subtitle's lines.
///
/// # Errors
/// What `paint` returns, or the backend's failure.
pub fn with_subtitle<DB: DrawingBackend, T>(
    root: &DrawingArea<DB, Shift>,
    result: &ExperimentResult,
    options: &Options,
    paint: impl FnOnce(&DrawingArea<DB, Shift>) -> Result<T, ChartError>,
) -> Result<(T, Vec<String>), ChartError> {
    let sizes = style::Sizes::new(options);
    let (w, h) = root.dim_in_pixel();
    root.fill(&WHITE)?;
    let lines = subtitle::lines(result, w, &sizes);
    let band = subtitle::band(&sizes, lines.len());
    let (area, foot) = root.split_vertically(h.saturating_sub(band));
    let out = paint(&area)?;
    subtitle::draw(&foot, &sizes, &lines)?;
    Ok((out, lines))
}

/// `chart` of `result` as an SVG document of `size` pixels (width, height).
///
/// # Errors
/// As [`draw`].
pub fn svg(
    chart: Chart,
    result: &ExperimentResult,
    size: (u32, u32),
    options: &Options,
) -> Result<String, ChartError> {
    render_svg(size, |root| draw(root, chart, result, options))
}

/// Runs `paint` on an SVG drawing area of `size` and returns the document.
///
/// # Errors
/// What `paint` returns, or the backend's failure to finish the document.
pub fn render_svg(
    size: (u32, u32),
    paint: impl FnOnce(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<(), ChartError>,
) -> Result<String, ChartError> {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, size).into_drawing_area();
        paint(&root)?;
        root.present()?;
    }
    Ok(out)
}
