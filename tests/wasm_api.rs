//! The wasm facade under Node (`wasm-pack test --node -- --test wasm_api`): every export, each
//! error path, and field-by-field equality with the core on the same scenarios.
//!
//! No browser-only `wasm_bindgen_test_configure!` here: it would make the Node runner skip
//! the whole suite silently.
#![cfg(target_arch = "wasm32")]

use js_sys::{Array, Float64Array, Reflect};
use sepa::robot::Mode;
use sepa::web::{self, Playground};
use sepa::Scenario;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

/// JSON → a plain JS object (serde_wasm_bindgen's default map is a `Map`; the API takes objects).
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

fn joint(o: &JsValue, key: &str, i: u32) -> Vec<f64> {
    floats(&Array::from(&get(o, key)).get(i))
}

fn message(err: impl Into<JsValue>) -> String {
    let value: JsValue = err.into();
    let error = value.dyn_into::<js_sys::Error>().expect("a JS Error");
    String::from(error.message())
}

/// The `path`, `rule` and `value` a thrown `Error` carries (`None` where it has none).
fn fields(err: impl Into<JsValue>) -> [Option<String>; 3] {
    let value: JsValue = err.into();
    assert!(value.is_instance_of::<js_sys::Error>(), "a JS Error");
    ["path", "rule", "value"].map(|k| get(&value, k).as_string())
}

