//! The wasm facade's robot exports under Node (`wasm-pack test --node -- --test wasm_robot`,
//! SPEC §17): `robotDefaults`, and `linkagePose`, `inverseKinematics` and `criticallyDampedKv`
//! with a scenario's `robot` object, each against the core, with their error paths; the arm's
//! result through `simulate` (its two motors by name).
//!
//! No browser-only `wasm_bindgen_test_configure!` here: it would make the Node runner skip
//! the whole suite silently.
#![cfg(target_arch = "wasm32")]

use js_sys::{Array, Reflect};
use sepa::linkage::Geometry;
use sepa::robot::{Mode, Robot, RobotFields};
use sepa::web;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

fn object(value: serde_json::Value) -> JsValue {
    js_sys::JSON::parse(&value.to_string()).unwrap()
}

fn get(o: &JsValue, key: &str) -> JsValue {
    Reflect::get(o, &JsValue::from_str(key)).unwrap()
}

fn point(o: &JsValue, key: &str) -> Vec<f64> {
    Array::from(&get(o, key))
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect()
}

fn message(err: impl Into<JsValue>) -> String {
    let value: JsValue = err.into();
    let error = value.dyn_into::<js_sys::Error>().expect("a JS Error");
    String::from(error.message())
}

fn json(v: &JsValue) -> serde_json::Value {
    serde_json::from_str(&String::from(js_sys::JSON::stringify(v).unwrap())).unwrap()
}

/// The core's robot of `mode` with `fields`.
fn robot(mode: Mode, fields: serde_json::Value) -> Robot {
    let fields: RobotFields = serde_json::from_value(fields).unwrap();
    Robot {
        model: fields.model(mode).unwrap(),
        ..Robot::new(mode)
    }
}

