//! The permalink grammar: the page's view state ([`ViewState`]) as a readable query string
//! (`?mode=serial&controller=both&kp=9,9&steps=0.5,1&tend=10`, SPEC §8 and §14) and back. The
//! page writes its address with [`to_query`] and reads a link with [`from_query`] (both through
//! the wasm facade: `toQuery(state)`, `fromQuery(search)`); `sepa figures --link QUERY` reads
//! the same grammar with [`parse`], so the CLI draws what the page showed.
//!
//! The parameters, in the order [`to_query`] writes them:
//! - `mode=parallel|redundant|serial|arm`;
//! - the line-up: `controller=npd|pd|both` when it is one of those presets (the links made before
//!   the contenders read as they did), else one parameter set per contender, `c1=npd&c2=pd&
//!   c2.kv=9,9&c2.label=PD%2C%20Kv·2` (`cN.<JSON name>`: a law parameter of that contender's law,
//!   two numbers, or `label`, text); a link with `cN` wins over its `controller=`;
//! - the shared gains `kp`, `kv`, `lambda`, `k` (two numbers each), `steps` (1 to 20 numbers),
//!   `direction`, `q0`, `tend`;
//! - the robot's own parameters of SPEC §17, the mode's given ones: `robot.inertia=1.7,1.6`,
//!   `robot.masses=2,1`, `robot.gravity=1.62`, and `gravityCompensation=false` (the arm's only);
//! - the real-time controller of SPEC §12 by its JSON names: `torqueLimit=20,20,20` (one per
//!   motor of the mode),
//!   `controlRate=500`, `encoder=4096`, `velocityFilterHz=50`, `delay=1` (only what is on);
//! - the inputs of SPEC §11: `reference=doublePulse&width=0.5&gap=0.5`, `load=1,-0.5`,
//!   `disturbances=t,duration,u1,u2` (one pulse; only what differs from the default);
//! - the layout: `embed=1` (the plots without the controls), `view=NAME` (one chart alone:
//!   `response`, `torque`, `phase`, `omega`, `lyapunov`, `robot`, `map`), and the map's own
//!   choices `mapScale=per`, `mapDirection=1,1`, `mapAxis=controlRate` (each left out at its
//!   default).
//!
//! Numbers are written in JavaScript's shortest round-trip form, so every digit survives a link;
//! reading one, a broken parameter keeps its default and is reported as a [`Refusal`] naming the
//! view state's field (`kp`, `contenders[2].kv`), which the page shows beside that field.

mod read;
pub mod text;

use crate::contender::Contender;
use crate::controller::{npd, Law, ParamId, KP, KV};
use crate::experiment::{self, Experiment, DEFAULT_DIRECTION, DEFAULT_STEPS};
use crate::robot::{Mode, RobotFields};
use crate::scenario::{Disturbance, Reference, ScenarioError};
use serde::{Deserialize, Serialize};
use serde_json::{json, Map, Value};
use std::collections::BTreeMap;
use text::{encode_component, js_number};

pub use read::from_query;

/// The names `view=` takes: each chart's, then the map's.
pub const VIEWS: [&str; 7] = [
    "response", "torque", "phase", "omega", "lyapunov", "robot", "map",
];
/// The map's colour scales (`mapScale=`), the default first.
pub const MAP_SCALES: [&str; 2] = ["shared", "per"];
/// The map's step directions (`mapDirection=`): the form's (the default), or one of these.
pub const MAP_DIRECTIONS: [&str; 7] = ["form", "1,1", "1,-1", "-1,1", "-1,-1", "1,0", "0,1"];
/// The map's rows (`mapAxis=`): the step magnitude (the default) or a real-time quantity.
pub const MAP_AXES: [&str; 4] = ["step", "controlRate", "encoder", "torqueLimit"];
/// The line-ups `controller=` stands for.
pub const PRESETS: [(&str, &[Law]); 3] = [
    ("npd", &[Law::Npd]),
    ("pd", &[Law::Pd]),
    ("both", &[Law::Npd, Law::Pd]),
];

