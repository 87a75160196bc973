//! The uniformity map, the gain design and the claims on the two-link arm (SPEC §13, §17): a
//! cell (d0, m) starts at q0 = (0, d0) — d0 the elbow's start angle — and its numbers are those
//! of the single simulation, with and without gravity compensation, including the cells that
//! stop early.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::controller::Law;
use sepa::robot::Mode;
use sepa::sweep::{self, Axis, Sweep};
use serde_json::json;
use std::f64::consts::PI;

/// A whole run's reductions as a cell has them.
fn whole_run(sim: &sepa::SimResult) -> (f64, Option<f64>, f64) {
    let mut overshoot = 0.0_f64;
    let mut settling = Some(0.0_f64);
    for m in sim.metrics.iter().flatten() {
        overshoot = overshoot.max(m.overshoot_pct);
        settling = settling.zip(m.settling_time).map(|(a, b)| a.max(b));
    }
    let peak = sim
        .torque
        .peak
        .values()
        .iter()
        .fold(0.0_f64, |a, &b| a.max(b));
    (overshoot, settling, peak)
}

#[test]
fn arm_cells_equal_single_simulations_and_many_stop_early() {
    let (mut cells, mut may_stop, mut stopped) = (0, 0, 0);
    for compensate in [true, false] {
        for (kp, kv) in [([9.0, 9.0], [4.5, 4.5]), ([60.0, 30.0], [12.0, 5.0])] {
            let mut sweep = Sweep {
                d0: Axis {
                    min: -PI,
                    max: PI,
                    count: 9,
                },
                steps: Axis {
                    min: 0.1,
                    max: 2.0,
                    count: 4,
                },
                ..Sweep::new(Mode::Arm)
            };
            let base = &mut sweep.study.base;
            base.params[sepa::controller::KP] = kp;
            base.params[sepa::controller::KV] = kv;
            base.gravity_compensation = Some(compensate);
            for law in [Law::Pd, Law::Npd, Law::Pid] {
                for i in 0..sweep.steps.count {
                    for j in 0..sweep.d0.count {
                        let (m, d0) = (sweep.steps.value(i), sweep.d0.value(j));
                        let scenario = sweep.scenario(law, d0, m);
                        assert_eq!(scenario.q0, [0.0, d0]);
                        let cell = sweep::cell(&scenario).unwrap();
                        let sim = sepa::simulate(&scenario).unwrap();
                        let at = format!("{law:?} comp {compensate} Kp {kp:?} m {m} d0 {d0}");
                        let (overshoot, settling, peak) = whole_run(&sim);
                        assert_eq!(cell.overshoot_pct, overshoot, "{at}");
                        assert_eq!(cell.settling_time, settling, "{at}");
                        assert_eq!(cell.peak_torque, peak, "{at}");
                        assert_eq!(cell.extra_crossings, sim.singularity.extra(), "{at}");
                        cells += 1;
                        may_stop += usize::from(compensate && law != Law::Pid);
                        if cell.stats.rhs_evals < sim.stats.rhs_evals {
                            stopped += 1;
                            // Only V's bound stops a cell, and V bounds the arm only when
                            // gravity is compensated.
                            assert!(compensate && law != Law::Pid, "{at} stopped");
                        }
                    }
                }
            }
        }
    }
    println!("arm: {cells} cells, {may_stop} may stop early, {stopped} did");
    assert!(
        stopped * 5 > may_stop,
        "{stopped} of {may_stop} stopped early"
    );
}

