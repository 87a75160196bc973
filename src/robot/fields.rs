//! The scenario's `robot` object (SPEC §17) as it arrives in JSON, and its validation into a
//! [`Model`].
//!
//! Every field is optional and takes the mode's default. The SEPA modes take `inertia` [a, b]
//! (kg·m²), `coupling` c (kg·m²) and `link` ℓ (m); the arm takes `masses` [m1, m2] (kg),
//! `lengths` [l1, l2] (m), `com` [lc1, lc2] (m), `inertias` [I1, I2] (kg·m², about each centre
//! of mass) and `gravity` g (m/s²). A field of the other robot is refused with its path
//! (`robot.masses must be absent in mode parallel …`).
//!
//! | field | rule |
//! |---|---|
//! | `inertia` | each > 0 and ≤ [`ROBOT_MAX`] |
//! | `coupling` | ≥ 0, with c² < a·b (M positive definite at every d) |
//! | `link`, `lengths` | each > 0 and ≤ [`LENGTH_MAX`] m |
//! | `masses`, `inertias` | each > 0 and ≤ [`ROBOT_MAX`] (M positive definite at every q) |
//! | `com` | lc_i within [0, l_i]: on its link |
//! | `gravity` | ≥ 0 and ≤ [`GRAVITY_MAX`] m/s² |

use super::{Arm, ArmParams, Mode, Model, Sepa};
use crate::scenario::{format_number, Indexed, Rule, ScenarioError};
use serde::{Deserialize, Serialize};

/// Largest inertia, coupling or mass of a robot (kg·m², kg).
pub const ROBOT_MAX: f64 = 1e4;
/// Largest link length (m).
pub const LENGTH_MAX: f64 = 100.0;
/// Largest gravity (m/s²): ten times Jupiter's.
pub const GRAVITY_MAX: f64 = 250.0;

/// The `robot` object of a scenario: every robot parameter of SPEC §17, each optional.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct RobotFields {
    /// The SEPA's diagonal inertias [a, b] (kg·m²).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia: Option<[f64; 2]>,
    /// The SEPA's coupling c (kg·m²).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coupling: Option<f64>,
    /// The SEPA's link length ℓ (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub link: Option<f64>,
    /// The arm's link masses [m1, m2] (kg).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub masses: Option<[f64; 2]>,
    /// The arm's link lengths [l1, l2] (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lengths: Option<[f64; 2]>,
    /// The arm's centres of mass [lc1, lc2] from each link's proximal joint (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub com: Option<[f64; 2]>,
    /// The arm's inertias [I1, I2] about each centre of mass (kg·m²).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertias: Option<[f64; 2]>,
    /// The arm's gravity g (m/s²).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gravity: Option<f64>,
}

/// The SEPA's field names, in the order of [`RobotFields`].
pub const SEPA_FIELDS: [&str; 3] = ["inertia", "coupling", "link"];
/// The arm's field names, in the order of [`RobotFields`].
pub const ARM_FIELDS: [&str; 5] = ["masses", "lengths", "com", "inertias", "gravity"];

/// What the schema (and from it the page's `Robot` group) says of a robot field.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Description {
    /// JSON name.
    pub name: &'static str,
    /// The label of each entry: one for a number, one per joint for a pair.
    pub labels: &'static [&'static str],
    /// Unit.
    pub unit: &'static str,
    /// One line on what it is.
    pub doc: &'static str,
}

/// The SEPA's fields, in the order of [`SEPA_FIELDS`].
pub const SEPA_DESCRIPTIONS: [Description; 3] = [
    Description {
        name: "inertia",
        labels: &["Inertia a", "Inertia b"],
        unit: "kg·m²",
        doc: "The diagonal of M (SPEC §1): a, b > 0.",
    },
    Description {
        name: "coupling",
        labels: &["Coupling c"],
        unit: "kg·m²",
        doc: "M's off-diagonal c·cos(q2 − q1): c ≥ 0 with c² < a·b.",
    },
    Description {
        name: "link",
        labels: &["Link length ℓ"],
        unit: "m",
        doc: "Every link's length, which scales the linkage: ℓ > 0.",
    },
];

