//! JSON objects read and written through a table of their fields: the scenario's
//! ([`super::fields`]), the contender's, and the specs of the experiment and the sweep
//! ([`crate::study`]), whose base fields are the scenario's own entries and whose law
//! parameters come from the registry ([`crate::controller::PARAMETERS`]).
//!
//! The reader is serde's, hand-written: it behaves as `#[derive(Deserialize)]` with
//! `deny_unknown_fields` did (an unknown field is refused with the list of the table's names
//! in order, `unknown field `x`, expected one of `mode`, …`; a missing required field with
//! `missing field `mode``), and `serde_path_to_error` names the path of a value inside a field
//! (`qdot0[1]`), because each value is read through the map it came in.

use crate::contender::Contender;
use crate::controller::{Law, ParamId, PARAMETERS};
use crate::robot::Mode;
use crate::scenario::{Disturbance, Reference, Scenario};
use crate::sweep::{Axis, Rows, YAxisSpec};
use serde::de::{self, DeserializeSeed, MapAccess};
use serde::ser::SerializeMap;

/// The law parameters a table lists in one place: the paper's laws' (Kp, Kv, then NPD's λ and
/// k: [`crate::controller::Description::paper`]) or every other law's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Group {
    /// Kp, Kv and the parameters of the paper's laws.
    Paper,
    /// The parameters of the other laws, in registry order.
    Others,
    /// Every parameter.
    All,
}

impl Group {
    /// The parameters of the group, in registry order.
    pub(crate) fn members(self) -> impl Iterator<Item = ParamId> {
        let paper = |id: ParamId| id.owner().is_none_or(|law| law.description().paper);
        ParamId::all().filter(move |&id| match self {
            Group::Paper => paper(id),
            Group::Others => !paper(id),
            Group::All => true,
        })
    }
}

