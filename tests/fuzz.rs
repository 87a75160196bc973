//! Fuzzing `sepa::run_json`, the one parse-and-run path behind the CLI and the wasm facade,
//! with JSON shaped like scenarios: right and wrong types, extremes (1e308, −0.0, 5e−324,
//! u64::MAX), missing and extra fields, batches, nested junk.
//!
//! Properties: no panic; every `Ok` result is finite and has the requested number of samples in
//! every series; every `Err` names a field (`kp[1]`, `[2].mode`, `scenario`, `samples`, …) or,
//! for a numerical failure, the time reached.
//!
//! Cost: most generated scenarios have tEnd ≤ 2 s and ≤ 60 samples; one family sits at the caps
//! (tEnd = 1000 s, or 100001 samples) with moderate gains, so the caps are exercised without a
//! stiff 1000 s run (which would be the 10⁶-step cap, seconds in a debug build).
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};
use serde_json::{json, Map, Value};
use std::cell::Cell;

const FIELDS: [&str; 14] = [
    "mode",
    "controller",
    "kp",
    "kv",
    "lambda",
    "k",
    "friction",
    "q0",
    "qdot0",
    "target",
    "tEnd",
    "samples",
    "rtol",
    "atol",
];
/// Unknown keys the generator adds (at the top, or inside junk objects); errors name these too.
const EXTRA_KEYS: [&str; 6] = ["foo", "Kp", "t_end", "steps", "x", "0"];

fn special_number() -> impl Strategy<Value = Value> {
    prop::sample::select(vec![
        json!(0.0),
        json!(-0.0),
        json!(1e308),
        json!(-1e308),
        json!(5e-324),
        json!(1e-300),
        json!(u64::MAX),
        json!(i64::MIN),
        json!(1e4),
        json!(10000.000001),
        json!(100),
        json!(-100.5),
        json!(1000.0),
        json!(100001),
        json!(2.220446049250313e-14),
        json!(1),
        json!(-1),
        json!(0.5),
    ])
}

fn number_in(lo: f64, hi: f64) -> impl Strategy<Value = Value> {
    prop_oneof![30 => (lo..hi).prop_map(|v| json!(v)), 1 => special_number()]
}

/// Any JSON, up to two levels of nesting.
fn junk() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        special_number(),
        any::<f64>()
            .prop_filter("JSON numbers are finite", |v| v.is_finite())
            .prop_map(|v| json!(v)),
        prop::sample::select(vec![
            "parallel", "npd", "", "NaN", "Infinity", "1e3", "serial "
        ])
        .prop_map(|s| json!(s)),
    ];
    leaf.prop_recursive(2, 8, 3, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..4).prop_map(Value::Array),
            prop::collection::btree_map(
                prop::sample::select(vec!["mode", "kp", "x", "0"]).prop_map(str::to_owned),
                inner,
                0..3
            )
            .prop_map(|m| Value::Object(m.into_iter().collect())),
        ]
    })
}

/// A [f64; 2] field with numbers mostly in [lo, hi), now and then an extreme.
fn pair(lo: f64, hi: f64) -> BoxedStrategy<Value> {
    [number_in(lo, hi), number_in(lo, hi)]
        .prop_map(|[a, b]| json!([a, b]))
        .boxed()
}

/// A value of the wrong shape for any field: junk, or a pair of the wrong length or with a
/// junk element.
fn bad_value() -> impl Strategy<Value = Value> {
    prop_oneof![
        3 => junk(),
        1 => number_in(-5.0, 5.0).prop_map(|a| json!([a])),
        1 => [number_in(-5.0, 5.0), number_in(-5.0, 5.0), number_in(-5.0, 5.0)].prop_map(|v| json!(v)),
        1 => (number_in(-5.0, 5.0), junk()).prop_map(|(a, j)| json!([a, j])),
    ]
}

/// Present (3 in 4) or absent.
fn field(good: BoxedStrategy<Value>) -> impl Strategy<Value = Option<Value>> {
    prop_oneof![3 => good.prop_map(Some), 1 => Just(None)]
}

