//! A contender: one law with its own gains, for experiments and sweeps that set laws against
//! each other on equal terms (SPEC §10, §14).
//!
//! JSON: `{"law": "pd", "label": "PD, Kv·2", "kv": [9, 9]}`: `law` is required; every gain or
//! parameter left out is the spec's shared one (the experiment's or sweep's top-level `kp`,
//! `kv`, …), so `{"law": "npd"}` is the legacy `controllers: ["npd"]`. `label` names the
//! contender in the CSV, the error messages and the page (default: the law's name). Units as in
//! a scenario: Kp N·m/rad, Kv N·m·s/rad, λ 1/s, k s/rad, Ki N·m/(rad·s), ω0 1/rad, eMax,
//! eSwitch and e0 rad, ΔKp N·m/rad, ΔKv N·m·s/rad, β dimensionless.

use crate::controller::Law;
use crate::scenario::{Scenario, ScenarioError};
use serde::{Deserialize, Serialize};

/// Largest number of contenders (or of `controllers`) in one experiment or sweep: every law of
/// SPEC §10 once.
pub const CONTENDERS_MAX: usize = 6;
/// Longest label, in characters.
pub const LABEL_MAX: usize = 40;

/// One law with its own gains; `None` fields take the spec's shared values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Contender {
    /// The law.
    pub law: Law,
    /// Its name in the CSV and messages (default the law's name).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
    /// Kp.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kp: Option<[f64; 2]>,
    /// Kv.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kv: Option<[f64; 2]>,
    /// NPD's λ.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lambda: Option<[f64; 2]>,
    /// NPD's k.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k: Option<[f64; 2]>,
    /// PID's Ki.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ki: Option<[f64; 2]>,
    /// Seraji's ω0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub omega0: Option<[f64; 2]>,
    /// Seraji's eMax.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub e_max: Option<[f64; 2]>,
    /// Armstrong's ΔKp.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dkp: Option<[f64; 2]>,
    /// Armstrong's ΔKv.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dkv: Option<[f64; 2]>,
    /// Armstrong's eSwitch.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub e_switch: Option<[f64; 2]>,
    /// Lewis's β.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beta: Option<[f64; 2]>,
    /// Lewis's e0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub e0: Option<[f64; 2]>,
}

impl Contender {
    /// The contender of `law` with the shared gains (what `controllers: [law]` means).
    pub fn of(law: Law) -> Self {
        Contender {
            law,
            label: None,
            kp: None,
            kv: None,
            lambda: None,
            k: None,
            ki: None,
            omega0: None,
            e_max: None,
            dkp: None,
            dkv: None,
            e_switch: None,
            beta: None,
            e0: None,
        }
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
        let pick = |own: Option<[f64; 2]>, shared: [f64; 2]| own.unwrap_or(shared);
        s.kp = pick(self.kp, s.kp);
        s.kv = pick(self.kv, s.kv);
        s.lambda = pick(self.lambda, s.lambda);
        s.k = pick(self.k, s.k);
        s.ki = pick(self.ki, s.ki);
        s.omega0 = pick(self.omega0, s.omega0);
        s.e_max = pick(self.e_max, s.e_max);
        s.dkp = pick(self.dkp, s.dkp);
        s.dkv = pick(self.dkv, s.dkv);
        s.e_switch = pick(self.e_switch, s.e_switch);
        s.beta = pick(self.beta, s.beta);
        s.e0 = pick(self.e0, s.e0);
        s
    }
}

/// Checks a line-up: 1 to [`CONTENDERS_MAX`] contenders, labels of at most [`LABEL_MAX`]
/// characters, and every contender's scenario (built from `base` by [`Contender::apply`]) valid,
/// its errors under `contenders[i].`.
///
/// # Errors
/// The first broken rule.
pub fn check(contenders: &[Contender], base: &Scenario) -> Result<(), ScenarioError> {
    if contenders.is_empty() || contenders.len() > CONTENDERS_MAX {
        return Err(ScenarioError::Invalid {
            path: "contenders".into(),
            rule: format!("1 to {CONTENDERS_MAX} contenders"),
            value: contenders.len().to_string(),
        });
    }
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
