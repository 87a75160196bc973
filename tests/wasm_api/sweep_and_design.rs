//! The sweep and design exports: against the core, progress, control-rate axes, errors and
//! cancel.

use crate::js_values::{floats, get, message, object};
use js_sys::Array;
use sepa::web;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn sweep_export_matches_the_core_and_reports_progress() {
    let spec = serde_json::json!({"mode": "parallel", "d0": {"min": -3.0, "max": 3.0, "count": 3},
                                  "steps": {"min": 0.5, "max": 1.5, "count": 2}, "samples": 101});
    let calls = std::rc::Rc::new(std::cell::RefCell::new(Vec::<(f64, f64)>::new()));
    let sink = calls.clone();
    let progress =
        wasm_bindgen::closure::Closure::<dyn FnMut(f64, f64) -> bool>::new(move |d, t| {
            sink.borrow_mut().push((d, t));
            true
        });
    let f: &js_sys::Function = progress.as_ref().unchecked_ref();
    let out = web::sweep(object(spec.clone()), Some(f.clone())).unwrap();
    // Rows of 3 cells, 2 rows per law, 2 laws.
    assert_eq!(
        *calls.borrow(),
        vec![(3.0, 12.0), (6.0, 12.0), (9.0, 12.0), (12.0, 12.0)]
    );

    let core = sepa::sweep::run_json(spec.clone()).unwrap();
    assert_eq!(floats(&get(&out, "d0")), core.d0);
    assert_eq!(floats(&get(&out, "steps")), core.steps);
    let maps = Array::from(&get(&out, "maps"));
    assert_eq!(maps.length() as usize, core.maps.len());
    for (i, m) in core.maps.iter().enumerate() {
        let js_map = maps.get(i as u32);
        assert_eq!(
            get(&js_map, "controller"),
            JsValue::from_str(m.controller.name())
        );
        assert_eq!(floats(&get(&js_map, "overshootPct")), m.overshoot_pct);
        assert_eq!(floats(&get(&js_map, "peakTorque")), m.peak_torque);
        let extra: Vec<f64> = m.extra_crossings.iter().map(|&n| n as f64).collect();
        assert_eq!(floats(&get(&js_map, "extraCrossings")), extra);
        let settle = floats(&get(&js_map, "settlingTime"));
        for (a, b) in settle.iter().zip(&m.settling_time) {
            assert_eq!(a.is_nan(), b.is_none());
            if let Some(b) = b {
                assert_eq!(a, b);
            }
        }
    }
    // What a worker posts back reads back as the core's result (drawUniformity draws that).
    let mut expected = core.clone();
    expected
        .maps
        .iter_mut()
        .for_each(|m| m.stats = Default::default());
    assert_eq!(web::sweep_from_js(&out).unwrap(), expected);
}

#[wasm_bindgen_test]
fn a_sweep_over_control_rates_names_its_axis_and_reads_back() {
    let spec = serde_json::json!({"mode": "parallel", "controllers": ["npd"], "tEnd": 2,
                                  "samples": 41, "d0": {"min": -1.0, "max": 1.0, "count": 2},
                                  "yAxis": {"quantity": "controlRate", "values": [100, 400]}});
    let out = web::sweep(object(spec.clone()), None).unwrap();
    let axis = get(&out, "yAxis");
    assert_eq!(get(&axis, "quantity"), JsValue::from_str("controlRate"));
    assert_eq!(floats(&get(&axis, "values")), vec![100.0, 400.0]);
    assert_eq!(floats(&get(&out, "steps")), vec![1.0, 1.0]);
    let mut core = sepa::sweep::run_json(spec).unwrap();
    core.maps
        .iter_mut()
        .for_each(|m| m.stats = Default::default());
    assert_eq!(web::sweep_from_js(&out).unwrap(), core);
    // A result from before the yAxis reads back with its steps as the rows.
    let old = object(
        serde_json::json!({"mode": "serial", "direction": [1, -1], "tEnd": 10, "samples": 11,
                           "d0": [0.0], "steps": [0.5, 1.0], "maps": [{"controller": "pd",
                           "overshootPct": [1.0, 2.0], "settlingTime": [1.0, 1.0],
                           "peakTorque": [1.0, 1.0], "extraCrossings": [0, 0]}]}),
    );
    let read = web::sweep_from_js(&old).unwrap();
    assert_eq!(read.y_axis.quantity, sepa::sweep::Quantity::Step);
    assert_eq!(read.y_axis.values, vec![0.5, 1.0]);
    let bad = object(
        serde_json::json!({"mode": "serial", "direction": [1, -1], "tEnd": 10, "samples": 11,
                           "d0": [0.0], "steps": [0.5, 1.0],
                           "yAxis": {"quantity": "controlRate", "values": [100]}, "maps": []}),
    );
    assert_eq!(
        message(web::sweep_from_js(&bad).unwrap_err()),
        "sweep result: yAxis.values must have one value per row (2), got 1"
    );
}

