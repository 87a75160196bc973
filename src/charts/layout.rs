//! Where a drawn chart's plots landed, for what the page draws over them (the time cursor, the
//! robot's live pose): each panel's plotting rectangle in the backend's pixels (device pixels
//! on a canvas) and the data ranges its axes span.
//!
//! The mapping is plotters' own: a value v of x maps to the pixel column
//! `x + (v − xRange[0]) / (xRange[1] − xRange[0]) · width`, and a value of y to the pixel row
//! `y + height − (v − yRange[0]) / (yRange[1] − yRange[0]) · height` (y grows downwards on the
//! canvas, upwards in the data). plotters floors the column and ceils the row, so a drawn point
//! lies within one pixel of these real-valued positions. A log y axis (`yLog: true`) maps
//! log10(v) linearly between log10 of the range's ends instead.
//!
//! Besides the rectangle, a panel says what it shows: the joint (0 or 1) of a per-joint chart
//! (response, phase, Ω), or the motor (`"A"`, `"B"`, `"C"`) of a torque panel.

use plotters::coord::ranged1d::Ranged;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Serialize;

/// One panel's plotting rectangle and data ranges.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Panel {
    /// Left edge of the plotting rectangle (pixels from the canvas's left).
    pub x: i32,
    /// Top edge (pixels from the canvas's top).
    pub y: i32,
    /// Pixels from the x range's start to its end.
    pub width: i32,
    /// Pixels from the y range's end (top) to its start (bottom).
    pub height: i32,
    /// The data values at the left and right edges.
    pub x_range: [f64; 2],
    /// The data values at the bottom and top edges.
    pub y_range: [f64; 2],
    /// Whether the y axis is logarithmic (Ω, V).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub y_log: bool,
    /// The joint (0 or 1) a per-joint panel shows.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub joint: Option<usize>,
    /// The motor (`"A"`, `"B"`, `"C"`) a torque panel shows.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub motor: Option<&'static str>,
}

impl Panel {
    /// The panel of a plotters chart with value ranges `x` and `y`.
    pub fn of<DB, X, Y>(chart: &ChartContext<'_, DB, Cartesian2d<X, Y>>) -> Panel
    where
        DB: DrawingBackend,
        X: Ranged<ValueType = f64>,
        Y: Ranged<ValueType = f64>,
    {
        let (xs, ys) = chart.plotting_area().get_pixel_range();
        let (x, y) = (chart.x_range(), chart.y_range());
        // plotters maps onto the pixels start..end − 1 (`ChartBuilder::build_cartesian_2d`).
        Panel {
            x: xs.start,
            y: ys.start,
            width: xs.end - 1 - xs.start,
            height: ys.end - 1 - ys.start,
            x_range: [x.start, x.end],
            y_range: [y.start, y.end],
            y_log: false,
            joint: None,
            motor: None,
        }
    }

    /// This panel, for `joint`.
    pub fn for_joint(self, joint: usize) -> Panel {
        Panel {
            joint: Some(joint),
            ..self
        }
    }

    /// This panel, for the motor named `motor`.
    pub fn for_motor(self, motor: &'static str) -> Panel {
        Panel {
            motor: Some(motor),
            ..self
        }
    }

    /// This panel, with a log y axis.
    pub fn log_y(self) -> Panel {
        Panel {
            y_log: true,
            ..self
        }
    }

    /// The real-valued pixel of the data point (vx, vy) by the module doc's mapping.
    pub fn to_pixel(&self, (vx, vy): (f64, f64)) -> (f64, f64) {
        let fx = (vx - self.x_range[0]) / (self.x_range[1] - self.x_range[0]);
        let fy = if self.y_log {
            (vy.log10() - self.y_range[0].log10())
                / (self.y_range[1].log10() - self.y_range[0].log10())
        } else {
            (vy - self.y_range[0]) / (self.y_range[1] - self.y_range[0])
        };
        (
            f64::from(self.x) + fx * f64::from(self.width),
            f64::from(self.y) + f64::from(self.height) * (1.0 - fy),
        )
    }
}

/// The panels of one drawn chart, in drawing order (left to right).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Layout {
    /// One entry per plotting panel, left to right.
    pub panels: Vec<Panel>,
    /// The subtitle's lines under the panels, top to bottom, as drawn (empty for a figure
    /// without one).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub subtitle: Vec<String>,
}

/// The pixel size of the plotting rectangle that `paint` leaves on an area of `size`: `paint`
/// is run on a throw-away SVG document (nothing reaches the real backend) and returns the
/// panel it built. Used to choose data ranges for equal axis scaling before drawing.
///
/// # Errors
/// What `paint` returns.
pub fn dry_run(
    size: (u32, u32),
    paint: impl FnOnce(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<Panel, super::ChartError>,
) -> Result<Panel, super::ChartError> {
    let mut sink = String::new();
    let root = SVGBackend::with_string(&mut sink, size).into_drawing_area();
    paint(&root)
}
