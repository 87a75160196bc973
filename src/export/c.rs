//! `sepa_controller.h`: the exported controller in C99, header-only (stb style: the
//! declarations always, the definitions where `SEPA_CONTROLLER_IMPLEMENTATION` is defined), no
//! heap, no globals, `math.h` only. `double` by default; `-DSEPA_FLOAT=float` builds it with
//! `float` and math.h's float functions (expf, coshf, cosf, fabsf) for an FPU without doubles.
//! `SEPA_API` (default empty) prefixes the three functions, e.g. `static`.
//!
//! The arithmetic is the simulator's, operation for operation in the same order
//! ([`crate::controller`], [`crate::realtime`]), so in double the torques differ from it only
//! where math.h's `exp` or `cosh` differs from the simulator's in the last bit.

use super::{literal, Lang, Plan};
use crate::controller::Law;
use crate::robot::Mode;
use std::fmt::Write;

/// The header for `plan`.
pub fn source(plan: &Plan) -> String {
    let mut s = String::new();
    s.push_str("/* sepa_controller.h\n *\n");
    for line in plan.header(Lang::C) {
        s.push_str(format!(" * {line}").trim_end());
        s.push('\n');
    }
    s.push_str(USAGE);
    s.push_str(PRELUDE);
    constants(plan, &mut s);
    s.push_str(&declarations(plan));
    s.push_str("\n#endif /* SEPA_CONTROLLER_H */\n\n");
    s.push_str(
        "#if defined(SEPA_CONTROLLER_IMPLEMENTATION) && !defined(SEPA_CONTROLLER_IMPLEMENTED)\n",
    );
    s.push_str("#define SEPA_CONTROLLER_IMPLEMENTED\n\n");
    s.push_str(&decide(plan));
    s.push_str(&entry_points(plan));
    s.push_str("\n#endif /* SEPA_CONTROLLER_IMPLEMENTATION */\n");
    s
}

const USAGE: &str = " *
 * Use: in exactly one .c file
 *     #define SEPA_CONTROLLER_IMPLEMENTATION
 *     #include \"sepa_controller.h\"
 * and elsewhere only the #include. Then
 *     sepa_controller c; sepa_controller_init(&c);
 *     every period: sepa_controller_step(&c, q, q_ref, tau);
 * C99, math.h only (link with -lm), no heap, no globals: the state is the struct.
 * Precision: double; build with -DSEPA_FLOAT=float for float and math.h's float functions.
 */
#ifndef SEPA_CONTROLLER_H
#define SEPA_CONTROLLER_H

#include <math.h>

";

const PRELUDE: &str = "#ifdef SEPA_FLOAT
typedef SEPA_FLOAT sepa_real;
#define SEPA_EXP expf
#define SEPA_COSH coshf
#define SEPA_COS cosf
#define SEPA_FABS fabsf
/* exp(70) * 1e4 * 100 stays below FLT_MAX. */
#define SEPA_EXPONENT_MAX ((sepa_real)70.0)
#else
typedef double sepa_real;
#define SEPA_EXP exp
#define SEPA_COSH cosh
#define SEPA_COS cos
#define SEPA_FABS fabs
#define SEPA_EXPONENT_MAX ((sepa_real)691.0)
#endif
#define SEPA_R(x) ((sepa_real)(x))

#ifndef SEPA_API
#define SEPA_API
#endif

";

/// A per-joint constant `{SEPA_R(a), SEPA_R(b)}`.
fn pair(v: [f64; 2]) -> String {
    format!("{{SEPA_R({}), SEPA_R({})}}", literal(v[0]), literal(v[1]))
}

fn constants(plan: &Plan, s: &mut String) {
    let w = |s: &mut String, name: &str, value: String, doc: &str| {
        let _ = writeln!(s, "/* {doc} */\n#define SEPA_{name} {value}");
    };
    let motors = plan.motors();
    let order: Vec<String> = motors
        .iter()
        .enumerate()
        .map(|(m, name)| format!("{name} tau[{m}]"))
        .collect();
    w(
        s,
        "MOTORS",
        motors.len().to_string(),
        &format!("Motors: {}.", order.join(", ")),
    );
    w(
        s,
        "RATE_HZ",
        format!("SEPA_R({})", literal(plan.rate)),
        "Control rate (Hz).",
    );
    w(
        s,
        "PERIOD",
        format!("SEPA_R({})", literal(plan.period)),
        "T = 1/rate (s).",
    );
    if let Some((_, alpha)) = plan.filter {
        w(
            s,
            "FILTER_ALPHA",
            format!("SEPA_R({})", literal(alpha)),
            "Velocity filter: y += alpha*(x - y).",
        );
    }
    for (name, v, unit) in &plan.params {
        let doc = if unit.is_empty() {
            format!("{name} per joint.")
        } else {
            format!("{name} per joint ({}).", super::ascii(unit))
        };
        w(s, &name.to_uppercase(), pair(*v), &doc);
    }
    if let Some(l) = &plan.limit {
        let values: Vec<String> = l
            .iter()
            .map(|&v| format!("SEPA_R({})", literal(v)))
            .collect();
        let value = format!("{{{}}}", values.join(", "));
        w(s, "TORQUE_LIMIT", value, "Motor torque limits (N*m).");
    }
    if let Some(g) = plan.gravity {
        w(
            s,
            "GRAVITY",
            pair(g),
            "g1, g2 of G(q) = [g1*cos(q1) + g2*cos(q1 + q2), g2*cos(q1 + q2)] (N*m).",
        );
    }
    if let Some(k) = plan.ki_tt {
        w(
            s,
            "KI_TT",
            pair(k),
            "Ki*Tt of the back-calculation (0: no integral on that joint).",
        );
    }
    s.push('\n');
}

