//! The browser front end (wasm32 only): a thin layer that reads the
//! controls, calls [`crate::analysis`] and draws with [`crate::plot`] on a
//! canvas. No physics lives here.
//!
//! The page contract (what `www/index.html` provides and the end-to-end test
//! reads):
//! - `#zg` (range) and `#zg-number` (text box): Zg in pu, linked both ways;
//! - `#pole-map` (canvas): redrawn on every `input` event; after each draw it
//!   carries `data-zg` (the Zg used, pu), `data-poles` (JSON `[[re, im], ...]`,
//!   1/s and rad/s) and `data-draws` (a redraw counter);
//! - `#zg-error`: a sentence saying what is wrong with the input, or empty;
//! - `#poles-body`, `#network-params`, `#scr`: readouts.
//!
//! `document.body` gets `data-ready="true"` once the page is wired up.

mod app;
mod canvas;
mod input;

pub use canvas::draw_pole_map_on_canvas;
pub use input::{parse_zg, ZG_DEFAULT, ZG_MAX, ZG_MIN};

use wasm_bindgen::prelude::*;

/// Entry point, run once when the module loads. Wires up the page if it has
/// the controls (`#zg`); does nothing elsewhere (e.g. under the
/// wasm-bindgen-test harness).
#[wasm_bindgen(start)]
pub fn start() -> Result<(), JsValue> {
    console_error_panic_hook::set_once();
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return Ok(());
    };
    if document.get_element_by_id("zg").is_none() {
        return Ok(());
    }
    app::App::mount(&document)
}
