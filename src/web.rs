//! The wasm facade: the only module that speaks `wasm_bindgen`, `JsValue`, `serde_wasm_bindgen`
//! or `web_sys`. It converts, delegates to the pure core and returns `Result<_, Thrown>`, so
//! every failure reaches JS as a real `Error` with the same message as the CLI.
//!
//! Exports (JS names):
//! - `simulate(scenario)` — SPEC §6: a scenario object or an array of them → the result object
//!   (or array). Per-sample series are `Float64Array`s.
//!   Each result also has `endEffector` (`{x, y}`, `Float64Array`s, m) and `singularity`
//!   (`{min, tMin, crossings, pathCrossings}`) of the linkage inferred from eq. 9
//!   ([`crate::linkage`]).
//! - `Playground` — the page's engine: `compute(spec)` runs an experiment (the page's state,
//!   [`crate::experiment::ExperimentSpec`]) and keeps it (its rows carry each run's
//!   `singularity`); `draw(chart, canvas, scale, legend?)` draws a chart of the kept result
//!   without re-simulating and returns its layout (below), with `legend === false` leaving the
//!   steps' and contenders' entries out of the chart's legend (the page shows them once, above
//!   the charts); `drawRobot(canvas, scale, focus, legend?)` draws `robot` with `focus` (a
//!   contender's index in the line-up, or a law name: its first contender) in full and the other
//!   contenders ghosted; `runCount()` and `series(index)` give run `index` (rows' order) as a
//!   `simulate` result plus `law`, `contender`, `contenderIndex` and `step`, and `sampleAt(index, i)`
//!   its values at sample `i` alone (`{t, samples, q, qdot, e, u, omega, motors}`), for overlays; `csv()` exports its trajectories; `svg(chart, width, height)`
//!   returns the chart as an SVG document.
//!   The spec's line-up is either the legacy `controllers: ["npd", "pd"]` (1 to 6 laws, each
//!   once, all with the spec's shared gains) or `contenders: [{law, label?, kp?, kv?, lambda?,
//!   k?, ki?, omega0?, eMax?, dkp?, dkv?, eSwitch?, beta?, e0?}]` (1 to 6, each law with its own
//!   gains, a field left out taking the shared one; [`crate::contender`]), which replaces
//!   `controllers` when given. The spec also takes the shared law parameters (`ki`, `omega0`,
//!   `eMax`, `dkp`, `dkv`, `eSwitch`, `beta`, `e0`) and the inputs (`reference`,
//!   `disturbances`, `load`, SPEC §11) and the real-time controller (`torqueLimit`,
//!   `controlRate`, `delay`, `encoder`, `velocityFilterHz`, SPEC §12). The rows returned are
//!   `[{law, contender, step, metrics, torque, stats, singularity}]` (`torque.saturated`, per
//!   motor the fraction of the run at its limit, with a `torqueLimit`), line-up-major;
//!   `contender` is the label (default the law's name). The charts style runs by contender: the
//!   first solid, the second dashed, then dotted, dash-dot, long dashes, dash-dot-dot
//!   ([`crate::charts::style::contender_dash`]).
//! - `contenderDash(index, width)` — contender `index`'s dash pattern in the charts (CSS px on/off
//!   lengths; `undefined` for solid), for the page's one legend.
//! - `linkagePose(mode, q, robot?)` → `{A, B, C, D, P}` (`[x, y]` in m; the arm's base A = B,
//!   elbow C = D, tip P) and `inverseKinematics(mode, p, qNear, robot?)` → `{q, p, clamped}`
//!   (elbow side of `qNear` kept; out of reach clamped just inside the reach): the forward and
//!   inverse kinematics for the page's robot overlay and drag, with the scenario's optional
//!   `robot` object (SPEC §17); `robotDefaults(mode)` that object with every parameter at its
//!   default, and `criticallyDampedKv(mode, kp, robot?)` the preset's Kv ([`robot`]).
//! - `sweep(spec, progress)` — the uniformity map ([`crate::sweep`]): per law (or contender:
//!   the sweep spec takes `controllers` or `contenders` as the experiment does, and the law
//!   parameters), flat row-major `Float64Array`s of worst overshoot, settling time (NaN where
//!   unsettled), peak torque and extra crossings, with the map's `controller` and `contender`
//!   names and `failed`, `[{index, message}]`: the cells whose run failed (their overshoot and
//!   peak torque NaN), an empty list when none did.
//!   The page runs it in a module Web Worker with its own wasm instance.
//! - `design(spec, progress)` — the gain design of SPEC §13 ([`crate::design`]): the answer as a
//!   plain object (`gains`, `worst`, `verified`, `feasible`, `verifiedFeasible`, `history`,
//!   `stats`; `settlingTime` null where a cell never settles). `progress(evaluations, budget,
//!   bestSoFar)` is called every 5 evaluations and after the last; returning `false` (or
//!   throwing) cancels with `design cancelled after …`.
//! - `toQuery(state)` and `fromQuery(search)` — the permalink grammar ([`crate::permalink`]):
//!   the page's view state as its query string, and a query read back as `{state, refusals,
//!   given}`.
//! - `drawUniformity(canvas, result, scale, colours?)` — draws such a result (as returned by
//!   `sweep`, possibly posted from a worker), one heat map per contender on one colour scale
//!   (`"shared"`, the default) or one per map (`"per"`), and returns where each heat map
//!   landed (with its row edges in pixels), for hit-testing.
//!
//! **Layout** (what `draw` and `drawRobot` return, for overlays drawn over a chart such as the
//! time cursor): `{panels: [{x, y, width, height, xRange: [lo, hi], yRange: [lo, hi], yLog?,
//! joint?, motor?}], subtitle: [line, …]}`, one entry per plotting panel left to right
//! ([`crate::charts::layout`]), and the subtitle's lines under them as drawn.
//! (x, y) is the plotting rectangle's top-left corner in canvas (device) pixels; a data point
//! (u, v) is at the pixel `x + (u − xRange[0]) / (xRange[1] − xRange[0]) · width`,
//! `y + height − (v − yRange[0]) / (yRange[1] − yRange[0]) · height` (with log10 of v and of the
//! range's ends when `yLog` is true). `joint` (0 or 1) marks a per-joint panel, `motor` (`"A"`,
//! `"B"`, `"C"`) a torque panel. The robot's one panel has equal scaling (metres per pixel the
//! same on both axes).
//!
//! `Playground.svg` draws through plotters' SVG backend: every chart is instantiated a second
//! time, for the second backend, which the page's wasm pays for in size.
//!
//! **Two modules.** `sweep`, `design`, `drawUniformity`, `Playground.exportController` and
//! `Playground.svg` are compiled only with the crate's feature `full` (a default feature). The
//! page's first plot needs none of them: it loads the module built without it
//! (`www/pkg/sepa_lite.js`), and the full one (`www/pkg/sepa.js`) in its workers and, on the main
//! thread, when it draws a map or writes a file (`www/wasm.js`). The same code, so the same
//! numbers, in both.
//!
//! Charts are drawn on a canvas through [`canvas::BatchedCanvas`], which strokes each run of
//! same-style paths as one canvas path: far fewer canvas calls per frame.

