//! The two-link arm of SPEC §17 (`sepa::robot`, mode `arm`) as a mechanical system: its M is
//! the one the links' Jacobians give, its h and G are the Lagrangian's, T + U is conserved
//! without control, and under PD without gravity compensation it settles where Kp·e = G(q).
//!
//! Everything the crate is checked against here is written from SPEC §17's words (link masses,
//! lengths, centres of mass and inertias), not from the crate's p1, p2, p3.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::controller::{Law, Params, KP, KV};
use sepa::integrator::{integrate, Options, System};
use sepa::robot::{Arm, ArmParams, Mode, Model, Robot};
use sepa::Scenario;

/// Arms to test: the default, a heavy short forearm, a long light one, one horizontal.
fn arms() -> Vec<ArmParams> {
    vec![
        ArmParams::DEFAULT,
        ArmParams {
            masses: [2.0, 3.5],
            lengths: [0.8, 0.4],
            com: [0.3, 0.35],
            inertias: [0.05, 0.2],
            gravity: 9.81,
        },
        ArmParams {
            masses: [1.5, 0.4],
            lengths: [0.6, 1.3],
            com: [0.45, 0.9],
            inertias: [0.02, 0.01],
            gravity: 3.7,
        },
        ArmParams {
            gravity: 0.0,
            ..ArmParams::DEFAULT
        },
    ]
}

fn robot(params: ArmParams) -> Robot {
    Robot {
        model: Model::Arm(Arm::new(params)),
        ..Robot::new(Mode::Arm)
    }
}

/// The centres of mass of the two links at q (m): the forward kinematics of SPEC §17.
fn centres(p: &ArmParams, q: [f64; 2]) -> [[f64; 2]; 2] {
    let (a, b) = (q[0], q[0] + q[1]);
    [
        [p.com[0] * a.cos(), p.com[0] * a.sin()],
        [
            p.lengths[0] * a.cos() + p.com[1] * b.cos(),
            p.lengths[0] * a.sin() + p.com[1] * b.sin(),
        ],
    ]
}

/// M(q) = Σ m_i J_iᵀ J_i + I_i ω_iᵀ ω_i with J_i = ∂c_i/∂q by central differences of the
/// centres (step 1e-6, error ~1e-12) and the links' angular rates ω1 = q̇1, ω2 = q̇1 + q̇2.
fn jacobian_mass_matrix(p: &ArmParams, q: [f64; 2]) -> [[f64; 2]; 2] {
    let eps = 1e-6;
    let mut jac = [[[0.0; 2]; 2]; 2]; // [link][coordinate x, y][joint]
    for j in 0..2 {
        let (mut hi, mut lo) = (q, q);
        hi[j] += eps;
        lo[j] -= eps;
        let (ch, cl) = (centres(p, hi), centres(p, lo));
        for link in 0..2 {
            for xy in 0..2 {
                jac[link][xy][j] = (ch[link][xy] - cl[link][xy]) / (2.0 * eps);
            }
        }
    }
    let omega = [[1.0, 0.0], [1.0, 1.0]];
    let mut m = [[0.0; 2]; 2];
    for (r, row) in m.iter_mut().enumerate() {
        for (c, cell) in row.iter_mut().enumerate() {
            for link in 0..2 {
                let v: f64 = (0..2).map(|xy| jac[link][xy][r] * jac[link][xy][c]).sum();
                *cell += p.masses[link] * v + p.inertias[link] * omega[link][r] * omega[link][c];
            }
        }
    }
    m
}

/// U(q) = Σ m_i g y_i of the centres (J).
fn potential(p: &ArmParams, q: [f64; 2]) -> f64 {
    let c = centres(p, q);
    p.gravity * (p.masses[0] * c[0][1] + p.masses[1] * c[1][1])
}

/// T(q, q̇) = ½ q̇ᵀ M q̇ with the Jacobians' M.
fn kinetic(p: &ArmParams, x: &[f64]) -> f64 {
    let m = jacobian_mass_matrix(p, [x[0], x[1]]);
    let v = [x[2], x[3]];
    0.5 * (0..2)
        .flat_map(|r| (0..2).map(move |c| (r, c)))
        .map(|(r, c)| v[r] * m[r][c] * v[c])
        .sum::<f64>()
}

