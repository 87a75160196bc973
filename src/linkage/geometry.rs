//! The drawn geometry of a robot with its own parameters (SPEC §17): the SEPA's linkage scaled by
//! its link length ℓ, or the two-link arm with link lengths l1, l2.
//!
//! The arm: base (shoulder motor) at the origin, elbow E = l1·(cos q1, sin q1) (elbow motor),
//! tip P = E + l2·(cos(q1 + q2), sin(q1 + q2)) = the result's `endEffector`. As a [`Pose`] the
//! base is A = B, the elbow C = D, the tip P (the SEPA's serial mode drawn the same way). Its
//! singularity measure is s = |sin q2| = |det J| / (l1·l2): 0 stretched (q2 ≡ 0, |P| = l1 + l2)
//! and folded (q2 ≡ π, |P| = |l1 − l2|); `crossings` and `pathCrossings` count the sign changes
//! of sin q2 (the multiples of π between q2 at the start and at the target).

use super::*;
use crate::robot::{Model, Robot};
use std::f64::consts::PI;

/// What the linkage looks like: everything the drawing, the singularity measure and the
/// inverse kinematics need of a robot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Geometry {
    /// The SEPA's linkage of SPEC §9 in `mode`, every link of length `link` (m).
    Sepa {
        /// The SEPA mode (which links are clamped together).
        mode: Mode,
        /// ℓ (m).
        link: f64,
    },
    /// The two-link arm.
    Arm {
        /// l1, l2 (m).
        lengths: [f64; 2],
    },
}

impl Geometry {
    /// The geometry of `robot`.
    pub fn of(robot: &Robot) -> Self {
        match &robot.model {
            Model::Sepa(s) => Geometry::Sepa {
                mode: robot.mode,
                link: s.link,
            },
            Model::Arm(a) => Geometry::Arm {
                lengths: a.params.lengths,
            },
        }
    }

    /// The geometry of `mode` with the default parameters.
    pub fn of_mode(mode: Mode) -> Self {
        Geometry::of(&Robot::new(mode))
    }

    /// The shape angle whose sine is the singularity measure (rad): d = q2 − q1 for the SEPA,
    /// q2 for the arm.
    #[inline]
    pub fn shape(&self, q: [f64; 2]) -> f64 {
        match self {
            Geometry::Sepa { .. } => q[1] - q[0],
            Geometry::Arm { .. } => q[1],
        }
    }

    /// The farthest the end effector reaches (m): 2ℓ, or l1 + l2.
    pub fn reach(&self) -> f64 {
        match *self {
            Geometry::Sepa { link, .. } => 2.0 * link,
            Geometry::Arm { lengths: [l1, l2] } => l1 + l2,
        }
    }

    /// The nearest the end effector comes to the base (m): 0, or |l1 − l2| (folded).
    pub fn inner_reach(&self) -> f64 {
        match *self {
            Geometry::Sepa { .. } => 0.0,
            Geometry::Arm { lengths: [l1, l2] } => (l1 - l2).abs(),
        }
    }

    /// The joint positions at q (m).
    pub fn pose(&self, q: [f64; 2]) -> Pose {
        match *self {
            Geometry::Sepa { mode, link } => sepa_pose(mode, link, q),
            Geometry::Arm { lengths: [l1, l2] } => {
                let (s1, c1) = sincos(q[0]);
                let (s12, c12) = sincos(q[0] + q[1]);
                let elbow = [l1 * c1, l1 * s1];
                Pose {
                    a: [0.0; 2],
                    b: [0.0; 2],
                    c: elbow,
                    d: elbow,
                    p: [l1 * c1 + l2 * c12, l1 * s1 + l2 * s12],
                }
            }
        }
    }

    /// The end effector at q (m).
    pub fn end_effector(&self, q: [f64; 2]) -> Point {
        self.pose(q).p
    }

    /// The signed singularity measure: sin(q2 − q1) for the SEPA (det J / ℓ²), sin q2 for the
    /// arm (det J / (l1·l2)), each as the cross product of the links' directions.
    pub fn det_j(&self, q: [f64; 2]) -> f64 {
        match self {
            Geometry::Sepa { .. } => det_j(q),
            Geometry::Arm { .. } => signed_measure(sincos(q[0]), sincos(q[0] + q[1])),
        }
    }

