//! `sepa simulate` as a user runs it (SPEC §6): the built binary, stdin piped or a file.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use serde_json::{json, Value};
use std::process::Output;

mod common;
use common::sepa;

fn simulate(input: &Value) -> Output {
    sepa(&["simulate"], &input.to_string())
}

fn stdout_json(out: &Output) -> Value {
    assert_eq!(
        out.status.code(),
        Some(0),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stderr.is_empty());
    serde_json::from_slice(&out.stdout).expect("stdout is JSON")
}

/// Exit code, and the stderr lines, of a failing run; stdout must be empty.
fn failure(out: &Output) -> (i32, Vec<String>) {
    assert!(
        out.stdout.is_empty(),
        "stdout not empty: {}",
        String::from_utf8_lossy(&out.stdout)
    );
    let err = String::from_utf8(out.stderr.clone()).unwrap();
    (
        out.status.code().unwrap(),
        err.lines().map(str::to_owned).collect(),
    )
}

fn scenarios() -> Vec<Value> {
    vec![
        json!({"mode": "parallel", "target": [0.5, 1.0], "samples": 51, "tEnd": 8}),
        json!({"mode": "serial", "controller": "pd", "target": [-0.4, 2.0], "samples": 21}),
        json!({"mode": "redundant", "target": [1.0, 0.57], "qdot0": [2, -1], "samples": 31,
               "tEnd": 12, "friction": [0.2, 0.1]}),
    ]
}

/// Compared as text: serde_json's default float parser is best-effort (it can be 1 ulp off
/// without its `float_roundtrip` feature), so parsing both sides could hide or invent a
/// difference; the text the CLI writes is exactly what a consumer gets.
#[test]
fn an_array_gives_an_array_of_results_in_order_equal_to_single_runs() {
    let out = simulate(&Value::Array(scenarios()));
    let batch = stdout_json(&out);
    let batch_text = String::from_utf8(out.stdout).unwrap();
    let results = batch.as_array().expect("an array for an array");
    assert_eq!(results.len(), 3);
    let mut singles = Vec::new();
    for (i, (scenario, result)) in scenarios().iter().zip(results).enumerate() {
        // The same numbers as the scenario run on its own, to the last bit.
        let out = simulate(scenario);
        assert!(stdout_json(&out).is_object(), "an object for an object");
        let single = String::from_utf8(out.stdout).unwrap();
        // And the same as the library's simulate: the CLI adds nothing and loses nothing.
        let Ok(sepa::Input::One(s)) = sepa::scenario::parse(scenario.clone()) else {
            panic!("scenario {i} is valid");
        };
        let lib = serde_json::to_string(&sepa::simulate(&s).unwrap()).unwrap();
        assert_eq!(single.trim_end(), lib, "run {i}: CLI and library differ");
        singles.push(lib);
        // Physically it is the run of *this* scenario: its grid, its target.
        let n = scenario["samples"].as_u64().unwrap() as usize;
        assert_eq!(result["t"].as_array().unwrap().len(), n);
        let t_end = scenario.get("tEnd").and_then(Value::as_f64).unwrap_or(10.0);
        assert_eq!(result["t"][n - 1].as_f64().unwrap(), t_end);
        for j in 0..2 {
            let q_end = result["q"][j][n - 1].as_f64().unwrap();
            let target = scenario["target"][j].as_f64().unwrap();
            assert!(
                (q_end - target).abs() < 0.02,
                "run {i} joint {j}: q = {q_end}"
            );
        }
    }
    assert_eq!(
        batch_text.trim_end(),
        format!("[{}]", singles.join(",")),
        "the batch is the single runs, in order"
    );
}

#[test]
fn a_file_argument_and_dash_read_the_same_input() {
    let input = Value::Array(scenarios()[..2].to_vec()).to_string();
    let path = std::env::temp_dir().join(format!("sepa-cli-test-{}.json", std::process::id()));
    std::fs::write(&path, &input).unwrap();
    let from_file = stdout_json(&sepa(&["simulate", path.to_str().unwrap()], ""));
    let from_dash = stdout_json(&sepa(&["simulate", "-"], &input));
    let from_stdin = stdout_json(&sepa(&["simulate"], &input));
    std::fs::remove_file(&path).unwrap();
    assert_eq!(from_file, from_dash);
    assert_eq!(from_dash, from_stdin);
    assert_eq!(from_file.as_array().unwrap().len(), 2);
}

