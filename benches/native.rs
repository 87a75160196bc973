//! A plain timing harness for the native core, in the same style as `benches/wasm_node.mjs`
//! (warm up, then the median over batches of the per-run time), so that the wasm/native ratio
//! compares like with like. Criterion (`benches/simulate.rs`) gives the careful native numbers;
//! this one gives the comparable ones.
//!
//! ```text
//! cargo bench --bench native                    # one JSON line per scenario on stdout
//! cargo bench --bench native -- --once NAME     # a single run of NAME (for callgrind/perf)
//! ```
//!
//! Per scenario of `benches/scenarios.json` it reports, in µs per run:
//! - `simulateUs`: `sepa::simulate(&scenario)` — the core, result in Rust vectors;
//! - `jsonUs`: `sepa::run_json(value)` — parse and validate the scenario from a JSON value, then
//!   simulate: what the wasm export does before it copies the result into typed arrays;
//! - `twoSamplesUs`: `simulate` of the same scenario with `samples` = 2 — the same integration
//!   (the grid does not steer the step size) with almost no per-sample work, to split the two.

use sepa::Input;
use std::hint::black_box;
use std::time::{Duration, Instant};

/// Batches timed per scenario; the reported figure is the median batch's time per run.
const BATCHES: usize = 101;
/// Target duration of one batch: long against the clock's resolution, short against the noise of
/// a shared machine.
const BATCH_TIME: Duration = Duration::from_millis(2);
/// Warm-up per scenario (caches, branch predictors, CPU frequency).
const WARM_UP: Duration = Duration::from_millis(300);

#[derive(serde::Deserialize)]
struct Named {
    name: String,
    scenario: serde_json::Value,
}

/// Median and minimum over [`BATCHES`] batches of the time per call of `f`, in µs.
fn median_us(mut f: impl FnMut()) -> (f64, f64) {
    let start = Instant::now();
    let mut calls = 0u64;
    while start.elapsed() < WARM_UP {
        f();
        calls += 1;
    }
    let per_call = WARM_UP.as_secs_f64() / calls as f64;
    let batch = ((BATCH_TIME.as_secs_f64() / per_call).ceil() as usize).max(1);
    let mut times: Vec<f64> = (0..BATCHES)
        .map(|_| {
            let t0 = Instant::now();
            for _ in 0..batch {
                f();
            }
            t0.elapsed().as_secs_f64() * 1e6 / batch as f64
        })
        .collect();
    times.sort_by(f64::total_cmp);
    (times[BATCHES / 2], times[0])
}

fn main() {
    let named: Vec<Named> = serde_json::from_str(include_str!("scenarios.json"))
        .expect("benches/scenarios.json is a list of {name, scenario}");
    let args: Vec<String> = std::env::args().skip(1).collect();
    // `cargo bench` passes `--bench`; a filter or `--once NAME` may follow.
    let once = args
        .iter()
        .position(|a| a == "--once")
        .and_then(|i| args.get(i + 1));
    let filter = args
        .iter()
        .find(|a| !a.starts_with("--") && Some(*a) != once);
    let chosen: Vec<&Named> = named
        .iter()
        .filter(|n| match once {
            Some(name) => *name == n.name,
            None => filter.is_none_or(|f| n.name.contains(f.as_str())),
        })
        .collect();
    assert!(
        !chosen.is_empty(),
        "no scenario of benches/scenarios.json matches {args:?}"
    );
    for n in chosen {
        let scenario = match sepa::scenario::parse(n.scenario.clone()) {
            Ok(Input::One(s)) => s,
            other => panic!("{}: not one valid scenario: {other:?}", n.name),
        };
        if once.is_some() {
            let r = sepa::simulate(black_box(&scenario)).expect("integrates");
            println!("{} {:?}", n.name, r.stats);
            continue;
        }
        let stats = sepa::simulate(&scenario).expect("integrates").stats;
        let simulate_us = median_us(|| {
            black_box(sepa::simulate(black_box(&scenario)).expect("integrates"));
        });
        let two_samples = sepa::Scenario {
            samples: 2,
            ..scenario.clone()
        };
        let two_samples_us = median_us(|| {
            black_box(sepa::simulate(black_box(&two_samples)).expect("integrates"));
        });
        let json_us = median_us(|| {
            black_box(sepa::run_json(black_box(n.scenario.clone())).expect("integrates"));
        });
        println!(
            "{}",
            serde_json::json!({
                "name": n.name,
                "simulateUs": simulate_us.0,
                "simulateMinUs": simulate_us.1,
                "jsonUs": json_us.0,
                "jsonMinUs": json_us.1,
                "twoSamplesUs": two_samples_us.0,
                "rhsEvals": stats.rhs_evals,
                "acceptedSteps": stats.accepted_steps,
                "rejectedSteps": stats.rejected_steps,
            })
        );
    }
}