use crate::charts::{self, Chart};
use crate::experiment::{self, ExperimentResult};
use crate::simulation::{Output, SimResult};
use js_sys::{Array, Float64Array};
use plotters::prelude::IntoDrawingArea;
use serde::Serialize;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::HtmlCanvasElement;

mod canvas;
#[cfg(feature = "full")]
mod files;
mod link;
mod robot;
mod thrown;
#[cfg(feature = "full")]
mod workspace;
use canvas::BatchedCanvas;
pub use link::{from_query, to_query};
pub use robot::{critically_damped_kv, inverse_kinematics, linkage_pose};
pub use thrown::Thrown;
use thrown::{js_error, set, thrown, to_json};
#[cfg(feature = "full")]
pub use workspace::{design, draw_uniformity, sweep, sweep_from_js};

/// Installs the panic hook once, when the module is instantiated (a panic is a bug; the hook
/// only makes its message readable in the console).
#[wasm_bindgen(start)]
pub fn start() {
    #[cfg(feature = "console_error_panic_hook")]
    console_error_panic_hook::set_once();
}

fn serialize<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, Thrown> {
    let serializer = serde_wasm_bindgen::Serializer::json_compatible();
    value.serialize(&serializer).map_err(js_error)
}

/// The JS shape of a [`SimResult`] (SPEC §6): the series as `Float64Array`s, passed through serde
/// untouched (`preserve`), so that the whole object is built by one serializer, whose cached
/// property names spare decoding ~17 strings a call.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct JsResult<'a> {
    #[serde(with = "serde_wasm_bindgen::preserve")]
    t: JsValue,
    #[serde(with = "serde_wasm_bindgen::preserve")]
    q: JsValue,
    #[serde(with = "serde_wasm_bindgen::preserve")]
    qdot: JsValue,
    #[serde(with = "serde_wasm_bindgen::preserve")]
    e: JsValue,
    #[serde(with = "serde_wasm_bindgen::preserve")]
    u: JsValue,
    #[serde(with = "serde_wasm_bindgen::preserve")]
    omega: JsValue,
    #[serde(with = "serde_wasm_bindgen::preserve")]
    lyapunov: JsValue,
    motors: JsMotors<'a>,
    metrics: &'a [Option<crate::metrics::StepMetrics>; 2],
    torque: &'a crate::metrics::TorqueStats,
    stats: &'a crate::integrator::Stats,
    end_effector: JsEndEffector,
    singularity: &'a crate::linkage::Singularity,
    events: &'a [crate::segments::Event],
}