fn uniform(seed: &mut u64, lo: f64, hi: f64) -> f64 {
    *seed ^= *seed << 13;
    *seed ^= *seed >> 7;
    *seed ^= *seed << 17;
    lo + (hi - lo) * (*seed >> 11) as f64 / (1u64 << 53) as f64
}

#[test]
fn m_is_the_links_jacobians_and_h_and_g_are_the_lagrangians() {
    let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
    for p in arms() {
        let r = robot(p);
        for _ in 0..40 {
            let q = [uniform(&mut seed, -4.0, 4.0), uniform(&mut seed, -4.0, 4.0)];
            let qdot = [uniform(&mut seed, -3.0, 3.0), uniform(&mut seed, -3.0, 3.0)];
            let m = r.mass_matrix(q);
            let want = jacobian_mass_matrix(&p, q);
            for (i, j) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
                assert!(
                    (m[(i, j)] - want[i][j]).abs() < 1e-8,
                    "{p:?} at {q:?}: M{i}{j} {} vs {}",
                    m[(i, j)],
                    want[i][j]
                );
            }
            // h_i = Σ_jk (∂M_ij/∂q_k − ½ ∂M_jk/∂q_i) q̇_j q̇_k, the derivatives by central
            // differences of the Jacobians' M.
            let eps = 1e-4;
            let dm = |k: usize| {
                let (mut hi, mut lo) = (q, q);
                hi[k] += eps;
                lo[k] -= eps;
                let (a, b) = (jacobian_mass_matrix(&p, hi), jacobian_mass_matrix(&p, lo));
                [0, 1].map(|i| [0, 1].map(|j| (a[i][j] - b[i][j]) / (2.0 * eps)))
            };
            let d = [dm(0), dm(1)];
            let h = r.coriolis(q, qdot);
            for i in 0..2 {
                let mut want = 0.0;
                for j in 0..2 {
                    for k in 0..2 {
                        want += (d[k][i][j] - 0.5 * d[i][j][k]) * qdot[j] * qdot[k];
                    }
                }
                assert!(
                    (h[i] - want).abs() < 1e-5 * (1.0 + qdot[0] * qdot[0] + qdot[1] * qdot[1]),
                    "{p:?} at {q:?}, {qdot:?}: h{i} {} vs {want}",
                    h[i]
                );
            }
            // G = ∂U/∂q, and the crate's U is the centres' m·g·y.
            let g = r.gravity(q);
            for i in 0..2 {
                let (mut hi, mut lo) = (q, q);
                hi[i] += 1e-6;
                lo[i] -= 1e-6;
                let want = (potential(&p, hi) - potential(&p, lo)) / 2e-6;
                assert!((g[i] - want).abs() < 1e-7, "{p:?} at {q:?}: G{i}");
            }
            assert!((r.potential_energy(q) - potential(&p, q)).abs() < 1e-12);
            // q̈ solves M q̈ + h + B q̇ + G = u.
            let u = [uniform(&mut seed, -5.0, 5.0), uniform(&mut seed, -5.0, 5.0)];
            let qddot = r.acceleration(q, qdot, u);
            for i in 0..2 {
                let lhs = m[(i, 0)] * qddot[0] + m[(i, 1)] * qddot[1] + h[i] + g[i];
                assert!((lhs - u[i]).abs() < 1e-10, "{p:?}: equation {i}");
            }
        }
    }
}

/// The unforced arm: ẋ = (q̇, M⁻¹(−h − G)).
struct Unforced(Robot);
impl System<4> for Unforced {
    fn derivative(&self, _t: f64, x: &[f64; 4], dx: &mut [f64; 4]) {
        let qddot = self.0.acceleration([x[0], x[1]], [x[2], x[3]], [0.0; 2]);
        *dx = [x[2], x[3], qddot[0], qddot[1]];
    }
}

