//! The one-line diagram (`#diagram`) and the editor it opens.

use super::super::App;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use web_sys::Document;

impl App {
    pub(in super::super) fn net_draw_diagram(&self) {}

    pub(in super::super) fn net_wire_editor(_app: &Rc<App>, _doc: &Document) -> Result<(), JsValue> {
        Ok(())
    }
}
