//! The linkage exports against the core, and their errors.

use crate::js_values::{get, message};
use js_sys::Array;
use sepa::robot::Mode;
use sepa::web;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn linkage_exports_match_the_core_and_throw_errors() {
    use std::f64::consts::FRAC_PI_2;
    let point = |o: &JsValue, key: &str| -> Vec<f64> {
        Array::from(&get(o, key))
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect()
    };
    for (name, mode) in [
        ("parallel", Mode::Parallel),
        ("redundant", Mode::Redundant),
        ("serial", Mode::Serial),
    ] {
        let q = [0.3, 0.3 + FRAC_PI_2];
        let pose = web::linkage_pose(name, q.to_vec(), JsValue::UNDEFINED).unwrap();
        let core = sepa::linkage::pose(mode, q);
        for (key, want) in [
            ("A", core.a),
            ("B", core.b),
            ("C", core.c),
            ("D", core.d),
            ("P", core.p),
        ] {
            assert_eq!(point(&pose, key), want.to_vec(), "{name} {key}");
        }
        let ik = web::inverse_kinematics(name, core.p.to_vec(), vec![0.0, 1.0], JsValue::UNDEFINED)
            .unwrap();
        let back = sepa::linkage::inverse_kinematics(mode, core.p, [0.0, 1.0]).unwrap();
        assert_eq!(point(&ik, "q"), back.q.to_vec());
        assert_eq!(point(&ik, "p"), back.p.to_vec());
        assert_eq!(get(&ik, "clamped"), JsValue::FALSE);
        assert!((back.q[0] - q[0]).abs() < 1e-12 && (back.q[1] - q[1]).abs() < 1e-12);
        let far = web::inverse_kinematics(name, vec![5.0, 0.0], vec![0.0, 1.0], JsValue::UNDEFINED)
            .unwrap();
        assert_eq!(get(&far, "clamped"), JsValue::TRUE);
    }
    assert!(
        message(web::linkage_pose("delta", vec![0.0, 0.0], JsValue::UNDEFINED).unwrap_err())
            .starts_with("mode:")
    );
    assert_eq!(
        message(web::linkage_pose("serial", vec![0.0], JsValue::UNDEFINED).unwrap_err()),
        "q must have 2 entries, got 1"
    );
    assert_eq!(
        message(web::linkage_pose("serial", vec![0.0, f64::NAN], JsValue::UNDEFINED).unwrap_err()),
        "q[1] must be a finite number, got NaN"
    );
    assert_eq!(
        message(
            web::inverse_kinematics(
                "serial",
                vec![f64::NAN, 0.0],
                vec![0.0, 1.0],
                JsValue::UNDEFINED
            )
            .unwrap_err()
        ),
        "p[0] must be a finite number, got NaN"
    );
    assert_eq!(
        message(
            web::inverse_kinematics(
                "serial",
                vec![0.0, 0.0],
                vec![1.0, 2.0, 3.0],
                JsValue::UNDEFINED
            )
            .unwrap_err()
        ),
        "qNear must have 2 entries, got 3"
    );
}