/// A cheap scenario-shaped object: every field sensible or absent (mode and target nearly
/// always there), then 0, 1 or 2 fields (or unknown keys) overwritten by a value of the wrong
/// shape.
fn scenario_like() -> impl Strategy<Value = Value> {
    let mode = prop::sample::select(vec!["parallel", "redundant", "serial"]).prop_map(|s| json!(s));
    let controller = prop::sample::select(vec!["npd", "pd"]).prop_map(|s| json!(s));
    let samples = prop_oneof![
        6 => (2u64..60).prop_map(|n| json!(n)),
        2 => (2u64..60).prop_map(|n| json!(n as f64)),
        1 => prop::sample::select(vec![json!(10.5), json!(1), json!(0), json!(-3), json!(1e20)]),
    ];
    let values = (
        (
            prop_oneof![30 => mode.prop_map(Some), 1 => Just(None)],
            field(controller.boxed()),
            field(pair(0.1, 100.0)),
            field(pair(0.0, 50.0)),
            field(pair(0.1, 10.0)),
            field(pair(0.1, 20.0)),
            field(pair(0.0, 2.0)),
        ),
        (
            field(pair(-3.5, 3.5)),
            field(pair(-10.0, 10.0)),
            prop_oneof![30 => pair(-3.5, 3.5).prop_map(Some), 1 => Just(None)],
            field(number_in(0.01, 2.0).boxed()),
            field(samples.boxed()),
            field(number_in(1e-10, 1e-3).boxed()),
            field(number_in(1e-12, 1e-6).boxed()),
        ),
        prop_oneof![
            10 => Just(vec![]),
            6 => prop::collection::vec((prop::sample::select(corruptible()), bad_value()), 1..=1),
            3 => prop::collection::vec((prop::sample::select(corruptible()), bad_value()), 2..=2),
        ],
    );
    values.prop_map(
        |((a0, a1, a2, a3, a4, a5, a6), (b0, b1, b2, b3, b4, b5, b6), bad)| {
            let mut m = Map::new();
            let vals = [a0, a1, a2, a3, a4, a5, a6, b0, b1, b2, b3, b4, b5, b6];
            for (name, v) in FIELDS.iter().zip(vals) {
                if let Some(v) = v {
                    m.insert((*name).to_owned(), v);
                }
            }
            for (k, v) in bad {
                m.insert(k.to_owned(), v);
            }
            Value::Object(m)
        },
    )
}

/// Fields that may be overwritten with a bad value: every scenario field and the first four
/// unknown keys.
fn corruptible() -> Vec<&'static str> {
    FIELDS.iter().chain(&EXTRA_KEYS[..4]).copied().collect()
}

/// Valid scenarios at the caps, with moderate gains.
fn at_the_caps() -> impl Strategy<Value = Value> {
    (
        prop::sample::select(vec!["parallel", "redundant", "serial"]),
        prop::sample::select(vec!["npd", "pd"]),
        [-3.0..3.0, -3.0..3.0],
        prop_oneof![
            Just(json!({"tEnd": 1000, "samples": 11})),
            Just(json!({"tEnd": 1, "samples": 100001})),
            Just(json!({"rtol": 2.220446049250313e-14, "atol": 1e-300, "tEnd": 0.5, "samples": 5})),
            Just(json!({"qdot0": [100, -100], "tEnd": 0.5, "samples": 5})),
        ],
    )
        .prop_map(|(mode, law, target, caps)| {
            let mut v = json!({"mode": mode, "controller": law, "target": target});
            for (k, x) in caps.as_object().unwrap() {
                v[k] = x.clone();
            }
            v
        })
}

fn input() -> impl Strategy<Value = Value> {
    prop_oneof![
        30 => scenario_like(),
        6 => prop::collection::vec(scenario_like(), 1..4).prop_map(Value::Array),
        1 => at_the_caps(),
        2 => junk(),
        1 => Just(json!([])),
    ]
}

