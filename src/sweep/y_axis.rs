//! The rows of a map when they are not step magnitudes: a `yAxis` of control rates
//! (Hz), encoder resolutions (counts per revolution) or torque limits (N·m, one limit for the
//! three motors A, B, C), with the step magnitude fixed at `step` (rad). The cell (d0, v) is the
//! cell (d0, step) of the plain map with the row's quantity set to v in its scenario (SPEC §12),
//! so one picture shows, per contender, from which rate (resolution, limit) down the worst
//! overshoot grows.
//!
//! In JSON the axis is either a list or a log-spaced range:
//!
//! ```json
//! {"quantity": "controlRate", "values": [50, 100, 200, 500, 1000, 2000]}
//! {"quantity": "encoder", "from": 256, "to": 65536, "count": 9}
//! ```
//!
//! `from`, `to`, `count` give v_j = from·(to/from)^(j/(count − 1)), exactly `from` and `to` at the
//! ends (encoder counts rounded to whole counts). The values must increase strictly; each must
//! pass the scenario's rule for its field (`controlRate` ≤ 10⁵ Hz and controlRate·tEnd ≤ 10⁵
//! instants, `encoder` a whole number from 4 to 2³⁰, `torqueLimit` > 0), reported at
//! `yAxis.values[i]`. The spec's own field of the same quantity must be absent (the axis sets it
//! per row), and `steps` is replaced by `step`. `quantity: "step"` is also accepted: a list of
//! step magnitudes (rad) instead of the uniform `steps` axis.

use super::CELLS_MAX;
use crate::realtime::{ENCODER_MAX, ENCODER_MIN};
use crate::scenario::{self, Scenario, ScenarioError};
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// What the rows of a map vary.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Quantity {
    /// The step magnitude m (rad): the plain map.
    Step,
    /// `controlRate` (Hz, SPEC §12).
    ControlRate,
    /// `encoder` (counts per revolution, SPEC §12).
    Encoder,
    /// `torqueLimit` (N·m), the same limit on the three motors (SPEC §12).
    TorqueLimit,
}

impl Quantity {
    /// The JSON name (`step`, `controlRate`, `encoder`, `torqueLimit`).
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Step => "step",
            Quantity::ControlRate => "controlRate",
            Quantity::Encoder => "encoder",
            Quantity::TorqueLimit => "torqueLimit",
        }
    }

    /// The axis description with its unit, as the chart labels it.
    pub fn describe(self) -> &'static str {
        match self {
            Quantity::Step => "step magnitude m (rad)",
            Quantity::ControlRate => "control rate (Hz)",
            Quantity::Encoder => "encoder (counts per revolution)",
            Quantity::TorqueLimit => "torque limit, each motor (N·m)",
        }
    }

    /// [`Quantity::describe`] in few words, for the compact layout.
    pub fn short(self) -> &'static str {
        match self {
            Quantity::Step => "m (rad)",
            Quantity::ControlRate => "rate (Hz)",
            Quantity::Encoder => "counts/rev",
            Quantity::TorqueLimit => "limit (N·m)",
        }
    }

    /// Sets the scenario's field of this quantity to `v` (the step is not a scenario field: the
    /// caller puts it in the target).
    pub fn apply(self, scenario: &mut Scenario, v: f64) {
        match self {
            Quantity::Step => {}
            Quantity::ControlRate => scenario.control_rate = Some(v),
            Quantity::Encoder => scenario.encoder = Some(v as u32),
            Quantity::TorqueLimit => scenario.torque_limit = Some([v; 3]),
        }
    }

    /// Whether `scenario` already sets this quantity's field.
    fn is_set(self, scenario: &Scenario) -> Option<String> {
        let n = scenario::format_number;
        match self {
            Quantity::Step => None,
            Quantity::ControlRate => scenario.control_rate.map(n),
            Quantity::Encoder => scenario.encoder.map(|c| c.to_string()),
            Quantity::TorqueLimit => scenario
                .torque_limit
                .map(|l| format!("[{}, {}, {}]", n(l[0]), n(l[1]), n(l[2]))),
        }
    }
}

