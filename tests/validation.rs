//! Every validation rule of the scenario (src/scenario.rs, SPEC §2 and §6) and of the
//! experiment spec (src/experiment.rs), each with the exact one-line message a user sees.
//!
//! JSON cannot carry NaN or ±∞, so the non-finite rules go through `Scenario::validate` and
//! `Experiment::validate` directly; everything else goes through `scenario::parse`, the path
//! the CLI and the wasm facade share.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::controller::Law;
use sepa::experiment::{self, Experiment};
use sepa::robot::Mode;
use sepa::scenario::{self, Input, Scenario, RTOL_MIN, SAMPLES_MAX, T_END_MAX};
use serde_json::{json, Value};

/// A valid scenario object with `patch` merged in (`null` removes a field).
fn with(patch: Value) -> Value {
    let mut v = json!({"mode": "parallel", "target": [0.5, 1.0]});
    for (key, value) in patch.as_object().unwrap() {
        if value.is_null() {
            v.as_object_mut().unwrap().remove(key);
        } else {
            v[key] = value.clone();
        }
    }
    v
}

fn message(v: Value) -> String {
    match scenario::parse(v.clone()) {
        Ok(_) => panic!("accepted: {v}"),
        Err(e) => e.to_string(),
    }
}

fn accepted(v: Value) {
    if let Err(e) = scenario::parse(v.clone()) {
        panic!("{v} refused: {e}");
    }
}

#[test]
fn range_rules_have_their_messages() {
    let cases: Vec<(Value, &str)> = vec![
        // Kp, λ, k > 0 (SPEC §2).
        (json!({"kp": [0, 9]}), "kp[0] must be > 0, got 0"),
        (json!({"kp": [9, -3]}), "kp[1] must be > 0, got -3"),
        (json!({"kp": [9, -0.0]}), "kp[1] must be > 0, got -0"),
        (
            json!({"lambda": [2, -0.5]}),
            "lambda[1] must be > 0, got -0.5",
        ),
        (json!({"lambda": [0, 2]}), "lambda[0] must be > 0, got 0"),
        (json!({"k": [-2, 2]}), "k[0] must be > 0, got -2"),
        (json!({"k": [2, 0]}), "k[1] must be > 0, got 0"),
        // Kv, friction ≥ 0.
        (json!({"kv": [-1, 4.5]}), "kv[0] must be ≥ 0, got -1"),
        (json!({"kv": [4.5, -1e-9]}), "kv[1] must be ≥ 0, got -1e-9"),
        (
            json!({"friction": [0, -0.25]}),
            "friction[1] must be ≥ 0, got -0.25",
        ),
        // Caps on gains and friction: ≤ 1e4.
        (
            json!({"kp": [10001, 9]}),
            "kp[0] must be ≤ 10000, got 10001",
        ),
        (
            json!({"kv": [4.5, 2e4]}),
            "kv[1] must be ≤ 10000, got 20000",
        ),
        (
            json!({"lambda": [1e6, 2]}),
            "lambda[0] must be ≤ 10000, got 1e6",
        ),
        (json!({"k": [2, 1e308]}), "k[1] must be ≤ 10000, got 1e308"),
        (
            json!({"friction": [1e5, 0]}),
            "friction[0] must be ≤ 10000, got 100000",
        ),
        // Angles and speeds.
        (
            json!({"q0": [100.5, 0]}),
            "q0[0] must be within ±100, got 100.5",
        ),
        (
            json!({"target": [0, -101]}),
            "target[1] must be within ±100, got -101",
        ),
        (
            json!({"qdot0": [0, -100.5]}),
            "qdot0[1] must be within ±100, got -100.5",
        ),
        (
            json!({"q0": [1e7, 0]}),
            "q0[0] must be within ±100, got 1e7",
        ),
        // Time and grid.
        (json!({"tEnd": 0}), "tEnd must be > 0, got 0"),
        (json!({"tEnd": -1}), "tEnd must be > 0, got -1"),
        (json!({"tEnd": 1000.5}), "tEnd must be ≤ 1000, got 1000.5"),
        (
            json!({"samples": 1}),
            "samples must be an integer from 2 to 100001, got 1",
        ),
        (
            json!({"samples": 0}),
            "samples must be an integer from 2 to 100001, got 0",
        ),
        (
            json!({"samples": 100002}),
            "samples must be an integer from 2 to 100001, got 100002",
        ),
        // Tolerances.
        (
            json!({"rtol": 0}),
            "rtol must be ≥ 2.220446049250313e-14, got 0",
        ),
        (
            json!({"rtol": -1e-6}),
            "rtol must be ≥ 2.220446049250313e-14, got -1e-6",
        ),
        (
            json!({"rtol": 1e-14}),
            "rtol must be ≥ 2.220446049250313e-14, got 1e-14",
        ),
        (json!({"rtol": 1.5}), "rtol must be ≤ 1, got 1.5"),
        (json!({"atol": 0}), "atol must be > 0, got 0"),
        (json!({"atol": -1e-9}), "atol must be > 0, got -1e-9"),
        (json!({"atol": 2}), "atol must be ≤ 1, got 2"),
    ];
    for (patch, expected) in cases {
        assert_eq!(message(with(patch.clone())), expected, "for {patch}");
    }
}

