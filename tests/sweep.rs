//! The uniformity map (`sepa::sweep`): its cells are single simulations, its numbers agree with
//! the physics, and its input errors name the field.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::controller::npd::{K, LAMBDA};
use sepa::controller::{Law, Params, KP, KV};
use sepa::robot::Mode;
use sepa::sweep::{self, Axis, Rows, Sweep, SweepError};
use serde_json::json;
use std::f64::consts::{FRAC_PI_2, PI};

/// A small sweep that still crosses the whole workspace.
fn small(mode: Mode) -> Sweep {
    Sweep {
        d0: Axis {
            min: -PI,
            max: PI,
            count: 5,
        },
        steps: Axis {
            min: 0.25,
            max: 2.0,
            count: 3,
        },
        ..Sweep::new(mode)
    }
}

/// A whole run's reductions as a cell has them: the worst overshoot of both (stepped) joints,
/// the later settling time, the peak torque of any motor.
fn whole_run(sim: &sepa::SimResult) -> (f64, Option<f64>, f64) {
    let metrics = sim.metrics.map(Option::unwrap);
    let overshoot = metrics[0].overshoot_pct.max(metrics[1].overshoot_pct);
    let settling = metrics[0]
        .settling_time
        .zip(metrics[1].settling_time)
        .map(|(a, b)| a.max(b));
    let p = sim.torque.peak;
    (overshoot, settling, p.a.max(p.b).max(p.c))
}

#[test]
fn cells_equal_single_simulations_of_the_same_cases() {
    for mode in Mode::ALL {
        let sweep = small(mode);
        let result = sweep.run().unwrap();
        assert_eq!(result.maps.len(), 2);
        for map in &result.maps {
            for (i, &m) in result.steps.iter().enumerate() {
                for (j, &d0) in result.d0.iter().enumerate() {
                    let scenario = sweep.scenario(map.controller, d0, m);
                    assert_eq!(scenario.q0, [0.0, d0]);
                    assert_eq!(scenario.target, [m, d0 - m]);
                    let sim = sepa::simulate(&scenario).unwrap();
                    let (overshoot, settling, peak) = whole_run(&sim);
                    let k = result.index(i, j);
                    let at = format!("{mode:?} {:?} m = {m} d0 = {d0}", map.controller);
                    // Same integrator, same grid: equal, not merely close.
                    assert_eq!(map.overshoot_pct[k], overshoot, "{at}");
                    assert_eq!(map.settling_time[k], settling, "{at}");
                    assert_eq!(map.peak_torque[k], peak, "{at}");
                    // The flat-rhombus crossings the move did not need (SPEC §9).
                    let s = sim.singularity;
                    assert_eq!(map.extra_crossings[k], s.extra(), "{at}");
                    assert_eq!(
                        s.extra(),
                        s.crossings as i64 - s.path_crossings as i64,
                        "{at}"
                    );
                }
            }
        }
    }
}

