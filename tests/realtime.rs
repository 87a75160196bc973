//! The controller as it would run on the robot (SPEC §12): torque limits with PID's anti-windup,
//! the sampled law with its hold and delay, the encoder and the velocity filter.
//!
//! `cargo test --release --test realtime -- --ignored --nocapture report` prints the table of
//! the lowest control rates in docs/realtime.md (and the cost of a run at 1 kHz).
// Native only: proptest and the report's timings need an OS that wasm32-unknown-unknown lacks.
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::needless_range_loop)] // joints are indexed as in the paper: i = 0, 1

use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};
use sepa::controller::Law;
use sepa::realtime::{self, VelocityEstimator};
use sepa::robot::Mode;
use sepa::simulation::simulate_without_anti_windup;
use sepa::{simulate, Scenario, SimResult};
use serde_json::json;

fn base(mode: Mode, law: Law) -> Scenario {
    Scenario {
        controller: law,
        ..Scenario::new(mode, [1.0, 0.5])
    }
}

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
fn a_zero_order_hold_converges_to_the_continuous_run_at_first_order() {
    // A hold of period T delays the force by T/2 on average: the error is O(T), so doubling
    // the rate halves it. Band 1.7–2.3 on the ratio (a first-order method gives 2 + O(T)).
    for (mode, law) in [(Mode::Parallel, Law::Npd), (Mode::Serial, Law::Pd)] {
        let s = Scenario {
            t_end: 2.0,
            samples: 201,
            rtol: 1e-10,
            atol: 1e-12,
            ..base(mode, law)
        };
        let continuous = simulate(&s).unwrap();
        let err = |rate: f64| {
            let r = simulate(&Scenario {
                control_rate: Some(rate),
                ..s.clone()
            })
            .unwrap();
            q_distance(&r, &continuous)
        };
        let (e1, e2, e4) = (err(1000.0), err(2000.0), err(4000.0));
        for (ratio, what) in [(e1 / e2, "1k/2k"), (e2 / e4, "2k/4k")] {
            assert!(
                (1.7..2.3).contains(&ratio),
                "{mode:?} {law:?} {what}: {e1:e} {e2:e} {e4:e}"
            );
        }
        assert!(e1 < 0.05, "{e1}");
    }
}

/// M(q) q̈ = u − h(q, q̇) of SPEC §1 with u held, by RK4 with a fixed step from rest at `q0`.
fn rk4_held(mode: Mode, q0: [f64; 2], u: [f64; 2], t: f64, steps: usize) -> [f64; 4] {
    rk4_held_from(mode, [q0[0], q0[1], 0.0, 0.0], u, t, steps)
}

