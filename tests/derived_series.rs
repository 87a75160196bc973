//! The derived series of a result are the core's definitions evaluated at the sampled states, bit
//! for bit: `simulate` computes them in loops of its own (for speed), and this holds them to
//! `Controller::evaluate`, `ClosedLoop::lyapunov` and `Mode::motor_torques`; the torque statistics
//! and the step metrics to plain re-statements of SPEC §5 written here.
#![cfg(not(target_arch = "wasm32"))]

use sepa::controller::Law;
use sepa::metrics;
use sepa::robot::Mode;
use sepa::simulation::ClosedLoop;
use sepa::Scenario;

fn scenarios() -> Vec<Scenario> {
    let mut out = Vec::new();
    for mode in Mode::ALL {
        for law in [Law::Npd, Law::Pd] {
            let mut s = Scenario::new(mode, [1.0, 0.5707963267948966]);
            s.q0 = [0.0, std::f64::consts::FRAC_PI_2];
            s.controller = law;
            // A kick past the switching line, so Ω leaves (1, 2] and the clamp-free exp range is
            // exercised, and friction, so B q̇ is in play.
            s.qdot0 = [3.0, -2.0];
            s.friction = [0.1, 0.2];
            out.push(s);
        }
    }
    out
}

#[test]
fn every_series_is_the_definition_at_the_samples() {
    for s in scenarios() {
        let r = sepa::simulate(&s).unwrap();
        let system = ClosedLoop::new(&s);
        let at = format!("{:?} {:?}", s.mode, s.controller);
        for j in 0..r.t.len() {
            let (q, qdot) = ([r.q[0][j], r.q[1][j]], [r.qdot[0][j], r.qdot[1][j]]);
            let e = [s.target[0] - q[0], s.target[1] - q[1]];
            let (u, omega) = system.controller.evaluate(e, qdot);
            let tau = s.mode.motor_torques(u);
            assert_eq!([r.e[0][j], r.e[1][j]], e, "{at} e at sample {j}");
            assert_eq!([r.u[0][j], r.u[1][j]], u, "{at} u at sample {j}");
            assert_eq!(
                [r.omega[0][j], r.omega[1][j]],
                omega,
                "{at} Ω at sample {j}"
            );
            assert_eq!(
                r.lyapunov[j],
                system.lyapunov(q, qdot),
                "{at} V at sample {j}"
            );
            assert_eq!(
                [r.motors[0][j], r.motors[1][j], r.motors[2][j]],
                tau,
                "{at} τ at sample {j}"
            );
        }
        // Peaks and the trapezoid rule, written out.
        let motors = [&r.motors[0], &r.motors[1], &r.motors[2]];
        let peak = motors.map(|m| m.iter().fold(0.0_f64, |p, v| p.max(v.abs())));
        let power = |j: usize| motors.iter().map(|m| m[j] * m[j]).fold(0.0, |a, b| a + b);
        let effort: f64 = (1..r.t.len())
            .map(|j| 0.5 * (r.t[j] - r.t[j - 1]) * (power(j) + power(j - 1)))
            .sum();
        let p = r.torque.peak;
        assert_eq!([p[0], p[1], p[2]], peak, "{at} peaks");
        assert!(
            (r.torque.effort - effort).abs() <= 1e-12 * effort,
            "{at} effort"
        );
        // The step metrics from r = (q − q0)/s by division (the core multiplies by 1/s): equal
        // up to an ulp of r, so times within one grid step.
        let dt = r.t[1] - r.t[0];
        for i in 0..2 {
            let m = r.metrics[i].unwrap();
            let s_i = s.target[i] - s.q0[i];
            let resp: Vec<f64> = r.q[i].iter().map(|q| (q - s.q0[i]) / s_i).collect();
            let r_max = resp.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let first = |p: &dyn Fn(f64) -> bool| resp.iter().position(|&x| p(x)).map(|j| r.t[j]);
            let peak_time = first(&|x| x == r_max).unwrap();
            let rise = first(&|x| x >= 0.9)
                .zip(first(&|x| x >= 0.1))
                .map(|(a, b)| a - b);
            let last_out = resp
                .iter()
                .rposition(|x| (x - 1.0).abs() > metrics::SETTLING_BAND);
            let settling = match last_out {
                None => Some(r.t[0]),
                Some(j) => r.t.get(j + 1).copied(),
            };
            let near = |a: Option<f64>, b: Option<f64>| match (a, b) {
                (Some(a), Some(b)) => (a - b).abs() <= dt * 1.000001,
                (a, b) => a == b,
            };
            let overshoot = 100.0 * (r_max - 1.0).max(0.0);
            assert!(
                (m.overshoot_pct - overshoot).abs() <= 1e-12,
                "{at} joint {i} overshoot"
            );
            assert!(
                near(Some(m.peak_time), Some(peak_time)),
                "{at} joint {i} peak time"
            );
            assert!(near(m.rise_time, rise), "{at} joint {i} rise time");
            assert!(
                near(m.settling_time, settling),
                "{at} joint {i} settling time"
            );
        }
        // The kick really leaves the desirable region for NPD.
        if s.controller == Law::Npd {
            let top = r.omega[0]
                .iter()
                .chain(&r.omega[1])
                .fold(0.0_f64, |a, &b| a.max(b));
            assert!(top > 2.0, "{at}: Ω stays ≤ {top}");
        }
    }
}
