//! The one description (SPEC §20) against what the crate does: the schema's laws are the
//! registry's, its fields are exactly the fields a scenario accepts (each wired to the parsed
//! scenario, each default the one an absent field stands for), every law's bounds sit inside
//! its rule, and the JSON has the documented shape.

use sepa::controller::{Law, ParamId, Params, PARAMETERS};
use sepa::robot::Mode;
use sepa::scenario::{self, Input, Scenario};
use sepa::schema::{self, FieldSchema};
use serde_json::{json, Value};

fn one(v: Value) -> Result<Scenario, String> {
    match scenario::parse(v) {
        Ok(Input::One(s)) => Ok(s),
        Ok(Input::Many(_)) => Err("a batch".into()),
        Err(e) => Err(e.to_string()),
    }
}

fn minimal() -> Value {
    json!({"mode": "parallel", "target": [0.0, 0.0]})
}

/// The names serde lists when it refuses an unknown field, in order.
fn expected_names(message: &str) -> Vec<String> {
    let list = message
        .split("expected one of ")
        .nth(1)
        .unwrap_or_else(|| panic!("no list in {message}"));
    list.split(", ")
        .map(|n| n.trim_matches('`').to_string())
        .collect()
}

#[test]
fn the_schema_lists_the_six_laws_of_the_registry_with_their_parameters() {
    let s = schema::schema();
    let names: Vec<&str> = s.laws.iter().map(|l| l.name).collect();
    assert_eq!(names, ["npd", "pd", "pid", "seraji", "armstrong", "lewis"]);
    let labels: Vec<&str> = s.laws.iter().map(|l| l.label).collect();
    assert_eq!(labels, ["NPD", "PD", "PID", "Seraji", "Armstrong", "Lewis"]);
    for (law, l) in Law::ALL.into_iter().zip(&s.laws) {
        assert_eq!(law.name(), l.name);
        let own: Vec<&str> = l.parameters.iter().map(|p| p.name).collect();
        let registry: Vec<&str> = law.parameters().map(ParamId::name).collect();
        assert_eq!(own, registry, "{}", l.name);
        // Kp and Kv first, shared; the law's own after.
        assert_eq!(&own[..2], ["kp", "kv"]);
        assert!(l.parameters[..2].iter().all(|p| p.shared));
        assert!(l.parameters[2..].iter().all(|p| !p.shared));
    }
    // Every parameter of the registry belongs to exactly the laws that read it.
    for id in ParamId::all() {
        let holders = s
            .laws
            .iter()
            .filter(|l| l.parameters.iter().any(|p| p.name == id.name()))
            .count();
        let want = if id.owner().is_none() {
            s.laws.len()
        } else {
            1
        };
        assert_eq!(holders, want, "{}", id.name());
    }
    assert_eq!(
        s.charts,
        ["response", "torque", "phase", "omega", "lyapunov", "robot", "map"]
    );
    let modes: Vec<&str> = s.modes.iter().map(|m| m.name).collect();
    assert_eq!(modes, ["parallel", "redundant", "serial"]);
    // Motor C is passive in the parallel mode only.
    for m in &s.modes {
        let active: Vec<bool> = m.motors.iter().map(|m| m.active).collect();
        let want = if m.name == "parallel" {
            [true, true, false]
        } else {
            [true; 3]
        };
        assert_eq!(active, want, "{}", m.name);
    }
}

#[test]
fn the_schema_fields_are_exactly_the_fields_a_scenario_accepts_in_order() {
    let fields = schema::fields();
    let listed: Vec<&str> = fields.iter().map(|f| f.name).collect();
    // The parser's own list, from its refusal of an unknown field.
    let mut v = minimal();
    v["noSuchField"] = json!(1);
    let accepted = expected_names(&one(v).unwrap_err());
    assert_eq!(listed, accepted);
    // And every registry parameter is a field, attributed to its law.
    for id in ParamId::all() {
        let f = fields.iter().find(|f| f.name == id.name()).unwrap();
        assert_eq!(f.law, id.owner().map(Law::name), "{}", id.name());
        assert_eq!(f.default, json!(id.parameter().default));
    }
    let mut unique = listed.clone();
    unique.sort_unstable();
    unique.dedup();
    assert_eq!(unique.len(), listed.len(), "names are unique");
}

/// A valid value other than the default for each field (a field the table gains fails here
/// until it has one).
fn other_value(f: &FieldSchema) -> Value {
    if let Some(id) = ParamId::named(f.name) {
        let p = id.parameter();
        // Between the default and the lower design bound (inside the rule).
        let v = p.default.map(|d| {
            if p.bounds.0 > 0.0 {
                (d * p.bounds.0).sqrt()
            } else {
                d / 2.0
            }
        });
        return json!(v);
    }
    match f.name {
        "mode" => json!("serial"),
        "controller" => json!("lewis"),
        "friction" => json!([0.1, 0.2]),
        "q0" => json!([0.3, 1.0]),
        "qdot0" => json!([0.1, -0.2]),
        "target" => json!([0.5, 0.25]),
        "tEnd" => json!(3.5),
        "samples" => json!(77),
        "rtol" => json!(1e-8),
        "atol" => json!(1e-10),
        "reference" => json!({"kind": "doublePulse", "width": 0.5, "gap": 0.25}),
        "disturbances" => json!([{"t": 1.0, "duration": 0.5, "torque": [1.0, -1.0]}]),
        "load" => json!([0.5, -0.5]),
        "torqueLimit" => json!([10.0, 11.0, 12.0]),
        "controlRate" => json!(250.0),
        "delay" => json!(2),
        "encoder" => json!(4096),
        "velocityFilterHz" => json!(20.0),
        other => panic!("no test value for the scenario field {other}"),
    }
}

