//! What a law declares ([`ControlLaw`]: its [`Description`] and its behaviour) and the `laws!`
//! macro that turns the one list of laws in [`super`] into [`super::Law`], [`super::Law::ALL`],
//! the names in JSON and the statically dispatched methods of [`super::Controller`].
//!
//! Everything else that knows the laws (the scenario's fields, the contender's, validation, the
//! design's free parameters and bounds, the charts' labels, `sepa schema`) reads the
//! descriptions through [`super::Law`] and [`super::parameter`]; no law is named anywhere else.

use super::parameter::Params;
use super::JointState;
use crate::scenario::ScenarioError;

/// What a law is, for people and for the schema: its names, its equation and its parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Description {
    /// The name in JSON, the CLI and the page (`npd`).
    pub name: &'static str,
    /// The short name in titles, legends and the page (`NPD`).
    pub label: &'static str,
    /// The name in a figure's legend, with the paper's equation where it has one (`NPD, eq. 4`).
    pub legend: &'static str,
    /// u_i as a formula, in the variables of SPEC §2 and §10.
    pub equation: &'static str,
    /// What the result's `omega` reports for this law.
    pub omega: &'static str,
    /// One line on what the law is.
    pub doc: &'static str,
    /// Whether it is one of the paper's own laws (§2, NPD and PD): their parameters stand with
    /// Kp and Kv in a scenario's fields (SPEC §6), the other laws' after the tolerances (§10).
    /// The paper's laws come first in the registry.
    pub paper: bool,
    /// Its own parameters, after Kp and Kv (which are every law's:
    /// [`super::parameter::SHARED`]).
    pub parameters: &'static [super::Parameter],
}

/// A control law: its [`Description`] and u_i, joint by joint. Each law implements it on a
/// unit type in its own file; `laws!` dispatches to it by [`super::Law`] without a trait object,
/// so every call inlines as a `match` arm.
///
/// `p` holds every law's parameters ([`Params`]); a law reads Kp, Kv and its own, at the
/// constant indices its file names (`npd::LAMBDA`). Joint `i` is 0 or 1; e = q_d − q (rad),
/// `qdot` = q̇ (rad/s), forces in N·m.
pub trait ControlLaw {
    /// Its description.
    const LAW: Description;
    /// Whether it carries a state of its own, the integral z_i of e_i (PID): its runs integrate
    /// six states instead of four.
    const INTEGRAL: bool = false;
    /// Whether u is not smooth where |e_i| crosses [`ControlLaw::threshold`] (a jump or a
    /// kink): its runs locate each crossing and restart the integrator there.
    const SWITCHES: bool = false;
    /// Whether u_i = Kp e_i − Ω_i Kv q̇_i with Ω_i a smooth function of (e_i, q̇_i) alone: its
    /// plain steps take the four-state closed loop of [`crate::simulation::ClosedLoop`] and
    /// the sweep's lean cells (eqs. 2 and 4; every other law takes [`crate::segments`]).
    const CLOSED_LOOP: bool = false;

    /// The result's `omega` of joint `i`: the factor by which the damping exceeds Kv (1 where
    /// the law has none), its switch taken from |e| itself.
    fn omega(p: &Params, i: usize, e: f64, qdot: f64) -> f64;

    /// u_i of joint `i` with the law's own state `joint` (z, the frozen switch).
    fn force(p: &Params, i: usize, e: f64, qdot: f64, joint: JointState) -> f64;

    /// [`ControlLaw::omega`] at every sample (as many as the shorter slice has).
    fn omega_series(p: &Params, i: usize, e: &[f64], qdot: &[f64]) -> Vec<f64> {
        e.iter()
            .zip(qdot)
            .map(|(&e, &qdot)| Self::omega(p, i, e, qdot))
            .collect()
    }

    /// The error threshold of joint `i` at which u switches ([`ControlLaw::SWITCHES`]); ∞ for a
    /// smooth law.
    fn threshold(_p: &Params, _i: usize) -> f64 {
        f64::INFINITY
    }

    /// The gain of the integral, Ki_i, for the back-calculation anti-windup (SPEC §12); 0 for a
    /// law without one.
    fn integral_gain(_p: &Params, _i: usize) -> f64 {
        0.0
    }

    /// An upper bound on |u1| + |u2| that takes no exponential, where one is cheap (see
    /// [`super::Controller::force_bound`]); `None` where there is none.
    fn force_bound(_p: &Params, _e: [f64; 2], _qdot: [f64; 2]) -> Option<f64> {
        None
    }

    /// An upper bound on Ω_i over every state with |q̇_i| ≤ `qdot_max` (∞ where there is none):
    /// what the sweep's lean cells need to know that no later sample can raise the peak torque.
    fn omega_bound(_p: &Params, _i: usize, _qdot_max: f64) -> f64 {
        f64::INFINITY
    }

    /// The rules that tie the law's parameters together (Seraji's ω0·eMax ≤ 20), checked after
    /// each value's own [`super::Parameter::rule`].
    ///
    /// # Errors
    /// The first broken rule, naming the field.
    fn check(_p: &Params) -> Result<(), ScenarioError> {
        Ok(())
    }
}

