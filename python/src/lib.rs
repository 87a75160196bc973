//! `sepa._core`: the Python facade of the core (SPEC §19). Like the wasm facade it converts,
//! delegates and maps errors, and computes nothing itself:
//!
//! - `simulate(scenario)`, `sweep(spec)`, `design(spec)` take the CLI's JSON input as Python
//!   objects ([`to_json`]), run the core's JSON entry points — the same parse and run as
//!   `sepa simulate`, `sepa sweep`, `sepa design` — with the GIL released, and return the CLI's
//!   answer with its numeric arrays as NumPy arrays ([`to_python`]);
//! - refused input raises `InvalidInput` (a `ValueError`), a failed run `NumericalError` (a
//!   `RuntimeError`) ([`errors`]); Ctrl-C stops a sweep or a design between rows or evaluations;
//! - `schema_json()` is SPEC §20's description of the laws, modes, fields, charts and limits as
//!   the JSON `sepa schema` writes (`sepa.schema()` loads it);
//! - `element_module()` is the text of `dist/sepa-element.js` as it was when the extension was
//!   built (build.rs), for `sepa.Widget`, and `ELEMENT_PATH` where the checkout keeps it.
//!
//! The public API, its docstrings and its types are python/sepa/__init__.py and `.pyi`.

mod errors;
mod nulls;
mod to_json;
mod to_python;

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use sepa::design::DesignError;
use sepa::sweep::SweepError;

/// `dist/sepa-element.js` at build time, or empty if it had not been bundled.
const ELEMENT_MODULE: &str = include_str!(concat!(env!("OUT_DIR"), "/sepa-element.js"));

#[pymodule]
mod _core {
    #[pymodule_export]
    use super::errors::{InvalidInput, NumericalError};
    #[pymodule_export]
    use super::{design, element_module, schema_json, simulate, sweep};

    /// The package version (the crate's).
    #[pymodule_export]
    const VERSION: &str = env!("CARGO_PKG_VERSION");

    /// Where the checkout that built this extension keeps the bundled element module.
    #[pymodule_export]
    const ELEMENT_PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../dist/sepa-element.js");
}

/// SPEC §6: one scenario (a dict) or a batch (a list) → its result (or list of results), with
/// each event's `recoveryTime` a float array (NaN where a joint has not recovered).
#[pyfunction]
fn simulate<'py>(py: Python<'py>, scenario: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let value = to_json::value(scenario, "scenario")?;
    let output = py
        .detach(|| sepa::run_json(value))
        .map_err(|e| simulation_error(py, e))?;
    let out = to_python::object(py, &output)?;
    nulls::simulation(py, &out, &output)?;
    Ok(out)
}

/// SPEC §13's uniformity map: a sweep spec → the maps, as `sepa sweep` writes them, with each
/// map's `settlingTime` a float array (NaN where a cell has not settled).
#[pyfunction]
fn sweep<'py>(py: Python<'py>, spec: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let value = to_json::value(spec, "sweep")?;
    let sweep = sepa::sweep::parse(value).map_err(|e| errors::invalid(py, &e))?;
    let mut interrupt = None;
    let result = py
        .detach(|| sweep.run_with_progress(|_, _| keep_going(&mut interrupt)))
        .map_err(|e| interrupt.take().unwrap_or_else(|| sweep_error(py, e)))?;
    let out = to_python::object(py, &result)?;
    nulls::sweep(py, &out, &result)?;
    Ok(out)
}

/// SPEC §13's gain design: a design spec → the answer, as `sepa design` writes it.
#[pyfunction]
fn design<'py>(py: Python<'py>, spec: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let value = to_json::value(spec, "design")?;
    let design = sepa::design::parse(value).map_err(|e| errors::invalid(py, &e))?;
    let mut interrupt = None;
    let answer = py
        .detach(|| {
            sepa::design::design_with_progress(&design, |_, _, _| keep_going(&mut interrupt))
        })
        .map_err(|e| interrupt.take().unwrap_or_else(|| design_error(py, e)))?;
    to_python::object(py, &answer)
}

/// SPEC §20's one description (laws, modes, fields, charts, limits) as the JSON `sepa schema`
/// writes.
#[pyfunction]
fn schema_json() -> PyResult<String> {
    serde_json::to_string(&sepa::schema::schema())
        .map_err(|e| PyRuntimeError::new_err(format!("cannot write the schema: {e}")))
}

/// The bundled element module's text, or None if the extension was built without it.
#[pyfunction]
fn element_module() -> Option<&'static str> {
    (!ELEMENT_MODULE.is_empty()).then_some(ELEMENT_MODULE)
}

/// Whether a sweep or design may go on: false once Python has a signal to raise (Ctrl-C),
/// which is kept in `interrupt` and raised instead of the core's "cancelled".
fn keep_going(interrupt: &mut Option<PyErr>) -> bool {
    match Python::attach(|py| py.check_signals()) {
        Ok(()) => true,
        Err(e) => {
            *interrupt = Some(e);
            false
        }
    }
}

fn simulation_error(py: Python<'_>, e: sepa::Error) -> PyErr {
    let message = e.to_string();
    match e {
        sepa::Error::Invalid(s) => errors::invalid(py, &s),
        sepa::Error::Numerical { index, source } => {
            errors::numerical(py, message, errors::time_reached(&source), index)
        }
        sepa::Error::NonFinite { index, t, .. } => errors::numerical(py, message, t, index),
    }
}

fn sweep_error(py: Python<'_>, e: SweepError) -> PyErr {
    let message = e.to_string();
    match e {
        SweepError::Invalid(s) => errors::invalid(py, &s),
        SweepError::Cancelled { .. } => PyRuntimeError::new_err(message),
    }
}

fn design_error(py: Python<'_>, e: DesignError) -> PyErr {
    let message = e.to_string();
    match e {
        DesignError::Invalid(s) => errors::invalid(py, &s),
        DesignError::Optimiser(_) | DesignError::Cancelled { .. } => {
            PyRuntimeError::new_err(message)
        }
    }
}
