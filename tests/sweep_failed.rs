//! A failed cell is a cell: a map cell whose run fails is recorded with its message, every other
//! cell is computed as without it, the JSON and the CLI carry the failure, the chart hatches
//! it, and a gain design scores it as infeasible.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::controller::Law;
use sepa::design::{self, Design};
use sepa::robot::Mode;
use sepa::sweep::{self, Axis, Sweep};
use serde_json::json;
use std::f64::consts::PI;

/// Attempted steps per cell that some cells of [`small`] need more of and others not: a PD step
/// from rest takes ~60–100 steps at the default tolerance, fewer where the cell stops early.
const CAP: u32 = 45;

/// A 5 × 3 map of PD and NPD over the workspace.
fn small() -> Sweep {
    Sweep {
        d0: Axis {
            min: -PI,
            max: PI,
            count: 5,
        },
        steps: Axis {
            min: 0.2,
            max: 2.0,
            count: 3,
        },
        ..Sweep::new(Mode::Parallel)
    }
}

#[test]
fn a_cell_that_reaches_the_step_cap_fails_alone_and_the_map_completes() {
    let free = small().run().unwrap();
    let mut capped = small();
    capped.study.base.max_steps = u64::from(CAP);
    let r = capped.run().unwrap();
    let (mut failed, mut cells) = (0, 0);
    for (map, whole) in r.maps.iter().zip(&free.maps) {
        assert!(whole.failed.is_empty());
        let mut listed = map.failed.iter().peekable();
        for k in 0..map.overshoot_pct.len() {
            cells += 1;
            if listed.peek().is_some_and(|f| f.index == k) {
                let f = listed.next().unwrap();
                failed += 1;
                assert!(
                    f.message.starts_with(&format!(
                        "integration failed: step limit of {CAP} reached at t = "
                    )),
                    "{}",
                    f.message
                );
                assert!(map.overshoot_pct[k].is_nan() && map.peak_torque[k].is_nan());
                assert_eq!((map.settling_time[k], map.extra_crossings[k]), (None, 0));
            } else {
                // The cap cut nothing short: the cell is the uncapped one, bit for bit.
                assert_eq!(map.overshoot_pct[k], whole.overshoot_pct[k], "cell {k}");
                assert_eq!(map.settling_time[k], whole.settling_time[k], "cell {k}");
                assert_eq!(map.peak_torque[k], whole.peak_torque[k], "cell {k}");
                assert_eq!(map.extra_crossings[k], whole.extra_crossings[k], "cell {k}");
            }
        }
        assert!(listed.next().is_none(), "failures listed in cell order");
        assert_eq!(map.worst_overshoot_pct(), {
            let ok = map.overshoot_pct.iter().filter(|v| !v.is_nan());
            ok.copied().fold(0.0, f64::max)
        });
    }
    assert!(
        0 < failed && failed < cells,
        "{failed} of {cells} cells failed"
    );
}

#[test]
fn spread_over_threads_the_failed_cells_are_the_same() {
    let mut capped = small();
    capped.study.base.max_steps = u64::from(CAP);
    let json = |r: &sweep::SweepResult| serde_json::to_value(r).unwrap();
    let serial = capped.run().unwrap();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(3)
        .build()
        .unwrap();
    let spread = pool.install(|| capped.run_parallel()).unwrap();
    assert!(serial.maps.iter().any(|m| !m.failed.is_empty()));
    assert_eq!(json(&spread), json(&serial));
}

