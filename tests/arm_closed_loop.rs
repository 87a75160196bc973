//! The two-link arm under the laws (SPEC §17): with exact gravity compensation, V = ½ q̇ᵀ M q̇ +
//! ½ eᵀ Kp e never increases (the paper's §4 argument, as tests/stability.rs checks it for the
//! SEPA); the trajectories converge as the tolerance shrinks and agree with an independent
//! solution written from SPEC §17; and every law and condition runs on it.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};
use sepa::controller::Law;
use sepa::robot::Mode;
use sepa::Scenario;
use std::f64::consts::FRAC_PI_2;

fn scenario_strategy() -> impl Strategy<Value = Scenario> {
    let log_pair = |lo: f64, hi: f64| {
        [lo.ln()..hi.ln(), lo.ln()..hi.ln()].prop_map(|[a, b]: [f64; 2]| [a.exp(), b.exp()])
    };
    let pair = |lo: f64, hi: f64| [lo..hi, lo..hi];
    let pi = std::f64::consts::PI;
    (
        prop::sample::select(vec![Law::Pd, Law::Npd]),
        log_pair(1.0, 60.0),
        log_pair(0.5, 20.0),
        log_pair(0.2, 10.0),
        log_pair(0.1, 10.0),
        pair(-pi, pi),
        pair(-pi, pi),
        pair(-4.0, 4.0),
        (
            0.2f64..3.0,
            0.2f64..3.0,
            0.3f64..1.5,
            0.3f64..1.5,
            0.0f64..25.0,
        ),
    )
        .prop_map(
            |(law, kp, kv, lambda, k, q0, target, qdot0, (m1, m2, l1, l2, g))| Scenario {
                controller: law,
                params: sepa::controller::Params::DEFAULT
                    .with(sepa::controller::KP, kp)
                    .with(sepa::controller::KV, kv)
                    .with(sepa::controller::npd::LAMBDA, lambda)
                    .with(sepa::controller::npd::K, k),
                q0,
                qdot0,
                samples: 401,
                t_end: 15.0,
                rtol: 1e-8,
                atol: 1e-10,
                robot: sepa::robot::RobotFields {
                    masses: Some([m1, m2]),
                    lengths: Some([l1, l2]),
                    com: Some([0.5 * l1, 0.4 * l2]),
                    inertias: Some([m1 * l1 * l1 / 12.0, m2 * l2 * l2 / 12.0]),
                    gravity: Some(g),
                    ..Default::default()
                },
                ..Scenario::new(Mode::Arm, target)
            },
        )
}

/// V never rises by more than 1e-6·V(0) between samples (the tolerance of tests/stability.rs,
/// argued there), over random arms, gains, starts and gravities, with the law's u + G(q).
#[test]
fn with_exact_compensation_lyapunov_never_increases() {
    let mut runner = TestRunner::new(Config {
        cases: 64,
        max_shrink_iters: 50,
        failure_persistence: None,
        ..Config::default()
    });
    let mut worst = 0.0_f64;
    let outcome = runner.run(&scenario_strategy(), |s| {
        let r = sepa::simulate(&s).map_err(|e| TestCaseError::fail(format!("{e}")))?;
        let v = &r.lyapunov;
        let tol = 1e-6 * v[0] + 1e-15;
        for j in 1..v.len() {
            prop_assert!(
                v[j] <= v[j - 1] + tol,
                "V rose by {:e} (V(0) = {:e}) at t = {}",
                v[j] - v[j - 1],
                v[0],
                r.t[j]
            );
        }
        Ok(())
    });
    if let Err(e) = outcome {
        panic!("{e}");
    }
    // And without compensation V is not a Lyapunov function: gravity does work on the arm.
    let s = Scenario {
        controller: Law::Pd,
        gravity_compensation: Some(false),
        q0: [0.0, 0.5],
        ..Scenario::new(Mode::Arm, [0.0, 0.5])
    };
    let r = sepa::simulate(&s).unwrap();
    for v in &r.lyapunov {
        worst = worst.max(v - r.lyapunov[0]);
    }
    assert!(
        r.lyapunov[0] == 0.0 && worst > 1.0,
        "the arm at rest on target falls from V = 0: V rises by {worst} J"
    );
}

