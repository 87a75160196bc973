//! The page's files that its first plot does not need (feature `full`, the second module):
//! `Export controller` (SPEC §18, the view's first contender exported as C and Rust, with a note
//! of the conditions the files assume) and the charts as SVG.

use super::{js_error, parse_chart, serialize, thrown, Playground, Thrown};
use crate::charts;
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

    /// `chart` of the kept result as an SVG document of `width` × `height` pixels at scale 1:
    /// the same chart code as `sepa figures`, for a figure that scales in print.
    ///
    /// # Errors
    /// An unknown chart name, nothing computed yet, or a size the chart cannot hold.
    pub fn svg(&self, chart: &str, width: u32, height: u32) -> Result<String, Thrown> {
        let chart = parse_chart(chart)?;
        charts::svg(
            chart,
            self.kept()?,
            (width, height),
            &charts::Options::default(),
        )
        .map_err(js_error)
    }
}
