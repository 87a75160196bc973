//! Python objects → the `serde_json::Value` the core parses: what `json.loads` of the CLI's
//! input would give, so the core sees exactly the value the CLI sees for the same scenario.
//!
//! dict → object (string keys), list and tuple → array, str, bool, None, int → an integer
//! (beyond 64 bits a float, as serde_json reads such a literal), float → a number. Anything with
//! a `tolist()` (NumPy arrays and scalars) is converted through it, which yields Python ints and
//! floats with the same values. A float that JSON cannot hold (NaN, ±inf) is refused with its
//! field path, as is anything else.

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use serde_json::{Map, Number, Value};

use crate::errors;

/// How deep objects and arrays may nest: serde_json's own limit when the CLI reads text.
const DEPTH_MAX: usize = 128;

/// `obj` as JSON; `root` names the whole value in errors (`scenario`, `sweep`, `design`).
///
/// # Errors
/// `InvalidInput` (a `ValueError`) for a non-finite float or nesting deeper than
/// [`DEPTH_MAX`], `TypeError` for a dict key that is not a string or an object JSON has no
/// form for; each names the field path (`kp[1]`, `[2].reference.times[0]`).
pub fn value(obj: &Bound<'_, PyAny>, root: &str) -> PyResult<Value> {
    convert(obj, &mut Path::new(root), 0)
}

/// The field path being converted, written as the core writes it: `[2].kp[1]`.
struct Path {
    root: String,
    text: String,
}

impl Path {
    fn new(root: &str) -> Self {
        Path {
            root: root.into(),
            text: String::new(),
        }
    }

    fn shown(&self) -> &str {
        if self.text.is_empty() {
            &self.root
        } else {
            &self.text
        }
    }

    /// Runs `f` with `segment` appended (`.key` or `[i]`; no leading dot at the top level).
    fn with<T>(&mut self, segment: std::fmt::Arguments<'_>, f: impl FnOnce(&mut Self) -> T) -> T {
        let len = self.text.len();
        let segment = segment.to_string();
        if !self.text.is_empty() && !segment.starts_with('[') {
            self.text.push('.');
        }
        self.text.push_str(&segment);
        let out = f(self);
        self.text.truncate(len);
        out
    }
}

fn convert(obj: &Bound<'_, PyAny>, path: &mut Path, depth: usize) -> PyResult<Value> {
    if depth > DEPTH_MAX {
        return Err(errors::invalid_at(
            obj.py(),
            path.shown(),
            &format!("nested at most {DEPTH_MAX} levels deep"),
            "deeper",
        ));
    }
    if obj.is_none() {
        return Ok(Value::Null);
    }
    // bool before int: True is an int to Python.
    if let Ok(b) = obj.cast::<PyBool>() {
        return Ok(Value::Bool(b.is_true()));
    }
    if obj.is_instance_of::<PyInt>() {
        return integer(obj, path);
    }
    if obj.is_instance_of::<PyFloat>() {
        return float(obj.extract::<f64>()?, obj, path);
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(Value::String(s.to_str()?.to_owned()));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut map = Map::new();
        for (k, v) in d.iter() {
            let Ok(key) = k.cast::<PyString>() else {
                return Err(PyTypeError::new_err(format!(
                    "{}: keys must be strings, got {}",
                    path.shown(),
                    k.repr()?
                )));
            };
            let key = key.to_str()?.to_owned();
            let item = path.with(format_args!("{key}"), |p| convert(&v, p, depth + 1))?;
            map.insert(key, item);
        }
        return Ok(Value::Object(map));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let mut items = Vec::with_capacity(obj.len()?);
        for (i, item) in obj.try_iter()?.enumerate() {
            let item = item?;
            items.push(path.with(format_args!("[{i}]"), |p| convert(&item, p, depth + 1))?);
        }
        return Ok(Value::Array(items));
    }
    // NumPy arrays and scalars: their Python values (float64 → float, int64 → int, bool_ → bool).
    if obj.hasattr("tolist")? {
        let plain = obj.call_method0("tolist")?;
        if !plain.is(obj) {
            return convert(&plain, path, depth + 1);
        }
    }
    Err(PyTypeError::new_err(format!(
        "{}: {} has no JSON form (expected a dict, list, tuple, str, int, float, bool or None)",
        path.shown(),
        obj.get_type().name()?
    )))
}

/// An int as serde_json reads the same literal: i64, else u64, else the nearest f64.
fn integer(obj: &Bound<'_, PyAny>, path: &Path) -> PyResult<Value> {
    if let Ok(i) = obj.extract::<i64>() {
        return Ok(Value::Number(i.into()));
    }
    if let Ok(u) = obj.extract::<u64>() {
        return Ok(Value::Number(u.into()));
    }
    // Python rounds a big int to the nearest float, as serde_json does a long literal; past
    // f64's range it raises OverflowError, which becomes the non-finite refusal below.
    match obj
        .call_method0("__float__")
        .and_then(|f| f.extract::<f64>())
    {
        Ok(x) => float(x, obj, path),
        Err(_) => float(f64::INFINITY, obj, path),
    }
}

fn float(x: f64, obj: &Bound<'_, PyAny>, path: &Path) -> PyResult<Value> {
    match Number::from_f64(x) {
        Some(n) => Ok(Value::Number(n)),
        None => Err(errors::invalid_at(
            obj.py(),
            path.shown(),
            "a finite number (JSON has no NaN or infinity)",
            &obj.repr()?.to_string(),
        )),
    }
}
