//! JS values read back (objects, fields, arrays, thrown errors), JSON equality as JS numbers,
//! and the scenario the tests start from.

use js_sys::{Array, Float64Array, Reflect};
use wasm_bindgen::{JsCast, JsValue};

/// JSON → a plain JS object (serde_wasm_bindgen's default map is a `Map`; the API takes objects).
pub fn object(value: serde_json::Value) -> JsValue {
    js_sys::JSON::parse(&value.to_string()).unwrap()
}

pub fn get(o: &JsValue, key: &str) -> JsValue {
    Reflect::get(o, &JsValue::from_str(key)).unwrap()
}

pub fn floats(v: &JsValue) -> Vec<f64> {
    v.dyn_ref::<Float64Array>()
        .expect("a Float64Array")
        .to_vec()
}

pub fn joint(o: &JsValue, key: &str, i: u32) -> Vec<f64> {
    floats(&Array::from(&get(o, key)).get(i))
}

pub fn message(err: impl Into<JsValue>) -> String {
    let value: JsValue = err.into();
    let error = value.dyn_into::<js_sys::Error>().expect("a JS Error");
    String::from(error.message())
}

/// The `path`, `rule` and `value` a thrown `Error` carries (`None` where it has none).
pub fn fields(err: impl Into<JsValue>) -> [Option<String>; 3] {
    let value: JsValue = err.into();
    assert!(value.is_instance_of::<js_sys::Error>(), "a JS Error");
    ["path", "rule", "value"].map(|k| get(&value, k).as_string())
}

/// JSON equality with numbers compared as f64 (JS has no integers: 0 comes back as 0.0).
pub fn assert_same(a: &serde_json::Value, b: &serde_json::Value) {
    use serde_json::Value::*;
    match (a, b) {
        (Number(x), Number(y)) => assert_eq!(x.as_f64(), y.as_f64()),
        (Array(x), Array(y)) => {
            assert_eq!(x.len(), y.len());
            x.iter().zip(y).for_each(|(x, y)| assert_same(x, y));
        }
        (Object(x), Object(y)) => {
            assert_eq!(x.keys().collect::<Vec<_>>(), y.keys().collect::<Vec<_>>());
            x.iter().for_each(|(k, v)| assert_same(v, &y[k]));
        }
        _ => assert_eq!(a, b),
    }
}

pub fn scenario_json(mode: &str, controller: &str) -> serde_json::Value {
    serde_json::json!({"mode": mode, "controller": controller, "target": [0.7, 0.9],
                       "qdot0": [0.3, -0.2], "friction": [0.1, 0.0], "samples": 201})
}
