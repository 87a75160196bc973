//! The page's `Export controller` (SPEC §18): the view's first contender exported as C and
//! Rust, with a note of the conditions the files assume.

use super::{serialize, thrown, Playground, Thrown};
use crate::export::{self, Lang, Plan};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// The exported files of the first contender.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct Files {
    /// `sepa_controller.h`.
    c: String,
    /// `sepa_controller.rs`.
    rust: String,
    /// The conditions, one line.
    note: String,
}

#[wasm_bindgen]
impl Playground {
    /// The kept result's first contender (its first step's scenario) exported: `{c, rust,
    /// note}`, the texts of `sepa_controller.h` and `sepa_controller.rs` and a line naming the
    /// conditions they assume.
    ///
    /// # Errors
    /// Nothing computed yet, or a view without `controlRate` (the message names it).
    #[wasm_bindgen(js_name = exportController)]
    pub fn export_controller(&self) -> Result<JsValue, Thrown> {
        let run = self
            .kept()?
            .runs
            .first()
            .ok_or_else(|| Thrown::new("the result holds no run"))?;
        let plan = Plan::new(&run.scenario).map_err(thrown)?;
        serialize(&Files {
            c: export::source(&plan, Lang::C),
            rust: export::source(&plan, Lang::Rust),
            note: plan.note(),
        })
    }
}
