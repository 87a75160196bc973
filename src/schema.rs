//! One description of what the playground knows (SPEC §20): its laws with their parameters,
//! its modes with their motors and robot fields, every scenario field, the charts, and the
//! limits. `sepa schema` prints it; the wasm `schema()` returns it; the page builds its law and
//! parameter controls, presets and design ranges from it.
//!
//! Nothing here is written twice: the laws and parameters are the registry's
//! ([`crate::controller`]), the fields the scenario's table (`src/scenario/fields.rs`) with the
//! defaults of [`Scenario::new`], the charts [`Chart::ALL`] and the uniformity map, the limits
//! the constants the validation uses.
//!
//! ```
//! let s = sepa::schema::schema();
//! assert_eq!(s.laws.len(), sepa::controller::Law::ALL.len());
//! assert_eq!(s.laws[0].parameters[0].name, "kp");
//! assert!(s.fields.iter().any(|f| f.name == "lambda" && f.law == Some("npd")));
//! ```

use crate::charts::torque::Motor;
use crate::charts::Chart;
use crate::controller::{Law, ParamId};
use crate::robot::Mode;
use crate::scenario::table::Resolved;
use crate::scenario::{fields, Scenario};
use serde::Serialize;

/// The whole description.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Schema {
    /// Every law, in the registry's order.
    pub laws: Vec<LawSchema>,
    /// Every mode.
    pub modes: Vec<ModeSchema>,
    /// Every field of a scenario, in the order of the contract.
    pub fields: Vec<FieldSchema>,
    /// The names of the page's charts (`view=`): each [`Chart`], then the uniformity `map`.
    pub charts: Vec<&'static str>,
    /// The caps the validation applies.
    pub limits: Limits,
}

/// A law ([`crate::controller::Description`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct LawSchema {
    /// JSON name (`npd`).
    pub name: &'static str,
    /// Short name (`NPD`).
    pub label: &'static str,
    /// Name in a figure's legend (`NPD, eq. 4`).
    pub legend: &'static str,
    /// u_i as a formula.
    pub equation: &'static str,
    /// What the result's `omega` is for this law.
    pub omega: &'static str,
    /// One line on the law.
    pub doc: &'static str,
    /// One of the paper's own laws.
    pub paper: bool,
    /// Whether it integrates a state of its own (PID's z).
    pub integral: bool,
    /// Whether u switches at an error threshold (its runs locate each crossing).
    pub switches: bool,
    /// Its parameters: Kp, Kv, then its own.
    pub parameters: Vec<ParameterSchema>,
}

/// A parameter ([`crate::controller::Parameter`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ParameterSchema {
    /// JSON name (`eMax`).
    pub name: &'static str,
    /// Label (`Kp`, `λ`, `ω0`).
    pub label: &'static str,
    /// Unit (empty if dimensionless).
    pub unit: &'static str,
    /// Default per joint.
    pub default: [f64; 2],
    /// The design's default search bounds `[min, max]`.
    pub bounds: [f64; 2],
    /// The values accepted: `{min, max, minExclusive}`.
    pub rule: RuleSchema,
    /// One value per joint.
    pub per_joint: bool,
    /// Every law's (Kp and Kv) rather than this law's own.
    pub shared: bool,
    /// One line on what it does.
    pub doc: &'static str,
}

/// A range rule ([`crate::scenario::Rule`]): `min ≤ v ≤ max`, `min < v` when `minExclusive`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct RuleSchema {
    /// Lowest value.
    pub min: f64,
    /// Highest value.
    pub max: f64,
    /// Whether `min` itself is refused.
    pub min_exclusive: bool,
}

/// A mode of the robot.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeSchema {
    /// JSON name (`parallel`).
    pub name: &'static str,
    /// Its motors, in the order of `torqueLimit` and the result's `motors`.
    pub motors: Vec<MotorSchema>,
    /// The fields of its `robot` object (SPEC §17).
    pub robot: Vec<RobotField>,
}