/// The rows of a map: a quantity and its values in increasing order (in the quantity's unit).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct YAxis {
    /// What the rows vary.
    pub quantity: Quantity,
    /// One value per row, bottom to top.
    pub values: Vec<f64>,
}

/// A `yAxis` as JSON: `values`, or `from`, `to`, `count` (log-spaced).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct YAxisSpec {
    /// What the rows vary.
    pub quantity: Quantity,
    /// The values, increasing.
    #[serde(default)]
    pub values: Option<Vec<f64>>,
    /// The first value of a log-spaced axis.
    #[serde(default)]
    pub from: Option<f64>,
    /// The last value of a log-spaced axis.
    #[serde(default)]
    pub to: Option<f64>,
    /// The number of values of a log-spaced axis.
    #[serde(default, deserialize_with = "scenario::whole_or_null")]
    pub count: Option<u32>,
}

fn invalid(path: &str, rule: impl Into<String>, value: impl Into<String>) -> ScenarioError {
    ScenarioError::Invalid {
        path: path.into(),
        rule: rule.into(),
        value: value.into(),
    }
}

impl YAxisSpec {
    /// The axis this spec describes.
    ///
    /// # Errors
    /// Both or neither of `values` and `from`/`to`/`count`, a missing one of the three, or a
    /// range that is not positive and increasing, named by its path under `yAxis`.
    pub fn resolve(&self) -> Result<YAxis, ScenarioError> {
        let range = (self.from, self.to, self.count);
        let values = match (&self.values, range) {
            (Some(v), (None, None, None)) => v.clone(),
            (None, (Some(from), Some(to), Some(count))) => log_spaced(from, to, count as usize)?,
            (Some(_), _) => {
                return Err(invalid(
                    "yAxis",
                    "either `values` or `from`, `to` and `count`",
                    "both",
                ))
            }
            (None, _) => {
                let missing = [("from", self.from.is_none()), ("to", self.to.is_none())]
                    .into_iter()
                    .chain([("count", self.count.is_none())])
                    .filter(|m| m.1)
                    .map(|m| m.0)
                    .collect::<Vec<_>>()
                    .join(", ");
                return Err(invalid(
                    "yAxis",
                    "`values`, or `from`, `to` and `count`",
                    format!("no {missing}"),
                ));
            }
        };
        let values = match self.quantity {
            Quantity::Encoder if self.values.is_none() => {
                values.into_iter().map(f64::round).collect()
            }
            _ => values,
        };
        Ok(YAxis {
            quantity: self.quantity,
            values,
        })
    }
}

/// `count` values from `from` to `to` spaced evenly on a log scale.
fn log_spaced(from: f64, to: f64, count: usize) -> Result<Vec<f64>, ScenarioError> {
    let n = scenario::format_number;
    if !(from.is_finite() && from > 0.0) {
        return Err(invalid("yAxis.from", "> 0", n(from)));
    }
    if count == 0 || count > CELLS_MAX {
        return Err(invalid(
            "yAxis.count",
            format!("from 1 to {CELLS_MAX}"),
            count.to_string(),
        ));
    }
    if !(to.is_finite() && (to > from || (count == 1 && to == from))) {
        return Err(invalid("yAxis.to", format!("> from ({})", n(from)), n(to)));
    }
    let ratio = to / from;
    Ok((0..count)
        .map(|j| match j {
            0 => from,
            j if j + 1 == count => to,
            j => from * ratio.powf(j as f64 / (count - 1) as f64),
        })
        .collect())
}

