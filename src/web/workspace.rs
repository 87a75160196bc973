//! The workspace exports of the wasm facade: the uniformity sweep (`sweep`, its result read
//! back by `sweep_from_js`, drawn by `drawUniformity`) and the gain design (`design`). The JS
//! shapes are documented in the parent module.

use super::*;
use crate::sweep::{SweepMap, SweepResult};
use js_sys::{Object, Reflect};

/// Runs a uniformity sweep spec (`{mode, controllers, kp, kv, lambda, k, direction, d0: {min,
/// max, count}, steps: {…}, tEnd, samples, …}`). `progress(done, total)` is called after each
/// row of cells; returning `false` (or throwing) cancels the sweep.
///
/// # Errors
/// An `Error` naming the field for an invalid spec, the failing cell and time for a numerical
/// failure, or `sweep cancelled …`.
#[wasm_bindgen]
pub fn sweep(spec: JsValue, progress: Option<js_sys::Function>) -> Result<JsValue, Thrown> {
    let sweep = crate::sweep::parse(to_json(spec)?).map_err(thrown)?;
    let result = sweep
        .run_with_progress(|done, total| match &progress {
            None => true,
            Some(f) => f
                .call2(
                    &JsValue::NULL,
                    &(done as f64).into(),
                    &(total as f64).into(),
                )
                .map(|v| v.as_bool() != Some(false))
                .unwrap_or(false),
        })
        .map_err(thrown)?;
    sweep_to_js(&result)
}

/// Runs a gain design spec (`{mode, law, free, d0, steps, direction, overshootPct, peakTorque,
/// conditions, budget, seed}`, SPEC §13). `progress(evaluations, budget, bestSoFar)` is called
/// every few evaluations; returning `false` (or throwing) cancels the design.
///
/// # Errors
/// An `Error` with the CLI's message: the field path for an invalid spec, the failing
/// verification cell, or `design cancelled …`.
#[wasm_bindgen]
pub fn design(spec: JsValue, progress: Option<js_sys::Function>) -> Result<JsValue, Thrown> {
    let design = crate::design::parse(to_json(spec)?).map_err(thrown)?;
    let answer =
        crate::design::design_with_progress(&design, |done, total, best| match &progress {
            None => true,
            Some(f) => f
                .call3(
                    &JsValue::NULL,
                    &(done as f64).into(),
                    &(total as f64).into(),
                    &best.into(),
                )
                .map(|v| v.as_bool() != Some(false))
                .unwrap_or(false),
        })
        .map_err(thrown)?;
    serialize(&answer)
}

fn sweep_to_js(r: &SweepResult) -> Result<JsValue, Thrown> {
    let o = Object::new();
    set(&o, "mode", &JsValue::from_str(r.mode.name()));
    set(&o, "direction", &serialize(&r.direction)?);
    set(&o, "tEnd", &JsValue::from_f64(r.t_end));
    set(&o, "samples", &JsValue::from_f64(r.samples as f64));
    set(&o, "d0", &series(&r.d0));
    set(&o, "steps", &series(&r.steps));
    let y_axis = Object::new();
    set(
        &y_axis,
        "quantity",
        &JsValue::from_str(r.y_axis.quantity.name()),
    );
    set(&y_axis, "values", &series(&r.y_axis.values));
    set(&o, "yAxis", &y_axis);
    let maps = Array::new();
    for m in &r.maps {
        let map = Object::new();
        set(&map, "controller", &JsValue::from_str(m.controller.name()));
        set(&map, "overshootPct", &series(&m.overshoot_pct));
        set(&map, "settlingTime", &series(&m.settling_time_or_nan()));
        set(&map, "peakTorque", &series(&m.peak_torque));
        let extra: Vec<f64> = m.extra_crossings.iter().map(|&n| n as f64).collect();
        set(&map, "extraCrossings", &series(&extra));
        set(&map, "stats", &serialize(&m.stats)?);
        set(&map, "contender", &JsValue::from_str(&m.contender));
        // Always present (empty when every cell ran), so the page need not test for it.
        set(&map, "failed", &serialize(&m.failed)?);
        maps.push(&map);
    }
    set(&o, "maps", &maps);
    Ok(o.into())
}

