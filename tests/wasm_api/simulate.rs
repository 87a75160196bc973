//! `simulate` against the core field by field, its array order, its thrown messages with their
//! field paths, a rival law's events, and the schema.

use crate::js_values::{assert_same, fields, floats, get, joint, message, object, scenario_json};
use js_sys::{Array, Float64Array, Reflect};
use sepa::robot::Mode;
use sepa::web::{self, Playground};
use sepa::Scenario;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn simulate_matches_the_core_field_by_field() {
    for (mode, m) in [
        ("parallel", Mode::Parallel),
        ("redundant", Mode::Redundant),
        ("serial", Mode::Serial),
    ] {
        for controller in ["npd", "pd"] {
            let out = web::simulate(object(scenario_json(mode, controller))).unwrap();
            let input: Scenario = serde_json::from_value(scenario_json(mode, controller)).unwrap();
            assert_eq!(input.mode, m);
            let core = sepa::simulate(&input).unwrap();
            assert_eq!(floats(&get(&out, "t")), core.t);
            for i in 0..2 {
                assert_eq!(joint(&out, "q", i), core.q[i as usize], "q[{i}]");
                assert_eq!(joint(&out, "qdot", i), core.qdot[i as usize], "qdot[{i}]");
                assert_eq!(joint(&out, "e", i), core.e[i as usize], "e[{i}]");
                assert_eq!(joint(&out, "u", i), core.u[i as usize], "u[{i}]");
                assert_eq!(
                    joint(&out, "omega", i),
                    core.omega[i as usize],
                    "omega[{i}]"
                );
            }
            assert_eq!(floats(&get(&out, "lyapunov")), core.lyapunov);
            let motors = get(&out, "motors");
            assert_eq!(floats(&get(&motors, "A")), core.motors[0]);
            assert_eq!(floats(&get(&motors, "B")), core.motors[1]);
            assert_eq!(floats(&get(&motors, "C")), core.motors[2]);
            // The end effector and the singularity summary of SPEC §9, against the native
            // definitions: P(q) at every sample, and the summary of the q series.
            let p = get(&out, "endEffector");
            assert_eq!(floats(&get(&p, "x")), core.end_effector.x);
            assert_eq!(floats(&get(&p, "y")), core.end_effector.y);
            for j in [0, 57, 200] {
                let at = sepa::linkage::end_effector([core.q[0][j], core.q[1][j]]);
                assert_eq!([floats(&get(&p, "x"))[j], floats(&get(&p, "y"))[j]], at);
            }
            let s = get(&out, "singularity");
            let want = sepa::linkage::Singularity::of(
                &core.t,
                [&core.q[0], &core.q[1]],
                input.q0,
                input.target,
            );
            assert_eq!(get(&s, "min").as_f64(), Some(want.min));
            assert_eq!(get(&s, "tMin").as_f64(), Some(want.t_min));
            assert_eq!(get(&s, "crossings").as_f64(), Some(want.crossings as f64));
            assert_eq!(
                get(&s, "pathCrossings").as_f64(),
                Some(want.path_crossings as f64)
            );
            // The seventeen series are consecutive views of one buffer, as docs/api.md says.
            let pair = |key: &str| Array::from(&get(&out, key)).to_vec();
            let mut series = vec![get(&out, "t")];
            for key in ["q", "qdot", "e", "u", "omega"] {
                series.extend(pair(key));
            }
            series.push(get(&out, "lyapunov"));
            series.extend(["A", "B", "C"].map(|m| get(&motors, m)));
            series.extend(["x", "y"].map(|k| get(&p, k)));
            let views: Vec<Float64Array> = series.into_iter().map(|v| v.unchecked_into()).collect();
            for (k, view) in views.iter().enumerate() {
                assert_eq!(view.length(), 201);
                assert_eq!(view.byte_offset() as usize, 8 * 201 * k, "series {k}");
                assert!(JsValue::from(view.buffer()) == JsValue::from(views[0].buffer()));
            }
            assert_eq!(views[0].buffer().byte_length(), 8 * 201 * 17);
            // The small objects go through serde: compare their JSON.
            let json = |v: &JsValue| -> serde_json::Value {
                serde_wasm_bindgen::from_value(v.clone()).unwrap()
            };
            assert_same(
                &json(&get(&out, "metrics")),
                &serde_json::to_value(core.metrics).unwrap(),
            );
            assert_same(
                &json(&get(&out, "torque")),
                &serde_json::to_value(core.torque).unwrap(),
            );
            assert_same(
                &json(&get(&out, "stats")),
                &serde_json::to_value(core.stats).unwrap(),
            );
        }
    }
}

