//! The paper's claim on the SPEC §4 default experiment: with the same Kp and Kv, the nonlinear
//! PD of eq. 4 steps without the overshoot of the fixed PD of eq. 2, in every mode.
//!
//! `cargo test --test paper_claim -- --nocapture` prints the overshoot table.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::controller::Law;
use sepa::metrics::SETTLING_BAND;
use sepa::robot::Mode;
use sepa::{Experiment, Scenario};

/// (mode, law, step, [overshoot % of joint 1, joint 2]) for every run of the default experiment.
fn overshoot_table() -> Vec<(Mode, Law, f64, [f64; 2])> {
    let mut rows = Vec::new();
    for mode in Mode::ALL {
        let result = Experiment::playground_default(mode).run().unwrap();
        for run in result.runs {
            let os = run.result.metrics.map(|m| {
                m.expect("every default step moves both joints")
                    .overshoot_pct
            });
            rows.push((mode, run.law, run.step, os));
        }
    }
    rows
}

fn worst(rows: &[(Mode, Law, f64, [f64; 2])], mode: Mode, law: Law) -> f64 {
    rows.iter()
        .filter(|r| r.0 == mode && r.1 == law)
        .flat_map(|r| r.3)
        .fold(0.0, f64::max)
}

/// Why these bounds. PD with the paper's gains at q0 = (0, π/2), where M is diagonal, is per
/// joint m s² + Kv s + Kp with ζ = Kv/(2√(Kp m)) from 0.42 (m = 3.156) to 0.70 (m = 1.164):
/// 5–23 % overshoot for small steps (checked against the closed form below), reduced or
/// increased by the coupling for large ones. NPD adds damping Ω·Kv exactly when a joint moves faster than λ
/// times its error (past the switching line), so a joint approaches its target no faster than
/// ė = −λe and cannot cross it; only the coupling torque from the other joint, c·cos d·q̈ and
/// c·sin d·q̇², can push it over, and that is second order. Hence NPD's worst overshoot must be
/// (a) far below PD's — a fifth, by a wide margin — and (b) inside the 2 % settling band of
/// SPEC §5, so the overshoot never costs settling time.
#[test]
fn npd_removes_the_overshoot_of_pd_in_every_mode() {
    let rows = overshoot_table();
    println!("| mode | controller | step (rad) | overshoot joint 1 (%) | overshoot joint 2 (%) |");
    println!("|---|---|---|---|---|");
    for (mode, law, step, os) in &rows {
        println!(
            "| {} | {} | {step} | {:.2} | {:.2} |",
            mode.name(),
            law.name(),
            os[0],
            os[1]
        );
    }
    assert_eq!(rows.len(), 3 * 2 * 5, "3 modes × 2 laws × 5 steps");
    for mode in Mode::ALL {
        let (pd, npd) = (worst(&rows, mode, Law::Pd), worst(&rows, mode, Law::Npd));
        println!("{}: worst PD {pd:.2} %, worst NPD {npd:.2} %", mode.name());
        assert!(
            pd > 5.0,
            "{mode:?}: PD with ζ ≤ 0.7 must overshoot, got {pd} %"
        );
        assert!(npd < pd / 5.0, "{mode:?}: NPD {npd} % vs PD {pd} %");
        assert!(
            npd < 100.0 * SETTLING_BAND,
            "{mode:?}: NPD overshoot {npd} % leaves the settling band"
        );
    }
}

/// The other half of the claim: the NPD responses still get there. Every default step settles
/// (2 % band) early in the 10 s run under both laws — by 6 s, so the band holds for the last
/// 40 % of the run and not just at its last samples —, stays settled when the run goes on to
/// 20 s (the same settling time, within one 10 ms sample), and NPD is not slower to settle than
/// PD by more than 2.5 s at any step and joint (its extra damping acts only past the switching
/// line; near the target, at Ω = 2, it is a PD with twice the Kv).
#[test]
fn both_laws_settle_every_default_step() {
    for mode in Mode::ALL {
        let experiment = Experiment::playground_default(mode);
        let result = experiment.run().unwrap();
        let t_end = experiment.study.base.t_end;
        let mut longer = experiment.clone();
        longer.study.base.t_end = 2.0 * t_end;
        longer.study.base.samples = 2 * (experiment.study.base.samples - 1) + 1;
        let long = longer.run().unwrap();
        let settled = |run: &sepa::experiment::Run, i: usize| {
            let m = run.result.metrics[i].unwrap();
            assert!(m.rise_time.is_some());
            m.settling_time.unwrap_or_else(|| {
                panic!(
                    "{mode:?} {:?} step {} joint {}: not settled",
                    run.law,
                    run.step,
                    i + 1
                )
            })
        };
        for (run, run_long) in result.runs.iter().zip(&long.runs) {
            for i in 0..2 {
                let what = format!("{mode:?} {:?} step {} joint {}", run.law, run.step, i + 1);
                let t = settled(run, i);
                assert!(t <= 0.6 * t_end, "{what}: settled at {t} s");
                let t_long = settled(run_long, i);
                assert!(
                    (t_long - t).abs() <= 0.0100001,
                    "{what}: {t} s, over 20 s {t_long} s"
                );
            }
        }
        for npd in result.runs.iter().filter(|r| r.law == Law::Npd) {
            let pd = result
                .runs
                .iter()
                .find(|r| r.law == Law::Pd && r.step == npd.step)
                .unwrap();
            for i in 0..2 {
                let (tn, tp) = (settled(npd, i), settled(pd, i));
                assert!(
                    tn <= tp + 2.5,
                    "{mode:?} step {} joint {}: NPD {tn} s, PD {tp} s",
                    npd.step,
                    i + 1
                );
            }
        }
    }
}

/// For a tiny step the coupling vanishes (d moves by 2·step, cos d ≈ 0 at q0) and the Coriolis
/// forces are quadratic in q̇, so PD must reproduce the closed-form overshoot of the linear
/// joint m s² + Kv s + Kp: 100·exp(−πζ/√(1 − ζ²)), ζ = Kv/(2√(Kp m)), with m = a for joint 1
/// and b for joint 2 (M is diagonal at q0). This ties the metric and the model to physics
/// independently of the paper's numbers.
#[test]
fn pd_overshoot_at_a_tiny_step_is_the_linear_closed_form() {
    let step = 1e-3;
    for mode in Mode::ALL {
        let base = Scenario {
            controller: Law::Pd,
            rtol: 1e-10,
            atol: 1e-15,
            samples: 4001,
            ..Scenario::new(mode, [0.0, 0.0])
        };
        let s = Scenario {
            target: [base.q0[0] + step, base.q0[1] - step],
            ..base
        };
        let r = sepa::simulate(&s).unwrap();
        let (a, b) = mode.inertias();
        for (i, m) in [a, b].into_iter().enumerate() {
            let zeta = s.params[sepa::controller::KV][i]
                / (2.0 * (s.params[sepa::controller::KP][i] * m).sqrt());
            let expected =
                100.0 * (-std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt()).exp();
            let got = r.metrics[i].unwrap().overshoot_pct;
            println!(
                "{mode:?} joint {}: PD overshoot {got:.4} % vs linear {expected:.4} %",
                i + 1
            );
            assert!(
                (got - expected).abs() < 0.05,
                "{mode:?} joint {}: {got} % vs {expected} %",
                i + 1
            );
        }
    }
}