#[test]
fn values_on_the_boundaries_are_accepted() {
    for patch in [
        json!({"kv": [0, 0]}), // pure P control is valid (SPEC §2)
        json!({"friction": [0, -0.0]}),
        json!({"kp": [1e4, 1e-300], "lambda": [1e4, 5e-324], "k": [1e4, 1e-3]}),
        json!({"q0": [100, -100], "target": [-100, 100], "qdot0": [100, -100]}),
        json!({"tEnd": T_END_MAX, "samples": SAMPLES_MAX}),
        json!({"tEnd": 5e-324, "samples": 2}),
        json!({"samples": 11.0}), // JS has only doubles
        json!({"rtol": RTOL_MIN, "atol": 5e-324}),
        json!({"rtol": 1, "atol": 1}),
        json!({"controller": "pd"}),
        json!({"mode": "serial", "controller": "npd"}),
    ] {
        accepted(with(patch));
    }
    assert_eq!(RTOL_MIN, 100.0 * f64::EPSILON);
}

#[test]
fn shape_errors_name_the_field() {
    let cases: Vec<(Value, &str)> = vec![
        (
            with(json!({"foo": 1})),
            "foo: unknown field `foo`, expected one of `mode`, `controller`, `kp`, `kv`, \
             `lambda`, `k`, `friction`, `q0`, `qdot0`, `target`, `tEnd`, `samples`, `rtol`, `atol`, \
             `ki`, `omega0`, `eMax`, `dkp`, `dkv`, `eSwitch`, `beta`, `e0`, `reference`, \
             `disturbances`, `load`, `torqueLimit`, `controlRate`, `delay`, `encoder`, \
             `velocityFilterHz`",
        ),
        (
            with(json!({"mode": "delta"})),
            "mode: unknown variant `delta`, expected one of `parallel`, `redundant`, `serial`",
        ),
        (
            with(json!({"controller": "pi"})),
            "controller: unknown variant `pi`, expected one of `npd`, `pd`, `pid`, `seraji`, \
             `armstrong`, `lewis`",
        ),
        (
            with(json!({"target": [0]})),
            "target: invalid length 1, expected an array of length 2",
        ),
        (
            with(json!({"kp": [1, 2, 3]})),
            "kp: invalid length 3, expected fewer elements in array",
        ),
        (
            with(json!({"qdot0": [0, "x"]})),
            "qdot0[1]: invalid type: string \"x\", expected f64",
        ),
        (
            with(json!({"kv": null, "q0": null, "friction": 3})),
            "friction: invalid type: integer `3`, expected an array of length 2",
        ),
        (
            with(json!({"tEnd": "10"})),
            "tEnd: invalid type: string \"10\", expected f64",
        ),
        (
            with(json!({"samples": 10.5})),
            "samples: invalid value: floating point `10.5`, expected an integer from 2 to 100001",
        ),
        (
            with(json!({"samples": -1})),
            "samples: invalid value: floating point `-1.0`, expected an integer from 2 to 100001",
        ),
        (
            with(json!({"samples": 4294967296u64})),
            "samples: invalid value: floating point `4294967296.0`, expected an integer from 2 to 100001",
        ),
        (
            with(json!({"target": null})),
            "scenario: missing field `target`",
        ),
        (
            with(json!({"mode": null})),
            "scenario: missing field `mode`",
        ),
        (
            json!("serial"),
            "scenario: expected an object, got a string",
        ),
        (json!(null), "scenario: expected an object, got null"),
        (json!(3), "scenario: expected an object, got a number"),
        (
            json!([]),
            "scenario must be an object or an array of 1 to 10000 objects, got an array of 0",
        ),
    ];
    for (v, expected) in cases {
        assert_eq!(message(v.clone()), expected, "for {v}");
    }
}