#[wasm_bindgen_test]
fn simulate_keeps_array_order() {
    let batch = serde_json::json!([
        {"mode": "serial", "target": [0.5, 1.0], "samples": 11},
        {"mode": "parallel", "target": [-0.5, 2.0], "samples": 21},
    ]);
    let out = Array::from(&web::simulate(object(batch)).unwrap());
    assert_eq!(out.length(), 2);
    assert_eq!(floats(&get(&out.get(0), "t")).len(), 11);
    assert_eq!(floats(&get(&out.get(1), "t")).len(), 21);
    let q = joint(&out.get(1), "q", 0);
    assert!(
        (q.last().unwrap() + 0.5).abs() < 1e-2,
        "second run goes to its own target"
    );
}

#[wasm_bindgen_test]
fn invalid_input_throws_the_cli_message_and_the_next_call_works() {
    let bad = serde_json::json!([{"mode": "serial", "target": [0, 0]}, {"mode": "serial", "target": [0, 0], "kp": [9, -3]}]);
    let err = web::simulate(object(bad.clone())).unwrap_err();
    let expected = sepa::run_json(bad).unwrap_err().to_string();
    assert_eq!(message(err), expected);
    assert_eq!(expected, "[1].kp[1] must be > 0, got -3");

    let err = web::simulate(object(
        serde_json::json!({"mode": "delta", "target": [0, 0]}),
    ))
    .unwrap_err();
    assert!(message(err).starts_with("mode: unknown variant `delta`"));
    let err = web::simulate(JsValue::from_str("serial")).unwrap_err();
    assert_eq!(message(err), "scenario: expected an object, got a string");

    // NaN cannot be written in JSON; from JS it arrives as null, as JSON.stringify would send it.
    let o = object(serde_json::json!({"mode": "serial", "target": [0, 0]}));
    let kp = Array::of2(&JsValue::from_f64(f64::NAN), &JsValue::from_f64(9.0));
    Reflect::set(&o, &JsValue::from_str("kp"), &kp).unwrap();
    let err = web::simulate(o).unwrap_err();
    assert!(message(err).starts_with("kp[0]: invalid type: null"));

    // A cycle, a BigInt and deep nesting are refused with an Error, not a trap of the instance.
    let cyclic = object(serde_json::json!({"mode": "serial", "target": [0, 0]}));
    Reflect::set(&cyclic, &JsValue::from_str("self"), &cyclic).unwrap();
    assert!(message(web::simulate(cyclic).unwrap_err()).starts_with("scenario: "));
    let big = object(serde_json::json!({"mode": "serial", "target": [0, 0]}));
    Reflect::set(
        &big,
        &JsValue::from_str("samples"),
        &js_sys::BigInt::from(5u32).into(),
    )
    .unwrap();
    assert!(message(web::simulate(big).unwrap_err()).starts_with("scenario: "));
    for depth in [1_000, 100_000] {
        // 1000 levels reach serde_json's recursion limit; 100000 overflow JSON.stringify's stack,
        // a RangeError that arrives as the same kind of Error.
        let deep = js_sys::JSON::parse(&format!("{}{}", "[".repeat(depth), "]".repeat(depth)));
        let Ok(deep) = deep else { continue };
        let why = message(web::simulate(deep).unwrap_err());
        assert!(why.starts_with("scenario: "), "{why}");
        if depth == 1_000 {
            assert!(why.contains("recursion limit"), "{why}");
        }
    }

    let ok = web::simulate(object(
        serde_json::json!({"mode": "serial", "target": [0.1, 0.2], "samples": 5}),
    ));
    assert_eq!(floats(&get(&ok.unwrap(), "t")).len(), 5);
}

