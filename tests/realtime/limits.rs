//! Torque limits: clipping, saturation, PID's anti-windup, and the sweep's peak torques.

use crate::scenarios::{base, q_distance};
use sepa::controller::Law;
use sepa::robot::Mode;
use sepa::simulation::simulate_without_anti_windup;
use sepa::{simulate, Scenario, SimResult};
use serde_json::json;

#[test]
fn a_limit_that_never_binds_changes_nothing() {
    for mode in Mode::ALL {
        for law in [Law::Npd, Law::Pd, Law::Pid] {
            let s = base(mode, law);
            let free = simulate(&s).unwrap();
            let limited = simulate(&Scenario {
                torque_limit: Some(vec![1e4; 3]),
                ..s.clone()
            })
            .unwrap();
            assert_eq!(free.q, limited.q, "{mode:?} {law:?}");
            assert_eq!(free.qdot, limited.qdot);
            assert_eq!(free.u, limited.u);
            assert_eq!(free.motors, limited.motors);
            assert_eq!(free.torque.peak, limited.torque.peak);
            let sat = limited.torque.saturated.unwrap();
            assert_eq!([sat[0], sat[1], sat[2]], [0.0; 3]);
            assert!(free.torque.saturated.is_none());
        }
    }
}

#[test]
fn a_binding_limit_bounds_every_sample_and_saturates_the_right_motors() {
    // Target [1.5, 0.5] from (0, π/2): u_0 = 9·(1.5, 0.5 − π/2) = (13.5, −9.64).
    let cases = [
        // parallel: A and B carry u; C is passive.
        (Mode::Parallel, [3.0, 3.0, 0.5], [true, true, false]),
        // redundant: split (5.79, −1.93, 7.71): A, C past 4; B at first within 4.
        (Mode::Redundant, [4.0, 100.0, 4.0], [true, false, true]),
        // serial: τA = τB = (u1 + u2)/2 = 1.93, τC = u2 = −9.64: only C past 5.
        (Mode::Serial, [100.0, 100.0, 5.0], [false, false, true]),
    ];
    for (mode, limit, expect) in cases {
        for rate in [None, Some(200.0)] {
            let s = Scenario {
                controller: Law::Pd,
                torque_limit: Some(limit.to_vec()),
                control_rate: rate,
                ..Scenario::new(mode, [1.5, 0.5])
            };
            let r = simulate(&s).unwrap();
            for (m, tau) in r.motors.values().iter().enumerate() {
                assert!(
                    tau.iter().all(|t| t.abs() <= limit[m]),
                    "{mode:?} motor {m}"
                );
            }
            // The first sample: the min-norm split of the law's u, then the clip.
            let u0 = [9.0 * 1.5, 9.0 * (0.5 - s.q0[1])];
            let split = mode.motor_torques(u0);
            let tau0 = [0, 1, 2].map(|m| split[m].clamp(-limit[m], limit[m]));
            assert_eq!(
                [r.motors[0][0], r.motors[1][0], r.motors[2][0]],
                tau0,
                "{mode:?}"
            );
            assert_eq!([r.u[0][0], r.u[1][0]], mode.generalised_forces(tau0));
            let sat = r.torque.saturated.unwrap();
            let sat = [sat[0], sat[1], sat[2]];
            for m in 0..3 {
                assert_eq!(sat[m] > 0.0, expect[m], "{mode:?} {rate:?} {sat:?}");
                assert!((0.0..=1.0).contains(&sat[m]));
            }
        }
    }
}

#[test]
fn clipping_is_left_to_the_step_control_and_converges() {
    // The kink where a motor reaches its limit: tightening rtol by 100 shrinks the distance to
    // a tight reference by at least 20.
    let s = Scenario {
        torque_limit: Some(vec![3.0, 3.0, 3.0]),
        t_end: 5.0,
        ..base(Mode::Redundant, Law::Npd)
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
    let (e6, e8) = (
        q_distance(&at(1e-6), &reference),
        q_distance(&at(1e-8), &reference),
    );
    assert!(e8 * 20.0 < e6, "{e6:e} {e8:e}");
    assert!(e6 < 1e-3, "{e6:e}");
}

/// The time after which |e| stays within 2 % of the step on both joints (s).
fn settling(r: &SimResult, s: &Scenario) -> f64 {
    let mut last = 0.0;
    for i in 0..2 {
        let band = 0.02 * (s.target[i] - s.q0[i]).abs();
        for (j, e) in r.e[i].iter().enumerate() {
            if e.abs() > band {
                last = f64::max(last, r.t[j]);
            }
        }
    }
    last
}

#[test]
fn pid_with_anti_windup_recovers_faster_from_saturation() {
    // A 1.5 rad step on joint 1 with motors limited to 2 N·m: the torque saturates for seconds,
    // and without back-calculation z winds up (Ki = 2) and drives a large overshoot. With it,
    // both the overshoot and the settling time are smaller, continuous and sampled at 200 Hz.
    // Measured (parallel): docs/realtime.md.
    for rate in [None, Some(200.0)] {
        let s = Scenario {
            controller: Law::Pid,
            torque_limit: Some(vec![2.0, 2.0, 2.0]),
            control_rate: rate,
            t_end: 20.0,
            samples: 2001,
            ..Scenario::new(Mode::Parallel, [1.5, std::f64::consts::FRAC_PI_2 + 0.1])
        };
        let with = simulate(&s).unwrap();
        let without = simulate_without_anti_windup(&s).unwrap();
        let (ow, on) = (
            with.metrics[0].unwrap().overshoot_pct,
            without.metrics[0].unwrap().overshoot_pct,
        );
        let (tw, tn) = (settling(&with, &s), settling(&without, &s));
        println!("anti-windup {rate:?}: overshoot {ow:.2} % vs {on:.2} %, settling {tw:.2} s vs {tn:.2} s");
        assert!(ow + 5.0 < on, "overshoot {ow} vs {on}");
        assert!(tw < 0.8 * tn, "settling {tw} vs {tn}");
    }
}

#[test]
fn a_sweep_with_a_torque_limit_or_a_rate_bounds_its_peak_torques() {
    // Every cell's peak torque is a clipped (or held and clipped) one: ≤ the limit.
    for rate in [serde_json::Value::Null, json!(100)] {
        let spec = json!({"mode": "redundant", "controllers": ["npd", "pd"],
            "d0": {"min": -1, "max": 1, "count": 3}, "steps": {"min": 0.5, "max": 2, "count": 3},
            "samples": 201, "torqueLimit": [2.5, 2.5, 2.5], "controlRate": rate});
        let r = sepa::sweep::run_json(spec).unwrap();
        for map in &r.maps {
            assert!(
                map.peak_torque.iter().all(|&p| p <= 2.5 && p > 1.0),
                "{:?}",
                map.peak_torque
            );
        }
    }
}