/// JSON equality with numbers compared as f64 (JS has no integers: 0 comes back as 0.0).
fn assert_same(a: &serde_json::Value, b: &serde_json::Value) {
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

fn scenario_json(mode: &str, controller: &str) -> serde_json::Value {
    serde_json::json!({"mode": mode, "controller": controller, "target": [0.7, 0.9],
                       "qdot0": [0.3, -0.2], "friction": [0.1, 0.0], "samples": 201})
}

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
            assert_eq!(floats(&get(&motors, "A")), core.motors.a);
            assert_eq!(floats(&get(&motors, "B")), core.motors.b);
            assert_eq!(floats(&get(&motors, "C")), core.motors.c);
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
fn playground_computes_exports_and_keeps_the_last_good_result() {
    let mut p = Playground::new();
    assert_eq!(
        message(p.csv().unwrap_err()),
        "nothing computed yet: call compute(spec) first"
    );
    let spec = serde_json::json!({"mode": "redundant", "steps": [0.5, 1.0], "samples": 51});
    let rows = Array::from(&p.compute(object(spec)).unwrap());
    assert_eq!(rows.length(), 4, "2 laws × 2 steps");
    assert_eq!(get(&rows.get(0), "law"), JsValue::from_str("npd"));
    assert_eq!(get(&rows.get(3), "law"), JsValue::from_str("pd"));
    assert_eq!(get(&rows.get(1), "step"), JsValue::from_f64(1.0));
    let csv = p.csv().unwrap();
    assert_eq!(csv.lines().count(), 1 + 4 * 51);

    let err = p
        .compute(object(
            serde_json::json!({"mode": "redundant", "lambda": [0, 2]}),
        ))
        .unwrap_err();
    assert_eq!(message(err), "lambda[0] must be > 0, got 0");
    assert_eq!(
        p.csv().unwrap(),
        csv,
        "a refused spec keeps the previous result"
    );

    // tests/cli.rs's failing scenario as the second law: the error names that run.
    let err = p
        .compute(object(serde_json::json!({
            "mode": "redundant", "controllers": ["pd", "npd"], "steps": [1],
            "k": [1e4, 1e4], "kv": [1e4, 1e4], "qdot0": [-100, 60],
            "tEnd": 5, "rtol": 1e-9, "atol": 1e-11
        })))
        .unwrap_err();
    let text = message(err);
    assert!(
        text.starts_with("NPD, step 1 rad: integration failed: step size underflow"),
        "{text}"
    );
    assert_eq!(
        p.csv().unwrap(),
        csv,
        "a failed run keeps the previous result"
    );
}

#[wasm_bindgen_test]
fn critically_damped_kv_export() {
    let kv = web::critically_damped_kv("parallel", vec![9.0, 4.0]).unwrap();
    assert!((kv[0] - 6.0 * 1.66f64.sqrt()).abs() < 1e-12);
    assert!((kv[1] - 4.0 * 1.66f64.sqrt()).abs() < 1e-12);
    assert!(
        message(web::critically_damped_kv("delta", vec![9.0, 9.0]).unwrap_err())
            .starts_with("mode:")
    );
    assert_eq!(
        message(web::critically_damped_kv("serial", vec![9.0]).unwrap_err()),
        "kp must have 2 entries, got 1"
    );
}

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
fn playground_series_gives_each_run_with_its_law_and_step() {
    let mut p = Playground::new();
    assert_eq!(p.run_count(), 0);
    assert_eq!(p.contender_count(), 0);
    assert_eq!(
        message(p.series(0).unwrap_err()),
        "nothing computed yet: call compute(spec) first"
    );
    let spec = serde_json::json!({"mode": "serial", "steps": [0.5, 1.0], "samples": 51});
    let rows = Array::from(&p.compute(object(spec.clone())).unwrap());
    assert_eq!(p.run_count(), 4);
    let core = sepa::experiment::parse(spec).unwrap().run().unwrap();
    assert_eq!(p.contender_count(), core.experiment.study.lineup.len());
    assert_eq!(p.contender_count(), 2, "NPD and PD, two steps each");
    for (i, run) in core.runs.iter().enumerate() {
        let out = p.series(i).unwrap();
        assert_eq!(get(&out, "law"), JsValue::from_str(run.law.name()));
        assert_eq!(get(&out, "step").as_f64(), Some(run.step));
        assert_eq!(joint(&out, "q", 1), run.result.q[1]);
        let ee = get(&out, "endEffector");
        assert_eq!(floats(&get(&ee, "x")), run.result.end_effector.x);
        // The metrics rows carry the same singularity summary.
        let row = get(&rows.get(i as u32), "singularity");
        assert_eq!(
            get(&row, "crossings").as_f64(),
            Some(run.result.singularity.crossings as f64)
        );
        assert_eq!(get(&row, "min").as_f64(), Some(run.result.singularity.min));
    }
    assert_eq!(
        message(p.series(4).unwrap_err()),
        "run index must be below 4, got 4"
    );
}

#[wasm_bindgen_test]
fn playground_sample_at_is_each_runs_values_at_one_sample() {
    let mut p = Playground::new();
    assert_eq!(
        message(p.sample_at(0, 0).unwrap_err()),
        "nothing computed yet: call compute(spec) first"
    );
    let spec = serde_json::json!({"mode": "parallel", "steps": [0.5, 1.0], "samples": 51});
    p.compute(object(spec.clone())).unwrap();
    let core = sepa::experiment::parse(spec).unwrap().run().unwrap();
    let pair = |o: &JsValue, key: &str| -> Vec<f64> {
        Array::from(&get(o, key))
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect()
    };
    for (k, run) in core.runs.iter().enumerate() {
        let r = &run.result;
        for i in [0, 17, 50] {
            let s = p.sample_at(k, i).unwrap();
            assert_eq!(get(&s, "t").as_f64(), Some(r.t[i]));
            assert_eq!(get(&s, "samples").as_f64(), Some(51.0));
            assert_eq!(pair(&s, "q"), vec![r.q[0][i], r.q[1][i]]);
            assert_eq!(pair(&s, "qdot"), vec![r.qdot[0][i], r.qdot[1][i]]);
            assert_eq!(pair(&s, "e"), vec![r.e[0][i], r.e[1][i]]);
            assert_eq!(pair(&s, "u"), vec![r.u[0][i], r.u[1][i]]);
            assert_eq!(pair(&s, "omega"), vec![r.omega[0][i], r.omega[1][i]]);
            let m = get(&s, "motors");
            assert_eq!(get(&m, "C").as_f64(), Some(r.motors.c[i]));
        }
    }
    assert_eq!(
        message(p.sample_at(4, 0).unwrap_err()),
        "run index must be below 4, got 4"
    );
    assert_eq!(
        message(p.sample_at(1, 51).unwrap_err()),
        "sample index must be below 51, got 51"
    );
}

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
        let pose = web::linkage_pose(name, q.to_vec()).unwrap();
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
        let ik = web::inverse_kinematics(name, core.p.to_vec(), vec![0.0, 1.0]).unwrap();
        let back = sepa::linkage::inverse_kinematics(mode, core.p, [0.0, 1.0]).unwrap();
        assert_eq!(point(&ik, "q"), back.q.to_vec());
        assert_eq!(point(&ik, "p"), back.p.to_vec());
        assert_eq!(get(&ik, "clamped"), JsValue::FALSE);
        assert!((back.q[0] - q[0]).abs() < 1e-12 && (back.q[1] - q[1]).abs() < 1e-12);
        let far = web::inverse_kinematics(name, vec![5.0, 0.0], vec![0.0, 1.0]).unwrap();
        assert_eq!(get(&far, "clamped"), JsValue::TRUE);
    }
    assert!(message(web::linkage_pose("delta", vec![0.0, 0.0]).unwrap_err()).starts_with("mode:"));
    assert_eq!(
        message(web::linkage_pose("serial", vec![0.0]).unwrap_err()),
        "q must have 2 entries, got 1"
    );
    assert_eq!(
        message(web::linkage_pose("serial", vec![0.0, f64::NAN]).unwrap_err()),
        "q[1] must be a finite number, got NaN"
    );
    assert_eq!(
        message(
            web::inverse_kinematics("serial", vec![f64::NAN, 0.0], vec![0.0, 1.0]).unwrap_err()
        ),
        "p[0] must be a finite number, got NaN"
    );
    assert_eq!(
        message(
            web::inverse_kinematics("serial", vec![0.0, 0.0], vec![1.0, 2.0, 3.0]).unwrap_err()
        ),
        "qNear must have 2 entries, got 3"
    );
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
fn playground_takes_contenders_each_with_its_own_gains() {
    let mut p = Playground::new();
    let spec = serde_json::json!({"mode": "parallel", "steps": [0.5], "samples": 21,
        "contenders": [{"law": "npd"}, {"law": "pd", "label": "PD, Kv·2", "kv": [9, 9]},
                       {"law": "pid", "ki": [1, 1]}]});
    let rows = Array::from(&p.compute(object(spec.clone())).unwrap());
    assert_eq!(rows.length(), 3);
    let names: Vec<String> = (0..3)
        .map(|i| get(&rows.get(i), "contender").as_string().unwrap())
        .collect();
    assert_eq!(names, ["npd", "PD, Kv·2", "pid"]);
    assert_eq!(get(&rows.get(2), "law"), JsValue::from_str("pid"));
    // The rows' metrics are the core's for the same line-up.
    let core = sepa::experiment::parse(spec).unwrap().run().unwrap();
    let json: serde_json::Value =
        serde_wasm_bindgen::from_value(get(&rows.get(1), "metrics")).unwrap();
    assert_same(
        &json,
        &serde_json::to_value(core.runs[1].result.metrics).unwrap(),
    );
    assert_eq!(
        core.runs[1].scenario.params[sepa::controller::KV],
        [9.0, 9.0]
    );
    // The CSV names each contender in its last column.
    let csv = p.csv().unwrap();
    assert!(csv.lines().next().unwrap().ends_with(",contender"));
    assert!(csv.lines().nth(22).unwrap().ends_with(",\"PD, Kv·2\""));
    // Each run's series names its contender and its place in the line-up (its line style).
    let series = p.series(1).unwrap();
    assert_eq!(get(&series, "contender"), JsValue::from_str("PD, Kv·2"));
    assert_eq!(get(&series, "contenderIndex"), JsValue::from_f64(1.0));
    assert_eq!(get(&p.series(2).unwrap(), "law"), JsValue::from_str("pid"));
    let err = p
        .compute(object(serde_json::json!({"mode": "parallel",
            "contenders": [{"law": "lewis", "beta": [4, 0]}]})))
        .unwrap_err();
    assert_eq!(message(err), "contenders[0].beta[0] must be ≤ 3, got 4");
}

