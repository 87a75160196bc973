//! Inverse kinematics for the page's drag: the joint angles that put the end effector at a point.

use super::*;
use std::f64::consts::{PI, TAU};

/// What [`inverse_kinematics`] found.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Inverse {
    /// The joint angles (rad), each the representative nearest the given q.
    pub q: [f64; 2],
    /// The end effector they give, P(q): the asked point, or where it was clamped to (m).
    pub p: Point,
    /// Whether the asked point was out of reach and clamped onto |P| = 2ℓ − [`REACH_MARGIN`].
    pub clamped: bool,
}

/// The angle θ + 2πk nearest `near`.
pub(super) fn nearest(theta: f64, near: f64) -> f64 {
    theta + TAU * ((near - theta) / TAU).round()
}

/// Of an inverse kinematics' two solutions `branch(1.0)` and `branch(-1.0)`, the one on the side
/// `side` (the sign of det J at `q_near`) is kept; at a flat `q_near` (side 0), the one nearer it.
pub(super) fn pick_branch(
    side: f64,
    q_near: [f64; 2],
    branch: impl Fn(f64) -> [f64; 2],
) -> [f64; 2] {
    if side > 0.0 {
        branch(1.0)
    } else if side < 0.0 {
        branch(-1.0)
    } else {
        let (a, b) = (branch(1.0), branch(-1.0));
        let dist = |q: [f64; 2]| (q[0] - q_near[0]).abs() + (q[1] - q_near[1]).abs();
        if dist(a) <= dist(b) {
            a
        } else {
            b
        }
    }
}

/// The joint angles that put the end effector at `p` (m), for the page's drag (SPEC §9, §14).
///
/// C and D solve |C| = |D| = ℓ, C + D = P: C, D = P/2 ± h·n with n the unit normal of P and
/// h = √(ℓ² − |P|²/4) (in `serial` the elbow C and the second link P − C: the same solutions,
/// since P(q) is the same function in every mode). Of the two, the one whose sin(q2 − q1) has
/// the sign of `q_near`'s is taken (the elbow side is kept); where `q_near` is itself flat
/// (sin = 0) the one nearer `q_near` is. Each angle is returned as the representative nearest
/// `q_near`'s.
///
/// Out of reach: a point with |P| > 2ℓ − [`REACH_MARGIN`] is clamped radially onto that circle
/// (`clamped` is then true), just inside the stretched boundary, so that the elbow side survives
/// a drag out of reach and back. The base point P = 0 (folded) is reachable with any C: q1
/// stays `q_near`'s and q2 = q1 ± π, the nearer.
///
/// # Errors
/// [`LinkageError::NotFinite`] for a NaN or infinite coordinate of `p` or `q_near`.
///
/// ```
/// use sepa::{linkage, robot::Mode};
/// let q = [0.3, 1.9];
/// let p = linkage::end_effector(q);
/// let back = linkage::inverse_kinematics(Mode::Parallel, p, [0.0, 1.5]).unwrap();
/// assert!((back.q[0] - q[0]).abs() < 1e-12 && (back.q[1] - q[1]).abs() < 1e-12);
/// ```
pub fn inverse_kinematics(mode: Mode, p: Point, q_near: [f64; 2]) -> Result<Inverse, LinkageError> {
    Geometry::of_mode(mode).inverse_kinematics(p, q_near)
}

/// Refuses a NaN or infinite coordinate of `p` or `q_near`.
pub(super) fn check_finite(p: Point, q_near: [f64; 2]) -> Result<(), LinkageError> {
    for (name, v) in [("p", p), ("qNear", q_near)] {
        for (i, &x) in v.iter().enumerate() {
            if !x.is_finite() {
                return Err(LinkageError::NotFinite {
                    field: format!("{name}[{i}]"),
                    value: x,
                });
            }
        }
    }
    Ok(())
}

/// [`inverse_kinematics`] of the SEPA with links of length `link` (m); `p` and `q_near` finite.
pub(super) fn sepa_inverse(link: f64, p: Point, q_near: [f64; 2]) -> Inverse {
    let end_effector = |q: [f64; 2]| sepa_pose(Mode::Parallel, link, q).p;
    let reach = 2.0 * link - REACH_MARGIN;
    let r = libm::hypot(p[0], p[1]);
    if r == 0.0 {
        let q1 = q_near[0];
        let up = nearest(q1 + PI, q_near[1]);
        let down = nearest(q1 - PI, q_near[1]);
        let q2 = if (up - q_near[1]).abs() <= (down - q_near[1]).abs() {
            up
        } else {
            down
        };
        return Inverse {
            q: [q1, q2],
            p: end_effector([q1, q2]),
            clamped: false,
        };
    }
    let clamped = r > reach;
    let (r, p) = if clamped {
        (reach, [p[0] * reach / r, p[1] * reach / r])
    } else {
        (r, p)
    };
    let h = (link * link - 0.25 * r * r).max(0.0).sqrt();
    let n = [-p[1] / r, p[0] / r];
    let mid = [0.5 * p[0], 0.5 * p[1]];
    // D anticlockwise of C (sin d > 0): C = P/2 − h n, D = P/2 + h n.
    let branch = |side: f64| {
        let c = [mid[0] - side * h * n[0], mid[1] - side * h * n[1]];
        let d = [mid[0] + side * h * n[0], mid[1] + side * h * n[1]];
        [
            nearest(libm::atan2(c[1], c[0]), q_near[0]),
            nearest(libm::atan2(d[1], d[0]), q_near[1]),
        ]
    };
    let q = pick_branch(det_j(q_near), q_near, branch);
    Inverse {
        q,
        p: end_effector(q),
        clamped,
    }
}