fn default_step(law: Law, compensate: bool) -> Scenario {
    let q0 = [0.0, FRAC_PI_2];
    Scenario {
        controller: law,
        gravity_compensation: Some(compensate),
        ..Scenario::new(Mode::Arm, [q0[0] + 1.0, q0[1] - 1.0])
    }
}

#[test]
fn halving_the_tolerance_twice_changes_the_angles_by_less_than_1e_8_rad() {
    for law in Law::ALL {
        for compensate in [true, false] {
            let base = default_step(law, compensate);
            let at = |rtol: f64, atol: f64| {
                sepa::simulate(&Scenario {
                    rtol,
                    atol,
                    ..base.clone()
                })
                .unwrap()
            };
            let (coarse, fine) = (at(1e-10, 1e-12), at(1e-12, 1e-14));
            let d = (0..2)
                .flat_map(|i| {
                    coarse.q[i]
                        .iter()
                        .zip(&fine.q[i])
                        .map(|(a, b)| (a - b).abs())
                })
                .fold(0.0, f64::max);
            println!("arm self-convergence {law:?} compensated {compensate}: {d:.2e} rad");
            assert!(d <= 1e-8, "{law:?} {compensate}: {d:e} rad");
        }
    }
}

/// The arm under PD or NPD written out again from SPEC §17 and §2 (p1, p2, p3 from the masses,
/// lengths, centres and inertias; M, h, G; Ω), integrated by classical RK4 at h and h/2 and
/// Richardson-extrapolated, as tests/convergence.rs does for the SEPA.
fn reference_rhs(x: [f64; 4], target: [f64; 2], npd: bool, compensate: bool) -> [f64; 4] {
    let (m1, m2, l1, lc1, lc2, i1, i2, g) = (1.0, 1.0, 1.0, 0.5, 0.5, 1.0 / 12.0, 1.0 / 12.0, 9.81);
    let p1 = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2) + i1 + i2;
    let p2 = m2 * lc2 * lc2 + i2;
    let p3 = m2 * l1 * lc2;
    let (q1, q2, v1, v2) = (x[0], x[1], x[2], x[3]);
    let (c2, s2) = (q2.cos(), q2.sin());
    let m11 = p1 + 2.0 * p3 * c2;
    let m12 = p2 + p3 * c2;
    let m22 = p2;
    let h1 = -p3 * s2 * (2.0 * v1 * v2 + v2 * v2);
    let h2 = p3 * s2 * v1 * v1;
    let gr2 = m2 * lc2 * g * (q1 + q2).cos();
    let gr1 = (m1 * lc1 + m2 * l1) * g * q1.cos() + gr2;
    let (kp, kv, lambda, k) = (9.0, 4.5, 2.0, 2.0);
    let law = |e: f64, v: f64| {
        let omega = if npd {
            1.0 + (-k * (lambda * e.abs() - v.abs())).exp()
        } else {
            1.0
        };
        kp * e - omega * kv * v
    };
    let (mut u1, mut u2) = (law(target[0] - q1, v1), law(target[1] - q2, v2));
    if compensate {
        u1 += gr1;
        u2 += gr2;
    }
    let (r1, r2) = (u1 - h1 - gr1, u2 - h2 - gr2);
    let det = m11 * m22 - m12 * m12;
    [
        v1,
        v2,
        (m22 * r1 - m12 * r2) / det,
        (m11 * r2 - m12 * r1) / det,
    ]
}

