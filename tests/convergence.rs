//! Accuracy of `sepa::simulate` (SPEC §7) on the default step of every mode × controller
//! (target = q0 + 1.0·(+1, −1), q0 = (0, π/2), paper gains, 10 s):
//!
//! - self-convergence: rtol 1e-10/atol 1e-12 and rtol 1e-12/atol 1e-14 agree to 1e-8 rad;
//! - agreement to ~1e-8 rad with an independent solution: the closed loop written out again
//!   here from SPEC §1–2, integrated by classical RK4 at a fixed step h and h/2, combined by
//!   Richardson extrapolation. Nothing of the crate's model or integrator is used for it.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::controller::Law;
use sepa::robot::Mode;
use sepa::Scenario;
use std::f64::consts::FRAC_PI_2;

const LAWS: [Law; 2] = [Law::Pd, Law::Npd];

fn default_step(mode: Mode, law: Law) -> Scenario {
    let q0 = [0.0, FRAC_PI_2];
    Scenario {
        controller: law,
        q0,
        ..Scenario::new(mode, [q0[0] + 1.0, q0[1] - 1.0])
    }
}

fn max_angle_difference(a: &sepa::SimResult, b: &sepa::SimResult) -> f64 {
    (0..2)
        .flat_map(|i| a.q[i].iter().zip(&b.q[i]).map(|(x, y)| (x - y).abs()))
        .fold(0.0, f64::max)
}

#[test]
fn halving_the_tolerance_twice_changes_the_angles_by_less_than_1e_8_rad() {
    let mut worst = 0.0_f64;
    for mode in Mode::ALL {
        for law in LAWS {
            let base = default_step(mode, law);
            let at = |rtol: f64, atol: f64| {
                sepa::simulate(&Scenario {
                    rtol,
                    atol,
                    ..base.clone()
                })
                .unwrap()
            };
            let (coarse, fine) = (at(1e-10, 1e-12), at(1e-12, 1e-14));
            assert_eq!(coarse.t, fine.t);
            let d = max_angle_difference(&coarse, &fine);
            println!("self-convergence {mode:?} {law:?}: max |Δq| = {d:.2e} rad");
            worst = worst.max(d);
            assert!(d <= 1e-8, "{mode:?} {law:?}: {d:e} rad");
        }
    }
    println!("self-convergence: worst {worst:.2e} rad");
}

/// The closed loop of SPEC §1–2 from scratch: x = (q1, q2, q̇1, q̇2).
struct Reference {
    a: f64,
    b: f64,
    npd: bool,
    target: [f64; 2],
}

impl Reference {
    fn new(mode: Mode, law: Law, target: [f64; 2]) -> Self {
        // SPEC §1's table.
        let (a, b) = match mode {
            Mode::Parallel => (1.66, 1.66),
            Mode::Redundant => (1.66, 2.16),
            Mode::Serial => (3.156, 1.164),
            Mode::Arm => unreachable!("the SEPA's modes only"),
        };
        Reference {
            a,
            b,
            npd: law == Law::Npd,
            target,
        }
    }

    fn f(&self, x: [f64; 4]) -> [f64; 4] {
        // Paper gains: Kp = 9, Kv = 4.5, λ = 2, k = 2.
        let (kp, kv, lambda, k) = (9.0, 4.5, 2.0, 2.0);
        let c = 0.996;
        let mut u = [0.0; 2];
        for i in 0..2 {
            let e = self.target[i] - x[i];
            let qd = x[2 + i];
            let omega = if self.npd {
                1.0 + (-k * (lambda * e.abs() - qd.abs())).exp()
            } else {
                1.0
            };
            u[i] = kp * e - omega * kv * qd;
        }
        let d = x[1] - x[0];
        let (m12, s) = (c * d.cos(), c * d.sin());
        // M q̈ = u − h,  h = (−c sin d q̇2², c sin d q̇1²); Cramer's rule on the 2×2 system.
        let r1 = u[0] + s * x[3] * x[3];
        let r2 = u[1] - s * x[2] * x[2];
        let det = self.a * self.b - m12 * m12;
        [
            x[2],
            x[3],
            (self.b * r1 - m12 * r2) / det,
            (self.a * r2 - m12 * r1) / det,
        ]
    }

