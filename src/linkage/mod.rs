//! What the SEPA robot looks like, and how close it comes to a singular configuration (SPEC §9).
//!
//! **The geometry is inferred from eq. 9**, not taken from the robot's own description (the
//! paper's reference 16 is not available): it is the planar linkage that reproduces eq. 9's M
//! from the paper's data (uniform 1 kg rods of length 2L = ℓ = 1 m: M11 = M22 = 1/3 + 1 + 1/3 =
//! 1.667 against 1.66, coupling 1.0 against 0.996). It is used to **draw** the robot and to
//! measure closeness to singular configurations; the dynamics stay eqs. 9–11 ([`crate::robot`]).
//!
//! Positions in metres in the horizontal plane, x to the right and y up, angles in rad measured
//! anticlockwise from x:
//! - base: joints A and B coaxial at the origin;
//! - `parallel`, `redundant`: the rhombus A–C–P–D with C = ℓ(cos q1, sin q1) (link AC),
//!   D = ℓ(cos q2, sin q2) (link BD) and P = C + D (CP ∥ BD, DP ∥ AC);
//! - `serial`: AC and BD clamped together at q1 and CP and DP together at q2, a two-link arm:
//!   D = C = ℓ(cos q1, sin q1) and P = C + ℓ(cos q2, sin q2).
//!
//! So the end effector P(q) = ℓ(cos q1 + cos q2, sin q1 + sin q2) is the same function of q in
//! every mode; the modes differ in what is drawn (D, and which motors act:
//! [`crate::robot::Mode::active_motors`]).
//!
//! # Singularity
//! J = ∂P/∂q has det J = ℓ² sin(q2 − q1), the cross product C × D of the two links (computed so,
//! from the links' cosines and sines). The measure is s = |det J| / ℓ² = |sin(q2 − q1)|: s = 0
//! when the rhombus is flat — d = q2 − q1 ≡ 0 (stretched, |P| = 2 m) or d ≡ π (folded, P at the
//! base) mod 2π; in `serial` that is the arm's stretched/folded boundary. Along a run,
//! [`Singularity`] gives s_min, its first time, the sign changes of sin d on the grid
//! (`crossings`) and the number the straight path from q0 to the target needs (`pathCrossings`,
//! the multiples of π strictly between d0 and d_target). `crossings > pathCrossings` means the
//! response itself (overshoot) carried the linkage through a flat configuration the move did not
//! need.
//!
//! # Inverse kinematics
//! [`inverse_kinematics`] inverts P(q) for the page's drag: C and D are the two solutions of
//! |C| = |D| = ℓ, C + D = P (in `serial`, C is the elbow and P − C the second link, the same
//! equations). The elbow side — the sign of sin(q2 − q1) — is kept from the current q, and each
//! angle is the representative nearest the current one (no 2π jumps while dragging).

use crate::robot::Mode;
use serde::Serialize;
use thiserror::Error;

mod along;
mod geometry;
mod inverse;
mod sincos;
mod singularity;

pub use along::along;
use along::along_with;
pub use geometry::Geometry;
use inverse::{check_finite, nearest, pick_branch, sepa_inverse};
pub use inverse::{inverse_kinematics, Inverse};
use sincos::sincos;
pub use singularity::{
    crossings, det_j, det_j_sign, measure, path_crossings, Crossings, Singularity, Tracker,
};
use singularity::{sign_of_sin, signed_measure};

/// Link length ℓ = 2L of every link with the default parameters (m); `robot.link` scales the
/// linkage (SPEC §17).
pub use crate::robot::LINK;

/// How far inside the outer boundary |P| = 2ℓ an out-of-reach point is put (m): the exactly
/// stretched pose has no elbow side, so a drag beyond reach and back would lose it.
pub const REACH_MARGIN: f64 = 1e-9;

/// A point of the plane (m).
pub type Point = [f64; 2];

/// The joint positions of one configuration (m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Pose {
    /// Joint A (base, motor A): the origin.
    #[serde(rename = "A")]
    pub a: Point,
    /// Joint B (base, motor B), coaxial with A: the origin.
    #[serde(rename = "B")]
    pub b: Point,
    /// Joint C, the far end of link AC (motor C).
    #[serde(rename = "C")]
    pub c: Point,
    /// Joint D, the far end of link BD (= C in `serial`).
    #[serde(rename = "D")]
    pub d: Point,
    /// The end effector P.
    #[serde(rename = "P")]
    pub p: Point,
}

/// The joint positions of `mode` at q (SPEC §9).
///
/// ```
/// use sepa::{linkage, robot::Mode};
/// let pose = linkage::pose(Mode::Parallel, [0.0, std::f64::consts::FRAC_PI_2]);
/// assert_eq!(pose.c, [1.0, 0.0]);
/// assert!((pose.p[0] - 1.0).abs() < 1e-15 && (pose.p[1] - 1.0).abs() < 1e-15);
/// ```
pub fn pose(mode: Mode, q: [f64; 2]) -> Pose {
    Geometry::of_mode(mode).pose(q)
}

/// [`pose`] of the SEPA in `mode` with links of length `link` (m).
fn sepa_pose(mode: Mode, link: f64, q: [f64; 2]) -> Pose {
    let (s1, c1) = sincos(q[0]);
    let (s2, c2) = sincos(q[1]);
    let c = [link * c1, link * s1];
    let second = [link * c2, link * s2];
    let p = [c[0] + second[0], c[1] + second[1]];
    let d = match mode {
        Mode::Parallel | Mode::Redundant | Mode::Arm => second,
        Mode::Serial => c,
    };
    Pose {
        a: [0.0; 2],
        b: [0.0; 2],
        c,
        d,
        p,
    }
}

/// The end effector P(q) = ℓ(cos q1 + cos q2, sin q1 + sin q2) (m), the same in every SEPA mode
/// (default ℓ; [`Geometry::end_effector`] for another robot).
pub fn end_effector(q: [f64; 2]) -> Point {
    pose(Mode::Parallel, q).p
}

/// Why a pose or an inverse kinematics was not computed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum LinkageError {
    /// An input coordinate is NaN or infinite.
    #[error("{field} must be a finite number, got {value}")]
    NotFinite {
        /// The argument and index (`p[0]`, `qNear[1]`).
        field: String,
        /// The value.
        value: f64,
    },
}
