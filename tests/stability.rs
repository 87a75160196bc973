//! Stability of the closed loop (paper §4, SPEC §2): V = ½ q̇ᵀ M q̇ + ½ eᵀ Kp e never increases
//! along a computed trajectory, V̇ = −q̇ᵀ Ω Kv q̇ − q̇ᵀ B q̇ holds as an identity, and e → 0.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use sepa::controller::npd::{K, LAMBDA};
use sepa::controller::{Law, Params, KP, KV};
use sepa::integrator::{integrate, Options, System};
use sepa::robot::Mode;
use sepa::scenario::T_END_MAX;
use sepa::simulation::ClosedLoop;
use sepa::Scenario;

/// The extreme eigenvalue of M(q) over all q, for a mode: M has eigenvalues
/// ((a+b) ± √((a−b)² + 4c²cos²d))/2, largest at cos²d = 1.
fn max_inertia(mode: Mode) -> f64 {
    let (a, b) = mode.inertias();
    let c = sepa::robot::COUPLING;
    0.5 * ((a + b) + ((a - b).powi(2) + 4.0 * c * c).sqrt())
}

/// A lower estimate of the slowest decay rate of e near the target (1/s).
///
/// Near the equilibrium ψ = λ|e| − |q̇| → 0, so Ω → 2 (NPD; 1 for PD): the loop linearises to
/// M ë + D ė + Kp e = 0 with D = Ω·Kv. Treat each joint as m s² + d s + kp with m anywhere in
/// M's eigenvalue range. Underdamped, the envelope decays at d/(2m) ≥ d/(2 m_max); overdamped,
/// the slow root (d − √(d² − 4 m kp))/(2m) lies in [kp/d, 2kp/d]. So σ ≥ min(d/(2 m_max), kp/d)
/// per joint. Far from the target NPD can be slower than its linearisation in one way only: on
/// the switching line it slides with ė = −λe, i.e. at rate λ; so for NPD also σ ≤ λ. Friction
/// only adds damping and is 0 here. The coupling of the joints makes this an estimate, not a
/// bound, which is why the test below gives away a factor 2 in the exponent.
fn slowest_rate(s: &Scenario) -> f64 {
    let m_max = max_inertia(s.mode);
    let omega = if s.controller == Law::Npd { 2.0 } else { 1.0 };
    (0..2)
        .map(|i| {
            let d = omega * s.params[sepa::controller::KV][i];
            let mut rate = (d / (2.0 * m_max)).min(s.params[sepa::controller::KP][i] / d);
            if s.controller == Law::Npd {
                rate = rate.min(s.params[sepa::controller::npd::LAMBDA][i]);
            }
            rate
        })
        .fold(f64::INFINITY, f64::min)
}

fn scenario_strategy() -> impl Strategy<Value = Scenario> {
    let pair = |lo: f64, hi: f64| [lo..hi, lo..hi];
    // Gains log-uniform, so the slow and stiff corners are sampled as often as the middle.
    let log_pair = |lo: f64, hi: f64| {
        [lo.ln()..hi.ln(), lo.ln()..hi.ln()].prop_map(|[a, b]: [f64; 2]| [a.exp(), b.exp()])
    };
    (
        prop::sample::select(Mode::ALL.to_vec()),
        prop::sample::select(vec![Law::Pd, Law::Npd]),
        log_pair(0.5, 50.0),
        log_pair(0.1, 20.0),
        log_pair(0.2, 10.0),
        log_pair(0.1, 20.0),
        pair(-std::f64::consts::PI, std::f64::consts::PI),
        pair(-std::f64::consts::PI, std::f64::consts::PI),
        pair(-5.0, 5.0),
    )
        .prop_map(
            |(mode, law, kp, kv, lambda, k, q0, target, qdot0)| Scenario {
                controller: law,
                params: Params::DEFAULT
                    .with(KP, kp)
                    .with(KV, kv)
                    .with(LAMBDA, lambda)
                    .with(K, k),
                q0,
                target,
                qdot0,
                samples: 401,
                rtol: 1e-8,
                atol: 1e-10,
                ..Scenario::new(mode, target)
            },
        )
}

