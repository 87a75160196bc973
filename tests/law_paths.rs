//! Every law of the schema through every path the crate has — a scenario (parsed and
//! simulated), a contender in an experiment, a sweep, a design — with each of its parameters
//! moved away from its default: the moved value must reach the run (a parameter that is parsed
//! but not wired leaves the run as it was and fails here), a value given at the top of a spec
//! must act as the contender's own, and another law's parameters must leave the run bit for
//! bit as it was.

use sepa::schema::{self, LawSchema, ParameterSchema};
use serde_json::{json, Value};

/// A valid value between the default and the lower design bound, per joint.
fn moved(p: &ParameterSchema) -> [f64; 2] {
    p.default.map(|d| {
        if p.bounds[0] > 0.0 {
            (d * p.bounds[0]).sqrt()
        } else {
            d / 2.0
        }
    })
}

/// `base` with `extra`'s fields set.
fn with(base: &Value, extra: &[(&str, Value)]) -> Value {
    let mut v = base.clone();
    for (k, x) in extra {
        v[*k] = x.clone();
    }
    v
}

fn simulate(v: &Value) -> Value {
    let out = sepa::run_json(v.clone()).unwrap_or_else(|e| panic!("{v}: {e}"));
    serde_json::to_value(out).unwrap()
}

/// The motion of a run: q(t) (what the law drove, not what it reports as `omega`).
fn motion(result: &Value) -> Value {
    result["q"].clone()
}

/// The runs of an experiment spec as JSON (their results, without the contender names).
fn experiment(v: &Value) -> Vec<Value> {
    let e = sepa::experiment::parse(v.clone()).unwrap_or_else(|e| panic!("{v}: {e}"));
    let runs = e.run().unwrap_or_else(|e| panic!("{v}: {e}")).runs;
    runs.iter()
        .map(|r| serde_json::to_value(&r.result).unwrap())
        .collect()
}

/// The maps of a sweep spec as JSON, without their names.
fn sweep(v: &Value) -> Vec<Value> {
    let r = sepa::sweep::run_json(v.clone()).unwrap_or_else(|e| panic!("{v}: {e}"));
    let mut maps = Vec::new();
    for m in serde_json::to_value(r).unwrap()["maps"].as_array().unwrap() {
        let mut m = m.clone();
        m.as_object_mut().unwrap().remove("contender");
        maps.push(m);
    }
    maps
}

fn design(v: &Value) -> Value {
    let a = sepa::design::run_json(v.clone()).unwrap_or_else(|e| panic!("{v}: {e}"));
    serde_json::to_value(a).unwrap()
}

fn laws() -> Vec<LawSchema> {
    schema::laws()
}

#[test]
fn every_parameter_of_every_law_reaches_a_simulated_scenario_and_no_other_laws_does() {
    let mut checked = 0;
    for law in laws() {
        let base = json!({"mode": "parallel", "controller": law.name, "target": [1.0, 0.5],
                          "tEnd": 4, "samples": 101});
        let reference = simulate(&base);
        for p in &law.parameters {
            let v = moved(p);
            let s = with(&base, &[(p.name, json!(v))]);
            let parsed = match sepa::scenario::parse(s.clone()).unwrap() {
                sepa::Input::One(s) => s,
                sepa::Input::Many(_) => unreachable!(),
            };
            assert_eq!(
                parsed.params.get(p.name),
                Some(v),
                "{}.{}",
                law.name,
                p.name
            );
            assert_ne!(
                motion(&simulate(&s)),
                motion(&reference),
                "{}.{} is parsed but does not move the robot otherwise",
                law.name,
                p.name
            );
            checked += 1;
        }
        // Every other law's own parameters moved at once: this law's run is unchanged.
        let others: Vec<(&str, Value)> = laws()
            .iter()
            .filter(|l| l.name != law.name)
            .flat_map(|l| l.parameters.iter().filter(|p| !p.shared))
            .filter(|p| !law.parameters.iter().any(|q| q.name == p.name))
            .map(|p| (p.name, json!(moved(p))))
            .collect();
        assert!(!others.is_empty());
        assert_eq!(
            simulate(&with(&base, &others)),
            reference,
            "{} reads another law's parameter",
            law.name
        );
    }
    let total: usize = laws().iter().map(|l| l.parameters.len()).sum();
    assert_eq!(checked, total);
}