#[wasm_bindgen_test]
fn the_schema_lists_each_modes_robot_fields_with_labels_and_defaults() {
    let schema = json(&web::schema().unwrap());
    let modes = schema["modes"].as_array().unwrap();
    let names: Vec<&str> = modes.iter().map(|m| m["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["parallel", "redundant", "serial", "arm"]);
    for (m, mode) in modes.iter().zip(Mode::EVERY) {
        let defaults = serde_json::to_value(RobotFields::defaults(mode)).unwrap();
        let fields = m["robot"].as_array().unwrap();
        let names: Vec<&str> = fields.iter().map(|f| f["name"].as_str().unwrap()).collect();
        assert_eq!(names, RobotFields::names(mode), "{mode:?}");
        for f in fields {
            let name = f["name"].as_str().unwrap();
            let want: Vec<f64> = match &defaults[name] {
                serde_json::Value::Array(v) => v.iter().map(|x| x.as_f64().unwrap()).collect(),
                v => vec![v.as_f64().unwrap()],
            };
            let got: Vec<f64> = f["default"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            assert_eq!(got, want, "{mode:?} {name}");
            assert_eq!(
                f["labels"].as_array().unwrap().len(),
                want.len(),
                "{name}: a label per entry"
            );
        }
    }
    let arm = &modes[3];
    let motors: Vec<&str> = arm["motors"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["name"].as_str().unwrap())
        .collect();
    assert_eq!(motors, ["shoulder", "elbow"]);
    assert_eq!(
        arm["robot"][0]["labels"],
        serde_json::json!(["Mass 1", "Mass 2"])
    );
    assert_eq!(
        modes[2]["robot"][0]["default"],
        serde_json::json!([3.156, 1.164])
    );
    let field = |name: &str| {
        schema["fields"]
            .as_array()
            .unwrap()
            .iter()
            .find(|f| f["name"] == name)
            .cloned()
            .unwrap()
    };
    assert_eq!(field("robot")["type"], "robot");
    assert_eq!(field("gravityCompensation")["type"], "boolean | null");
    assert_eq!(field("torqueLimit")["type"], "number[] | null");
}

#[wasm_bindgen_test]
fn the_arms_pose_and_inverse_kinematics_take_its_lengths() {
    let fields = serde_json::json!({"lengths": [0.8, 0.5]});
    let geometry = Geometry::of(&robot(Mode::Arm, fields.clone()));
    let q = [0.4, 1.1];
    let pose = web::linkage_pose("arm", q.to_vec(), object(fields.clone())).unwrap();
    let core = geometry.pose(q);
    for (key, want) in [("A", core.a), ("C", core.c), ("P", core.p)] {
        assert_eq!(point(&pose, key), want.to_vec(), "{key}");
    }
    // The tip at l1·(cos q1, sin q1) + l2·(cos(q1 + q2), sin(q1 + q2)).
    let tip = [
        0.8 * q[0].cos() + 0.5 * (q[0] + q[1]).cos(),
        0.8 * q[0].sin() + 0.5 * (q[0] + q[1]).sin(),
    ];
    let p = point(&pose, "P");
    assert!((p[0] - tip[0]).abs() < 1e-15 && (p[1] - tip[1]).abs() < 1e-15);
    // Back to q from the tip, the elbow side of qNear kept.
    let ik =
        web::inverse_kinematics("arm", p.clone(), vec![0.0, 1.0], object(fields.clone())).unwrap();
    let back = point(&ik, "q");
    assert!(
        (back[0] - q[0]).abs() < 1e-12 && (back[1] - q[1]).abs() < 1e-12,
        "{back:?}"
    );
    assert_eq!(get(&ik, "clamped"), JsValue::FALSE);
    let mirrored =
        web::inverse_kinematics("arm", p, vec![0.0, -1.0], object(fields.clone())).unwrap();
    assert!(point(&mirrored, "q")[1] < 0.0, "the other elbow side");
    // Beyond l1 + l2 = 1.3 m, clamped just inside.
    let far =
        web::inverse_kinematics("arm", vec![1.5, 0.0], vec![0.0, 1.0], object(fields)).unwrap();
    assert_eq!(get(&far, "clamped"), JsValue::TRUE);
    let reached = point(&far, "p");
    assert!(reached[0] < 1.3 && reached[0] > 1.29, "{reached:?}");
    // The SEPA's link length scales its linkage.
    let scaled =
        web::linkage_pose("serial", q.to_vec(), object(serde_json::json!({"link": 2}))).unwrap();
    let unit = sepa::linkage::pose(Mode::Serial, q);
    assert_eq!(point(&scaled, "P"), vec![2.0 * unit.p[0], 2.0 * unit.p[1]]);
}

#[wasm_bindgen_test]
fn critically_damped_kv_takes_the_robot_and_a_refused_field_names_its_path() {
    let fields = serde_json::json!({"masses": [2, 1]});
    let kv = web::critically_damped_kv("arm", vec![9.0, 9.0], object(fields.clone())).unwrap();
    let core = sepa::controller::critically_damped_kv_of(&robot(Mode::Arm, fields), [9.0; 2]);
    assert_eq!(kv, core.to_vec());
    let default = web::critically_damped_kv("arm", vec![9.0, 9.0], JsValue::NULL).unwrap();
    assert!(
        kv[0] > default[0],
        "a heavier first link needs more damping: {kv:?} {default:?}"
    );
    let refused = web::linkage_pose(
        "parallel",
        vec![0.0, 1.0],
        object(serde_json::json!({"masses": [1, 2]})),
    )
    .unwrap_err();
    let value: JsValue = refused.into();
    assert_eq!(
        get(&value, "path").as_string().as_deref(),
        Some("robot.masses")
    );
    assert_eq!(
        message(value),
        "robot.masses must be absent in mode parallel: the SEPA takes inertia, coupling, link, \
         got [1, 2]"
    );
    assert_eq!(
        message(
            web::critically_damped_kv(
                "arm",
                vec![9.0, 9.0],
                object(serde_json::json!({"mass": 1}))
            )
            .unwrap_err()
        )
        .split(',')
        .next()
        .unwrap(),
        "robot.mass: unknown field `mass`"
    );
}

#[wasm_bindgen_test]
fn an_arm_result_has_its_two_motors_by_name() {
    let r = web::simulate(object(
        serde_json::json!({"mode": "arm", "target": [1, 0.5],
        "samples": 11, "robot": {"gravity": 0}}),
    ))
    .unwrap();
    let motors = get(&r, "motors");
    let keys: Vec<String> = js_sys::Object::keys(motors.unchecked_ref::<js_sys::Object>())
        .iter()
        .map(|k| k.as_string().unwrap())
        .collect();
    assert_eq!(keys, ["shoulder", "elbow"]);
    let core = sepa::simulate(&sepa::Scenario {
        samples: 11,
        robot: RobotFields {
            gravity: Some(0.0),
            ..RobotFields::default()
        },
        ..sepa::Scenario::new(Mode::Arm, [1.0, 0.5])
    })
    .unwrap();
    let shoulder = get(&motors, "shoulder")
        .dyn_into::<js_sys::Float64Array>()
        .unwrap()
        .to_vec();
    assert_eq!(&shoulder, core.motors.named("shoulder").unwrap());
}
