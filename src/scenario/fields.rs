//! The scenario's fields, declared once (SPEC §6, §11, §12): each with its JSON name, where its
//! value goes, whether it is required, its unit and a one-line description, in the order of the
//! contract. The law parameters stand in two places, from the registry: the paper's (Kp, Kv,
//! λ, k) after `controller`, every other law's after `atol`.
//!
//! This table is what a scenario's JSON is read and written by ([`super::table`]), what the
//! specs of experiments and sweeps take their base fields from ([`crate::study`]), and what
//! `sepa schema` lists ([`crate::schema`]). The defaults are [`Scenario::new`]'s.

use super::table::{Entry, Field, Group, Layout, Object, Resolved, Slot};
use super::Scenario;
use crate::controller::ParamId;
use std::sync::OnceLock;

/// An optional field of the scenario's own (its default is [`Scenario::new`]'s).
fn own(
    name: &'static str,
    slot: Slot<Scenario>,
    unit: &'static str,
    doc: &'static str,
) -> Entry<Scenario> {
    Entry::Own(Field {
        name,
        slot,
        required: false,
        unit,
        doc,
    })
}

/// A field every scenario must give.
fn required(
    name: &'static str,
    slot: Slot<Scenario>,
    unit: &'static str,
    doc: &'static str,
) -> Entry<Scenario> {
    match own(name, slot, unit, doc) {
        Entry::Own(f) => Entry::Own(Field {
            required: true,
            ..f
        }),
        other => other,
    }
}

/// The table, in the contract's order.
fn entries() -> Vec<Entry<Scenario>> {
    vec![
        required("mode", Slot::Mode(|s| &mut s.mode), "", "The robot's operating mode (SPEC §1)."),
        own(
            "controller",
            Slot::Law(|s| &mut s.controller),
            "",
            "The control law (SPEC §2, §10).",
        ),
        Entry::Parameters(Group::Paper),
        own(
            "friction",
            Slot::Pair(|s| &mut s.friction),
            "N·m·s/rad",
            "Viscous friction B = diag(b1, b2), ≥ 0.",
        ),
        own("q0", Slot::Pair(|s| &mut s.q0), "rad", "Initial joint angles."),
        own("qdot0", Slot::Pair(|s| &mut s.qdot0), "rad/s", "Initial joint velocities."),
        required("target", Slot::Pair(|s| &mut s.target), "rad", "The set point q_d."),
        own("tEnd", Slot::Number(|s| &mut s.t_end), "s", "Final time, > 0."),
        own(
            "samples",
            Slot::Count(|s| &mut s.samples),
            "",
            "Output points on a uniform grid from 0 to tEnd inclusive, ≥ 2.",
        ),
        own(
            "rtol",
            Slot::Number(|s| &mut s.rtol),
            "",
            "The integrator's relative tolerance.",
        ),
        own(
            "atol",
            Slot::Number(|s| &mut s.atol),
            "",
            "The integrator's absolute tolerance.",
        ),
        Entry::Parameters(Group::Others),
        own(
            "reference",
            Slot::Reference(|s| &mut s.reference),
            "",
            "q_d(t): {\"kind\": \"step\"} or {\"kind\": \"doublePulse\", \"width\", \"gap\"} (SPEC §11).",
        ),
        own(
            "disturbances",
            Slot::Disturbances(|s| &mut s.disturbances),
            "",
            "Generalised-force pulses {t, duration, torque} added to u (SPEC §11).",
        ),
        own(
            "load",
            Slot::Pair(|s| &mut s.load),
            "N·m",
            "Constant generalised force added to u (SPEC §11).",
        ),
        own(
            "torqueLimit",
            Slot::Triple(|s| &mut s.torque_limit),
            "N·m",
            "Motor torque limits [τA, τB, τC], each > 0, or null: unbounded (SPEC §12).",
        ),
        own(
            "controlRate",
            Slot::MaybeNumber(|s| &mut s.control_rate),
            "Hz",
            "The rate the law is sampled and held at, or null: continuous (SPEC §12).",
        ),
        own(
            "delay",
            Slot::Whole(|s| &mut s.delay),
            "control periods",
            "Whole periods between a measurement and its torque; with a controlRate (SPEC §12).",
        ),
        own(
            "encoder",
            Slot::MaybeWhole(|s| &mut s.encoder),
            "counts/rev",
            "Encoder counts per revolution, or null: q measured exactly (SPEC §12).",
        ),
        own(
            "velocityFilterHz",
            Slot::MaybeNumber(|s| &mut s.velocity_filter_hz),
            "Hz",
            "Corner of the encoder velocity's first-order filter, or null (SPEC §12).",
        ),
    ]
}

impl Object for Scenario {
    const NAME: &'static str = "Scenario";
    const OPTIONAL_PARAMETERS: bool = false;

    fn layout() -> &'static Layout<Scenario> {
        static LAYOUT: OnceLock<Layout<Scenario>> = OnceLock::new();
        LAYOUT.get_or_init(|| Layout::new(entries()))
    }

    fn base(&mut self) -> Option<&mut Scenario> {
        Some(self)
    }

    fn set_parameter(&mut self, id: ParamId, value: [f64; 2]) {
        self.params[id] = value;
    }

    fn parameter(&self, id: ParamId) -> Option<[f64; 2]> {
        Some(self.params[id])
    }
}

/// The scenario's own field called `name` (not a law parameter).
pub(crate) fn field(name: &str) -> Option<&'static Field<Scenario>> {
    Scenario::layout().fields.iter().find_map(|f| match f {
        Resolved::Own(f) if f.name == name => Some(*f),
        _ => None,
    })
}

/// Every field of a scenario in order, with what it is: what the schema lists.
pub(crate) fn all() -> impl Iterator<Item = (&'static str, &'static Resolved<Scenario>)> {
    let layout = Scenario::layout();
    layout.names.iter().copied().zip(&layout.fields)
}

impl serde::Serialize for Scenario {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        super::table::serialize(self, s)
    }
}

impl<'de> serde::Deserialize<'de> for Scenario {
    /// A scenario object; its defaults are [`Scenario::new`]'s, `mode` and `target` required.
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let start = Scenario::new(crate::robot::Mode::Parallel, [0.0; 2]);
        super::table::deserialize(d, start)
    }
}