#[test]
fn a_cell_that_stops_once_final_has_the_numbers_of_the_whole_run() {
    // A cell of PD or NPD stops integrating where V's bound leaves its numbers final. Over a
    // denser grid in every mode, with lightly and heavily damped gains and a step through the
    // flat rhombus (direction (1, 1) keeps d; (1, −1) sweeps it), every cell equals the whole
    // run's reductions, and many stopped early (else this would test nothing).
    let gains = [
        Params::DEFAULT,
        Params::DEFAULT.with(KV, [2.0, 1.5]),
        Params::DEFAULT
            .with(KP, [30.0, 20.0])
            .with(KV, [3.0, 2.0])
            .with(LAMBDA, [1.0, 3.0])
            .with(K, [5.0, 1.0]),
    ];
    let (mut cells, mut stopped) = (0, 0);
    for (mode, gains) in Mode::ALL.into_iter().zip(gains) {
        for direction in [[1.0, -1.0], [1.0, 1.0]] {
            let mut sweep = Sweep {
                d0: Axis {
                    min: -PI,
                    max: PI,
                    count: 9,
                },
                steps: Axis {
                    min: 0.1,
                    max: 2.0,
                    count: 5,
                },
                ..Sweep::new(mode)
            };
            sweep.study.direction = direction;
            sweep.study.base.params = gains;
            for law in [Law::Pd, Law::Npd] {
                for i in 0..sweep.steps.count {
                    for j in 0..sweep.d0.count {
                        let (m, d0) = (sweep.steps.value(i), sweep.d0.value(j));
                        let scenario = sweep.scenario(law, d0, m);
                        let cell = sweep::cell(&scenario).unwrap();
                        let sim = sepa::simulate(&scenario).unwrap();
                        let at = format!("{mode:?} {law:?} {direction:?} m = {m} d0 = {d0}");
                        let (overshoot, settling, peak) = whole_run(&sim);
                        assert_eq!(cell.overshoot_pct, overshoot, "{at}");
                        assert_eq!(cell.settling_time, settling, "{at}");
                        assert_eq!(cell.peak_torque, peak, "{at}");
                        assert_eq!(cell.extra_crossings, sim.singularity.extra(), "{at}");
                        assert!(cell.stats.rhs_evals <= sim.stats.rhs_evals, "{at}");
                        cells += 1;
                        stopped += usize::from(cell.stats.rhs_evals < sim.stats.rhs_evals);
                    }
                }
            }
        }
    }
    assert!(
        4 * stopped > cells,
        "{stopped} of {cells} cells stopped early"
    );
}

#[test]
fn the_lean_cell_equals_simulate_at_the_full_grid_too() {
    // simulate's default 1001 samples, a joint that does not step, a viscous robot.
    let mut sweep = Sweep::new(Mode::Serial);
    sweep.study.direction = [0.0, 1.0];
    sweep.study.base = sepa::Scenario {
        samples: 1001,
        friction: [0.3, 0.1],
        ..Sweep::new(Mode::Serial).study.base
    };
    for law in [Law::Pd, Law::Npd] {
        let scenario = sweep.scenario(law, 2.5, 1.2);
        let cell = sweep::cell(&scenario).unwrap();
        let sim = sepa::simulate(&scenario).unwrap();
        assert!(sim.metrics[0].is_none());
        let m = sim.metrics[1].unwrap();
        assert_eq!(cell.overshoot_pct, m.overshoot_pct);
        assert_eq!(cell.settling_time, m.settling_time);
        let p = sim.torque.peak;
        assert_eq!(cell.peak_torque, p.a.max(p.b).max(p.c));
        // A cell may stop once its numbers are final (src/sweep/cell.rs): never more work.
        assert!(cell.stats.rhs_evals <= sim.stats.rhs_evals);
        assert!(cell.stats.accepted_steps <= sim.stats.accepted_steps);
        assert_eq!(cell.extra_crossings, sim.singularity.extra());
    }
}

#[test]
fn extra_crossings_count_the_overshoot_through_a_flat_rhombus() {
    // Parallel mode from d0 = 2.5 rad with the step that ends at d = 0.01 rad, just short of the
    // stretched rhombus: the path needs no crossing, so any crossing of d = 0 is the response's
    // own. PD overshoots in d by more than 0.01 rad over a 2.49 rad move and crosses d = 0 and
    // back (an even, non-zero count); NPD does not overshoot and does not cross. The cell's
    // count is the single run's.
    let (d0, m) = (2.5, 1.245);
    let sweep = Sweep {
        d0: Axis {
            min: d0,
            max: d0,
            count: 1,
        },
        steps: Axis {
            min: m,
            max: m,
            count: 1,
        },
        ..Sweep::new(Mode::Parallel)
    };
    let result = sweep.run().unwrap();
    for map in &result.maps {
        let scenario = sweep.scenario(map.controller, d0, m);
        let sim = sepa::simulate(&scenario).unwrap();
        assert_eq!(sim.singularity.path_crossings, 0);
        let d_min = sim.q[1]
            .iter()
            .zip(&sim.q[0])
            .map(|(b, a)| b - a)
            .fold(f64::INFINITY, f64::min);
        let extra = map.extra_crossings[0];
        assert_eq!(extra, sim.singularity.extra());
        assert_eq!(
            extra > 0,
            d_min < 0.0,
            "{:?}: d_min = {d_min}",
            map.controller
        );
        assert_eq!(extra % 2, 0, "it comes back to d_target > 0");
        assert_eq!(extra > 0, map.controller == Law::Pd, "only PD overshoots");
    }
}