/// The page's view state: what a permalink holds, what the page computes and shows. JSON
/// (camelCase, unknown fields refused, every field optional with its default) is the page's
/// `state` object.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields, default)]
pub struct ViewState {
    /// The robot's mode.
    pub mode: Mode,
    /// The line-up, 1 to 6 contenders (the core's Contender JSON).
    pub contenders: Vec<Contender>,
    /// Shared Kp (N·m/rad).
    pub kp: [f64; 2],
    /// Shared Kv (N·m·s/rad).
    pub kv: [f64; 2],
    /// Shared λ (1/s).
    pub lambda: [f64; 2],
    /// Shared k (s/rad).
    pub k: [f64; 2],
    /// Step magnitudes m (rad).
    pub steps: Vec<f64>,
    /// Step direction per joint.
    pub direction: [f64; 2],
    /// Initial angles (rad).
    pub q0: [f64; 2],
    /// Simulated time (s): the experiment's `tEnd`.
    pub tend: f64,
    /// The robot's given parameters (SPEC §17), each absent one at the mode's default.
    pub robot: RobotFields,
    /// Whether the laws add G(q) (SPEC §17; the arm's, true by default).
    pub gravity_compensation: bool,
    /// Motor torque limits (N·m), one per motor of the mode, or none (SPEC §12).
    pub torque_limit: Option<Vec<f64>>,
    /// The sampled law's rate (Hz), or a continuous law.
    pub control_rate: Option<f64>,
    /// Control periods of delay.
    pub delay: u32,
    /// Encoder counts per revolution, or an exact measurement.
    pub encoder: Option<u32>,
    /// The velocity filter's corner (Hz), or none.
    pub velocity_filter_hz: Option<f64>,
    /// The reference (SPEC §11).
    pub reference: Reference,
    /// Constant load per joint (N·m).
    pub load: [f64; 2],
    /// Disturbance pulses (the page holds at most one).
    pub disturbances: Vec<Disturbance>,
    /// The plots without the controls.
    pub embed: bool,
    /// One chart (or the robot, or the map) alone, by its [`VIEWS`] name.
    pub view: Option<String>,
    /// The map's colour scale ([`MAP_SCALES`]).
    pub map_scale: String,
    /// The map's step direction ([`MAP_DIRECTIONS`]).
    pub map_direction: String,
    /// The map's rows ([`MAP_AXES`]).
    pub map_axis: String,
}

impl Default for ViewState {
    /// The page's first view: parallel mode, NPD against PD with the paper's gains, the default
    /// steps, nothing of SPEC §11–§12 on.
    fn default() -> Self {
        ViewState {
            mode: Mode::Parallel,
            contenders: vec![Contender::of(Law::Npd), Contender::of(Law::Pd)],
            kp: KP.parameter().default,
            kv: KV.parameter().default,
            lambda: npd::LAMBDA.parameter().default,
            k: npd::K.parameter().default,
            steps: DEFAULT_STEPS.to_vec(),
            direction: DEFAULT_DIRECTION,
            q0: [0.0, std::f64::consts::FRAC_PI_2],
            tend: 10.0,
            robot: RobotFields::default(),
            gravity_compensation: true,
            torque_limit: None,
            control_rate: None,
            delay: 0,
            encoder: None,
            velocity_filter_hz: None,
            reference: Reference::Step,
            load: [0.0; 2],
            disturbances: Vec::new(),
            embed: false,
            view: None,
            map_scale: MAP_SCALES[0].into(),
            map_direction: MAP_DIRECTIONS[0].into(),
            map_axis: MAP_AXES[0].into(),
        }
    }
}

/// A parameter of a link that was not taken as given: the view state's field it was for (`kp`,
/// `contenders[1].kv`, `reference.width`, or `""` for a parameter the grammar does not know),
/// the parameter (`c2.kv`), what was wrong, and what the view holds instead.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Refusal {
    /// The view state's field, as a path.
    pub path: String,
    /// The query parameter's name as the link has it.
    pub param: String,
    /// What was wrong: `the link's kp=“9,x” is not two numbers (“x” is not a number)`.
    pub text: String,
    /// What the view holds instead: `using the default`, `using npd`, `ignored`.
    pub fallback: String,
}