/// The path in an error message names a field: `[i]`, `[i].name…`, or `name…`, where name is a
/// scenario field, `scenario`, or an unknown key the input carried; then `[j]` indices.
fn names_a_field(path: &str) -> bool {
    let mut rest = path;
    if let Some(stripped) = rest.strip_prefix('[') {
        let Some(close) = stripped.find(']') else {
            return false;
        };
        if !stripped[..close].chars().all(|c| c.is_ascii_digit()) || close == 0 {
            return false;
        }
        rest = &stripped[close + 1..];
        if rest.is_empty() {
            return true;
        }
        let Some(r) = rest.strip_prefix('.') else {
            return false;
        };
        rest = r;
    }
    let name_end = rest.find('[').unwrap_or(rest.len());
    let name = &rest[..name_end];
    let known = name == "scenario" || FIELDS.contains(&name) || EXTRA_KEYS.contains(&name);
    let indices = &rest[name_end..];
    known
        && indices.split_terminator(']').all(|ix| {
            ix.strip_prefix('[')
                .is_some_and(|d| !d.is_empty() && d.chars().all(|c| c.is_ascii_digit()))
        })
}

fn requested_samples(v: &Value) -> usize {
    v.get("samples")
        .and_then(Value::as_f64)
        .map_or(1001, |n| n as usize)
}

/// `tEnd` as the input gives it, or the default.
fn requested_t_end(v: &Value) -> f64 {
    v.get("tEnd").and_then(Value::as_f64).unwrap_or(10.0)
}

fn check_result(r: &sepa::SimResult, n: usize, t_end: f64) -> Result<(), TestCaseError> {
    // The uniform grid of SPEC §6, from 0 to exactly tEnd.
    prop_assert_eq!(r.t[0], 0.0);
    prop_assert_eq!(r.t[n - 1], t_end);
    let dt = t_end / (n - 1) as f64;
    // Rounding of j·tEnd/(n − 1), plus two subnormal steps for a tEnd as small as 5e-324.
    let slack = 4.0 * f64::EPSILON * t_end + 2.0 * f64::from_bits(1);
    for (j, t) in r.t.iter().enumerate() {
        prop_assert!((t - j as f64 * dt).abs() <= slack, "t[{j}] = {t:e}");
    }
    prop_assert!(r.t.windows(2).all(|w| w[0] <= w[1]), "grid not increasing");
    let series: Vec<&Vec<f64>> = [&r.t, &r.lyapunov, &r.motors.a, &r.motors.b, &r.motors.c]
        .into_iter()
        .chain(r.q.iter())
        .chain(r.qdot.iter())
        .chain(r.e.iter())
        .chain(r.u.iter())
        .chain(r.omega.iter())
        .collect();
    for s in series {
        prop_assert_eq!(s.len(), n);
        prop_assert!(
            s.iter().all(|v| v.is_finite()),
            "non-finite value in a result"
        );
    }
    let m = r.metrics.iter().flatten();
    for m in m {
        prop_assert!(m.overshoot_pct.is_finite() && m.peak_time.is_finite());
    }
    prop_assert!(r.torque.effort.is_finite() && r.torque.effort >= 0.0);
    Ok(())
}

#[test]
fn run_json_never_panics_and_answers_with_data_or_a_named_field() {
    let cases = 1500;
    let counts = [Cell::new(0u32), Cell::new(0), Cell::new(0), Cell::new(0)]; // ok, invalid, numerical, runs
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 200,
        ..Config::default()
    });
    let outcome = runner.run(&input(), |v| {
        match sepa::run_json(v.clone()) {
            Ok(sepa::Output::One(r)) => {
                prop_assert!(v.is_object(), "one result for {v}");
                check_result(&r, requested_samples(&v), requested_t_end(&v))?;
                counts[0].set(counts[0].get() + 1);
                counts[3].set(counts[3].get() + 1);
            }
            Ok(sepa::Output::Many(rs)) => {
                let items = v.as_array().expect("many results only for an array");
                prop_assert_eq!(rs.len(), items.len());
                for (r, item) in rs.iter().zip(items) {
                    check_result(r, requested_samples(item), requested_t_end(item))?;
                }
                counts[0].set(counts[0].get() + 1);
                counts[3].set(counts[3].get() + rs.len() as u32);
            }
            Err(sepa::Error::Invalid(e)) => {
                let msg = e.to_string();
                prop_assert!(names_a_field(e.path()), "path {:?} in {msg:?}", e.path());
                prop_assert!(msg.starts_with(e.path()), "{msg:?}");
                prop_assert!(!msg.contains('\n'), "one line: {msg:?}");
                counts[1].set(counts[1].get() + 1);
            }
            Err(e) => {
                let msg = e.to_string();
                prop_assert!(msg.contains(" at t = ") && msg.ends_with(" s"), "{msg:?}");
                counts[2].set(counts[2].get() + 1);
            }
        }
        Ok(())
    });
    println!(
        "fuzz: {cases} cases: {} ran ({} simulations), {} refused with a field, {} failed numerically",
        counts[0].get(),
        counts[3].get(),
        counts[1].get(),
        counts[2].get()
    );
    if let Err(e) = outcome {
        panic!("{e}");
    }
    // The generator must reach both sides, or the test proves little.
    assert!(counts[0].get() > cases / 10, "too few valid cases");
    assert!(counts[1].get() > cases / 10, "too few invalid cases");
}

