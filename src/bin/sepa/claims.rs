//! `sepa claims [--count N] [--mode arm]`: the paper's claims measured on this model
//! ([`sepa::claims`]), then each law's native cost per default run, in Markdown on stdout; with
//! `--mode arm`, on the two-link arm with and without gravity compensation, then the arm's cost
//! per default run against the SEPA's parallel mode.

use crate::io::{write_text, Failure, Threads};
use sepa::controller::Law;

/// Measure the paper's claims on this model
#[derive(clap::Args, Debug)]
#[command(
    long_about = "Measures the paper's claims on this model (no overshoot and uniform settling\n\
                  over the workspace, V non-increasing, disturbance rejection, Lewis-type\n\
                  instability) on an N × N sweep grid per mode and law, and prints them as\n\
                  Markdown, then each law's cost per default run (µs, median of 200, measured in\n\
                  one thread after the rest). The sweeps are spread over the threads; the claims\n\
                  do not depend on how many. With --mode arm: the same on the two-link arm of a\n\
                  vertical plane, with and without gravity compensation, then the arm's cost per\n\
                  default run against the parallel mode's.",
    after_help = "Example:\n  sepa claims --count 16"
)]
pub struct Args {
    /// Points per axis of each sweep grid, 1 to 128
    #[arg(long, value_name = "N", default_value_t = 64, value_parser = count)]
    count: usize,
    /// The robot: the SEPA's three modes (the default), or `arm`, the two-link arm in a vertical
    /// plane, measured with and without gravity compensation
    #[arg(long, value_name = "MODE", value_parser = ["arm"])]
    mode: Option<String>,
    #[command(flatten)]
    threads: Threads,
}

fn count(n: &str) -> Result<usize, String> {
    n.parse::<usize>()
        .ok()
        .filter(|n| (1..=128).contains(n))
        .ok_or_else(|| format!("must be 1 to 128, got {n}"))
}

pub fn run(args: Args) -> Result<(), Failure> {
    if args.mode.is_some() {
        return arm(args);
    }
    let claims = args
        .threads
        .run(
            || sepa::claims::measure(args.count),
            || sepa::claims::measure_parallel(args.count),
        )?
        .map_err(|e| Failure::run(e.to_string()))?;
    let mut text = claims.markdown();
    text.push_str(
        "\nCost of one default run (parallel, target (1, 0.5), 1001 samples), median of 200, \
         this machine:\n\n| law | µs per run | × NPD |\n|---|---|---|\n",
    );
    let npd = cost(Law::Npd);
    for law in Law::ALL {
        let us = if law == Law::Npd { npd } else { cost(law) };
        text.push_str(&format!("| {} | {us:.0} | {:.2} |\n", law.name(), us / npd));
    }
    write_text(&text)
}

/// The median wall time of 200 default runs of `law` (µs).
fn cost(law: Law) -> f64 {
    median_cost(&sepa::Scenario {
        controller: law,
        ..sepa::Scenario::new(sepa::robot::Mode::Parallel, [1.0, 0.5])
    })
}

/// `sepa claims --mode arm`: the claims on the two-link arm, then the cost of its default run
/// against the SEPA's parallel mode, the three robots interleaved (five rounds, the median).
fn arm(args: Args) -> Result<(), Failure> {
    use sepa::{robot::Mode, Scenario};
    let claims = args
        .threads
        .run(
            || sepa::claims::measure_arm(args.count),
            || sepa::claims::measure_arm_parallel(args.count),
        )?
        .map_err(|e| Failure::run(e.to_string()))?;
    let mut text = claims.markdown();
    text.push_str(
        "\nCost of one default run (target (1, 0.5), 1001 samples), median of 200 in five \
         rounds of 40, the three robots' rounds interleaved, this machine:\n\n\
         | robot | law | µs per run | × parallel |\n|---|---|---|---|\n",
    );
    for law in [Law::Npd, Law::Pd] {
        let arm = |compensate: bool| Scenario {
            controller: law,
            gravity_compensation: Some(compensate),
            ..Scenario::new(Mode::Arm, [1.0, 0.5])
        };
        let parallel = Scenario {
            controller: law,
            ..Scenario::new(Mode::Parallel, [1.0, 0.5])
        };
        let cases = [
            ("parallel", parallel),
            ("arm", arm(true)),
            ("arm, G not compensated", arm(false)),
        ];
        let mut times = vec![Vec::new(); cases.len()];
        for _ in 0..5 {
            for (k, (_, s)) in cases.iter().enumerate() {
                times[k].extend(wall_times(s, 40));
            }
        }
        let us: Vec<f64> = times.into_iter().map(median).collect();
        for ((name, _), us_k) in cases.iter().zip(&us) {
            text.push_str(&format!(
                "| {name} | {} | {us_k:.0} | {:.2} |\n",
                law.name(),
                us_k / us[0]
            ));
        }
    }
    write_text(&text)
}

/// The median wall time of 200 runs of `s` (µs).
fn median_cost(s: &sepa::Scenario) -> f64 {
    median(wall_times(s, 200))
}

/// The wall times of `n` runs of `s` (µs).
fn wall_times(s: &sepa::Scenario, n: usize) -> Vec<f64> {
    (0..n)
        .map(|_| {
            let start = std::time::Instant::now();
            let r = sepa::simulate(s);
            let dt = start.elapsed().as_secs_f64() * 1e6;
            std::hint::black_box(r).ok();
            dt
        })
        .collect()
}

fn median(mut times: Vec<f64>) -> f64 {
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}
