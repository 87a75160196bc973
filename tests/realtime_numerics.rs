//! The numerics of a sampled law's held periods (src/integrator/held.rs, SPEC §12): what a
//! period costs in right-hand-side evaluations (a count, the same on every machine) and the
//! self-convergence of the path as the tolerance tightens.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::controller::Law;
use sepa::robot::Mode;
use sepa::{simulate, Scenario, SimResult};

/// The largest |Δq| over both joints and every sample.
fn q_distance(a: &SimResult, b: &SimResult) -> f64 {
    let mut d: f64 = 0.0;
    for i in 0..2 {
        for (x, y) in a.q[i].iter().zip(&b.q[i]) {
            d = d.max((x - y).abs());
        }
    }
    d
}

#[test]
fn a_default_1_khz_run_costs_at_most_six_evaluations_a_period() {
    // One step of a 4- to 6-stage method per period is the floor; the step size carried across
    // the instants keeps a 1 kHz run there, whatever the law and the output grid.
    for mode in Mode::ALL {
        for law in [Law::Npd, Law::Pd, Law::Pid] {
            for samples in [11, 1001] {
                let s = Scenario {
                    controller: law,
                    control_rate: Some(1000.0),
                    samples,
                    ..Scenario::new(mode, [0.5, 1.0])
                };
                let r = simulate(&s).unwrap();
                let periods = sepa::realtime::instants(1000.0, s.t_end).len() as u64;
                assert_eq!(periods, 10_000);
                let evals = r.stats.rhs_evals;
                assert!(
                    evals <= 6 * periods,
                    "{mode:?} {law:?} {samples}: {evals} evaluations for {periods} periods"
                );
            }
        }
    }
}

#[test]
fn the_sampled_path_converges_as_the_tolerance_halves() {
    // At 20 Hz a period of 50 ms takes several steps (held to rtol·1e-3), so the tolerance
    // steers them; the output grid (10 ms) puts four samples of five inside a period, on the
    // dense output. Each halving of rtol shrinks the distance to a tight run, and four of them
    // by at least 4×.
    for (mode, law) in [(Mode::Redundant, Law::Pd), (Mode::Serial, Law::Npd)] {
        let s = Scenario {
            controller: law,
            control_rate: Some(20.0),
            t_end: 3.0,
            samples: 301,
            ..Scenario::new(mode, [0.4, 1.2])
        };
        let at = |rtol: f64| {
            simulate(&Scenario {
                rtol,
                atol: rtol * 1e-3,
                ..s.clone()
            })
            .unwrap()
        };
        let reference = at(1e-12);
        let errors: Vec<f64> = [1e-5, 5e-6, 2.5e-6, 1.25e-6, 6.25e-7]
            .iter()
            .map(|&rtol| q_distance(&at(rtol), &reference))
            .collect();
        for pair in errors.windows(2) {
            assert!(pair[1] < pair[0], "{mode:?} {law:?}: {errors:?}");
        }
        assert!(4.0 * errors[4] < errors[0], "{mode:?} {law:?}: {errors:?}");
        assert!(errors[0] < 1e-8, "{mode:?} {law:?}: {errors:?}");
    }
}

#[test]
fn a_slow_delayed_loop_stays_within_2e_7_rad_of_a_tight_run() {
    // At 10 Hz with a delay of one or two periods the loop amplifies the local errors over
    // the run: held to rtol itself these runs end 4e-7 to 5e-5 rad from a tight one; held to
    // rtol·1e-3 (src/integrator/held.rs) within 5e-8.
    let cases = [
        (
            Mode::Serial,
            Law::Pid,
            2,
            None,
            None,
            [0.201_448, 2.469_094],
        ),
        (
            Mode::Parallel,
            Law::Pid,
            1,
            None,
            None,
            [-0.728_062, 1.004_770],
        ),
        (
            Mode::Serial,
            Law::Seraji,
            2,
            Some([5.0; 3]),
            None,
            [-0.319_781, 2.226_689],
        ),
        (
            Mode::Serial,
            Law::Pd,
            2,
            Some([5.0; 3]),
            Some(1024),
            [-0.272_090, 1.196_138],
        ),
    ];
    for (mode, law, delay, torque_limit, encoder, target) in cases {
        let s = Scenario {
            controller: law,
            control_rate: Some(10.0),
            delay,
            torque_limit: torque_limit.map(|l: [f64; 3]| l[..mode.motor_count()].to_vec()),
            encoder,
            ..Scenario::new(mode, target)
        };
        let tight = simulate(&Scenario {
            rtol: 1e-12,
            atol: 1e-15,
            ..s.clone()
        })
        .unwrap();
        let d = q_distance(&simulate(&s).unwrap(), &tight);
        assert!(d < 2e-7, "{mode:?} {law:?} delay {delay}: {d:e} rad");
    }
}