    /// A value with the sign of [`Geometry::det_j`], cheaper (see [`det_j_sign`]).
    #[inline]
    pub fn det_j_sign(&self, q: [f64; 2]) -> f64 {
        match self {
            Geometry::Sepa { .. } => det_j_sign(q),
            Geometry::Arm { .. } => sign_of_sin(q, q[1], |q| self.det_j(q)),
        }
    }

    /// The flat configurations the straight path from q0 to `target` must pass
    /// ([`path_crossings`] of the shape angle).
    pub fn path_crossings(&self, q0: [f64; 2], target: [f64; 2]) -> usize {
        path_crossings(self.shape(q0), self.shape(target))
    }

    /// The end-effector path and the singularity summary of a run ([`along`] for this
    /// geometry).
    pub fn along(
        &self,
        t: &[f64],
        q: [&[f64]; 2],
        q0: [f64; 2],
        target: [f64; 2],
    ) -> ([Vec<f64>; 2], Singularity) {
        along_with(self, t, q, q0, target)
    }

    /// The summary of the samples (t[j], q1[j], q2[j]) of a run from q0 to `target`
    /// ([`Singularity::of`] for this geometry).
    pub fn singularity(
        &self,
        t: &[f64],
        q: [&[f64]; 2],
        q0: [f64; 2],
        target: [f64; 2],
    ) -> Singularity {
        let mut tracker = Tracker::default();
        for ((&t, &a), &b) in t.iter().zip(q[0]).zip(q[1]) {
            tracker.push(t, self.det_j([a, b]));
        }
        tracker.finish_between(self.shape(q0), self.shape(target))
    }

    /// The joint angles that put the end effector at `p` (m), keeping the elbow side (the
    /// sign of the singularity measure) of `q_near` and each angle nearest `q_near`'s: the
    /// SEPA's as [`inverse_kinematics`]; the arm's below.
    ///
    /// The arm: cos q2 = (|P|² − l1² − l2²)/(2·l1·l2), q2 = ±acos of it with the sign of
    /// sin q2 at `q_near` (at a flat `q_near`, the nearer of the two), and q1 = atan2(P) −
    /// atan2(l2·sin q2, l1 + l2·cos q2). A point beyond reach is clamped radially just inside
    /// |P| = l1 + l2 ([`REACH_MARGIN`]), one inside the folded circle |P| = |l1 − l2| just
    /// outside it (`clamped` true); the base itself with l1 = l2 is the folded pose with q1
    /// kept.
    ///
    /// # Errors
    /// [`LinkageError::NotFinite`] for a NaN or infinite coordinate.
    pub fn inverse_kinematics(&self, p: Point, q_near: [f64; 2]) -> Result<Inverse, LinkageError> {
        check_finite(p, q_near)?;
        Ok(match *self {
            Geometry::Sepa { link, .. } => sepa_inverse(link, p, q_near),
            Geometry::Arm { lengths } => self.arm_inverse(lengths, p, q_near),
        })
    }

    fn arm_inverse(&self, [l1, l2]: [f64; 2], p: Point, q_near: [f64; 2]) -> Inverse {
        let r = libm::hypot(p[0], p[1]);
        let (outer, inner) = (l1 + l2 - REACH_MARGIN, (l1 - l2).abs() + REACH_MARGIN);
        if r == 0.0 && l1 == l2 {
            let q1 = q_near[0];
            let up = nearest(PI, q_near[1]);
            let down = nearest(-PI, q_near[1]);
            let q2 = if (up - q_near[1]).abs() <= (down - q_near[1]).abs() {
                up
            } else {
                down
            };
            return Inverse {
                q: [q1, q2],
                p: self.end_effector([q1, q2]),
                clamped: false,
            };
        }
        let (radius, clamped) = if r > outer {
            (outer, true)
        } else if r < inner {
            (inner, true)
        } else {
            (r, false)
        };
        // The direction of P (along q_near's first link when P is the base).
        let heading = if r > 0.0 {
            libm::atan2(p[1], p[0])
        } else {
            q_near[0]
        };
        let cos_q2 = ((radius * radius - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)).clamp(-1.0, 1.0);
        let elbow = libm::acos(cos_q2);
        let branch = |side: f64| {
            let q2 = side * elbow;
            let q1 = heading - libm::atan2(l2 * libm::sin(q2), l1 + l2 * cos_q2);
            [nearest(q1, q_near[0]), nearest(q2, q_near[1])]
        };
        let q = pick_branch(self.det_j(q_near), q_near, branch);
        Inverse {
            q,
            p: self.end_effector(q),
            clamped,
        }
    }
}
