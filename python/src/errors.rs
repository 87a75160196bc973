//! The core's errors as Python exceptions, with the CLI's messages:
//!
//! - refused input → `sepa.InvalidInput`, a `ValueError` whose message is the core's one line
//!   (field path first: `kp[1] must be > 0, got -3`) and whose `path` is that field path;
//! - a run that failed numerically → `sepa.NumericalError`, a `RuntimeError` with the message,
//!   `t` (the time reached, s) and `index` (the scenario's position in a batch, or None).

use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use sepa::integrator::IntegrationError;
use sepa::ScenarioError;

create_exception!(
    sepa,
    InvalidInput,
    PyValueError,
    "Input the core refuses; the message names the field path first, `path` holds it."
);
create_exception!(
    sepa,
    NumericalError,
    PyRuntimeError,
    "A run that failed numerically; `t` is the time reached (s), `index` the batch position or None."
);

/// `InvalidInput` for a refused scenario, sweep or design spec.
pub fn invalid(py: Python<'_>, e: &ScenarioError) -> PyErr {
    with_attributes(
        py,
        InvalidInput::new_err(e.to_string()),
        &[("path", e.path())],
    )
}

/// `InvalidInput` in the core's words, `{path} must be {rule}, got {value}`, for what the
/// conversion to JSON refuses before the core sees it.
pub fn invalid_at(py: Python<'_>, path: &str, rule: &str, value: &str) -> PyErr {
    let e = ScenarioError::Invalid {
        path: path.into(),
        rule: rule.into(),
        value: value.into(),
    };
    invalid(py, &e)
}

/// `NumericalError` with its message, the time reached and the batch position.
pub fn numerical(py: Python<'_>, message: String, t: f64, index: Option<usize>) -> PyErr {
    let err = NumericalError::new_err(message);
    let value = err.value(py);
    match value
        .setattr("t", t)
        .and_then(|()| value.setattr("index", index))
    {
        Ok(()) => err,
        Err(e) => e,
    }
}

/// The time an integration stopped at.
pub fn time_reached(e: &IntegrationError) -> f64 {
    match *e {
        IntegrationError::TooManySteps { t, .. }
        | IntegrationError::StepSizeUnderflow { t, .. }
        | IntegrationError::NonFinite { t }
        | IntegrationError::TooManySwitches { t, .. } => t,
    }
}

fn with_attributes(py: Python<'_>, err: PyErr, attributes: &[(&str, &str)]) -> PyErr {
    let value = err.value(py);
    match attributes
        .iter()
        .try_for_each(|(name, v)| value.setattr(*name, *v))
    {
        Ok(()) => err,
        Err(e) => e,
    }
}
