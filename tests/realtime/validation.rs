//! The real-time fields' validation: the messages, and fuzzed fields against the rules.

use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};
use serde_json::json;

#[test]
fn validation_names_the_fields() {
    let msg = |extra: serde_json::Value| {
        let mut v = json!({"mode": "parallel", "target": [0.5, 1.0]});
        for (k, x) in extra.as_object().unwrap() {
            v[k] = x.clone();
        }
        sepa::run_json(v).unwrap_err().to_string()
    };
    assert_eq!(
        msg(json!({"torqueLimit": [1, 0, 2]})),
        "torqueLimit[1] must be > 0, got 0"
    );
    assert_eq!(
        msg(json!({"controlRate": -5})),
        "controlRate must be > 0, got -5"
    );
    assert!(msg(json!({"controlRate": 20000, "tEnd": 10}))
        .starts_with("controlRate must be such that controlRate·tEnd ≤ 100000 control instants a run (tEnd = 10)"));
    assert_eq!(
        msg(json!({"controlRate": 100, "delay": 101})),
        "delay must be a whole number of periods from 0 to 100, got 101"
    );
    assert!(msg(json!({"delay": 1.5})).starts_with("delay: invalid value"));
    assert_eq!(
        msg(json!({"encoder": 2})),
        "encoder must be a whole number of counts from 4 to 1073741824, got 2"
    );
    assert_eq!(
        msg(json!({"controlRate": 100, "velocityFilterHz": 50})),
        "velocityFilterHz must be < controlRate/2 = 50 Hz (the Nyquist rate), got 50"
    );
    // null is "off".
    let ok = json!({"mode": "parallel", "target": [0.5, 1.0], "torqueLimit": null,
        "controlRate": null, "encoder": null, "velocityFilterHz": null, "delay": 0});
    assert!(sepa::run_json(ok).is_ok());
}

/// The SPEC §12 rules, restated: every field that a scenario with these real-time values breaks
/// (empty if it is valid).
fn broken_real_time_fields(
    limit: Option<[f64; 3]>,
    rate: Option<f64>,
    delay: u32,
    encoder: Option<u32>,
    filter: Option<f64>,
    t_end: f64,
) -> Vec<&'static str> {
    let mut broken = Vec::new();
    if let Some(l) = limit {
        for (m, name) in ["torqueLimit[0]", "torqueLimit[1]", "torqueLimit[2]"]
            .into_iter()
            .enumerate()
        {
            if !(l[m] > 0.0 && l[m] <= 1e4) {
                broken.push(name);
            }
        }
    }
    if rate.is_some_and(|r| !(r > 0.0 && r <= 1e5 && r * t_end <= 1e5)) {
        broken.push("controlRate");
    }
    if delay > 100 {
        broken.push("delay");
    }
    if encoder.is_some_and(|c| !(4..=1 << 30).contains(&c)) {
        broken.push("encoder");
    }
    if let Some(f) = filter {
        if !(f > 0.0 && f <= 5e4) || rate.is_some_and(|r| r > 0.0 && f >= r / 2.0) {
            broken.push("velocityFilterHz");
        }
    }
    broken
}

/// The time an integration failure reports (s).
fn time_reached(e: &sepa::integrator::IntegrationError) -> f64 {
    use sepa::integrator::IntegrationError::*;
    match *e {
        TooManySteps { t, .. } | StepSizeUnderflow { t, .. } | NonFinite { t } => t,
        TooManySwitches { t, .. } => t,
    }
}

#[test]
fn fuzzed_real_time_fields_are_refused_by_name_or_run_within_their_limits() {
    // A scenario the rules refuse fails naming a field it breaks; one they accept runs with
    // finite series and every motor within its limit, or fails numerically at a time within
    // the run.
    let number = |lo: f64, hi: f64| prop_oneof![Just(None), (lo..hi).prop_map(Some)];
    let strategy = (
        prop::sample::select(vec!["npd", "pd", "pid", "seraji", "armstrong", "lewis"]),
        prop::sample::select(vec!["parallel", "redundant", "serial"]),
        prop_oneof![
            Just(None),
            prop::array::uniform3(-1.0..30.0f64).prop_map(Some)
        ],
        number(-10.0, 3000.0),
        0u32..120,
        prop_oneof![Just(None), (0u32..100_000).prop_map(Some)],
        number(-1.0, 2000.0),
        prop::array::uniform2(-3.0..3.0f64),
        0.1..4.0f64,
    );
    let mut runner = TestRunner::new(Config {
        cases: 150,
        ..Config::default()
    });
    runner
        .run(
            &strategy,
            |(law, mode, limit, rate, delay, enc, filt, target, t_end)| {
                let v = json!({"mode": mode, "controller": law, "target": target, "tEnd": t_end,
                "samples": 101, "torqueLimit": limit, "controlRate": rate, "delay": delay,
                "encoder": enc, "velocityFilterHz": filt});
                let broken = broken_real_time_fields(limit, rate, delay, enc, filt, t_end);
                match (sepa::run_json(v), broken.is_empty()) {
                    (Ok(sepa::Output::One(r)), true) => {
                        prop_assert_eq!(r.t.len(), 101);
                        for series in r.q.iter().chain(&r.qdot).chain(&r.u) {
                            prop_assert!(series.iter().all(|x| x.is_finite()));
                        }
                        if let Some(l) = limit {
                            for (m, tau) in r.motors.values().iter().enumerate() {
                                prop_assert!(tau.iter().all(|t| t.abs() <= l[m]), "motor {}", m);
                            }
                        }
                    }
                    (Ok(_), true) => prop_assert!(false, "one scenario, one result"),
                    (Ok(_), false) => {
                        prop_assert!(false, "{:?} broken, but the run was accepted", broken)
                    }
                    (Err(e), false) => {
                        let text = e.to_string();
                        let named = broken
                            .iter()
                            .any(|f| text.starts_with(&format!("{f} must ")));
                        prop_assert!(named, "{:?} broken, refused as: {}", broken, text);
                    }
                    // A valid scenario may still fail numerically (a long delay can make the
                    // loop unstable until the step cap ends it), saying when: never refused.
                    (Err(sepa::Error::Numerical { source, .. }), true) => {
                        let t = time_reached(&source);
                        prop_assert!((0.0..=t_end).contains(&t), "{}", source);
                    }
                    (Err(sepa::Error::NonFinite { t, .. }), true) => {
                        prop_assert!((0.0..=t_end).contains(&t));
                    }
                    (Err(e), true) => prop_assert!(false, "a valid scenario was refused: {}", e),
                }
                Ok(())
            },
        )
        .unwrap();
}