/// A motor of a mode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MotorSchema {
    /// Its name in the result's `motors` (`A`).
    pub name: &'static str,
    /// Whether it applies torque in the mode (motor C is passive in `parallel`).
    pub active: bool,
}

/// A field of a mode's `robot` object (SPEC §17), as the schema lists it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RobotField {
    /// JSON name (`inertia`).
    pub name: &'static str,
    /// Label.
    pub label: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// Default: one number, or one per joint.
    pub default: &'static [f64],
    /// One line on what it is.
    pub doc: &'static str,
}

/// The fields of `mode`'s `robot` object: one table entry per field (none yet: the robot's
/// parameters of SPEC §17 are added here, mode by mode).
pub fn robot_fields(mode: Mode) -> &'static [RobotField] {
    match mode {
        Mode::Parallel | Mode::Redundant | Mode::Serial => &[],
    }
}

/// A field of a scenario.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FieldSchema {
    /// JSON name.
    pub name: &'static str,
    /// Its type: `number`, `number[2]`, `integer`, `mode`, `law`, `number[3] | null`, ….
    #[serde(rename = "type")]
    pub kind: &'static str,
    /// The value an absent field stands for (`null` for a required one, or an absent limit).
    pub default: serde_json::Value,
    /// Whether every scenario must give it.
    pub required: bool,
    /// Unit (empty if none).
    pub unit: &'static str,
    /// One line on what it is.
    pub doc: &'static str,
    /// The law whose parameter it is (`null` for Kp, Kv and the fields that are not a law's).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub law: Option<&'static str>,
    /// The names it accepts, for a `mode` or a `law`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub values: Option<Vec<&'static str>>,
}

/// The caps of the validation (each the constant it applies).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Limits {
    /// Contenders in one experiment or sweep.
    pub contenders_max: usize,
    /// Characters of a contender's label.
    pub label_max: usize,
    /// Step magnitudes of an experiment.
    pub steps_max: usize,
    /// Disturbance pulses of a scenario.
    pub disturbances_max: usize,
    /// `samples` of a scenario.
    pub samples_max: usize,
    /// `tEnd` of a scenario (s).
    pub t_end_max: f64,
    /// Scenarios in a batch.
    pub batch_max: usize,
    /// `samples` over a batch (or an experiment's runs).
    pub batch_samples_max: usize,
    /// The smallest `rtol`.
    pub rtol_min: f64,
    /// Gains, friction (and `torqueLimit`).
    pub gain_max: f64,
    /// |q0|, |target| (rad).
    pub angle_max: f64,
    /// |qdot0| (rad/s).
    pub speed_max: f64,
    /// |load|, |disturbance torque| (N·m).
    pub force_max: f64,
    /// `controlRate` (Hz).
    pub control_rate_max: f64,
    /// `controlRate · tEnd`.
    pub instants_max: f64,
    /// `delay` (control periods).
    pub delay_max: u32,
    /// `encoder` (counts per revolution), least.
    pub encoder_min: u32,
    /// `encoder`, most.
    pub encoder_max: u32,
    /// `samples` of a sweep.
    pub sweep_samples_max: usize,
    /// `tEnd` of a sweep (s).
    pub sweep_t_end_max: f64,
    /// Cells of one map.
    pub cells_max: usize,
    /// Evaluations of a design.
    pub budget_max: usize,
    /// Cells of a design grid.
    pub design_cells_max: usize,
}

