//! `sepa export` (SPEC §18) against the simulator: the exported C (gcc, C99, -Wall -Wextra
//! -Werror -pedantic, in double and with -DSEPA_FLOAT=float) and Rust (a `#![no_std]` crate
//! with libm, built with -D warnings) run every row of their golden.csv, for the six laws × the
//! three SEPA modes and the two-link arm (with and without its gravity compensation), with and
//! without encoder, velocity filter and torque limits: every torque
//! within 1e-12 N·m in double. One compile per language and precision holds every case; the
//! golden vectors are the simulator's own sampled law, so a law that changes without its export
//! fails here.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

#[path = "../common/mod.rs"]
mod common;

mod c;
mod cases;
mod cli;
mod constants;
mod harness;
mod rust;
