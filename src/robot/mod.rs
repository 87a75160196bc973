//! The SEPA robot in the horizontal plane (paper §5.1, eqs. 9–11; SPEC §1).
//!
//! Generalised coordinates q = (q1, q2) in rad, velocities in rad/s, generalised forces u in N·m.
//! With d = q2 − q1 and c = 0.996:
//!
//! ```text
//! M(q) = | a        c·cos d |     h(q, q̇) = | −c·sin d · q̇2² |
//!        | c·cos d  b       |                | +c·sin d · q̇1² |
//!
//! M(q) q̈ + h(q, q̇) + B q̇ = u          (G(q) = 0: horizontal plane)
//! ```
//!
//! h is the Coriolis/centrifugal term of T = ½ q̇ᵀ M q̇, so with u = 0 and B = 0 the kinetic energy
//! is conserved. The three operating modes differ only in (a, b) and in how the motor torques
//! τA, τB, τC make up u ([`Mode::motor_torques`]).

use nalgebra::{Matrix2, Vector2};
use serde::{Deserialize, Serialize};

/// The coupling coefficient c of eqs. 9–11 (kg·m²).
pub const COUPLING: f64 = 0.996;

/// The operating mode of the SEPA robot.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// Normal parallel mode, eq. 9: q = (θ1 link AC, θ2 link BD), u = (τA, τB), motor C passive.
    Parallel,
    /// Redundantly actuated parallel mode, eq. 10: u = (τA + τC, τB − τC).
    Redundant,
    /// Serial mode, eq. 11: q = (θ1 links AC and BD, θ3 links CP and DP), u = (τA + τB − τC, τC).
    Serial,
}

impl Mode {
    /// Every mode, in the order the paper presents them.
    pub const ALL: [Mode; 3] = [Mode::Parallel, Mode::Redundant, Mode::Serial];

    /// The name used in JSON, the CLI and the page.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Parallel => "parallel",
            Mode::Redundant => "redundant",
            Mode::Serial => "serial",
        }
    }

    /// The diagonal inertias (a, b) of M (kg·m²).
    pub fn inertias(self) -> (f64, f64) {
        match self {
            Mode::Parallel => (1.66, 1.66),
            Mode::Redundant => (1.66, 2.16),
            Mode::Serial => (3.156, 1.164),
        }
    }

    /// Which of the motors (A, B, C) apply torque in this mode.
    pub fn active_motors(self) -> [bool; 3] {
        match self {
            Mode::Parallel => [true, true, false],
            Mode::Redundant | Mode::Serial => [true, true, true],
        }
    }

    /// The motor torques (τA, τB, τC) that produce the generalised forces `u` (SPEC §1).
    ///
    /// - parallel: τA = u1, τB = u2, τC = 0;
    /// - redundant: the minimum-norm solution of u1 = τA + τC, u2 = τB − τC;
    /// - serial: τC = u2, and A and B share the first link equally, τA = τB = (u1 + u2)/2.
    pub fn motor_torques(self, u: [f64; 2]) -> [f64; 3] {
        let [u1, u2] = u;
        match self {
            Mode::Parallel => [u1, u2, 0.0],
            Mode::Redundant => [
                (2.0 * u1 + u2) / 3.0,
                (u1 + 2.0 * u2) / 3.0,
                (u1 - u2) / 3.0,
            ],
            Mode::Serial => {
                let shared = 0.5 * (u1 + u2);
                [shared, shared, u2]
            }
        }
    }

    /// The generalised forces u made by motor torques τ (the inverse direction of
    /// [`Mode::motor_torques`]; eqs. 9–11 read left to right).
    pub fn generalised_forces(self, tau: [f64; 3]) -> [f64; 2] {
        let [ta, tb, tc] = tau;
        match self {
            Mode::Parallel => [ta, tb],
            Mode::Redundant => [ta + tc, tb - tc],
            Mode::Serial => [ta + tb - tc, tc],
        }
    }
}

/// The rigid-body model of one mode plus viscous friction B = diag(b1, b2) (eq. 5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Robot {
    /// Operating mode.
    pub mode: Mode,
    /// Viscous friction coefficients (N·m·s/rad), ≥ 0.
    pub friction: [f64; 2],
}