/// Reads back what `sweep` returned (typed or plain arrays), e.g. after a `postMessage`.
///
/// # Errors
/// A missing field, an unknown mode or law, or maps whose length is not d0 × steps.
pub fn sweep_from_js(value: &JsValue) -> Result<SweepResult, Thrown> {
    let field = |o: &JsValue, key: &str| -> Result<JsValue, Thrown> {
        let v = Reflect::get(o, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED);
        if v.is_undefined() || v.is_null() {
            Err(Thrown::new(&format!("sweep result: missing field `{key}`")))
        } else {
            Ok(v)
        }
    };
    let floats = |v: JsValue| -> Result<Vec<f64>, Thrown> {
        if v.is_instance_of::<Float64Array>() || Array::is_array(&v) {
            Ok(Float64Array::new(&v).to_vec())
        } else {
            Err(Thrown::new("sweep result: expected arrays of numbers"))
        }
    };
    let counts = |v: JsValue| -> Result<Vec<i64>, Thrown> {
        floats(v)?
            .into_iter()
            .map(|n| {
                (n.fract() == 0.0 && n.abs() <= 1e15)
                    .then_some(n as i64)
                    .ok_or_else(|| {
                        Thrown::new(&format!(
                            "sweep result: extraCrossings must hold whole numbers, got {n}"
                        ))
                    })
            })
            .collect()
    };
    let named = |v: JsValue, key: &str| -> Result<serde_json::Value, Thrown> {
        v.as_string()
            .map(serde_json::Value::String)
            .ok_or_else(|| Thrown::new(&format!("sweep result: `{key}` must be a string")))
    };
    let direction = floats(field(value, "direction")?)?;
    let mut maps = Vec::new();
    for m in Array::from(&field(value, "maps")?).iter() {
        let controller: crate::controller::Law =
            from_name(named(field(&m, "controller")?, "controller")?)?;
        maps.push(SweepMap {
            controller,
            overshoot_pct: floats(field(&m, "overshootPct")?)?,
            settling_time: floats(field(&m, "settlingTime")?)?
                .into_iter()
                .map(|t| t.is_finite().then_some(t))
                .collect(),
            peak_torque: floats(field(&m, "peakTorque")?)?,
            extra_crossings: counts(field(&m, "extraCrossings")?)?,
            stats: Default::default(),
            contender: Reflect::get(&m, &JsValue::from_str("contender"))
                .ok()
                .and_then(|v| v.as_string())
                .unwrap_or_else(|| controller.name().to_string()),
            failed: failed_cells(&m)?,
        });
    }
    let steps = floats(field(value, "steps")?)?;
    // A result from before the yAxis: its rows are the steps.
    let y = Reflect::get(value, &JsValue::from_str("yAxis")).unwrap_or(JsValue::UNDEFINED);
    let y_axis = if y.is_undefined() || y.is_null() {
        crate::sweep::YAxis {
            quantity: crate::sweep::Quantity::Step,
            values: steps.clone(),
        }
    } else {
        crate::sweep::YAxis {
            quantity: from_name(named(field(&y, "quantity")?, "yAxis.quantity")?)?,
            values: floats(field(&y, "values")?)?,
        }
    };
    let result = SweepResult {
        mode: from_name(named(field(value, "mode")?, "mode")?)?,
        direction: [
            direction.first().copied().unwrap_or(0.0),
            direction.get(1).copied().unwrap_or(0.0),
        ],
        t_end: field(value, "tEnd")?.as_f64().unwrap_or(f64::NAN),
        samples: field(value, "samples")?.as_f64().unwrap_or(0.0) as usize,
        d0: floats(field(value, "d0")?)?,
        steps,
        y_axis,
        maps,
    };
    if result.y_axis.values.len() != result.steps.len() {
        return Err(Thrown::new(&format!(
            "sweep result: yAxis.values must have one value per row ({}), got {}",
            result.steps.len(),
            result.y_axis.values.len()
        )));
    }
    let cells = result.d0.len() * result.steps.len();
    if result.maps.iter().any(|m| {
        m.overshoot_pct.len() != cells
            || m.settling_time.len() != cells
            || m.peak_torque.len() != cells
            || m.extra_crossings.len() != cells
    }) {
        return Err(Thrown::new(&format!(
            "sweep result: every map needs d0.length · steps.length = {cells} cells"
        )));
    }
    if let Some(f) = result
        .maps
        .iter()
        .flat_map(|m| &m.failed)
        .find(|f| f.index >= cells)
    {
        return Err(Thrown::new(&format!(
            "sweep result: failed cell index {} is not below {cells}",
            f.index
        )));
    }
    Ok(result)
}

