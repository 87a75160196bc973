//! The inputs of SPEC §11: references, disturbance pulses, a load; the segments between their
//! jumps, the events, and what a step without them keeps.
#![allow(clippy::needless_range_loop)] // joints are indexed as in the paper: i = 0, 1

use sepa::controller::Law;
use sepa::integrator::IntegrationError;
use sepa::robot::Mode;
use sepa::scenario::{Disturbance, Reference};
use sepa::segments::Jump;
use sepa::{simulate, Scenario};

fn base(mode: Mode, law: Law) -> Scenario {
    Scenario {
        controller: law,
        ..Scenario::new(mode, [1.0, 0.5])
    }
}

fn double_pulse(mut s: Scenario, width: f64, gap: f64) -> Scenario {
    s.reference = Reference::DoublePulse { width, gap };
    s
}

#[test]
fn a_step_written_out_computes_what_the_default_does() {
    // `reference: step`, no disturbances and a zero load are the defaults: the same path, the
    // same bits (tests/bit_identity.rs pins that path's results).
    let v = serde_json::json!({"mode": "serial", "target": [1, 0.5], "reference": {"kind": "step"},
        "disturbances": [], "load": [0, 0]});
    let explicit = sepa::run_json(v).unwrap();
    let plain = sepa::run_json(serde_json::json!({"mode": "serial", "target": [1, 0.5]})).unwrap();
    assert_eq!(explicit, plain);
    let sepa::Output::One(r) = plain else {
        panic!()
    };
    assert!(r.events.is_empty());
}

#[test]
fn the_double_pulse_switches_q_d_at_its_edges_and_reports_each_jump() {
    let s = double_pulse(base(Mode::Parallel, Law::Npd), 2.0, 1.0);
    let r = simulate(&s).unwrap();
    // q_d = target on [0, 2) and [3, 5), q0 elsewhere: e = q_d − q at each sample.
    for (j, &t) in r.t.iter().enumerate() {
        let on = t < 2.0 || (3.0..5.0).contains(&t);
        let q_d = if on { s.target } else { s.q0 };
        for i in 0..2 {
            assert_eq!(r.e[i][j], q_d[i] - r.q[i][j], "t = {t}");
        }
    }
    let times: Vec<f64> = r.events.iter().map(|e| e.t).collect();
    assert_eq!(times, vec![2.0, 3.0, 5.0]);
    assert!(r.events.iter().all(|e| e.what == vec![Jump::Reference]));
    // The peak |e| after each edge is at least the error the jump made (|Δq_d| less how far
    // the joint had got), and after the last edge the joint returns to q0 within 2 % of the
    // step: a recovery time is reported, shorter than the 5 s left.
    let last = r.events.last().unwrap();
    for i in 0..2 {
        let j = r.t.iter().position(|&t| t >= 5.0).unwrap();
        assert!(last.peak_error[i] >= r.e[i][j].abs());
        let rec = last.recovery_time[i].expect("recovered by tEnd");
        assert!(rec > 0.5 && rec < 5.0, "{rec}");
        // From there on |e| stays within the band, and just before it did not.
        let band = 0.02 * (s.target[i] - s.q0[i]).abs();
        let k = r.t.iter().position(|&t| t >= 5.0 + rec - 1e-12).unwrap();
        assert!(r.e[i][k..].iter().all(|e| e.abs() <= band));
        assert!(r.e[i][k - 1].abs() > band);
    }
    // Step metrics are those of the first target, on [0, 2).
    let m = r.metrics[0].unwrap();
    assert!(m.peak_time < 2.0);
}

#[test]
fn the_response_converges_with_rtol_across_reference_jumps_and_pulses() {
    let mut s = double_pulse(base(Mode::Serial, Law::Npd), 1.3, 0.7);
    s.disturbances = vec![Disturbance {
        t: 6.05,
        duration: 0.4,
        torque: [3.0, -2.0],
    }];
    let at = |rtol: f64| {
        let mut s = s.clone();
        s.rtol = rtol;
        s.atol = rtol * 1e-2;
        simulate(&s).unwrap()
    };
    let reference = at(1e-12);
    let errors: Vec<f64> = [1e-5, 1e-6, 1e-7, 1e-8]
        .iter()
        .map(|&r| {
            let run = at(r);
            (0..2)
                .flat_map(|i| {
                    run.q[i]
                        .iter()
                        .zip(&reference.q[i])
                        .map(|(a, b)| (a - b).abs())
                })
                .fold(0.0, f64::max)
        })
        .collect();
    for p in errors.windows(2) {
        assert!(p[1] < p[0] / 4.0, "{errors:?}");
    }
    assert!(errors[3] < 1e-6, "{errors:?}");
}