fn declarations(plan: &Plan) -> String {
    let z = if plan.law == Law::Pid {
        "    sepa_real z[2];      /* PID's integral z_k (rad*s) */\n"
    } else {
        ""
    };
    format!(
        "/* The controller's state between calls. */
typedef struct sepa_controller {{
    sepa_real last_q[2]; /* q of the previous step() (rad) */
    sepa_real qdot[2];   /* step()'s velocity estimate (rad/s) */
{z}    int started;         /* whether step() has been called */
}} sepa_controller;

/* Resets the state: the next step() estimates qdot = 0. */
SEPA_API void sepa_controller_init(sepa_controller *c);
/* One control period: q as measured (rad), q_ref (rad) -> tau (N*m) to apply. */
SEPA_API void sepa_controller_step(sepa_controller *c, const sepa_real q[2],
                                   const sepa_real q_ref[2], sepa_real tau[SEPA_MOTORS]);
/* One control period with the caller's velocity qdot (rad/s), used as given. */
SEPA_API void sepa_controller_step_with_velocity(sepa_controller *c, const sepa_real q[2],
                                                 const sepa_real qdot[2],
                                                 const sepa_real q_ref[2],
                                                 sepa_real tau[SEPA_MOTORS]);
"
    )
}

/// The law of joint `i` into `u[i]`, from `e[i]`, `qdot[i]` (and PID's `c->z[i]`).
fn law(plan: &Plan) -> String {
    match plan.law {
        Law::Npd => "        sepa_real psi = lambda[i] * SEPA_FABS(e[i]) - SEPA_FABS(qdot[i]);
        sepa_real x = -k[i] * psi;
        x = x < SEPA_EXPONENT_MAX ? x : SEPA_EXPONENT_MAX;
        x = x > SEPA_R(-40.0) ? x : SEPA_R(-40.0);
        u[i] = kp[i] * e[i] - (SEPA_R(1.0) + SEPA_EXP(x)) * kv[i] * qdot[i];
"
        .into(),
        Law::Pd => "        u[i] = kp[i] * e[i] - kv[i] * qdot[i];\n".into(),
        Law::Pid => "        c->z[i] = c->z[i] + SEPA_PERIOD * e[i];
        u[i] = kp[i] * e[i] + ki[i] * c->z[i] - kv[i] * qdot[i];
"
        .into(),
        Law::Seraji => "        sepa_real g = SEPA_COSH(omega0[i] * (SEPA_FABS(e[i]) > emax[i] ? emax[i] : e[i]));
        u[i] = g * (kp[i] * e[i] - kv[i] * qdot[i]);
"
        .into(),
        Law::Armstrong => "        if (SEPA_FABS(e[i]) > eswitch[i]) {
            u[i] = (kp[i] + dkp[i]) * e[i] - (kv[i] + dkv[i]) * qdot[i];
        } else {
            u[i] = kp[i] * e[i] - kv[i] * qdot[i];
        }
"
        .into(),
        Law::Lewis => "        sepa_real l = SEPA_R(2.0) - beta[i] * (SEPA_R(1.0) - SEPA_EXP(-(SEPA_FABS(e[i]) / e0[i])));
        u[i] = kp[i] * e[i] - (l * kv[i]) * qdot[i];
"
        .into(),
    }
}

/// The motor torques `tau` from `u` (SPEC §1).
fn split(mode: Mode) -> &'static str {
    match mode {
        Mode::Parallel => "    tau[0] = u[0];\n    tau[1] = u[1];\n    tau[2] = SEPA_R(0.0);\n",
        Mode::Redundant => {
            "    tau[0] = (SEPA_R(2.0) * u[0] + u[1]) / SEPA_R(3.0);
    tau[1] = (u[0] + SEPA_R(2.0) * u[1]) / SEPA_R(3.0);
    tau[2] = (u[0] - u[1]) / SEPA_R(3.0);
"
        }
        Mode::Serial => {
            "    tau[0] = SEPA_R(0.5) * (u[0] + u[1]);\n    tau[1] = tau[0];\n    tau[2] = u[1];\n"
        }
        // The arm's motors are its joints.
        Mode::Arm => "    tau[0] = u[0];\n    tau[1] = u[1];\n",
    }
}

