//! A result's series derived from the sampled states, on both paths (the four-state closed
//! loop and the piecewise one of [`crate::segments`]): e, u, Ω, V, the motor torques and their
//! statistics, the linkage's end effector and singularity summary; and the search for a
//! non-finite value among them.

use super::{ClosedLoop, EndEffector, SimResult};
use crate::integrator::Stats;
use crate::linkage;
use crate::metrics::{self, Motors};
use crate::realtime;
use crate::robot::Mode;
use crate::scenario::Scenario;
use crate::segments::{Hold, State};

impl SimResult {
    /// The result on grid `t` for the sampled states `q`, `qdot`: e, u, Ω, V and the motor
    /// torques evaluated at every sample exactly as in [`ClosedLoop::derivative`]
    /// ([`crate::controller::Controller::evaluate`], [`ClosedLoop::lyapunov`],
    /// [`crate::robot::Mode::motor_torques`]), then [`SimResult::assemble`]d from q0 = `q0`.
    /// Metrics and stats are left for the caller.
    ///
    /// Each series is collected from slices of the ones before it, one loop per kind of work
    /// (the exponentials of Ω, the cosines of V, the arithmetic of u, V and τ): no series is
    /// zeroed first, no index is bounds-checked, and the loops of Ω and of the arithmetic
    /// vectorise.
    pub(super) fn derive(
        system: &ClosedLoop,
        q0: [f64; 2],
        t: Vec<f64>,
        q: [Vec<f64>; 2],
        qdot: [Vec<f64>; 2],
    ) -> Self {
        let c = &system.controller;
        let e = [0, 1].map(|i| {
            let target = system.target[i];
            q[i].iter().map(|&q| target - q).collect::<Vec<f64>>()
        });
        let omega = [0, 1].map(|i| c.omega_series(i, &e[i], &qdot[i]));
        let u = [0, 1].map(|i| {
            let (e, qdot, omega) = (&e[i], &qdot[i], &omega[i]);
            e.iter()
                .zip(qdot)
                .zip(omega)
                .map(|((&e, &qdot), &omega)| c.force(i, e, qdot, omega))
                .collect::<Vec<f64>>()
        });
        // cos d first, in the V series; then V itself in place.
        let mut lyapunov: Vec<f64> = q[0]
            .iter()
            .zip(&q[1])
            .map(|(&q0, &q1)| libm::cos(q1 - q0))
            .collect();
        let n = lyapunov.len();
        let (e0, e1, v0, v1) = (&e[0][..n], &e[1][..n], &qdot[0][..n], &qdot[1][..n]);
        for (j, v) in lyapunov.iter_mut().enumerate() {
            *v = system.lyapunov_at(*v, [e0[j], e1[j]], [v0[j], v1[j]]);
        }
        let motors = motor_series(system.robot.mode, &u[0], &u[1]);

        Self::assemble(t, q, qdot, e, u, omega, lyapunov, motors, q0, system.target)
    }

    /// The result of a piecewise run ([`crate::segments`]) on grid `t` from the sampled states:
    /// e against q_d(t), u from [`crate::controller::Controller::force_at`] with PID's z and
    /// Armstrong's s = |e| > eSwitch at each sample, the law's `omega`
    /// ([`crate::controller::Controller::omega_at`]), V and the motor torques of u; then
    /// [`SimResult::assemble`]d, with the saturated fractions under a torque limit.
    ///
    /// With the real-time controller of SPEC §12, u and the motor torques are the ones applied:
    /// a sampled law's held ones (`hold`), or the clipped law of the rounded q.
    pub(super) fn derive_piecewise(
        scenario: &Scenario,
        t: Vec<f64>,
        states: &[State],
        hold: Option<&Hold>,
    ) -> Self {
        let c = scenario.controller();
        let robot = scenario.robot();
        let kp = c.params[crate::controller::KP];
        let n = t.len();
        let mut q = [Vec::with_capacity(n), Vec::with_capacity(n)];
        let mut qdot = [Vec::with_capacity(n), Vec::with_capacity(n)];
        let mut e = [Vec::with_capacity(n), Vec::with_capacity(n)];
        let mut u = [Vec::with_capacity(n), Vec::with_capacity(n)];
        let mut omega = [Vec::with_capacity(n), Vec::with_capacity(n)];
        let mut lyapunov = Vec::with_capacity(n);
        for (&tj, s) in t.iter().zip(states) {
            let q_d = scenario.reference_at(tj);
            let ej = [q_d[0] - s.q[0], q_d[1] - s.q[1]];
            for i in 0..2 {
                let joint = c.joint_at(i, ej[i], s.z[i]);
                q[i].push(s.q[i]);
                qdot[i].push(s.qdot[i]);
                e[i].push(ej[i]);
                u[i].push(c.force_at(i, ej[i], s.qdot[i], joint));
                omega[i].push(c.omega_at(i, ej[i], s.qdot[i]));
            }
            let cos_d = libm::cos(s.q[1] - s.q[0]);
            lyapunov.push(
                robot.kinetic_energy_at(cos_d, s.qdot)
                    + 0.5 * (kp[0] * ej[0] * ej[0] + kp[1] * ej[1] * ej[1]),
            );
        }
        let motors = if scenario.has_realtime() {
            let applied = applied_forces(scenario, &t, states, hold);
            for i in 0..2 {
                u[i] = applied.iter().map(|(u, _)| u[i]).collect();
            }
            let motor = |m: usize| applied.iter().map(|(_, tau)| tau[m]).collect();
            Motors {
                a: motor(0),
                b: motor(1),
                c: motor(2),
            }
        } else {
            motor_series(robot.mode, &u[0], &u[1])
        };
        let (q0, target) = (scenario.q0, scenario.target);
        let mut out = Self::assemble(t, q, qdot, e, u, omega, lyapunov, motors, q0, target);
        out.torque.saturated = scenario.torque_limit.map(|limit| Motors {
            a: realtime::saturated_fraction(&out.t, &out.motors.a, limit[0]),
            b: realtime::saturated_fraction(&out.t, &out.motors.b, limit[1]),
            c: realtime::saturated_fraction(&out.t, &out.motors.c, limit[2]),
        });
        out
    }

