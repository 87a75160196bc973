//! A design whose grids are computed elsewhere, one candidate at a time (the page splits each
//! candidate's cells across workers, [`super::search::part`], and merges them with
//! [`Grid::merge`]). [`step`] replays the search from its start with the grids computed so far
//! and stops at the first one it has not got, naming it; the search is deterministic, so every
//! replay takes the same path, and the last step's answer is [`super::design`]'s, bit for bit.

use super::search::{objective, search_with, Evaluator, Grid};
use super::{Design, DesignError, DesignResult};
use serde::{Deserialize, Serialize};

/// The grids computed so far: the design grid of each evaluation in order, then the
/// verification grid of the best.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Known {
    /// One design grid per evaluation, in the order the search asked for them.
    #[serde(default)]
    pub search: Vec<Grid>,
    /// The verification grid of the best free values, once computed.
    #[serde(default)]
    pub verified: Option<Grid>,
}

/// What the design needs next, or its answer.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "need", rename_all = "camelCase")]
pub enum Step {
    /// The design grid of the free values `x` (natural units, [`Design::free`]'s order).
    Search {
        /// The candidate's free values.
        x: Vec<f64>,
        /// Evaluations done (`known.search.len()`).
        evaluations: usize,
        /// The best score so far (s; `None` before the first evaluation).
        best: Option<f64>,
    },
    /// The verification grid of the best free values `x`.
    Verify {
        /// The best free values.
        x: Vec<f64>,
    },
    /// The design is done.
    Done {
        /// Its answer.
        answer: Box<DesignResult>,
    },
}

/// Reads the grids from [`Known`] and notes the first one missing.
struct Replay<'a> {
    known: &'a Known,
    next: usize,
    need: Option<Step>,
}

impl Evaluator for Replay<'_> {
    fn search(&mut self, _: &Design, x: &[f64]) -> Option<Grid> {
        let g = self.known.search.get(self.next).copied();
        match g {
            Some(_) => self.next += 1,
            None => {
                self.need = Some(Step::Search {
                    x: x.to_vec(),
                    evaluations: self.next,
                    best: None,
                })
            }
        }
        g
    }
    fn verify(&mut self, _: &Design, x: &[f64]) -> Option<Result<Grid, DesignError>> {
        if self.known.verified.is_none() {
            self.need = Some(Step::Verify { x: x.to_vec() });
        }
        self.known.verified.map(Ok)
    }
}

/// The next grid `design` needs given the grids `known`, or its answer.
///
/// # Errors
/// As [`super::design`]; [`DesignError::Optimiser`] if `known` holds more design grids than
/// the budget.
pub fn step(design: &Design, known: &Known) -> Result<Step, DesignError> {
    if known.search.len() > design.budget {
        return Err(DesignError::Optimiser(format!(
            "{} design grids known for a budget of {}",
            known.search.len(),
            design.budget
        )));
    }
    let mut replay = Replay {
        known,
        next: 0,
        need: None,
    };
    let answer = search_with(design, |_, _, _| true, &mut replay)?;
    match (answer, replay.need) {
        (Some(answer), _) => Ok(Step::Done {
            answer: Box::new(answer),
        }),
        (None, Some(Step::Search { x, evaluations, .. })) => {
            let best = known
                .search
                .iter()
                .map(|g| objective(&g.worst, g.unsettled, g.failed, g.cells, design))
                .reduce(f64::min);
            Ok(Step::Search {
                x,
                evaluations,
                best,
            })
        }
        (None, Some(need)) => Ok(need),
        (None, None) => Err(DesignError::Optimiser("the replay stopped unasked".into())),
    }
}

/// [`step`] until done, computing each grid with [`super::search::part`] split into `parts`
/// row sets and merged: what the page does across workers, here in one thread (for tests).
///
/// # Errors
/// As [`step`].
pub fn run_in_parts(design: &Design, parts: usize) -> Result<DesignResult, DesignError> {
    let parts = parts.max(1);
    let mut known = Known::default();
    loop {
        let (x, verify) = match step(design, &known)? {
            Step::Done { answer } => return Ok(*answer),
            Step::Search { x, .. } => (x, false),
            Step::Verify { x } => (x, true),
        };
        let grids = (0..parts)
            .map(|start| {
                let rows = Some(crate::sweep::Rows {
                    start,
                    stride: parts,
                });
                super::search::part(design, &x, rows, verify)
            })
            .collect::<Result<Vec<_>, _>>()?;
        let g = Grid::merge(&grids);
        if verify {
            known.verified = Some(g);
        } else {
            known.search.push(g);
        }
    }
}
