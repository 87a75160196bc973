//! What crosses into JS when an export fails: a JS `Error` with the CLI's message that, for a
//! refused input, also carries the field path it blames ([`Thrown`]), and the conversion of a
//! JS value into the JSON the core reads.

use crate::{design, experiment, simulation, sweep, ScenarioError};
use js_sys::{Object, Reflect};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// Converts a JS value to JSON exactly as the CLI would read it: `JSON.stringify`, then the
/// CLI's own parser. NaN and ±Infinity become `null` (so the message names the field), a cycle
/// or a BigInt is refused by `JSON.stringify`, and serde_json's recursion limit bounds nesting,
/// so no input can exhaust the wasm stack.
pub(super) fn to_json(value: JsValue) -> Result<serde_json::Value, Thrown> {
    let refused = |message: String| {
        thrown(ScenarioError::Shape {
            path: "scenario".into(),
            message,
        })
    };
    let text = js_sys::JSON::stringify(&value)
        .map_err(|e| {
            let why = e
                .dyn_ref::<js_sys::Error>()
                .map(|e| String::from(e.message()))
                .unwrap_or_else(|| "not representable as JSON".into());
            refused(why)
        })?
        .as_string()
        .ok_or_else(|| refused("expected an object, got undefined".into()))?;
    serde_json::from_str(&text).map_err(|e| refused(e.to_string()))
}

/// What an export throws: a JS `Error` whose `message` is the CLI's text and which carries, when
/// the core refused the input, `path` (the field path, `contenders[1].kv[0]`, `[3].kp[1]`,
/// `scenario` for the whole object) and, for a broken rule, `rule` (`≥ 0`) and `value` (`-1`)
/// as strings. The page reads `error.path` instead of parsing the message.
#[derive(Debug)]
pub struct Thrown(JsValue);

impl Thrown {
    /// An `Error` with `message` alone (no field to blame).
    pub(super) fn new(message: &str) -> Thrown {
        Thrown(js_sys::Error::new(message).into())
    }
}

impl From<Thrown> for JsValue {
    fn from(t: Thrown) -> JsValue {
        t.0
    }
}

/// A core error that may be a refusal of the input ([`ScenarioError`]).
pub(super) trait Refusal: std::fmt::Display {
    /// The refusal, if that is what the error is.
    fn refusal(&self) -> Option<&ScenarioError>;
}

impl Refusal for ScenarioError {
    fn refusal(&self) -> Option<&ScenarioError> {
        Some(self)
    }
}

impl Refusal for simulation::Error {
    fn refusal(&self) -> Option<&ScenarioError> {
        simulation::Error::refusal(self)
    }
}

impl Refusal for experiment::Error {
    fn refusal(&self) -> Option<&ScenarioError> {
        experiment::Error::refusal(self)
    }
}

impl Refusal for sweep::SweepError {
    fn refusal(&self) -> Option<&ScenarioError> {
        sweep::SweepError::refusal(self)
    }
}

impl Refusal for design::DesignError {
    fn refusal(&self) -> Option<&ScenarioError> {
        design::DesignError::refusal(self)
    }
}

/// A core error as a JS `Error` with the CLI's message and, for a refusal, its `path`, `rule`
/// and `value` ([`Thrown`]).
pub(super) fn thrown(e: impl Refusal) -> Thrown {
    let error = Thrown::new(&e.to_string());
    if let Some(r) = e.refusal() {
        let target: &Object = error.0.unchecked_ref();
        set(target, "path", &JsValue::from_str(r.path()));
        if let Some(rule) = r.rule() {
            set(target, "rule", &JsValue::from_str(rule));
        }
        if let Some(value) = r.value() {
            set(target, "value", &JsValue::from_str(value));
        }
    }
    error
}

/// Any other failure as a JS `Error` with its message (no field to blame).
pub(super) fn js_error(e: impl std::fmt::Display) -> Thrown {
    Thrown::new(&e.to_string())
}

pub(super) fn set(target: &Object, key: &str, value: &JsValue) {
    // Reflect::set on a plain Object cannot fail.
    let _ = Reflect::set(target, &JsValue::from_str(key), value);
}
