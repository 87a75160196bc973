//! The plant written out by hand: RK4 of SPEC §1 under a held torque.

use sepa::robot::Mode;

/// M(q) q̈ = u − h(q, q̇) of SPEC §1 with u held, by RK4 with a fixed step from rest at `q0`.
pub fn rk4_held(mode: Mode, q0: [f64; 2], u: [f64; 2], t: f64, steps: usize) -> [f64; 4] {
    rk4_held_from(mode, [q0[0], q0[1], 0.0, 0.0], u, t, steps)
}

/// M(q) q̈ = u − h(q, q̇) of SPEC §1 with u held, by RK4 with a fixed step from the state
/// x = (q1, q2, q̇1, q̇2): written out here, independently of the crate's robot model and
/// integrator.
pub fn rk4_held_from(mode: Mode, x0: [f64; 4], u: [f64; 2], t: f64, steps: usize) -> [f64; 4] {
    let (a, b) = mode.inertias();
    let c = 0.996;
    let f = |x: [f64; 4]| {
        let d = x[1] - x[0];
        let (s, co) = (d.sin(), d.cos());
        let h = [-c * s * x[3] * x[3], c * s * x[2] * x[2]];
        let r = [u[0] - h[0], u[1] - h[1]];
        let det = a * b - c * c * co * co;
        let qdd = [
            (b * r[0] - c * co * r[1]) / det,
            (a * r[1] - c * co * r[0]) / det,
        ];
        [x[2], x[3], qdd[0], qdd[1]]
    };
    let dt = t / steps as f64;
    let mut x = x0;
    let add = |x: [f64; 4], k: [f64; 4], s: f64| [0, 1, 2, 3].map(|i| x[i] + s * k[i]);
    for _ in 0..steps {
        let k1 = f(x);
        let k2 = f(add(x, k1, dt / 2.0));
        let k3 = f(add(x, k2, dt / 2.0));
        let k4 = f(add(x, k3, dt));
        x = [0, 1, 2, 3].map(|i| x[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
    }
    x
}
