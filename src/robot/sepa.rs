//! The SEPA robot's rigid-body model (paper §5.1, eqs. 9–11; SPEC §1 and §17), horizontal plane.
//!
//! With d = q2 − q1, inertias a, b and coupling c (kg·m²):
//!
//! ```text
//! M(q) = | a        c·cos d |     h(q, q̇) = | −c·sin d · q̇2² |
//!        | c·cos d  b       |                | +c·sin d · q̇1² |
//!
//! M(q) q̈ + h(q, q̇) + B q̇ = u          (G(q) = 0: horizontal plane)
//! ```
//!
//! h is the Coriolis/centrifugal term of T = ½ q̇ᵀ M q̇, so with u = 0 and B = 0 the kinetic
//! energy is conserved. M is positive definite at every d exactly when a, b > 0 and c² < a·b.
//! The link length ℓ (m) only scales the drawn linkage ([`crate::linkage`]).

use nalgebra::{Matrix2, Vector2};

/// The coupling coefficient c of eqs. 9–11 (kg·m²).
pub const COUPLING: f64 = 0.996;

/// The length ℓ = 2L of every link of the inferred linkage (m).
pub const LINK: f64 = 1.0;

/// The SEPA's own parameters (SPEC §17): `robot: {"inertia": [a, b], "coupling": c, "link": ℓ}`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sepa {
    /// The diagonal inertias (a, b) of M (kg·m²), > 0.
    pub inertia: [f64; 2],
    /// The coupling c (kg·m²), ≥ 0 with c² < a·b.
    pub coupling: f64,
    /// The link length ℓ of the drawn linkage (m), > 0.
    pub link: f64,
}

impl Sepa {
    /// M of eqs. 9–11 from cos d.
    #[inline]
    pub(super) fn mass_matrix_at(&self, cos_d: f64) -> Matrix2<f64> {
        let [a, b] = self.inertia;
        let m12 = self.coupling * cos_d;
        Matrix2::new(a, m12, m12, b)
    }

    /// h of eqs. 9–11 from sin d.
    #[inline]
    pub(super) fn coriolis_at(&self, sin_d: f64, qdot: [f64; 2]) -> Vector2<f64> {
        let s = self.coupling * sin_d;
        Vector2::new(-s * qdot[1] * qdot[1], s * qdot[0] * qdot[0])
    }

    /// q̈ = M⁻¹ (u − h − B q̇) by Cramer's rule with one reciprocal of det M ≥ ab − c² > 0.
    #[inline]
    pub(super) fn acceleration(
        &self,
        q: [f64; 2],
        qdot: [f64; 2],
        u: [f64; 2],
        friction: [f64; 2],
    ) -> [f64; 2] {
        // sin d and cos d from one argument reduction: libm's sincos shares the kernels of its sin
        // and cos, so M and h are bit for bit those of `mass_matrix_at` and `coriolis_at`.
        let (sin_d, cos_d) = libm::sincos(q[1] - q[0]);
        let m = self.mass_matrix_at(cos_d);
        let (a, m12, b) = (m[(0, 0)], m[(0, 1)], m[(1, 1)]);
        let h = self.coriolis_at(sin_d, qdot);
        let r0 = u[0] - h[0] - friction[0] * qdot[0];
        let r1 = u[1] - h[1] - friction[1] * qdot[1];
        let inv_det = 1.0 / (a * b - m12 * m12);
        [(b * r0 - m12 * r1) * inv_det, (a * r1 - m12 * r0) * inv_det]
    }

    /// The least eigenvalue of M(q) over every q (kg·m²): (a + b)/2 − √(((a − b)/2)² + c²), at
    /// |cos d| = 1.
    pub(super) fn least_inertia(&self) -> f64 {
        let [a, b] = self.inertia;
        let c = self.coupling;
        0.5 * (a + b) - (0.25 * (a - b) * (a - b) + c * c).sqrt()
    }
}
