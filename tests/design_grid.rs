//! One grid for the map and the design (SPEC §15): a design verifies on the default map grid,
//! so its verified worst overshoot is the default `sepa sweep` map's worst for the designed
//! gains; and an answer lists the values that sit at a search bound (`atBounds`).

use sepa::controller::Law;
use sepa::design::{self, AtBound, Bound, Design, Free};
use sepa::robot::Mode;
use sepa::sweep::{self, DEFAULT_D0, DEFAULT_STEPS};
use serde_json::json;

#[test]
fn the_default_designs_verification_grid_is_the_default_map_grid() {
    let v = Design::new(Mode::Serial, Law::Pd).verification();
    assert_eq!((v.d0, v.steps), (DEFAULT_D0, DEFAULT_STEPS));
    let map = sweep::parse(json!({"mode": "serial"})).unwrap();
    assert_eq!((map.d0, map.steps), (v.d0, v.steps));
    assert_eq!(v.steps.value(0), 2.0 / 64.0);
    // The design grid itself starts at 0.1 rad.
    let d = Design::new(Mode::Serial, Law::Pd);
    assert_eq!(
        (d.sweep.steps.min, d.sweep.steps.max, d.sweep.steps.count),
        (0.1, 2.0, 8)
    );
}

#[test]
fn a_designs_verified_worst_overshoot_is_the_default_maps_worst_for_its_gains() {
    let spec = json!({"mode": "serial", "law": "pd", "overshootPct": 1, "budget": 6});
    let answer = design::run_json(spec).unwrap();
    let [kp, kv] = [
        answer.gains.get(sepa::controller::KP),
        answer.gains.get(sepa::controller::KV),
    ]
    .map(Option::unwrap);
    // The default map of `sepa sweep` with the designed PD as its one contender.
    let map = sweep::run_json(
        json!({"mode": "serial", "contenders": [{"law": "pd", "kp": kp, "kv": kv}]}),
    )
    .unwrap();
    let worst = map.maps[0].worst_overshoot_pct();
    assert!(
        (worst - answer.verified.overshoot_pct).abs() <= 1e-12,
        "map {worst} %, verified {} %",
        answer.verified.overshoot_pct
    );
    let peak = map.maps[0].peak_torque.iter().copied().fold(0.0, f64::max);
    assert!((peak - answer.verified.peak_torque).abs() <= 1e-12);
    assert_eq!(answer.stats.verified_cells, 64 * 64);
}

#[test]
fn values_within_a_millionth_of_a_bound_are_listed_with_their_joint_and_bound() {
    let mut d = Design::new(Mode::Parallel, Law::Lewis);
    let free = |min, max, tied| Free { min, max, tied };
    d.free = vec![
        (sepa::controller::KP, free(1.0, 100.0, true)),
        (sepa::controller::KV, free(0.1, 50.0, false)),
        (
            sepa::controller::ParamId::named("beta").unwrap(),
            free(0.0, 2.0, true),
        ),
    ];
    // Kp a hair under 100 (within 1e-6 relative), Kv joint 1 at 0.1, joint 2 inside, β at 0
    // within a millionth of its range's width.
    let x = [100.0 * (1.0 - 5e-7), 0.1, 30.0, 1.5e-6];
    assert_eq!(
        d.at_bounds(&x),
        vec![
            AtBound {
                name: "kp",
                joint: None,
                bound: Bound::Upper,
                value: 100.0
            },
            AtBound {
                name: "kv",
                joint: Some(1),
                bound: Bound::Lower,
                value: 0.1
            },
            AtBound {
                name: "beta",
                joint: None,
                bound: Bound::Lower,
                value: 0.0
            },
        ]
    );
    // Just outside the tolerance: nothing.
    let inside = [100.0 * (1.0 - 2e-6), 0.1 * (1.0 + 2e-6), 30.0, 5e-6];
    assert_eq!(d.at_bounds(&inside), vec![]);
    let text = serde_json::to_value(d.at_bounds(&x)).unwrap();
    assert_eq!(
        text[1],
        json!({"name": "kv", "joint": 1, "bound": "lower", "value": 0.1})
    );
    assert_eq!(text[0]["joint"], json!(null));
}

#[test]
fn a_budget_of_one_at_the_paper_gains_lists_no_bound_and_a_clipped_start_lists_its_bound() {
    let answer = design::run_json(json!({"mode": "parallel", "law": "pd", "budget": 1,
        "d0": {"min": 0, "max": 1, "count": 2}, "steps": {"min": 0.5, "max": 1, "count": 1}}))
    .unwrap();
    assert!(answer.at_bounds.is_empty(), "{:?}", answer.at_bounds);
    // Kp's range tops at 5 < the paper's 9: the start is clipped to 5, at the upper bound.
    let answer = design::run_json(json!({"mode": "parallel", "law": "pd", "budget": 1,
        "free": {"kp": {"min": 1, "max": 5}},
        "d0": {"min": 0, "max": 1, "count": 2}, "steps": {"min": 0.5, "max": 1, "count": 1}}))
    .unwrap();
    let json = serde_json::to_value(&answer).unwrap();
    assert_eq!(
        json["atBounds"],
        json!([{"name": "kp", "joint": null, "bound": "upper", "value": 5.0}])
    );
}
