//! The robots (SPEC §1 and §17): the SEPA robot in the horizontal plane in its three operating
//! modes (paper §5.1, eqs. 9–11; [`sepa`]), and the planar two-link serial arm in a vertical
//! plane ([`arm`]).
//!
//! Generalised coordinates q = (q1, q2) in rad, velocities in rad/s, generalised forces u in N·m.
//! Every model is M(q) q̈ + h(q, q̇) + B q̇ + G(q) = u with B = diag(b1, b2) (viscous friction,
//! eq. 5) and G = 0 for the SEPA. M and h depend on q through one angle, the *shape angle*
//! ([`Robot::shape_angle`]): d = q2 − q1 for the SEPA, the elbow angle q2 for the arm.
//!
//! The modes differ in their model's parameters and in their motors: the SEPA's τA, τB, τC make
//! up u through the mode's split ([`Mode::motor_torques`]), the arm's `shoulder` and `elbow`
//! are u1 and u2. Motor torques travel as `[f64; MOTORS_MAX]`, of which a mode uses its first
//! [`Mode::motor_count`] (the others are 0); [`Mode::motors`] names them.

use nalgebra::{Matrix2, Vector2};
use serde::{Deserialize, Serialize};

pub mod arm;
mod fields;
pub mod sepa;

pub use arm::{Arm, ArmParams};
pub use fields::RobotFields;
pub use sepa::{Sepa, COUPLING, LINK};

/// The most motors a mode has (the SEPA's A, B, C).
pub const MOTORS_MAX: usize = 3;

/// The robot and, for the SEPA, its operating mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// Normal parallel mode, eq. 9: q = (θ1 link AC, θ2 link BD), u = (τA, τB), motor C passive.
    Parallel,
    /// Redundantly actuated parallel mode, eq. 10: u = (τA + τC, τB − τC).
    Redundant,
    /// Serial mode, eq. 11: q = (θ1 links AC and BD, θ3 links CP and DP), u = (τA + τB − τC, τC).
    Serial,
    /// The two-link serial arm in a vertical plane (SPEC §17): q = (shoulder, elbow relative
    /// to link 1), u = (τ shoulder, τ elbow).
    Arm,
}

impl Mode {
    /// The SEPA's modes, in the order the paper presents them.
    pub const ALL: [Mode; 3] = [Mode::Parallel, Mode::Redundant, Mode::Serial];

    /// Every mode: the SEPA's, then the arm.
    pub const EVERY: [Mode; 4] = [Mode::Parallel, Mode::Redundant, Mode::Serial, Mode::Arm];

    /// The name used in JSON, the CLI and the page.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Parallel => "parallel",
            Mode::Redundant => "redundant",
            Mode::Serial => "serial",
            Mode::Arm => "arm",
        }
    }

    /// Whether the mode is one of the SEPA robot's (not the arm).
    pub fn is_sepa(self) -> bool {
        self != Mode::Arm
    }

    /// The diagonal inertias of M at the centre of the workspace (kg·m²) with the default
    /// parameters: the SEPA's (a, b) (constant), the arm's (p1, p2) at q2 = π/2.
    pub fn inertias(self) -> (f64, f64) {
        let [a, b] = Robot::new(self).centre_inertias();
        (a, b)
    }

    /// The motors' names, in the order of the result's `motors` and of `torqueLimit`.
    pub fn motors(self) -> &'static [&'static str] {
        match self {
            Mode::Arm => &["shoulder", "elbow"],
            _ => &["A", "B", "C"],
        }
    }

    /// The number of motors ([`Mode::motors`]).
    pub fn motor_count(self) -> usize {
        self.motors().len()
    }

    /// Which of the motors apply torque in this mode (a slot beyond [`Mode::motor_count`] is
    /// false).
    pub fn active_motors(self) -> [bool; MOTORS_MAX] {
        match self {
            Mode::Parallel | Mode::Arm => [true, true, false],
            Mode::Redundant | Mode::Serial => [true, true, true],
        }
    }

    /// The motor torques that produce the generalised forces `u` (SPEC §1, §17).
    ///
    /// - parallel: τA = u1, τB = u2, τC = 0;
    /// - redundant: the minimum-norm solution of u1 = τA + τC, u2 = τB − τC;
    /// - serial: τC = u2, and A and B share the first link equally, τA = τB = (u1 + u2)/2;
    /// - arm: shoulder = u1, elbow = u2.
    pub fn motor_torques(self, u: [f64; 2]) -> [f64; MOTORS_MAX] {
        let [u1, u2] = u;
        match self {
            Mode::Parallel | Mode::Arm => [u1, u2, 0.0],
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
    pub fn generalised_forces(self, tau: [f64; MOTORS_MAX]) -> [f64; 2] {
        let [ta, tb, tc] = tau;
        match self {
            Mode::Parallel | Mode::Arm => [ta, tb],
            Mode::Redundant => [ta + tc, tb - tc],
            Mode::Serial => [ta + tb - tc, tc],
        }
    }
}

/// The rigid-body model of a mode: the SEPA's or the arm's, with its parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Model {
    /// The SEPA robot (any of its three modes).
    Sepa(Sepa),
    /// The two-link arm.
    Arm(Arm),
}

impl Model {
    /// The model of `mode` with the default parameters (SPEC §1 and §17).
    pub fn default_for(mode: Mode) -> Self {
        let sepa = |a: f64, b: f64| {
            Model::Sepa(Sepa {
                inertia: [a, b],
                coupling: COUPLING,
                link: LINK,
            })
        };
        match mode {
            Mode::Parallel => sepa(1.66, 1.66),
            Mode::Redundant => sepa(1.66, 2.16),
            Mode::Serial => sepa(3.156, 1.164),
            Mode::Arm => Model::Arm(Arm::default()),
        }
    }
}

