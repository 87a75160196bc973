//! `sepa claims [--count N]`: the paper's claims measured on this model ([`sepa::claims`]), then
//! each law's native cost per default run, in Markdown on stdout.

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
                  do not depend on how many.",
    after_help = "Example:\n  sepa claims --count 16"
)]
pub struct Args {
    /// Points per axis of each sweep grid, 1 to 128
    #[arg(long, value_name = "N", default_value_t = 64, value_parser = count)]
    count: usize,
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
    let s = sepa::Scenario {
        controller: law,
        ..sepa::Scenario::new(sepa::robot::Mode::Parallel, [1.0, 0.5])
    };
    let mut times: Vec<f64> = (0..200)
        .map(|_| {
            let start = std::time::Instant::now();
            let r = sepa::simulate(&s);
            let dt = start.elapsed().as_secs_f64() * 1e6;
            std::hint::black_box(r).ok();
            dt
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}