/// V never rises, and e decays as fast as the linearisation predicts.
///
/// Tolerance on V: between any two samples V may rise by at most 1e-6·V(0). The exact V is
/// non-increasing; the computed one carries the integration error. At rtol = 1e-8 the state is
/// off by ~1e-8 relative per unit of the solution's scale, V is quadratic in it, so its relative
/// error is ~2e-8 times the error growth over the run (tens for these runs): 1e-6 leaves a margin
/// of several times, yet a V that genuinely rises (a sign error in Ω·Kv, an energy-injecting
/// Coriolis term) moves by O(1)·V(0). The largest rise seen is printed.
///
/// Run length: T = min(T_END_MAX, 20/σ) with σ from `slowest_rate`; |e(T)| must be below
/// A·exp(−σT/2) + 1e-6, where A = √(2V(0)/min Kp) bounds |e| at any time (½eᵀKp e ≤ V ≤ V(0)).
/// The factor ½ in the exponent is the margin for the coupling; 1e-6 is the tolerance floor.
///
/// 96 cases, each one run of up to 1000 s with 401 samples: a few seconds of a debug build.
#[test]
fn lyapunov_never_increases_and_the_error_vanishes() {
    use proptest::test_runner::{Config, TestRunner};
    use std::cell::Cell;
    let worst_rise = Cell::new(0.0_f64);
    let worst_ratio = Cell::new(0.0_f64);
    let longest = Cell::new(0.0_f64);
    let mut runner = TestRunner::new(Config {
        cases: 96,
        max_shrink_iters: 50,
        failure_persistence: None,
        ..Config::default()
    });
    let outcome = runner.run(&scenario_strategy(), |s| {
        let sigma = slowest_rate(&s);
        let t_end = (20.0 / sigma).min(T_END_MAX);
        let s = Scenario { t_end, ..s };
        let r = sepa::simulate(&s).map_err(|e| TestCaseError::fail(format!("{e}")))?;
        let v = &r.lyapunov;
        let v0 = v[0];
        let tol = 1e-6 * v0 + 1e-15;
        for j in 1..v.len() {
            worst_rise.set(worst_rise.get().max((v[j] - v[j - 1]) / v0));
            prop_assert!(
                v[j] <= v[j - 1] + tol,
                "V rose by {:e} (V(0) = {v0:e}) at t = {}",
                v[j] - v[j - 1],
                r.t[j]
            );
        }
        let a = (2.0 * v0
            / s.params[sepa::controller::KP][0].min(s.params[sepa::controller::KP][1]))
        .sqrt();
        let bound = a * (-0.5 * sigma * t_end).exp() + 1e-6;
        for i in 0..2 {
            let e_end = r.e[i].last().unwrap().abs();
            worst_ratio.set(worst_ratio.get().max(e_end / bound));
            prop_assert!(
                e_end <= bound,
                "|e{}(T = {t_end:.1})| = {e_end:e} > {bound:e} (σ = {sigma:.4})",
                i + 1
            );
        }
        longest.set(longest.get().max(t_end));
        Ok(())
    });
    println!(
        "stability: 96 cases, largest V rise {:.2e}·V(0), largest |e(T)|/bound {:.2e}, longest run {:.0} s",
        worst_rise.get(),
        worst_ratio.get(),
        longest.get()
    );
    if let Err(e) = outcome {
        panic!("{e}");
    }
}

/// The closed loop with a sixth state w, ẇ = q̇ᵀ Ω Kv q̇ + q̇ᵀ B q̇ (the dissipated power of
/// SPEC §2). Then V(t) + w(t) = V(0) exactly, an identity that also checks that the Ω used by
/// the dynamics is the Ω the controller reports.
struct Dissipation(ClosedLoop);
impl System<5> for Dissipation {
    fn derivative(&self, t: f64, x: &[f64; 5], dx: &mut [f64; 5]) {
        let mut f = [0.0; 4];
        self.0.derivative(t, &[x[0], x[1], x[2], x[3]], &mut f);
        let target = self.0.target;
        let e = [target[0] - x[0], target[1] - x[1]];
        let qdot = [x[2], x[3]];
        let (_, omega) = self.0.controller.evaluate(e, qdot);
        let (kv, b) = (self.0.controller.params[KV], self.0.robot.friction);
        let power: f64 = (0..2)
            .map(|i| (omega[i] * kv[i] + b[i]) * qdot[i] * qdot[i])
            .sum();
        *dx = [f[0], f[1], f[2], f[3], power];
    }
}

#[test]
fn lyapunov_rate_is_minus_the_dissipated_power() {
    for mode in Mode::ALL {
        for law in [Law::Pd, Law::Npd] {
            let s = Scenario {
                controller: law,
                friction: [0.4, 0.1],
                qdot0: [2.0, -3.0],
                ..Scenario::new(mode, [1.2, 0.3])
            };
            let system = Dissipation(ClosedLoop::new(&s));
            let opts = Options {
                rtol: 1e-11,
                atol: 1e-13,
                ..Options::default()
            };
            let x0 = [s.q0[0], s.q0[1], s.qdot0[0], s.qdot0[1], 0.0];
            let v = |x: &[f64; 5]| system.0.lyapunov([x[0], x[1]], [x[2], x[3]]);
            let v0 = v(&x0);
            let grid: Vec<f64> = (0..=100).map(|j| j as f64 * 0.1).collect();
            let mut worst = 0.0_f64;
            integrate(&system, x0, &grid, &opts, |_, _, x| {
                worst = worst.max((v(x) + x[4] - v0).abs() / v0);
            })
            .unwrap();
            assert!(
                worst <= 1e-8,
                "{mode:?} {law:?}: V + ∫power drifts by {worst:e}·V(0)"
            );
            // And the result's `lyapunov` is this V, with Kp from the scenario.
            let r = sepa::simulate(&Scenario {
                samples: 11,
                ..s.clone()
            })
            .unwrap();
            for j in 0..r.t.len() {
                let (q, qd) = ([r.q[0][j], r.q[1][j]], [r.qdot[0][j], r.qdot[1][j]]);
                let e = [s.target[0] - q[0], s.target[1] - q[1]];
                let t_kin = s.robot().kinetic_energy(q, qd);
                let expect = t_kin
                    + 0.5
                        * (s.params[sepa::controller::KP][0] * e[0] * e[0]
                            + s.params[sepa::controller::KP][1] * e[1] * e[1]);
                assert!((r.lyapunov[j] - expect).abs() <= 1e-12 * v0);
            }
        }
    }
}

