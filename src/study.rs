//! What an experiment ([`crate::experiment`], SPEC §4) and a sweep ([`crate::sweep`], the
//! uniformity map) share: a base scenario for every run, the line-up of contenders and the
//! step direction ([`Study`]); and how their JSON specs are read, one table for both
//! ([`Spec`]), the legacy `controllers` list becoming contenders there and nowhere else.
//!
//! A spec is a scenario without `controller` and `target` (its base fields are the scenario's
//! own entries, `src/scenario/fields.rs`), plus `controllers` or `contenders`, `direction` and
//! the fields of its kind: the experiment's `q0`, `qdot0`, `steps` and inputs of SPEC §11, the
//! sweep's axes. The fields stand in the order the specs have always had, which the refusal of
//! an unknown field lists (`q0: unknown field `q0`, expected one of `mode`, `controllers`, …`).

use crate::contender::{self, Contender};
use crate::controller::{Law, ParamId};
use crate::robot::Mode;
use crate::scenario::table::{self, Entry, Field, Group, Layout, Object, Slot};
use crate::scenario::{self, Scenario, ScenarioError};

/// The default step direction (+1, −1) of experiments and sweeps (SPEC §4).
pub const DEFAULT_DIRECTION: [f64; 2] = [1.0, -1.0];

/// The runs an experiment or a sweep makes share this: each is `base` under one contender of
/// `lineup`, with target = q0 + m·`direction`.
#[derive(Debug, Clone, PartialEq)]
pub struct Study {
    /// Mode, gains, friction, numerics and conditions of every run (its `controller` is the
    /// first contender's; the run's contender, q0 and target replace them).
    pub base: Scenario,
    /// The line-up, in order: each law with its own gains, a parameter it has no value for
    /// taking the base's.
    pub lineup: Vec<Contender>,
    /// Step direction per joint.
    pub direction: [f64; 2],
}

impl Study {
    /// `base` for each law of `laws` with the base's gains, in the default direction.
    pub fn of_laws(base: Scenario, laws: &[Law]) -> Self {
        let mut study = Study {
            lineup: Vec::new(),
            base,
            direction: DEFAULT_DIRECTION,
        };
        study.set_laws(laws);
        study
    }

    /// Replaces the line-up by `laws`, each with the base's gains.
    pub fn set_laws(&mut self, laws: &[Law]) {
        self.lineup = laws.iter().map(|&law| Contender::of(law)).collect();
        if let Some(first) = laws.first() {
            self.base.controller = *first;
        }
    }

    /// The laws of the line-up, in order.
    pub fn laws(&self) -> Vec<Law> {
        self.lineup.iter().map(|c| c.law).collect()
    }

    /// q0 + m·direction.
    pub fn target(&self, q0: [f64; 2], m: f64) -> [f64; 2] {
        let d = self.direction;
        [q0[0] + m * d[0], q0[1] + m * d[1]]
    }

    /// Checks the line-up and the base: 1 to [`contender::CONTENDERS_MAX`] contenders with
    /// labels of at most [`contender::LABEL_MAX`] characters, `probe` (the base with a q0 and a
    /// target the study's runs can have) valid, and then each contender's own values under
    /// `contenders[i].`.
    ///
    /// # Errors
    /// The first broken rule.
    pub fn validate(&self, probe: &Scenario) -> Result<(), ScenarioError> {
        contender::check_count(self.lineup.len())?;
        probe.validate()?;
        contender::check(&self.lineup, probe)?;
        scenario::check_direction(self.direction)
    }
}

/// What a kind of study adds to a spec (the experiment's steps, the sweep's axes), its
/// defaults where the kinds differ, and where its fields stand in the spec.
pub(crate) trait Kind: Clone + 'static {
    /// The spec's name in serde's messages.
    const NAME: &'static str;
    /// The line-up of a spec that gives neither `controllers` nor `contenders`.
    const DEFAULT_LAWS: &'static [Law];
    /// `samples` of a spec that gives none.
    const DEFAULT_SAMPLES: usize;
    /// The kind's fields at their defaults.
    fn start() -> Self;
    /// The fields after `friction` (the grid of runs).
    fn grid() -> Vec<Entry<Spec<Self>>>;
    /// The fields after the other laws' parameters (the inputs of SPEC §11).
    fn inputs() -> Vec<Entry<Spec<Self>>>;
    /// The spec's layout, built once by [`layout`].
    fn layout() -> &'static Layout<Spec<Self>>;
}