#[test]
fn the_path_checker_itself_accepts_paths_and_refuses_other_text() {
    for ok in [
        "kp[1]",
        "[2].mode",
        "scenario",
        "samples",
        "[0]",
        "[12].qdot0[0]",
        "foo",
    ] {
        assert!(names_a_field(ok), "{ok}");
    }
    for bad in [
        "",
        "kp[x]",
        "[a].mode",
        "bar",
        "[1]mode",
        "integration failed",
        "kp[]",
    ] {
        assert!(!names_a_field(bad), "{bad}");
    }
}

/// Results finite in every series but not in a derived number, which serde_json would write as
/// `null` (a case this fuzzer finds).
#[test]
fn derived_numbers_that_overflow_are_saturated_or_errors_never_nulls() {
    // A 100 rad/s kick with k·|q̇| past the clamp: Ω ≈ 1.7e300, τ ≈ 4.6e302 N·m is finite but
    // τ² is not. The trajectory is fine, so the run succeeds and the effort saturates.
    let kick = json!({
        "mode": "parallel", "q0": [0, 0], "target": [0, 0], "qdot0": [0, 100],
        "kp": [0.1, 0.1], "kv": [0, 2.67], "k": [0.1, 11.9], "lambda": [0.1, 0.1],
        "tEnd": 0.01, "samples": 2, "rtol": 1e-10, "atol": 1e-12
    });
    let Ok(sepa::Output::One(r)) = sepa::run_json(kick) else {
        panic!("the kick runs");
    };
    assert!(r.torque.peak.b > 1e300 && r.torque.peak.b.is_finite());
    assert_eq!(r.torque.effort, f64::MAX);
    let v = serde_json::to_value(&r).unwrap();
    assert_eq!(
        v["torque"]["effort"].as_f64(),
        Some(f64::MAX),
        "effort must stay a number"
    );
    // A step of 5e-324 rad (the smallest subnormal) and a velocity: r = (q − q0)/s = ∞, so the
    // overshoot has no value; that is an error naming the field and the time (CLI exit 1).
    let tiny = json!({
        "mode": "serial", "q0": [0, 0], "target": [5e-324, 0], "qdot0": [1, 0],
        "tEnd": 0.5, "samples": 3
    });
    let msg = sepa::run_json(tiny).unwrap_err().to_string();
    assert_eq!(msg, "metrics is not finite at t = 0.25 s");
    // In a batch the index comes first.
    let tiny = json!([{"mode": "serial", "target": [0, 1]},
                      {"mode": "serial", "q0": [0, 0], "target": [5e-324, 0], "qdot0": [1, 0]}]);
    let msg = sepa::run_json(tiny).unwrap_err().to_string();
    assert!(
        msg.starts_with("[1]: metrics is not finite at t = "),
        "{msg}"
    );
}

/// The fields of SPEC §10–§11, for the second fuzzer.
const NEW_FIELDS: [&str; 11] = [
    "ki",
    "omega0",
    "eMax",
    "dkp",
    "dkv",
    "eSwitch",
    "beta",
    "e0",
    "reference",
    "disturbances",
    "load",
];

