//! The wasm facade under Node (`wasm-pack test --node -- --test wasm_api`): every export, each
//! error path, and field-by-field equality with the core on the same scenarios.
//!
//! No browser-only `wasm_bindgen_test_configure!` here: it would make the Node runner skip
//! the whole suite silently.
#![cfg(target_arch = "wasm32")]

mod js_values;
mod linkage;
mod playground;
mod simulate;
mod sweep_and_design;
