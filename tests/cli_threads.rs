//! The CLI on several threads answers what it answers on one, bit for bit: each subcommand that
//! spreads its runs (`sweep`, `design`, `design --table`, `claims`) is run with `--threads 1`
//! (the single-thread path) and with 3 threads (more than this machine's cores, so the split is
//! uneven) or the default (one per core), and its stdout compared as bytes.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use std::io::Write;
use std::process::{Command, Stdio};

/// stdout of `sepa ARGS` with `stdin` piped in; panics unless it exits 0.
fn sepa(args: &[&str], stdin: &str) -> String {
    let mut child = Command::new(env!("CARGO_BIN_EXE_sepa"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the sepa binary runs");
    let _ = child.stdin.take().unwrap().write_all(stdin.as_bytes());
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "sepa {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("stdout is UTF-8")
}

/// `sepa ARGS` on one thread, then with each of `threads` (`None`: the default): the outputs
/// (after `keep`) must be equal; returns the one-thread output.
fn same_on(
    threads: &[Option<&str>],
    args: &[&str],
    stdin: &str,
    keep: fn(&str) -> String,
) -> String {
    let one = keep(&sepa(&[args, &["--threads", "1"]].concat(), stdin));
    for &threads in threads {
        let mut with = args.to_vec();
        if let Some(n) = threads {
            with.extend(["--threads", n]);
        }
        let many = keep(&sepa(&with, stdin));
        assert!(
            many == one,
            "sepa {with:?} differs from --threads 1:\n{many}\n-- against --\n{one}"
        );
    }
    one
}

fn all(text: &str) -> String {
    text.to_string()
}

#[test]
fn a_sweep_is_the_same_on_one_thread_and_on_many() {
    // Four contenders (two on the piecewise path) under a sampled loop with a torque limit,
    // so cells differ in cost and the threads finish them out of order.
    let spec = serde_json::json!({
        "mode": "redundant",
        "contenders": [{"law": "npd"}, {"law": "pd", "kv": [9, 9]}, {"law": "pid"},
                       {"law": "armstrong"}],
        "d0": {"min": -3, "max": 3, "count": 7}, "steps": {"min": 0.2, "max": 2, "count": 5},
        "controlRate": 200, "torqueLimit": [8, 8, 8]
    });
    let out = same_on(&[Some("3"), None], &["sweep", "-"], &spec.to_string(), all);
    let result: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(result["maps"].as_array().unwrap().len(), 4);
    // Row-major: the third map's cell (row 1, column 2) is the library's cell of that scenario.
    let sweep = sepa::sweep::parse(spec).unwrap();
    let lineup = &sweep.study.lineup;
    let scenario = lineup[2].apply(&sweep.row_scenario(lineup[2].law, sweep.d0.value(2), 1));
    let cell = sepa::sweep::cell(&scenario).unwrap();
    assert_eq!(
        result["maps"][2]["overshootPct"][7 + 2].as_f64().unwrap(),
        cell.overshoot_pct
    );
}

#[test]
fn a_design_is_the_same_on_one_thread_and_on_many() {
    // A 5 × 2 design grid (verified on 64 × 2 cells) and three untied gains.
    let spec = serde_json::json!({
        "mode": "serial", "law": "npd", "budget": 25, "seed": 4,
        "free": {"kp": {"min": 2, "max": 60, "tied": false}, "kv": {"min": 0.5, "max": 20}},
        "d0": {"min": -2, "max": 2, "count": 5}, "steps": {"min": 0.5, "max": 1.5, "count": 2}
    });
    let out = same_on(&[Some("3"), None], &["design", "-"], &spec.to_string(), all);
    let answer: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(answer["stats"]["evaluations"], 25);
    assert_eq!(answer["history"].as_array().unwrap().len(), 25);
}

/// The design table without its last column (each design's wall time).
fn without_times(text: &str) -> String {
    text.lines()
        .map(|line| match line.strip_suffix(" |") {
            Some(row) if line.matches('|').count() == 10 => {
                let cut = row.rfind('|').unwrap();
                row[..cut].to_string()
            }
            _ => line.to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn the_design_table_is_the_same_on_one_thread_and_on_many() {
    // Three designs (one per mode), each verified on 64 × 64 cells: the table's designs and
    // their cells spread together.
    let args = ["design", "--table", "--laws", "pd", "--budget", "2"];
    let table = same_on(&[Some("3")], &args, "", without_times);
    let rows = table.lines().filter(|l| {
        l.starts_with("| serial ") || l.starts_with("| parallel ") || l.starts_with("| redundant ")
    });
    assert_eq!(rows.count(), 3, "{table}");
}

/// The claims without the cost table (wall times) that follows them.
fn without_costs(text: &str) -> String {
    let end = text
        .find("\nCost of one default run")
        .expect("the cost table");
    text[..end].to_string()
}

#[test]
fn the_claims_are_the_same_on_one_thread_and_on_many() {
    let claims = same_on(&[Some("3")], &["claims", "--count", "3"], "", without_costs);
    // The per-mode table has a row per mode and law, on the 3 × 3 grid asked for.
    assert!(claims.contains("on the 3 × 3 sweep grid"), "{claims}");
    let rows = claims
        .lines()
        .filter(|l| l.starts_with("| parallel | "))
        .count();
    assert_eq!(rows, sepa::controller::Law::ALL.len(), "{claims}");
}
