//! The SEPA model (`sepa::robot`) as a mechanical system: with u = 0 it conserves what a
//! Lagrangian system must conserve, and viscous friction dissipates exactly q̇ᵀBq̇.
//!
//! The energy and momentum here are written from SPEC §1 (the (a, b, c) table), not taken from
//! the crate, so a wrong inertia or a Coriolis term that is not the one of T shows up as drift.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::integrator::{integrate, Options, System};
use sepa::robot::{Mode, Robot};

const C: f64 = 0.996;

/// (a, b) of SPEC §1's table.
fn inertias(mode: Mode) -> (f64, f64) {
    match mode {
        Mode::Parallel => (1.66, 1.66),
        Mode::Redundant => (1.66, 2.16),
        Mode::Serial => (3.156, 1.164),
        Mode::Arm => unreachable!("the SEPA's modes only"),
    }
}

/// T = ½ q̇ᵀ M q̇ with M from SPEC §1.
fn kinetic(mode: Mode, x: &[f64]) -> f64 {
    let (a, b) = inertias(mode);
    let m12 = C * (x[1] - x[0]).cos();
    0.5 * (a * x[2] * x[2] + 2.0 * m12 * x[2] * x[3] + b * x[3] * x[3])
}

/// T depends on q only through d = q2 − q1, so it is invariant under q ↦ q + s(1, 1) and, by
/// Noether, p1 + p2 = ∂T/∂q̇1 + ∂T/∂q̇2 = (a + c cos d) q̇1 + (b + c cos d) q̇2 is conserved
/// when u = 0 and B = 0. This checks the Coriolis vector h independently of the energy.
fn momentum_sum(mode: Mode, x: &[f64]) -> f64 {
    let (a, b) = inertias(mode);
    let m12 = C * (x[1] - x[0]).cos();
    (a + m12) * x[2] + (b + m12) * x[3]
}

/// The unforced robot, plus a fifth state w with ẇ = q̇ᵀBq̇: the energy dissipated so far.
struct Unforced(Robot);
impl System<5> for Unforced {
    fn derivative(&self, _t: f64, x: &[f64; 5], dx: &mut [f64; 5]) {
        let (q, qdot) = ([x[0], x[1]], [x[2], x[3]]);
        let qddot = self.0.acceleration(q, qdot, [0.0, 0.0]);
        let b = self.0.friction;
        *dx = [
            qdot[0],
            qdot[1],
            qddot[0],
            qddot[1],
            b[0] * qdot[0] * qdot[0] + b[1] * qdot[1] * qdot[1],
        ];
    }
}

fn tight() -> Options {
    Options {
        rtol: 1e-12,
        atol: 1e-14,
        ..Options::default()
    }
}

fn run(robot: Robot, x0: [f64; 5], t_end: f64, n: usize) -> Vec<[f64; 5]> {
    let grid: Vec<f64> = (0..n).map(|j| j as f64 * t_end / (n - 1) as f64).collect();
    let mut out = Vec::new();
    integrate(&Unforced(robot), x0, &grid, &tight(), |_, _, x| {
        out.push(*x)
    })
    .unwrap();
    out
}

/// Non-trivial starts: coupled (cos d ≠ 0) and fast enough that d sweeps through several
/// turns in 10 s, so M and h take all their values.
const STARTS: [[f64; 5]; 3] = [
    [0.3, 1.2, 1.5, -2.0, 0.0],
    [0.0, 0.0, 3.0, 0.5, 0.0],
    [-1.0, 2.5, -0.7, 2.2, 0.0],
];

