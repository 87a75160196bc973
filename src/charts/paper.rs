//! The paper's numbered figures, one file each (`sepa figures --paper`): Figs. 3–6 normal
//! parallel mode, 7–11 redundant, 12–15 serial (angles of one joint, signals of one motor), and
//! Figs. 16–21 one phase plane each, with the captions exactly as the paper prints them.
//!
//! Which joint is which link (SPEC §1): in the parallel and redundant modes q1 is link AC and
//! q2 link BD; in the serial mode q1 moves links AC and BD together, q2 links CP and DP. So
//! "link BD" is joint index 1 in Figs. 3, 7, 16 and 18, and "links BD and AC" joint index 0 in
//! Figs. 12 and 20.

use super::style::{Sizes, INK};
use super::torque::{self, Motor};
use super::{Chart, ChartError, Options};
use crate::experiment::ExperimentResult;
use crate::robot::Mode;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// What one of the paper's figures shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Panel {
    /// One joint (0 or 1) of a per-joint chart ([`Chart::Response`] or [`Chart::Phase`]).
    Joint(Chart, usize),
    /// The torque of these motors.
    Motors(&'static [Motor]),
}

/// One numbered figure of the paper.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PaperFigure {
    /// The figure's number (3 to 21).
    pub number: u8,
    /// The robot's mode.
    pub mode: Mode,
    /// The panel drawn.
    pub panel: Panel,
    /// The paper's caption, verbatim ("Fig. 16. Phase plane of link BD (Normal Parallel Mode)").
    pub caption: &'static str,
    /// The link or motor part of the file name ("link-BD", "motors-A-B").
    pub part: &'static str,
}

use Chart::{Phase, Response};
use Mode::{Parallel, Redundant, Serial};
const A: Motor = Motor::A;
const B: Motor = Motor::B;
const C: Motor = Motor::C;

/// Figs. 3 to 21 in order.
pub const FIGURES: [PaperFigure; 19] = [
    fig(
        3,
        Parallel,
        Panel::Joint(Response, 1),
        "link-BD",
        "Fig. 3. Angular position of link BD (Normal Parallel Mode)",
    ),
    fig(
        4,
        Parallel,
        Panel::Joint(Response, 0),
        "link-AC",
        "Fig. 4. Angular position of link AC (Normal Parallel Mode)",
    ),
    fig(
        5,
        Parallel,
        Panel::Motors(&[A]),
        "motor-A",
        "Fig. 5. Control signal of motor A (Normal Parallel Mode)",
    ),
    fig(
        6,
        Parallel,
        Panel::Motors(&[B]),
        "motor-B",
        "Fig. 6. Control signal of motor B (Normal Parallel Mode)",
    ),
    fig(
        7,
        Redundant,
        Panel::Joint(Response, 1),
        "link-BD",
        "Fig. 7. Angular position of link BD (Redundant Parallel Mode)",
    ),
    fig(
        8,
        Redundant,
        Panel::Joint(Response, 0),
        "link-AC",
        "Fig. 8. Angular position of link AC (Redundant Parallel Mode)",
    ),
    fig(
        9,
        Redundant,
        Panel::Motors(&[A]),
        "motor-A",
        "Fig. 9. Control signal of motor A (Redundant Parallel Mode)",
    ),
    fig(
        10,
        Redundant,
        Panel::Motors(&[B]),
        "motor-B",
        "Fig. 10. Control signal of Motor B (Redundant Parallel Mode)",
    ),
    fig(
        11,
        Redundant,
        Panel::Motors(&[C]),
        "motor-C",
        "Fig. 11. Control signal of Motor C (Redundant Parallel Mode)",
    ),
    fig(
        12,
        Serial,
        Panel::Joint(Response, 0),
        "links-BD-AC",
        "Fig. 12. Angular position of links BD and AC (Serial Mode)",
    ),
    fig(
        13,
        Serial,
        Panel::Joint(Response, 1),
        "links-DP-CP",
        "Fig. 13. Angular position of links DP and CP (Serial Mode)",
    ),
    fig(
        14,
        Serial,
        Panel::Motors(&[A, B]),
        "motors-A-B",
        "Fig. 14. Control signal of Motor A and B (Serial Mode)",
    ),
    fig(
        15,
        Serial,
        Panel::Motors(&[C]),
        "motor-C",
        "Fig. 15. Control signal of Motor C (Serial Mode)",
    ),
    fig(
        16,
        Parallel,
        Panel::Joint(Phase, 1),
        "link-BD",
        "Fig. 16. Phase plane of link BD (Normal Parallel Mode)",
    ),
    fig(
        17,
        Parallel,
        Panel::Joint(Phase, 0),
        "link-AC",
        "Fig. 17. Phase plane of link AC (Normal Parallel Mode)",
    ),
    fig(
        18,
        Redundant,
        Panel::Joint(Phase, 1),
        "link-BD",
        "Fig. 18. Phase plane of link BD (Redundant Parallel Mode)",
    ),
    fig(
        19,
        Redundant,
        Panel::Joint(Phase, 0),
        "link-AC",
        "Fig. 19. Phase plane of link AC (Redundant Parallel Mode)",
    ),
    fig(
        20,
        Serial,
        Panel::Joint(Phase, 0),
        "links-AC-BD",
        "Fig. 20. Phase plane of link AC and BD (Serial Mode)",
    ),
    fig(
        21,
        Serial,
        Panel::Joint(Phase, 1),
        "links-DP-CP",
        "Fig. 21. Phase plane of link DP and CP (Serial Mode)",
    ),
];

