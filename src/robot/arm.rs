//! The planar two-link serial arm in a vertical plane (SPEC §17): the arm of every robotics
//! course, where gravity makes the `+ G(q)` of the paper's eqs. 2 and 4 matter.
//!
//! q1 is the shoulder angle from the horizontal (x to the right, y up), q2 the elbow angle
//! relative to link 1, both anticlockwise (rad). Link i has mass m_i (kg), length l_i (m), its
//! centre of mass at lc_i from its proximal joint (m) and inertia I_i about that centre
//! (kg·m²); g (m/s²) points along −y. With p1 = m1·lc1² + m2·(l1² + lc2²) + I1 + I2,
//! p2 = m2·lc2² + I2 and p3 = m2·l1·lc2:
//!
//! ```text
//! M = | p1 + 2p3·cos q2   p2 + p3·cos q2 |   h = | −p3·sin q2·(2q̇1q̇2 + q̇2²) |
//!     | p2 + p3·cos q2    p2             |       |  p3·sin q2·q̇1²            |
//! G = | (m1·lc1 + m2·l1)·g·cos q1 + m2·lc2·g·cos(q1 + q2) |
//!     | m2·lc2·g·cos(q1 + q2)                             |
//!
//! M q̈ + h + B q̇ + G = u
//! ```
//!
//! G = ∂U/∂q for the potential U = (m1·lc1 + m2·l1)·g·sin q1 + m2·lc2·g·sin(q1 + q2), and h is
//! the Coriolis/centrifugal term of T = ½ q̇ᵀ M q̇: with u = 0 and B = 0, T + U is conserved.
//! M is positive definite for every q when the masses and inertias are positive
//! (det M ≥ I2·(m1·lc1² + m2·l1² + I1) > 0).

use nalgebra::{Matrix2, Vector2};

/// The arm's parameters (SPEC §17): `robot: {"masses", "lengths", "com", "inertias",
/// "gravity"}`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmParams {
    /// Link masses m1, m2 (kg), > 0.
    pub masses: [f64; 2],
    /// Link lengths l1, l2 (m), > 0.
    pub lengths: [f64; 2],
    /// Centres of mass lc1, lc2 from each link's proximal joint (m), in [0, l_i].
    pub com: [f64; 2],
    /// Inertias I1, I2 about each centre of mass (kg·m²), > 0.
    pub inertias: [f64; 2],
    /// Gravity g (m/s²), ≥ 0 (0: a horizontal arm).
    pub gravity: f64,
}

impl ArmParams {
    /// SPEC §17's defaults: 1 kg, 1 m links with the centre of mass mid-link and the inertia
    /// of a uniform rod about it (1/12 kg·m²), under g = 9.81 m/s².
    pub const DEFAULT: ArmParams = ArmParams {
        masses: [1.0, 1.0],
        lengths: [1.0, 1.0],
        com: [0.5, 0.5],
        inertias: [1.0 / 12.0, 1.0 / 12.0],
        gravity: 9.81,
    };
}

impl Default for ArmParams {
    fn default() -> Self {
        ArmParams::DEFAULT
    }
}

/// The arm's model: its parameters and the constants p1, p2, p3 and the gravity factors
/// computed once from them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arm {
    /// The parameters.
    pub params: ArmParams,
    p: [f64; 3],
    g1: f64,
    g2: f64,
}

