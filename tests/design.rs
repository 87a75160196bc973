//! Gain design (SPEC §13): bounds met or reported, determinism, the starting point, the effect
//! of a tighter bound, a problem with a closed-form answer, and malformed specs.

use sepa::controller::{Law, Params};
use sepa::design::{self, Design};
use sepa::robot::Mode;
use sepa::sweep::{Axis, Sweep};
use serde_json::json;
use std::f64::consts::{FRAC_PI_2, PI};

/// A small design: PD, 3 × 2 cells, a short budget.
fn small(law: Law) -> Design {
    let mut d = Design::new(Mode::Parallel, law);
    d.sweep.d0 = Axis {
        min: -PI,
        max: PI,
        count: 3,
    };
    d.sweep.steps = Axis {
        min: 0.2,
        max: 1.5,
        count: 2,
    };
    d.budget = 30;
    d
}

/// The worst values of a sweep, recomputed through the sweep's public path.
fn worst_of(sweep: &Sweep) -> (Option<f64>, f64, f64) {
    let r = sweep.run().unwrap();
    let m = &r.maps[0];
    let settle = m
        .settling_time
        .iter()
        .try_fold(0.0_f64, |a, t| t.map(|t| a.max(t)));
    let peak = m.peak_torque.iter().copied().fold(0.0, f64::max);
    (settle, m.worst_overshoot_pct(), peak)
}

#[test]
fn designed_gains_meet_the_bounds_or_the_answer_says_not() {
    let d = small(Law::Pd);
    let a = design::design(&d).unwrap();
    let gains = a.gains.clone();
    for (grid, worst, feasible) in [
        (d.sweep.clone(), a.worst, a.feasible),
        (d.verification(), a.verified, a.verified_feasible),
    ] {
        let mut sweep = grid;
        sweep.study.base.params[sepa::controller::KP] = gains.get(sepa::controller::KP).unwrap();
        sweep.study.base.params[sepa::controller::KV] = gains.get(sepa::controller::KV).unwrap();
        sweep.study.set_laws(&[Law::Pd]);
        let (settle, os, peak) = worst_of(&sweep);
        assert_eq!(
            (settle, os, peak),
            (worst.settling_time, worst.overshoot_pct, worst.peak_torque)
        );
        assert_eq!(feasible, settle.is_some() && os <= d.overshoot_pct);
    }
    assert!(a.feasible, "PD meets 0.5 % on a 3 × 2 grid: {a:?}");
    // The bounds on the gains themselves.
    let kp = gains.get(sepa::controller::KP).unwrap();
    assert!((1.0..=100.0).contains(&kp[0]) && kp[0] == kp[1]);
    assert_eq!(a.history.len(), d.budget);
    assert!(a.history.windows(2).all(|w| w[1] <= w[0]));
    assert_eq!(a.history.last().copied(), a.worst.settling_time);
}

#[test]
fn same_spec_and_seed_give_the_same_answer_bit_for_bit() {
    // A budget that outlasts the first Nelder–Mead run, so the search restarts from its best
    // point with a seeded simplex: the same seed gives the same answer, history and counts bit
    // for bit, restarts included; another seed draws other simplices and searches elsewhere.
    let spec = |seed: u64| {
        json!({"mode": "serial", "law": "pd", "budget": 120, "seed": seed,
               "d0": {"min": -1, "max": 1, "count": 2}, "steps": {"min": 0.5, "max": 1, "count": 1}})
    };
    let a = design::run_json(spec(1)).unwrap();
    let b = design::run_json(spec(1)).unwrap();
    assert!(
        a.stats.restarts >= 1,
        "no restart within the budget: {:?}",
        a.stats
    );
    assert_eq!(a.history.len(), 120);
    assert_eq!(
        serde_json::to_string(&a).unwrap(),
        serde_json::to_string(&b).unwrap()
    );
    assert_eq!(a, b);
    let c = design::run_json(spec(2)).unwrap();
    assert!(c.stats.restarts >= 1, "{:?}", c.stats);
    assert_ne!(c.history, a.history, "seed 2 searched as seed 1 did");
    assert_eq!(c, design::run_json(spec(2)).unwrap());
}

#[test]
fn a_budget_of_one_returns_the_starting_point_clipped_into_the_bounds() {
    let spec = json!({"mode": "parallel", "law": "npd", "budget": 1,
                      "free": {"kp": {"min": 20, "max": 50}, "kv": {"min": 0.1, "max": 3}, "lambda": {"min": 1, "max": 5}},
                      "d0": {"min": 0, "max": 1, "count": 2}, "steps": {"min": 0.5, "max": 1, "count": 1}});
    let a = design::run_json(spec).unwrap();
    let p = Params::DEFAULT;
    assert_eq!(a.gains.get(sepa::controller::KP), Some([20.0; 2])); // 9 clipped up to 20
    assert_eq!(a.gains.get(sepa::controller::KV), Some([3.0; 2])); // 4.5 clipped down to 3
    assert_eq!(
        a.gains.get(sepa::controller::npd::LAMBDA),
        Some(p[sepa::controller::npd::LAMBDA])
    );
    assert_eq!(
        a.gains.get(sepa::controller::npd::K),
        Some(p[sepa::controller::npd::K])
    ); // not free: the conditions' (default) value
    assert_eq!(a.history.len(), 1);
    assert_eq!(a.stats.evaluations, 1);
}

