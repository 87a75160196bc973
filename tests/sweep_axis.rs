//! The sweep's `yAxis`: rows of control rates, encoder resolutions or torque limits
//! at a fixed step. Each cell is the single sampled (quantised, limited) run of its scenario; a
//! very high rate approaches the continuous map as a zero-order hold predicts (error ∝ 1/rate);
//! bad axes are refused with their field path.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::robot::Mode;
use sepa::sweep::{self, Axis, Quantity, Rows, Sweep, YAxis};
use serde_json::json;
use std::f64::consts::PI;

/// A few cells across the workspace, rows of `quantity` at a step of 1 rad.
fn rows_of(mode: Mode, quantity: Quantity, values: &[f64]) -> Sweep {
    Sweep {
        d0: Axis {
            min: -PI,
            max: PI,
            count: 3,
        },
        y_axis: Some(YAxis {
            quantity,
            values: values.to_vec(),
        }),
        ..Sweep::new(mode)
    }
}

/// The cell numbers of a full `simulate` run: worst overshoot, later settling, peak |τ|, extra.
fn single(s: &sepa::Scenario) -> (f64, Option<f64>, f64, i64) {
    let sim = sepa::simulate(s).unwrap();
    let m = sim.metrics.map(Option::unwrap);
    let settling = m[0]
        .settling_time
        .zip(m[1].settling_time)
        .map(|(a, b)| a.max(b));
    let p = sim.torque.peak;
    (
        m[0].overshoot_pct.max(m[1].overshoot_pct),
        settling,
        p.a.max(p.b).max(p.c),
        sim.singularity.extra(),
    )
}

#[test]
fn a_control_rate_axis_equals_single_sampled_runs_cell_for_cell() {
    let cases = [
        (Mode::Parallel, Quantity::ControlRate, vec![50.0, 400.0]),
        (Mode::Parallel, Quantity::Encoder, vec![4096.0, 65536.0]),
        (Mode::Redundant, Quantity::TorqueLimit, vec![5.0, 40.0]),
    ];
    for (mode, quantity, values) in cases {
        // Short runs; an encoder read by a sampled law (a continuous law on a quantised q chatters
        // at the counts' edges, a run of its own that the integrator's step cap ends).
        let mut sweep = rows_of(mode, quantity, &values);
        sweep.study.base.t_end = 6.0;
        sweep.study.base.samples = 241;
        if quantity == Quantity::Encoder {
            // Unfiltered, NPD's Ω = 1 + exp(−k(λ|e| − |q̇|)) on a difference of counts can blow
            // up (serial, 256 counts at 500 Hz overflows at t = 62 ms): filtered here.
            (
                sweep.study.base.control_rate,
                sweep.study.base.velocity_filter_hz,
            ) = (Some(1000.0), Some(50.0));
        }
        let result = sweep.run().unwrap();
        assert_eq!(result.y_axis.quantity, quantity);
        assert_eq!(result.y_axis.values, values);
        assert_eq!(result.steps, vec![1.0; values.len()], "the step is fixed");
        for map in &result.maps {
            for (i, &v) in values.iter().enumerate() {
                for (j, &d0) in result.d0.iter().enumerate() {
                    let s = sweep.row_scenario(map.controller, d0, i);
                    // The cell's scenario: the plain cell at step 1 rad with the row's field set.
                    assert_eq!(s.target, [1.0, d0 - 1.0]);
                    match quantity {
                        Quantity::ControlRate => assert_eq!(s.control_rate, Some(v)),
                        Quantity::Encoder => assert_eq!(s.encoder, Some(v as u32)),
                        Quantity::TorqueLimit => assert_eq!(s.torque_limit, Some([v; 3])),
                        Quantity::Step => unreachable!(),
                    }
                    let (os, settle, peak, extra) = single(&s);
                    let k = result.index(i, j);
                    let at = format!(
                        "{mode:?} {:?} {quantity:?} = {v}, d0 = {d0}",
                        map.controller
                    );
                    // Same piecewise integration, same grid: equal, not merely close.
                    assert_eq!(map.overshoot_pct[k], os, "{at}");
                    assert_eq!(map.settling_time[k], settle, "{at}");
                    assert_eq!(map.peak_torque[k], peak, "{at}");
                    assert_eq!(map.extra_crossings[k], extra, "{at}");
                }
            }
        }
    }
}

#[test]
fn rows_of_a_rate_axis_split_and_interleave_back_exactly() {
    let full_sweep = rows_of(Mode::Parallel, Quantity::ControlRate, &[50.0, 100.0, 200.0]);
    let full = full_sweep.run().unwrap();
    for start in 0..2 {
        let part = Sweep {
            rows: Some(Rows { start, stride: 2 }),
            ..full_sweep.clone()
        }
        .run()
        .unwrap();
        let cols = full.d0.len();
        for (r, &v) in part.y_axis.values.iter().enumerate() {
            let i = start + 2 * r;
            assert_eq!(v, full.y_axis.values[i]);
            for (a, b) in part.maps.iter().zip(&full.maps) {
                assert_eq!(
                    a.overshoot_pct[r * cols..(r + 1) * cols],
                    b.overshoot_pct[i * cols..(i + 1) * cols]
                );
            }
        }
    }
}