#[wasm_bindgen_test]
fn sweep_errors_and_cancel() {
    let err = web::sweep(
        object(serde_json::json!({"mode": "serial", "kv": [-1, 1]})),
        None,
    )
    .unwrap_err();
    assert_eq!(message(err), "kv[0] must be ≥ 0, got -1");
    let stop = wasm_bindgen::closure::Closure::<dyn FnMut(f64, f64) -> bool>::new(|_, _| false);
    let spec = serde_json::json!({"mode": "serial", "d0": {"min": 0.0, "max": 1.0, "count": 2},
                                  "steps": {"min": 0.5, "max": 1.0, "count": 2}, "samples": 51});
    let err = web::sweep(
        object(spec),
        Some(stop.as_ref().unchecked_ref::<js_sys::Function>().clone()),
    )
    .unwrap_err();
    assert_eq!(message(err), "sweep cancelled after 2 of 8 cells");
    let bad = object(
        serde_json::json!({"mode": "serial", "direction": [1, -1], "tEnd": 10, "samples": 11,
                                        "d0": [0.0, 1.0], "steps": [0.5], "maps": [{"controller": "pd",
                                        "overshootPct": [1.0], "settlingTime": [1.0], "peakTorque": [1.0],
                                        "extraCrossings": [0]}]}),
    );
    assert_eq!(
        message(web::sweep_from_js(&bad).unwrap_err()),
        "sweep result: every map needs d0.length · steps.length = 2 cells"
    );
}

#[wasm_bindgen_test]
fn design_export_matches_the_core_reports_progress_and_throws_the_cli_message() {
    let spec = serde_json::json!({"mode": "parallel", "law": "pd", "budget": 10,
        "d0": {"min": 0.5, "max": 0.5, "count": 1}, "steps": {"min": 0.5, "max": 0.5, "count": 1}});
    let calls = std::rc::Rc::new(std::cell::RefCell::new(Vec::<(f64, f64, f64)>::new()));
    let sink = calls.clone();
    let progress =
        wasm_bindgen::closure::Closure::<dyn FnMut(f64, f64, f64) -> bool>::new(move |d, t, b| {
            sink.borrow_mut().push((d, t, b));
            true
        });
    let f: &js_sys::Function = progress.as_ref().unchecked_ref();
    let out = web::design(object(spec.clone()), Some(f.clone())).unwrap();
    let core = sepa::design::run_json(spec.clone()).unwrap();
    let json: serde_json::Value =
        serde_json::from_str(&String::from(js_sys::JSON::stringify(&out).unwrap())).unwrap();
    assert_eq!(json, serde_json::to_value(&core).unwrap());
    let calls = calls.borrow();
    assert_eq!(
        calls.iter().map(|c| (c.0, c.1)).collect::<Vec<_>>(),
        vec![(5.0, 10.0), (10.0, 10.0)]
    );
    assert_eq!(calls[0].2, core.history[4]);
    assert_eq!(calls[1].2, core.history[9]);

    let err = web::design(
        object(serde_json::json!({"mode": "parallel", "free": {"kp": {"min": 5, "max": 2}}})),
        None,
    )
    .unwrap_err();
    let cli = sepa::design::parse(serde_json::json!({"mode": "parallel",
        "free": {"kp": {"min": 5, "max": 2}}}))
    .unwrap_err()
    .to_string();
    assert_eq!(message(err), cli);
    let stop =
        wasm_bindgen::closure::Closure::<dyn FnMut(f64, f64, f64) -> bool>::new(|_, _, _| false);
    let err = web::design(
        object(spec),
        Some(stop.as_ref().unchecked_ref::<js_sys::Function>().clone()),
    )
    .unwrap_err();
    assert_eq!(message(err), "design cancelled after 5 of 10 evaluations");
}
