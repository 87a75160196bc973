//! A sampled law's cost against the continuous run (SPEC §12): the default step (NPD, the
//! paper's gains, target q0 + (1, −1)·0.5 from q0 = (0, π/2)) continuous and at a 1 kHz control
//! rate, with 11 output samples (the integration alone) and with the default 1001, in the
//! parallel and serial modes.
//!
//! ```text
//! cargo bench --bench sampled                   # 9 interleaved rounds, one JSON line per case
//! cargo bench --bench sampled -- 21             # 21 rounds
//! cargo bench --bench sampled -- design 3       # the two designs below, 3 interleaved rounds
//! ```
//!
//! Every round times each case once (the median of [`RUNS`] batches, after a warm-up), in turn,
//! so the machine's load falls on all of them alike; a case's figure is the median over the
//! rounds, and `ratio` is the median over the rounds of the sampled run's time over the
//! continuous run's of the same round. Wall and CPU time (`cpuRatio`): on a loaded machine a run
//! of milliseconds is preempted where one of microseconds is not, which inflates the wall ratio.
//! `evalsPerPeriod` is the sampled run's right-hand-side evaluations over its control periods (a
//! count, the same on every machine).
//!
//! With `design`: the default gain design (SPEC §13, `{"mode": "parallel", "law": "npd"}`) and
//! the same design under a 500 Hz controller with a 4096-count encoder, a 50 Hz velocity filter
//! and 20 N·m limits, each once a round, in turn; wall and CPU times (s, the CPU time of the
//! thread: the machine's other load inflates it less), their medians over the rounds and the
//! median of the per-round ratios, with the cells and evaluations of each.

use sepa::robot::Mode;
use sepa::Scenario;
use std::hint::black_box;
use std::time::Instant;

/// Batches timed per case and round (the round's figure is their median).
const RUNS: usize = 15;

/// The shortest batch (µs): a short run is repeated until a batch lasts this long, so that
/// reading the clocks costs nothing beside it.
const BATCH_US: f64 = 2_000.0;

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

/// The median wall and CPU time of one run of `s` over [`RUNS`] batches (µs).
fn time_us(s: &Scenario) -> (f64, f64) {
    let run = || black_box(sepa::simulate(black_box(s)).expect("integrates"));
    let t0 = Instant::now();
    run();
    let once = t0.elapsed().as_secs_f64() * 1e6;
    let n = (BATCH_US / once).ceil().max(1.0) as usize;
    let (mut wall, mut cpu) = (Vec::new(), Vec::new());
    for _ in 0..RUNS {
        let (t0, c0) = (Instant::now(), cpu_s());
        for _ in 0..n {
            run();
        }
        cpu.push((cpu_s() - c0) * 1e6 / n as f64);
        wall.push(t0.elapsed().as_secs_f64() * 1e6 / n as f64);
    }
    (median(wall), median(cpu))
}

/// The default design and the engineer's: 500 Hz, 4096 counts, a 50 Hz filter, 20 N·m limits.
fn designs() -> [(&'static str, serde_json::Value); 2] {
    let conditions = serde_json::json!({"controlRate": 500, "encoder": 4096,
        "velocityFilterHz": 50, "torqueLimit": [20, 20, 20]});
    [
        (
            "default",
            serde_json::json!({"mode": "parallel", "law": "npd"}),
        ),
        (
            "500 Hz, 4096 counts, 50 Hz filter, 20 N·m",
            serde_json::json!({"mode": "parallel", "law": "npd", "conditions": conditions}),
        ),
    ]
}

/// The CPU time this thread has run (s): its CPU clock, which the machine's other load does
/// not advance.
fn cpu_s() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid timespec for the call to write; the clock id is a constant.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    if rc == 0 {
        ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
    } else {
        f64::NAN
    }
}

fn time_designs(rounds: usize) {
    let specs = designs();
    let (mut wall, mut cpu) = (vec![Vec::new(); specs.len()], vec![Vec::new(); specs.len()]);
    let (mut ratios, mut cpu_ratios) = (Vec::new(), Vec::new());
    let mut answers = Vec::new();
    for _ in 0..rounds {
        answers.clear();
        for (c, (_, spec)) in specs.iter().enumerate() {
            let (t0, c0) = (Instant::now(), cpu_s());
            let answer = sepa::design::run_json(spec.clone()).expect("designs");
            answers.push(black_box(answer));
            wall[c].push(t0.elapsed().as_secs_f64());
            cpu[c].push(cpu_s() - c0);
        }
        ratios.push(wall[1][wall[1].len() - 1] / wall[0][wall[0].len() - 1]);
        cpu_ratios.push(cpu[1][cpu[1].len() - 1] / cpu[0][cpu[0].len() - 1]);
    }
    for (c, (name, _)) in specs.iter().enumerate() {
        let a = &answers[c];
        println!(
            "{}",
            serde_json::json!({
                "design": name,
                "rounds": rounds,
                "wallS": wall[c],
                "cpuS": cpu[c],
                "medianWallS": median(wall[c].clone()),
                "medianCpuS": median(cpu[c].clone()),
                "evaluations": a.stats.evaluations,
                "cells": a.stats.cells,
                "verifiedCells": a.stats.verified_cells,
                "feasible": a.feasible,
                "verifiedFeasible": a.verified_feasible,
            })
        );
    }
    println!(
        "{}",
        serde_json::json!({"ratio": median(ratios), "cpuRatio": median(cpu_ratios)})
    );
}

fn main() {
    let rounds: usize = std::env::args()
        .skip(1)
        .find_map(|a| a.parse().ok())
        .unwrap_or(9);
    if std::env::args().any(|a| a == "design") {
        return time_designs(rounds);
    }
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
    let mut times: Vec<Vec<[f64; 6]>> = vec![Vec::new(); cases.len()];
    for _ in 0..rounds {
        for (c, &(mode, samples)) in cases.iter().enumerate() {
            let continuous = time_us(&scenario(mode, None, samples));
            let sampled = time_us(&scenario(mode, Some(1000.0), samples));
            times[c].push([
                continuous.0,
                sampled.0,
                sampled.0 / continuous.0,
                continuous.1,
                sampled.1,
                sampled.1 / continuous.1,
            ]);
        }
    }
    for (c, &(mode, samples)) in cases.iter().enumerate() {
        let s = scenario(mode, Some(1000.0), samples);
        let stats = sepa::simulate(&s).expect("integrates").stats;
        let continuous = sepa::simulate(&scenario(mode, None, samples))
            .expect("integrates")
            .stats;
        let periods = sepa::realtime::instants(1000.0, s.t_end).len();
        let of = |i: usize| median(times[c].iter().map(|t| t[i]).collect());
        println!(
            "{}",
            serde_json::json!({
                "mode": mode.name(),
                "samples": samples,
                "rounds": rounds,
                "continuousUs": of(0),
                "sampledUs": of(1),
                "ratio": of(2),
                "continuousCpuUs": of(3),
                "sampledCpuUs": of(4),
                "cpuRatio": of(5),
                "continuousRhsEvals": continuous.rhs_evals,
                "sampledRhsEvals": stats.rhs_evals,
                "periods": periods,
                "evalsPerPeriod": stats.rhs_evals as f64 / periods as f64,
            })
        );
    }
}
