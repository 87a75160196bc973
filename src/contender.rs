//! A contender: one law with its own gains, for experiments and sweeps that set laws against
//! each other on equal terms (SPEC §10, §14).
//!
//! JSON: `{"law": "pd", "label": "PD, Kv·2", "kv": [9, 9]}`: `law` is required; every gain or
//! parameter left out is the spec's shared one (the experiment's or sweep's top-level `kp`,
//! `kv`, …), so `{"law": "npd"}` is the legacy `controllers: ["npd"]`. `label` names the
//! contender in the CSV, the error messages and the page (default: the law's name). The
//! parameters are the registry's ([`crate::controller::PARAMETERS`]), with the units there.

use crate::controller::{Law, ParamId, PARAMETER_COUNT};
use crate::scenario::table::{self, Entry, Field, Group, Layout, Object, Slot};
use crate::scenario::{Scenario, ScenarioError};
use std::sync::OnceLock;

/// Largest number of contenders (or of `controllers`) in one experiment or sweep: every law of
/// the registry once.
pub const CONTENDERS_MAX: usize = Law::ALL.len();
/// Longest label, in characters.
pub const LABEL_MAX: usize = 40;

/// One law with its own gains; a parameter it has no value for takes the spec's shared one.
///
/// JSON (fields declared once, here, and from the registry; an unknown field is an error):
/// `law`, `label`, then every law's parameters by their JSON names, each optional.
#[derive(Debug, Clone, PartialEq)]
pub struct Contender {
    /// The law.
    pub law: Law,
    /// Its name in the CSV and messages (default the law's name).
    pub label: Option<String>,
    /// Its own values of the laws' parameters (`None`: the shared one), indexed by
    /// [`ParamId::index`]; use [`Contender::get`] and [`Contender::set`].
    own: [Option<[f64; 2]>; PARAMETER_COUNT],
}

impl Contender {
    /// The contender of `law` with the shared gains (what `controllers: [law]` means).
    pub fn of(law: Law) -> Self {
        Contender {
            law,
            label: None,
            own: [None; PARAMETER_COUNT],
        }
    }

    /// Its own value of parameter `id`, if it has one.
    pub fn get(&self, id: ParamId) -> Option<[f64; 2]> {
        self.own[id.index()]
    }

    /// Gives it its own value of parameter `id` (`None`: the shared one).
    pub fn set(&mut self, id: ParamId, value: Option<[f64; 2]>) {
        self.own[id.index()] = value;
    }

    /// This contender with its own value of parameter `id`.
    pub fn with(mut self, id: ParamId, value: [f64; 2]) -> Self {
        self.set(id, Some(value));
        self
    }

    /// This contender named `label`.
    pub fn labelled(mut self, label: &str) -> Self {
        self.label = Some(label.into());
        self
    }

    /// Its name: the label, or the law's name.
    pub fn name(&self) -> String {
        self.label
            .clone()
            .unwrap_or_else(|| self.law.name().to_string())
    }

    /// `base` under this contender: its law, and its gains where it has its own.
    pub fn apply(&self, base: &Scenario) -> Scenario {
        let mut s = base.clone();
        s.controller = self.law;
        for id in ParamId::all() {
            if let Some(v) = self.get(id) {
                s.params[id] = v;
            }
        }
        s
    }
}

impl Object for Contender {
    const NAME: &'static str = "Contender";
    const OPTIONAL_PARAMETERS: bool = true;

    fn layout() -> &'static Layout<Contender> {
        static LAYOUT: OnceLock<Layout<Contender>> = OnceLock::new();
        LAYOUT.get_or_init(|| {
            Layout::new(vec![
                Entry::Own(Field {
                    name: "law",
                    slot: Slot::Law(|c| &mut c.law),
                    required: true,
                    unit: "",
                    doc: "The law.",
                }),
                Entry::Own(Field {
                    name: "label",
                    slot: Slot::Label(|c| &mut c.label),
                    required: false,
                    unit: "",
                    doc: "Its name in the legend, the table and the CSV (default the law's).",
                }),
                Entry::Parameters(Group::All),
            ])
        })
    }

    fn base(&mut self) -> Option<&mut Scenario> {
        None
    }

    fn set_parameter(&mut self, id: ParamId, value: [f64; 2]) {
        self.set(id, Some(value));
    }

    fn parameter(&self, id: ParamId) -> Option<[f64; 2]> {
        self.get(id)
    }
}

impl serde::Serialize for Contender {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        table::serialize(self, s)
    }
}

impl<'de> serde::Deserialize<'de> for Contender {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        table::deserialize(d, Contender::of(Law::Npd))
    }
}

/// Checks the size of a line-up of `n` contenders: 1 to [`CONTENDERS_MAX`].
///
/// # Errors
/// `contenders must be 1 to 6 contenders, got 0`.
pub fn check_count(n: usize) -> Result<(), ScenarioError> {
    if n == 0 || n > CONTENDERS_MAX {
        return Err(ScenarioError::Invalid {
            path: "contenders".into(),
            rule: format!("1 to {CONTENDERS_MAX} contenders"),
            value: n.to_string(),
        });
    }
    Ok(())
}

/// Checks a line-up: 1 to [`CONTENDERS_MAX`] contenders, labels of at most [`LABEL_MAX`]
/// characters, and every contender's scenario (built from `base` by [`Contender::apply`]) valid,
/// its errors under `contenders[i].` (`base` itself is checked first by the caller, so what a
/// contender is blamed for is its own).
///
/// # Errors
/// The first broken rule.
pub fn check(contenders: &[Contender], base: &Scenario) -> Result<(), ScenarioError> {
    check_count(contenders.len())?;
    for (i, c) in contenders.iter().enumerate() {
        if let Some(label) = &c.label {
            if label.chars().count() > LABEL_MAX {
                return Err(ScenarioError::Invalid {
                    path: format!("contenders[{i}].label"),
                    rule: format!("at most {LABEL_MAX} characters"),
                    value: format!("{} characters", label.chars().count()),
                });
            }
        }
        c.apply(base)
            .validate()
            .map_err(|e| e.under(&format!("contenders[{i}]")))?;
    }
    Ok(())
}
