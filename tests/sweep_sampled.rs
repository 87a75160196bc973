//! The map's cells under a sampled law (SPEC §12): a cell that stops once its numbers are final
//! (src/sweep/sampled_cell.rs) has the numbers of the whole run, and a cell the bound does not
//! cover (an encoder) runs to the end.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::controller::Law;
use sepa::robot::Mode;
use sepa::sweep::{self, Axis, Sweep};
use std::f64::consts::PI;

/// The whole run's reductions as a sampled cell has them: the worst overshoot of the stepped
/// joints, the later settling time, the largest held motor torque, the extra crossings.
fn whole_run(sim: &sepa::SimResult) -> (f64, Option<f64>, f64, i64) {
    let metrics = sim.metrics.map(Option::unwrap);
    let overshoot = metrics[0].overshoot_pct.max(metrics[1].overshoot_pct);
    let settling = metrics[0]
        .settling_time
        .zip(metrics[1].settling_time)
        .map(|(a, b)| a.max(b));
    let hold = sim.hold.as_ref().expect("a sampled run holds");
    let peak = hold
        .tau
        .iter()
        .flatten()
        .fold(0.0_f64, |p, t| p.max(t.abs()));
    (overshoot, settling, peak, sim.singularity.extra())
}

/// A sampled sweep of 5 × 3 cells over the workspace.
fn sampled(mode: Mode, rate: f64, delay: u32, limit: Option<[f64; 3]>) -> Sweep {
    let mut s = Sweep {
        d0: Axis {
            min: -PI,
            max: PI,
            count: 5,
        },
        steps: Axis {
            min: 0.2,
            max: 1.8,
            count: 3,
        },
        ..Sweep::new(mode)
    };
    s.study.base.control_rate = Some(rate);
    s.study.base.delay = delay;
    s.study.base.torque_limit = limit.map(|l| l[..mode.motor_count()].to_vec());
    s
}

/// Every cell of `sweep` under `law`, as (cell, whole run) pairs.
fn cells_and_runs(sweep: &Sweep, law: Law) -> Vec<(sweep::Cell, sepa::SimResult, String)> {
    let mut out = Vec::new();
    for i in 0..sweep.steps.count {
        for j in 0..sweep.d0.count {
            let (m, d0) = (sweep.steps.value(i), sweep.d0.value(j));
            let scenario = sweep.scenario(law, d0, m);
            let cell = sweep::cell(&scenario).unwrap();
            let sim = sepa::simulate(&scenario).unwrap();
            out.push((cell, sim, format!("{law:?} m = {m} d0 = {d0}")));
        }
    }
    out
}

#[test]
fn a_sampled_cell_that_stops_once_final_has_the_numbers_of_the_whole_run() {
    // A hold, delays of 0 to 2 periods, limits that bind at the start and one that never does,
    // PD and NPD in every mode: every cell equals the run to tEnd, and many stopped early.
    let cases = [
        (Mode::Parallel, Law::Npd, 500.0, 0, None),
        (Mode::Serial, Law::Pd, 200.0, 1, Some([12.0; 3])),
        (Mode::Redundant, Law::Npd, 1000.0, 2, Some([6.0, 8.0, 4.0])),
        (Mode::Parallel, Law::Pd, 100.0, 1, Some([1e3; 3])),
    ];
    let (mut cells, mut stopped) = (0, 0);
    for (mode, law, rate, delay, limit) in cases {
        let sweep = sampled(mode, rate, delay, limit);
        for (cell, sim, at) in cells_and_runs(&sweep, law) {
            let at = format!("{mode:?} {rate} Hz delay {delay} {limit:?} {at}");
            let (overshoot, settling, peak, extra) = whole_run(&sim);
            assert_eq!(cell.overshoot_pct, overshoot, "{at}");
            assert_eq!(cell.settling_time, settling, "{at}");
            assert_eq!(cell.peak_torque, peak, "{at}");
            assert_eq!(cell.extra_crossings, extra, "{at}");
            assert!(cell.stats.rhs_evals <= sim.stats.rhs_evals, "{at}");
            cells += 1;
            stopped += usize::from(cell.stats.rhs_evals < sim.stats.rhs_evals);
        }
    }
    assert!(
        2 * stopped > cells,
        "{stopped} of {cells} cells stopped early"
    );
}

#[test]
fn a_sampled_cell_with_an_encoder_runs_to_the_end() {
    // The quantiser's error does not vanish at rest: no bound shows such a cell final.
    let mut sweep = sampled(Mode::Parallel, 500.0, 1, Some([20.0; 3]));
    sweep.study.base.encoder = Some(4096);
    sweep.study.base.velocity_filter_hz = Some(50.0);
    for (cell, sim, at) in cells_and_runs(&sweep, Law::Npd) {
        let (overshoot, settling, peak, extra) = whole_run(&sim);
        assert_eq!(
            (cell.overshoot_pct, cell.settling_time, cell.peak_torque),
            (overshoot, settling, peak),
            "{at}"
        );
        assert_eq!(cell.extra_crossings, extra, "{at}");
        assert_eq!(cell.stats, sim.stats, "{at}");
    }
}
