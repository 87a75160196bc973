//! The permalink exports of the wasm facade ([`crate::permalink`]): the page's address as a
//! function of its view state, and a link read back into one.

use super::*;
use crate::permalink::{self, Refusal, ViewState};
use std::collections::BTreeMap;

/// The view state as JS gets it: the state, each refused parameter, and the link's parameters.
#[derive(Serialize)]
struct JsReading<'a> {
    state: &'a ViewState,
    refusals: &'a [Refusal],
    given: &'a BTreeMap<String, String>,
}

/// The query string (with its `?`) of the page's view state `state` (`{mode, contenders, kp,
/// …, embed, view, mapScale, mapDirection, mapAxis}`, [`ViewState`]'s JSON; a field left out
/// is its default).
///
/// # Errors
/// A field the view state does not have, or of the wrong type, thrown with its `path`
/// (`kp[1]: invalid type: null, expected f64`).
#[wasm_bindgen(js_name = toQuery)]
pub fn to_query(state: JsValue) -> Result<String, Thrown> {
    let state: ViewState =
        crate::scenario::deserialize_with_path(to_json(state)?).map_err(thrown)?;
    Ok(permalink::to_query(&state))
}

/// The view state a query string asks for (`location.search`, with or without its `?`):
/// `{state, refusals: [{path, param, text, fallback}], given}`, a refused parameter at its
/// fallback (`path` the view state's field it was for, `""` for a parameter the grammar does
/// not know; `text` what was wrong, `fallback` what the state holds instead), `given` each
/// parameter of the link, decoded, at its first occurrence (`{q0: "99.9,0"}`). Never throws:
/// every link reads as some view.
///
/// # Errors
/// None in practice (the reading serialises to JS).
#[wasm_bindgen(js_name = fromQuery)]
pub fn from_query(search: &str) -> Result<JsValue, Thrown> {
    let reading = permalink::from_query(search);
    serialize(&JsReading {
        state: &reading.state,
        refusals: &reading.refusals,
        given: &reading.given,
    })
}