    /// The result of the series sampled on grid `t`, as both paths build it: the torque
    /// statistics of `motors` ([`metrics::torque_stats`]) and the end effector and singularity
    /// summary of the linkage ([`linkage::along`], from `q0` towards `target`). Metrics, stats,
    /// events, the hold and the saturated fractions are left for the caller.
    // The series are the result's own fields, moved in: a struct of them would only repeat
    // `SimResult`'s field list at each call.
    #[allow(clippy::too_many_arguments)]
    fn assemble(
        t: Vec<f64>,
        q: [Vec<f64>; 2],
        qdot: [Vec<f64>; 2],
        e: [Vec<f64>; 2],
        u: [Vec<f64>; 2],
        omega: [Vec<f64>; 2],
        lyapunov: Vec<f64>,
        motors: Motors<Vec<f64>>,
        q0: [f64; 2],
        target: [f64; 2],
    ) -> Self {
        let torque = metrics::torque_stats(&t, &motors);
        let ([x, y], singularity) = linkage::along(&t, [&q[0], &q[1]], q0, target);
        SimResult {
            t,
            q,
            qdot,
            e,
            u,
            omega,
            lyapunov,
            motors,
            metrics: [None, None],
            torque,
            stats: Stats::default(),
            end_effector: EndEffector { x, y },
            singularity,
            events: Vec::new(),
            hold: None,
        }
    }

