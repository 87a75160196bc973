//! Criterion benchmarks of [`sepa::simulate`] on the scenarios of `benches/scenarios.json`: the
//! default 10-s step of SPEC §4 (q0 = (0, π/2), target = q0 + 1.0·(+1, −1), 1001 samples, the
//! paper's gains) under NPD in each mode at rtol 1e-6 / atol 1e-9 (the default) and rtol 1e-10 /
//! atol 1e-12, and under PD at the default tolerance for reference.
//!
//! ```text
//! cargo bench --bench simulate                 # all 9, ~40 s
//! cargo bench --bench simulate -- parallel     # a filter, as usual
//! ```
//!
//! Criterion keeps its estimates in `target/criterion/simulate/<name>/new/estimates.json`;
//! `benches/run.sh` reads the medians from there. A run of `simulate` takes 20 µs – 0.5 ms, so
//! 2 s of measurement per benchmark gives thousands of iterations; with 50 samples and 1 s of
//! warm-up the group stays under a minute on 2 shared cores.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use sepa::{Input, Scenario};
use std::hint::black_box;
use std::time::Duration;

/// The named scenarios every benchmark of this folder runs (native, wasm, SciPy).
pub fn scenarios() -> Vec<(String, Scenario)> {
    #[derive(serde::Deserialize)]
    struct Named {
        name: String,
        scenario: serde_json::Value,
    }
    let named: Vec<Named> = serde_json::from_str(include_str!("scenarios.json"))
        .expect("benches/scenarios.json is a list of {name, scenario}");
    named
        .into_iter()
        .map(|n| match sepa::scenario::parse(n.scenario) {
            Ok(Input::One(s)) => (n.name, s),
            other => panic!("{}: not one valid scenario: {other:?}", n.name),
        })
        .collect()
}

fn bench_simulate(c: &mut Criterion) {
    let mut group = c.benchmark_group("simulate");
    group
        .sample_size(50)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(2))
        .throughput(Throughput::Elements(1));
    for (name, s) in scenarios() {
        group.bench_function(name, |b| {
            b.iter(|| sepa::simulate(black_box(&s)).expect("the default step integrates"))
        });
    }
    group.finish();
}

criterion_group!(benches, bench_simulate);
criterion_main!(benches);