#[test]
fn a_looser_bound_started_from_the_tighter_optimum_is_never_slower() {
    // Nelder–Mead is a heuristic: two searches under different bounds follow different paths,
    // so "looser is never slower" cannot hold for two independent runs. What holds is the
    // feasibility-set argument: the tight optimum is feasible under the loose bound, so a loose
    // search that starts there (the first evaluation is the starting point) reports a worst
    // settling time no later than it.
    let tight = small(Law::Pd);
    let a = design::design(&tight).unwrap();
    assert!(a.feasible);
    let mut loose = Design {
        overshoot_pct: 5.0,
        ..tight.clone()
    };
    loose.sweep.study.base.params[sepa::controller::KP] =
        a.gains.get(sepa::controller::KP).unwrap();
    loose.sweep.study.base.params[sepa::controller::KV] =
        a.gains.get(sepa::controller::KV).unwrap();
    let b = design::design(&loose).unwrap();
    assert!(b.feasible && b.worst.overshoot_pct <= 5.0);
    assert!(b.worst.settling_time.unwrap() <= a.worst.settling_time.unwrap());
    assert_eq!(b.history[0], a.worst.settling_time.unwrap());
}

#[test]
fn pd_at_the_workspace_centre_lands_on_the_overshoot_bound_of_the_linear_closed_form() {
    // One cell at d0 = π/2 (cos d = 0: M = diag(a, b), no coupling at rest), a 0.02 rad step of
    // joint 1 only, so joint 1 is M11·q̈ + Kv·q̇ + Kp·(q − q_d) = 0 to first order. Its overshoot
    // exp(−πζ/√(1 − ζ²)) falls with ζ = Kv/(2√(Kp·M11)) and, for ζ where the overshoot is
    // below the 2 % band, the settling time grows with ζ: the fastest design with ≤ 0.5 %
    // overshoot is ζ* where the overshoot equals 0.5 %, a little under critical damping.
    let mode = Mode::Parallel;
    let (m11, _) = mode.inertias();
    let kp = 9.0;
    let bound = 0.5_f64;
    let l = -(bound / 100.0).ln();
    let zeta_star = l / (PI * PI + l * l).sqrt();
    let kv_critical = sepa::controller::critically_damped_kv(mode, [kp; 2])[0];
    assert!((kv_critical - 2.0 * (kp * m11).sqrt()).abs() < 1e-12);
    let kv_star = zeta_star * kv_critical;
    let spec = json!({"mode": "parallel", "law": "pd", "budget": 40, "direction": [1, 0],
        "free": {"kv": {"min": 0.5, "max": 20}},
        "d0": {"min": FRAC_PI_2, "max": FRAC_PI_2, "count": 1},
        "steps": {"min": 0.02, "max": 0.02, "count": 1},
        "conditions": {"kp": [kp, kp], "samples": 2001, "tEnd": 10}});
    let a = design::run_json(spec).unwrap();
    let kv = a.gains.get(sepa::controller::KV).unwrap()[0];
    assert!(a.feasible);
    // Within 5 % of ζ*·Kv_crit: the settling time is read on a 5 ms grid, so neighbouring Kv
    // give the same score; and never above critical damping.
    assert!(
        (kv / kv_star - 1.0).abs() < 0.05 && kv < kv_critical,
        "Kv = {kv}, expected ≈ {kv_star} (ζ* = {zeta_star}, critical {kv_critical})"
    );
}