    /// The first non-finite series value, as (field, sample time); `None` if all are finite.
    pub(super) fn first_non_finite(&self) -> Option<(&'static str, f64)> {
        let series: [(&'static str, &[f64]); 16] = [
            ("q", &self.q[0]),
            ("q", &self.q[1]),
            ("qdot", &self.qdot[0]),
            ("qdot", &self.qdot[1]),
            ("e", &self.e[0]),
            ("e", &self.e[1]),
            ("u", &self.u[0]),
            ("u", &self.u[1]),
            ("omega", &self.omega[0]),
            ("omega", &self.omega[1]),
            ("lyapunov", &self.lyapunov),
            ("motors", &self.motors.a),
            ("motors", &self.motors.b),
            ("motors", &self.motors.c),
            ("endEffector", &self.end_effector.x),
            ("endEffector", &self.end_effector.y),
        ];
        // The common case first: a branch-free test over every series, and the search for the
        // first offender only when there is one.
        if series.iter().all(|(_, s)| all_finite(s)) {
            return None;
        }
        series.iter().find_map(|(name, s)| {
            s.iter()
                .position(|v| !v.is_finite())
                .map(|j| (*name, self.t[j]))
        })
    }
}

/// The applied (u, τ) at every sample of a real-time run (SPEC §12): a sampled law's held force
/// (the hold in force at t_j, right-continuous at the instants), or else the law at the rounded
/// q (with PID's z and Armstrong's switch from the measured e), clipped.
fn applied_forces(
    scenario: &Scenario,
    t: &[f64],
    states: &[State],
    hold: Option<&Hold>,
) -> Vec<([f64; 2], [f64; 3])> {
    let c = scenario.controller();
    let mode = scenario.mode;
    t.iter()
        .zip(states)
        .map(|(&tj, s)| {
            if let Some(hold) = hold {
                let k = hold.at(tj);
                return (hold.u[k], hold.tau[k]);
            }
            let q_d = scenario.reference_at(tj);
            let e = [0, 1].map(|i| match scenario.encoder {
                Some(n) => q_d[i] - realtime::quantise(s.q[i], n),
                None => q_d[i] - s.q[i],
            });
            let u = [0, 1].map(|i| c.force_at(i, e[i], s.qdot[i], c.joint_at(i, e[i], s.z[i])));
            match scenario.torque_limit {
                Some(limit) => realtime::clip(mode, limit, u),
                None => (u, mode.motor_torques(u)),
            }
        })
        .collect()
}

/// The motor torques of `mode` for the generalised forces (u0, u1), sample by sample: the map
/// of [`crate::robot::Mode::motor_torques`], with the mode matched once, not per sample.
fn motor_series(mode: Mode, u0: &[f64], u1: &[f64]) -> Motors<Vec<f64>> {
    fn collect(u0: &[f64], u1: &[f64], tau: impl Fn([f64; 2]) -> [f64; 3]) -> Motors<Vec<f64>> {
        let motor = |m: usize| u0.iter().zip(u1).map(|(&a, &b)| tau([a, b])[m]).collect();
        Motors {
            a: motor(0),
            b: motor(1),
            c: motor(2),
        }
    }
    match mode {
        Mode::Parallel => collect(u0, u1, |u| Mode::Parallel.motor_torques(u)),
        Mode::Redundant => collect(u0, u1, |u| Mode::Redundant.motor_torques(u)),
        Mode::Serial => collect(u0, u1, |u| Mode::Serial.motor_torques(u)),
    }
}

/// Whether every value of `s` is finite, without a branch per value: v − v is 0 for a finite v
/// and NaN for ±∞ or NaN, and four independent sums of those (which the compiler keeps in SIMD
/// registers) stay 0 exactly when all are finite.
#[allow(clippy::eq_op)] // v − v is the point: 0 or NaN
fn all_finite(s: &[f64]) -> bool {
    let chunks = s.chunks_exact(4);
    let tail = chunks.remainder().iter().fold(0.0, |acc, v| acc + (v - v));
    let lanes = chunks.fold([0.0; 4], |mut acc, c| {
        for i in 0..4 {
            acc[i] += c[i] - c[i];
        }
        acc
    });
    lanes.iter().sum::<f64>() + tail == 0.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::Mode;
    use crate::simulation::simulate;

    #[test]
    fn all_finite_finds_a_non_finite_value_in_every_lane_and_in_the_tail() {
        assert!(all_finite(&[]));
        assert!(all_finite(&[0.0; 7]));
        // Eleven values: two chunks of four and a tail of three; both signs, near the top of the
        // range (v − v is still exactly 0).
        let finite: Vec<f64> = (0..11).map(|i| (i as f64 - 5.0) * 3e307).collect();
        assert!(all_finite(&finite));
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for j in 0..finite.len() {
                let mut v = finite.clone();
                v[j] = bad;
                assert!(!all_finite(&v), "{bad} at index {j} not seen");
            }
        }
    }

    #[test]
    fn the_first_non_finite_value_is_named_by_its_field_and_sample_time() {
        let clean = simulate(&Scenario::new(Mode::Redundant, [0.5, 1.0])).unwrap();
        assert_eq!(clean.first_non_finite(), None);
        let with = |edit: &dyn Fn(&mut SimResult)| {
            let mut r = clean.clone();
            edit(&mut r);
            r.first_non_finite()
        };
        let t = &clean.t;
        assert_eq!(with(&|r| r.u[1][3] = f64::INFINITY), Some(("u", t[3])));
        assert_eq!(
            with(&|r| r.lyapunov[7] = f64::NAN),
            Some(("lyapunov", t[7]))
        );
        assert_eq!(
            with(&|r| r.motors.c[0] = f64::NEG_INFINITY),
            Some(("motors", t[0]))
        );
        assert_eq!(
            with(&|r| r.omega[0][1000] = f64::NAN),
            Some(("omega", t[1000]))
        );
        // Two offenders: the earlier field in the result's order is named, at its own time.
        let both = with(&|r| {
            r.motors.a[2] = f64::NAN;
            r.e[0][900] = f64::INFINITY;
        });
        assert_eq!(both, Some(("e", t[900])));
    }
}