/// The generalised forces `applied` of the clipped `tau` (the inverse of [`split`]).
fn forces(mode: Mode) -> &'static str {
    match mode {
        Mode::Parallel => "applied[0] = tau[0];\n                applied[1] = tau[1];",
        Mode::Redundant => {
            "applied[0] = tau[0] + tau[2];\n                applied[1] = tau[1] - tau[2];"
        }
        Mode::Serial => {
            "applied[0] = tau[0] + tau[1] - tau[2];\n                applied[1] = tau[2];"
        }
        Mode::Arm => "applied[0] = tau[0];\n                applied[1] = tau[1];",
    }
}

fn decide(plan: &Plan) -> String {
    let mut s = String::from(
        "/* The law, the split and the clip, from measured q, qdot and q_ref. */
static void sepa_controller_decide_(sepa_controller *c, const sepa_real q[2],
                                    const sepa_real qdot[2], const sepa_real q_ref[2],
                                    sepa_real tau[SEPA_MOTORS]) {
",
    );
    for (name, _, _) in &plan.params {
        let _ = writeln!(
            s,
            "    const sepa_real {}[2] = SEPA_{};",
            name.to_lowercase(),
            name.to_uppercase()
        );
    }
    s.push_str("    sepa_real e[2], u[2];\n    int i;\n");
    if plan.law != Law::Pid {
        s.push_str("    (void)c;\n");
    }
    s.push_str("    for (i = 0; i < 2; ++i) {\n        e[i] = q_ref[i] - q[i];\n");
    s.push_str(&law(plan));
    s.push_str("    }\n");
    if plan.gravity.is_some() {
        s.push_str(
            "    {
        /* Gravity compensation: u += G(q) at the measured q. */
        const sepa_real g[2] = SEPA_GRAVITY;
        sepa_real c12 = g[1] * SEPA_COS(q[0] + q[1]);
        u[0] = u[0] + (g[0] * SEPA_COS(q[0]) + c12);
        u[1] = u[1] + c12;
    }
",
        );
    }
    s.push_str(split(plan.mode));
    if plan.limit.is_some() {
        s.push_str(
            "    {
        const sepa_real limit[SEPA_MOTORS] = SEPA_TORQUE_LIMIT;
        int m, past = 0;
        for (m = 0; m < SEPA_MOTORS; ++m) {
            if (!(SEPA_FABS(tau[m]) <= limit[m])) {
                past = 1;
            }
        }
        if (past) {
",
        );
        s.push_str(
            "            for (m = 0; m < SEPA_MOTORS; ++m) {
                tau[m] = tau[m] < -limit[m] ? -limit[m] : (tau[m] > limit[m] ? limit[m] : tau[m]);
            }
",
        );
        if plan.ki_tt.is_some() {
            let _ = write!(
                s,
                "            {{
                /* PID's back-calculation: z takes T*(u_applied - u)/(Ki*Tt). */
                const sepa_real ki_tt[2] = SEPA_KI_TT;
                sepa_real applied[2];
                {}
                for (i = 0; i < 2; ++i) {{
                    if (ki[i] > SEPA_R(0.0) && applied[i] != u[i]) {{
                        c->z[i] = c->z[i] + SEPA_PERIOD * ((applied[i] - u[i]) / ki_tt[i]);
                    }}
                }}
            }}
",
                forces(plan.mode)
            );
        }
        s.push_str("        }\n    }\n");
    }
    s.push_str("}\n\n");
    s
}

fn entry_points(plan: &Plan) -> String {
    let z = if plan.law == Law::Pid {
        "        c->z[i] = SEPA_R(0.0);\n"
    } else {
        ""
    };
    let filter = if plan.filter.is_some() {
        "        c->qdot[i] = c->qdot[i] + SEPA_FILTER_ALPHA * (x - c->qdot[i]);"
    } else {
        "        c->qdot[i] = x;"
    };
    format!(
        "SEPA_API void sepa_controller_init(sepa_controller *c) {{
    int i;
    for (i = 0; i < 2; ++i) {{
        c->last_q[i] = SEPA_R(0.0);
        c->qdot[i] = SEPA_R(0.0);
{z}    }}
    c->started = 0;
}}

SEPA_API void sepa_controller_step(sepa_controller *c, const sepa_real q[2],
                                   const sepa_real q_ref[2], sepa_real tau[SEPA_MOTORS]) {{
    int i;
    for (i = 0; i < 2; ++i) {{
        /* The backward difference of q, 0 at the first call. */
        sepa_real x = c->started ? (q[i] - c->last_q[i]) * SEPA_RATE_HZ : SEPA_R(0.0);
        c->last_q[i] = q[i];
{filter}
    }}
    c->started = 1;
    sepa_controller_decide_(c, q, c->qdot, q_ref, tau);
}}

SEPA_API void sepa_controller_step_with_velocity(sepa_controller *c, const sepa_real q[2],
                                                 const sepa_real qdot[2],
                                                 const sepa_real q_ref[2],
                                                 sepa_real tau[SEPA_MOTORS]) {{
    sepa_controller_decide_(c, q, qdot, q_ref, tau);
}}
"
    )
}