/// A law, its parameters and the inputs of SPEC §10–§11, each sensible, extreme or wrong.
fn with_new_fields() -> impl Strategy<Value = Value> {
    let law = prop::sample::select(vec!["npd", "pd", "pid", "seraji", "armstrong", "lewis"]);
    let params = prop::collection::vec(
        (
            prop::sample::select(NEW_FIELDS[..8].to_vec()),
            prop_oneof![4 => pair(0.0, 3.5), 1 => pair(-5.0, 1e5), 1 => bad_value().boxed()],
        ),
        0..5,
    );
    let reference = prop_oneof![
        2 => Just(json!({"kind": "step"})),
        4 => (number_in(0.01, 1.5), number_in(0.0, 1.0))
            .prop_map(|(w, g)| json!({"kind": "doublePulse", "width": w, "gap": g})),
        1 => prop::sample::select(vec![
            json!({"kind": "doublePulse", "width": -1, "gap": 0}),
            json!({"kind": "doublePulse", "width": 1}),
            json!({"kind": "ramp"}),
            json!({"kind": "step", "width": 1}),
            json!("step"),
        ]),
    ];
    let pulse = (
        number_in(-0.5, 2.5),
        number_in(-0.1, 1.0),
        pair(-50.0, 50.0),
    )
        .prop_map(|(t, d, f)| json!({"t": t, "duration": d, "torque": f}));
    let disturbances = prop_oneof![
        4 => prop::collection::vec(pulse, 0..4).prop_map(Value::Array),
        1 => Just(Value::Array(vec![json!({"t": 0.1, "duration": 0.05, "torque": [1, 1]}); 21])),
        1 => bad_value().boxed(),
    ];
    (
        prop::sample::select(vec!["parallel", "redundant", "serial"]),
        law,
        pair(-2.0, 2.0),
        params,
        prop::option::of(reference),
        prop::option::of(disturbances),
        prop::option::of(prop_oneof![3 => pair(-20.0, 20.0), 1 => bad_value().boxed()]),
        number_in(0.05, 2.0),
        2u64..40,
    )
        .prop_map(
            |(mode, law, target, params, reference, dist, load, t_end, n)| {
                let mut v = json!({"mode": mode, "controller": law, "target": target,
                "tEnd": t_end, "samples": n});
                for (k, x) in params {
                    v[k] = x;
                }
                if let Some(r) = reference {
                    v["reference"] = r;
                }
                if let Some(d) = dist {
                    v["disturbances"] = d;
                }
                if let Some(l) = load {
                    v["load"] = l;
                }
                v
            },
        )
}

#[test]
fn scenarios_with_every_new_field_never_panic() {
    let cases = 400;
    let ok = Cell::new(0u32);
    let refused = Cell::new(0u32);
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 100,
        ..Config::default()
    });
    let outcome = runner.run(&with_new_fields(), |v| {
        match sepa::run_json(v.clone()) {
            Ok(sepa::Output::One(r)) => {
                check_result(&r, requested_samples(&v), requested_t_end(&v))?;
                let t_end = requested_t_end(&v);
                prop_assert!(r.events.windows(2).all(|w| w[0].t < w[1].t));
                for e in &r.events {
                    prop_assert!(e.t > 0.0 && e.t < t_end, "event at {}", e.t);
                    prop_assert!(e.peak_error.iter().all(|p| p.is_finite() && *p >= 0.0));
                    for rec in e.recovery_time.iter().flatten() {
                        prop_assert!(*rec >= 0.0 && *rec <= t_end);
                    }
                }
                ok.set(ok.get() + 1);
            }
            Ok(sepa::Output::Many(_)) => prop_assert!(false, "one object in, one result out"),
            Err(sepa::Error::Invalid(e)) => {
                let path = e.path();
                let name = path.split(['[', '.']).next().unwrap_or("");
                prop_assert!(
                    NEW_FIELDS.contains(&name) || FIELDS.contains(&name),
                    "path {path:?} in {e}"
                );
                prop_assert!(!e.to_string().contains('\n'));
                refused.set(refused.get() + 1);
            }
            Err(e) => {
                let msg = e.to_string();
                prop_assert!(msg.contains(" at t = ") && msg.ends_with(" s"), "{msg:?}");
            }
        }
        Ok(())
    });
    if let Err(e) = outcome {
        panic!("{e}");
    }
    assert!(ok.get() > cases / 10, "too few valid cases: {}", ok.get());
    assert!(
        refused.get() > cases / 10,
        "too few refused: {}",
        refused.get()
    );
}