impl Refusal {
    /// The page's message: what was wrong, then what was done (`…; using the default`).
    pub fn message(&self) -> String {
        format!("{}; {}", self.text, self.fallback)
    }
}

/// What a link reads as: the view state, and each parameter it did not take as given.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Reading {
    /// The view state, every refused parameter at its fallback.
    pub state: ViewState,
    /// The parameters refused, in the order the page reads them.
    pub refusals: Vec<Refusal>,
    /// Each parameter the link gives, decoded, at its first occurrence (`q0` → `99.9,0`): what
    /// a message about a linked value the core refuses quotes.
    pub given: BTreeMap<String, String>,
}

/// The JSON names of every law parameter a contender may set, in the order a link writes them
/// (the registry's: Kp, Kv, then each law's own).
pub fn parameter_names() -> Vec<&'static str> {
    ParamId::all().map(ParamId::name).collect()
}

/// The `controller=` preset a line-up is, if any: each contender its law alone, the laws one
/// of [`PRESETS`].
pub fn preset_of(contenders: &[Contender]) -> Option<&'static str> {
    if contenders.iter().any(|c| *c != Contender::of(c.law)) {
        return None;
    }
    let laws: Vec<Law> = contenders.iter().map(|c| c.law).collect();
    PRESETS
        .iter()
        .find(|(_, preset)| *preset == laws.as_slice())
        .map(|(name, _)| *name)
}

fn numbers(values: &[f64]) -> String {
    values
        .iter()
        .map(|&v| js_number(v))
        .collect::<Vec<_>>()
        .join(",")
}

/// The query string of a view state (with its `?`): every field the page shows, in a fixed
/// order, numbers so that they read back exactly.
pub fn to_query(state: &ViewState) -> String {
    let mut parts = vec![format!("mode={}", state.mode.name())];
    let preset = preset_of(&state.contenders);
    if let Some(preset) = preset {
        parts.push(format!("controller={preset}"));
    }
    for (name, values) in [
        ("kp", &state.kp[..]),
        ("kv", &state.kv[..]),
        ("lambda", &state.lambda[..]),
        ("k", &state.k[..]),
        ("steps", &state.steps[..]),
        ("direction", &state.direction[..]),
        ("q0", &state.q0[..]),
    ] {
        parts.push(format!("{name}={}", numbers(values)));
    }
    parts.push(format!("tend={}", js_number(state.tend)));
    if preset.is_none() {
        for (i, c) in state.contenders.iter().enumerate() {
            let n = i + 1;
            parts.push(format!("c{n}={}", c.law.name()));
            for id in ParamId::all() {
                if let Some(pair) = c.get(id) {
                    parts.push(format!("c{n}.{}={}", id.name(), numbers(&pair)));
                }
            }
            if let Some(label) = &c.label {
                parts.push(format!("c{n}.label={}", encode_component(label)));
            }
        }
    }
    for &name in RobotFields::names(state.mode) {
        if let Some(v) = state.robot.get(name) {
            parts.push(format!("robot.{name}={}", numbers(&v)));
        }
    }
    if state.mode == Mode::Arm && !state.gravity_compensation {
        parts.push("gravityCompensation=false".into());
    }
    if let Some(limit) = &state.torque_limit {
        parts.push(format!("torqueLimit={}", numbers(limit)));
    }
    if let Some(rate) = state.control_rate {
        parts.push(format!("controlRate={}", js_number(rate)));
    }
    if let Some(counts) = state.encoder {
        parts.push(format!("encoder={counts}"));
    }
    if let Some(hz) = state.velocity_filter_hz {
        parts.push(format!("velocityFilterHz={}", js_number(hz)));
    }
    if state.delay != 0 {
        parts.push(format!("delay={}", state.delay));
    }
    if let Reference::DoublePulse { width, gap } = state.reference {
        parts.push("reference=doublePulse".into());
        parts.push(format!("width={}", js_number(width)));
        parts.push(format!("gap={}", js_number(gap)));
    }
    if state.load.iter().any(|&v| v != 0.0) {
        parts.push(format!("load={}", numbers(&state.load)));
    }
    if let Some(p) = state.disturbances.first() {
        let values = [p.t, p.duration, p.torque[0], p.torque[1]];
        parts.push(format!("disturbances={}", numbers(&values)));
    }
    if state.embed {
        parts.push("embed=1".into());
    }
    if let Some(view) = state.view.as_deref().filter(|v| VIEWS.contains(v)) {
        parts.push(format!("view={view}"));
    }
    for (name, value, default) in [
        ("mapScale", &state.map_scale, MAP_SCALES[0]),
        ("mapDirection", &state.map_direction, MAP_DIRECTIONS[0]),
        ("mapAxis", &state.map_axis, MAP_AXES[0]),
    ] {
        if value != default {
            parts.push(format!("{name}={value}"));
        }
    }
    format!("?{}", parts.join("&"))
}