macro_rules! slots {
    ($( $(#[$doc:meta])* $variant:ident($ty:ty) via $read:ident, omit $omit:expr, kind $kind:literal; )+) => {
        /// Where a field's value lives in the object being read, by the value's type: each
        /// variant reads and writes that type.
        pub(crate) enum Slot<S> {
            $( $(#[$doc])* $variant(fn(&mut S) -> &mut $ty), )+
        }

        impl<S> Slot<S> {
            /// Reads the map's next value into the slot.
            fn read<'de, A: MapAccess<'de>>(&self, map: &mut A, s: &mut S) -> Result<(), A::Error> {
                match self {
                    $( Slot::$variant(f) => *f(s) = slots!(@read $read, map), )+
                }
                Ok(())
            }

            /// Writes the slot's value under `name`, unless it is the value an absent field
            /// stands for and the field leaves it out (`null` limits, no delay).
            fn write<M: SerializeMap>(&self, map: &mut M, name: &str, s: &mut S) -> Result<(), M::Error> {
                match self {
                    $( Slot::$variant(f) => {
                        let v: &$ty = f(s);
                        let omit: fn(&$ty) -> bool = $omit;
                        if !omit(v) {
                            map.serialize_entry(name, v)?;
                        }
                    } )+
                }
                Ok(())
            }

            /// The slot's value in `s` as JSON (`null` for an absent limit).
            pub(crate) fn value(&self, s: &mut S) -> serde_json::Value {
                match self {
                    $( Slot::$variant(f) => serde_json::to_value(&*f(s)).unwrap_or_default(), )+
                }
            }

            /// The value's type, as the schema names it.
            pub(crate) fn kind(&self) -> &'static str {
                match self {
                    $( Slot::$variant(_) => $kind, )+
                }
            }
        }
    };
    (@read plain, $map:ident) => { $map.next_value()? };
    (@read $seed:ident, $map:ident) => { $map.next_value_seed($seed)? };
}

slots! {
    /// `parallel`, `redundant`, `serial`.
    Mode(Mode) via plain, omit |_| false, kind "mode";
    /// A law's name.
    Law(Law) via plain, omit |_| false, kind "law";
    /// One number per joint.
    Pair([f64; 2]) via plain, omit |_| false, kind "number[2]";
    /// A number.
    Number(f64) via plain, omit |_| false, kind "number";
    /// A count written as `1001` or `1001.0`.
    Count(usize) via Integer, omit |_| false, kind "integer";
    /// SPEC §11's reference.
    Reference(Reference) via plain, omit |_| false, kind "reference";
    /// SPEC §11's pulses.
    Disturbances(Vec<Disturbance>) via plain, omit |_| false, kind "disturbance[]";
    /// One number per motor, or null.
    Triple(Option<[f64; 3]>) via plain, omit Option::is_none, kind "number[3] | null";
    /// A number, or null.
    MaybeNumber(Option<f64>) via plain, omit Option::is_none, kind "number | null";
    /// A whole number, 0 left out.
    Whole(u32) via Whole, omit |v| *v == 0, kind "integer";
    /// A whole number, or null.
    MaybeWhole(Option<u32>) via WholeOrNull, omit Option::is_none, kind "integer | null";
    /// A text, or null.
    Label(Option<String>) via plain, omit Option::is_none, kind "string | null";
    /// Law names.
    Laws(Vec<Law>) via plain, omit |_| false, kind "law[]";
    /// A line-up, or null.
    Contenders(Option<Vec<Contender>>) via plain, omit Option::is_none, kind "contender[] | null";
    /// Numbers.
    Numbers(Vec<f64>) via plain, omit |_| false, kind "number[]";
    /// A sweep's axis.
    Axis(Axis) via plain, omit |_| false, kind "axis";
    /// A sweep's axis, or null.
    MaybeAxis(Option<Axis>) via plain, omit Option::is_none, kind "axis | null";
    /// A sweep's other row quantity, or null.
    MaybeYAxis(Option<YAxisSpec>) via plain, omit Option::is_none, kind "yAxis | null";
    /// A sweep's subset of rows, or null.
    MaybeRows(Option<Rows>) via plain, omit Option::is_none, kind "rows | null";
    /// A number, or null.
    MaybeStep(Option<f64>) via plain, omit Option::is_none, kind "number | null";
}

/// `samples`-like counts ([`super::integer`]).
struct Integer;
impl<'de> DeserializeSeed<'de> for Integer {
    type Value = usize;
    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<usize, D::Error> {
        super::integer(d)
    }
}

/// `delay` ([`super::whole`]).
struct Whole;
impl<'de> DeserializeSeed<'de> for Whole {
    type Value = u32;
    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<u32, D::Error> {
        super::whole(d)
    }
}

/// `encoder` ([`super::whole_or_null`]).
struct WholeOrNull;
impl<'de> DeserializeSeed<'de> for WholeOrNull {
    type Value = Option<u32>;
    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<Option<u32>, D::Error> {
        super::whole_or_null(d)
    }
}

/// One field of an object's own, with what the schema says of it.
pub(crate) struct Field<S> {
    /// JSON name.
    pub name: &'static str,
    /// Where its value goes.
    pub slot: Slot<S>,
    /// Whether the object needs it.
    pub required: bool,
    /// Its unit (empty if none).
    pub unit: &'static str,
    /// One line on what it is.
    pub doc: &'static str,
}

/// An entry of an object's table, in the order of its fields.
pub(crate) enum Entry<S: 'static> {
    /// A field of the object's own.
    Own(Field<S>),
    /// A field of the base scenario the object holds ([`Object::base`]), read by the
    /// scenario's own entry of that name.
    Base(&'static str),
    /// The law parameters of a group, each a field of its JSON name.
    Parameters(Group),
}

/// A table's entries with the groups written out: one per JSON name.
pub(crate) enum Resolved<S: 'static> {
    /// A field of the object's own.
    Own(&'static Field<S>),
    /// A field of the base scenario.
    Base(&'static Field<Scenario>),
    /// A law parameter.
    Parameter(ParamId),
}

/// The table of an object and its names, in order.
pub(crate) struct Layout<S: 'static> {
    /// Every JSON name, in the table's order: the list of an unknown field's message.
    pub names: Vec<&'static str>,
    /// What each name is.
    pub fields: Vec<Resolved<S>>,
}

impl<S: 'static> Layout<S> {
    /// The layout of `entries` (which it keeps for the program's life: tables are built once).
    pub(crate) fn new(entries: Vec<Entry<S>>) -> Self {
        let entries: &'static [Entry<S>] = Vec::leak(entries);
        let mut out = Layout {
            names: Vec::new(),
            fields: Vec::new(),
        };
        for entry in entries {
            match entry {
                Entry::Own(f) => {
                    out.names.push(f.name);
                    out.fields.push(Resolved::Own(f));
                }
                Entry::Base(name) => {
                    let f = super::fields::field(name)
                        .unwrap_or_else(|| panic!("no scenario field {name}"));
                    out.names.push(f.name);
                    out.fields.push(Resolved::Base(f));
                }
                Entry::Parameters(group) => {
                    for id in group.members() {
                        out.names.push(PARAMETERS[id.index()].name);
                        out.fields.push(Resolved::Parameter(id));
                    }
                }
            }
        }
        out
    }
}

impl<S> Resolved<S> {
    fn required(&self) -> bool {
        match self {
            Resolved::Own(f) => f.required,
            Resolved::Base(f) => f.required,
            Resolved::Parameter(_) => false,
        }
    }
}

/// An object read and written through a table.
pub(crate) trait Object: Sized + Clone + 'static {
    /// Its name in serde's messages (`struct Scenario`).
    const NAME: &'static str;
    /// Whether a law parameter may be `null` (left to another value: a contender's), rather
    /// than being a value itself (a scenario's).
    const OPTIONAL_PARAMETERS: bool;
    /// Its table, built once.
    fn layout() -> &'static Layout<Self>;
    /// The scenario its [`Entry::Base`] fields belong to (`None` for an object whose table has
    /// none).
    fn base(&mut self) -> Option<&mut Scenario>;
    /// Sets law parameter `id`.
    fn set_parameter(&mut self, id: ParamId, value: [f64; 2]);
    /// Law parameter `id`, if the object has a value of its own for it.
    fn parameter(&self, id: ParamId) -> Option<[f64; 2]>;
}

/// The key of a field: its index in the layout's names, or serde's `unknown field` error.
struct Key(&'static [&'static str]);

