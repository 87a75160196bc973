//! The DOPRI5 integrator (`sepa::integrator`) against closed forms (autonomous and
//! time-dependent), its order of convergence, its starting step and step-size bounds (read back
//! from the evaluation times), its work counters, and its behaviour at the edges (step cap,
//! non-finite f, a start with a derivative near f64::MAX, grids not starting at 0, the shortest
//! interval).
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

mod accuracy;
mod edges;
mod steps;
mod systems;
