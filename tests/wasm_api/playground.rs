//! The `Playground`: compute, its exports and last good result, series, samples, contenders,
//! dashes, the SVG, saturated fractions and the controller export.

use crate::js_values::{assert_same, floats, get, joint, message, object};
use js_sys::Array;
use sepa::web::{self, Playground};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test;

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
    let kv = web::critically_damped_kv("parallel", vec![9.0, 4.0], JsValue::UNDEFINED).unwrap();
    assert!((kv[0] - 6.0 * 1.66f64.sqrt()).abs() < 1e-12);
    assert!((kv[1] - 4.0 * 1.66f64.sqrt()).abs() < 1e-12);
    assert!(message(
        web::critically_damped_kv("delta", vec![9.0, 9.0], JsValue::UNDEFINED).unwrap_err()
    )
    .starts_with("mode:"));
    assert_eq!(
        message(web::critically_damped_kv("serial", vec![9.0], JsValue::UNDEFINED).unwrap_err()),
        "kp must have 2 entries, got 1"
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
            assert_eq!(get(&m, "C").as_f64(), Some(r.motors[2][i]));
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
    for (m, want) in native.iter() {
        assert_eq!(get(&saturated, m).as_f64(), Some(*want), "motor {m}");
    }
    // A 1.5 rad PD step asks for far more than 4 N·m of motor A at first: it binds; C is
    // passive in the parallel mode and never does.
    assert!(native[0] > 0.0 && native[2] == 0.0, "{native:?}");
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