#[test]
fn energy_t_plus_u_is_conserved_without_control_or_friction() {
    let opts = Options {
        rtol: 1e-12,
        atol: 1e-14,
        ..Options::default()
    };
    let grid: Vec<f64> = (0..=200).map(|j| j as f64 * 0.05).collect();
    let mut worst = 0.0_f64;
    for p in arms() {
        for x0 in [
            [0.3, 1.2, 1.5, -2.0],
            [-1.0, 0.1, 0.0, 0.0],
            [2.0, -2.5, -0.7, 2.2],
        ] {
            let energy = |x: &[f64]| kinetic(&p, x) + potential(&p, [x[0], x[1]]);
            let scale = kinetic(&p, &x0) + p.gravity * (p.masses[0] + p.masses[1]) + 1.0;
            let e0 = energy(&x0);
            let mut q2_range = (f64::MAX, f64::MIN);
            integrate(&Unforced(robot(p)), x0, &grid, &opts, |_, _, x| {
                let drift = (energy(x) - e0).abs() / scale;
                worst = worst.max(drift);
                assert!(drift < 1e-8, "{p:?} {x0:?}: drift {drift:e}");
                q2_range = (q2_range.0.min(x[1]), q2_range.1.max(x[1]));
            })
            .unwrap();
            // The arm does swing: the elbow moves by more than half a radian (unless it starts
            // at rest without gravity).
            let still = p.gravity == 0.0 && x0[2] == 0.0 && x0[3] == 0.0;
            assert!(
                still || q2_range.1 - q2_range.0 > 0.5,
                "{p:?} {x0:?}: {q2_range:?}"
            );
        }
    }
    println!("arm: largest relative drift of T + U over 10 s: {worst:.2e}");
}

/// PD without gravity compensation settles where the spring Kp·e holds gravity: Kp·e = G(q)
/// with e = q_d − q, solved by Newton's method from the target (Jacobian −Kp − ∂G/∂q by central
/// differences), compared with the end of a long, tight run.
#[test]
fn pd_without_compensation_settles_where_kp_e_balances_gravity() {
    for p in arms().into_iter().filter(|p| p.gravity > 0.0) {
        let fields = sepa::robot::RobotFields {
            masses: Some(p.masses),
            lengths: Some(p.lengths),
            com: Some(p.com),
            inertias: Some(p.inertias),
            gravity: Some(p.gravity),
            ..Default::default()
        };
        for (kp, target) in [([60.0, 40.0], [0.6, 0.9]), ([25.0, 30.0], [-0.4, 1.8])] {
            let s = Scenario {
                controller: Law::Pd,
                params: Params::DEFAULT.with(KP, kp).with(KV, [12.0, 6.0]),
                gravity_compensation: Some(false),
                robot: fields,
                t_end: 60.0,
                samples: 601,
                rtol: 1e-11,
                atol: 1e-13,
                ..Scenario::new(Mode::Arm, target)
            };
            let r = sepa::simulate(&s).unwrap();
            let model = robot(p);
            let residual = |q: [f64; 2]| {
                let g = model.gravity(q);
                [0, 1].map(|i| kp[i] * (target[i] - q[i]) - g[i])
            };
            let mut q = target;
            for _ in 0..50 {
                let f = residual(q);
                let mut jac = [[0.0; 2]; 2];
                for j in 0..2 {
                    let (mut hi, mut lo) = (q, q);
                    hi[j] += 1e-7;
                    lo[j] -= 1e-7;
                    let (a, b) = (residual(hi), residual(lo));
                    for i in 0..2 {
                        jac[i][j] = (a[i] - b[i]) / 2e-7;
                    }
                }
                let det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
                let dq = [
                    (jac[1][1] * f[0] - jac[0][1] * f[1]) / det,
                    (jac[0][0] * f[1] - jac[1][0] * f[0]) / det,
                ];
                q = [q[0] - dq[0], q[1] - dq[1]];
            }
            assert!(residual(q).iter().all(|f| f.abs() < 1e-10));
            let end = [r.q[0][600], r.q[1][600]];
            for i in 0..2 {
                assert!(
                    (end[i] - q[i]).abs() < 1e-6,
                    "{p:?} Kp {kp:?}: q{} ends at {} against the equilibrium {}",
                    i + 1,
                    end[i],
                    q[i]
                );
            }
            // Off target by G/Kp: a real steady-state error, which compensation removes.
            assert!((end[0] - target[0]).abs() > 1e-3);
            let compensated = sepa::simulate(&Scenario {
                gravity_compensation: None,
                ..s.clone()
            })
            .unwrap();
            for (q, target) in compensated.q.iter().zip(target) {
                assert!((q[600] - target).abs() < 1e-6);
            }
        }
    }
}