/// The end effector P(t) as `Float64Array`s.
#[derive(Serialize)]
struct JsEndEffector {
    #[serde(with = "serde_wasm_bindgen::preserve")]
    x: JsValue,
    #[serde(with = "serde_wasm_bindgen::preserve")]
    y: JsValue,
}

/// The motor torques as `Float64Array`s, keyed by the mode's motor names (`A`, `B`, `C`; the
/// arm's `shoulder`, `elbow`).
struct JsMotors<'a>(&'a [&'static str], Vec<JsValue>);

impl Serialize for JsMotors<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        /// A JS value passed through the serializer untouched.
        struct Preserved<'v>(&'v JsValue);
        impl Serialize for Preserved<'_> {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                serde_wasm_bindgen::preserve::serialize(self.0, s)
            }
        }
        let mut map = serializer.serialize_map(Some(self.1.len()))?;
        for (name, value) in self.0.iter().zip(&self.1) {
            map.serialize_entry(name, &Preserved(value))?;
        }
        map.end()
    }
}

/// One sample of a run ([`Playground::sample_at`]).
#[derive(Serialize)]
struct JsSample {
    t: f64,
    samples: usize,
    q: [f64; 2],
    qdot: [f64; 2],
    e: [f64; 2],
    u: [f64; 2],
    omega: [f64; 2],
    motors: crate::metrics::Motors<f64>,
}

/// A result object of SPEC §6 with typed arrays for the series.
///
/// The series (seventeen for the SEPA, sixteen for the arm's two motors) are views of one
/// `Float64Array` (t, q, q̇, e, u, Ω, V, the motors' τ, then the end effector's x and y, in
/// turn), filled from wasm memory: V8's allocation of a typed array has a fixed part whatever
/// its size, so one buffer costs less than one per series. A joint pair is an `Array` of length
/// 2 set in place, which V8 builds faster than `Array.of` (both measured by
/// `benches/wasm_call_parts.mjs`, docs/performance.md).
fn result_to_js(r: &SimResult) -> Result<JsValue, Thrown> {
    /// Series per result besides the motors': t, 2 × (q, q̇, e, u, Ω), V, P's x and y.
    const SERIES: usize = 14;
    let n = r.t.len();
    let all = Float64Array::new_with_length(((SERIES + r.motors.len()) * n) as u32);
    let mut next = 0;
    let mut series = |values: &[f64]| -> JsValue {
        // Every series has one value per sample (SPEC §6).
        debug_assert_eq!(values.len(), n);
        let view = all.subarray(next, next + n as u32);
        view.copy_from(&values[..n]);
        next += n as u32;
        view.into()
    };
    let t = series(&r.t);
    let mut per_joint = |values: &[Vec<f64>; 2]| -> JsValue {
        let first = series(&values[0]);
        let pair = Array::new_with_length(2);
        pair.set(0, first);
        pair.set(1, series(&values[1]));
        pair.into()
    };
    let (q, qdot, e, u, omega) = (
        per_joint(&r.q),
        per_joint(&r.qdot),
        per_joint(&r.e),
        per_joint(&r.u),
        per_joint(&r.omega),
    );
    let lyapunov = series(&r.lyapunov);
    let motors: Vec<JsValue> = r.motors.values().iter().map(|m| series(m)).collect();
    serialize(&JsResult {
        t,
        q,
        qdot,
        e,
        u,
        omega,
        lyapunov,
        motors: JsMotors(r.motors.names(), motors),
        metrics: &r.metrics,
        torque: &r.torque,
        stats: &r.stats,
        end_effector: JsEndEffector {
            x: series(&r.end_effector.x),
            y: series(&r.end_effector.y),
        },
        singularity: &r.singularity,
        events: &r.events,
    })
}