impl<'de> DeserializeSeed<'de> for Key {
    type Value = usize;
    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<usize, D::Error> {
        d.deserialize_identifier(self)
    }
}

impl<'de> de::Visitor<'de> for Key {
    type Value = usize;
    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("field identifier")
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<usize, E> {
        self.0
            .iter()
            .position(|&n| n == v)
            .ok_or_else(|| E::unknown_field(v, self.0))
    }
}

/// A law parameter's value: `[j1, j2]`, or one number for a parameter that is not per joint.
struct ParameterValue(ParamId);

impl<'de> DeserializeSeed<'de> for ParameterValue {
    type Value = [f64; 2];
    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<[f64; 2], D::Error> {
        if self.0.parameter().per_joint {
            serde::Deserialize::deserialize(d)
        } else {
            f64::deserialize(d).map(|v| [v; 2])
        }
    }
}

use serde::Deserialize;

/// Reads an object of type `S` from `map`, starting from `start` (its defaults).
///
/// # Errors
/// serde's: an unknown field, a value of the wrong shape, a missing required field.
pub(crate) fn read<'de, S: Object, A: MapAccess<'de>>(mut map: A, start: S) -> Result<S, A::Error> {
    let layout = S::layout();
    let names: &'static [&'static str] = &layout.names;
    let mut s = start;
    let mut seen = vec![false; names.len()];
    while let Some(k) = map.next_key_seed(Key(names))? {
        if std::mem::replace(&mut seen[k], true) {
            return Err(de::Error::duplicate_field(names[k]));
        }
        match layout.fields[k] {
            Resolved::Own(f) => f.slot.read(&mut map, &mut s)?,
            Resolved::Base(f) => match s.base() {
                Some(base) => f.slot.read(&mut map, base)?,
                None => return Err(de::Error::unknown_field(names[k], &[])),
            },
            Resolved::Parameter(id) if S::OPTIONAL_PARAMETERS => {
                let v: Option<[f64; 2]> = map.next_value_seed(OptionalParameter(id))?;
                if let Some(v) = v {
                    s.set_parameter(id, v);
                }
            }
            Resolved::Parameter(id) => {
                let v = map.next_value_seed(ParameterValue(id))?;
                s.set_parameter(id, v);
            }
        }
    }
    if let Some(k) = (0..names.len()).find(|&k| layout.fields[k].required() && !seen[k]) {
        return Err(de::Error::missing_field(names[k]));
    }
    Ok(s)
}

/// A law parameter that may be `null`.
struct OptionalParameter(ParamId);

impl<'de> DeserializeSeed<'de> for OptionalParameter {
    type Value = Option<[f64; 2]>;
    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<Option<[f64; 2]>, D::Error> {
        struct Visit(ParamId);
        impl<'de> de::Visitor<'de> for Visit {
            type Value = Option<[f64; 2]>;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("option")
            }
            fn visit_none<E: de::Error>(self) -> Result<Self::Value, E> {
                Ok(None)
            }
            fn visit_unit<E: de::Error>(self) -> Result<Self::Value, E> {
                Ok(None)
            }
            fn visit_some<D: de::Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
                ParameterValue(self.0).deserialize(d).map(Some)
            }
        }
        d.deserialize_option(Visit(self.0))
    }
}

/// The visitor of an object: [`read`] from a map.
pub(crate) struct Visit<S>(pub S);

impl<'de, S: Object> de::Visitor<'de> for Visit<S> {
    type Value = S;
    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "struct {}", S::NAME)
    }
    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<S, A::Error> {
        read(map, self.0)
    }
}

/// Deserialises an object of type `S` starting from `start`.
///
/// # Errors
/// As [`read`], or a value that is not an object.
pub(crate) fn deserialize<'de, S: Object, D: de::Deserializer<'de>>(
    d: D,
    start: S,
) -> Result<S, D::Error> {
    d.deserialize_struct(S::NAME, &S::layout().names, Visit(start))
}

/// Writes `s` as a JSON object, its fields in the table's order (law parameters it has no value
/// of its own for, and absent limits, left out).
///
/// # Errors
/// The serializer's.
pub(crate) fn serialize<S: Object, Ser: serde::Serializer>(
    s: &S,
    ser: Ser,
) -> Result<Ser::Ok, Ser::Error> {
    let layout = S::layout();
    let mut copy = s.clone();
    let mut map = ser.serialize_map(None)?;
    for (name, field) in layout.names.iter().zip(&layout.fields) {
        match field {
            Resolved::Own(f) => f.slot.write(&mut map, name, &mut copy)?,
            Resolved::Base(f) => {
                if let Some(base) = copy.base() {
                    f.slot.write(&mut map, name, base)?;
                }
            }
            Resolved::Parameter(id) => match s.parameter(*id) {
                Some(v) if id.parameter().per_joint => map.serialize_entry(name, &v)?,
                Some(v) => map.serialize_entry(name, &v[0])?,
                None => {}
            },
        }
    }
    map.end()
}
