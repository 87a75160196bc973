//! The derived series of a result are the core's definitions evaluated at the sampled states, bit
//! for bit: `simulate` computes them in loops of its own (for speed), and this holds them to
//! `Controller::evaluate`, `ClosedLoop::lyapunov`, `Mode::motor_torques`, `metrics::step_metrics`
//! and `metrics::torque_stats`.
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
                [r.motors.a[j], r.motors.b[j], r.motors.c[j]],
                tau,
                "{at} τ at sample {j}"
            );
        }
        assert_eq!(r.torque, metrics::torque_stats(&r.t, &r.motors), "{at}");
        for i in 0..2 {
            let m = metrics::step_metrics(&r.t, &r.q[i], s.q0[i], s.target[i]);
            assert_eq!(r.metrics[i], m, "{at} joint {i}");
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