impl Arm {
    /// The arm with these parameters (assumed valid: see [`super::RobotFields::model`]).
    pub fn new(params: ArmParams) -> Self {
        let ArmParams {
            masses: [m1, m2],
            lengths: [l1, _],
            com: [lc1, lc2],
            inertias: [i1, i2],
            gravity,
        } = params;
        Arm {
            params,
            p: [
                m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2) + i1 + i2,
                m2 * lc2 * lc2 + i2,
                m2 * l1 * lc2,
            ],
            g1: (m1 * lc1 + m2 * l1) * gravity,
            g2: m2 * lc2 * gravity,
        }
    }

    /// (p1, p2, p3) of the module doc (kg·m²).
    pub fn p(&self) -> [f64; 3] {
        self.p
    }

    /// M from cos q2.
    #[inline]
    pub(super) fn mass_matrix_at(&self, cos_q2: f64) -> Matrix2<f64> {
        let [p1, p2, p3] = self.p;
        let m12 = p2 + p3 * cos_q2;
        Matrix2::new(p1 + 2.0 * p3 * cos_q2, m12, m12, p2)
    }

    /// h from sin q2.
    #[inline]
    pub(super) fn coriolis_at(&self, sin_q2: f64, qdot: [f64; 2]) -> Vector2<f64> {
        let s = self.p[2] * sin_q2;
        Vector2::new(
            -s * (2.0 * qdot[0] * qdot[1] + qdot[1] * qdot[1]),
            s * qdot[0] * qdot[0],
        )
    }

    /// G(q) (N·m).
    #[inline]
    pub(super) fn gravity_at(&self, q: [f64; 2]) -> [f64; 2] {
        if self.params.gravity == 0.0 {
            return [0.0; 2];
        }
        let c12 = self.g2 * libm::cos(q[0] + q[1]);
        [self.g1 * libm::cos(q[0]) + c12, c12]
    }

    /// The potential energy U(q) of the module doc (J), 0 with the shoulder horizontal and
    /// the arm stretched along x.
    pub(super) fn potential_energy(&self, q: [f64; 2]) -> f64 {
        self.g1 * libm::sin(q[0]) + self.g2 * libm::sin(q[0] + q[1])
    }

    /// The coefficients [g1, g2] of G(q) = [g1·cos q1 + g2·cos(q1 + q2), g2·cos(q1 + q2)] (N·m):
    /// g1 = (m1·lc1 + m2·l1)·g, g2 = m2·lc2·g, as the simulator computes them.
    pub fn gravity_coefficients(&self) -> [f64; 2] {
        [self.g1, self.g2]
    }

    /// The largest |G_1| + |G_2| over every q (N·m): (m1·lc1 + m2·l1)·g + 2·m2·lc2·g.
    pub(super) fn gravity_bound(&self) -> f64 {
        self.g1 + 2.0 * self.g2
    }

    /// q̈ = M⁻¹ (u − h − B q̇ − G), with G given (computed once when the law also compensates
    /// it).
    #[inline]
    pub(super) fn acceleration(
        &self,
        q: [f64; 2],
        qdot: [f64; 2],
        u: [f64; 2],
        friction: [f64; 2],
        g: [f64; 2],
    ) -> [f64; 2] {
        let (sin_q2, cos_q2) = libm::sincos(q[1]);
        let m = self.mass_matrix_at(cos_q2);
        let (m11, m12, m22) = (m[(0, 0)], m[(0, 1)], m[(1, 1)]);
        let h = self.coriolis_at(sin_q2, qdot);
        let r0 = u[0] - h[0] - friction[0] * qdot[0] - g[0];
        let r1 = u[1] - h[1] - friction[1] * qdot[1] - g[1];
        let inv_det = 1.0 / (m11 * m22 - m12 * m12);
        [
            (m22 * r0 - m12 * r1) * inv_det,
            (m11 * r1 - m12 * r0) * inv_det,
        ]
    }

    /// The least eigenvalue of M(q) over every q (kg·m²). λ_min(M) is concave in cos q2 (a
    /// minimum of functions linear in it), so its least value over [−1, 1] is at an end.
    pub(super) fn least_inertia(&self) -> f64 {
        let least = |c: f64| {
            let m = self.mass_matrix_at(c);
            let (a, b, off) = (m[(0, 0)], m[(1, 1)], m[(0, 1)]);
            0.5 * (a + b) - (0.25 * (a - b) * (a - b) + off * off).sqrt()
        };
        least(1.0).min(least(-1.0))
    }
}

impl Default for Arm {
    fn default() -> Self {
        Arm::new(ArmParams::DEFAULT)
    }
}
