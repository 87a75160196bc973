//! `sepa_controller.rs`: the exported controller as one Rust module that needs only `core` and
//! the `libm` crate (exp, cosh, cos, fabs), so it builds in a `#![no_std]` crate: a `Controller`
//! with `new()`, `step` and `step_with_velocity`, and the gains as `pub const`s.
//!
//! The arithmetic is the simulator's, operation for operation in the same order; the torques
//! differ from it only where `libm::exp` differs from the simulator's exponential in the last
//! bit.

use super::{literal, Lang, Plan};
use crate::controller::Law;
use crate::robot::Mode;
use std::fmt::Write;

/// The module for `plan`.
pub fn source(plan: &Plan) -> String {
    let mut s = String::new();
    s.push_str("//! sepa_controller.rs\n//!\n");
    for line in plan.header(Lang::Rust) {
        s.push_str(format!("//! {line}").trim_end());
        s.push('\n');
    }
    s.push_str(
        "//!
//! Use: add `libm = \"0.2\"` to the crate's dependencies and this file as a module; then
//! `let mut c = Controller::new();` and every period `let tau = c.step(q, q_ref);`.
//! `core` and `libm` only: usable in a `#![no_std]` crate.

// A firmware calls one of the two steps and reads few of the constants.
#![allow(dead_code)]

",
    );
    constants(plan, &mut s);
    s.push_str(&state(plan));
    s.push_str(&methods(plan));
    s
}

fn pair(v: [f64; 2]) -> String {
    format!("[{}, {}]", literal(v[0]), literal(v[1]))
}

fn constants(plan: &Plan, s: &mut String) {
    let mut w = |name: &str, ty: &str, value: String, doc: &str| {
        let _ = writeln!(s, "/// {doc}\npub const {name}: {ty} = {value};");
    };
    let motors = plan.motors();
    w(
        "MOTORS",
        "usize",
        motors.len().to_string(),
        &format!("Motors {}: the torques' order.", motors.join(", ")),
    );
    w("RATE_HZ", "f64", literal(plan.rate), "Control rate (Hz).");
    w("PERIOD", "f64", literal(plan.period), "T = 1/rate (s).");
    if let Some((_, alpha)) = plan.filter {
        w(
            "FILTER_ALPHA",
            "f64",
            literal(alpha),
            "Velocity filter: y += alpha*(x - y).",
        );
    }
    for (name, v, unit) in &plan.params {
        let doc = if unit.is_empty() {
            format!("{name} per joint.")
        } else {
            format!("{name} per joint ({unit}).")
        };
        w(&const_name(name), "[f64; 2]", pair(*v), &doc);
    }
    if let Some(l) = &plan.limit {
        let values: Vec<String> = l.iter().map(|&v| literal(v)).collect();
        let value = format!("[{}]", values.join(", "));
        w(
            "TORQUE_LIMIT",
            "[f64; MOTORS]",
            value,
            "Motor torque limits (N·m).",
        );
    }
    if let Some(g) = plan.gravity {
        w(
            "GRAVITY",
            "[f64; 2]",
            pair(g),
            "g1, g2 of G(q) = [g1·cos q1 + g2·cos(q1 + q2), g2·cos(q1 + q2)] (N·m).",
        );
    }
    if let Some(k) = plan.ki_tt {
        w(
            "KI_TT",
            "[f64; 2]",
            pair(k),
            "Ki·Tt of the back-calculation (0: no integral on that joint).",
        );
    }
    s.push('\n');
}

/// `eMax` → `E_MAX`.
fn const_name(name: &str) -> String {
    let mut out = String::new();
    for ch in name.chars() {
        if ch.is_ascii_uppercase() {
            out.push('_');
        }
        out.push(ch.to_ascii_uppercase());
    }
    out
}

fn state(plan: &Plan) -> String {
    let z = if plan.law == Law::Pid {
        "    /// PID's integral z_k (rad·s).\n    z: [f64; 2],\n"
    } else {
        ""
    };
    format!(
        "/// The controller's state between calls.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controller {{
    /// q of the previous `step` (rad).
    last_q: [f64; 2],
    /// `step`'s velocity estimate (rad/s).
    qdot: [f64; 2],
{z}    /// Whether `step` has been called.
    started: bool,
}}

impl Default for Controller {{
    fn default() -> Self {{
        Self::new()
    }}
}}

"
    )
}

fn law(plan: &Plan) -> &'static str {
    match plan.law {
        Law::Npd => {
            "            let psi = LAMBDA[i] * libm::fabs(e[i]) - libm::fabs(qdot[i]);
            let x = -K[i] * psi;
            let x = if x < 691.0 { x } else { 691.0 };
            let x = if x > -40.0 { x } else { -40.0 };
            u[i] = KP[i] * e[i] - (1.0 + libm::exp(x)) * KV[i] * qdot[i];
"
        }
        Law::Pd => "            u[i] = KP[i] * e[i] - KV[i] * qdot[i];\n",
        Law::Pid => {
            "            self.z[i] += PERIOD * e[i];
            u[i] = KP[i] * e[i] + KI[i] * self.z[i] - KV[i] * qdot[i];
"
        }
        Law::Seraji => {
            "            let a = if libm::fabs(e[i]) > E_MAX[i] { E_MAX[i] } else { e[i] };
            u[i] = libm::cosh(OMEGA0[i] * a) * (KP[i] * e[i] - KV[i] * qdot[i]);
"
        }
        Law::Armstrong => {
            "            u[i] = if libm::fabs(e[i]) > E_SWITCH[i] {
                (KP[i] + DKP[i]) * e[i] - (KV[i] + DKV[i]) * qdot[i]
            } else {
                KP[i] * e[i] - KV[i] * qdot[i]
            };
"
        }
        Law::Lewis => {
            "            let l = 2.0 - BETA[i] * (1.0 - libm::exp(-(libm::fabs(e[i]) / E0[i])));
            u[i] = KP[i] * e[i] - (l * KV[i]) * qdot[i];
"
        }
    }
}