/// A map's `failed` list (`[{index, message}]`; absent or null: none).
fn failed_cells(map: &JsValue) -> Result<Vec<crate::sweep::FailedCell>, Thrown> {
    let v = Reflect::get(map, &JsValue::from_str("failed")).unwrap_or(JsValue::UNDEFINED);
    if v.is_undefined() || v.is_null() {
        return Ok(Vec::new());
    }
    let wrong = || Thrown::new("sweep result: `failed` must be a list of {index, message}");
    if !Array::is_array(&v) {
        return Err(wrong());
    }
    Array::from(&v)
        .iter()
        .map(|f| {
            let index = Reflect::get(&f, &JsValue::from_str("index"))
                .ok()
                .and_then(|i| i.as_f64())
                .filter(|i| i.fract() == 0.0 && *i >= 0.0)
                .ok_or_else(wrong)?;
            let message = Reflect::get(&f, &JsValue::from_str("message"))
                .ok()
                .and_then(|m| m.as_string())
                .ok_or_else(wrong)?;
            Ok(crate::sweep::FailedCell {
                index: index as usize,
                message,
            })
        })
        .collect()
}

fn from_name<T: serde::de::DeserializeOwned>(v: serde_json::Value) -> Result<T, Thrown> {
    serde_json::from_value(v).map_err(|e| Thrown::new(&format!("sweep result: {e}")))
}

/// Draws a sweep result (from `sweep`) on `canvas` at `scale` = devicePixelRatio, one heat map
/// per contender on one shared colour scale or, with `colours` = `"per"`, one per map (default
/// `"shared"`), and returns `[{controller, contender, x: {start, end}, y: {start, end}, rows,
/// labels}]`: each heat map's plotting area in canvas pixels, the pixel row of each row edge and
/// the flat configurations' labels drawn on it (`{text, x, y}`, their boxes, no two meeting).
///
/// # Errors
/// A malformed result, a colour scale other than `shared` or `per`, or a drawing failure (e.g.
/// a canvas too small for the maps).
#[wasm_bindgen(js_name = drawUniformity)]
pub fn draw_uniformity(
    canvas: HtmlCanvasElement,
    result: JsValue,
    scale: f64,
    colours: Option<String>,
) -> Result<JsValue, Thrown> {
    let result = sweep_from_js(&result)?;
    let colours = match colours.as_deref() {
        None => charts::colour_scale::ColourScale::Shared,
        Some(name) => name.parse().map_err(js_error)?,
    };
    let backend =
        BatchedCanvas::new(canvas).ok_or_else(|| Thrown::new("the canvas has no 2D context"))?;
    let options = charts::uniformity::MapOptions { scale, colours };
    let layout =
        charts::uniformity::draw_uniformity_with(&backend.into_drawing_area(), &result, &options)
            .map_err(js_error)?;
    serialize(&layout)
}

fn series(values: &[f64]) -> JsValue {
    Float64Array::from(values).into()
}