/// Stiff starts, the case SPEC §7 names: a 100 rad/s kick under NPD with a sharp k makes
/// Ω ≈ e^{kψ} reach the exponent clamp. The run must get through, V must still fall, and the
/// answer must not depend on the tolerance (it is a solution, not garbage).
#[test]
fn velocity_kicks_with_huge_omega_are_integrated_not_garbage() {
    for (mode, k, kv, qdot0) in [
        (Mode::Parallel, 10.0, 4.5, [100.0, -100.0]),
        (Mode::Serial, 1e4, 1.0, [100.0, -100.0]),
        (Mode::Redundant, 1e3, 1e3, [-100.0, 60.0]),
    ] {
        let base = Scenario {
            params: Params::DEFAULT.with(K, [k; 2]).with(KV, [kv; 2]),
            qdot0,
            samples: 101,
            t_end: 5.0,
            ..Scenario::new(mode, [1.0, 0.57])
        };
        let run = |rtol: f64| {
            sepa::simulate(&Scenario {
                rtol,
                atol: rtol * 1e-2,
                ..base.clone()
            })
            .unwrap_or_else(|e| panic!("{mode:?} k = {k}: {e}"))
        };
        let (coarse, fine) = (run(1e-6), run(1e-9));
        let v = &fine.lyapunov;
        assert!(
            v.windows(2).all(|w| w[1] <= w[0] + 1e-6 * v[0]),
            "{mode:?}: V rose"
        );
        let diff = (0..2)
            .flat_map(|i| {
                coarse.q[i]
                    .iter()
                    .zip(&fine.q[i])
                    .map(|(a, b)| (a - b).abs())
            })
            .fold(0.0, f64::max);
        assert!(
            diff < 1e-4,
            "{mode:?} k = {k}: rtol 1e-6 vs 1e-9 differ by {diff:e} rad"
        );
    }
}

/// The corner where an explicit method cannot go: k = Kv = 10⁴ and a 100 rad/s kick. While
/// k(|q̇| − λ|e|) > 691 the exponent is clamped and Ω ≈ 1.7e300 is constant; where the clamp
/// lets go, ∂q̈/∂q̇ ≈ Ω·Kv·k·|q̇|/m ≈ 4e308 1/s, so a stable explicit step would be below
/// f64::MIN_POSITIVE. At tight tolerances the run must then fail with a step-size underflow
/// that names the (tiny) time reached, not return anything.
#[test]
fn the_stiffest_corner_fails_with_a_clear_error_not_garbage() {
    let s = Scenario {
        params: Params::DEFAULT.with(K, [1e4; 2]).with(KV, [1e4; 2]),
        qdot0: [-100.0, 60.0],
        t_end: 5.0,
        rtol: 1e-9,
        atol: 1e-11,
        ..Scenario::new(Mode::Redundant, [1.0, 0.57])
    };
    s.validate().expect("a valid scenario");
    // SPEC §7: get through, or fail with a clear error. Today it fails; if a better integrator
    // gets through, the answer must be a solution: V non-increasing, e on its way to 0.
    match sepa::simulate(&s) {
        Ok(r) => {
            let v = &r.lyapunov;
            assert!(v.windows(2).all(|w| w[1] <= w[0] + 1e-6 * v[0]), "V rose");
            println!("stiffest corner: got through, {:?}", r.stats);
        }
        Err(sepa::Error::Numerical { source, .. }) => {
            let msg = source.to_string();
            println!("stiffest corner: {msg}");
            match source {
                sepa::integrator::IntegrationError::StepSizeUnderflow { t, h } => {
                    assert!(t > 0.0 && t < 5.0 && h < 1e-300, "t = {t:e}, h = {h:e}");
                }
                sepa::integrator::IntegrationError::TooManySteps { t, .. } => assert!(t < 5.0),
                other => panic!("{other:?}"),
            }
            assert!(msg.contains(" at t = "), "{msg}");
            // The time is written compactly, not as 300 zeros.
            assert!(msg.len() < 100, "{msg}");
        }
        Err(other) => panic!("{other}"),
    }
}