#[test]
fn each_field_is_wired_to_the_parsed_scenario_and_its_default_is_the_absent_fields() {
    let defaults = one(minimal()).unwrap();
    assert_eq!(defaults, Scenario::new(Mode::Parallel, [0.0, 0.0]));
    for f in schema::fields() {
        if f.required {
            let mut v = minimal();
            v.as_object_mut().unwrap().remove(f.name);
            let err = one(v).unwrap_err();
            assert_eq!(err, format!("scenario: missing field `{}`", f.name));
        } else {
            // The documented default, given, is the absent field.
            let mut v = minimal();
            v[f.name] = f.default.clone();
            assert_eq!(one(v).unwrap(), defaults, "{} at its default", f.name);
        }
        // Another value reaches the scenario, and the scenario writes it back as given.
        let mut v = minimal();
        let value = other_value(&f);
        v[f.name] = value.clone();
        let s = one(v).unwrap_or_else(|e| panic!("{}: {e}", f.name));
        assert_ne!(s, defaults, "{} is not wired", f.name);
        let written = serde_json::to_value(&s).unwrap();
        assert_eq!(written[f.name], value, "{} written back", f.name);
        assert_eq!(one(written).unwrap(), s, "{} round trip", f.name);
    }
}

#[test]
fn every_bound_and_default_is_inside_its_rule_and_the_laws_own_rules() {
    for id in ParamId::all() {
        let p = id.parameter();
        let (lo, hi) = p.bounds;
        assert!(lo <= hi, "{}", p.name);
        for v in [lo, hi, p.default[0], p.default[1]] {
            p.rule.check(p.name, v).unwrap();
        }
        assert!(
            p.default.iter().all(|&d| (lo..=hi).contains(&d)),
            "{}",
            p.name
        );
    }
    // Each law's own parameters all at their lower, or all at their upper bounds keep the
    // rules that tie them together (Seraji's ω0·eMax ≤ 20).
    for law in Law::ALL {
        for end in [0, 1] {
            let mut s = Scenario::new(Mode::Parallel, [0.0, 0.0]);
            s.controller = law;
            for id in law.parameters() {
                let b = id.parameter().bounds;
                s.params[id] = [if end == 0 { b.0 } else { b.1 }; 2];
            }
            s.validate()
                .unwrap_or_else(|e| panic!("{} at its bounds: {e}", law.name()));
        }
    }
    assert_eq!(
        Params::DEFAULT.iter().map(|(_, v)| v).collect::<Vec<_>>(),
        PARAMETERS.iter().map(|p| p.default).collect::<Vec<_>>()
    );
}

#[test]
fn the_paper_laws_come_first_and_their_parameters_stand_before_friction() {
    let paper: Vec<bool> = Law::ALL.map(|l| l.description().paper).to_vec();
    let first_other = paper.iter().position(|p| !p).unwrap();
    assert!(paper[first_other..].iter().all(|p| !p));
    let names: Vec<&str> = schema::fields().iter().map(|f| f.name).collect();
    let at = |n: &str| names.iter().position(|&m| m == n).unwrap();
    for id in ParamId::all() {
        let before = id.owner().is_none_or(|l| l.description().paper);
        assert_eq!(at(id.name()) < at("friction"), before, "{}", id.name());
    }
}

#[test]
fn the_json_has_the_documented_shape() {
    let v = serde_json::to_value(schema::schema()).unwrap();
    let keys = |v: &Value| -> Vec<String> { v.as_object().unwrap().keys().cloned().collect() };
    assert_eq!(keys(&v), ["charts", "fields", "laws", "limits", "modes"]);
    let npd = &v["laws"][0];
    assert_eq!(npd["name"], "npd");
    assert_eq!(
        keys(&npd["parameters"][2]),
        ["bounds", "default", "doc", "label", "name", "perJoint", "rule", "shared", "unit"]
    );
    assert_eq!(npd["parameters"][2]["label"], "λ");
    assert_eq!(npd["parameters"][2]["bounds"], json!([0.1, 20.0]));
    assert_eq!(
        npd["parameters"][0]["rule"],
        json!({"min": 0.0, "max": 1e4, "minExclusive": true})
    );
    let limits = &v["limits"];
    // One contender per law at most.
    assert_eq!(
        limits["contendersMax"],
        json!(v["laws"].as_array().unwrap().len())
    );
    for (k, want) in [
        ("stepsMax", 20.0),
        ("labelMax", 40.0),
        ("disturbancesMax", 20.0),
        ("samplesMax", 100_001.0),
        ("tEndMax", 1000.0),
    ] {
        assert_eq!(limits[k].as_f64(), Some(want), "{k}");
    }
    let samples = v["fields"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["name"] == "samples")
        .unwrap();
    assert_eq!(samples["type"], "integer");
    assert_eq!(samples["default"], 1001);
    assert_eq!(
        v["modes"][0]["motors"][2],
        json!({"name": "C", "active": false})
    );
}