#[test]
fn the_motors_are_the_shoulder_and_the_elbow_and_carry_the_compensation() {
    let s = Scenario::new(Mode::Arm, [1.0, 0.5]);
    let r = sepa::simulate(&s).unwrap();
    // Exactly these two keys, in this order.
    let keys = |text: String| -> Vec<String> {
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        let mut keys: Vec<(usize, String)> = v
            .as_object()
            .unwrap()
            .keys()
            .map(|k| (text.find(&format!("\"{k}\":")).unwrap(), k.clone()))
            .collect();
        keys.sort();
        keys.into_iter().map(|(_, k)| k).collect()
    };
    let motors = serde_json::to_string(&r.motors).unwrap();
    assert_eq!(keys(motors), ["shoulder", "elbow"]);
    let peak = serde_json::to_string(&r.torque.peak).unwrap();
    assert_eq!(keys(peak), ["shoulder", "elbow"]);
    // u = Kp e − Ω Kv q̇ + G(q), and the motors are u.
    let c = s.controller();
    let model = s.robot();
    for j in [0, 10, 500, 1000] {
        let q = [r.q[0][j], r.q[1][j]];
        let (law, _) = c.evaluate([r.e[0][j], r.e[1][j]], [r.qdot[0][j], r.qdot[1][j]]);
        let g = model.gravity(q);
        for i in 0..2 {
            assert!((r.u[i][j] - (law[i] + g[i])).abs() < 1e-12);
            assert_eq!(r.motors[i][j], r.u[i][j]);
        }
    }
    // At rest on target the motors hold the arm against gravity.
    let g_end = model.gravity(s.target);
    assert!((r.motors[0][1000] - g_end[0]).abs() < 1e-3);
    assert!(r.torque.peak[0] > 9.0 * 1.0);
}

#[test]
fn the_sepa_with_its_defaults_written_out_is_bit_for_bit_the_sepa() {
    for mode in Mode::ALL {
        let Model::Sepa(d) = Model::default_for(mode) else {
            unreachable!()
        };
        for law in Law::ALL {
            let base = Scenario {
                controller: law,
                ..Scenario::new(mode, [1.0, 0.5])
            };
            let given = Scenario {
                robot: sepa::robot::RobotFields {
                    inertia: Some(d.inertia),
                    coupling: Some(d.coupling),
                    link: Some(d.link),
                    ..Default::default()
                },
                gravity_compensation: Some(true),
                torque_limit: None,
                ..base.clone()
            };
            let (a, b) = (
                sepa::simulate(&base).unwrap(),
                sepa::simulate(&given).unwrap(),
            );
            assert_eq!(
                serde_json::to_string(&a).unwrap(),
                serde_json::to_string(&b).unwrap(),
                "{mode:?} {law:?}"
            );
        }
    }
}

#[test]
fn a_sepa_with_other_inertias_runs_that_model() {
    // a = b = 2, c = 0: two decoupled joints, each a PD on 2 kg·m²: q̈ = (Kp e − Kv q̇)/2,
    // critically damped at Kv = 2·√(2·Kp) = 12 for Kp = 18: e(t) = e0·(1 + ωt)·e^(−ωt), ω = 3.
    let s = Scenario {
        controller: Law::Pd,
        params: Params::DEFAULT.with(KP, [18.0; 2]).with(KV, [12.0; 2]),
        robot: sepa::robot::RobotFields {
            inertia: Some([2.0, 2.0]),
            coupling: Some(0.0),
            link: Some(0.5),
            ..Default::default()
        },
        rtol: 1e-11,
        atol: 1e-13,
        ..Scenario::new(Mode::Parallel, [0.5, 1.0])
    };
    let r = sepa::simulate(&s).unwrap();
    for j in (0..r.t.len()).step_by(50) {
        let t = r.t[j];
        for i in 0..2 {
            let e0 = s.target[i] - s.q0[i];
            let want = e0 * (1.0 + 3.0 * t) * (-3.0 * t).exp();
            assert!((r.e[i][j] - want).abs() < 1e-8, "t {t}: e{i}");
        }
        // ℓ = 0.5 m scales the end effector.
        let p = sepa::linkage::end_effector([r.q[0][j], r.q[1][j]]);
        assert!((r.end_effector.x[j] - 0.5 * p[0]).abs() < 1e-15);
    }
}
