//! # SEPA PD Playground
//!
//! The nonlinear PD controller of "A New Methodology for Designing PD Controllers" on the 2-DOF
//! SEPA robot, in its serial, parallel and redundantly actuated parallel modes.
//!
//! A pure core — [`robot`], [`controller`] (with its exponential, [`exp`]), [`integrator`], [`scenario`], [`simulation`],
//! [`metrics`], [`experiment`], [`sweep`], [`linkage`] (the drawn geometry, inferred from eq. 9), [`charts`] — with one wasm facade (`web`, built only
//! for `wasm32`) and one CLI (`src/bin/sepa.rs`).
//! Units: rad, s, N·m. Error e = q_d − q.
//!
//! ```
//! use sepa::{robot::Mode, controller::Law, Experiment, Scenario};
//!
//! // The paper's gains, the default step set, NPD against PD in the parallel mode.
//! for law in [Law::Npd, Law::Pd] {
//!     let base = Scenario { controller: law, ..Scenario::new(Mode::Parallel, [0.0, 0.0]) };
//!     let runs = Experiment::new(base).run().unwrap().runs;
//!     let worst = runs.iter().flat_map(|r| r.result.metrics.iter().flatten())
//!         .map(|m| m.overshoot_pct).fold(0.0, f64::max);
//!     println!("{}: worst overshoot {worst:.2} %", law.name());
//! }
//! ```
#![warn(missing_docs)]

pub mod charts;
pub mod claims;
pub mod contender;
pub mod controller;
pub mod design;
pub mod exp;
mod exp_table;
pub mod experiment;
pub mod export;
pub mod integrator;
pub mod linkage;
pub mod metrics;
pub mod permalink;
pub mod realtime;
pub mod robot;
pub mod scenario;
pub mod schema;
pub mod segments;
pub mod simulation;
pub mod study;
pub mod sweep;

#[cfg(target_arch = "wasm32")]
pub mod web;
// Native only: rayon, the CLI's threads (the page has its Web Workers).
#[cfg(not(target_arch = "wasm32"))]
pub mod parallel;

pub use experiment::{Experiment, ExperimentResult};
pub use scenario::{Input, Scenario, ScenarioError};
pub use simulation::{run, run_json, simulate, Error, Output, SimResult};
