//! Step-response and torque metrics (SPEC §5).
//!
//! For a joint with step s = q_d − q0 ≠ 0 the normalised response is r(t) = (q(t) − q0)/s on the
//! output grid; the definitions are MATLAB `stepinfo`'s, taken relative to the initial value:
//! overshoot 100·max(0, max r − 1) %, peak time (first time r is largest), rise time (10 % → 90 %)
//! and settling time (earliest time after which |r − 1| ≤ 2 % holds to the end of the run).
//! r is computed as (q − q0)·(1/s), within an ulp of the quotient: a sample that lies within an
//! ulp of a threshold (10 %, 90 %, the 2 % band) may fall on the other side of it than the exact
//! quotient would put it, which moves that time by one grid step at most.

use serde::Serialize;

/// Settling band of the settling time: |r − 1| ≤ 2 %.
pub const SETTLING_BAND: f64 = 0.02;

/// Step metrics of one joint (SPEC §5). Times in s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct StepMetrics {
    /// 100 · max(0, max r − 1).
    pub overshoot_pct: f64,
    /// First time at which r is largest.
    pub peak_time: f64,
    /// First t with r ≥ 0.9 minus first t with r ≥ 0.1; `None` if 0.9 is never reached.
    pub rise_time: Option<f64>,
    /// Earliest t after which |r − 1| ≤ 0.02 holds to the end; `None` if it fails at tEnd.
    pub settling_time: Option<f64>,
}

/// The normalised response r = (q − q0)/s of a step s ≠ 0, as multiplications by 1/s, within an
/// ulp of the quotient (a division per sample would be half the cost of the metrics); shared by [`step_metrics`] and the sweep's lean
/// path so that both give the same bits.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Response {
    q0: f64,
    /// 1, or 2^600 for a step below 2^−1024 in magnitude, whose reciprocal would overflow.
    scale: f64,
    /// 1/(scale·s), finite for every s ≠ 0.
    inv_step: f64,
}

impl Response {
    /// The response of a step `step` ≠ 0 from `q0`.
    pub(crate) fn new(q0: f64, step: f64) -> Self {
        // Scaling by a power of two is exact, so r = ((q − q0)·scale)·(1/(scale·s)) has the bits
        // of (q − q0)·(1/s) whenever 1/s is finite.
        let scale = if (1.0 / step).is_finite() {
            1.0
        } else {
            2f64.powi(600)
        };
        Response {
            q0,
            scale,
            inv_step: 1.0 / (step * scale),
        }
    }

    /// r at joint angle `q`.
    #[inline]
    pub(crate) fn at(&self, q: f64) -> f64 {
        (q - self.q0) * self.scale * self.inv_step
    }
}

/// Metrics of the response `q` (on grid `t`) from `q0` towards `target`; `None` for a zero step.
pub fn step_metrics(t: &[f64], q: &[f64], q0: f64, target: f64) -> Option<StepMetrics> {
    let s = target - q0;
    if s == 0.0 || t.is_empty() {
        return None;
    }
    let response = Response::new(q0, s);
    // The first largest r, by four independent running maxima (its value and first sample do
    // not depend on the order the samples are compared in, so this is the serial search's
    // result without its chain of dependent comparisons); then the first r ≥ 10 % and ≥ 90 % by
    // searches that stop early, and the last sample outside the settling band by one from the
    // end.
    let (peak, r_peak) = first_largest(q, &response);
    let first = |level: f64| {
        q.iter()
            .position(|&qj| response.at(qj) >= level)
            .map(|j| t[j])
    };
    let (first10, first90) = (first(0.1), first(0.9));
    let last_out = q
        .iter()
        .rposition(|&qj| (response.at(qj) - 1.0).abs() > SETTLING_BAND);
    let rise_time = match (first10, first90) {
        (Some(t10), Some(t90)) => Some(t90 - t10),
        _ => None,
    };
    Some(StepMetrics {
        overshoot_pct: overshoot_pct(r_peak),
        peak_time: t[peak],
        rise_time,
        settling_time: settling_time(t, last_out),
    })
}