#[test]
fn critically_damped_pd_has_no_overshoot_for_small_steps_at_the_centre() {
    // At d0 = π/2, cos d = 0: M = diag(a, b), and Kv_i = 2·√(Kp_i·M_ii) makes each joint a
    // critically damped second-order system, x(t) = 1 − (1 + ωt)e^{−ωt}: no overshoot at all.
    // A small step keeps d near π/2, so the coupling stays small.
    for mode in Mode::ALL {
        let mut sweep = Sweep::new(mode);
        sweep.study.set_laws(&[Law::Pd]);
        sweep.study.base.params[sepa::controller::KV] = sepa::controller::critically_damped_kv(
            mode,
            sweep.study.base.params[sepa::controller::KP],
        );
        sweep.d0 = Axis {
            min: FRAC_PI_2,
            max: FRAC_PI_2,
            count: 1,
        };
        sweep.steps = Axis {
            min: 0.01,
            max: 0.1,
            count: 4,
        };
        let map = &sweep.run().unwrap().maps[0];
        for (k, &os) in map.overshoot_pct.iter().enumerate() {
            assert!(os < 0.1, "{mode:?} step {k}: overshoot {os} %");
        }
        // The same gains elsewhere in the workspace (|cos d| up to 1) do overshoot: where the
        // step direction meets a larger effective inertia, the fixed Kv is below critical.
        sweep.d0 = Axis {
            min: -PI,
            max: PI,
            count: 9,
        };
        let off = sweep.run().unwrap().maps[0].worst_overshoot_pct();
        assert!(off > 1.0, "{mode:?}: off-centre overshoot only {off} %");
    }
}

#[test]
fn npd_worst_overshoot_over_the_default_grid_is_far_below_pd() {
    // The default 64 × 64 grid would take long in a debug build; every other point of it
    // (32 × 32, the same ranges) in every mode, with the paper's gains.
    for mode in Mode::ALL {
        let mut sweep = Sweep::new(mode);
        sweep.d0.count = 32;
        sweep.steps.count = 32;
        let result = sweep.run().unwrap();
        let pd = result.map(Law::Pd).unwrap().worst_overshoot_pct();
        let npd = result.map(Law::Npd).unwrap().worst_overshoot_pct();
        assert!(pd > 5.0, "{mode:?}: PD worst overshoot {pd} %");
        assert!(npd < 0.2 * pd, "{mode:?}: NPD {npd} % against PD {pd} %");
    }
}

#[test]
fn pd_overshoot_depends_on_the_configuration_npd_much_less() {
    // The paper's claim in one number: the spread of the overshoot over d0 at a fixed step.
    let mut sweep = Sweep::new(Mode::Serial);
    sweep.d0.count = 16;
    sweep.steps = Axis {
        min: 1.0,
        max: 1.0,
        count: 1,
    };
    let result = sweep.run().unwrap();
    let spread = |law| {
        let os = &result.map(law).unwrap().overshoot_pct;
        let max = os.iter().copied().fold(f64::MIN, f64::max);
        let min = os.iter().copied().fold(f64::MAX, f64::min);
        max - min
    };
    assert!(
        spread(Law::Npd) < 0.2 * spread(Law::Pd),
        "{} {}",
        spread(Law::Npd),
        spread(Law::Pd)
    );
}