const fn fig(
    number: u8,
    mode: Mode,
    panel: Panel,
    part: &'static str,
    caption: &'static str,
) -> PaperFigure {
    PaperFigure {
        number,
        mode,
        panel,
        caption,
        part,
    }
}

impl PaperFigure {
    /// The chart the figure is a panel of.
    pub fn chart(&self) -> Chart {
        match self.panel {
            Panel::Joint(chart, _) => chart,
            Panel::Motors(_) => Chart::Torque,
        }
    }

    /// `fig03-parallel-link-BD.svg`.
    pub fn file_name(&self) -> String {
        format!(
            "fig{:02}-{}-{}.svg",
            self.number,
            self.mode.name(),
            self.part
        )
    }

    /// Draws the figure of `result` (an experiment in this figure's mode) onto `root`: the
    /// caption on top, the panel below.
    ///
    /// # Errors
    /// As [`super::draw`].
    pub fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        result: &ExperimentResult,
        scale: f64,
    ) -> Result<(), ChartError> {
        let options = Options {
            scale,
            joint: match self.panel {
                Panel::Joint(_, j) => Some(j),
                Panel::Motors(_) => None,
            },
            ..Options::default()
        };
        let sizes = Sizes::new(&options);
        root.fill(&WHITE)?;
        let band = sizes.px(30.0);
        let (top, rest) = root.split_vertically(band);
        let (w, _) = top.dim_in_pixel();
        let style = ("sans-serif", sizes.font(14.0))
            .into_font()
            .color(&INK)
            .pos(Pos::new(HPos::Center, VPos::Center));
        top.draw(&Text::new(self.caption, (w as i32 / 2, band / 2), style))?;
        match self.panel {
            Panel::Joint(chart, _) => super::draw(&rest, chart, result, &options),
            Panel::Motors(motors) => super::with_subtitle(&rest, result, &options, |area| {
                torque::draw_motors(area, result, &options, motors)
            })
            .map(|_| ()),
        }
    }

    /// The figure as an SVG document of `size` pixels.
    ///
    /// # Errors
    /// As [`super::draw`].
    pub fn svg(&self, result: &ExperimentResult, size: (u32, u32)) -> Result<String, ChartError> {
        super::render_svg(size, |root| self.draw(root, result, 1.0))
    }
}
