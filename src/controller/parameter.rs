//! The laws' parameters: how each is described ([`Parameter`]), how one is named in code
//! ([`ParamId`], a constant index into the registry), and the store of their values
//! ([`Params`], one per-joint pair per parameter, indexed by [`ParamId`]).
//!
//! Kp and Kv are every law's and are declared once, here ([`SHARED`], [`KP`], [`KV`]); each
//! law's own parameters are declared in its file (`npd.rs`: λ and k, …) and follow in the
//! registry's order ([`Law::ALL`]). The store is a fixed array, so `params[npd::LAMBDA][i]` is
//! a load at a constant offset, as a struct field is.

use super::Law;
use crate::scenario::{Rule, GAIN_MAX};

/// One parameter of a law: its JSON name, how it is shown, its unit, default, the rule every
/// value must keep, the design's default search bounds and a one-line description.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameter {
    /// JSON name in a scenario, a contender, a design's `free` and a permalink (`eMax`).
    pub name: &'static str,
    /// How the page, the charts and the schema show it (`Kp`, `λ`, `ω0`, `ΔKp`).
    pub label: &'static str,
    /// Its unit (`N·m/rad`; empty for a dimensionless one).
    pub unit: &'static str,
    /// The default value of each joint (SPEC §2 and §10).
    pub default: [f64; 2],
    /// The rule a value must keep ([`crate::scenario::Scenario::validate`]).
    pub rule: Rule,
    /// The design's default search bounds `(min, max)` ([`crate::design`], SPEC §13), inside
    /// [`Parameter::rule`].
    pub bounds: (f64, f64),
    /// Whether it has a value per joint (JSON `[j1, j2]`); one that has not is a single number
    /// in JSON, held by both joints.
    pub per_joint: bool,
    /// One line on what it does.
    pub doc: &'static str,
}

/// Kp and Kv, every law's gains, in this order ([`KP`], [`KV`]).
pub const SHARED: [Parameter; 2] = [
    Parameter {
        name: "kp",
        label: "Kp",
        unit: "N·m/rad",
        default: [9.0; 2],
        rule: Rule::Positive(GAIN_MAX),
        bounds: (1.0, 100.0),
        per_joint: true,
        doc: "Proportional gain (eqs. 2 and 4).",
    },
    Parameter {
        name: "kv",
        label: "Kv",
        unit: "N·m·s/rad",
        default: [4.5; 2],
        rule: Rule::NonNegative(GAIN_MAX),
        bounds: (0.1, 50.0),
        per_joint: true,
        doc: "Derivative gain (eqs. 2 and 4); NPD's smallest damping, multiplied by Ω ≥ 1.",
    },
];

/// Kp, the proportional gain of every law.
pub const KP: ParamId = ParamId(0);
/// Kv, the derivative gain of every law.
pub const KV: ParamId = ParamId(1);

/// A parameter of the registry: its position in [`PARAMETERS`] and in [`Params`]. Each law
/// names its own as constants (`npd::LAMBDA`), computed when the crate compiles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ParamId(usize);

/// Whether two names are the same, in a constant (`str`'s `==` is not `const`).
const fn same(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// Where `law`'s own parameters start in [`PARAMETERS`].
const fn offset(law: Law) -> usize {
    let mut at = SHARED.len();
    let mut l = 0;
    while l < Law::ALL.len() {
        if Law::ALL[l] as usize == law as usize {
            return at;
        }
        at += Law::ALL[l].description().parameters.len();
        l += 1;
    }
    at
}

impl ParamId {
    /// The parameter `name` of `law` (Kp and Kv for every law). Evaluated in a `const`, a name
    /// the law does not declare stops the compilation.
    pub const fn of(law: Law, name: &str) -> ParamId {
        let mut s = 0;
        while s < SHARED.len() {
            if same(SHARED[s].name, name) {
                return ParamId(s);
            }
            s += 1;
        }
        let own = law.description().parameters;
        let mut j = 0;
        while j < own.len() {
            if same(own[j].name, name) {
                return ParamId(offset(law) + j);
            }
            j += 1;
        }
        panic!("the law declares no parameter of that name");
    }

    /// The parameter with JSON name `name`, of any law.
    pub fn named(name: &str) -> Option<ParamId> {
        PARAMETERS.iter().position(|p| p.name == name).map(ParamId)
    }

    /// Every parameter, in the registry's order: Kp, Kv, then each law's own.
    pub fn all() -> impl Iterator<Item = ParamId> {
        (0..PARAMETER_COUNT).map(ParamId)
    }

    /// Its description.
    pub fn parameter(self) -> &'static Parameter {
        &PARAMETERS[self.0]
    }

    /// Its JSON name.
    pub fn name(self) -> &'static str {
        PARAMETERS[self.0].name
    }

    /// The law that declares it; `None` for Kp and Kv, which are every law's.
    pub fn owner(self) -> Option<Law> {
        Law::ALL
            .into_iter()
            .find(|&law| law.own_parameters().any(|id| id == self))
    }

    /// Its position in the registry (0 for Kp).
    pub fn index(self) -> usize {
        self.0
    }
}