#[test]
fn json_shape_is_row_major_with_null_for_unsettled_cells() {
    // tEnd = 1 s: no cell settles, so every settling time is null.
    let v = json!({
        "mode": "parallel", "controllers": ["npd"], "tEnd": 1, "samples": 51,
        "d0": {"min": -1, "max": 1, "count": 3}, "steps": {"min": 0.5, "max": 1, "count": 2}
    });
    let result = sweep::run_json(v).unwrap();
    let out = serde_json::to_value(&result).unwrap();
    assert_eq!(out["mode"], "parallel");
    assert_eq!(out["d0"], json!([-1.0, 0.0, 1.0]));
    assert_eq!(out["steps"], json!([0.5, 1.0]));
    assert_eq!(
        (out["tEnd"].as_f64(), out["samples"].as_u64()),
        (Some(1.0), Some(51))
    );
    let map = &out["maps"][0];
    assert_eq!(map["controller"], "npd");
    for key in [
        "overshootPct",
        "settlingTime",
        "peakTorque",
        "extraCrossings",
    ] {
        assert_eq!(map[key].as_array().unwrap().len(), 6, "{key}");
    }
    assert!(map["settlingTime"]
        .as_array()
        .unwrap()
        .iter()
        .all(|v| v.is_null()));
    assert!(map["stats"]["rhsEvals"].as_u64().unwrap() > 0);
    // Row 1 (step 1.0), column 2 (d0 = 1) is the last cell; its peak torque is Kp·m at t = 0.
    let peak = map["peakTorque"][5].as_f64().unwrap();
    assert!((peak - 9.0).abs() < 1e-12, "{peak}");
    assert!(result.maps[0]
        .settling_time_or_nan()
        .iter()
        .all(|t| t.is_nan()));
}

#[test]
fn defaults_are_64_by_64_pd_and_npd_from_minus_pi_to_pi() {
    let sweep = sweep::parse(json!({"mode": "redundant"})).unwrap();
    assert_eq!(sweep, Sweep::new(Mode::Redundant));
    assert_eq!(sweep.cells(), 4096);
    assert_eq!(sweep.study.laws(), vec![Law::Pd, Law::Npd]);
    assert_eq!((sweep.d0.min, sweep.d0.max), (-PI, PI));
    assert_eq!(sweep.study.base.samples, sweep::DEFAULT_SAMPLES);
}

#[test]
fn invalid_input_names_the_field() {
    let message = |v: serde_json::Value| sweep::parse(v).unwrap_err().to_string();
    assert_eq!(
        message(json!({"mode": "parallel", "kp": [9, -3]})),
        "kp[1] must be > 0, got -3"
    );
    assert_eq!(
        message(json!({"mode": "serial", "steps": {"min": 0, "max": 1, "count": 4}})),
        "steps.min must be > 0 and ≤ 6.283185, got 0"
    );
    assert_eq!(
        message(json!({"mode": "serial", "d0": {"min": -7, "max": 1, "count": 4}})),
        "d0.min must be within [-6.283185, 6.283185], got -7"
    );
    assert_eq!(
        message(json!({"mode": "serial", "d0": {"min": 1, "max": 0.5, "count": 4}})),
        "d0.max must be > min (1) when count > 1, got 0.5"
    );
    assert_eq!(
        message(json!({"mode": "serial", "d0": {"min": 0, "max": 1, "count": 0}})),
        "d0.count must be ≥ 1, got 0"
    );
    assert_eq!(
        message(
            json!({"mode": "serial", "d0": {"min": 0, "max": 1, "count": 200},
                       "steps": {"min": 0.1, "max": 1, "count": 100}})
        ),
        "steps.count must be such that d0.count · steps.count ≤ 16384, got 100 (× 200 = 20000)"
    );
    assert_eq!(
        message(json!({"mode": "serial", "samples": 5000})),
        "samples must be an integer from 2 to 2001, got 5000"
    );
    assert_eq!(
        message(json!({"mode": "serial", "tEnd": 500})),
        "tEnd must be ≤ 100, got 500"
    );
    assert_eq!(
        message(json!({"mode": "serial", "direction": [0, 0]})),
        "direction must be non-zero, got [0, 0]"
    );
    assert_eq!(
        message(json!({"mode": "serial", "controllers": []})),
        "controllers must be 1 to 6 of npd, pd, pid, seraji, armstrong, lewis, each once, got []"
    );
    // Shape errors carry serde_path_to_error's path.
    assert!(message(json!({"mode": "serial", "q0": [0, 0]}))
        .starts_with("q0: unknown field `q0`, expected one of `mode`"));
    assert!(
        message(json!({"mode": "serial", "d0": {"min": 0, "max": 1, "count": 2.5}}))
            .starts_with("d0.count: invalid value")
    );
    assert!(
        message(json!({"mode": "serial", "d0": {"min": 0, "max": 1}}))
            .starts_with("d0: missing field `count`")
    );
    assert!(message(json!({"mode": "serial", "controllers": ["pi"]}))
        .starts_with("controllers[0]: unknown variant `pi`"));
    assert_eq!(message(json!([1, 2])), "sweep: expected an object");
}

