//! The measurement behind docs/realtime.md: the lowest control rates and the cost of a run.

use sepa::controller::Law;
use sepa::robot::Mode;
use sepa::{simulate, Scenario};

/// NPD's and PD's worst overshoot (%) over the default experiment of SPEC §4 (steps 0.25–2 rad
/// along (1, −1), both joints), with the real-time fields of `with`; `None` if refused.
fn worst_overshoots(mode: Mode, with: &dyn Fn(&mut Scenario)) -> Option<[f64; 2]> {
    let mut e = sepa::Experiment::playground_default(mode);
    with(&mut e.study.base);
    let r = e.run().ok()?;
    let mut worst = [f64::NEG_INFINITY; 2];
    for run in &r.runs {
        let slot = usize::from(run.law == Law::Pd);
        for m in run.result.metrics.iter().flatten() {
            worst[slot] = worst[slot].max(m.overshoot_pct);
        }
    }
    Some(worst)
}

const RATES: [f64; 6] = [50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0];

/// The real-time table of docs/realtime.md: per mode and law, the lowest rate of [`RATES`] from which up
/// the worst overshoot stays within 0.5 percentage points of the continuous one, ideal sensors
/// and then a 4096-count encoder with a 50 Hz velocity filter (refused below 101 Hz: the filter
/// must be under the Nyquist rate); and the native cost of a default run at 1 kHz.
#[test]
#[ignore = "a measurement: run with --release --ignored --nocapture report"]
fn report() {
    println!("| mode | law | continuous worst overshoot | lowest rate, ideal sensors | lowest rate, 4096 counts + 50 Hz filter |");
    println!("|---|---|---|---|---|");
    for mode in Mode::ALL {
        let continuous = worst_overshoots(mode, &|_| {}).unwrap();
        let mut rows = [
            [String::new(), String::new()],
            [String::new(), String::new()],
        ];
        for (col, encoder) in [false, true].into_iter().enumerate() {
            let per_rate: Vec<Option<[f64; 2]>> = RATES
                .iter()
                .map(|&rate| {
                    worst_overshoots(mode, &|s| {
                        s.control_rate = Some(rate);
                        if encoder {
                            s.encoder = Some(4096);
                            s.velocity_filter_hz = Some(50.0);
                        }
                    })
                })
                .collect();
            for law in 0..2 {
                let within = |w: &Option<[f64; 2]>| {
                    w.is_some_and(|w| (w[law] - continuous[law]).abs() <= 0.5)
                };
                // The lowest rate from which every higher one is within the band.
                let from = (0..RATES.len()).find(|&j| per_rate[j..].iter().all(within));
                let detail: Vec<String> = per_rate
                    .iter()
                    .zip(RATES)
                    .map(|(w, r)| match w {
                        Some(w) => format!("{r}: {:.2}", w[law]),
                        None => format!("{r}: refused"),
                    })
                    .collect();
                rows[law][col] = format!(
                    "{} ({})",
                    from.map_or("none".to_string(), |j| format!("**{} Hz**", RATES[j])),
                    detail.join(", ")
                );
            }
        }
        for law in 0..2 {
            println!(
                "| {} | {} | {:.2} % | {} | {} |",
                mode.name(),
                ["npd", "pd"][law],
                continuous[law],
                rows[law][0],
                rows[law][1]
            );
        }
    }
    // Cost: the default scenario (parallel, target (0.5, 1)) at 1 kHz, NPD, median of 31.
    let s = Scenario {
        control_rate: Some(1000.0),
        ..Scenario::new(Mode::Parallel, [0.5, 1.0])
    };
    let mut times: Vec<f64> = (0..31)
        .map(|_| {
            let t = std::time::Instant::now();
            simulate(&s).unwrap();
            t.elapsed().as_secs_f64() * 1e6
        })
        .collect();
    times.sort_by(f64::total_cmp);
    let continuous = {
        let s = Scenario::new(Mode::Parallel, [0.5, 1.0]);
        let mut v: Vec<f64> = (0..31)
            .map(|_| {
                let t = std::time::Instant::now();
                simulate(&s).unwrap();
                t.elapsed().as_secs_f64() * 1e6
            })
            .collect();
        v.sort_by(f64::total_cmp);
        v[15]
    };
    println!(
        "\ncost of a default run (parallel, NPD, target (0.5, 1), 1001 samples), native, median of 31: \
         {:.0} µs at 1 kHz, {continuous:.0} µs continuous",
        times[15]
    );
}