#[test]
fn at_a_very_high_rate_the_cells_approach_the_continuous_ones() {
    // PD and NPD in the serial mode (the largest overshoots), 5 cells of d0, step 1 rad; the
    // hold's error shrinks like 1/rate, so 4 kHz is 40× closer than 100 Hz, to noise.
    let rates = [100.0, 4000.0];
    let sampled = Sweep {
        d0: Axis {
            min: -PI,
            max: PI,
            count: 5,
        },
        ..rows_of(Mode::Serial, Quantity::ControlRate, &rates)
    };
    let continuous = Sweep {
        y_axis: None,
        steps: Axis {
            min: 1.0,
            max: 1.0,
            count: 1,
        },
        ..sampled.clone()
    }
    .run()
    .unwrap();
    let result = sampled.run().unwrap();
    let cols = result.d0.len();
    for (map, cont) in result.maps.iter().zip(&continuous.maps) {
        let err = |row: usize| {
            (0..cols)
                .map(|j| (map.overshoot_pct[row * cols + j] - cont.overshoot_pct[j]).abs())
                .fold(0.0, f64::max)
        };
        let (slow, fast) = (err(0), err(1));
        let law = map.controller;
        assert!(fast < 0.02, "{law:?}: {fast} pp off at 4 kHz");
        assert!(
            fast <= slow / 10.0 + 1e-4,
            "{law:?}: {fast} pp at 4 kHz against {slow} at 100 Hz"
        );
        if law == sepa::controller::Law::Pd {
            assert!(slow > 0.01, "PD at 100 Hz differs measurably: {slow}");
        }
    }
}

#[test]
fn json_axes_by_values_or_a_log_range() {
    let by_values = sweep::parse(json!({"mode": "parallel", "yAxis":
        {"quantity": "controlRate", "values": [50, 100, 200, 500, 1000, 2000]}}))
    .unwrap();
    assert_eq!(
        by_values.y_axis.as_ref().unwrap().values,
        vec![50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0]
    );
    assert_eq!((by_values.step, by_values.row_count()), (1.0, 6));
    assert_eq!(by_values.cells(), 64 * 6);
    let by_range = sweep::parse(json!({"mode": "serial", "step": 0.5, "yAxis":
        {"quantity": "torqueLimit", "from": 1, "to": 100, "count": 3}}))
    .unwrap();
    let v = &by_range.y_axis.as_ref().unwrap().values;
    assert_eq!(v.len(), 3);
    assert_eq!((v[0], v[2]), (1.0, 100.0));
    assert!((v[1] - 10.0).abs() < 1e-12, "{v:?}");
    assert_eq!(by_range.row_step(1), 0.5);
    // The result names its axis in JSON.
    let r = sweep::run_json(json!({"mode": "parallel", "controllers": ["npd"],
        "d0": {"min": 0, "max": 1, "count": 2},
        "yAxis": {"quantity": "encoder", "values": [1024, 8192]}}))
    .unwrap();
    let j = serde_json::to_value(&r).unwrap();
    assert_eq!(
        j["yAxis"],
        json!({"quantity": "encoder", "values": [1024.0, 8192.0]})
    );
    assert_eq!(j["steps"], json!([1.0, 1.0]));
}