fn split(mode: Mode) -> &'static str {
    match mode {
        Mode::Parallel => "        let mut tau = [u[0], u[1], 0.0];\n",
        Mode::Redundant => "        let mut tau = [
            (2.0 * u[0] + u[1]) / 3.0,
            (u[0] + 2.0 * u[1]) / 3.0,
            (u[0] - u[1]) / 3.0,
        ];
",
        Mode::Serial => "        let shared = 0.5 * (u[0] + u[1]);\n        let mut tau = [shared, shared, u[1]];\n",
        // The arm's motors are its joints.
        Mode::Arm => "        let mut tau = [u[0], u[1]];\n",
    }
}

fn forces(mode: Mode) -> &'static str {
    match mode {
        Mode::Parallel => "[tau[0], tau[1]]",
        Mode::Redundant => "[tau[0] + tau[2], tau[1] - tau[2]]",
        Mode::Serial => "[tau[0] + tau[1] - tau[2], tau[2]]",
        Mode::Arm => "[tau[0], tau[1]]",
    }
}

fn methods(plan: &Plan) -> String {
    let z_init = if plan.law == Law::Pid {
        "            z: [0.0; 2],\n"
    } else {
        ""
    };
    let filter = if plan.filter.is_some() {
        "            self.qdot[i] += FILTER_ALPHA * (x - self.qdot[i]);"
    } else {
        "            self.qdot[i] = x;"
    };
    let receiver = if plan.law == Law::Pid {
        "&mut self"
    } else {
        "&self"
    };
    let mut clip = String::new();
    if plan.limit.is_some() {
        clip.push_str(
            "        if !(0..MOTORS).all(|m| libm::fabs(tau[m]) <= TORQUE_LIMIT[m]) {
            for m in 0..MOTORS {
                tau[m] = tau[m].clamp(-TORQUE_LIMIT[m], TORQUE_LIMIT[m]);
            }
",
        );
        if plan.ki_tt.is_some() {
            let _ = write!(
                clip,
                "            let applied = {};
            for i in 0..2 {{
                if KI[i] > 0.0 && applied[i] != u[i] {{
                    self.z[i] += PERIOD * ((applied[i] - u[i]) / KI_TT[i]);
                }}
            }}
",
                forces(plan.mode)
            );
        }
        clip.push_str("        }\n");
    }
    let split = if plan.limit.is_some() {
        split(plan.mode).to_string()
    } else {
        split(plan.mode).replacen("let mut tau", "let tau", 1)
    };
    format!(
        "impl Controller {{
    /// A controller at rest: the first `step` estimates q̇ = 0.
    pub const fn new() -> Self {{
        Controller {{
            last_q: [0.0; 2],
            qdot: [0.0; 2],
{z_init}            started: false,
        }}
    }}

    /// One control period: `q` as measured (rad), `q_ref` (rad) → the motor torques to apply
    /// (N·m). q̇ is the backward difference of q (0 at the first call){filtered}.
    pub fn step(&mut self, q: [f64; 2], q_ref: [f64; 2]) -> [f64; MOTORS] {{
        for i in 0..2 {{
            let x = if self.started {{ (q[i] - self.last_q[i]) * RATE_HZ }} else {{ 0.0 }};
            self.last_q[i] = q[i];
{filter}
        }}
        self.started = true;
        let qdot = self.qdot;
        self.decide(q, qdot, q_ref)
    }}

    /// One control period with the caller's velocity `qdot` (rad/s), used as given.
    pub fn step_with_velocity(&mut self, q: [f64; 2], qdot: [f64; 2], q_ref: [f64; 2]) -> [f64; MOTORS] {{
        self.decide(q, qdot, q_ref)
    }}

    /// The law, the split and the clip.
    fn decide({receiver}, q: [f64; 2], qdot: [f64; 2], q_ref: [f64; 2]) -> [f64; MOTORS] {{
        let e = [q_ref[0] - q[0], q_ref[1] - q[1]];
        let mut u = [0.0; 2];
        for i in 0..2 {{
{law}        }}
{gravity}{split}{clip}        tau
    }}
}}
",
        filtered = if plan.filter.is_some() { ", filtered by FILTER_ALPHA" } else { "" },
        law = law(plan),
        gravity = if plan.gravity.is_some() {
            "        // Gravity compensation: u += G(q) at the measured q.
        let c12 = GRAVITY[1] * libm::cos(q[0] + q[1]);
        u[0] += GRAVITY[0] * libm::cos(q[0]) + c12;
        u[1] += c12;
"
        } else {
            ""
        },
    )
}