impl Robot {
    /// The robot in `mode` without friction.
    pub fn new(mode: Mode) -> Self {
        Robot {
            mode,
            friction: [0.0; 2],
        }
    }

    /// Inertia matrix M(q) of eqs. 9–11.
    pub fn mass_matrix(&self, q: [f64; 2]) -> Matrix2<f64> {
        self.mass_matrix_at(libm::cos(q[1] - q[0]))
    }

    /// M of eqs. 9–11 from cos d.
    fn mass_matrix_at(&self, cos_d: f64) -> Matrix2<f64> {
        let (a, b) = self.mode.inertias();
        let m12 = COUPLING * cos_d;
        Matrix2::new(a, m12, m12, b)
    }

    /// Coriolis/centrifugal vector h(q, q̇) of eqs. 9–11.
    pub fn coriolis(&self, q: [f64; 2], qdot: [f64; 2]) -> Vector2<f64> {
        coriolis_at(libm::sin(q[1] - q[0]), qdot)
    }

    /// Joint accelerations q̈ = M⁻¹ (u − h − B q̇).
    ///
    /// M is symmetric positive definite for every q (det M ≥ ab − c² > 0), so Cramer's rule with
    /// one reciprocal of det M never divides by zero.
    pub fn acceleration(&self, q: [f64; 2], qdot: [f64; 2], u: [f64; 2]) -> [f64; 2] {
        // sin d and cos d from one argument reduction: libm's sincos shares the kernels of its sin
        // and cos, so M and h are bit for bit those of `mass_matrix` and `coriolis`.
        let (sin_d, cos_d) = libm::sincos(q[1] - q[0]);
        let m = self.mass_matrix_at(cos_d);
        let (a, m12, b) = (m[(0, 0)], m[(0, 1)], m[(1, 1)]);
        let h = coriolis_at(sin_d, qdot);
        let r0 = u[0] - h[0] - self.friction[0] * qdot[0];
        let r1 = u[1] - h[1] - self.friction[1] * qdot[1];
        let inv_det = 1.0 / (a * b - m12 * m12);
        [(b * r0 - m12 * r1) * inv_det, (a * r1 - m12 * r0) * inv_det]
    }

    /// Kinetic energy T = ½ q̇ᵀ M(q) q̇ (J).
    pub fn kinetic_energy(&self, q: [f64; 2], qdot: [f64; 2]) -> f64 {
        self.kinetic_energy_at(libm::cos(q[1] - q[0]), qdot)
    }

    /// T of [`Robot::kinetic_energy`] from cos d.
    #[inline]
    pub(crate) fn kinetic_energy_at(&self, cos_d: f64, qdot: [f64; 2]) -> f64 {
        let v = Vector2::new(qdot[0], qdot[1]);
        0.5 * v.dot(&(self.mass_matrix_at(cos_d) * v))
    }
}