/// M(q) q̈ = u − h(q, q̇) of SPEC §1 with u held, by RK4 with a fixed step from the state
/// x = (q1, q2, q̇1, q̇2): written out here, independently of the crate's robot model and
/// integrator.
fn rk4_held_from(mode: Mode, x0: [f64; 4], u: [f64; 2], t: f64, steps: usize) -> [f64; 4] {
    let (a, b) = mode.inertias();
    let c = 0.996;
    let f = |x: [f64; 4]| {
        let d = x[1] - x[0];
        let (s, co) = (d.sin(), d.cos());
        let h = [-c * s * x[3] * x[3], c * s * x[2] * x[2]];
        let r = [u[0] - h[0], u[1] - h[1]];
        let det = a * b - c * c * co * co;
        let qdd = [
            (b * r[0] - c * co * r[1]) / det,
            (a * r[1] - c * co * r[0]) / det,
        ];
        [x[2], x[3], qdd[0], qdd[1]]
    };
    let dt = t / steps as f64;
    let mut x = x0;
    let add = |x: [f64; 4], k: [f64; 4], s: f64| [0, 1, 2, 3].map(|i| x[i] + s * k[i]);
    for _ in 0..steps {
        let k1 = f(x);
        let k2 = f(add(x, k1, dt / 2.0));
        let k3 = f(add(x, k2, dt / 2.0));
        let k4 = f(add(x, k3, dt));
        x = [0, 1, 2, 3].map(|i| x[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
    }
    x
}

#[test]
fn one_control_period_by_hand() {
    // At rest, PD's first torque is u_0 = Kp e_0 = 9·(q_d − q0), held on [0, 0.1): the state at
    // 0.1 s is that of the plant under a constant u, which RK4 gives independently.
    let s = Scenario {
        controller: Law::Pd,
        control_rate: Some(10.0),
        t_end: 1.0,
        samples: 11,
        rtol: 1e-12,
        atol: 1e-14,
        ..Scenario::new(Mode::Redundant, [0.4, 1.2])
    };
    let r = simulate(&s).unwrap();
    let u0 = [9.0 * (0.4 - s.q0[0]), 9.0 * (1.2 - s.q0[1])];
    assert_eq!([r.u[0][0], r.u[1][0]], u0);
    let tau = Mode::Redundant.motor_torques(u0);
    assert_eq!([r.motors.a[0], r.motors.b[0], r.motors.c[0]], tau);
    let x = rk4_held(Mode::Redundant, s.q0, u0, 0.1, 20_000);
    for i in 0..2 {
        assert!(
            (r.q[i][1] - x[i]).abs() < 1e-10,
            "q{i}: {} vs {}",
            r.q[i][1],
            x[i]
        );
        assert!((r.qdot[i][1] - x[2 + i]).abs() < 1e-9, "qdot{i}");
    }
    // The second torque is PD's at the state reached, held from t_1 on.
    let u1 = 9.0 * (0.4 - r.q[0][1]) - 4.5 * r.qdot[0][1];
    assert!((r.u[0][1] - u1).abs() < 1e-12, "{} vs {u1}", r.u[0][1]);
}

#[test]
fn a_delay_of_d_periods_applies_each_torque_d_periods_later() {
    // The grid is the control instants (50 Hz, 0.02 s). PD's torque computed from the state at
    // t_k must be the one applied at t_k+d, and nothing before t_d.
    for d in [1u32, 3] {
        let s = Scenario {
            controller: Law::Pd,
            control_rate: Some(50.0),
            delay: d,
            t_end: 2.0,
            samples: 101,
            qdot0: [0.5, -0.2],
            ..Scenario::new(Mode::Parallel, [0.6, 1.0])
        };
        let r = simulate(&s).unwrap();
        let d = d as usize;
        for k in 0..d {
            assert_eq!((r.motors.a[k], r.motors.b[k]), (0.0, 0.0), "k {k}");
        }
        for k in 0..100 - d {
            for (i, tau) in [&r.motors.a, &r.motors.b].into_iter().enumerate() {
                let target = [0.6, 1.0][i];
                let u = 9.0 * (target - r.q[i][k]) - 4.5 * r.qdot[i][k];
                assert_eq!(tau[k + d], u, "d {d}, k {k}, motor {i}");
            }
        }
    }
}

#[test]
fn a_delayed_clipped_torque_is_the_hand_stepped_loops() {
    // The loop written out here, independently of the crate: at each instant t_k = k/rate the
    // law reads the state (PD: u_k = Kp e_k − Kv q̇_k), the redundant mode's minimum-norm split
    // of SPEC §1 gives the motor torques, each is clipped to ±limit, and the torques computed at
    // t_k are applied on [t_k+d, t_k+d+1) (nothing before t_d), u being what the clipped torques
    // give (u1 = τA + τC, u2 = τB − τC); between the instants the plant is stepped by RK4 under
    // that u. The limits bind on A and C from the first torque on.
    let (rate, delay, limit) = (20.0, 2usize, [2.0, 3.0, 1.5]);
    let s = Scenario {
        controller: Law::Pd,
        control_rate: Some(rate),
        delay: delay as u32,
        torque_limit: Some(limit),
        qdot0: [0.3, -0.2],
        t_end: 2.0,
        samples: 41, // the grid is the control instants
        rtol: 1e-12,
        atol: 1e-14,
        ..Scenario::new(Mode::Redundant, [0.9, 0.8])
    };
    let r = simulate(&s).unwrap();
    let mut x = [s.q0[0], s.q0[1], s.qdot0[0], s.qdot0[1]];
    let mut computed: Vec<[f64; 3]> = Vec::new();
    let mut clipped_instants = 0;
    for k in 0..40 {
        let e = [s.target[0] - x[0], s.target[1] - x[1]];
        let u = [0, 1].map(|i| {
            s.params[sepa::controller::KP][i] * e[i] - s.params[sepa::controller::KV][i] * x[2 + i]
        });
        let split = [
            (2.0 * u[0] + u[1]) / 3.0,
            (u[0] + 2.0 * u[1]) / 3.0,
            (u[0] - u[1]) / 3.0,
        ];
        computed.push([0, 1, 2].map(|m| split[m].clamp(-limit[m], limit[m])));
        let tau = if k >= delay {
            computed[k - delay]
        } else {
            [0.0; 3]
        };
        if (0..3).any(|m| tau[m].abs() == limit[m]) {
            clipped_instants += 1;
        }
        let applied = [tau[0] + tau[2], tau[1] - tau[2]];
        let got = [r.motors.a[k], r.motors.b[k], r.motors.c[k]];
        for m in 0..3 {
            assert!(
                (got[m] - tau[m]).abs() < 1e-9,
                "t_{k}, motor {m}: {got:?} vs {tau:?}"
            );
        }
        assert!((r.u[0][k] - applied[0]).abs() < 1e-9 && (r.u[1][k] - applied[1]).abs() < 1e-9);
        x = rk4_held_from(Mode::Redundant, x, applied, 1.0 / rate, 2000);
        for i in 0..2 {
            assert!(
                (r.q[i][k + 1] - x[i]).abs() < 1e-9,
                "q{i} at t_{}: {} vs {}",
                k + 1,
                r.q[i][k + 1],
                x[i]
            );
            assert!(
                (r.qdot[i][k + 1] - x[2 + i]).abs() < 1e-8,
                "qdot{i} at t_{}",
                k + 1
            );
        }
    }
    assert!(
        clipped_instants >= 10,
        "the limit binds at {clipped_instants} instants"
    );
    let sat = r.torque.saturated.unwrap();
    assert!(sat.a > 0.0 && sat.c > 0.0, "{sat:?}");
}

#[test]
fn encoder_rounding_and_the_filter_against_their_formulas() {
    let counts = 4096;
    let delta = std::f64::consts::TAU / counts as f64;
    // A constructed sequence: a ramp of 0.3 counts a sample, 200 Hz, a 20 Hz filter.
    let (rate, hz) = (200.0, 20.0);
    let alpha = 1.0 - (-std::f64::consts::TAU * hz / rate).exp();
    let mut est = VelocityEstimator::new(rate, Some(hz));
    let (mut y, mut prev) = (0.0_f64, None::<f64>);
    for k in 0..50 {
        let q = 0.1 + 0.3 * delta * k as f64;
        let m = realtime::quantise(q, counts);
        // Within half a count, and a whole number of counts.
        assert!((m - q).abs() <= 0.5 * delta + 1e-15);
        assert!(((m / delta) - (m / delta).round()).abs() < 1e-9);
        let x = prev.map_or(0.0, |p| (m - p) * rate);
        prev = Some(m);
        y += alpha * (x - y);
        assert!((est.next(m) - y).abs() < 1e-12, "k {k}");
    }
    // Through a run: the first torque sees the rounded q and a zero velocity estimate although
    // q̇0 ≠ 0 (no tachometer with an encoder and a rate).
    let s = Scenario {
        controller: Law::Pd,
        control_rate: Some(100.0),
        encoder: Some(64),
        velocity_filter_hz: Some(10.0),
        qdot0: [0.7, 0.0],
        ..Scenario::new(Mode::Parallel, [0.5, 1.0])
    };
    let r = simulate(&s).unwrap();
    let want = 9.0 * (0.5 - realtime::quantise(0.0, 64));
    assert_eq!(r.u[0][0], want);
    let want = 9.0 * (1.0 - realtime::quantise(s.q0[1], 64));
    assert_eq!(r.u[1][0], want);
}

#[test]
fn a_limit_that_never_binds_changes_nothing() {
    for mode in Mode::ALL {
        for law in [Law::Npd, Law::Pd, Law::Pid] {
            let s = base(mode, law);
            let free = simulate(&s).unwrap();
            let limited = simulate(&Scenario {
                torque_limit: Some([1e4; 3]),
                ..s.clone()
            })
            .unwrap();
            assert_eq!(free.q, limited.q, "{mode:?} {law:?}");
            assert_eq!(free.qdot, limited.qdot);
            assert_eq!(free.u, limited.u);
            assert_eq!(free.motors, limited.motors);
            assert_eq!(free.torque.peak, limited.torque.peak);
            let sat = limited.torque.saturated.unwrap();
            assert_eq!([sat.a, sat.b, sat.c], [0.0; 3]);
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
                torque_limit: Some(limit),
                control_rate: rate,
                ..Scenario::new(mode, [1.5, 0.5])
            };
            let r = simulate(&s).unwrap();
            for (m, tau) in r.motors.as_array().into_iter().enumerate() {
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
                [r.motors.a[0], r.motors.b[0], r.motors.c[0]],
                tau0,
                "{mode:?}"
            );
            assert_eq!([r.u[0][0], r.u[1][0]], mode.generalised_forces(tau0));
            let sat = r.torque.saturated.unwrap();
            let sat = [sat.a, sat.b, sat.c];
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
        torque_limit: Some([3.0, 3.0, 3.0]),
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
            torque_limit: Some([2.0, 2.0, 2.0]),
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
fn validation_names_the_fields() {
    let msg = |extra: serde_json::Value| {
        let mut v = json!({"mode": "parallel", "target": [0.5, 1.0]});
        for (k, x) in extra.as_object().unwrap() {
            v[k] = x.clone();
        }
        sepa::run_json(v).unwrap_err().to_string()
    };
    assert_eq!(
        msg(json!({"torqueLimit": [1, 0, 2]})),
        "torqueLimit[1] must be > 0, got 0"
    );
    assert_eq!(
        msg(json!({"controlRate": -5})),
        "controlRate must be > 0, got -5"
    );
    assert!(msg(json!({"controlRate": 20000, "tEnd": 10}))
        .starts_with("controlRate must be such that controlRate·tEnd ≤ 100000 control instants a run (tEnd = 10)"));
    assert_eq!(
        msg(json!({"controlRate": 100, "delay": 101})),
        "delay must be a whole number of periods from 0 to 100, got 101"
    );
    assert!(msg(json!({"delay": 1.5})).starts_with("delay: invalid value"));
    assert_eq!(
        msg(json!({"encoder": 2})),
        "encoder must be a whole number of counts from 4 to 1073741824, got 2"
    );
    assert_eq!(
        msg(json!({"controlRate": 100, "velocityFilterHz": 50})),
        "velocityFilterHz must be < controlRate/2 = 50 Hz (the Nyquist rate), got 50"
    );
    // null is "off".
    let ok = json!({"mode": "parallel", "target": [0.5, 1.0], "torqueLimit": null,
        "controlRate": null, "encoder": null, "velocityFilterHz": null, "delay": 0});
    assert!(sepa::run_json(ok).is_ok());
}

#[test]
fn every_law_runs_sampled_and_limited() {
    // Every law at 500 Hz with a one-period delay, a 4096-count encoder, a 50 Hz velocity filter
    // and a 5 N·m limit that binds (the step's first torque reaches 6–10 N·m on a motor of every
    // mode). The grid has four samples per control period, so the hold shows on it: u and the
    // motor torques are the same at every sample strictly inside a period, zero through the
    // first period (the delay), within ±5 N·m, at the limit for part of the run; and the law
    // still brings both joints to the target. At 20 Hz, with the grid on the instants, the plant
    // moves from each instant to the next under the u held there: RK4 of SPEC §1 from the
    // sampled state under that constant u lands on the next sample.
    const PER_PERIOD: usize = 4;
    let limit = 5.0;
    for law in Law::ALL {
        for mode in [Mode::Parallel, Mode::Redundant, Mode::Serial] {
            let s = Scenario {
                control_rate: Some(500.0),
                delay: 1,
                encoder: Some(4096),
                velocity_filter_hz: Some(50.0),
                torque_limit: Some([limit; 3]),
                samples: 10 * 500 * PER_PERIOD + 1,
                ..base(mode, law)
            };
            assert_eq!(s.t_end, 10.0);
            let r = simulate(&s).unwrap();
            let what = format!("{law:?} {mode:?}");
            let motors = r.motors.as_array();
            // Samples 4k + 1, 4k + 2 and 4k + 3 lie strictly inside [t_k, t_k+1).
            let mut changes = 0;
            for k in 0..r.t.len() / PER_PERIOD {
                let j = PER_PERIOD * k + 1;
                for i in 0..2 {
                    assert_eq!(r.u[i][j], r.u[i][j + 1], "{what}: u{i} within period {k}");
                    assert_eq!(r.u[i][j], r.u[i][j + 2], "{what}: u{i} within period {k}");
                }
                for (m, tau) in motors.iter().enumerate() {
                    assert_eq!(tau[j], tau[j + 1], "{what}: motor {m} within period {k}");
                    assert_eq!(tau[j], tau[j + 2], "{what}: motor {m} within period {k}");
                }
                if k > 0 && r.u[0][j] != r.u[0][j - PER_PERIOD] {
                    changes += 1;
                }
            }
            assert!(
                changes > 100,
                "{what}: the held u changes at {changes} instants"
            );
            for j in 0..PER_PERIOD {
                assert_eq!(
                    [r.u[0][j], r.u[1][j]],
                    [0.0; 2],
                    "{what}: delayed, sample {j}"
                );
            }
            assert!(
                r.u[0][PER_PERIOD + 1] != 0.0,
                "{what}: the first torque arrives at t_1"
            );
            for (m, tau) in motors.iter().enumerate() {
                assert!(tau.iter().all(|t| t.abs() <= limit), "{what}: motor {m}");
            }
            let sat = r.torque.saturated.unwrap();
            assert!(
                sat.a.max(sat.b).max(sat.c) > 0.0,
                "{what}: the limit never binds"
            );
            assert!(
                motors
                    .iter()
                    .any(|tau| tau.iter().any(|t| t.abs() == limit)),
                "{what}: no sample at the limit"
            );
            for i in 0..2 {
                let e = r.e[i].last().unwrap().abs();
                assert!(e < 0.05, "{what}: |e{i}| = {e} at t end");
            }

            let slow = Scenario {
                control_rate: Some(20.0),
                t_end: 2.0,
                samples: 41,
                rtol: 1e-11,
                atol: 1e-13,
                ..s.clone()
            };
            let r = simulate(&slow).unwrap();
            for k in 0..40 {
                let x = [r.q[0][k], r.q[1][k], r.qdot[0][k], r.qdot[1][k]];
                let x = rk4_held_from(mode, x, [r.u[0][k], r.u[1][k]], 0.05, 1000);
                for i in 0..2 {
                    let d = (r.q[i][k + 1] - x[i]).abs();
                    assert!(
                        d < 1e-8,
                        "{what} at 20 Hz: q{i} at t_{} off by {d:e}",
                        k + 1
                    );
                }
            }
        }
    }
}

/// The SPEC §12 rules, restated: every field that a scenario with these real-time values breaks
/// (empty if it is valid).
fn broken_real_time_fields(
    limit: Option<[f64; 3]>,
    rate: Option<f64>,
    delay: u32,
    encoder: Option<u32>,
    filter: Option<f64>,
    t_end: f64,
) -> Vec<&'static str> {
    let mut broken = Vec::new();
    if let Some(l) = limit {
        for (m, name) in ["torqueLimit[0]", "torqueLimit[1]", "torqueLimit[2]"]
            .into_iter()
            .enumerate()
        {
            if !(l[m] > 0.0 && l[m] <= 1e4) {
                broken.push(name);
            }
        }
    }
    if rate.is_some_and(|r| !(r > 0.0 && r <= 1e5 && r * t_end <= 1e5)) {
        broken.push("controlRate");
    }
    if delay > 100 {
        broken.push("delay");
    }
    if encoder.is_some_and(|c| !(4..=1 << 30).contains(&c)) {
        broken.push("encoder");
    }
    if let Some(f) = filter {
        if !(f > 0.0 && f <= 5e4) || rate.is_some_and(|r| r > 0.0 && f >= r / 2.0) {
            broken.push("velocityFilterHz");
        }
    }
    broken
}

/// The time an integration failure reports (s).
fn time_reached(e: &sepa::integrator::IntegrationError) -> f64 {
    use sepa::integrator::IntegrationError::*;
    match *e {
        TooManySteps { t, .. } | StepSizeUnderflow { t, .. } | NonFinite { t } => t,
        TooManySwitches { t, .. } => t,
    }
}

#[test]
fn fuzzed_real_time_fields_are_refused_by_name_or_run_within_their_limits() {
    // A scenario the rules refuse fails naming a field it breaks; one they accept runs with
    // finite series and every motor within its limit, or fails numerically at a time within
    // the run.
    let number = |lo: f64, hi: f64| prop_oneof![Just(None), (lo..hi).prop_map(Some)];
    let strategy = (
        prop::sample::select(vec!["npd", "pd", "pid", "seraji", "armstrong", "lewis"]),
        prop::sample::select(vec!["parallel", "redundant", "serial"]),
        prop_oneof![
            Just(None),
            prop::array::uniform3(-1.0..30.0f64).prop_map(Some)
        ],
        number(-10.0, 3000.0),
        0u32..120,
        prop_oneof![Just(None), (0u32..100_000).prop_map(Some)],
        number(-1.0, 2000.0),
        prop::array::uniform2(-3.0..3.0f64),
        0.1..4.0f64,
    );
    let mut runner = TestRunner::new(Config {
        cases: 150,
        ..Config::default()
    });
    runner
        .run(
            &strategy,
            |(law, mode, limit, rate, delay, enc, filt, target, t_end)| {
                let v = json!({"mode": mode, "controller": law, "target": target, "tEnd": t_end,
                "samples": 101, "torqueLimit": limit, "controlRate": rate, "delay": delay,
                "encoder": enc, "velocityFilterHz": filt});
                let broken = broken_real_time_fields(limit, rate, delay, enc, filt, t_end);
                match (sepa::run_json(v), broken.is_empty()) {
                    (Ok(sepa::Output::One(r)), true) => {
                        prop_assert_eq!(r.t.len(), 101);
                        for series in r.q.iter().chain(&r.qdot).chain(&r.u) {
                            prop_assert!(series.iter().all(|x| x.is_finite()));
                        }
                        if let Some(l) = limit {
                            for (m, tau) in r.motors.as_array().into_iter().enumerate() {
                                prop_assert!(tau.iter().all(|t| t.abs() <= l[m]), "motor {}", m);
                            }
                        }
                    }
                    (Ok(_), true) => prop_assert!(false, "one scenario, one result"),
                    (Ok(_), false) => {
                        prop_assert!(false, "{:?} broken, but the run was accepted", broken)
                    }
                    (Err(e), false) => {
                        let text = e.to_string();
                        let named = broken
                            .iter()
                            .any(|f| text.starts_with(&format!("{f} must ")));
                        prop_assert!(named, "{:?} broken, refused as: {}", broken, text);
                    }
                    // A valid scenario may still fail numerically (a long delay can make the
                    // loop unstable until the step cap ends it), saying when: never refused.
                    (Err(sepa::Error::Numerical { source, .. }), true) => {
                        let t = time_reached(&source);
                        prop_assert!((0.0..=t_end).contains(&t), "{}", source);
                    }
                    (Err(sepa::Error::NonFinite { t, .. }), true) => {
                        prop_assert!((0.0..=t_end).contains(&t));
                    }
                    (Err(e), true) => prop_assert!(false, "a valid scenario was refused: {}", e),
                }
                Ok(())
            },
        )
        .unwrap();
}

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
