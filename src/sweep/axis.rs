//! One axis of the uniformity map's grid: `count` uniform points from `min` to `max`, and the
//! rule its bounds are checked against.

use crate::scenario::{self, ScenarioError};
use serde::{Deserialize, Serialize};

/// A uniform axis of `count` points from `min` to `max` inclusive.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axis {
    /// First value.
    pub min: f64,
    /// Last value.
    pub max: f64,
    /// Number of points, ≥ 1 (1 gives `min` alone).
    #[serde(deserialize_with = "scenario::integer")]
    pub count: usize,
}

impl Axis {
    /// The `j`-th value, min + j·(max − min)/(count − 1); exactly `max` at the end.
    pub fn value(&self, j: usize) -> f64 {
        if self.count <= 1 {
            self.min
        } else if j + 1 == self.count {
            self.max
        } else {
            self.min + j as f64 * (self.max - self.min) / (self.count - 1) as f64
        }
    }

    /// Every value in order.
    pub fn values(&self) -> Vec<f64> {
        (0..self.count).map(|j| self.value(j)).collect()
    }

    pub(super) fn validate(
        &self,
        name: &str,
        lo: f64,
        hi: f64,
        lo_open: bool,
    ) -> Result<(), ScenarioError> {
        let invalid = |field: &str, rule: String, value: String| ScenarioError::Invalid {
            path: format!("{name}.{field}"),
            rule,
            value,
        };
        let range = if lo_open {
            format!("> {lo} and ≤ {hi:.6}")
        } else {
            format!("within [{lo:.6}, {hi:.6}]")
        };
        for (field, v) in [("min", self.min), ("max", self.max)] {
            let below = if lo_open { v <= lo } else { v < lo };
            if !v.is_finite() || below || v > hi {
                return Err(invalid(field, range.clone(), scenario::format_number(v)));
            }
        }
        if self.count == 0 {
            return Err(invalid("count", "≥ 1".into(), "0".into()));
        }
        if self.max < self.min || (self.count > 1 && self.max == self.min) {
            let rule = if self.count > 1 {
                format!("> min ({}) when count > 1", self.min)
            } else {
                format!("≥ min ({})", self.min)
            };
            return Err(invalid("max", rule, scenario::format_number(self.max)));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn axis_values_are_uniform_and_hit_both_ends() {
        let a = Axis {
            min: -PI,
            max: PI,
            count: 5,
        };
        let v = a.values();
        assert_eq!((v[0], v[4]), (-PI, PI));
        assert!((v[2]).abs() < 1e-15 && (v[1] + PI / 2.0).abs() < 1e-15);
        let one = Axis { count: 1, ..a };
        assert_eq!(one.values(), vec![-PI]);
    }
}