/// h of eqs. 9–11 from sin d.
fn coriolis_at(sin_d: f64, qdot: [f64; 2]) -> Vector2<f64> {
    let s = COUPLING * sin_d;
    Vector2::new(-s * qdot[1] * qdot[1], s * qdot[0] * qdot[0])
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use std::f64::consts::PI;

    #[test]
    fn mass_matrix_at_hand_computed_configurations() {
        // d = 0: cos d = 1, the coupling is the full 0.996.
        let m = Robot::new(Mode::Parallel).mass_matrix([0.3, 0.3]);
        assert_eq!(m, Matrix2::new(1.66, 0.996, 0.996, 1.66));
        // d = π/3: cos d = 1/2.
        let m = Robot::new(Mode::Redundant).mass_matrix([0.0, PI / 3.0]);
        assert_relative_eq!(m, Matrix2::new(1.66, 0.498, 0.498, 2.16), epsilon = 1e-15);
        // d = π: cos d = −1.
        let m = Robot::new(Mode::Serial).mass_matrix([PI / 2.0, 1.5 * PI]);
        assert_relative_eq!(
            m,
            Matrix2::new(3.156, -0.996, -0.996, 1.164),
            epsilon = 1e-15
        );
    }

    #[test]
    fn coriolis_at_hand_computed_configurations() {
        // d = π/2: sin d = 1; h = (−0.996·q̇2², 0.996·q̇1²).
        let h = Robot::new(Mode::Parallel).coriolis([0.0, PI / 2.0], [2.0, 3.0]);
        assert_relative_eq!(h, Vector2::new(-0.996 * 9.0, 0.996 * 4.0), epsilon = 1e-14);
        // d = −π/6: sin d = −1/2.
        let h = Robot::new(Mode::Serial).coriolis([PI / 6.0, 0.0], [1.0, -2.0]);
        assert_relative_eq!(h, Vector2::new(0.498 * 4.0, -0.498), epsilon = 1e-14);
        // No velocity, no Coriolis force.
        let h = Robot::new(Mode::Redundant).coriolis([0.4, 1.1], [0.0, 0.0]);
        assert_eq!(h, Vector2::zeros());
    }

    #[test]
    fn acceleration_solves_the_equation_of_motion() {
        let mut robot = Robot::new(Mode::Redundant);
        robot.friction = [0.2, 0.5];
        let (q, qdot, u) = ([0.3, -0.8], [1.5, -0.7], [2.0, -1.0]);
        let qddot = robot.acceleration(q, qdot, u);
        let lhs = robot.mass_matrix(q) * Vector2::new(qddot[0], qddot[1])
            + robot.coriolis(q, qdot)
            + Vector2::new(0.2 * qdot[0], 0.5 * qdot[1]);
        assert_relative_eq!(lhs, Vector2::new(u[0], u[1]), epsilon = 1e-13);
    }

    #[test]
    fn motor_maps_by_hand() {
        assert_eq!(Mode::Parallel.motor_torques([3.0, -1.0]), [3.0, -1.0, 0.0]);
        // Redundant: u = (3, 0) → τ = (2, 1, 1); τA + τC = 3, τB − τC = 0.
        assert_eq!(Mode::Redundant.motor_torques([3.0, 0.0]), [2.0, 1.0, 1.0]);
        // Serial: u = (4, 2) → τC = 2, τA = τB = 3; τA + τB − τC = 4.
        assert_eq!(Mode::Serial.motor_torques([4.0, 2.0]), [3.0, 3.0, 2.0]);
    }

    #[test]
    fn motor_torques_reproduce_the_generalised_forces() {
        for mode in Mode::ALL {
            for u in [[1.0, 0.0], [0.0, 1.0], [-2.5, 7.25]] {
                let back = mode.generalised_forces(mode.motor_torques(u));
                assert_relative_eq!(back[0], u[0], epsilon = 1e-15);
                assert_relative_eq!(back[1], u[1], epsilon = 1e-15);
            }
        }
    }

    #[test]
    fn redundant_split_is_the_minimum_norm_one() {
        // All solutions are τ* + s·(−1, 1, 1) (the null space); τ* is orthogonal to it.
        let tau = Mode::Redundant.motor_torques([1.3, -0.4]);
        assert_relative_eq!(-tau[0] + tau[1] + tau[2], 0.0, epsilon = 1e-15);
    }

    #[test]
    fn sincos_gives_the_bits_of_sin_and_cos() {
        // `acceleration` relies on it: one argument reduction, the same M and h.
        for i in 0..20_001 {
            let d = -40.0 + 80.0 * i as f64 / 20_000.0 + 1e-9 * i as f64;
            for x in [d, d * 1e-7, d * 1e-9] {
                let (s, c) = libm::sincos(x);
                assert_eq!(s.to_bits(), libm::sin(x).to_bits(), "sin {x}");
                assert_eq!(c.to_bits(), libm::cos(x).to_bits(), "cos {x}");
            }
        }
    }

    #[test]
    fn mass_matrix_is_positive_definite_everywhere() {
        for mode in Mode::ALL {
            for i in 0..64 {
                let d = -PI + 2.0 * PI * i as f64 / 63.0;
                let m = Robot::new(mode).mass_matrix([0.0, d]);
                assert!(
                    m[(0, 0)] > 0.0 && m.determinant() > 0.5,
                    "{mode:?} at d = {d}"
                );
            }
        }
    }
}