/// Simulates a scenario object, or an array of them in order (SPEC §6).
///
/// # Errors
/// An `Error` whose message is the CLI's: the field path and value for invalid input, what
/// happened and when for a numerical failure.
#[wasm_bindgen]
pub fn simulate(scenario: JsValue) -> Result<JsValue, Thrown> {
    match crate::run_json(to_json(scenario)?).map_err(thrown)? {
        Output::One(r) => result_to_js(&r),
        Output::Many(v) => {
            let out = Array::new_with_length(v.len() as u32);
            for (i, r) in v.iter().enumerate() {
                out.set(i as u32, result_to_js(r)?);
            }
            Ok(out.into())
        }
    }
}

/// One row of the metrics table: a run's law, step and per-joint metrics.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct Row<'a> {
    law: &'static str,
    contender: &'a str,
    step: f64,
    metrics: &'a [Option<crate::metrics::StepMetrics>; 2],
    torque: &'a crate::metrics::TorqueStats,
    stats: &'a crate::integrator::Stats,
    singularity: &'a crate::linkage::Singularity,
}

/// The page's engine: one computed experiment, drawn and exported on demand.
#[wasm_bindgen]
#[derive(Default)]
pub struct Playground {
    result: Option<ExperimentResult>,
}

#[wasm_bindgen]
impl Playground {
    /// An engine with nothing computed yet.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Playground {
        Playground::default()
    }

    /// Validates and runs an experiment spec (`{mode, controllers | contenders, kp, kv, lambda,
    /// k, ki, …, q0, direction, steps, tEnd, reference, disturbances, load, …}`, see the module
    /// doc), keeps it, and returns its metrics rows `[{law, contender, step, metrics, torque,
    /// stats, singularity}]` in line-up-major, step order.
    ///
    /// # Errors
    /// An `Error` naming the field (`steps[2] must be …`) or the failed run (`PD, step 4 rad:
    /// integration failed: …`); the previous result is kept.
    pub fn compute(&mut self, spec: JsValue) -> Result<JsValue, Thrown> {
        let experiment = experiment::parse(to_json(spec)?).map_err(thrown)?;
        let result = experiment.run().map_err(thrown)?;
        let rows: Vec<Row> = result
            .runs
            .iter()
            .map(|r| Row {
                law: r.law.name(),
                contender: &r.contender,
                step: r.step,
                metrics: &r.result.metrics,
                torque: &r.result.torque,
                stats: &r.result.stats,
                singularity: &r.result.singularity,
            })
            .collect();
        let rows = serialize(&rows)?;
        self.result = Some(result);
        Ok(rows)
    }

    fn kept(&self) -> Result<&ExperimentResult, Thrown> {
        self.result
            .as_ref()
            .ok_or_else(|| Thrown::new("nothing computed yet: call compute(spec) first"))
    }

    /// Draws `chart` (`response`, `torque`, `phase`, `omega`, `lyapunov`, `robot`) of the kept
    /// result on `canvas`, whose backing store is already sized in device pixels; `scale` is
    /// `devicePixelRatio`. Returns the chart's layout `{panels: [{x, y, width, height, xRange,
    /// yRange, yLog?, joint?, motor?}], subtitle}` in canvas pixels (see the module doc); `robot` is drawn
    /// with the first contender focused. `legend` false (default true) leaves the steps' and
    /// contenders' entries out of the chart's legend.
    ///
    /// # Errors
    /// An unknown chart name, nothing computed yet, or a drawing failure.
    pub fn draw(
        &self,
        chart: &str,
        canvas: HtmlCanvasElement,
        scale: f64,
        legend: Option<bool>,
    ) -> Result<JsValue, Thrown> {
        let chart = parse_chart(chart)?;
        let backend = BatchedCanvas::new(canvas)
            .ok_or_else(|| Thrown::new("the canvas has no 2D context"))?;
        let options = charts::Options {
            scale,
            legend: legend.unwrap_or(true),
            ..charts::Options::default()
        };
        let layout =
            charts::draw_with_layout(&backend.into_drawing_area(), chart, self.kept()?, &options)
                .map_err(js_error)?;
        serialize(&layout)
    }

    /// Draws the `robot` chart with the paths of `focus` in full and the other contenders' as
    /// ghosts; returns its layout as [`Playground::draw`] does. `focus` is a contender's index in
    /// the line-up (a number) or a law name (`npd`, `pd`, …: its first contender); `legend` as
    /// in [`Playground::draw`].
    ///
    /// # Errors
    /// An index beyond the line-up, an unknown law, nothing computed yet, or a drawing failure.
    #[wasm_bindgen(js_name = drawRobot)]
    pub fn draw_robot(
        &self,
        canvas: HtmlCanvasElement,
        scale: f64,
        focus: JsValue,
        legend: Option<bool>,
    ) -> Result<JsValue, Thrown> {
        let result = self.kept()?;
        let focus = robot_focus(result, &focus)?;
        let options = charts::Options {
            scale,
            legend: legend.unwrap_or(true),
            ..charts::Options::default()
        };
        let backend = BatchedCanvas::new(canvas)
            .ok_or_else(|| Thrown::new("the canvas has no 2D context"))?;
        let root = backend.into_drawing_area();
        let (layout, subtitle) = charts::with_subtitle(&root, result, &options, |area| {
            charts::robot::draw_contender(area, result, &options, focus)
        })
        .map_err(js_error)?;
        serialize(&charts::layout::Layout { subtitle, ..layout })
    }

    /// The number of kept runs (rows of `compute`, law-major then step order).
    #[wasm_bindgen(js_name = runCount)]
    pub fn run_count(&self) -> usize {
        self.result.as_ref().map_or(0, |r| r.runs.len())
    }

    /// The number of contenders in the kept result's line-up (0 before a compute): the focus
    /// `drawRobot` takes is an index below it.
    #[wasm_bindgen(js_name = contenderCount)]
    pub fn contender_count(&self) -> usize {
        self.result
            .as_ref()
            .map_or(0, |r| r.experiment.study.lineup.len())
    }

    /// Run `index` of the kept result (the order of `compute`'s rows) as `simulate` returns a
    /// result (`t`, `q`, `qdot`, `e`, `u`, `omega`, `motors`, …, `endEffector` as `Float64Array`s,
    /// `singularity`), plus its `law` and `step`: what the page's overlays (the time cursor, the
    /// live robot pose) read, without re-simulating.
    ///
    /// # Errors
    /// Nothing computed yet, or an index beyond the runs.
    pub fn series(&self, index: usize) -> Result<JsValue, Thrown> {
        let result = self.kept()?;
        let run = result.runs.get(index).ok_or_else(|| {
            Thrown::new(&format!(
                "run index must be below {}, got {index}",
                result.runs.len()
            ))
        })?;
        let out = result_to_js(&run.result)?;
        set(
            out.unchecked_ref(),
            "law",
            &JsValue::from_str(run.law.name()),
        );
        set(
            out.unchecked_ref(),
            "contender",
            &JsValue::from_str(&run.contender),
        );
        set(
            out.unchecked_ref(),
            "contenderIndex",
            &JsValue::from_f64(run.contender_index as f64),
        );
        set(out.unchecked_ref(), "step", &JsValue::from_f64(run.step));
        Ok(out)
    }

    /// Run `index`'s values at sample `i` alone: `{t, samples, q, qdot, e, u, omega, motors:
    /// {A, B, C}}` (`samples` the run's sample count; the pairs per joint), what the time cursor
    /// reads of every run at each of its frames. [`Playground::series`] copies the whole run:
    /// for the 40 runs of a 20-step, two-law view that took 9–15 ms per recompute in Chromium.
    ///
    /// # Errors
    /// Nothing computed yet, an index beyond the runs, or a sample beyond the run's.
    #[wasm_bindgen(js_name = sampleAt)]
    pub fn sample_at(&self, index: usize, i: usize) -> Result<JsValue, Thrown> {
        let result = self.kept()?;
        let runs = result.runs.len();
        let run = result
            .runs
            .get(index)
            .ok_or_else(|| Thrown::new(&format!("run index must be below {runs}, got {index}")))?;
        let r = &run.result;
        let samples = r.t.len();
        if i >= samples {
            return Err(Thrown::new(&format!(
                "sample index must be below {samples}, got {i}"
            )));
        }
        let pair = |v: &[Vec<f64>; 2]| [v[0][i], v[1][i]];
        serialize(&JsSample {
            t: r.t[i],
            samples,
            q: pair(&r.q),
            qdot: pair(&r.qdot),
            e: pair(&r.e),
            u: pair(&r.u),
            omega: pair(&r.omega),
            motors: r.motors.map(|m| m[i]),
        })
    }

    /// The kept trajectories as CSV (see `ExperimentResult::to_csv`).
    ///
    /// # Errors
    /// Nothing computed yet.
    pub fn csv(&self) -> Result<String, Thrown> {
        Ok(self.kept()?.to_csv())
    }
}

