//! How close a configuration comes to a flat rhombus: det J, the measure s, the sign changes
//! along a run and the ones its straight path needs, and the run's summary.

use super::*;
use std::f64::consts::PI;

/// sin(q2 − q1) as the cross product C × D / ℓ² of the unit link directions: det J / ℓ².
#[inline]
pub(super) fn signed_measure(sc1: (f64, f64), sc2: (f64, f64)) -> f64 {
    let ((s1, c1), (s2, c2)) = (sc1, sc2);
    c1 * s2 - s1 * c2
}

/// det J / ℓ² = sin(q2 − q1), J = ∂P/∂q, signed (positive when D is anticlockwise of C): the
/// SEPA's ([`Geometry::det_j`] for the arm's sin q2).
pub fn det_j(q: [f64; 2]) -> f64 {
    signed_measure(sincos(q[0]), sincos(q[1]))
}

/// The singularity measure s = |sin(q2 − q1)| = |det J| / ℓ² (0 at a flat rhombus, 1 when the
/// links are perpendicular).
pub fn measure(q: [f64; 2]) -> f64 {
    det_j(q).abs()
}

/// A value with the sign of [`det_j`]`(q)` (and exactly `det_j(q)` where that sign is in any
/// doubt), for counting [`Crossings`] without the two `sincos`: where d = q2 − q1 lies more than
/// 10⁻⁹·π from every multiple of π, the sign of sin d is that of its half period's parity (the
/// rounding of d and of det J is below 10⁻¹² there for |q| ≤ 10³ rad), and ±1 is returned;
/// otherwise, and for larger or non-finite angles, `det_j(q)` itself. So a count over these
/// values equals the count over `det_j`, which the sweep's cells rely on.
#[inline]
pub fn det_j_sign(q: [f64; 2]) -> f64 {
    sign_of_sin(q, q[1] - q[0], det_j)
}

/// A value with the sign of sin `d` (d = q2 − q1, or the arm's q2), ±1 where d lies more than
/// 10⁻⁹·π from every multiple of π, else `det(q)` itself (see [`det_j_sign`]).
#[inline]
pub(super) fn sign_of_sin(q: [f64; 2], d: f64, det: impl Fn([f64; 2]) -> f64) -> f64 {
    const TO_INT: f64 = 1.5 / f64::EPSILON;
    let h = d * std::f64::consts::FRAC_1_PI;
    let k = (h + TO_INT) - TO_INT;
    let frac = h - k;
    if q[0].abs() <= 1e3 && q[1].abs() <= 1e3 && frac.abs() > 1e-9 {
        // d in (kπ, (k + 1)π) if frac > 0, else in ((k − 1)π, kπ); sin > 0 on even half periods.
        let half = if frac > 0.0 { k as i64 } else { k as i64 - 1 };
        if half & 1 == 0 {
            1.0
        } else {
            -1.0
        }
    } else {
        det(q)
    }
}

/// The sign changes of sin(q2 − q1) along the samples (q1[j], q2[j]): a sample where it is
/// exactly 0 is skipped, so touching a flat configuration and leaving on the same side is not a
/// crossing.
pub fn crossings(q1: &[f64], q2: &[f64]) -> usize {
    let mut tracker = Crossings::default();
    for (&a, &b) in q1.iter().zip(q2) {
        tracker.push(det_j([a, b]));
    }
    tracker.count
}

/// Counts sign changes of a series pushed one value at a time (zeros skipped).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Crossings {
    last: f64,
    /// Sign changes so far.
    pub count: usize,
}

impl Crossings {
    /// Takes the next value.
    #[inline]
    pub fn push(&mut self, v: f64) {
        if v != 0.0 {
            if self.last * v < 0.0 {
                self.count += 1;
            }
            self.last = v;
        }
    }
}

/// The half period of sin holding d: the integer k with kπ < d < (k + 1)π for the true π
/// (decided by the sign of sin d where d/π rounds to a whole number: the float `PI` lies below
/// π, so d = −`PI` is just above −π).
fn half_period(d: f64) -> f64 {
    let k = (d / PI).floor();
    let positive = libm::sin(d) > 0.0;
    let even = k.rem_euclid(2.0) == 0.0;
    if positive == even {
        k
    } else if d - k * PI < 0.5 * PI {
        k - 1.0
    } else {
        k + 1.0
    }
}