/// A model in a mode plus viscous friction B = diag(b1, b2) (eq. 5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Robot {
    /// Operating mode.
    pub mode: Mode,
    /// Viscous friction coefficients (N·m·s/rad), ≥ 0.
    pub friction: [f64; 2],
    /// The model and its parameters (of the mode's kind).
    pub model: Model,
}

impl Robot {
    /// The robot in `mode` with its default parameters, without friction.
    pub fn new(mode: Mode) -> Self {
        Robot {
            mode,
            friction: [0.0; 2],
            model: Model::default_for(mode),
        }
    }

    /// The shape angle M and h depend on (rad): d = q2 − q1 for the SEPA, q2 for the arm.
    #[inline]
    pub fn shape_angle(&self, q: [f64; 2]) -> f64 {
        match self.model {
            Model::Sepa(_) => q[1] - q[0],
            Model::Arm(_) => q[1],
        }
    }

    /// Inertia matrix M(q).
    pub fn mass_matrix(&self, q: [f64; 2]) -> Matrix2<f64> {
        self.mass_matrix_at(libm::cos(self.shape_angle(q)))
    }

    /// M from the cosine of the shape angle.
    #[inline]
    fn mass_matrix_at(&self, cos: f64) -> Matrix2<f64> {
        match &self.model {
            Model::Sepa(s) => s.mass_matrix_at(cos),
            Model::Arm(a) => a.mass_matrix_at(cos),
        }
    }

    /// Coriolis/centrifugal vector h(q, q̇).
    pub fn coriolis(&self, q: [f64; 2], qdot: [f64; 2]) -> Vector2<f64> {
        let sin = libm::sin(self.shape_angle(q));
        match &self.model {
            Model::Sepa(s) => s.coriolis_at(sin, qdot),
            Model::Arm(a) => a.coriolis_at(sin, qdot),
        }
    }

    /// The gravity vector G(q) (N·m): 0 for the SEPA (horizontal plane) and for an arm with
    /// g = 0.
    #[inline]
    pub fn gravity(&self, q: [f64; 2]) -> [f64; 2] {
        match &self.model {
            Model::Sepa(_) => [0.0; 2],
            Model::Arm(a) => a.gravity_at(q),
        }
    }

    /// Whether G is identically 0 (the SEPA, or an arm with g = 0).
    pub fn is_weightless(&self) -> bool {
        match &self.model {
            Model::Sepa(_) => true,
            Model::Arm(a) => a.params.gravity == 0.0,
        }
    }

    /// The largest |G_1(q)| + |G_2(q)| over every q (N·m).
    pub fn gravity_bound(&self) -> f64 {
        match &self.model {
            Model::Sepa(_) => 0.0,
            Model::Arm(a) => a.gravity_bound(),
        }
    }

    /// The potential energy U(q) whose gradient is G (J): 0 for the SEPA.
    pub fn potential_energy(&self, q: [f64; 2]) -> f64 {
        match &self.model {
            Model::Sepa(_) => 0.0,
            Model::Arm(a) => a.potential_energy(q),
        }
    }

    /// Joint accelerations q̈ = M⁻¹ (u − h − B q̇ − G).
    ///
    /// M is symmetric positive definite for every q of a valid robot, so Cramer's rule with
    /// one reciprocal of det M never divides by zero.
    #[inline]
    pub fn acceleration(&self, q: [f64; 2], qdot: [f64; 2], u: [f64; 2]) -> [f64; 2] {
        match &self.model {
            Model::Sepa(s) => s.acceleration(q, qdot, u, self.friction),
            Model::Arm(a) => a.acceleration(q, qdot, u, self.friction, a.gravity_at(q)),
        }
    }

    /// [`Robot::acceleration`] with G(q) = `g` already computed (by a law that compensates it;
    /// ignored by the SEPA, whose G is 0).
    #[inline]
    pub fn acceleration_with_gravity(
        &self,
        q: [f64; 2],
        qdot: [f64; 2],
        u: [f64; 2],
        g: [f64; 2],
    ) -> [f64; 2] {
        match &self.model {
            Model::Sepa(s) => s.acceleration(q, qdot, u, self.friction),
            Model::Arm(a) => a.acceleration(q, qdot, u, self.friction, g),
        }
    }

    /// Kinetic energy T = ½ q̇ᵀ M(q) q̇ (J).
    pub fn kinetic_energy(&self, q: [f64; 2], qdot: [f64; 2]) -> f64 {
        self.kinetic_energy_at(libm::cos(self.shape_angle(q)), qdot)
    }

    /// T of [`Robot::kinetic_energy`] from the cosine of the shape angle.
    #[inline]
    pub(crate) fn kinetic_energy_at(&self, cos: f64, qdot: [f64; 2]) -> f64 {
        let v = Vector2::new(qdot[0], qdot[1]);
        0.5 * v.dot(&(self.mass_matrix_at(cos) * v))
    }

    /// The least eigenvalue of M(q) over every q (kg·m²).
    pub fn least_inertia(&self) -> f64 {
        match &self.model {
            Model::Sepa(s) => s.least_inertia(),
            Model::Arm(a) => a.least_inertia(),
        }
    }

    /// The diagonal of M at the centre of the workspace (kg·m²): the SEPA's (a, b), where
    /// cos d = 0; the arm's (p1, p2) at q2 = π/2.
    pub fn centre_inertias(&self) -> [f64; 2] {
        let m = self.mass_matrix_at(0.0);
        [m[(0, 0)], m[(1, 1)]]
    }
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
