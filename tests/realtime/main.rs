//! The controller as it would run on the robot (SPEC §12): torque limits with PID's anti-windup,
//! the sampled law with its hold and delay, the encoder and the velocity filter.
//!
//! `cargo test --release --test realtime -- --ignored --nocapture report` prints the table of
//! the lowest control rates in docs/realtime.md (and the cost of a run at 1 kHz).
// Native only: proptest and the report's timings need an OS that wasm32-unknown-unknown lacks.
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::needless_range_loop)] // joints are indexed as in the paper: i = 0, 1

mod limits;
mod plant;
mod report;
mod sampling;
mod scenarios;
mod validation;
