//! The linkage inferred from eq. 9 (SPEC §9, `sepa::linkage`): poses against hand-computed
//! ones in every mode, constant link lengths along whole simulated runs, the singularity measure
//! against det J by finite differences, crossings and path crossings on constructed
//! trajectories, inverse kinematics round trips, and the result fields `endEffector` and
//! `singularity`. `cargo test --test linkage -- --nocapture` also prints which default-experiment
//! runs cross a flat configuration (the table of docs/linkage.md).
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::controller::Law;
use sepa::experiment::Experiment;
use sepa::linkage::{self, Singularity, LINK, REACH_MARGIN};
use sepa::robot::Mode;
use sepa::Scenario;
use std::f64::consts::{FRAC_PI_2, PI};

fn close(a: [f64; 2], b: [f64; 2], tol: f64) -> bool {
    (a[0] - b[0]).abs() <= tol && (a[1] - b[1]).abs() <= tol
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

#[test]
fn poses_match_hand_computed_ones_in_every_mode() {
    // q = (0, π/2): link AC along x, BD (or CP in serial) along y.
    let p = linkage::pose(Mode::Parallel, [0.0, FRAC_PI_2]);
    assert_eq!((p.a, p.b, p.c), ([0.0; 2], [0.0; 2], [1.0, 0.0]));
    assert!(close(p.d, [0.0, 1.0], 1e-16) && close(p.p, [1.0, 1.0], 1e-16));
    assert_eq!(linkage::pose(Mode::Redundant, [0.0, FRAC_PI_2]), p);
    let s = linkage::pose(Mode::Serial, [0.0, FRAC_PI_2]);
    assert_eq!((s.c, s.d), ([1.0, 0.0], [1.0, 0.0]), "serial: D is C");
    assert!(close(s.p, [1.0, 1.0], 1e-16));
    // q = (π/2, π): C = (0, 1), D = (−1, 0), P = (−1, 1).
    let p = linkage::pose(Mode::Parallel, [FRAC_PI_2, PI]);
    assert!(close(p.c, [0.0, 1.0], 1e-15) && close(p.d, [-1.0, 0.0], 1e-15));
    assert!(close(p.p, [-1.0, 1.0], 1e-15));
    for mode in Mode::ALL {
        for q1 in [-2.0, 0.0, 0.3, 2.5] {
            // d = 0: stretched, P at 2ℓ along q1; d = π: folded, P at the base.
            let stretched = linkage::pose(mode, [q1, q1]).p;
            assert!((dist(stretched, [0.0; 2]) - 2.0 * LINK).abs() < 1e-15);
            assert!(close(stretched, [2.0 * q1.cos(), 2.0 * q1.sin()], 1e-15));
            assert!(dist(linkage::pose(mode, [q1, q1 + PI]).p, [0.0; 2]) < 1e-15);
            assert!(dist(linkage::pose(mode, [q1, q1 - PI]).p, [0.0; 2]) < 1e-15);
        }
    }
}

#[test]
fn links_keep_their_length_along_whole_runs_and_p_is_the_result_field() {
    for mode in Mode::ALL {
        let result = Experiment::playground_default(mode).run().unwrap();
        for run in &result.runs {
            let r = &run.result;
            assert_eq!(r.end_effector.x.len(), r.t.len());
            assert_eq!(r.end_effector.y.len(), r.t.len());
            for j in 0..r.t.len() {
                let q = [r.q[0][j], r.q[1][j]];
                let pose = linkage::pose(mode, q);
                for (name, a, b) in [
                    ("AC", pose.a, pose.c),
                    ("BD", pose.b, pose.d),
                    ("CP", pose.c, pose.p),
                    ("DP", pose.d, pose.p),
                ] {
                    let l = dist(a, b);
                    assert!((l - LINK).abs() < 1e-14, "{mode:?} |{name}| = {l}");
                }
                // The result field is P(q) at every sample, bit for bit.
                assert_eq!([r.end_effector.x[j], r.end_effector.y[j]], pose.p);
            }
        }
    }
}

#[test]
fn the_measure_is_det_j_by_finite_differences() {
    let h = 1e-6;
    for q1 in [-3.0, -1.2, 0.0, 0.4, 2.9] {
        for q2 in [-2.5, -0.1, 0.0, 1.0, 1.57, 3.1, 6.0] {
            let q = [q1, q2];
            let dp = |i: usize| {
                let (mut a, mut b) = (q, q);
                a[i] += h;
                b[i] -= h;
                let (pa, pb) = (linkage::end_effector(a), linkage::end_effector(b));
                [(pa[0] - pb[0]) / (2.0 * h), (pa[1] - pb[1]) / (2.0 * h)]
            };
            let (j1, j2) = (dp(0), dp(1));
            let det = j1[0] * j2[1] - j2[0] * j1[1];
            let want = det / (LINK * LINK);
            assert!((linkage::det_j(q) - want).abs() < 1e-9, "q = {q:?}");
            assert!((linkage::measure(q) - want.abs()).abs() < 1e-9);
            assert!((linkage::det_j(q) - (q2 - q1).sin()).abs() < 1e-15);
        }
    }
}

#[test]
fn crossings_count_sign_changes_of_sin_d_on_constructed_trajectories() {
    let zeros = [0.0; 6];
    // Through d = 0 and back: two.
    assert_eq!(
        linkage::crossings(&zeros, &[1.0, 0.5, -0.5, -1.0, 0.5, 1.0]),
        2
    );
    // Touching 0 exactly and leaving on the same side: none; through it: one.
    assert_eq!(linkage::crossings(&zeros[..3], &[1.0, 0.0, 1.0]), 0);
    assert_eq!(linkage::crossings(&zeros[..3], &[1.0, 0.0, -1.0]), 1);
    // Through d = π (folded) and d = 2π (stretched again).
    assert_eq!(linkage::crossings(&zeros[..2], &[3.0, 3.3]), 1);
    assert_eq!(linkage::crossings(&zeros[..3], &[3.0, 4.0, 6.5]), 2);
    // d depends on both joints: q1 passing q2 is a crossing too.
    assert_eq!(linkage::crossings(&[0.0, 0.5, 1.0], &[0.7, 0.7, 0.7]), 1);
    // A sampled straight path crosses exactly the multiples of π between its ends.
    for (d0, dt) in [
        (FRAC_PI_2, FRAC_PI_2 - 2.0),
        (0.3, 0.5),
        (-1.0, 7.0),
        (5.0, -5.0),
        (-PI, -PI - 0.1),
        (PI, PI - 0.1),
        (0.0, -4.0),
        (2.0 * PI, 0.1),
    ] {
        let n = 10_001;
        // q1 = 0, so that d = q2 is exactly d0 at the start (−PI lies above −π, PI below π).
        let q1 = vec![0.0; n];
        let q2: Vec<f64> = (0..n)
            .map(|j| d0 + (dt - d0) * j as f64 / (n - 1) as f64)
            .collect();
        assert_eq!(
            linkage::crossings(&q1, &q2),
            linkage::path_crossings(d0, dt),
            "d0 = {d0}, d_target = {dt}"
        );
    }
    // Hand-counted multiples of π strictly between the ends.
    assert_eq!(linkage::path_crossings(FRAC_PI_2, FRAC_PI_2 - 2.0), 1);
    assert_eq!(linkage::path_crossings(-1.0, 7.0), 3);
    assert_eq!(linkage::path_crossings(7.0, -1.0), 3);
    assert_eq!(linkage::path_crossings(0.0, 3.0), 0);
    assert_eq!(linkage::path_crossings(0.0, -4.0), 1);
    assert_eq!(linkage::path_crossings(0.5, 0.5), 0);
}

#[test]
fn the_summary_of_a_hand_made_run() {
    let t = [0.0, 1.0, 2.0, 3.0, 4.0];
    let q1 = [0.0; 5];
    let q2 = [1.0, 0.2, -0.1, 0.5, -0.1];
    let s = Singularity::of(&t, [&q1, &q2], [0.0, 1.0], [0.0, 0.5]);
    // s = |sin d| is least at d = −0.1, first at t = 2; three sign changes; the path from
    // d = 1 to 0.5 needs none, so all three are extra.
    assert_eq!(s.min, 0.1f64.sin());
    assert_eq!(s.t_min, 2.0);
    assert_eq!((s.crossings, s.path_crossings, s.extra()), (3, 0, 3));
    let json = serde_json::to_value(s).unwrap();
    assert_eq!(json["tMin"], 2.0);
    assert_eq!(
        json.as_object().unwrap().keys().collect::<Vec<_>>(),
        ["crossings", "min", "pathCrossings", "tMin"],
        "serde_json's map sorts the keys"
    );
}

#[test]
fn the_result_fields_follow_their_definitions() {
    for mode in Mode::ALL {
        for law in [Law::Npd, Law::Pd] {
            let scenario = Scenario {
                controller: law,
                ..Scenario::new(mode, [1.0, FRAC_PI_2 - 1.0])
            };
            let r = sepa::simulate(&scenario).unwrap();
            let s: Vec<f64> = (0..r.t.len())
                .map(|j| linkage::measure([r.q[0][j], r.q[1][j]]))
                .collect();
            let min = s.iter().copied().fold(f64::INFINITY, f64::min);
            let first = s.iter().position(|&v| v == min).unwrap();
            let got = r.singularity;
            assert_eq!((got.min, got.t_min), (min, r.t[first]));
            assert_eq!(got.crossings, linkage::crossings(&r.q[0], &r.q[1]));
            assert_eq!(got.path_crossings, 1, "d from π/2 to π/2 − 2 passes 0");
            let v = serde_json::to_value(&r).unwrap();
            assert_eq!(v["endEffector"]["x"].as_array().unwrap().len(), r.t.len());
            assert_eq!(v["singularity"]["pathCrossings"], 1);
        }
    }
}

#[test]
fn inverse_kinematics_round_trips_and_keeps_the_elbow_side() {
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..2000 {
        let (r, a) = (1.999 * next(), 2.0 * PI * next());
        let p = [r * a.cos(), r * a.sin()];
        let q_near = [8.0 * next() - 4.0, 8.0 * next() - 4.0];
        let side = linkage::det_j(q_near);
        for mode in Mode::ALL {
            let ik = linkage::inverse_kinematics(mode, p, q_near).unwrap();
            assert!(!ik.clamped);
            assert!(close(linkage::end_effector(ik.q), p, 1e-12), "{p:?}");
            assert_eq!(ik.p, linkage::end_effector(ik.q));
            assert!(
                linkage::det_j(ik.q) * side >= 0.0,
                "elbow side kept: {q_near:?} → {:?}",
                ik.q
            );
            for (q, near) in ik.q.iter().zip(q_near) {
                assert!((q - near).abs() <= PI + 1e-12, "nearest angle");
            }
        }
    }
    // The pose is its own inverse: IK(FK(q)) = q from a nearby q on the same side.
    let q = [0.4, 2.2];
    let back =
        linkage::inverse_kinematics(Mode::Serial, linkage::end_effector(q), [0.5, 2.0]).unwrap();
    assert!(close(back.q, q, 1e-12));
    // The other side from a q_near with sin d < 0: the mirror elbow, same P.
    let mirror =
        linkage::inverse_kinematics(Mode::Parallel, linkage::end_effector(q), [2.0, 0.5]).unwrap();
    assert!(close(mirror.q, [2.2, 0.4], 1e-12), "{:?}", mirror.q);
}

#[test]
fn out_of_reach_is_clamped_inside_the_boundary_and_the_base_is_folded() {
    let q_near = [0.0, 0.8];
    let ik = linkage::inverse_kinematics(Mode::Parallel, [3.0, 4.0], q_near).unwrap();
    assert!(ik.clamped);
    let reach = 2.0 * LINK - REACH_MARGIN;
    assert!((dist(ik.p, [0.0; 2]) - reach).abs() < 1e-12);
    assert!(
        close(ik.p, [0.6 * reach, 0.8 * reach], 1e-12),
        "radial clamp"
    );
    assert!(linkage::det_j(ik.q) > 0.0, "the side survives the clamp");
    let base = linkage::inverse_kinematics(Mode::Redundant, [0.0, 0.0], q_near).unwrap();
    assert_eq!(base.q[0], q_near[0]);
    assert!(((base.q[1] - base.q[0]).abs() - PI).abs() < 1e-15);
    assert!(dist(base.p, [0.0; 2]) < 1e-15 && !base.clamped);
    let err = linkage::inverse_kinematics(Mode::Serial, [f64::NAN, 0.0], q_near).unwrap_err();
    assert_eq!(err.to_string(), "p[0] must be a finite number, got NaN");
    let err =
        linkage::inverse_kinematics(Mode::Serial, [0.0, 0.0], [0.0, f64::INFINITY]).unwrap_err();
    assert_eq!(err.to_string(), "qNear[1] must be a finite number, got inf");
}

/// SPEC §4's default experiment: which runs cross a flat configuration, and whether the
/// crossing is one the path needs (pathCrossings) or extra (overshoot). Prints docs/linkage.md's
/// table with `--nocapture`, and checks each row against its definition.
#[test]
fn default_experiment_crossings_table() {
    println!("| mode | law | m (rad) | d0 → d_target (rad) | s_min | t at s_min (s) | crossings | pathCrossings | extra |");
    println!("|---|---|---:|---|---:|---:|---:|---:|---:|");
    for mode in Mode::ALL {
        let result = Experiment::playground_default(mode).run().unwrap();
        for law in [Law::Pd, Law::Npd] {
            for run in result.runs.iter().filter(|r| r.law == law) {
                let (q0, qt) = (run.scenario.q0, run.scenario.target);
                let (d0, dt) = (q0[1] - q0[0], qt[1] - qt[0]);
                let s = run.result.singularity;
                assert_eq!(s.path_crossings, linkage::path_crossings(d0, dt));
                assert_eq!(
                    s.crossings,
                    linkage::crossings(&run.result.q[0], &run.result.q[1])
                );
                // d0 = π/2 − 0 and d_target = π/2 − 2m: the path passes d = 0 once m > π/4.
                assert_eq!(s.path_crossings, usize::from(run.step > PI / 4.0));
                println!(
                    "| {} | {} | {} | {:.2} → {:.2} | {:.4} | {:.2} | {} | {} | {} |",
                    mode.name(),
                    law.name().to_uppercase(),
                    run.step,
                    d0,
                    dt,
                    s.min,
                    s.t_min,
                    s.crossings,
                    s.path_crossings,
                    s.extra()
                );
            }
        }
    }
}
