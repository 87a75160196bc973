//! The fields a spec built on a scenario shares with it, declared once for the experiment's
//! spec ([`crate::experiment::ExperimentSpec`], SPEC §6) and the sweep's
//! ([`crate::sweep::SweepSpec`], SPEC §10): the gains and friction, `tEnd`, the tolerances, the
//! laws' parameters of SPEC §10, the line-up and the real-time conditions of SPEC §12, with the
//! scenario's defaults and JSON names.
//!
//! Why a macro and not a shared struct under `#[serde(flatten)]`: serde refuses an unknown field
//! of a flattened struct without the list of the fields it expected, and the errors inside a
//! flattened field lose their path (`ki[1]` would be reported at the root), while the specs'
//! refusals are part of the contract (`q0: unknown field `q0`, expected one of `mode`, …`).
//! The macro writes out one plain struct, so serde's refusals list every field and keep their
//! paths. The fields stand in the specs' order (the order of that list): the spec's own ones go in the slots
//! `laws` (after `mode`), `grid` (after `friction`), `samples` (after `tEnd`) and `inputs`
//! (after the laws' parameters).

/// Declares a spec struct with the shared fields and the spec's own ones in their slots, and
/// `onto`, which copies the shared fields but the line-up onto a base scenario.
macro_rules! scenario_spec {
    (
        $(#[$attr:meta])*
        pub struct $name:ident {
            laws: { $($laws:tt)* },
            grid: { $($grid:tt)* },
            samples: { $($samples:tt)* },
            inputs: { $($inputs:tt)* },
        }
    ) => {
        $(#[$attr])*
        pub struct $name {
            /// Operating mode.
            pub mode: $crate::robot::Mode,
            $($laws)*
            /// Kp (N·m/rad).
            #[serde(default = "crate::scenario::default_kp")]
            pub kp: [f64; 2],
            /// Kv (N·m·s/rad).
            #[serde(default = "crate::scenario::default_kv")]
            pub kv: [f64; 2],
            /// λ (1/s).
            #[serde(default = "crate::scenario::default_lambda")]
            pub lambda: [f64; 2],
            /// k (s/rad).
            #[serde(default = "crate::scenario::default_k")]
            pub k: [f64; 2],
            /// Viscous friction (N·m·s/rad).
            #[serde(default)]
            pub friction: [f64; 2],
            $($grid)*
            /// Final time of every run (s).
            #[serde(default = "crate::scenario::default_t_end")]
            pub t_end: f64,
            $($samples)*
            /// Relative tolerance.
            #[serde(default = "crate::scenario::default_rtol")]
            pub rtol: f64,
            /// Absolute tolerance.
            #[serde(default = "crate::scenario::default_atol")]
            pub atol: f64,
            /// PID's Ki (SPEC §10), shared by every contender without its own.
            #[serde(default = "crate::scenario::default_ki")]
            pub ki: [f64; 2],
            /// Seraji's ω0.
            #[serde(default = "crate::scenario::default_omega0")]
            pub omega0: [f64; 2],
            /// Seraji's eMax.
            #[serde(default = "crate::scenario::default_e_max")]
            pub e_max: [f64; 2],
            /// Armstrong's ΔKp.
            #[serde(default = "crate::scenario::default_dkp")]
            pub dkp: [f64; 2],
            /// Armstrong's ΔKv.
            #[serde(default = "crate::scenario::default_dkv")]
            pub dkv: [f64; 2],
            /// Armstrong's eSwitch.
            #[serde(default = "crate::scenario::default_e_switch")]
            pub e_switch: [f64; 2],
            /// Lewis's β.
            #[serde(default = "crate::scenario::default_beta")]
            pub beta: [f64; 2],
            /// Lewis's e0.
            #[serde(default = "crate::scenario::default_e0")]
            pub e0: [f64; 2],
            $($inputs)*
            /// The line-up, each law with its own gains (see [`crate::contender`]); when given it
            /// replaces `controllers`.
            #[serde(default)]
            pub contenders: Option<Vec<$crate::contender::Contender>>,
            /// Motor torque limits (N·m) of every run, one per motor, or null (SPEC §12).
            #[serde(default)]
            pub torque_limit: Option<Vec<f64>>,
            /// Control rate (Hz) of every run, or null: continuous (SPEC §12).
            #[serde(default)]
            pub control_rate: Option<f64>,
            /// Delay in control periods (SPEC §12).
            #[serde(default, deserialize_with = "crate::scenario::whole")]
            pub delay: u32,
            /// Encoder counts per revolution, or null (SPEC §12).
            #[serde(default, deserialize_with = "crate::scenario::whole_or_null")]
            pub encoder: Option<u32>,
            /// Velocity filter corner (Hz), or null (SPEC §12).
            #[serde(default)]
            pub velocity_filter_hz: Option<f64>,
            /// The robot's own parameters of every run (SPEC §17).
            #[serde(default, skip_serializing_if = "crate::robot::RobotFields::is_empty")]
            pub robot: $crate::robot::RobotFields,
            /// Whether the laws compensate gravity (SPEC §17; null: true).
            #[serde(default, skip_serializing_if = "Option::is_none")]
            pub gravity_compensation: Option<bool>,
        }

        impl $name {
            /// Copies the fields shared with a scenario (all but the line-up) onto `base`.
            fn onto(&self, base: &mut $crate::scenario::Scenario) {
                (base.kp, base.kv, base.lambda, base.k) = (self.kp, self.kv, self.lambda, self.k);
                (base.friction, base.t_end, base.samples) = (self.friction, self.t_end, self.samples);
                (base.rtol, base.atol) = (self.rtol, self.atol);
                (base.ki, base.omega0, base.e_max, base.dkp) =
                    (self.ki, self.omega0, self.e_max, self.dkp);
                (base.dkv, base.e_switch, base.beta, base.e0) =
                    (self.dkv, self.e_switch, self.beta, self.e0);
                (base.torque_limit, base.control_rate, base.delay) =
                    (self.torque_limit.clone(), self.control_rate, self.delay);
                (base.encoder, base.velocity_filter_hz) = (self.encoder, self.velocity_filter_hz);
                (base.robot, base.gravity_compensation) = (self.robot, self.gravity_compensation);
            }
        }
    };
}

pub(crate) use scenario_spec;