#[test]
fn every_parameter_reaches_a_contenders_runs_from_its_own_value_and_from_the_spec() {
    for law in laws() {
        let spec = json!({"mode": "serial", "steps": [0.8], "samples": 81, "tEnd": 4});
        for p in &law.parameters {
            let v = json!(moved(p));
            let own = with(
                &spec,
                &[(
                    "contenders",
                    json!([{"law": law.name}, {"law": law.name, p.name: v}]),
                )],
            );
            let runs = experiment(&own);
            assert_ne!(
                motion(&runs[0]),
                motion(&runs[1]),
                "{}.{} as a contender's own",
                law.name,
                p.name
            );
            // The same value shared at the top of the spec is the contender's own value.
            let shared = with(
                &spec,
                &[
                    (p.name, v.clone()),
                    ("contenders", json!([{"law": law.name}])),
                ],
            );
            assert_eq!(
                experiment(&shared)[0],
                runs[1],
                "{}.{} shared",
                law.name,
                p.name
            );
        }
    }
}

#[test]
fn every_parameter_reaches_a_sweeps_maps() {
    for law in laws() {
        let spec = json!({"mode": "redundant", "samples": 101, "tEnd": 4,
                          "d0": {"min": -1, "max": 1, "count": 2},
                          "steps": {"min": 0.6, "max": 0.6, "count": 1}});
        for p in &law.parameters {
            let v = json!(moved(p));
            let maps = sweep(&with(
                &spec,
                &[(
                    "contenders",
                    json!([{"law": law.name}, {"law": law.name, p.name: v}]),
                )],
            ));
            assert_ne!(maps[0], maps[1], "{}.{} in a sweep", law.name, p.name);
            let shared = sweep(&with(
                &spec,
                &[(p.name, v), ("contenders", json!([{"law": law.name}]))],
            ));
            assert_eq!(
                shared[0], maps[1],
                "{}.{} shared in a sweep",
                law.name, p.name
            );
        }
    }
}

#[test]
fn every_parameter_reaches_a_design_as_a_free_value_and_as_a_condition() {
    for law in laws() {
        // One cell, so the verification grid is one cell too; a budget of one evaluates the
        // starting point, which the bounds pin.
        let spec = json!({"mode": "parallel", "law": law.name, "budget": 1,
                          "d0": {"min": 0.5, "max": 0.5, "count": 1},
                          "steps": {"min": 1.0, "max": 1.0, "count": 1},
                          "conditions": {"samples": 201, "tEnd": 5}});
        let pin = |name: &str, v: f64| json!({ name: {"min": v, "max": v} });
        for p in &law.parameters {
            let v = moved(p)[0];
            let at = |x: f64| design(&with(&spec, &[("free", pin(p.name, x))]));
            let (moved_answer, default_answer) = (at(v), at(p.default[0]));
            assert_eq!(moved_answer["gains"][p.name], json!([v, v]));
            let outcome = |a: &Value| {
                (
                    a["worst"].clone(),
                    a["verified"].clone(),
                    a["history"].clone(),
                )
            };
            assert_ne!(
                outcome(&moved_answer),
                outcome(&default_answer),
                "{}.{} free in a design",
                law.name,
                p.name
            );
            // As a condition (another parameter free and pinned at its default), the value is
            // the one every cell runs with and the answer reports.
            let other = law.parameters.iter().find(|q| q.name != p.name).unwrap();
            let mut conditions = spec["conditions"].clone();
            conditions[p.name] = json!(moved(p));
            let given = design(&with(
                &spec,
                &[
                    ("free", pin(other.name, other.default[0])),
                    ("conditions", conditions),
                ],
            ));
            assert_eq!(given["gains"][p.name], json!(moved(p)));
            assert_eq!(
                outcome(&given),
                outcome(&moved_answer),
                "{}.{} as a condition",
                law.name,
                p.name
            );
        }
    }
}

#[test]
fn a_contender_refuses_a_name_no_law_has_and_lists_the_registrys() {
    let e = |contender: Value| {
        sepa::experiment::parse(json!({"mode": "serial", "contenders": [contender]}))
            .unwrap_err()
            .to_string()
    };
    let message = e(json!({"law": "pd", "lamda": [2, 2]}));
    let mut want = vec!["`law`".to_string(), "`label`".to_string()];
    for id in sepa::controller::ParamId::all() {
        want.push(format!("`{}`", id.name()));
    }
    assert_eq!(
        message,
        format!(
            "contenders[0].lamda: unknown field `lamda`, expected one of {}",
            want.join(", ")
        )
    );
    assert!(e(json!({"law": "pdx"}))
        .starts_with("contenders[0].law: unknown variant `pdx`, expected one of `npd`, `pd`"));
    assert_eq!(
        e(json!({"kv": [1, 1]})),
        "contenders[0]: missing field `law`"
    );
}
