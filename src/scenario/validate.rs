//! The rules a whole [`Scenario`] is checked against (SPEC §2, §6, §10–§12 and the caps in
//! the module doc of [`crate::scenario`]): each field's range, and the rules that tie fields
//! together (ω0·eMax, controlRate·tEnd, the velocity filter below Nyquist).

use super::rules::{format_number, Indexed, Rule, ScenarioError};
use super::table::Group;
use super::*;

impl Scenario {
    /// Checks every rule of SPEC §2 and §6 and the caps in the module doc.
    ///
    /// # Errors
    /// The first broken rule, as [`ScenarioError::Invalid`] with the field path (no prefix).
    pub fn validate(&self) -> Result<(), ScenarioError> {
        self.validate_parameters(Group::Paper)?;
        let pairs: [(&str, &[f64; 2], Rule); 4] = [
            ("friction", &self.friction, Rule::NonNegative(GAIN_MAX)),
            ("q0", &self.q0, Rule::Magnitude(ANGLE_MAX)),
            ("qdot0", &self.qdot0, Rule::Magnitude(SPEED_MAX)),
            ("target", &self.target, Rule::Magnitude(ANGLE_MAX)),
        ];
        for (name, values, rule) in pairs {
            for (i, &v) in values.iter().enumerate() {
                rule.check(Indexed(name, i), v)?;
            }
        }
        Rule::Positive(T_END_MAX).check("tEnd", self.t_end)?;
        if !(2..=SAMPLES_MAX).contains(&self.samples) {
            return Err(ScenarioError::Invalid {
                path: "samples".into(),
                rule: format!("an integer from 2 to {SAMPLES_MAX}"),
                value: self.samples.to_string(),
            });
        }
        Rule::Between(RTOL_MIN, 1.0).check("rtol", self.rtol)?;
        Rule::Positive(1.0).check("atol", self.atol)?;
        self.validate_laws_and_inputs()
    }

    /// Each value of the law parameters of `group` against its rule, in registry order.
    fn validate_parameters(&self, group: Group) -> Result<(), ScenarioError> {
        for id in group.members() {
            let p = id.parameter();
            for (i, &v) in self.params[id].iter().enumerate() {
                p.rule.check(Indexed(p.name, i), v)?;
            }
        }
        Ok(())
    }

    /// The rules of SPEC §10–§11: every law's parameters (checked whichever law runs, so a
    /// scenario stays valid when its law is switched), each law's rules that tie its
    /// parameters together, and the inputs.
    fn validate_laws_and_inputs(&self) -> Result<(), ScenarioError> {
        self.validate_parameters(Group::Others)?;
        for (i, &v) in self.load.iter().enumerate() {
            Rule::Magnitude(FORCE_MAX).check(Indexed("load", i), v)?;
        }
        for law in Law::ALL {
            law.check(&self.params)?;
        }
        if let Reference::DoublePulse { width, gap } = self.reference {
            Rule::Positive(T_END_MAX).check("reference.width", width)?;
            Rule::NonNegative(T_END_MAX).check("reference.gap", gap)?;
        }
        if self.disturbances.len() > DISTURBANCES_MAX {
            return Err(ScenarioError::Invalid {
                path: "disturbances".into(),
                rule: format!("at most {DISTURBANCES_MAX} pulses"),
                value: self.disturbances.len().to_string(),
            });
        }
        for (k, d) in self.disturbances.iter().enumerate() {
            Rule::NonNegative(T_END_MAX).check(format!("disturbances[{k}].t"), d.t)?;
            Rule::Positive(T_END_MAX).check(format!("disturbances[{k}].duration"), d.duration)?;
            for (i, &v) in d.torque.iter().enumerate() {
                Rule::Magnitude(FORCE_MAX).check(format!("disturbances[{k}].torque[{i}]"), v)?;
            }
        }
        self.validate_realtime()
    }

    /// The rules of SPEC §12 and the cap on control instants.
    fn validate_realtime(&self) -> Result<(), ScenarioError> {
        use crate::realtime::{DELAY_MAX, ENCODER_MAX, ENCODER_MIN, INSTANTS_MAX, RATE_MAX};
        if let Some(limit) = self.torque_limit {
            for (m, &v) in limit.iter().enumerate() {
                Rule::Positive(GAIN_MAX).check(Indexed("torqueLimit", m), v)?;
            }
        }
        if let Some(rate) = self.control_rate {
            Rule::Positive(RATE_MAX).check("controlRate", rate)?;
            if rate * self.t_end > INSTANTS_MAX {
                return Err(ScenarioError::Invalid {
                    path: "controlRate".into(),
                    rule: format!(
                        "such that controlRate·tEnd ≤ {} control instants a run (tEnd = {})",
                        format_number(INSTANTS_MAX),
                        format_number(self.t_end)
                    ),
                    value: format_number(rate),
                });
            }
        }
        if self.delay > DELAY_MAX {
            return Err(ScenarioError::Invalid {
                path: "delay".into(),
                rule: format!("a whole number of periods from 0 to {DELAY_MAX}"),
                value: self.delay.to_string(),
            });
        }
        if let Some(counts) = self.encoder {
            if !(ENCODER_MIN..=ENCODER_MAX).contains(&counts) {
                return Err(ScenarioError::Invalid {
                    path: "encoder".into(),
                    rule: format!("a whole number of counts from {ENCODER_MIN} to {ENCODER_MAX}"),
                    value: counts.to_string(),
                });
            }
        }
        if let Some(hz) = self.velocity_filter_hz {
            Rule::Positive(RATE_MAX / 2.0).check("velocityFilterHz", hz)?;
            if let Some(rate) = self.control_rate.filter(|&r| hz >= r / 2.0) {
                return Err(ScenarioError::Invalid {
                    path: "velocityFilterHz".into(),
                    rule: format!(
                        "< controlRate/2 = {} Hz (the Nyquist rate)",
                        format_number(rate / 2.0)
                    ),
                    value: format_number(hz),
                });
            }
        }
        Ok(())
    }
}