#[test]
fn row_subsets_interleaved_back_equal_the_full_sweep_exactly() {
    // 7 rows over 3 subsets: 3, 2 and 2 rows, so the last rows of the subsets differ in number.
    let sweep = Sweep {
        steps: Axis {
            min: 0.2,
            max: 2.0,
            count: 7,
        },
        ..small(Mode::Serial)
    };
    let full = sweep.run().unwrap();
    let cols = full.d0.len();
    for stride in 1..=3 {
        let parts: Vec<_> = (0..stride)
            .map(|start| {
                Sweep {
                    rows: Some(Rows { start, stride }),
                    ..sweep.clone()
                }
                .run()
                .unwrap()
            })
            .collect();
        let mut steps = vec![f64::NAN; full.steps.len()];
        let mut overshoot = vec![vec![f64::NAN; full.steps.len() * cols]; 2];
        let mut settling = vec![vec![None; full.steps.len() * cols]; 2];
        let mut torque = vec![vec![f64::NAN; full.steps.len() * cols]; 2];
        for (start, part) in parts.iter().enumerate() {
            assert_eq!(part.d0, full.d0);
            assert_eq!(part.steps.len(), (7 - start).div_ceil(stride));
            for (r, &m) in part.steps.iter().enumerate() {
                let i = start + r * stride;
                steps[i] = m;
                for (k, map) in part.maps.iter().enumerate() {
                    let (from, to) = (r * cols..(r + 1) * cols, i * cols..(i + 1) * cols);
                    overshoot[k][to.clone()].copy_from_slice(&map.overshoot_pct[from.clone()]);
                    settling[k][to.clone()].copy_from_slice(&map.settling_time[from.clone()]);
                    torque[k][to].copy_from_slice(&map.peak_torque[from]);
                }
            }
        }
        assert_eq!(steps, full.steps, "stride {stride}");
        for (k, map) in full.maps.iter().enumerate() {
            // Bit for bit: f64 equality, no NaN in these maps.
            assert_eq!(overshoot[k], map.overshoot_pct, "stride {stride}");
            assert_eq!(settling[k], map.settling_time, "stride {stride}");
            assert_eq!(torque[k], map.peak_torque, "stride {stride}");
        }
    }
    // From JSON too, with the field paths of refused subsets.
    let json = json!({"mode": "serial", "d0": {"min": -3, "max": 3, "count": 2},
                      "steps": {"min": 0.5, "max": 1.5, "count": 3}, "rows": {"start": 1, "stride": 2}});
    assert_eq!(sweep::run_json(json).unwrap().steps, vec![1.0]);
    let message = |rows: serde_json::Value| {
        sweep::parse(
            json!({"mode": "serial", "steps": {"min": 0.5, "max": 1.5, "count": 3}, "rows": rows}),
        )
        .unwrap_err()
        .to_string()
    };
    assert_eq!(
        message(json!({"start": 0, "stride": 0})),
        "rows.stride must be ≥ 1, got 0"
    );
    assert_eq!(
        message(json!({"start": 2, "stride": 2})),
        "rows.start must be < rows.stride (2) and < steps.count (3), got 2"
    );
    assert_eq!(
        message(json!({"start": 3, "stride": 4})),
        "rows.start must be < rows.stride (4) and < steps.count (3), got 3"
    );
    assert!(message(json!({"start": 0})).starts_with("rows: missing field `stride`"));
    assert!(message(json!({"start": 0, "stride": 1.5})).starts_with("rows.stride: invalid value"));
}