impl ViewState {
    /// The experiment spec (SPEC §4's JSON) the view computes: its mode, line-up, gains, steps
    /// and t end, and the fields of SPEC §11–§12 that are set. `sepa figures --link` draws it.
    pub fn experiment_spec(&self) -> Value {
        let mut spec = Map::new();
        spec.insert("mode".into(), json!(self.mode));
        // A line-up of laws alone, each once, is the legacy `controllers` (whose errors name
        // the shared field, `kp[1]`, not `contenders[0].kp[1]`).
        let laws: Vec<Law> = self.contenders.iter().map(|c| c.law).collect();
        let plain = self.contenders.iter().all(|c| *c == Contender::of(c.law))
            && crate::scenario::check_laws(&laws).is_ok();
        if plain {
            spec.insert("controllers".into(), json!(laws));
        } else {
            spec.insert("contenders".into(), json!(self.contenders));
        }
        for (name, value) in [
            ("kp", json!(self.kp)),
            ("kv", json!(self.kv)),
            ("lambda", json!(self.lambda)),
            ("k", json!(self.k)),
            ("q0", json!(self.q0)),
            ("direction", json!(self.direction)),
            ("steps", json!(self.steps)),
            ("tEnd", json!(self.tend)),
        ] {
            spec.insert(name.into(), value);
        }
        let set = [
            ("robot", (!self.robot.is_empty()).then(|| json!(self.robot))),
            (
                "gravityCompensation",
                (self.mode == Mode::Arm && !self.gravity_compensation)
                    .then_some(Value::Bool(false)),
            ),
            ("torqueLimit", self.torque_limit.as_ref().map(|v| json!(v))),
            ("controlRate", self.control_rate.map(|v| json!(v))),
            ("encoder", self.encoder.map(|v| json!(v))),
            (
                "velocityFilterHz",
                self.velocity_filter_hz.map(|v| json!(v)),
            ),
            ("delay", (self.delay != 0).then(|| json!(self.delay))),
            (
                "reference",
                (self.reference != Reference::Step).then(|| json!(self.reference)),
            ),
            (
                "load",
                self.load
                    .iter()
                    .any(|&v| v != 0.0)
                    .then(|| json!(self.load)),
            ),
            (
                "disturbances",
                (!self.disturbances.is_empty()).then(|| json!(self.disturbances)),
            ),
        ];
        for (name, value) in set {
            if let Some(value) = value {
                spec.insert(name.into(), value);
            }
        }
        Value::Object(spec)
    }
}

/// Reads a permalink's query (with or without the leading `?`, or a whole URL) into a
/// validated experiment, as `sepa figures --link` does: strictly, a refused parameter is an
/// error rather than a default.
///
/// # Errors
/// The first refused parameter (`kp: the link's kp=“9,x” is not two numbers (“x” is not a
/// number)`), or the experiment's own validation error (`kp[1] must be > 0, got -3`).
pub fn parse(link: &str) -> Result<Experiment, ScenarioError> {
    let query = link.split_once('?').map_or(link, |(_, q)| q);
    let query = query.split_once('#').map_or(query, |(q, _)| q);
    let reading = from_query(query);
    if let Some(r) = reading.refusals.first() {
        return Err(ScenarioError::Shape {
            path: if r.path.is_empty() {
                r.param.clone()
            } else {
                r.path.clone()
            },
            message: r.text.clone(),
        });
    }
    experiment::parse(reading.state.experiment_spec())
}

#[cfg(test)]
mod tests;
