//! The charts through the SVG backend: what each figure must show (SPEC §3, §8), read back from
//! the SVG: the phase plane's switching line lies on y = −λx in data terms (data ↔ pixel from
//! the tick labels), the shaded region is the desirable one, the legend names every step, the
//! torque chart has a panel per acting motor only, Ω is on a log axis, and nothing degenerate
//! panics or writes NaN.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

mod edge_cases;
mod figures;
mod fitting;
mod results;
mod svg_reading;
mod timing;
