//! The sweep spec of `sepa sweep` and the JS `sweep`: JSON in, a validated [`Sweep`] out. The
//! spec is a study spec ([`crate::study`]): a scenario without `controller`, `q0`, `qdot0`,
//! `target` and inputs, with the line-up, `direction` and the grid (`d0`, `steps` or a `yAxis`
//! with its `step`, `rows`, and `maxSteps`) after `friction`.

use super::*;
use crate::scenario::table::{Entry, Layout, Slot};
use crate::study::{self, Kind, Spec};
use std::sync::OnceLock;

/// The sweep's own fields of its spec.
#[derive(Debug, Clone)]
pub(crate) struct Grid {
    d0: Axis,
    steps: Option<Axis>,
    y_axis: Option<YAxisSpec>,
    step: Option<f64>,
    rows: Option<Rows>,
    max_steps: Option<u32>,
}

impl Kind for Grid {
    const NAME: &'static str = "SweepSpec";
    const DEFAULT_LAWS: &'static [Law] = &DEFAULT_LAWS;
    const DEFAULT_SAMPLES: usize = DEFAULT_SAMPLES;

    fn start() -> Self {
        Grid {
            d0: DEFAULT_D0,
            steps: None,
            y_axis: None,
            step: None,
            rows: None,
            max_steps: None,
        }
    }

    fn grid() -> Vec<Entry<Spec<Self>>> {
        vec![
            study::direction(),
            study::own(
                "d0",
                Slot::Axis(|s| &mut s.kind.d0),
                "rad",
                "The d0 axis (default −π..π, 64 points): the map's columns.",
            ),
            study::own(
                "steps",
                Slot::MaybeAxis(|s| &mut s.kind.steps),
                "rad",
                "The step-magnitude axis (default 2/64..2 rad, 64 points: m = k·2/64, k = 1…64); absent with a yAxis.",
            ),
            study::own(
                "yAxis",
                Slot::MaybeYAxis(|s| &mut s.kind.y_axis),
                "",
                "Rows of another quantity instead of steps.",
            ),
            study::own(
                "step",
                Slot::MaybeStep(|s| &mut s.kind.step),
                "rad",
                "The step magnitude of every cell with a yAxis (default 1).",
            ),
            study::own(
                "rows",
                Slot::MaybeRows(|s| &mut s.kind.rows),
                "",
                "Only these rows (default all): {start, stride}.",
            ),
            study::own(
                "maxSteps",
                Slot::MaybeWhole(|s| &mut s.kind.max_steps),
                "",
                "Cap on each cell's attempted integrator steps (default 10⁶): a cell that reaches it is a failed cell.",
            ),
        ]
    }

    fn inputs() -> Vec<Entry<Spec<Self>>> {
        Vec::new()
    }

    fn layout() -> &'static Layout<Spec<Self>> {
        static LAYOUT: OnceLock<Layout<Spec<Grid>>> = OnceLock::new();
        LAYOUT.get_or_init(study::layout::<Grid>)
    }
}

impl Sweep {
    /// The sweep of a study and its grid, its `yAxis` resolved.
    ///
    /// # Errors
    /// `steps` or a step `yAxis` together with `step`, `step` without a `yAxis`, `steps` with a
    /// `yAxis`, or a `yAxis` with both or neither of `values` and `from`/`to`/`count`.
    fn of_spec(mut study: study::Study, s: Grid) -> Result<Self, ScenarioError> {
        let shape = |path: &str, message: &str| ScenarioError::Shape {
            path: path.into(),
            message: message.into(),
        };
        let y_axis = s.y_axis.as_ref().map(YAxisSpec::resolve).transpose()?;
        match (&y_axis, s.steps.is_some(), s.step.is_some()) {
            (Some(_), true, _) => {
                return Err(shape(
                    "steps",
                    "must be absent with a yAxis (the rows are the yAxis, the step is `step`)",
                ))
            }
            (None, _, true) => {
                return Err(shape(
                    "step",
                    "only with a yAxis (the step magnitudes of a plain map are `steps`)",
                ))
            }
            (Some(a), _, true) if a.quantity == Quantity::Step => {
                return Err(shape(
                    "step",
                    "must be absent with yAxis.quantity step (the rows are the steps)",
                ))
            }
            _ => {}
        }
        if let Some(cap) = s.max_steps {
            study.base.max_steps = u64::from(cap);
        }
        Ok(Sweep {
            study,
            d0: s.d0,
            steps: s.steps.unwrap_or(DEFAULT_STEPS),
            y_axis,
            step: s.step.unwrap_or(DEFAULT_STEP),
            rows: s.rows,
        })
    }
}

/// Parses and validates a sweep spec from JSON (the CLI's file, the page's JS object).
///
/// # Errors
/// The first problem, with its field path, in the scenario's words:
///
/// ```
/// let v = serde_json::json!({"mode": "parallel", "kp": [9, -3]});
/// assert_eq!(sepa::sweep::parse(v).unwrap_err().to_string(), "kp[1] must be > 0, got -3");
/// ```
pub fn parse(value: serde_json::Value) -> Result<Sweep, ScenarioError> {
    if !value.is_object() {
        return Err(ScenarioError::Shape {
            path: "sweep".into(),
            message: "expected an object".into(),
        });
    }
    let spec: Spec<Grid> = Spec::read(value, "sweep")?;
    let (study, grid) = spec.study()?;
    let sweep = Sweep::of_spec(study, grid)?;
    sweep.validate()?;
    Ok(sweep)
}

/// [`parse`] then [`Sweep::run`]: the one path from JSON to maps for the CLI and the facade.
///
/// # Errors
/// [`SweepError::Invalid`] for refused input, otherwise as [`Sweep::run`].
pub fn run_json(value: serde_json::Value) -> Result<SweepResult, SweepError> {
    parse(value)?.run()
}