/// The flat configurations the straight path from d0 to `d_target` must pass: the multiples of
/// π strictly between them (for the true π; an end exactly at 0 is not counted).
///
/// ```
/// use sepa::linkage::path_crossings;
/// use std::f64::consts::PI;
/// assert_eq!(path_crossings(PI / 2.0, PI / 2.0 - 2.0), 1); // through d = 0
/// assert_eq!(path_crossings(0.0, 3.0), 0);
/// assert_eq!(path_crossings(-1.0, 7.0), 3); // 0, π, 2π
/// ```
pub fn path_crossings(d0: f64, d_target: f64) -> usize {
    if !(d0.is_finite() && d_target.is_finite()) || d0 == d_target {
        return 0;
    }
    let (lo, hi) = if d0 < d_target {
        (d0, d_target)
    } else {
        (d_target, d0)
    };
    // An end exactly at 0 sits on the boundary of the half periods either side of it: it is
    // taken on the side of the other end.
    let k_lo = if lo == 0.0 { 0.0 } else { half_period(lo) };
    let k_hi = if hi == 0.0 { -1.0 } else { half_period(hi) };
    (k_hi - k_lo).max(0.0) as usize
}

/// How close one run came to a flat rhombus (result field `singularity`, SPEC §9).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Singularity {
    /// s_min: the least s = |sin(q2 − q1)| on the output grid.
    pub min: f64,
    /// The first sample time at which s is least (s).
    pub t_min: f64,
    /// Sign changes of sin(q2 − q1) along the grid.
    pub crossings: usize,
    /// The multiples of π strictly between d0 and d_target ([`path_crossings`]).
    pub path_crossings: usize,
}

impl Singularity {
    /// Crossings the move did not need: `crossings − pathCrossings` (negative when the run has
    /// not yet made a crossing its path needs by the end of the grid).
    pub fn extra(&self) -> i64 {
        self.crossings as i64 - self.path_crossings as i64
    }
}

/// Follows s and the sign of sin d sample by sample (the sweep's lean path and
/// [`Singularity::of`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tracker {
    min: f64,
    t_min: f64,
    crossings: Crossings,
}

impl Default for Tracker {
    fn default() -> Self {
        Tracker {
            min: f64::INFINITY,
            t_min: f64::NAN,
            crossings: Crossings::default(),
        }
    }
}

impl Tracker {
    /// Takes det J / ℓ² = sin(q2 − q1) at time t.
    #[inline]
    pub fn push(&mut self, t: f64, det: f64) {
        let s = det.abs();
        if s < self.min {
            self.min = s;
            self.t_min = t;
        }
        self.crossings.push(det);
    }

    /// The summary, with the path's crossings from d0 = q0₂ − q0₁ to the target's d.
    pub fn finish(&self, q0: [f64; 2], target: [f64; 2]) -> Singularity {
        self.finish_between(q0[1] - q0[0], target[1] - target[0])
    }

    /// The summary, with the path's crossings from the shape angle `d0` to `d_target` (rad).
    pub fn finish_between(&self, d0: f64, d_target: f64) -> Singularity {
        Singularity {
            min: self.min,
            t_min: self.t_min,
            crossings: self.crossings.count,
            path_crossings: path_crossings(d0, d_target),
        }
    }
}

impl Singularity {
    /// The summary of the samples (t[j], q1[j], q2[j]) of a run from q0 to `target`.
    pub fn of(t: &[f64], q: [&[f64]; 2], q0: [f64; 2], target: [f64; 2]) -> Self {
        let mut tracker = Tracker::default();
        for ((&t, &a), &b) in t.iter().zip(q[0]).zip(q[1]) {
            tracker.push(t, det_j([a, b]));
        }
        tracker.finish(q0, target)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn det_j_sign_has_the_sign_of_det_j() {
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        for i in 0..200_000 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let u = (seed >> 11) as f64 / (1u64 << 53) as f64;
            let q1 = 20.0 * u - 10.0;
            // Near multiples of π too, where the fallback decides.
            let d = match i % 3 {
                0 => f64::from(i % 41 - 20) * PI + (u - 0.5) * 1e-8,
                _ => 40.0 * u - 20.0,
            };
            let q = [q1, q1 + d];
            let (a, b) = (det_j_sign(q), det_j(q));
            assert!(a.signum() == b.signum() || a == b, "{q:?}: {a} vs {b}");
        }
        assert_eq!(det_j_sign([0.0, 0.0]), 0.0);
        assert_eq!(det_j_sign([0.0, 2e3]), det_j([0.0, 2e3]));
    }

    #[test]
    fn half_periods_follow_the_true_pi() {
        assert_eq!(half_period(0.5), 0.0);
        assert_eq!(half_period(-0.5), -1.0);
        assert_eq!(half_period(PI), 0.0, "PI is below π");
        assert_eq!(half_period(-PI), -1.0, "−PI is above −π");
        assert_eq!(half_period(3.0 * PI + 0.1), 3.0);
    }
}