    /// Classical RK4 with `per_sample` fixed steps between output samples `dt` apart.
    fn rk4(&self, x0: [f64; 4], dt: f64, samples: usize, per_sample: usize) -> Vec<[f64; 4]> {
        let h = dt / per_sample as f64;
        let axpy = |x: &[f64; 4], s: f64, k: &[f64; 4]| -> [f64; 4] {
            std::array::from_fn(|i| x[i] + s * k[i])
        };
        let mut x = x0;
        let mut out = vec![x0];
        for _ in 1..samples {
            for _ in 0..per_sample {
                let k1 = self.f(x);
                let k2 = self.f(axpy(&x, h / 2.0, &k1));
                let k3 = self.f(axpy(&x, h / 2.0, &k2));
                let k4 = self.f(axpy(&x, h, &k3));
                x = std::array::from_fn(|i| {
                    x[i] + h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i])
                });
            }
            out.push(x);
        }
        out
    }
}

/// RK4's global error is C·h⁴ + O(h⁵) for a smooth right-hand side, so (16·y_{h/2} − y_h)/15
/// cancels the h⁴ term. NPD's f has kinks where e_i or q̇_i changes sign (|·| in ψ); a step
/// across a kink loses an order locally, which the extrapolation cannot remove but which is
/// O(h⁴)-small per crossing. The remaining uncertainty of the reference is estimated as
/// |y_rich − y_{h/2}| (the size of the correction, an overestimate of what is left) and must
/// itself be well below the 1e-8 rad being tested.
#[test]
fn agrees_with_an_independent_rk4_richardson_solution_to_1e_8_rad() {
    let (dt, samples) = (0.01, 1001); // the default grid: 10 s
    let per_sample = 20; // h = 5e-4 s, and h/2 = 2.5e-4 s
    let mut worst = (0.0_f64, 0.0_f64);
    for mode in Mode::ALL {
        for law in LAWS {
            let s = Scenario {
                rtol: 1e-10,
                atol: 1e-12,
                ..default_step(mode, law)
            };
            let r = sepa::simulate(&s).unwrap();
            assert_eq!(r.t.len(), samples);
            assert!((r.t[1] - dt).abs() < 1e-15);
            let reference = Reference::new(mode, law, s.target);
            let x0 = [s.q0[0], s.q0[1], 0.0, 0.0];
            let coarse = reference.rk4(x0, dt, samples, per_sample);
            let fine = reference.rk4(x0, dt, samples, 2 * per_sample);
            let mut diff = 0.0_f64;
            let mut uncertainty = 0.0_f64;
            for j in 0..samples {
                for i in 0..2 {
                    let rich = (16.0 * fine[j][i] - coarse[j][i]) / 15.0;
                    uncertainty = uncertainty.max((rich - fine[j][i]).abs());
                    diff = diff.max((r.q[i][j] - rich).abs());
                }
            }
            println!(
                "reference {mode:?} {law:?}: max |q − q_ref| = {diff:.2e} rad \
                 (reference correction {uncertainty:.1e})"
            );
            worst = (worst.0.max(diff), worst.1.max(uncertainty));
            assert!(
                uncertainty <= 1e-9,
                "{mode:?} {law:?}: reference not converged"
            );
            assert!(
                diff <= 1e-8,
                "{mode:?} {law:?}: {diff:e} rad from the reference"
            );
        }
    }
    println!(
        "reference agreement: worst {:.2e} rad, reference correction ≤ {:.1e}",
        worst.0, worst.1
    );
}