/// The arm's fields, in the order of [`ARM_FIELDS`].
pub const ARM_DESCRIPTIONS: [Description; 5] = [
    Description {
        name: "masses",
        labels: &["Mass 1", "Mass 2"],
        unit: "kg",
        doc: "The links' masses m1, m2 > 0.",
    },
    Description {
        name: "lengths",
        labels: &["Length 1", "Length 2"],
        unit: "m",
        doc: "The links' lengths l1, l2 > 0.",
    },
    Description {
        name: "com",
        labels: &["Centre of mass 1", "Centre of mass 2"],
        unit: "m",
        doc: "Each centre of mass from its link's inner joint, on the link: 0 ≤ lc_i ≤ l_i.",
    },
    Description {
        name: "inertias",
        labels: &["Inertia 1", "Inertia 2"],
        unit: "kg·m²",
        doc: "Each link's inertia about its centre of mass, > 0.",
    },
    Description {
        name: "gravity",
        labels: &["Gravity"],
        unit: "m/s²",
        doc: "g along −y, ≥ 0 (0: a horizontal arm).",
    },
];

impl RobotFields {
    /// Whether no field is given (every parameter at its default).
    pub fn is_empty(&self) -> bool {
        *self == RobotFields::default()
    }

    /// Every field of `mode`'s robot at its default (SPEC §17), the other robot's absent.
    pub fn defaults(mode: Mode) -> RobotFields {
        match Model::default_for(mode) {
            Model::Sepa(s) => RobotFields {
                inertia: Some(s.inertia),
                coupling: Some(s.coupling),
                link: Some(s.link),
                ..RobotFields::default()
            },
            Model::Arm(a) => {
                let p = a.params;
                RobotFields {
                    masses: Some(p.masses),
                    lengths: Some(p.lengths),
                    com: Some(p.com),
                    inertias: Some(p.inertias),
                    gravity: Some(p.gravity),
                    ..RobotFields::default()
                }
            }
        }
    }

