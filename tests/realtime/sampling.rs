//! The sampled law: the zero-order hold, the delay, the encoder and the velocity filter.

use crate::plant::{rk4_held, rk4_held_from};
use crate::scenarios::{base, q_distance};
use sepa::controller::Law;
use sepa::realtime::{self, VelocityEstimator};
use sepa::robot::Mode;
use sepa::{simulate, Scenario};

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
    assert_eq!([r.motors[0][0], r.motors[1][0], r.motors[2][0]], tau);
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
            assert_eq!((r.motors[0][k], r.motors[1][k]), (0.0, 0.0), "k {k}");
        }
        for k in 0..100 - d {
            for (i, tau) in [&r.motors[0], &r.motors[1]].into_iter().enumerate() {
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
        torque_limit: Some(limit.to_vec()),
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
        let got = [r.motors[0][k], r.motors[1][k], r.motors[2][k]];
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
    assert!(sat[0] > 0.0 && sat[2] > 0.0, "{sat:?}");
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
                torque_limit: Some(vec![limit; 3]),
                samples: 10 * 500 * PER_PERIOD + 1,
                ..base(mode, law)
            };
            assert_eq!(s.t_end, 10.0);
            let r = simulate(&s).unwrap();
            let what = format!("{law:?} {mode:?}");
            let motors = r.motors.values();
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
                sat.values().iter().fold(0.0_f64, |a, &b| a.max(b)) > 0.0,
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
