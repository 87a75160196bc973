//! The permalink exports under Node (`wasm-pack test --node -- --test wasm_link`): `toQuery`
//! writes what the core's grammar writes, `fromQuery` reads it back field for field with its
//! refusals, and a state the grammar does not know throws with the field's path.
//!
//! No browser-only `wasm_bindgen_test_configure!` here: it would make the Node runner skip
//! the whole suite silently.
#![cfg(target_arch = "wasm32")]

use js_sys::Reflect;
use sepa::permalink::{self, ViewState};
use sepa::web;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

/// JSON → a plain JS object, as the page's state is.
fn object(value: &serde_json::Value) -> JsValue {
    js_sys::JSON::parse(&value.to_string()).unwrap()
}

/// A JS value → JSON, as the page would send it back.
fn json(value: &JsValue) -> serde_json::Value {
    serde_json::from_str(&String::from(js_sys::JSON::stringify(value).unwrap())).unwrap()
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

/// The field path a thrown `Error` carries.
fn path(err: &JsValue) -> Option<String> {
    Reflect::get(err, &"path".into()).unwrap().as_string()
}

/// A view state away from its defaults in every kind of field.
fn linked() -> &'static str {
    "?mode=serial&kp=12.5,9&kv=4.5,3.25&lambda=3,2&k=2,8&steps=0.5,1.25&direction=-1,0&q0=0,0.12345678901234568&tend=6\
     &c1=npd&c2=pd&c2.kv=9,8.5&c2.label=PD%2C%20Kv%20%3D%209%20%26%208.5&c3=lewis&c3.beta=2.5,1.5\
     &torqueLimit=20,25,30&controlRate=500&encoder=4096&velocityFilterHz=50&delay=1\
     &reference=doublePulse&width=0.4&gap=0.8&load=1,-0.5&disturbances=6,0.25,3,-2\
     &embed=1&view=phase&mapScale=per&mapDirection=1,-1&mapAxis=controlRate"
}

#[wasm_bindgen_test]
fn from_query_reads_the_cores_view_state_and_to_query_writes_it_back() {
    let reading = web::from_query(linked()).unwrap();
    let state = Reflect::get(&reading, &"state".into()).unwrap();
    let refusals = Reflect::get(&reading, &"refusals".into()).unwrap();
    assert_eq!(json(&refusals), serde_json::json!([]));
    let native = permalink::from_query(linked()).state;
    // Field for field (JS numbers come back as JSON integers where whole: compare as states).
    assert_eq!(
        serde_json::from_value::<ViewState>(json(&state)).unwrap(),
        native
    );
    let fields = json(&state).as_object().unwrap().len();
    let native_fields = serde_json::to_value(&native)
        .unwrap()
        .as_object()
        .unwrap()
        .len();
    assert_eq!(
        fields, native_fields,
        "every field of the view state, none more"
    );
    // The state as JS holds it (nulls for what is off) goes back to the same query.
    assert_eq!(
        web::to_query(state.clone()).unwrap(),
        permalink::to_query(&native)
    );
    assert_eq!(web::to_query(state).unwrap(), linked(), "the page order");
    let default = web::from_query("").unwrap();
    let state = Reflect::get(&default, &"state".into()).unwrap();
    assert_eq!(
        serde_json::from_value::<ViewState>(json(&state)).unwrap(),
        ViewState::default()
    );
    assert_eq!(
        json(&state)["torqueLimit"],
        serde_json::Value::Null,
        "off is null"
    );
}

#[wasm_bindgen_test]
fn a_broken_link_reads_with_its_refusals_and_a_broken_state_throws_its_path() {
    let reading = web::from_query("?kp=9,x&c2=foo&foo=1").unwrap();
    let refusals = json(&Reflect::get(&reading, &"refusals".into()).unwrap());
    assert_eq!(
        refusals,
        serde_json::json!([
            {"path": "kp", "param": "kp", "text": "the link's kp=“9,x” is not two numbers (“x” is not a number)", "fallback": "using the default"},
            {"path": "contenders[0].law", "param": "c2", "text": "the link's c2=“foo” is not one of npd, pd, pid, seraji, armstrong, lewis", "fallback": "using npd"},
            {"path": "", "param": "foo", "text": "the link's foo=“1” is not a parameter of the playground's links", "fallback": "ignored"},
        ])
    );
    let given = json(&Reflect::get(&reading, &"given".into()).unwrap());
    assert_eq!(
        given,
        serde_json::json!({"kp": "9,x", "c2": "foo", "foo": "1"})
    );
    let err: JsValue = web::to_query(object(&serde_json::json!({"kp": [9, null]})))
        .unwrap_err()
        .into();
    assert_eq!(path(&err).as_deref(), Some("kp[1]"));
    assert_eq!(message(err), "kp[1]: invalid type: null, expected f64");
    let err: JsValue = web::to_query(object(&serde_json::json!({"controller": "pd"})))
        .unwrap_err()
        .into();
    assert_eq!(path(&err).as_deref(), Some("controller"));
    assert!(message(err).starts_with("controller: unknown field `controller`"));
}