impl Limits {
    /// The caps as the crate applies them.
    pub const CRATE: Limits = Limits {
        contenders_max: crate::contender::CONTENDERS_MAX,
        label_max: crate::contender::LABEL_MAX,
        steps_max: crate::experiment::STEPS_MAX,
        disturbances_max: crate::scenario::DISTURBANCES_MAX,
        samples_max: crate::scenario::SAMPLES_MAX,
        t_end_max: crate::scenario::T_END_MAX,
        batch_max: crate::scenario::BATCH_MAX,
        batch_samples_max: crate::scenario::BATCH_SAMPLES_MAX,
        rtol_min: crate::scenario::RTOL_MIN,
        gain_max: crate::scenario::GAIN_MAX,
        angle_max: crate::scenario::ANGLE_MAX,
        speed_max: crate::scenario::SPEED_MAX,
        force_max: crate::scenario::FORCE_MAX,
        control_rate_max: crate::realtime::RATE_MAX,
        instants_max: crate::realtime::INSTANTS_MAX,
        delay_max: crate::realtime::DELAY_MAX,
        encoder_min: crate::realtime::ENCODER_MIN,
        encoder_max: crate::realtime::ENCODER_MAX,
        sweep_samples_max: crate::sweep::SAMPLES_MAX,
        sweep_t_end_max: crate::sweep::T_END_MAX,
        cells_max: crate::sweep::CELLS_MAX,
        budget_max: crate::design::BUDGET_MAX,
        design_cells_max: crate::design::DESIGN_CELLS_MAX,
    };
}

fn parameter(id: ParamId) -> ParameterSchema {
    let p = id.parameter();
    let (min, max, min_exclusive) = p.rule.range();
    ParameterSchema {
        name: p.name,
        label: p.label,
        unit: p.unit,
        default: p.default,
        bounds: [p.bounds.0, p.bounds.1],
        rule: RuleSchema {
            min,
            max,
            min_exclusive,
        },
        per_joint: p.per_joint,
        shared: id.owner().is_none(),
        doc: p.doc,
    }
}

/// Every law of the registry.
pub fn laws() -> Vec<LawSchema> {
    Law::ALL
        .into_iter()
        .map(|law| {
            let d = law.description();
            LawSchema {
                name: d.name,
                label: d.label,
                legend: d.legend,
                equation: d.equation,
                omega: d.omega,
                doc: d.doc,
                paper: d.paper,
                integral: law.has_integral(),
                switches: law.switches(),
                parameters: law.parameters().map(parameter).collect(),
            }
        })
        .collect()
}

/// Every mode with its motors and robot fields.
pub fn modes() -> Vec<ModeSchema> {
    Mode::ALL
        .into_iter()
        .map(|mode| ModeSchema {
            name: mode.name(),
            motors: Motor::ALL
                .into_iter()
                .zip(mode.active_motors())
                .map(|(m, active)| MotorSchema {
                    name: m.name(),
                    active,
                })
                .collect(),
            robot: robot_fields(mode).to_vec(),
        })
        .collect()
}

/// Every field of a scenario, in the order of the contract, with the defaults of
/// [`Scenario::new`].
pub fn fields() -> Vec<FieldSchema> {
    let mut defaults = Scenario::new(Mode::Parallel, [0.0; 2]);
    fields::all()
        .map(|(name, field)| match *field {
            Resolved::Own(f) | Resolved::Base(f) => FieldSchema {
                name,
                kind: f.slot.kind(),
                default: if f.required {
                    serde_json::Value::Null
                } else {
                    f.slot.value(&mut defaults)
                },
                required: f.required,
                unit: f.unit,
                doc: f.doc,
                law: None,
                values: match f.slot.kind() {
                    "mode" => Some(Mode::ALL.map(Mode::name).to_vec()),
                    "law" => Some(Law::NAMES.to_vec()),
                    _ => None,
                },
            },
            Resolved::Parameter(id) => {
                let p = id.parameter();
                FieldSchema {
                    name,
                    kind: if p.per_joint { "number[2]" } else { "number" },
                    default: serde_json::json!(p.default),
                    required: false,
                    unit: p.unit,
                    doc: p.doc,
                    law: id.owner().map(Law::name),
                    values: None,
                }
            }
        })
        .collect()
}

/// The chart names of the page's `view=`: every [`Chart`], then `map`.
pub fn charts() -> Vec<&'static str> {
    Chart::ALL
        .into_iter()
        .map(Chart::name)
        .chain(["map"])
        .collect()
}

/// The whole description.
pub fn schema() -> Schema {
    Schema {
        laws: laws(),
        modes: modes(),
        fields: fields(),
        charts: charts(),
        limits: Limits::CRATE,
    }
}