#[wasm_bindgen_test]
fn contender_dashes_are_the_charts_own() {
    // The page's legend draws each contender's line with the pattern the charts stroke it with
    // (charts::style), at the chart's thin and normal widths: the first contender solid, every
    // other one its own, cycling past the last.
    use sepa::charts::style::{CONTENDER_DASHES, THIN, WIDE};
    let n = CONTENDER_DASHES.len();
    for width in [THIN, WIDE] {
        let page: Vec<Option<Vec<f64>>> =
            (0..2 * n).map(|i| web::contender_dash(i, width)).collect();
        for (i, dash) in page.iter().enumerate() {
            let chart = sepa::charts::style::contender_dash(i).pattern(width);
            assert_eq!(dash, &chart, "contender {i}, width {width}");
        }
        assert_eq!(page[0], None, "the first contender is solid");
        for i in 1..n {
            assert!(page[i].is_some(), "contender {i} is dashed");
            assert!(
                !page[..i].contains(&page[i]),
                "contender {i}'s dash is its own"
            );
        }
    }
}

#[wasm_bindgen_test]
fn playground_svg_is_the_native_chart_with_its_subtitle() {
    let mut p = Playground::new();
    assert_eq!(
        message(p.svg("phase", 900, 420).unwrap_err()),
        "nothing computed yet: call compute(spec) first"
    );
    let spec = serde_json::json!({"mode": "redundant", "controllers": ["pd"], "kv": [4.5, 3.25], "steps": [0.5]});
    p.compute(object(spec.clone())).unwrap();
    let svg = p.svg("phase", 900, 420).unwrap();
    // The same document as the native chart code draws for the same experiment.
    let native = sepa::experiment::parse(spec).unwrap().run().unwrap();
    let expected = sepa::charts::svg(
        sepa::charts::Chart::Phase,
        &native,
        (900, 420),
        &Default::default(),
    )
    .unwrap();
    assert_eq!(svg, expected);
    assert!(svg.contains("redundant mode · PD · Kv2 = 3.25"));
    assert!(
        message(p.svg("nyquist", 900, 420).unwrap_err()).starts_with("unknown chart \"nyquist\"")
    );
    assert!(message(p.svg("phase", 10, 10).unwrap_err()).contains("px is too small: need at least"));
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

#[wasm_bindgen_test]
fn a_design_session_split_in_two_parts_gives_the_design_bit_for_bit() {
    // What the page does across two workers, here in one instance: the session asks for each
    // grid, two row sets are computed by `part` and supplied, until the answer.
    let spec = serde_json::json!({"mode": "serial", "law": "pd", "budget": 12,
        "d0": {"min": -1.0, "max": 1.0, "count": 2}, "steps": {"min": 0.5, "max": 1.0, "count": 3}});
    let core = sepa::design::run_json(spec.clone()).unwrap();
    let mut session = web::DesignSession::new(object(spec.clone())).unwrap();
    let rows = |k: u32| object(serde_json::json!({"start": k, "stride": 2}));
    let mut steps = 0;
    let answer = loop {
        steps += 1;
        let next = session.step().unwrap();
        let need = get(&next, "need").as_string().unwrap();
        if need == "done" {
            break get(&next, "answer");
        }
        let x: Vec<f64> = Array::from(&get(&next, "x"))
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let verify = need == "verify";
        let parts = Array::of2(
            &session.part(x.clone(), rows(0), verify).unwrap(),
            &session.part(x, rows(1), verify).unwrap(),
        );
        session.supply(parts.into()).unwrap();
    };
    // Twelve candidates, the verification, then the answer.
    assert_eq!(steps, 14);
    // The `design` export's answer (itself the core's, above), as JS writes both.
    let whole = web::design(object(spec), None).unwrap();
    let text = |v: &JsValue| String::from(js_sys::JSON::stringify(v).unwrap());
    assert_eq!(text(&answer), text(&whole));
    assert_eq!(core.stats.evaluations, 12);
    let bad = web::DesignSession::new(object(serde_json::json!({"mode": "serial", "budget": 0})));
    let cli = sepa::design::parse(serde_json::json!({"mode": "serial", "budget": 0}))
        .unwrap_err()
        .to_string();
    assert_eq!(message(bad.err().unwrap()), cli);
}

#[wasm_bindgen_test]
fn playground_rows_carry_the_saturated_fractions_of_a_torque_limit() {
    // The page's Real-time controller fields (SPEC §12) as the page sends them: the rows' torque
    // gains `saturated`, the core's fractions per motor, equal to the native run's; without a
    // limit it is absent.
    let spec = serde_json::json!({"mode": "parallel", "controllers": ["pd"], "steps": [1.5],
        "samples": 201, "torqueLimit": [4, 6, 8], "controlRate": 200, "delay": 1,
        "encoder": 4096, "velocityFilterHz": 50});
    let mut p = Playground::new();
    let rows = Array::from(&p.compute(object(spec.clone())).unwrap());
    let torque = get(&rows.get(0), "torque");
    let saturated = get(&torque, "saturated");
    let core = sepa::experiment::parse(spec).unwrap().run().unwrap();
    let native = core.runs[0].result.torque.saturated.unwrap();
    for (m, want) in [("A", native.a), ("B", native.b), ("C", native.c)] {
        assert_eq!(get(&saturated, m).as_f64(), Some(want), "motor {m}");
    }
    // A 1.5 rad PD step asks for far more than 4 N·m of motor A at first: it binds; C is
    // passive in the parallel mode and never does.
    assert!(native.a > 0.0 && native.c == 0.0, "{native:?}");
    let free = serde_json::json!({"mode": "parallel", "controllers": ["pd"], "steps": [1.5],
        "samples": 51});
    let rows = Array::from(&p.compute(object(free)).unwrap());
    assert!(get(&get(&rows.get(0), "torque"), "saturated").is_undefined());
    // A refused real-time field names its path.
    let bad = serde_json::json!({"mode": "parallel", "controlRate": -5});
    assert_eq!(
        message(p.compute(object(bad)).unwrap_err()),
        "controlRate must be > 0, got -5"
    );
}

#[wasm_bindgen_test]
fn export_controller_is_the_cores_export_of_the_first_contender() {
    // SPEC §18: the kept result's first contender (PID here, then PD) exported as the core
    // writes it; a view without a control rate and an empty engine are refused.
    let mut p = Playground::new();
    assert_eq!(
        message(p.export_controller().unwrap_err()),
        "nothing computed yet: call compute(spec) first"
    );
    let spec = serde_json::json!({"mode": "serial", "controllers": ["pid", "pd"], "steps": [0.5, 1],
        "samples": 51, "torqueLimit": [5, 5, 5], "controlRate": 250, "encoder": 2048});
    p.compute(object(spec.clone())).unwrap();
    let files = p.export_controller().unwrap();
    let core = sepa::experiment::parse(spec).unwrap().run().unwrap();
    let plan = sepa::export::Plan::new(&core.runs[0].scenario).unwrap();
    assert_eq!(plan.law, sepa::controller::Law::Pid);
    for (key, lang) in [
        ("c", sepa::export::Lang::C),
        ("rust", sepa::export::Lang::Rust),
    ] {
        assert_eq!(
            get(&files, key).as_string().unwrap(),
            sepa::export::source(&plan, lang),
            "{key}"
        );
    }
    assert_eq!(get(&files, "note").as_string().unwrap(), plan.note());
    p.compute(object(
        serde_json::json!({"mode": "serial", "steps": [0.5], "samples": 51}),
    ))
    .unwrap();
    assert_eq!(
        message(p.export_controller().unwrap_err()),
        "controlRate must be a rate in Hz to export the controller (it runs once per period), got null"
    );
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