/// Declares the laws: each line `Variant => path::Type` (with its doc comment) is one law, in
/// the order of SPEC §10. It writes [`super::Law`] with its names and flags, and the methods of
/// [`super::Controller`] that dispatch to each law's [`ControlLaw`].
macro_rules! laws {
    ($( $(#[$doc:meta])* $variant:ident => $law:ty ),+ $(,)?) => {
        /// Which control law drives the robot, one per entry of the registry (SPEC §2, §10).
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum Law {
            $( $(#[$doc])* $variant, )+
        }

        impl Law {
            /// Every law, in the registry's order (SPEC §10's).
            pub const ALL: [Law; [$(Law::$variant),+].len()] = [$(Law::$variant),+];

            /// Every law's JSON name, in [`Law::ALL`] order.
            pub const NAMES: [&'static str; Law::ALL.len()] =
                [$(<$law as $crate::controller::ControlLaw>::LAW.name),+];

            /// The law's description: names, equation, parameters.
            pub const fn description(self) -> &'static $crate::controller::Description {
                match self {
                    $(Law::$variant => &<$law as $crate::controller::ControlLaw>::LAW,)+
                }
            }

            /// Whether the law carries a state of its own (PID's integral z): its runs
            /// integrate six states instead of four.
            pub const fn has_integral(self) -> bool {
                match self {
                    $(Law::$variant => <$law as $crate::controller::ControlLaw>::INTEGRAL,)+
                }
            }

            /// Whether u is not smooth where |e_i| crosses a threshold (Armstrong's switch, a
            /// jump in u; Seraji's clamp at eMax, a kink): its runs locate each crossing and
            /// restart the integrator there.
            pub const fn switches(self) -> bool {
                match self {
                    $(Law::$variant => <$law as $crate::controller::ControlLaw>::SWITCHES,)+
                }
            }

            /// Whether the law's plain steps take the four-state closed loop
            /// ([`$crate::controller::ControlLaw::CLOSED_LOOP`]: NPD and PD).
            pub const fn closed_loop(self) -> bool {
                match self {
                    $(Law::$variant => <$law as $crate::controller::ControlLaw>::CLOSED_LOOP,)+
                }
            }

            /// The rules that tie the law's parameters together, over `p`.
            ///
            /// # Errors
            /// The first broken rule, naming the field.
            pub fn check(self, p: &$crate::controller::Params) -> Result<(), $crate::scenario::ScenarioError> {
                match self {
                    $(Law::$variant => <$law as $crate::controller::ControlLaw>::check(p),)+
                }
            }
        }

        impl Controller {
            /// The `omega` of joint `i` at error `e` and velocity `qdot` (see the module doc):
            /// eq. 4's Ω for NPD, 1 for PD and PID, the damping multiplier of the others
            /// (Armstrong's switch taken from |e| itself).
            #[inline]
            pub fn omega_at(&self, i: usize, e: f64, qdot: f64) -> f64 {
                match self.law {
                    $(Law::$variant => <$law as $crate::controller::ControlLaw>::omega(&self.params, i, e, qdot),)+
                }
            }

            /// The `omega` of joint `i` at every sample of `e` and `qdot` (as many as the
            /// shorter has): [`Controller::omega_at`] at each; for NPD a loop without branches
            /// that the compiler vectorises.
            pub fn omega_series(&self, i: usize, e: &[f64], qdot: &[f64]) -> Vec<f64> {
                match self.law {
                    $(Law::$variant => <$law as $crate::controller::ControlLaw>::omega_series(&self.params, i, e, qdot),)+
                }
            }

            /// u_i of joint `i` under any law, at error `e`, velocity `qdot` and the law's own
            /// state `joint` (SPEC §10's table). For NPD and PD it is [`Controller::force`]
            /// with [`Controller::omega_at`], the same arithmetic.
            #[inline]
            pub fn force_at(&self, i: usize, e: f64, qdot: f64, joint: JointState) -> f64 {
                match self.law {
                    $(Law::$variant => <$law as $crate::controller::ControlLaw>::force(&self.params, i, e, qdot, joint),)+
                }
            }

            /// The error threshold of joint `i` at which the law switches ([`Law::switches`]):
            /// Armstrong's eSwitch, Seraji's eMax; ∞ for the others.
            pub fn threshold(&self, i: usize) -> f64 {
                match self.law {
                    $(Law::$variant => <$law as $crate::controller::ControlLaw>::threshold(&self.params, i),)+
                }
            }

            /// Ki of joint `i` for the back-calculation anti-windup (PID's; 0 for the others).
            #[inline]
            pub fn integral_gain(&self, i: usize) -> f64 {
                match self.law {
                    $(Law::$variant => <$law as $crate::controller::ControlLaw>::integral_gain(&self.params, i),)+
                }
            }

            /// An upper bound on |u1| + |u2| at error `e` and velocity `qdot` that takes no
            /// exponential, where one is cheap: for PD (Ω = 1), and for NPD while both joints
            /// are on the low-damping side of the switching line (ψ_i ≥ 0, so Ω_i ≤ 2); `None`
            /// otherwise and for the other laws. No motor torque of
            /// [`crate::robot::Mode::motor_torques`] exceeds |u1| + |u2| in magnitude. The
            /// sweep's cells skip a sample's exact torques when this bound is below the peak so
            /// far ([`crate::sweep::cell_on`]).
            #[inline]
            pub fn force_bound(&self, e: [f64; 2], qdot: [f64; 2]) -> Option<f64> {
                match self.law {
                    $(Law::$variant => <$law as $crate::controller::ControlLaw>::force_bound(&self.params, e, qdot),)+
                }
            }

            /// An upper bound on Ω_i over every state with |q̇_i| ≤ `qdot_max`: 1 for PD,
            /// 1 + e^(k_i·q̇max) for NPD (∞ once that is huge), ∞ for a law without one.
            pub fn omega_bound(&self, i: usize, qdot_max: f64) -> f64 {
                match self.law {
                    $(Law::$variant => <$law as $crate::controller::ControlLaw>::omega_bound(&self.params, i, qdot_max),)+
                }
            }
        }
    };
}

pub(crate) use laws;