#[test]
fn bad_axes_are_refused_with_the_field_path() {
    let message = |v: serde_json::Value| sweep::parse(v).unwrap_err().to_string();
    let rate = |values: serde_json::Value| json!({"mode": "parallel", "yAxis": {"quantity": "controlRate", "values": values}});
    assert_eq!(
        message(rate(json!([100, -5]))),
        "yAxis.values[1] must be > 0, got -5"
    );
    assert_eq!(
        message(rate(json!([500, 200]))),
        "yAxis.values[1] must be > yAxis.values[0] (500), got 200"
    );
    assert_eq!(
        message(rate(json!([20000]))),
        "yAxis.values[0] must be such that controlRate·tEnd ≤ 100000 control instants a run (tEnd = 10), got 20000"
    );
    assert!(
        message(rate(json!([]))).starts_with("yAxis.values must be 1 or more values"),
        "{}",
        message(rate(json!([])))
    );
    assert_eq!(
        message(json!({"mode": "parallel", "controlRate": 500,
                       "yAxis": {"quantity": "controlRate", "values": [100]}})),
        "controlRate must be absent with yAxis.quantity controlRate: the axis sets it per row, got 500"
    );
    assert_eq!(
        message(json!({"mode": "parallel", "torqueLimit": [1, 2, 3],
                       "yAxis": {"quantity": "torqueLimit", "values": [10]}})),
        "torqueLimit must be absent with yAxis.quantity torqueLimit: the axis sets it per row, got [1, 2, 3]"
    );
    assert_eq!(
        message(json!({"mode": "parallel",
                       "yAxis": {"quantity": "encoder", "values": [4096.5]}})),
        "yAxis.values[0] must be a whole number of counts from 4 to 1073741824, got 4096.5"
    );
    assert_eq!(
        message(json!({"mode": "parallel",
                       "yAxis": {"quantity": "torqueLimit", "values": [0]}})),
        "yAxis.values[0] must be > 0, got 0"
    );
    assert_eq!(
        message(json!({"mode": "parallel",
                       "yAxis": {"quantity": "controlRate", "from": 100, "to": 50, "count": 3}})),
        "yAxis.to must be > from (100), got 50"
    );
    assert_eq!(
        message(json!({"mode": "parallel",
                       "yAxis": {"quantity": "controlRate", "from": 100, "count": 3}})),
        "yAxis must be `values`, or `from`, `to` and `count`, got no to"
    );
    assert_eq!(
        message(json!({"mode": "parallel",
                       "yAxis": {"quantity": "controlRate", "values": [1], "from": 1}})),
        "yAxis must be either `values` or `from`, `to` and `count`, got both"
    );
    assert!(message(
        json!({"mode": "parallel", "yAxis": {"quantity": "sampleRate", "values": [1]}})
    )
    .starts_with("yAxis.quantity: unknown variant `sampleRate`"));
    assert!(message(
        json!({"mode": "parallel", "steps": {"min": 0.1, "max": 1, "count": 2},
                           "yAxis": {"quantity": "controlRate", "values": [100]}})
    )
    .starts_with("steps: must be absent with a yAxis"));
    assert!(
        message(json!({"mode": "parallel", "step": 0.5})).starts_with("step: only with a yAxis")
    );
    assert_eq!(
        message(json!({"mode": "parallel", "step": 7,
                       "yAxis": {"quantity": "controlRate", "values": [100]}})),
        "step must be > 0 and ≤ 6.283185, got 7"
    );
    // The Nyquist rule of the filter is checked against each row's rate.
    assert_eq!(
        message(
            json!({"mode": "parallel", "encoder": 4096, "velocityFilterHz": 50,
                       "yAxis": {"quantity": "controlRate", "values": [100, 200]}})
        ),
        "velocityFilterHz must be < controlRate/2 = 50 Hz (the Nyquist rate), got 50"
    );
}

/// Runs `sepa sweep FILE --svg OUT` on `input`; returns the SVG text.
fn cli_svg(name: &str, input: &serde_json::Value, extra: &[&str]) -> String {
    let dir = std::env::temp_dir().join(format!("sepa-axis-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (file, svg) = (
        dir.join(format!("{name}.json")),
        dir.join(format!("{name}.svg")),
    );
    std::fs::write(&file, input.to_string()).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_sepa"))
        .arg("sweep")
        .arg(&file)
        .args(["--svg", svg.to_str().unwrap()])
        .args(extra)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::read_to_string(&svg).unwrap()
}

#[test]
fn cli_svg_labels_the_rate_axis_on_a_log_scale() {
    let input = json!({"mode": "parallel", "d0": {"min": -3, "max": 3, "count": 3},
                       "samples": 101, "tEnd": 4,
                       "yAxis": {"quantity": "controlRate", "values": [50, 200, 1000]}});
    let text = cli_svg("rate", &input, &["--map-scale", "per"]);
    assert!(text.contains("control rate (Hz)"), "the axis is named");
    assert!(
        text.contains("and the control rate"),
        "the title says what the rows vary"
    );
    // Log ticks 50 … 1000: 100 and 1000 are labelled, 600 (a linear tick) is not.
    assert!(text.contains(">\n100\n</text>") && text.contains(">\n1000\n</text>"));
    assert!(!text.contains(">\n600\n</text>"));
    // Per map: a colour bar headed "%" beside each of the two maps.
    assert_eq!(text.matches(">\n%\n</text>").count(), 2);
}

#[test]
fn a_failing_cell_names_its_row() {
    // Unfiltered, a difference of 256 counts at 500 Hz is a q̇ estimate of ±12 rad/s per count,
    // and NPD's Ω = 1 + exp(−k(λ|e| − |q̇|)) multiplies Kv by e²⁴: the serial loop blows up.
    let mut sweep = Sweep {
        d0: Axis {
            min: -PI,
            max: -PI,
            count: 1,
        },
        ..rows_of(Mode::Serial, Quantity::Encoder, &[256.0])
    };
    sweep.study.base = sepa::Scenario {
        control_rate: Some(500.0),
        ..Sweep::new(Mode::Serial).study.base
    };
    sweep.study.set_laws(&[sepa::controller::Law::Npd]);
    let text = sweep.run().unwrap_err().to_string();
    assert!(
        text.starts_with("npd cell d0 = -3.141592653589793 rad, step = 1 rad, encoder = 256: "),
        "{text}"
    );
}