#[test]
fn v_changes_by_the_work_of_the_pulse_less_the_damping() {
    // For NPD and PD with a constant q_d, V̇ = q̇ᵀd − q̇ᵀΩKv q̇ (Ω = 1 for PD; B = 0). The pulse
    // d is constant on [2, 2.5), both grid points (Δt = 1 ms), so its work is exactly
    // dᵀ(q(2.5) − q(2)) on the samples; the damping ∫ q̇ᵀΩKv q̇ dt is a trapezoid sum whose
    // error is ≤ T·Δt²/12·max|D''| ≈ 10·1e-6/12·50 ≈ 4e-5 J (D'' measured below 50 J/s² on these
    // runs); the integration adds ~1e-8. So the bookkeeping must close to 1e-4 J.
    for law in [Law::Npd, Law::Pd] {
        let mut s = base(Mode::Redundant, law);
        s.samples = 10_001;
        s.rtol = 1e-10;
        s.atol = 1e-12;
        let d = [4.0, -3.0];
        s.disturbances = vec![Disturbance {
            t: 2.0,
            duration: 0.5,
            torque: d,
        }];
        let r = simulate(&s).unwrap();
        let (j0, j1) = (2000, 2500);
        assert_eq!((r.t[j0], r.t[j1]), (2.0, 2.5));
        let work = d[0] * (r.q[0][j1] - r.q[0][j0]) + d[1] * (r.q[1][j1] - r.q[1][j0]);
        let power = |j: usize| {
            (0..2)
                .map(|i| {
                    r.omega[i][j] * s.params[sepa::controller::KV][i] * r.qdot[i][j] * r.qdot[i][j]
                })
                .sum::<f64>()
        };
        let damping: f64 = (1..r.t.len())
            .map(|j| 0.5 * (power(j) + power(j - 1)) * (r.t[j] - r.t[j - 1]))
            .sum();
        let dv = r.lyapunov.last().unwrap() - r.lyapunov[0];
        assert!(work.abs() > 0.1, "the pulse does work: {work}");
        assert!(
            (dv - (work - damping)).abs() < 1e-4,
            "{law:?}: ΔV {dv}, work {work}, damping {damping}"
        );
        // Two events, at the pulse's edges.
        let times: Vec<f64> = r.events.iter().map(|e| e.t).collect();
        assert_eq!(times, vec![2.0, 2.5]);
        assert!(r.events.iter().all(|e| e.what == vec![Jump::Disturbance]));
    }
}

#[test]
fn lewis_with_beta_2_5_grows_without_bound_under_a_double_pulse_and_npd_stays_bounded() {
    // ℓ = 2 − 2.5(1 − e^(−|e|/e0)) < 0 for |e| > e0·ln 5: negative damping at large error.
    // Decided outcome: Lewis's V grows exponentially once the pulses have pushed |e| past that
    // (more than doubling every second from 4 s on, a millionfold by 10 s), and over 20 s the
    // motion outgrows every step the integrator can take: the run ends at the step cap, after
    // the pulses and before its end. NPD's V at the end is ≤ its start (V̇ ≤ 0 on each segment,
    // the jumps aside, and it ends at rest).
    let pulse = |law: Law, t_end: f64| {
        let mut s = double_pulse(base(Mode::Parallel, law), 1.0, 0.5);
        s.t_end = t_end;
        s.samples = 100 * t_end as usize + 1;
        s.params[sepa::controller::lewis::BETA] = [2.5; 2];
        s
    };
    let npd = simulate(&pulse(Law::Npd, 20.0)).unwrap();
    let v0 = npd.lyapunov[0];
    assert!(*npd.lyapunov.last().unwrap() < 1e-3 * v0);
    let e_end = npd
        .e
        .iter()
        .map(|e| e.last().unwrap().abs())
        .fold(0.0, f64::max);
    assert!(e_end < 1e-3, "NPD at rest on q0: {e_end}");
    let lewis = simulate(&pulse(Law::Lewis, 10.0)).unwrap();
    let v = |t: usize| lewis.lyapunov[100 * t];
    assert_eq!(v(0), v0);
    for t in 4..10 {
        assert!(
            v(t + 1) > 2.0 * v(t),
            "Lewis V at {t} s {}, at {} s {}",
            v(t),
            t + 1,
            v(t + 1)
        );
    }
    assert!(v(10) > 1e6 * v0, "Lewis V: {v0} → {}", v(10));
    match simulate(&pulse(Law::Lewis, 20.0)) {
        Err(sepa::Error::Numerical {
            source: IntegrationError::TooManySteps { t, .. },
            ..
        }) => assert!((10.0..20.0).contains(&t), "the step cap at t = {t} s"),
        Ok(_) => panic!("Lewis over 20 s must end at the step cap, and it completed"),
        Err(e) => panic!("Lewis over 20 s must end at the step cap, got {e}"),
    }
}

#[test]
fn segments_cut_at_every_jump_inside_the_run() {
    let mut s = double_pulse(base(Mode::Parallel, Law::Pd), 1.0, 0.0);
    s.disturbances = vec![
        Disturbance {
            t: 2.0,
            duration: 1.0,
            torque: [1.0, 0.0],
        },
        Disturbance {
            t: 3.0,
            duration: 20.0,
            torque: [0.0, 1.0],
        },
        Disturbance {
            t: 0.0,
            duration: 0.5,
            torque: [1.0, 1.0],
        },
    ];
    let cuts: Vec<(f64, Vec<Jump>)> = sepa::segments::segments(&s)
        .into_iter()
        .map(|seg| (seg.start, seg.what))
        .collect();
    // No gap: one pulse of 2 s (jump at 2). Pulses at 2–3, 3–23 (past tEnd), 0–0.5.
    assert_eq!(
        cuts,
        vec![
            (0.0, vec![]),
            (0.5, vec![Jump::Disturbance]),
            (2.0, vec![Jump::Reference, Jump::Disturbance]),
            (3.0, vec![Jump::Disturbance]),
        ]
    );
}
