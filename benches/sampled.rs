//! A sampled law's cost against the continuous run (SPEC §12): the default step (NPD, the
//! paper's gains, target q0 + (1, −1)·0.5 from q0 = (0, π/2)) continuous and at a 1 kHz control
//! rate, with 11 output samples (the integration alone) and with the default 1001, in the
//! parallel and serial modes.
//!
//! ```text
//! cargo bench --bench sampled                   # 9 interleaved rounds, one JSON line per case
//! cargo bench --bench sampled -- 21             # 21 rounds
//! ```
//!
//! Every round times each case once (the median of [`RUNS`] runs, after a warm-up), in turn, so
//! the machine's load falls on all of them alike; a case's figure is the median over the rounds,
//! and `ratio` is the median over the rounds of the sampled run's time over the continuous
//! run's of the same round. `evalsPerPeriod` is the sampled run's right-hand-side evaluations
//! over its control periods (a count, the same on every machine).

use sepa::robot::Mode;
use sepa::Scenario;
use std::hint::black_box;
use std::time::Instant;

/// Runs timed per case and round (the round's figure is their median).
const RUNS: usize = 15;

fn scenario(mode: Mode, rate: Option<f64>, samples: usize) -> Scenario {
    let q0 = [0.0, std::f64::consts::FRAC_PI_2];
    Scenario {
        control_rate: rate,
        samples,
        q0,
        ..Scenario::new(mode, [q0[0] + 0.5, q0[1] - 0.5])
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The median time of one run of `s` over [`RUNS`] runs (µs).
fn time_us(s: &Scenario) -> f64 {
    median(
        (0..RUNS)
            .map(|_| {
                let t0 = Instant::now();
                black_box(sepa::simulate(black_box(s)).expect("integrates"));
                t0.elapsed().as_secs_f64() * 1e6
            })
            .collect(),
    )
}

fn main() {
    let rounds: usize = std::env::args()
        .skip(1)
        .find_map(|a| a.parse().ok())
        .unwrap_or(9);
    let mut cases = Vec::new();
    for mode in [Mode::Parallel, Mode::Serial] {
        for samples in [11, 1001] {
            cases.push((mode, samples));
        }
    }
    // Warm-up: every case a few times.
    for &(mode, samples) in &cases {
        for rate in [None, Some(1000.0)] {
            for _ in 0..3 {
                black_box(sepa::simulate(&scenario(mode, rate, samples)).expect("integrates"));
            }
        }
    }
    let mut times = vec![(Vec::new(), Vec::new(), Vec::new()); cases.len()];
    for _ in 0..rounds {
        for (c, &(mode, samples)) in cases.iter().enumerate() {
            let continuous = time_us(&scenario(mode, None, samples));
            let sampled = time_us(&scenario(mode, Some(1000.0), samples));
            times[c].0.push(continuous);
            times[c].1.push(sampled);
            times[c].2.push(sampled / continuous);
        }
    }
    for (c, &(mode, samples)) in cases.iter().enumerate() {
        let s = scenario(mode, Some(1000.0), samples);
        let stats = sepa::simulate(&s).expect("integrates").stats;
        let continuous = sepa::simulate(&scenario(mode, None, samples))
            .expect("integrates")
            .stats;
        let periods = sepa::realtime::instants(1000.0, s.t_end).len();
        let (cont, samp, ratio) = times[c].clone();
        println!(
            "{}",
            serde_json::json!({
                "mode": mode.name(),
                "samples": samples,
                "rounds": rounds,
                "continuousUs": median(cont),
                "sampledUs": median(samp),
                "ratio": median(ratio),
                "continuousRhsEvals": continuous.rhs_evals,
                "sampledRhsEvals": stats.rhs_evals,
                "periods": periods,
                "evalsPerPeriod": stats.rhs_evals as f64 / periods as f64,
            })
        );
    }
}