#[test]
fn kinetic_energy_and_momentum_are_conserved_without_control_or_friction() {
    let mut worst = (0.0_f64, 0.0_f64);
    for mode in Mode::ALL {
        for x0 in STARTS {
            let traj = run(Robot::new(mode), x0, 10.0, 201);
            let (t0, p0) = (kinetic(mode, &x0), momentum_sum(mode, &x0));
            // The motion is not trivial: the relative angle moves by more than a radian.
            let d_range = traj
                .iter()
                .map(|x| x[1] - x[0])
                .fold((f64::MAX, f64::MIN), |(lo, hi), d| (lo.min(d), hi.max(d)));
            assert!(
                d_range.1 - d_range.0 > 1.0,
                "{mode:?} {x0:?}: d barely moves"
            );
            for x in &traj {
                let drift_t = (kinetic(mode, x) - t0).abs() / t0;
                let drift_p = (momentum_sum(mode, x) - p0).abs() / t0.sqrt();
                worst = (worst.0.max(drift_t), worst.1.max(drift_p));
                assert!(
                    drift_t <= 1e-9,
                    "{mode:?} {x0:?}: relative T drift {drift_t:e}"
                );
                assert!(
                    drift_p <= 1e-9,
                    "{mode:?} {x0:?}: momentum drift {drift_p:e}"
                );
                // The crate's own energy agrees with the SPEC formula.
                let t_crate = Robot::new(mode).kinetic_energy([x[0], x[1]], [x[2], x[3]]);
                assert!((t_crate - kinetic(mode, x)).abs() <= 1e-14 * t0);
            }
        }
    }
    println!(
        "max relative energy drift {:.2e}, momentum drift {:.2e} (over 10 s)",
        worst.0, worst.1
    );
}

/// With B > 0 and u = 0: dT/dt = −q̇ᵀBq̇. Integrating the power alongside (state w) turns this
/// into T(t) + w(t) = T(0), which must hold to the integration accuracy; and T never increases.
#[test]
fn friction_dissipates_exactly_the_viscous_power() {
    for mode in Mode::ALL {
        for (friction, x0) in [([0.3, 0.8], STARTS[0]), ([1.5, 0.0], STARTS[2])] {
            let robot = Robot {
                friction,
                ..Robot::new(mode)
            };
            let traj = run(robot, x0, 10.0, 201);
            let t0 = kinetic(mode, &x0);
            let mut prev = t0;
            for x in &traj {
                let t = kinetic(mode, x);
                assert!(
                    (t + x[4] - t0).abs() <= 1e-9 * t0,
                    "{mode:?} B = {friction:?}: T + ∫q̇ᵀBq̇ = {} vs T(0) = {t0}",
                    t + x[4]
                );
                assert!(
                    t <= prev + 1e-12 * t0,
                    "{mode:?}: T rose from {prev} to {t}"
                );
                prev = t;
            }
            // And it does dissipate: a sizeable share of the energy is gone after 10 s.
            assert!(prev < 0.9 * t0, "{mode:?} B = {friction:?}: T(10) = {prev}");
        }
    }
}

/// The pointwise form dT/dt = −q̇ᵀBq̇ at random states, by a central difference of T along
/// the exact vector field: T(x + εf) − T(x − εf) ≈ 2ε dT/dt (error O(ε²)).
#[test]
fn energy_rate_is_minus_the_viscous_power_pointwise() {
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut uniform = |lo: f64, hi: f64| {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        lo + (hi - lo) * (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for mode in Mode::ALL {
        for _ in 0..50 {
            let robot = Robot {
                friction: [uniform(0.0, 3.0), uniform(0.0, 3.0)],
                ..Robot::new(mode)
            };
            let x = [
                uniform(-3.0, 3.0),
                uniform(-3.0, 3.0),
                uniform(-4.0, 4.0),
                uniform(-4.0, 4.0),
                0.0,
            ];
            let mut f = [0.0; 5];
            Unforced(robot).derivative(0.0, &x, &mut f);
            let eps = 1e-5;
            let shifted = |s: f64| {
                let y: Vec<f64> = x.iter().zip(&f).map(|(x, f)| x + s * f).collect();
                kinetic(mode, &y)
            };
            let rate = (shifted(eps) - shifted(-eps)) / (2.0 * eps);
            let power = robot.friction[0] * x[2] * x[2] + robot.friction[1] * x[3] * x[3];
            let scale = 1.0 + kinetic(mode, &x);
            assert!(
                (rate + power).abs() <= 1e-6 * scale,
                "{mode:?} at {x:?}: dT/dt = {rate}, −q̇ᵀBq̇ = {}",
                -power
            );
        }
    }
}
