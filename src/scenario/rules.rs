//! The range rules every number of a scenario (and of the specs built on it) is checked
//! against, and [`ScenarioError`], the refusal that names the field path and the value.

use super::*;

/// A range rule for one number: what a law parameter ([`crate::controller::Parameter::rule`])
/// and every other number of a scenario is checked against.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Rule {
    /// 0 < v ≤ max.
    Positive(f64),
    /// 0 ≤ v ≤ max.
    NonNegative(f64),
    /// |v| ≤ max.
    Magnitude(f64),
    /// lo ≤ v ≤ hi.
    Between(f64, f64),
}

/// The path `name[i]`, written out only when a rule is broken (formatting sixteen paths per
/// valid scenario would be a tenth of a wasm call's fixed cost).
pub(super) struct Indexed<'a>(pub(super) &'a str, pub(super) usize);

impl std::fmt::Display for Indexed<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}[{}]", self.0, self.1)
    }
}

impl Rule {
    /// The range as `(lowest, highest, lowest excluded)`: `Positive(m)` is `(0, m, true)`.
    pub fn range(self) -> (f64, f64, bool) {
        match self {
            Rule::Positive(max) => (0.0, max, true),
            Rule::NonNegative(max) => (0.0, max, false),
            Rule::Magnitude(max) => (-max, max, false),
            Rule::Between(lo, hi) => (lo, hi, false),
        }
    }

    /// Checks `v` (finite, within the range) for the field at `path`.
    ///
    /// # Errors
    /// [`ScenarioError::Invalid`] naming `path`, the rule and the value (`kp[1] must be > 0,
    /// got -3`).
    pub fn check(self, path: impl std::fmt::Display, v: f64) -> Result<(), ScenarioError> {
        let broken = |rule: String| {
            Err(ScenarioError::Invalid {
                path: path.to_string(),
                rule,
                value: format_number(v),
            })
        };
        if !v.is_finite() {
            return broken("a finite number".into());
        }
        match self {
            Rule::Positive(_) if v <= 0.0 => broken("> 0".into()),
            Rule::Positive(max) | Rule::NonNegative(max) if v > max => {
                broken(format!("≤ {}", format_number(max)))
            }
            Rule::NonNegative(_) if v < 0.0 => broken("≥ 0".into()),
            Rule::Magnitude(max) if v.abs() > max => {
                broken(format!("within ±{}", format_number(max)))
            }
            Rule::Between(lo, _) if v < lo => broken(format!("≥ {}", format_number(lo))),
            Rule::Between(_, hi) if v > hi => broken(format!("≤ {}", format_number(hi))),
            _ => Ok(()),
        }
    }
}

/// The `controllers` of an experiment or a sweep: one to six of the laws, each once.
pub(crate) fn check_laws(laws: &[Law]) -> Result<(), ScenarioError> {
    let twice = (1..laws.len()).any(|j| laws[..j].contains(&laws[j]));
    if laws.is_empty() || laws.len() > crate::contender::CONTENDERS_MAX || twice {
        let names: Vec<&str> = laws.iter().map(|l| l.name()).collect();
        return Err(ScenarioError::Invalid {
            path: "controllers".into(),
            rule: format!(
                "1 to {} of {}, each once",
                crate::contender::CONTENDERS_MAX,
                Law::NAMES.join(", ")
            ),
            value: format!("[{}]", names.join(", ")),
        });
    }
    Ok(())
}

/// A step direction: each component finite and within ±10.
pub(crate) fn check_direction(direction: [f64; 2]) -> Result<(), ScenarioError> {
    for (i, d) in direction.iter().enumerate() {
        if !d.is_finite() || d.abs() > 10.0 {
            return Err(ScenarioError::Invalid {
                path: format!("direction[{i}]"),
                rule: "a finite number within ±10".into(),
                value: format_number(*d),
            });
        }
    }
    Ok(())
}

/// Numbers in messages as a user typed them: `-3`, `0.5`, `1e-16`.
pub fn format_number(v: f64) -> String {
    if v != 0.0 && (v.abs() < 1e-4 || v.abs() >= 1e6) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Why a scenario was refused. The `Display` text is the one-line message of SPEC §6.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum ScenarioError {
    /// The JSON does not have the scenario's shape (unknown field, wrong type or length, missing
    /// field, unknown mode or controller).
    #[error("{path}: {message}")]
    Shape {
        /// Field path, e.g. `[2].kp[0]`, or `scenario` for the whole object.
        path: String,
        /// What serde found wrong.
        message: String,
    },
    /// A value breaks a rule.
    #[error("{path} must be {rule}, got {value}")]
    Invalid {
        /// Field path, e.g. `[3].kp[1]`.
        path: String,
        /// The rule, e.g. `> 0`.
        rule: String,
        /// The value as given.
        value: String,
    },
}

impl ScenarioError {
    /// The field path the error names.
    pub fn path(&self) -> &str {
        match self {
            ScenarioError::Shape { path, .. } | ScenarioError::Invalid { path, .. } => path,
        }
    }

    /// The rule a value broke (`> 0`), for [`ScenarioError::Invalid`].
    pub fn rule(&self) -> Option<&str> {
        match self {
            ScenarioError::Invalid { rule, .. } => Some(rule),
            ScenarioError::Shape { .. } => None,
        }
    }

    /// The value as given (`-3`), for [`ScenarioError::Invalid`].
    pub fn value(&self) -> Option<&str> {
        match self {
            ScenarioError::Invalid { value, .. } => Some(value),
            ScenarioError::Shape { .. } => None,
        }
    }

    /// The same error for a field inside `prefix`: `kp[1]` under `contenders[2]` becomes
    /// `contenders[2].kp[1]`.
    pub fn under(self, prefix: &str) -> Self {
        let join = |path: String| format!("{prefix}.{path}");
        match self {
            ScenarioError::Shape { path, message } => ScenarioError::Shape {
                path: join(path),
                message,
            },
            ScenarioError::Invalid { path, rule, value } => ScenarioError::Invalid {
                path: join(path),
                rule,
                value,
            },
        }
    }

    /// The same error inside a batch, at position `index`: `kp[1]` becomes `[3].kp[1]`.
    pub fn at_index(self, index: usize) -> Self {
        let join = |path: String| {
            if path == "scenario" {
                format!("[{index}]")
            } else {
                format!("[{index}].{path}")
            }
        };
        match self {
            ScenarioError::Shape { path, message } => ScenarioError::Shape {
                path: join(path),
                message,
            },
            ScenarioError::Invalid { path, rule, value } => ScenarioError::Invalid {
                path: join(path),
                rule,
                value,
            },
        }
    }
}