#[test]
fn the_json_lists_the_failed_cells_and_the_cli_exits_0() {
    let spec = json!({"mode": "parallel", "controllers": ["pd"], "maxSteps": CAP,
        "d0": {"min": -PI, "max": PI, "count": 5}, "steps": {"min": 0.2, "max": 2.0, "count": 3}});
    let r = sweep::run_json(spec.clone()).unwrap();
    let out = serde_json::to_value(&r).unwrap();
    let map = &out["maps"][0];
    let listed = map["failed"].as_array().expect("a list of failed cells");
    assert!(!listed.is_empty());
    for f in listed {
        let k = f["index"].as_u64().unwrap() as usize;
        assert!(map["overshootPct"][k].is_null() && map["peakTorque"][k].is_null());
        assert!(map["settlingTime"][k].is_null());
        assert!(f["message"].as_str().unwrap().contains("step limit of 45"));
    }
    // Without failures the field is absent.
    let clean = sweep::run_json(json!({"mode": "parallel", "controllers": ["pd"],
        "d0": {"min": -1.0, "max": 1.0, "count": 2}, "steps": {"min": 0.5, "max": 1.0, "count": 2}}))
    .unwrap();
    assert!(serde_json::to_value(&clean).unwrap()["maps"][0]
        .get("failed")
        .is_none());

    let dir = std::env::temp_dir().join(format!("sepa-failed-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (file, svg) = (dir.join("spec.json"), dir.join("map.svg"));
    std::fs::write(&file, spec.to_string()).unwrap();
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_sepa"))
        .arg("sweep")
        .arg(&file)
        .args(["--svg", svg.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
    assert_eq!(json, out);
    // The chart hatches the failed cells on their own grey, which a map without them lacks.
    let grey = "#DEDEDE";
    assert!(std::fs::read_to_string(&svg).unwrap().contains(grey));
    let clean_svg = sepa::charts::uniformity::svg(&clean, (800, 400), 1.0).unwrap();
    assert!(!clean_svg.contains(grey));
}

#[test]
fn a_cell_that_truly_fails_is_recorded_with_the_time_reached() {
    // The stiffest loop the caps allow: Ω·Kv + B ≈ 3·10⁴ N·m·s/rad on inertias below 1 keeps an
    // explicit step below ~10⁻⁴ s, so 100 s run into the integrator's cap of 10⁶ steps.
    let mut sweep = Sweep::new(Mode::Serial);
    sweep.study.set_laws(&[Law::Npd]);
    sweep.study.base.params[sepa::controller::KP] = [1e4; 2];
    sweep.study.base.params[sepa::controller::KV] = [1e4; 2];
    sweep.study.base.params[sepa::controller::npd::K] = [1e4; 2];
    sweep.study.base.friction = [1e4; 2];
    sweep.study.base.t_end = 100.0;
    sweep.d0 = Axis {
        min: 0.5,
        max: 0.5,
        count: 1,
    };
    sweep.steps = Axis {
        min: 2.0,
        max: 2.0,
        count: 1,
    };
    let r = sweep.run().unwrap();
    let f = &r.maps[0].failed;
    assert_eq!(f.len(), 1);
    assert_eq!(f[0].index, 0);
    assert!(
        f[0].message
            .starts_with("integration failed: step limit of 1000000 reached at t = "),
        "{}",
        f[0].message
    );
}

#[test]
fn a_design_scores_a_failed_cell_as_infeasible_and_still_answers() {
    // The starting point alone (budget 1) on a grid where the cap fails some cells.
    let mut d = Design::new(Mode::Parallel, Law::Pd);
    d.sweep.d0 = Axis {
        min: -PI,
        max: PI,
        count: 3,
    };
    d.sweep.steps = Axis {
        min: 0.2,
        max: 2.0,
        count: 2,
    };
    d.budget = 1;
    d.sweep.study.base.max_steps = u64::from(CAP);
    let a = design::design(&d).unwrap();
    assert!(a.stats.failed_cells > 0, "{:?}", a.stats);
    assert!(!a.feasible && a.worst.settling_time.is_none());
    // An infeasible score: tEnd·(1 + violation), above any feasible one.
    assert!(a.history[0] > d.sweep.study.base.t_end, "{:?}", a.history);
    assert!(a.stats.verified_failed_cells > 0);
    assert!(!a.verified_feasible && a.verified.settling_time.is_none());
    let json = serde_json::to_value(&a).unwrap();
    assert_eq!(
        json["stats"]["verifiedFailedCells"].as_u64(),
        Some(a.stats.verified_failed_cells as u64)
    );
}