#[test]
fn malformed_specs_are_refused_with_field_paths_and_never_panic() {
    let cases = [
        (json!([1, 2]), "design: expected an object"),
        (json!({"law": "npd"}), "design: missing field `mode`"),
        (
            json!({"mode": "parallel", "speed": 1}),
            "unknown field `speed`",
        ),
        (
            json!({"mode": "parallel", "budget": 0}),
            "budget must be from 1 to 2000, got 0",
        ),
        (json!({"mode": "parallel", "budget": 1.5}), "budget"),
        (
            json!({"mode": "parallel", "overshootPct": -1}),
            "overshootPct must be ≥ 0, got -1",
        ),
        (
            json!({"mode": "parallel", "peakTorque": 0}),
            "peakTorque must be > 0, got 0",
        ),
        (
            json!({"mode": "parallel", "free": {}}),
            "free must be at least one parameter",
        ),
        (
            json!({"mode": "parallel", "law": "pd", "free": {"lambda": {"min": 1, "max": 2}}}),
            "free.lambda: not a parameter of pd; expected one of kp, kv",
        ),
        (
            json!({"mode": "parallel", "free": {"kp": {"min": 0, "max": 2}}}),
            "free.kp.min must be > 0, got 0",
        ),
        (
            json!({"mode": "parallel", "free": {"kp": {"min": 1, "max": 2, "joint": 1}}}),
            "free.kp",
        ),
        (
            json!({"mode": "parallel", "conditions": {"target": [1, 1]}}),
            "conditions.target: set by the design",
        ),
        (
            json!({"mode": "parallel", "conditions": {"kp": [9, -3]}}),
            "conditions.kp[1] must be > 0, got -3",
        ),
        (
            json!({"mode": "parallel", "conditions": {"friction": "x"}}),
            "conditions.friction",
        ),
        (
            json!({"mode": "parallel", "conditions": 3}),
            "conditions: expected an object",
        ),
        (
            json!({"mode": "parallel", "d0": {"min": 0, "max": 1, "count": 64}, "steps": {"min": 0.1, "max": 1, "count": 64}}),
            "d0.count must be such that d0.count · steps.count ≤ 1024, got 64",
        ),
        (
            json!({"mode": "parallel", "steps": {"min": 0, "max": 1, "count": 2}}),
            "steps.min",
        ),
    ];
    for (spec, expected) in cases {
        let err = design::parse(spec.clone()).expect_err(&spec.to_string());
        let text = err.to_string();
        assert!(
            text.contains(expected),
            "{spec}: got `{text}`, expected `{expected}`"
        );
    }
}

/// A made-up answer of `law`: worst settling `t` on the design grid, feasible or not.
fn made_up(law: Law, t: Option<f64>, feasible: bool) -> design::DesignResult {
    let worst = design::Worst {
        settling_time: t,
        overshoot_pct: 0.25,
        peak_torque: 10.0,
    };
    design::DesignResult {
        law,
        gains: design::Gains::default(),
        worst,
        feasible,
        verified: worst,
        verified_feasible: feasible,
        at_bounds: vec![],
        history: vec![],
        stats: design::DesignStats {
            evaluations: 1,
            cells: 1,
            failed_cells: 0,
            restarts: 0,
            verified_cells: 1,
            verified_failed_cells: 0,
        },
    }
}

#[test]
fn the_table_compares_npd_with_pd_as_a_fraction_of_pds_best() {
    use design::table::{best, describe, markdown, npd_faster, Row};
    // (1.25 − 1)/1.25 = 0.2; (1.025 − 1.125)/1.025 = −0.0976…
    approx::assert_relative_eq!(npd_faster(Some(1.0), Some(1.25)).unwrap(), 0.2);
    approx::assert_relative_eq!(
        npd_faster(Some(1.125), Some(1.025)).unwrap(),
        -0.1 / 1.025,
        max_relative = 1e-12
    );
    assert_eq!(npd_faster(None, Some(1.0)), None);
    assert_eq!(npd_faster(Some(1.0), Some(0.0)), None);
    assert_eq!(describe(Some(0.2)), "NPD 20.0 % faster");
    assert_eq!(describe(Some(-0.1 / 1.025)), "NPD 9.8 % slower");
    assert_eq!(describe(Some(0.0)), "equal");
    assert_eq!(describe(None), "no comparison (a law met no bound)");
    // An answer that misses its bounds has no best, whatever its settling time.
    assert_eq!(best(&made_up(Law::Npd, Some(0.5), false)), None);
    assert_eq!(best(&made_up(Law::Npd, Some(0.5), true)), Some(0.5));
    let row = |mode, law, t, feasible| Row {
        mode,
        answer: made_up(law, t, feasible),
        seconds: 1.0,
    };
    let table = markdown(&[
        row(Mode::Serial, Law::Npd, Some(1.0), true),
        row(Mode::Serial, Law::Pd, Some(1.25), true),
        row(Mode::Parallel, Law::Npd, Some(0.9), false),
        row(Mode::Parallel, Law::Pd, Some(1.25), true),
        row(Mode::Redundant, Law::Pd, Some(1.25), true),
    ]);
    assert_eq!(
        table
            .lines()
            .filter(|l| l.starts_with("| serial | "))
            .count(),
        3
    );
    assert!(table.contains("\n| serial | 1.000 | 1.250 | NPD 20.0 % faster |\n"));
    assert!(table.contains("\n| parallel | never | 1.250 | no comparison (a law met no bound) |\n"));
    assert!(
        !table.contains("| redundant | never"),
        "no NPD row, no comparison"
    );
}
