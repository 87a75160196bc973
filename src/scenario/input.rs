//! One scenario or a batch, from a `serde_json::Value` (the CLI's JSON or the page's JS
//! value): [`parse`], the batch caps, and [`deserialize_with_path`], which names the field path
//! of a shape error.

use super::rules::ScenarioError;
use super::{Scenario, SAMPLES_MAX};

/// One scenario or a batch, as given: results come back in the same shape.
// One value per call, moved once (as `Output`): boxing `One` would only change the public
// pattern `Input::One(s)` that the facades match on.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq)]
pub enum Input {
    /// A single scenario object.
    One(Scenario),
    /// An array of scenarios, run in order.
    Many(Vec<Scenario>),
}

impl Input {
    /// The scenarios in order.
    pub fn scenarios(&self) -> &[Scenario] {
        match self {
            Input::One(s) => std::slice::from_ref(s),
            Input::Many(v) => v,
        }
    }
}

/// Largest batch accepted by [`parse`].
pub const BATCH_MAX: usize = 10_000;
/// Largest total of `samples` over a batch: ten full-size runs, ~120 MB of results. Without
/// it, 10 000 runs of 100 001 samples would be accepted and need ~120 GB.
pub const BATCH_SAMPLES_MAX: usize = 10 * SAMPLES_MAX;

/// Parses and validates a scenario object or an array of them.
///
/// # Errors
/// The first problem found, with its field path (`[i].` first in a batch).
///
/// ```
/// let v = serde_json::json!({"mode": "parallel", "target": [0.5, 1.0], "kp": [9, -3]});
/// let err = sepa::scenario::parse(v).unwrap_err();
/// assert_eq!(err.to_string(), "kp[1] must be > 0, got -3");
/// ```
pub fn parse(value: serde_json::Value) -> Result<Input, ScenarioError> {
    match value {
        serde_json::Value::Array(items) => {
            if items.is_empty() || items.len() > BATCH_MAX {
                return Err(ScenarioError::Invalid {
                    path: "scenario".into(),
                    rule: format!("an object or an array of 1 to {BATCH_MAX} objects"),
                    value: format!("an array of {}", items.len()),
                });
            }
            let mut total = 0;
            items
                .into_iter()
                .enumerate()
                .map(|(i, item)| {
                    let s = parse_one(item).map_err(|e| e.at_index(i))?;
                    let (before, left) = (total, BATCH_SAMPLES_MAX - total);
                    total += s.samples;
                    if total > BATCH_SAMPLES_MAX {
                        // Every scenario has at least 2 samples: with fewer left, no value of
                        // this one's `samples` would do, so the message says what would.
                        return Err(if left < 2 {
                            ScenarioError::Invalid {
                                path: format!("[{i}]"),
                                rule: format!(
                                    "left out: the scenarios before it already hold {before} of \
                                     the batch's {BATCH_SAMPLES_MAX} samples"
                                ),
                                value: format!("a scenario of {} samples", s.samples),
                            }
                        } else {
                            ScenarioError::Invalid {
                                path: format!("[{i}].samples"),
                                rule: format!(
                                    "≤ {left} (a batch holds at most {BATCH_SAMPLES_MAX} samples \
                                     in all)"
                                ),
                                value: s.samples.to_string(),
                            }
                        });
                    }
                    Ok(s)
                })
                .collect::<Result<_, _>>()
                .map(Input::Many)
        }
        other => parse_one(other).map(Input::One),
    }
}

fn parse_one(value: serde_json::Value) -> Result<Scenario, ScenarioError> {
    if !value.is_object() {
        return Err(ScenarioError::Shape {
            path: "scenario".into(),
            message: format!("expected an object, got {}", kind(&value)),
        });
    }
    let scenario: Scenario = deserialize_with_path(value)?;
    scenario.validate()?;
    Ok(scenario)
}

/// Deserialises `value` as `T`, reporting the failing field's path (`scenario` for the root).
///
/// # Errors
/// [`ScenarioError::Shape`] with the path and serde's message.
pub fn deserialize_with_path<T: serde::de::DeserializeOwned>(
    value: serde_json::Value,
) -> Result<T, ScenarioError> {
    serde_path_to_error::deserialize(value).map_err(|e| {
        let path = e.path().to_string();
        ScenarioError::Shape {
            path: if path == "." { "scenario".into() } else { path },
            message: e.into_inner().to_string(),
        }
    })
}

fn kind(value: &serde_json::Value) -> &'static str {
    match value {
        serde_json::Value::Null => "null",
        serde_json::Value::Bool(_) => "a boolean",
        serde_json::Value::Number(_) => "a number",
        serde_json::Value::String(_) => "a string",
        serde_json::Value::Array(_) => "an array",
        serde_json::Value::Object(_) => "an object",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::Mode;
    use serde_json::json;
    use std::f64::consts::FRAC_PI_2;

    fn message(v: serde_json::Value) -> String {
        parse(v).unwrap_err().to_string()
    }

    #[test]
    fn defaults_are_the_spec_defaults() {
        let Input::One(s) = parse(json!({"mode": "serial", "target": [1.0, 0.5]})).unwrap() else {
            panic!("one scenario expected");
        };
        assert_eq!(s, Scenario::new(Mode::Serial, [1.0, 0.5]));
        assert_eq!(s.q0, [0.0, FRAC_PI_2]);
        assert_eq!(
            (s.t_end, s.samples, s.rtol, s.atol),
            (10.0, 1001, 1e-6, 1e-9)
        );
    }

    #[test]
    fn samples_accepts_integral_floats_only() {
        assert!(parse(json!({"mode": "serial", "target": [0, 0], "samples": 11.0})).is_ok());
        assert_eq!(
            message(json!({"mode": "serial", "target": [0, 0], "samples": 10.5})),
            "samples: invalid value: floating point `10.5`, expected an integer from 2 to 100001"
        );
    }

    #[test]
    fn batch_errors_carry_the_index() {
        let v = json!([
            {"mode": "serial", "target": [0, 0]},
            {"mode": "serial", "target": [0, 0]},
            {"mode": "serial", "target": [0, 0]},
            {"mode": "serial", "target": [0, 0], "kp": [1, -3]},
        ]);
        assert_eq!(message(v), "[3].kp[1] must be > 0, got -3");
    }
}