#[test]
fn batch_errors_carry_the_index_of_the_first_bad_item() {
    let good = with(json!({}));
    let cases: Vec<(Value, &str)> =
        vec![
        (
            json!([good, good, with(json!({"kp": [1, -3]}))]),
            "[2].kp[1] must be > 0, got -3",
        ),
        (
            json!([good, with(json!({"mode": "delta"}))]),
            "[1].mode: unknown variant `delta`, expected one of `parallel`, `redundant`, `serial`",
        ),
        (json!([good, [1, 2]]), "[1]: expected an object, got an array"),
        (
            json!([with(json!({"target": null})), with(json!({"kp": [0, 0]}))]),
            "[0]: missing field `target`",
        ),
        (json!([good, with(json!({"tEnd": 0}))]), "[1].tEnd must be > 0, got 0"),
    ];
    for (v, expected) in cases {
        assert_eq!(message(v.clone()), expected, "for {v}");
    }
    let big = Value::Array(vec![good.clone(); scenario::BATCH_MAX + 1]);
    assert_eq!(
        message(big),
        "scenario must be an object or an array of 1 to 10000 objects, got an array of 10001"
    );
    // Memory stays bounded over a batch too: at most ten full-size runs' worth of samples.
    let full = with(json!({"samples": SAMPLES_MAX}));
    assert!(scenario::parse(Value::Array(vec![full.clone(); 10])).is_ok());
    // Nine full runs, then runs of `tail` samples each.
    let batch = |tail: &[usize]| {
        let mut items = vec![full.clone(); 9];
        items.extend(tail.iter().map(|&n| with(json!({ "samples": n }))));
        message(Value::Array(items))
    };
    assert_eq!(
        batch(&[SAMPLES_MAX, 2]),
        "[10] must be left out: the scenarios before it already hold 1000010 of the batch's \
         1000010 samples, got a scenario of 2 samples"
    );
    // One sample left is no more use than none: a scenario has at least 2.
    assert_eq!(
        batch(&[100_000, 11]),
        "[10] must be left out: the scenarios before it already hold 1000009 of the batch's \
         1000010 samples, got a scenario of 11 samples"
    );
    assert_eq!(
        batch(&[99_999, 11]),
        "[10].samples must be ≤ 2 (a batch holds at most 1000010 samples in all), got 11"
    );
    assert_eq!(scenario::BATCH_SAMPLES_MAX, 10 * SAMPLES_MAX);
    // One item is still a batch: the output keeps the array shape.
    assert!(matches!(scenario::parse(json!([good])), Ok(Input::Many(v)) if v.len() == 1));
}