/// How many parameters the registry has: Kp, Kv and every law's own.
pub const PARAMETER_COUNT: usize = {
    let mut n = SHARED.len();
    let mut l = 0;
    while l < Law::ALL.len() {
        n += Law::ALL[l].description().parameters.len();
        l += 1;
    }
    n
};

/// Every parameter in the registry's order: [`SHARED`], then each law's own in [`Law::ALL`]
/// order.
pub static PARAMETERS: [Parameter; PARAMETER_COUNT] = {
    let mut out = [SHARED[0]; PARAMETER_COUNT];
    let mut n = 0;
    while n < SHARED.len() {
        out[n] = SHARED[n];
        n += 1;
    }
    let mut l = 0;
    while l < Law::ALL.len() {
        let own = Law::ALL[l].description().parameters;
        let mut j = 0;
        while j < own.len() {
            out[n] = own[j];
            n += 1;
            j += 1;
        }
        l += 1;
    }
    out
};

impl Law {
    /// The law's own parameters (not Kp and Kv), in its file's order.
    pub fn own_parameters(self) -> impl Iterator<Item = ParamId> {
        let start = offset(self);
        (start..start + self.description().parameters.len()).map(ParamId)
    }

    /// Every parameter the law reads: Kp, Kv, then its own.
    pub fn parameters(self) -> impl Iterator<Item = ParamId> {
        [KP, KV].into_iter().chain(self.own_parameters())
    }
}

/// The values of every law's parameters, per joint, indexed by [`ParamId`]: a law reads Kp, Kv
/// and its own, and ignores the others'.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params([[f64; 2]; PARAMETER_COUNT]);

impl Params {
    /// Every parameter at its default (the paper's gains, SPEC §10's parameters).
    pub const DEFAULT: Params = {
        let mut out = [[0.0; 2]; PARAMETER_COUNT];
        let mut n = 0;
        while n < PARAMETER_COUNT {
            out[n] = PARAMETERS[n].default;
            n += 1;
        }
        Params(out)
    };

    /// The values of the parameter with JSON name `name`.
    pub fn get(&self, name: &str) -> Option<[f64; 2]> {
        ParamId::named(name).map(|id| self[id])
    }

    /// The values of the parameter with JSON name `name`, to change.
    pub fn get_mut(&mut self, name: &str) -> Option<&mut [f64; 2]> {
        ParamId::named(name).map(|id| &mut self[id])
    }

    /// These values with parameter `id` set to `value`.
    pub fn with(mut self, id: ParamId, value: [f64; 2]) -> Self {
        self[id] = value;
        self
    }

    /// Every parameter with its values, in the registry's order.
    pub fn iter(&self) -> impl Iterator<Item = (ParamId, [f64; 2])> + '_ {
        ParamId::all().map(|id| (id, self[id]))
    }
}

impl Default for Params {
    fn default() -> Self {
        Params::DEFAULT
    }
}

impl std::ops::Index<ParamId> for Params {
    type Output = [f64; 2];
    #[inline]
    fn index(&self, id: ParamId) -> &[f64; 2] {
        &self.0[id.0]
    }
}

impl std::ops::IndexMut<ParamId> for Params {
    #[inline]
    fn index_mut(&mut self, id: ParamId) -> &mut [f64; 2] {
        &mut self.0[id.0]
    }
}