/// A spec as read, before its line-up is settled and it is validated.
#[derive(Debug, Clone)]
pub(crate) struct Spec<K> {
    /// The base scenario (its `target` and `controller` are not fields of a spec).
    pub base: Scenario,
    /// The legacy list of laws.
    pub controllers: Vec<Law>,
    /// The line-up, which replaces `controllers` when given.
    pub contenders: Option<Vec<Contender>>,
    /// Step direction.
    pub direction: [f64; 2],
    /// The kind's own fields.
    pub kind: K,
}

/// A field of the spec's own.
pub(crate) fn own<K>(
    name: &'static str,
    slot: Slot<Spec<K>>,
    unit: &'static str,
    doc: &'static str,
) -> Entry<Spec<K>> {
    Entry::Own(Field {
        name,
        slot,
        required: false,
        unit,
        doc,
    })
}

/// The spec's table: `mode`, `controllers`, the paper's parameters, `friction`, the kind's
/// grid, `tEnd`, `samples`, the tolerances, the other laws' parameters, the kind's inputs,
/// `contenders` and the real-time fields of SPEC §12.
pub(crate) fn layout<K: Kind>() -> Layout<Spec<K>> {
    let mut entries = vec![
        Entry::Base("mode"),
        own(
            "controllers",
            Slot::Laws(|s| &mut s.controllers),
            "",
            "The laws, each with the shared gains (legacy; `contenders` replaces it).",
        ),
        Entry::Parameters(Group::Paper),
        Entry::Base("friction"),
    ];
    entries.extend(K::grid());
    for name in ["tEnd", "samples", "rtol", "atol"] {
        entries.push(Entry::Base(name));
    }
    entries.push(Entry::Parameters(Group::Others));
    entries.extend(K::inputs());
    entries.push(own(
        "contenders",
        Slot::Contenders(|s| &mut s.contenders),
        "",
        "The line-up, each law with its own gains.",
    ));
    for name in [
        "torqueLimit",
        "controlRate",
        "delay",
        "encoder",
        "velocityFilterHz",
    ] {
        entries.push(Entry::Base(name));
    }
    Layout::new(entries)
}

/// The spec's `direction` field.
pub(crate) fn direction<K>() -> Entry<Spec<K>> {
    own(
        "direction",
        Slot::Pair(|s| &mut s.direction),
        "",
        "Step direction: target = q0 + m·direction.",
    )
}

impl<K: Kind> Object for Spec<K> {
    const NAME: &'static str = K::NAME;
    const OPTIONAL_PARAMETERS: bool = false;

    fn layout() -> &'static Layout<Self> {
        K::layout()
    }

    fn base(&mut self) -> Option<&mut Scenario> {
        Some(&mut self.base)
    }

    fn set_parameter(&mut self, id: ParamId, value: [f64; 2]) {
        self.base.params[id] = value;
    }

    fn parameter(&self, id: ParamId) -> Option<[f64; 2]> {
        Some(self.base.params[id])
    }
}

impl<'de, K: Kind> serde::Deserialize<'de> for Spec<K> {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let start = Spec {
            base: Scenario {
                samples: K::DEFAULT_SAMPLES,
                ..Scenario::new(Mode::Parallel, [0.0; 2])
            },
            controllers: K::DEFAULT_LAWS.to_vec(),
            contenders: None,
            direction: DEFAULT_DIRECTION,
            kind: K::start(),
        };
        table::deserialize(d, start)
    }
}

impl<K: Kind> Spec<K> {
    /// Reads a spec from JSON, an error at the root named `root` (`sweep`) rather than
    /// `scenario`.
    ///
    /// # Errors
    /// The first shape error, with its field path.
    pub(crate) fn read(value: serde_json::Value, root: &str) -> Result<Self, ScenarioError> {
        scenario::deserialize_with_path(value).map_err(|e| match e {
            ScenarioError::Shape { path, message } if path == "scenario" => ScenarioError::Shape {
                path: root.into(),
                message,
            },
            other => other,
        })
    }

    /// The study of the spec, and its kind's fields: the line-up is `contenders` when given
    /// (1 to [`contender::CONTENDERS_MAX`]), else `controllers` (1 to that many laws, each
    /// once), each law with the shared gains.
    ///
    /// # Errors
    /// An empty `contenders`, or `controllers` empty, too long or with a law twice.
    pub(crate) fn study(self) -> Result<(Study, K), ScenarioError> {
        let lineup = match self.contenders {
            Some(contenders) => {
                contender::check_count(contenders.len())?;
                contenders
            }
            None => {
                scenario::check_laws(&self.controllers)?;
                self.controllers
                    .iter()
                    .map(|&law| Contender::of(law))
                    .collect()
            }
        };
        let mut base = self.base;
        base.controller = lineup[0].law;
        let study = Study {
            base,
            lineup,
            direction: self.direction,
        };
        Ok((study, self.kind))
    }
}