    /// The descriptions of a mode's fields ([`SEPA_DESCRIPTIONS`] or [`ARM_DESCRIPTIONS`]).
    pub fn descriptions(mode: Mode) -> &'static [Description] {
        if mode.is_sepa() {
            &SEPA_DESCRIPTIONS
        } else {
            &ARM_DESCRIPTIONS
        }
    }

    /// The robot field names a mode takes ([`SEPA_FIELDS`] or [`ARM_FIELDS`]).
    pub fn names(mode: Mode) -> &'static [&'static str] {
        if mode.is_sepa() {
            &SEPA_FIELDS
        } else {
            &ARM_FIELDS
        }
    }

    /// The field `name`'s given values (one number, or one per joint), or `None` if absent or
    /// not a robot field.
    pub fn get(&self, name: &str) -> Option<Vec<f64>> {
        let pair = |v: Option<[f64; 2]>| v.map(|v| v.to_vec());
        let one = |v: Option<f64>| v.map(|v| vec![v]);
        match name {
            "inertia" => pair(self.inertia),
            "coupling" => one(self.coupling),
            "link" => one(self.link),
            "masses" => pair(self.masses),
            "lengths" => pair(self.lengths),
            "com" => pair(self.com),
            "inertias" => pair(self.inertias),
            "gravity" => one(self.gravity),
            _ => None,
        }
    }

    /// Gives the field `name` the values `v` (two for a pair, one for a number); `false`, and
    /// nothing changed, for an unknown name or the wrong count.
    pub fn set(&mut self, name: &str, v: &[f64]) -> bool {
        let pair = match v {
            [a, b] => Some([*a, *b]),
            _ => None,
        };
        let one = match v {
            [a] => Some(*a),
            _ => None,
        };
        let (slot_pair, slot_one) = match name {
            "inertia" => (Some(&mut self.inertia), None),
            "masses" => (Some(&mut self.masses), None),
            "lengths" => (Some(&mut self.lengths), None),
            "com" => (Some(&mut self.com), None),
            "inertias" => (Some(&mut self.inertias), None),
            "coupling" => (None, Some(&mut self.coupling)),
            "link" => (None, Some(&mut self.link)),
            "gravity" => (None, Some(&mut self.gravity)),
            _ => return false,
        };
        match (slot_pair, slot_one, pair, one) {
            (Some(slot), _, Some(p), _) => *slot = Some(p),
            (_, Some(slot), _, Some(x)) => *slot = Some(x),
            _ => return false,
        }
        true
    }

    /// The given fields by name, as text for messages, in the order of [`RobotFields`].
    fn given(&self) -> Vec<(&'static str, String)> {
        let pair = |v: [f64; 2]| format!("[{}, {}]", format_number(v[0]), format_number(v[1]));
        let mut out = Vec::new();
        let mut add = |name, text: Option<String>| out.extend(text.map(|t| (name, t)));
        add("inertia", self.inertia.map(pair));
        add("coupling", self.coupling.map(format_number));
        add("link", self.link.map(format_number));
        add("masses", self.masses.map(pair));
        add("lengths", self.lengths.map(pair));
        add("com", self.com.map(pair));
        add("inertias", self.inertias.map(pair));
        add("gravity", self.gravity.map(format_number));
        out
    }

    /// The model of `mode` with these parameters, each missing one at its default, without
    /// checking them (a validated scenario's; [`RobotFields::model`] checks).
    pub fn model_unchecked(&self, mode: Mode) -> Model {
        match Model::default_for(mode) {
            Model::Sepa(s) => Model::Sepa(Sepa {
                inertia: self.inertia.unwrap_or(s.inertia),
                coupling: self.coupling.unwrap_or(s.coupling),
                link: self.link.unwrap_or(s.link),
            }),
            Model::Arm(a) => {
                let d = a.params;
                Model::Arm(Arm::new(ArmParams {
                    masses: self.masses.unwrap_or(d.masses),
                    lengths: self.lengths.unwrap_or(d.lengths),
                    com: self.com.unwrap_or(d.com),
                    inertias: self.inertias.unwrap_or(d.inertias),
                    gravity: self.gravity.unwrap_or(d.gravity),
                }))
            }
        }
    }

    /// The model of `mode` with these parameters, checked against the rules of the module doc.
    ///
    /// # Errors
    /// The first broken rule, with its path under `robot` (`robot.coupling`, `robot.masses`
    /// for a field of the other robot).
    pub fn model(&self, mode: Mode) -> Result<Model, ScenarioError> {
        let own = RobotFields::names(mode);
        if let Some((name, value)) = self.given().into_iter().find(|(n, _)| !own.contains(n)) {
            let (kind, fields) = if mode.is_sepa() {
                ("the SEPA", SEPA_FIELDS.join(", "))
            } else {
                ("the arm", ARM_FIELDS.join(", "))
            };
            return Err(ScenarioError::Invalid {
                path: format!("robot.{name}"),
                rule: format!("absent in mode {}: {kind} takes {fields}", mode.name()),
                value,
            });
        }
        let pairs = |name: &'static str, v: Option<[f64; 2]>, rule: Rule| {
            let path = format!("robot.{name}");
            v.into_iter()
                .flatten()
                .enumerate()
                .try_for_each(|(i, x)| rule.check(Indexed(&path, i), x))
        };
        let model = self.model_unchecked(mode);
        match &model {
            Model::Sepa(s) => {
                pairs("inertia", self.inertia, Rule::Positive(ROBOT_MAX))?;
                if let Some(c) = self.coupling {
                    Rule::NonNegative(ROBOT_MAX).check("robot.coupling", c)?;
                }
                if let Some(l) = self.link {
                    Rule::Positive(LENGTH_MAX).check("robot.link", l)?;
                }
                let [a, b] = s.inertia;
                if s.coupling * s.coupling >= a * b {
                    return Err(ScenarioError::Invalid {
                        path: "robot.coupling".into(),
                        rule: format!(
                            "such that coupling² < a·b = {} (M positive definite at every d)",
                            format_number(a * b)
                        ),
                        value: format_number(s.coupling),
                    });
                }
            }
            Model::Arm(a) => {
                pairs("masses", self.masses, Rule::Positive(ROBOT_MAX))?;
                pairs("lengths", self.lengths, Rule::Positive(LENGTH_MAX))?;
                pairs("com", self.com, Rule::NonNegative(LENGTH_MAX))?;
                pairs("inertias", self.inertias, Rule::Positive(ROBOT_MAX))?;
                if let Some(g) = self.gravity {
                    Rule::NonNegative(GRAVITY_MAX).check("robot.gravity", g)?;
                }
                let p = &a.params;
                for i in 0..2 {
                    if p.com[i] > p.lengths[i] {
                        return Err(ScenarioError::Invalid {
                            path: format!("robot.com[{i}]"),
                            rule: format!(
                                "within [0, {}]: on link {} (lengths[{i}])",
                                format_number(p.lengths[i]),
                                i + 1
                            ),
                            value: format_number(p.com[i]),
                        });
                    }
                }
            }
        }
        Ok(model)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn message(fields: RobotFields, mode: Mode) -> String {
        fields.model(mode).unwrap_err().to_string()
    }

    #[test]
    fn the_defaults_are_the_modes_models() {
        for mode in Mode::EVERY {
            assert_eq!(
                RobotFields::default().model(mode).unwrap(),
                Model::default_for(mode)
            );
        }
    }

    #[test]
    fn the_descriptions_are_the_fields_in_order_each_entry_labelled() {
        for mode in Mode::EVERY {
            let d = RobotFields::descriptions(mode);
            let names: Vec<_> = d.iter().map(|d| d.name).collect();
            assert_eq!(names, RobotFields::names(mode), "{mode:?}");
            let defaults = serde_json::to_value(RobotFields::defaults(mode)).unwrap();
            for d in d {
                let entries = defaults[d.name].as_array().map_or(1, Vec::len);
                assert_eq!(d.labels.len(), entries, "{}", d.name);
            }
        }
    }

    #[test]
    fn the_defaults_written_out_are_the_defaults() {
        for mode in Mode::EVERY {
            let all = RobotFields::defaults(mode);
            assert_eq!(all.model(mode).unwrap(), Model::default_for(mode));
            let names: Vec<_> = all.given().into_iter().map(|(n, _)| n).collect();
            assert_eq!(names, RobotFields::names(mode), "{mode:?}");
        }
    }

    #[test]
    fn a_field_of_the_other_robot_is_refused_with_its_path() {
        let masses = RobotFields {
            masses: Some([1.0, 2.0]),
            ..RobotFields::default()
        };
        assert_eq!(
            message(masses, Mode::Parallel),
            "robot.masses must be absent in mode parallel: the SEPA takes inertia, coupling, \
             link, got [1, 2]"
        );
        let link = RobotFields {
            link: Some(1.5),
            ..RobotFields::default()
        };
        assert_eq!(
            message(link, Mode::Arm),
            "robot.link must be absent in mode arm: the arm takes masses, lengths, com, \
             inertias, gravity, got 1.5"
        );
    }

    #[test]
    fn m_must_be_positive_definite() {
        let c = RobotFields {
            inertia: Some([1.0, 4.0]),
            coupling: Some(2.0),
            ..RobotFields::default()
        };
        assert_eq!(
            message(c, Mode::Serial),
            "robot.coupling must be such that coupling² < a·b = 4 (M positive definite at every \
             d), got 2"
        );
        let ok = RobotFields {
            coupling: Some(1.99),
            ..c
        };
        assert!(ok.model(Mode::Serial).is_ok());
        let i = RobotFields {
            inertias: Some([0.1, 0.0]),
            ..RobotFields::default()
        };
        assert_eq!(
            message(i, Mode::Arm),
            "robot.inertias[1] must be > 0, got 0"
        );
    }

    #[test]
    fn the_centre_of_mass_lies_on_its_link() {
        let com = RobotFields {
            lengths: Some([0.8, 0.5]),
            com: Some([0.4, 0.6]),
            ..RobotFields::default()
        };
        assert_eq!(
            message(com, Mode::Arm),
            "robot.com[1] must be within [0, 0.5]: on link 2 (lengths[1]), got 0.6"
        );
    }
}