#[test]
fn progress_counts_cells_and_false_cancels() {
    let sweep = small(Mode::Parallel);
    let mut calls = Vec::new();
    sweep
        .run_with_progress(|done, total| {
            calls.push((done, total));
            true
        })
        .unwrap();
    // One call per row: 3 steps × 2 laws, 5 cells each, out of 30.
    assert_eq!(calls.len(), 6);
    assert_eq!(calls[0], (5, 30));
    assert_eq!(*calls.last().unwrap(), (30, 30));
    let err = sweep.run_with_progress(|done, _| done < 10).unwrap_err();
    assert_eq!(
        err,
        SweepError::Cancelled {
            done: 10,
            total: 30
        }
    );
    assert_eq!(err.to_string(), "sweep cancelled after 10 of 30 cells");
}

#[test]
fn a_numerical_failure_names_the_law_the_cell_and_the_time() {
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
    let err = sweep.run().unwrap_err();
    let text = err.to_string();
    assert!(matches!(err, SweepError::Numerical { .. }), "{text}");
    assert!(
        text.starts_with("npd cell d0 = 0.5 rad, step = 2 rad: integration failed:")
            && text.contains("at t = "),
        "{text}"
    );
}

/// Runs `sepa sweep` with `args` on the JSON `input` (written to a temporary file).
fn cli(name: &str, input: &serde_json::Value, args: &[&str]) -> std::process::Output {
    let dir = std::env::temp_dir().join(format!("sepa-sweep-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(format!("{name}.json"));
    std::fs::write(&file, input.to_string()).unwrap();
    std::process::Command::new(env!("CARGO_BIN_EXE_sepa"))
        .arg("sweep")
        .arg(&file)
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn cli_writes_the_sweep_json_to_stdout() {
    let input = json!({"mode": "serial", "d0": {"min": -1, "max": 1, "count": 2},
                       "steps": {"min": 1, "max": 1, "count": 1}});
    let out = cli("ok", &input, &[]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let direct = serde_json::to_value(sweep::run_json(input).unwrap()).unwrap();
    assert_eq!(json, direct);
    assert_eq!(json["maps"][1]["controller"], "npd");
}

#[test]
fn cli_refuses_invalid_input_with_exit_2_and_one_line() {
    let out = cli("bad", &json!({"mode": "serial", "kp": [9, -3]}), &[]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    assert_eq!(
        String::from_utf8_lossy(&out.stderr),
        "sepa: kp[1] must be > 0, got -3\n"
    );
}

#[test]
fn cli_svg_draws_both_maps_on_one_scale() {
    let input = json!({"mode": "redundant", "d0": {"min": -3, "max": 3, "count": 6},
                       "steps": {"min": 0.5, "max": 2, "count": 4}});
    let svg = std::env::temp_dir().join(format!("sepa-sweep-{}.svg", std::process::id()));
    let out = cli("svg", &input, &["--svg", svg.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg") && text.contains("redundant mode"));
    assert!(text.contains("PD, eq. 2: worst") && text.contains("NPD, eq. 4: worst"));
    assert!(text.contains("overshoot (%)"));
    // The JSON still goes to stdout.
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["maps"].as_array().unwrap().len(), 2);
}
