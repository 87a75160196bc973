//! The arrays that the JSON writes with `null` for a missing value, as `float64` arrays with NaN
//! there, so each field has one type whatever the run: a sweep map's `settlingTime` (a cell not
//! settled by `tEnd`) and an event's `recoveryTime` (a joint not back in its band by the end of
//! its segment). The serialisation alone would give a list with None in them, and an array
//! where every value is present.

use numpy::PyArray1;
use pyo3::prelude::*;
use sepa::simulation::{Output, SimResult};
use sepa::sweep::SweepResult;

/// Sets each result's `events[k].recoveryTime` in `out` (the Python form of `output`).
pub fn simulation(py: Python<'_>, out: &Bound<'_, PyAny>, output: &Output) -> PyResult<()> {
    match output {
        Output::One(r) => events(py, out, r),
        Output::Many(v) => v
            .iter()
            .enumerate()
            .try_for_each(|(i, r)| events(py, &out.get_item(i)?, r)),
    }
}

/// Sets each map's `settlingTime` in `out` (the Python form of `result`).
pub fn sweep(py: Python<'_>, out: &Bound<'_, PyAny>, result: &SweepResult) -> PyResult<()> {
    let maps = out.get_item("maps")?;
    for (i, map) in result.maps.iter().enumerate() {
        let settling = PyArray1::from_vec(py, map.settling_time_or_nan());
        maps.get_item(i)?.set_item("settlingTime", settling)?;
    }
    Ok(())
}

fn events(py: Python<'_>, out: &Bound<'_, PyAny>, r: &SimResult) -> PyResult<()> {
    if r.events.is_empty() {
        return Ok(());
    }
    let events = out.get_item("events")?;
    for (k, event) in r.events.iter().enumerate() {
        let times = event.recovery_time.map(|t| t.unwrap_or(f64::NAN));
        events
            .get_item(k)?
            .set_item("recoveryTime", PyArray1::from_slice(py, &times))?;
    }
    Ok(())
}