/// The first sample of the largest r over the non-empty `q` and that r, NaN skipped: the result
/// of the serial search `if r > m { (j, m) = (i, r) }` from (0, r(q[0])), in four lanes.
fn first_largest(q: &[f64], response: &Response) -> (usize, f64) {
    let start = (0, response.at(q[0]));
    let mut lanes = [start; 4];
    let chunks = q.chunks_exact(4);
    let tail = chunks.remainder();
    for (c, chunk) in chunks.enumerate() {
        for (k, lane) in lanes.iter_mut().enumerate() {
            let r = response.at(chunk[k]);
            if r > lane.1 {
                *lane = (4 * c + k, r);
            }
        }
    }
    // The tail comes after every chunk, so lane 0 still holds its first largest.
    for (k, &qj) in tail.iter().enumerate() {
        let r = response.at(qj);
        if r > lanes[0].1 {
            lanes[0] = (q.len() - tail.len() + k, r);
        }
    }
    // The largest value, and of equal ones the earliest sample.
    lanes.into_iter().fold(start, |best, lane| {
        if lane.1 > best.1 || (lane.1 == best.1 && lane.0 < best.0) {
            lane
        } else {
            best
        }
    })
}

/// 100 · max(0, r_peak − 1): the overshoot (%) of a response whose largest r is `r_peak`.
pub(crate) fn overshoot_pct(r_peak: f64) -> f64 {
    100.0 * (r_peak - 1.0).max(0.0)
}

/// The settling time on grid `t` given the last sample outside the band: the next grid time,
/// `t[0]` if no sample is outside, `None` if the last one is.
pub(crate) fn settling_time(t: &[f64], last_out: Option<usize>) -> Option<f64> {
    match last_out {
        None => t.first().copied(),
        Some(j) => t.get(j + 1).copied(),
    }
}

/// One value per motor A, B, C (serialised with those names).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Motors<T> {
    /// Motor A.
    #[serde(rename = "A")]
    pub a: T,
    /// Motor B.
    #[serde(rename = "B")]
    pub b: T,
    /// Motor C.
    #[serde(rename = "C")]
    pub c: T,
}

impl<T> Motors<T> {
    /// The three values in A, B, C order.
    pub fn as_array(&self) -> [&T; 3] {
        [&self.a, &self.b, &self.c]
    }
}

/// Peak torque per motor and the effort of a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TorqueStats {
    /// max |τ| per motor (N·m).
    pub peak: Motors<f64>,
    /// ∫ (τA² + τB² + τC²) dt by the trapezoid rule on the grid (N²·m²·s).
    pub effort: f64,
    /// Per motor, the fraction of the run spent at its torque limit (SPEC §12,
    /// [`crate::realtime::saturated_fraction`]); only with a `torqueLimit`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub saturated: Option<Motors<f64>>,
}

