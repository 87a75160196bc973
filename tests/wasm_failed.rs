//! The wasm facade's failed cells under Node (`wasm-pack test --node -- --test wasm_failed`):
//! a sweep whose cells reach their step cap lists them in each map's `failed`, with NaN
//! numbers, and what a worker posts back reads back as the core's result; a malformed `failed`
//! is refused with its reason.
//!
//! No browser-only `wasm_bindgen_test_configure!` here: it would make the Node runner skip
//! the whole suite silently.
#![cfg(target_arch = "wasm32")]

use js_sys::{Array, Float64Array, Reflect};
use sepa::web;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

fn object(value: serde_json::Value) -> JsValue {
    js_sys::JSON::parse(&value.to_string()).unwrap()
}

fn get(o: &JsValue, key: &str) -> JsValue {
    Reflect::get(o, &JsValue::from_str(key)).unwrap()
}

fn floats(v: &JsValue) -> Vec<f64> {
    v.dyn_ref::<Float64Array>()
        .expect("a Float64Array")
        .to_vec()
}

fn message(err: impl Into<JsValue>) -> String {
    let value: JsValue = err.into();
    String::from(
        value
            .dyn_into::<js_sys::Error>()
            .expect("a JS Error")
            .message(),
    )
}

/// A 3 × 2 PD map whose cells may attempt 45 integrator steps: some fail, some do not.
fn capped() -> serde_json::Value {
    serde_json::json!({"mode": "parallel", "controllers": ["pd"], "maxSteps": 45,
        "d0": {"min": -3.0, "max": 3.0, "count": 3}, "steps": {"min": 0.2, "max": 2.0, "count": 2}})
}

#[wasm_bindgen_test]
fn failed_cells_cross_the_boundary_and_read_back() {
    let core = sepa::sweep::run_json(capped()).unwrap();
    let out = web::sweep(object(capped()), None).unwrap();
    let map = Array::from(&get(&out, "maps")).get(0);
    let failed = Array::from(&get(&map, "failed"));
    let want = &core.maps[0].failed;
    assert!(!want.is_empty() && want.len() < 6, "{want:?}");
    assert_eq!(failed.length() as usize, want.len());
    let overshoot = floats(&get(&map, "overshootPct"));
    for (f, w) in failed.iter().zip(want) {
        assert_eq!(get(&f, "index").as_f64(), Some(w.index as f64));
        assert_eq!(
            get(&f, "message").as_string().as_deref(),
            Some(w.message.as_str())
        );
        assert!(overshoot[w.index].is_nan());
    }
    // Read back: the same failures, the same numbers (NaN where failed).
    let read = web::sweep_from_js(&out).unwrap();
    assert_eq!(read.maps[0].failed, *want);
    let same = |a: &[f64], b: &[f64]| {
        a.len() == b.len()
            && a.iter()
                .zip(b)
                .all(|(x, y)| x == y || (x.is_nan() && y.is_nan()))
    };
    assert!(same(
        &read.maps[0].overshoot_pct,
        &core.maps[0].overshoot_pct
    ));
    assert!(same(&read.maps[0].peak_torque, &core.maps[0].peak_torque));
    assert_eq!(read.maps[0].settling_time, core.maps[0].settling_time);
    // A map without failures has an empty list.
    let clean = web::sweep(
        object(serde_json::json!({"mode": "parallel", "controllers": ["pd"],
            "d0": {"min": -1.0, "max": 1.0, "count": 2}, "steps": {"min": 0.5, "max": 1.0, "count": 1}})),
        None,
    )
    .unwrap();
    let clean_map = Array::from(&get(&clean, "maps")).get(0);
    assert_eq!(Array::from(&get(&clean_map, "failed")).length(), 0);
}

#[wasm_bindgen_test]
fn a_malformed_failed_list_is_refused() {
    let result = |failed: serde_json::Value| {
        object(
            serde_json::json!({"mode": "serial", "direction": [1, -1], "tEnd": 10,
            "samples": 11, "d0": [0.0], "steps": [0.5, 1.0], "maps": [{"controller": "pd",
            "overshootPct": [1.0, 2.0], "settlingTime": [1.0, 1.0], "peakTorque": [1.0, 1.0],
            "extraCrossings": [0, 0], "failed": failed}]}),
        )
    };
    let ok = web::sweep_from_js(&result(serde_json::json!([{"index": 1, "message": "m"}])));
    assert_eq!(ok.unwrap().maps[0].failed[0].index, 1);
    assert_eq!(
        message(
            web::sweep_from_js(&result(serde_json::json!([{"index": 2, "message": "m"}])))
                .unwrap_err()
        ),
        "sweep result: failed cell index 2 is not below 2"
    );
    for bad in [
        serde_json::json!({"index": 0}),
        serde_json::json!([{"index": -1, "message": "m"}]),
        serde_json::json!([{"index": 0.5, "message": "m"}]),
        serde_json::json!([{"index": 0}]),
    ] {
        assert_eq!(
            message(web::sweep_from_js(&result(bad.clone())).unwrap_err()),
            "sweep result: `failed` must be a list of {index, message}",
            "{bad}"
        );
    }
}