/// The contender `focus` names in `result`'s line-up: an index (a whole number below the
/// line-up's length) or a law name (its first contender; the first contender when none has it).
fn robot_focus(result: &ExperimentResult, focus: &JsValue) -> Result<usize, Thrown> {
    let count = result.experiment.study.lineup.len();
    if let Some(i) = focus.as_f64() {
        if i.fract() == 0.0 && i >= 0.0 && i < count as f64 {
            return Ok(i as usize);
        }
        return Err(Thrown::new(&format!(
            "focus must be a contender index below {count}, got {i}"
        )));
    }
    let name = focus.as_string().unwrap_or_default();
    let law: crate::controller::Law = serde_json::from_value(serde_json::Value::from(name))
        .map_err(|e| Thrown::new(&format!("focus: {e}")))?;
    Ok(result
        .experiment
        .study
        .lineup
        .iter()
        .position(|c| c.law == law)
        .unwrap_or(0))
}

/// The dash pattern of contender `index` (0-based, in line-up order) for a line `width` CSS
/// pixels wide, as on/off lengths in CSS pixels (an SVG `stroke-dasharray`), or `undefined` for
/// the first contender's solid line: the page's legend draws the charts' line styles from it.
#[wasm_bindgen(js_name = contenderDash)]
pub fn contender_dash(index: usize, width: f64) -> Option<Vec<f64>> {
    charts::style::contender_dash(index).pattern(width)
}

fn parse_chart(name: &str) -> Result<Chart, Thrown> {
    name.parse::<Chart>().map_err(js_error)
}

/// The one description of the laws, modes, scenario fields, charts and limits (SPEC §20), as
/// `sepa schema` prints it ([`crate::schema::Schema`]): `{laws: [{name, label, legend,
/// equation, omega, doc, paper, integral, switches, parameters: [{name, label, unit, default,
/// bounds, rule, perJoint, shared, doc}]}], modes: [{name, motors: [{name, active}], robot}],
/// fields: [{name, type, default, required, unit, doc, law?, values?}], charts, limits}`.
///
/// # Errors
/// None in practice (the description is static); a serialisation failure would be thrown.
#[wasm_bindgen]
pub fn schema() -> Result<JsValue, Thrown> {
    serialize(&crate::schema::schema())
}