/// Peak and effort of the motor torques `motors` on grid `t` (each series at least as long):
/// max |τ| per motor from 0 (NaN skipped), and ∫ (τA² + τB² + τC²) dt by the trapezoid rule in
/// grid order.
pub fn torque_stats(t: &[f64], motors: &Motors<Vec<f64>>) -> TorqueStats {
    let n = t.len();
    let (a, b, c) = (&motors.a[..n], &motors.b[..n], &motors.c[..n]);
    let mut peak = [0.0_f64; 3];
    let mut effort = 0.0;
    let mut p_prev = 0.0;
    for j in 0..n {
        let tau = [a[j], b[j], c[j]];
        for (peak, tau) in peak.iter_mut().zip(tau) {
            // `peak.max(|τ|)` by a comparison (a NaN τ leaves the peak as max would): `f64::max`
            // is a call to `fmax` in wasm.
            if tau.abs() > *peak {
                *peak = tau.abs();
            }
        }
        let p = tau[0] * tau[0] + tau[1] * tau[1] + tau[2] * tau[2];
        if j > 0 {
            effort += 0.5 * (t[j] - t[j - 1]) * (p + p_prev);
        }
        p_prev = p;
    }
    let [a, b, c] = peak;
    TorqueStats {
        peak: Motors { a, b, c },
        effort,
        saturated: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn grid(n: usize, dt: f64) -> Vec<f64> {
        (0..n).map(|j| j as f64 * dt).collect()
    }

    #[test]
    fn the_peak_is_the_serial_first_largest_sample() {
        // The serial definition: the first sample that beats every earlier one (NaN never does).
        let serial = |q: &[f64], response: &Response| {
            let (mut peak, mut r_peak) = (0, response.at(q[0]));
            for (j, &qj) in q.iter().enumerate().skip(1) {
                if response.at(qj) > r_peak {
                    (peak, r_peak) = (j, response.at(qj));
                }
            }
            (peak, r_peak)
        };
        // Short and long series of few distinct values (ties), NaNs, and both step signs.
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        for len in (1..40).chain([1001, 1003]) {
            for trial in 0..50 {
                let q: Vec<f64> = (0..len)
                    .map(|_| {
                        seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
                        match seed >> 60 {
                            0 if trial % 3 == 0 => f64::NAN,
                            v => (v % 7) as f64 * 0.25 - 0.5,
                        }
                    })
                    .collect();
                for step in [1.0, -0.7] {
                    let response = Response::new(0.1, step);
                    let (peak, r_peak) = first_largest(&q, &response);
                    let (want_peak, want) = serial(&q, &response);
                    assert_eq!(r_peak.to_bits(), want.to_bits(), "{q:?}");
                    assert_eq!(peak, want_peak, "{q:?}");
                }
            }
        }
    }

    #[test]
    fn first_order_lag_has_its_closed_form_rise_and_settling() {
        // q = 1 − e^{−t}: rise = ln 9 ≈ 2.197, settling = ln 50 ≈ 3.912, no overshoot.
        let t = grid(100_001, 1e-4);
        let q: Vec<f64> = t.iter().map(|t| 1.0 - (-t).exp()).collect();
        let m = step_metrics(&t, &q[..t.len()], 0.0, 1.0).unwrap();
        assert_eq!(m.overshoot_pct, 0.0);
        assert_relative_eq!(m.rise_time.unwrap(), 9f64.ln(), epsilon = 2e-4);
        // Earliest grid point with |r − 1| ≤ 2 % for good: the first t ≥ ln 50.
        assert_relative_eq!(m.settling_time.unwrap(), 50f64.ln(), epsilon = 2e-4);
        assert_eq!(m.peak_time, *t.last().unwrap());
    }

    #[test]
    fn underdamped_second_order_overshoot_matches_closed_form() {
        // ζ = 0.2, ω = 1: overshoot = exp(−πζ/√(1−ζ²)) ≈ 52.66 %, peak at π/ω_d.
        let (z, w) = (0.2_f64, 1.0_f64);
        let wd = w * (1.0 - z * z).sqrt();
        let t = grid(60_001, 1e-3);
        let q: Vec<f64> = t
            .iter()
            .map(|&t| 1.0 - (-z * w * t).exp() * ((wd * t).cos() + z * w / wd * (wd * t).sin()))
            .collect();
        // A negative step from 2 to −1 scaled: the metrics are relative to q0 and s.
        let q_neg: Vec<f64> = q.iter().map(|r| 2.0 - 3.0 * r).collect();
        let m = step_metrics(&t, &q_neg, 2.0, -1.0).unwrap();
        let expected = 100.0 * (-std::f64::consts::PI * z / (1.0 - z * z).sqrt()).exp();
        assert_relative_eq!(m.overshoot_pct, expected, epsilon = 1e-4);
        assert_relative_eq!(m.peak_time, std::f64::consts::PI / wd, epsilon = 1e-3);
        assert!(m.settling_time.unwrap() > 15.0);
    }

    #[test]
    fn zero_step_has_no_metrics_and_unsettled_runs_have_null_settling() {
        let t = grid(11, 0.1);
        assert_eq!(step_metrics(&t, &[1.0; 11], 1.0, 1.0), None);
        let q: Vec<f64> = t.iter().map(|t| 0.5 * t).collect(); // reaches r = 0.5 only
        let m = step_metrics(&t, &q, 0.0, 1.0).unwrap();
        assert_eq!((m.rise_time, m.settling_time), (None, None));
    }

    #[test]
    fn effort_is_the_trapezoid_of_the_squared_torques() {
        let t = grid(3, 0.5);
        let motors = Motors {
            a: vec![1.0, 1.0, 1.0],
            b: vec![0.0, 2.0, 0.0],
            c: vec![0.0, 0.0, -3.0],
        };
        let s = torque_stats(&t, &motors);
        // power = [1, 5, 10] → 0.25·(1+5) + 0.25·(5+10) = 5.25
        assert_relative_eq!(s.effort, 5.25);
        assert_eq!(
            s.peak,
            Motors {
                a: 1.0,
                b: 2.0,
                c: 3.0
            }
        );
    }
}