#[test]
fn the_arm_sweep_spec_takes_the_robot_and_names_its_fields() {
    let spec = json!({"mode": "arm", "d0": {"min": -3, "max": 3, "count": 4},
        "steps": {"min": 0.2, "max": 1.5, "count": 3}, "gravityCompensation": false,
        "robot": {"masses": [2, 1], "lengths": [0.7, 0.5], "com": [0.35, 0.25]},
        "torqueLimit": [40, 20]});
    let result = sweep::run_json(spec.clone()).unwrap();
    assert_eq!(result.maps.len(), 2);
    // The cell is the scenario with those fields.
    let scenario = sepa::Scenario {
        controller: Law::Pd,
        q0: [0.0, result.d0[1]],
        gravity_compensation: Some(false),
        robot: sepa::robot::RobotFields {
            masses: Some([2.0, 1.0]),
            lengths: Some([0.7, 0.5]),
            com: Some([0.35, 0.25]),
            ..Default::default()
        },
        torque_limit: Some(vec![40.0, 20.0]),
        samples: sweep::DEFAULT_SAMPLES,
        ..sepa::Scenario::new(Mode::Arm, [result.steps[2], result.d0[1] - result.steps[2]])
    };
    let sim = sepa::simulate(&scenario).unwrap();
    let pd = result
        .maps
        .iter()
        .find(|m| m.controller == Law::Pd)
        .unwrap();
    assert_eq!(pd.peak_torque[result.index(2, 1)], whole_run(&sim).2);
    let refused = |v: serde_json::Value| sweep::run_json(v).unwrap_err().to_string();
    let mut bad = spec.clone();
    bad["robot"]["link"] = json!(2);
    assert!(
        refused(bad).starts_with("robot.link must be absent in mode arm"),
        "a SEPA field on the arm"
    );
    let mut bad = spec.clone();
    bad["torqueLimit"] = json!([40, 20, 10]);
    assert_eq!(
        refused(bad),
        "torqueLimit must be 2 numbers in mode arm, one per motor (shoulder, elbow), got [40, \
         20, 10]"
    );
}

#[test]
fn a_design_on_the_arm_runs_and_its_answer_is_verified() {
    let answer = sepa::design::run_json(json!({"mode": "arm", "law": "pd", "budget": 6,
        "d0": {"min": -2, "max": 2, "count": 3}, "steps": {"min": 0.2, "max": 1, "count": 2}}))
    .unwrap();
    let v = serde_json::to_value(&answer).unwrap();
    assert!(v["gains"]["kp"].is_array(), "{v}");
    assert!(v["verified"]["peakTorque"].as_f64().unwrap() > 0.0);
    // Without compensation the same design sees gravity's steady-state error.
    let uncompensated = sepa::design::run_json(json!({"mode": "arm", "law": "pd", "budget": 6,
        "d0": {"min": -2, "max": 2, "count": 3}, "steps": {"min": 0.2, "max": 1, "count": 2},
        "conditions": {"gravityCompensation": false}}))
    .unwrap();
    let u = serde_json::to_value(&uncompensated).unwrap();
    assert_ne!(u["worst"], v["worst"]);
}

#[test]
fn the_arm_claims_show_what_compensation_does() {
    let claims = sepa::claims::measure_arm(4).unwrap();
    let text = claims.markdown();
    assert!(text.contains("| arm | npd |"), "{text}");
    assert!(text.contains("| arm, G not compensated | pd |"), "{text}");
    // Compensated, PD and NPD settle on target; without compensation PD's error stays (a cell
    // never settles within 2 % of its step).
    let row = |compensated: bool, law: Law| {
        claims
            .arm_rows
            .iter()
            .find(|(c, _)| *c == compensated)
            .and_then(|(_, rows)| rows.iter().find(|r| r.law == law))
            .copied()
            .unwrap()
    };
    assert!(row(true, Law::Npd).worst_settling.is_some());
    assert!(row(false, Law::Pd).worst_settling.is_none());
    // Every law is measured with compensation; a law that fails without it is named with why.
    assert_eq!(claims.arm_rows[0].1.len(), Law::ALL.len());
    for (compensated, law, message) in &claims.failed {
        assert!(!compensated, "{law:?}: {message}");
        assert!(
            text.contains(&format!("Not measured: {}", law.name())),
            "{text}"
        );
    }
}
