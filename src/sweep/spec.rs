//! The sweep spec of `sepa sweep` and the JS `sweep`: JSON in, a validated [`Sweep`] out.

use super::*;

scenario::scenario_spec! {
    /// A sweep request as JSON: the experiment-like base (no `q0`, `qdot0`, `target`) plus the
    /// grid. The fields it shares with the experiment's spec are declared once, in
    /// `src/scenario/spec_fields.rs`.
    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    #[serde(rename_all = "camelCase", deny_unknown_fields)]
    pub struct SweepSpec {
        laws: {
            /// Laws to map (default both, PD first).
            #[serde(default = "default_laws")]
            pub controllers: Vec<Law>,
        },
        grid: {
            /// Step direction.
            #[serde(default = "default_direction")]
            pub direction: [f64; 2],
            /// The d0 axis (default −π..π, 64 points).
            #[serde(default = "default_d0")]
            pub d0: Axis,
            /// The step-magnitude axis (default 0.1..2 rad, 64 points); absent with a `yAxis`.
            #[serde(default)]
            pub steps: Option<Axis>,
            /// Rows of another quantity instead of `steps` ([`super::YAxis`]).
            #[serde(default)]
            pub y_axis: Option<YAxisSpec>,
            /// The step magnitude of every cell with a `yAxis` (rad, default 1).
            #[serde(default)]
            pub step: Option<f64>,
            /// Only these rows (default all): `{start, stride}`.
            #[serde(default)]
            pub rows: Option<Rows>,
            /// Cap on each cell's attempted integrator steps (default the scenario's 10⁶): a
            /// cell that reaches it is a failed cell ([`super::SweepMap::failed`]).
            #[serde(default, deserialize_with = "scenario::whole_or_null")]
            pub max_steps: Option<u32>,
        },
        samples: {
            /// Output points per run (default 401).
            #[serde(default = "default_samples", deserialize_with = "scenario::integer")]
            pub samples: usize,
        },
        inputs: {},
    }
}

fn defaults() -> Sweep {
    Sweep::new(Mode::Parallel)
}
fn default_laws() -> Vec<Law> {
    defaults().laws
}
fn default_direction() -> [f64; 2] {
    defaults().direction
}
fn default_d0() -> Axis {
    DEFAULT_D0
}
fn default_samples() -> usize {
    DEFAULT_SAMPLES
}

impl TryFrom<SweepSpec> for Sweep {
    type Error = ScenarioError;

    /// The sweep of a spec, its `yAxis` resolved.
    ///
    /// # Errors
    /// `steps` or a step `yAxis` together with `step`, `step` without a `yAxis`, `steps` with a
    /// `yAxis`, or a `yAxis` with both or neither of `values` and `from`/`to`/`count`.
    fn try_from(s: SweepSpec) -> Result<Self, ScenarioError> {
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
        let mut base = Scenario::new(s.mode, [0.0, 0.0]);
        s.onto(&mut base);
        if let Some(cap) = s.max_steps {
            base.max_steps = u64::from(cap);
        }
        base.controller = s.controllers.first().copied().unwrap_or(Law::Npd);
        if let Some(first) = s.contenders.as_ref().and_then(|c| c.first()) {
            base.controller = first.law;
        }
        Ok(Sweep {
            base,
            laws: s.controllers,
            contenders: s.contenders.unwrap_or_default(),
            direction: s.direction,
            d0: s.d0,
            steps: s.steps.unwrap_or(DEFAULT_STEPS),
            y_axis,
            step: s.step.unwrap_or(DEFAULT_STEP),
            rows: s.rows,
        })
    }
}

/// Parses and validates a [`SweepSpec`] from JSON (the CLI's file, the page's JS object).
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
    let spec: SweepSpec = scenario::deserialize_with_path(value).map_err(|e| match e {
        ScenarioError::Shape { path, message } if path == "scenario" => ScenarioError::Shape {
            path: "sweep".into(),
            message,
        },
        other => other,
    })?;
    if spec.contenders.as_ref().is_some_and(Vec::is_empty) {
        contender::check(&[], &Scenario::new(spec.mode, [0.0; 2]))?;
    }
    let sweep = Sweep::try_from(spec)?;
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