impl YAxis {
    /// Checks the values against their quantity's rule and `base` (the sweep's scenario, whose
    /// field of the same quantity must be unset); `d0_count` bounds the cells.
    ///
    /// # Errors
    /// The first broken rule, at `yAxis.values[i]` (or the spec's conflicting field).
    pub fn validate(&self, base: &Scenario, d0_count: usize) -> Result<(), ScenarioError> {
        let q = self.quantity;
        if let Some(given) = q.is_set(base) {
            return Err(invalid(
                q.name(),
                format!(
                    "absent with yAxis.quantity {}: the axis sets it per row",
                    q.name()
                ),
                given,
            ));
        }
        let count = self.values.len();
        if count == 0 || d0_count.saturating_mul(count) > CELLS_MAX {
            return Err(invalid(
                "yAxis.values",
                format!("1 or more values with d0.count · values ≤ {CELLS_MAX}"),
                format!("{count} values (× {d0_count})"),
            ));
        }
        let n = scenario::format_number;
        for (i, &v) in self.values.iter().enumerate() {
            let path = format!("yAxis.values[{i}]");
            let rule = match q {
                Quantity::Step => (v > 0.0 && v <= TAU)
                    .then_some(())
                    .ok_or(format!("> 0 and ≤ {TAU:.6} (a step magnitude in rad)")),
                Quantity::Encoder => {
                    let whole = v.fract() == 0.0;
                    (whole && v >= ENCODER_MIN as f64 && v <= ENCODER_MAX as f64)
                        .then_some(())
                        .ok_or(format!(
                            "a whole number of counts from {ENCODER_MIN} to {ENCODER_MAX}"
                        ))
                }
                Quantity::ControlRate | Quantity::TorqueLimit => Ok(()),
            };
            if !v.is_finite() {
                return Err(invalid(&path, "a finite number", n(v)));
            }
            rule.map_err(|r| invalid(&path, r, n(v)))?;
            // The scenario's own rules for the field (rate bounds, control instants, Nyquist).
            let mut probe = Scenario {
                q0: [0.0; 2],
                target: [0.0; 2],
                ..base.clone()
            };
            q.apply(&mut probe, v);
            probe.validate().map_err(|e| match e {
                ScenarioError::Invalid { path: p, rule, .. } if p.starts_with(q.name()) => {
                    invalid(&path, rule, n(v))
                }
                other => other,
            })?;
            if i > 0 && v <= self.values[i - 1] {
                return Err(invalid(
                    &path,
                    format!("> yAxis.values[{}] ({})", i - 1, n(self.values[i - 1])),
                    n(v),
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_spacing_hits_both_ends_with_a_constant_ratio() {
        let v = log_spaced(10.0, 1000.0, 5).unwrap();
        assert_eq!((v[0], v[4]), (10.0, 1000.0));
        for w in v.windows(2) {
            assert!((w[1] / w[0] - 10f64.sqrt()).abs() < 1e-12, "{v:?}");
        }
        assert_eq!(log_spaced(7.0, 7.0, 1).unwrap(), vec![7.0]);
    }

    #[test]
    fn encoder_ranges_round_to_whole_counts() {
        let spec = YAxisSpec {
            quantity: Quantity::Encoder,
            values: None,
            from: Some(100.0),
            to: Some(1000.0),
            count: Some(3),
        };
        // 100·√10 = 316.23 → 316.
        assert_eq!(spec.resolve().unwrap().values, vec![100.0, 316.0, 1000.0]);
    }

    #[test]
    fn apply_sets_the_field_of_the_quantity() {
        let mut s = Scenario::new(crate::robot::Mode::Serial, [1.0, 0.0]);
        Quantity::ControlRate.apply(&mut s, 250.0);
        Quantity::Encoder.apply(&mut s, 4096.0);
        Quantity::TorqueLimit.apply(&mut s, 12.5);
        assert_eq!(s.control_rate, Some(250.0));
        assert_eq!(s.encoder, Some(4096));
        assert_eq!(s.torque_limit, Some([12.5; 3]));
    }
}