fn rk4(x0: [f64; 4], target: [f64; 2], npd: bool, compensate: bool, steps: usize) -> Vec<[f64; 4]> {
    let (dt, samples) = (0.01, 1001);
    let h = dt / steps as f64;
    let f = |x: [f64; 4]| reference_rhs(x, target, npd, compensate);
    let add = |x: [f64; 4], k: [f64; 4], s: f64| [0, 1, 2, 3].map(|i| x[i] + s * k[i]);
    let mut x = x0;
    let mut out = vec![x];
    for _ in 1..samples {
        for _ in 0..steps {
            let k1 = f(x);
            let k2 = f(add(x, k1, 0.5 * h));
            let k3 = f(add(x, k2, 0.5 * h));
            let k4 = f(add(x, k3, h));
            x = [0, 1, 2, 3].map(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        }
        out.push(x);
    }
    out
}

#[test]
fn agrees_with_an_independent_rk4_richardson_solution_to_1e_8_rad() {
    for law in [Law::Pd, Law::Npd] {
        for compensate in [true, false] {
            let s = Scenario {
                rtol: 1e-10,
                atol: 1e-12,
                ..default_step(law, compensate)
            };
            let r = sepa::simulate(&s).unwrap();
            let x0 = [s.q0[0], s.q0[1], 0.0, 0.0];
            let npd = law == Law::Npd;
            let coarse = rk4(x0, s.target, npd, compensate, 20);
            let fine = rk4(x0, s.target, npd, compensate, 40);
            let (mut diff, mut correction) = (0.0_f64, 0.0_f64);
            for j in 0..r.t.len() {
                for i in 0..2 {
                    let rich = (16.0 * fine[j][i] - coarse[j][i]) / 15.0;
                    correction = correction.max((rich - fine[j][i]).abs());
                    diff = diff.max((r.q[i][j] - rich).abs());
                }
            }
            println!(
                "arm reference {law:?} compensated {compensate}: {diff:.2e} rad \
                 (correction {correction:.1e})"
            );
            assert!(correction <= 1e-9, "reference not converged");
            assert!(diff <= 1e-8, "{law:?} {compensate}: {diff:e} rad");
        }
    }
}

/// Every law, reference, disturbance, load and real-time condition runs on the arm, and each
/// reaches the run: the result differs from the plain step's.
#[test]
fn every_law_and_condition_runs_on_the_arm() {
    use serde_json::json;
    let plain = json!({"mode": "arm", "target": [1.0, 0.5], "samples": 201});
    let with = |extra: serde_json::Value| {
        let mut v = plain.clone();
        for (k, x) in extra.as_object().unwrap() {
            v[k] = x.clone();
        }
        sepa::run_json(v).unwrap()
    };
    let base = serde_json::to_string(&with(json!({}))).unwrap();
    let conditions = [
        json!({"controller": "pd"}),
        json!({"controller": "pid"}),
        json!({"controller": "seraji"}),
        json!({"controller": "armstrong"}),
        json!({"controller": "lewis"}),
        json!({"reference": {"kind": "doublePulse", "width": 1, "gap": 0.5}}),
        json!({"disturbances": [{"t": 2, "duration": 0.2, "torque": [5, -3]}]}),
        json!({"load": [2, 1]}),
        json!({"torqueLimit": [8, 4]}),
        json!({"controlRate": 200, "delay": 1}),
        json!({"controlRate": 500, "encoder": 4096, "velocityFilterHz": 50}),
        json!({"gravityCompensation": false}),
        json!({"friction": [0.5, 0.2]}),
        json!({"robot": {"masses": [2, 0.5], "gravity": 1.62}}),
    ];
    for c in conditions {
        let out = serde_json::to_string(&with(c.clone())).unwrap();
        assert_ne!(out, base, "{c} changed nothing");
        let r: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert!(r["motors"]["shoulder"].is_array() && r["motors"].get("A").is_none());
    }
    // A limit clips each motor at its own value.
    let limited = with(json!({"torqueLimit": [8, 4], "controller": "pid"}));
    let sepa::Output::One(r) = limited else {
        unreachable!()
    };
    assert!(r.motors[0].iter().all(|t| t.abs() <= 8.0));
    assert!(r.motors[1].iter().all(|t| t.abs() <= 4.0));
    assert!(r.torque.saturated.unwrap()[0] > 0.0);
}