#[wasm_bindgen_test]
fn a_rival_law_and_the_events_round_trip() {
    // Armstrong under a double pulse and a disturbance: the piecewise path, its series and its
    // events, field by field against the core.
    let spec = serde_json::json!({"mode": "serial", "controller": "armstrong", "target": [0.8, 0.3],
        "dkp": [5, 4], "eSwitch": [0.3, 0.1], "samples": 301, "tEnd": 6,
        "reference": {"kind": "doublePulse", "width": 1.5, "gap": 0.5},
        "disturbances": [{"t": 4.2, "duration": 0.3, "torque": [2, -1]}], "load": [0.5, 0]});
    let out = web::simulate(object(spec.clone())).unwrap();
    let core = sepa::simulate(&serde_json::from_value::<Scenario>(spec).unwrap()).unwrap();
    for i in 0..2 {
        assert_eq!(joint(&out, "q", i), core.q[i as usize], "q[{i}]");
        assert_eq!(joint(&out, "u", i), core.u[i as usize], "u[{i}]");
        assert_eq!(
            joint(&out, "omega", i),
            core.omega[i as usize],
            "omega[{i}]"
        );
    }
    let events: serde_json::Value = serde_wasm_bindgen::from_value(get(&out, "events")).unwrap();
    assert_same(&events, &serde_json::to_value(&core.events).unwrap());
    // Jumps at 1.5, 2, 3.5 (reference) and 4.2, 4.5 (the pulse), named in camelCase.
    let times: Vec<f64> = core.events.iter().map(|e| e.t).collect();
    assert_eq!(times, vec![1.5, 2.0, 3.5, 4.2, 4.5]);
    assert_eq!(events[3]["what"], serde_json::json!(["disturbance"]));
    assert!(events[0]["peakError"].is_array() && events[0]["recoveryTime"].is_array());
    // A bad parameter is an Error with the CLI's message.
    let err = web::simulate(object(
        serde_json::json!({"mode": "serial", "target": [0, 0],
        "controller": "lewis", "beta": [3.5, 0]}),
    ))
    .unwrap_err();
    assert_eq!(message(err), "beta[0] must be ≤ 3, got 3.5");
}

#[wasm_bindgen_test]
fn a_refused_input_throws_an_error_that_carries_its_field_path() {
    let some = |v: [&str; 3]| v.map(|s| Some(s.to_string()));
    // A batch item's broken rule: path, rule and value, and the CLI's message.
    let bad = serde_json::json!([{"mode": "serial", "target": [0, 0]},
                                 {"mode": "serial", "target": [0, 0], "kp": [9, -3]}]);
    let err: JsValue = web::simulate(object(bad)).unwrap_err().into();
    assert_eq!(message(err.clone()), "[1].kp[1] must be > 0, got -3");
    assert_eq!(fields(err), some(["[1].kp[1]", "> 0", "-3"]));
    // A contender's own value, in an experiment.
    let mut p = Playground::new();
    let spec = serde_json::json!({"mode": "serial",
        "contenders": [{"law": "npd"}, {"law": "pd", "kv": [-1, 1]}]});
    assert_eq!(
        fields(p.compute(object(spec)).unwrap_err()),
        some(["contenders[1].kv[0]", "≥ 0", "-1"])
    );
    // A shape error names its path and has no rule or value.
    let shape = serde_json::json!({"mode": "serial", "target": [0, 0], "qdot0": [0, "x"]});
    let [path, rule, value] = fields(web::simulate(object(shape)).unwrap_err());
    assert_eq!(
        (path.as_deref(), rule, value),
        (Some("qdot0[1]"), None, None)
    );
    // The sweep's and the design's refusals too.
    let sweep = serde_json::json!({"mode": "parallel", "d0": {"min": 0, "max": 1, "count": 0}});
    let [path, ..] = fields(web::sweep(object(sweep), None).unwrap_err());
    assert_eq!(path.as_deref(), Some("d0.count"));
    let design = serde_json::json!({"mode": "parallel", "free": {"kp": {"min": 5, "max": 2}}});
    assert_eq!(
        fields(web::design(object(design), None).unwrap_err()),
        some(["free.kp.max", "≥ min (5)", "2"])
    );
    // A failure that blames no field carries no path.
    assert_eq!(fields(p.csv().unwrap_err()), [None, None, None]);
}

#[wasm_bindgen_test]
fn the_schema_export_is_the_cores_description() {
    let js: serde_json::Value = serde_wasm_bindgen::from_value(web::schema().unwrap()).unwrap();
    assert_same(&js, &serde_json::to_value(sepa::schema::schema()).unwrap());
    let laws: Vec<&str> = js["laws"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l["name"].as_str().unwrap())
        .collect();
    assert_eq!(laws, sepa::controller::Law::NAMES);
}