#[test]
fn non_finite_numbers_are_refused_by_validate() {
    type Set = fn(&mut Scenario, f64);
    let fields: [(&str, Set); 13] = [
        ("kp[0]", |s, v| s.params[sepa::controller::KP][0] = v),
        ("kv[1]", |s, v| s.params[sepa::controller::KV][1] = v),
        ("lambda[0]", |s, v| {
            s.params[sepa::controller::npd::LAMBDA][0] = v
        }),
        ("k[1]", |s, v| s.params[sepa::controller::npd::K][1] = v),
        ("friction[0]", |s, v| s.friction[0] = v),
        ("q0[1]", |s, v| s.q0[1] = v),
        ("qdot0[0]", |s, v| s.qdot0[0] = v),
        ("target[1]", |s, v| s.target[1] = v),
        ("tEnd", |s, v| s.t_end = v),
        ("rtol", |s, v| s.rtol = v),
        ("atol", |s, v| s.atol = v),
        ("target[0]", |s, v| s.target[0] = v),
        ("kp[1]", |s, v| s.params[sepa::controller::KP][1] = v),
    ];
    for (path, set) in fields {
        for (v, shown) in [
            (f64::NAN, "NaN"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            let mut s = Scenario::new(Mode::Serial, [0.1, 0.2]);
            set(&mut s, v);
            let err = s.validate().unwrap_err();
            assert_eq!(err.path(), path);
            assert_eq!(
                err.to_string(),
                format!("{path} must be a finite number, got {shown}")
            );
        }
    }
    // And validate's first broken rule is the one reported, in field order.
    let s = Scenario {
        atol: 0.0,
        ..Scenario::new(Mode::Parallel, [0.0, 0.0]).with(sepa::controller::KV, [-1.0, 0.0])
    };
    assert_eq!(
        s.validate().unwrap_err().to_string(),
        "kv[0] must be ≥ 0, got -1"
    );
}

fn experiment_message(v: Value) -> String {
    match experiment::parse(v.clone()) {
        Ok(_) => panic!("accepted: {v}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn experiment_spec_rules_have_their_messages() {
    let e = |patch: Value| {
        let mut v = json!({"mode": "redundant"});
        for (key, value) in patch.as_object().unwrap() {
            v[key] = value.clone();
        }
        v
    };
    let cases: Vec<(Value, &str)> =
        vec![
        (e(json!({"steps": []})), "steps must be 1 to 20 magnitudes, got 0"),
        (e(json!({"steps": vec![0.1; 21]})), "steps must be 1 to 20 magnitudes, got 21"),
        (
            e(json!({"controllers": []})),
            "controllers must be 1 to 6 of npd, pd, pid, seraji, armstrong, lewis, each once, got []",
        ),
        (
            e(json!({"controllers": ["pd", "pd"]})),
            "controllers must be 1 to 6 of npd, pd, pid, seraji, armstrong, lewis, each once, got [pd, pd]",
        ),
        (
            e(json!({"controllers": ["pd", "npd", "pd"]})),
            "controllers must be 1 to 6 of npd, pd, pid, seraji, armstrong, lewis, each once, got [pd, npd, pd]",
        ),
        (
            e(json!({"steps": vec![0.1; 20], "samples": 100_001})),
            "samples must be ≤ 25000 for 40 runs (an experiment holds at most 1000010 samples in all), got 100001",
        ),
        (
            e(json!({"controllers": ["npd", "pi"]})),
            "controllers[1]: unknown variant `pi`, expected one of `npd`, `pd`, `pid`, `seraji`, \
             `armstrong`, `lewis`",
        ),
        (
            e(json!({"direction": [11, 0]})),
            "direction[0] must be a finite number within ±10, got 11",
        ),
        (
            e(json!({"direction": [1, -1e7]})),
            "direction[1] must be a finite number within ±10, got -1e7",
        ),
        (
            e(json!({"steps": [0.5, 200]})),
            "steps[1] must be a finite magnitude with q0 + m·direction within ±100 rad, got 200",
        ),
        (
            // q0 = (0, π/2), direction (+1, −1): joint 1 reaches 100.5, joint 2 only −98.9.
            e(json!({"steps": [100.5]})),
            "steps[0] must be a finite magnitude with q0 + m·direction within ±100 rad, got 100.5",
        ),
        (e(json!({"kp": [0, 9]})), "kp[0] must be > 0, got 0"),
        (e(json!({"k": [2, -1]})), "k[1] must be > 0, got -1"),
        (e(json!({"q0": [0, 150]})), "q0[1] must be within ±100, got 150"),
        (e(json!({"tEnd": 2000})), "tEnd must be ≤ 1000, got 2000"),
        (e(json!({"samples": 1})), "samples must be an integer from 2 to 100001, got 1"),
        (
            e(json!({"samples": 10.5})),
            "samples: invalid value: floating point `10.5`, expected an integer from 2 to 100001",
        ),
        (e(json!({"rtol": 1e-15})), "rtol must be ≥ 2.220446049250313e-14, got 1e-15"),
        (
            e(json!({"steps": [0.5, "x"]})),
            "steps[1]: invalid type: string \"x\", expected f64",
        ),
        (
            json!({"steps": [0.5]}),
            "scenario: missing field `mode`",
        ),
    ];
    for (v, expected) in cases {
        assert_eq!(experiment_message(v.clone()), expected, "for {v}");
    }
    // A scenario's own fields `target` and `controller` are not part of the spec.
    for field in ["target", "controller"] {
        let msg = experiment_message(e(json!({ field: "x" })));
        assert!(
            msg.starts_with(&format!("{field}: unknown field `{field}`")),
            "{msg}"
        );
    }
}

#[test]
fn experiment_spec_defaults_and_accepted_values() {
    let ex = experiment::parse(json!({"mode": "serial"})).unwrap();
    assert_eq!(ex.study.laws(), vec![Law::Npd, Law::Pd]);
    assert_eq!(ex.steps, vec![0.25, 0.5, 1.0, 1.5, 2.0]);
    assert_eq!(ex.study.direction, [1.0, -1.0]);
    assert_eq!(ex.study.base.q0, [0.0, std::f64::consts::FRAC_PI_2]);
    assert_eq!(ex.study.base.t_end, 10.0);
    // Same defaults as the playground's default view, and as a scenario's.
    let default = Experiment::playground_default(Mode::Serial);
    assert_eq!(
        ex.scenarios().collect::<Vec<_>>(),
        default.scenarios().collect::<Vec<_>>()
    );
    // `samples` as an integral double is accepted as in a scenario.
    let ex = experiment::parse(json!({"mode": "serial", "samples": 51.0, "steps": [1.0]})).unwrap();
    assert_eq!(ex.study.base.samples, 51);
    // Every scenario an accepted experiment produces is itself valid.
    let ex = experiment::parse(json!({
        "mode": "parallel", "controllers": ["pd"], "steps": [-2, 0, 98.0],
        "direction": [0.5, 1], "q0": [1, 1]
    }))
    .unwrap();
    for (_, _, s) in ex.scenarios() {
        s.validate().unwrap();
    }
}

#[test]
fn experiment_non_finite_direction_and_steps_are_refused_by_validate() {
    let base = Experiment::playground_default(Mode::Parallel);
    for (i, shown, v) in [(0, "NaN", f64::NAN), (1, "inf", f64::INFINITY)] {
        let mut ex = base.clone();
        ex.study.direction[i] = v;
        assert_eq!(
            ex.validate().unwrap_err().to_string(),
            format!("direction[{i}] must be a finite number within ±10, got {shown}")
        );
    }
    let mut ex = base.clone();
    ex.steps[3] = f64::NAN;
    assert_eq!(
        ex.validate().unwrap_err().to_string(),
        "steps[3] must be a finite magnitude with q0 + m·direction within ±100 rad, got NaN"
    );
    let mut ex = base;
    ex.study.base.params[sepa::controller::KV][1] = f64::NAN;
    assert_eq!(
        ex.run().unwrap_err().to_string(),
        "kv[1] must be a finite number, got NaN"
    );
}

#[test]
fn the_laws_parameters_and_the_inputs_are_refused_by_field_path() {
    let with = |extra: serde_json::Value| {
        let mut v = json!({"mode": "parallel", "target": [0.5, 1.0]});
        for (k, x) in extra.as_object().unwrap() {
            v[k] = x.clone();
        }
        sepa::scenario::parse(v).unwrap_err().to_string()
    };
    let cases = [
        (json!({"ki": [2, -1]}), "ki[1] must be ≥ 0, got -1"),
        (json!({"beta": [3.5, 1]}), "beta[0] must be ≤ 3, got 3.5"),
        (json!({"beta": [1, -0.5]}), "beta[1] must be ≥ 0, got -0.5"),
        (json!({"e0": [0, 1]}), "e0[0] must be > 0, got 0"),
        (
            json!({"eSwitch": [0.2, 0]}),
            "eSwitch[1] must be > 0, got 0",
        ),
        (
            json!({"dkv": [1e5, 0]}),
            "dkv[0] must be ≤ 10000, got 100000",
        ),
        (
            json!({"omega0": [30, 1]}),
            "omega0[0] must be such that omega0·eMax ≤ 20 (g = cosh(omega0·eMax) stays finite), \
             got 30",
        ),
        (
            json!({"load": [0, 2e4]}),
            "load[1] must be within ±10000, got 20000",
        ),
        (
            json!({"reference": {"kind": "doublePulse", "width": -1, "gap": 0}}),
            "reference.width must be > 0, got -1",
        ),
        (
            json!({"disturbances": [{"t": 1, "duration": 0, "torque": [1, 1]}]}),
            "disturbances[0].duration must be > 0, got 0",
        ),
        (
            json!({"disturbances": [{"t": 0, "duration": 1, "torque": [1, 1]},
                                    {"t": 1, "duration": 1, "torque": [1, -1e5]}]}),
            "disturbances[1].torque[1] must be within ±10000, got -100000",
        ),
    ];
    for (extra, want) in cases {
        assert_eq!(with(extra.clone()), want, "{extra}");
    }
    let many = vec![json!({"t": 0, "duration": 1, "torque": [1, 1]}); 21];
    assert_eq!(
        with(json!({ "disturbances": many })),
        "disturbances must be at most 20 pulses, got 21"
    );
    assert_eq!(
        with(json!({"reference": {"kind": "ramp"}})),
        "reference.kind: unknown variant `ramp`, expected `step` or `doublePulse`"
    );
}

#[test]
fn contenders_are_checked_each_under_its_own_path() {
    let e = |spec: serde_json::Value| sepa::experiment::parse(spec).unwrap_err().to_string();
    assert_eq!(
        e(json!({"mode": "serial", "contenders": [{"law": "npd"}, {"law": "pd", "kv": [-1, 1]}]})),
        "contenders[1].kv[0] must be ≥ 0, got -1"
    );
    assert_eq!(
        e(json!({"mode": "serial", "contenders": []})),
        "contenders must be 1 to 6 contenders, got 0"
    );
    assert!(
        e(json!({"mode": "serial", "contenders": [{"law": "pd", "gain": 1}]}))
            .starts_with("contenders[0].gain: unknown field `gain`")
    );
    // A valid line-up: two PDs with their own Kv, named in the runs.
    let ex = sepa::experiment::parse(json!({"mode": "serial", "steps": [0.5], "samples": 11,
        "contenders": [{"law": "pd"}, {"law": "pd", "label": "PD, Kv·2", "kv": [9, 9]}]}))
    .unwrap();
    let runs = ex.run().unwrap().runs;
    assert_eq!(runs.len(), 2);
    assert_eq!(
        (runs[0].contender.as_str(), runs[1].contender.as_str()),
        ("pd", "PD, Kv·2")
    );
    assert_eq!(
        (
            runs[0].scenario.params[sepa::controller::KV],
            runs[1].scenario.params[sepa::controller::KV]
        ),
        ([4.5; 2], [9.0; 2])
    );
    // And the sweep takes them too, each map named.
    let sweep = sepa::sweep::parse(json!({"mode": "parallel", "samples": 21, "tEnd": 2,
        "d0": {"min": 0, "max": 1, "count": 2}, "steps": {"min": 0.5, "max": 1, "count": 2},
        "contenders": [{"law": "armstrong"}, {"law": "lewis", "label": "Lewis β 0", "beta": [0, 0]}]}))
    .unwrap();
    let result = sweep.run().unwrap();
    let names: Vec<&str> = result.maps.iter().map(|m| m.contender.as_str()).collect();
    assert_eq!(names, vec!["armstrong", "Lewis β 0"]);
}