#[test]
fn invalid_input_exits_2_with_one_line_naming_the_field() {
    let mut batch = scenarios();
    batch[1]["kp"] = json!([-3, 9]);
    let cases: Vec<(String, &str)> = vec![
        (Value::Array(batch).to_string(), "[1].kp[0]"),
        (
            json!({"mode": "serial", "target": [0, 0], "tEnd": 0}).to_string(),
            "tEnd",
        ),
        (
            json!({"mode": "serial", "target": [0, 0], "bogus": 1}).to_string(),
            "bogus",
        ),
        (
            json!([{"mode": "serial", "target": [0, 0]}, {"mode": "x", "target": [0, 0]}])
                .to_string(),
            "[1].mode",
        ),
        (json!({"mode": "serial"}).to_string(), "scenario"),
        (
            json!({"mode": "serial", "target": [0, 0], "samples": 1}).to_string(),
            "samples",
        ),
    ];
    for (input, path) in cases {
        let (code, lines) = failure(&sepa(&["simulate"], &input));
        assert_eq!(code, 2, "{input}");
        assert_eq!(lines.len(), 1, "{input}: {lines:?}");
        assert!(
            lines[0].starts_with(&format!("sepa: {path}")),
            "{input}: {:?} does not name {path}",
            lines[0]
        );
    }
    // The exact text for the first case: the path, the rule and the value.
    let mut batch = scenarios();
    batch[1]["kp"] = json!([-3, 9]);
    let (_, lines) = failure(&simulate(&Value::Array(batch)));
    assert_eq!(lines, ["sepa: [1].kp[0] must be > 0, got -3"]);
}

#[test]
fn non_json_input_and_bad_usage_exit_2() {
    for (args, input, says) in [
        (vec!["simulate"], "{\"mode\": ", "input is not JSON"),
        (vec!["simulate"], "", "input is not JSON"),
        (vec!["simulate", "-"], "mode=serial", "input is not JSON"),
        (
            vec!["simulate", "/nonexistent/sepa.json"],
            "",
            "cannot read /nonexistent/sepa.json",
        ),
        (vec!["simulate", "a.json", "b.json"], "", "usage"),
        (vec!["frobnicate"], "", "usage"),
        (
            vec!["claims", "--mode", "serial"],
            "",
            "invalid value 'serial' for '--mode <MODE>' [possible values: arm]",
        ),
        (
            vec!["claims", "--mode"],
            "",
            "a value is required for '--mode <MODE>'",
        ),
        (
            vec!["claims", "--count", "0", "--mode", "arm"],
            "",
            "must be 1 to 128, got 0",
        ),
    ] {
        let (code, lines) = failure(&sepa(&args, input));
        assert_eq!(code, 2, "{args:?}");
        assert_eq!(lines.len(), 1, "{args:?}: {lines:?}");
        assert!(lines[0].contains(says), "{args:?}: {:?}", lines[0]);
    }
}

/// A valid scenario that genuinely fails: k = Kv = 10⁴ and a 100 rad/s kick at tight
/// tolerances. Where the exponent clamp of Ω lets go, ∂q̈/∂q̇ ≈ 4e308 1/s, so no explicit step
/// above f64::MIN_POSITIVE is stable (tests/stability.rs has the derivation). The CLI must
/// exit 1 with one line that says what happened and when.
#[test]
fn a_numerically_failing_run_exits_1_saying_what_and_when() {
    let failing = json!({
        "mode": "redundant", "target": [1.0, 0.57], "k": [1e4, 1e4], "kv": [1e4, 1e4],
        "qdot0": [-100, 60], "tEnd": 5, "rtol": 1e-9, "atol": 1e-11
    });
    let (code, lines) = failure(&simulate(&failing));
    assert_eq!(code, 1);
    assert_eq!(lines.len(), 1, "{lines:?}");
    let line = &lines[0];
    assert!(line.starts_with("sepa: integration failed: "), "{line}");
    assert!(line.contains("step size underflow"), "{line}");
    // "at t = <number> s", with a number that parses and lies inside the run.
    let t: f64 = line
        .split(" at t = ")
        .nth(1)
        .and_then(|rest| rest.strip_suffix(" s"))
        .and_then(|t| t.parse().ok())
        .unwrap_or_else(|| panic!("no time in {line:?}"));
    assert!((0.0..5.0).contains(&t), "{line}");

    // In a batch, the failing run is named by its index, and nothing is written.
    let batch = json!([scenarios()[0], failing]);
    let (code, lines) = failure(&simulate(&batch));
    assert_eq!(code, 1);
    assert_eq!(lines.len(), 1);
    assert!(
        lines[0].starts_with("sepa: [1]: integration failed: "),
        "{lines:?}"
    );
}

#[test]
fn design_answers_like_the_core_and_refuses_a_bad_spec_with_exit_2() {
    let spec = serde_json::json!({"mode": "serial", "law": "pd", "budget": 6,
        "d0": {"min": 0.5, "max": 0.5, "count": 1}, "steps": {"min": 0.5, "max": 0.5, "count": 1}});
    let out = sepa(&["design", "-"], &spec.to_string());
    let core = sepa::design::run_json(spec).unwrap();
    assert_eq!(stdout_json(&out), serde_json::to_value(&core).unwrap());
    let bad = serde_json::json!({"mode": "serial", "budget": 0});
    let (code, lines) = failure(&sepa(&["design", "-"], &bad.to_string()));
    assert_eq!(
        (code, lines),
        (
            2,
            vec!["sepa: budget must be from 1 to 2000, got 0".to_string()]
        )
    );
}
