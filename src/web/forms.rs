//! Every select and text box of the page in a form of its own.
//!
//! Chromium's autofill re-reads a control's whole form whenever a select's
//! choice changes (a click, or a script setting its value) and whenever the
//! user types in a text box; a control outside any form belongs, for
//! autofill, to the one implicit form of all the page's formless controls.
//! On this page that was about a hundred fields: each preset change cost
//! 5 ms of the page's main thread (the renderer reading them) and 40 ms of
//! CPU in the browser (its field-type heuristics), half a core on a 2-core
//! machine during a preset storm, which the page's own handler then waited
//! for. An empty `<form>` per control, tied to it by the `form` attribute,
//! leaves the layout and the markup as they were and gives autofill one
//! field to read. The page never submits: [`keep_forms_unsent`] stops the
//! implicit submission that Enter in a form's only text box would start.

use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, Element};

/// The controls autofill reads: selects, text boxes (ours are
/// `type="text"` with `inputmode="decimal"`) and text areas.
const FIELDS: &str = "select, input[type=text], input:not([type]), textarea";

/// The hidden element that holds the empty forms.
const HOLDER: &str = "own-forms";

/// The id of the form of the control `#id`.
pub fn form_id(id: &str) -> String {
    format!("own-form-{id}")
}

/// Gives every select and text box under `root` that has an id and no
/// form its own empty form (`form="own-form-{id}"`, the form kept in a
/// hidden `#own-forms` at the end of the body). Call after building
/// controls (`innerHTML`); a control rebuilt with the same id gets its old
/// form back.
pub fn own_forms(doc: &Document, root: &Element) -> Result<(), JsValue> {
    let holder = match doc.get_element_by_id(HOLDER) {
        Some(h) => h,
        None => {
            let h = doc.create_element("div")?;
            h.set_id(HOLDER);
            h.set_attribute("hidden", "")?;
            doc.body().ok_or_else(|| JsValue::from_str("the page has no body"))?.append_child(&h)?;
            h
        }
    };
    let fields = root.query_selector_all(FIELDS)?;
    for i in 0..fields.length() {
        let Some(field) = fields.item(i).and_then(|n| n.dyn_into::<Element>().ok()) else { continue };
        let id = field.id();
        if id.is_empty() || field.has_attribute("form") || field.closest("form")?.is_some() {
            continue;
        }
        let fid = form_id(&id);
        if doc.get_element_by_id(&fid).is_none() {
            let f = doc.create_element("form")?;
            f.set_id(&fid);
            holder.append_child(&f)?;
        }
        field.set_attribute("form", &fid)?;
    }
    Ok(())
}

/// Stops every form submission on the page: the forms of [`own_forms`]
/// exist for autofill only, and Enter in a form's only text box submits it
/// (a navigation that would reload the page).
pub fn keep_forms_unsent(doc: &Document) -> Result<(), JsValue> {
    let cb = Closure::<dyn FnMut(web_sys::Event)>::new(|e: web_sys::Event| e.prevent_default());
    doc.add_event_listener_with_callback("submit", cb.as_ref().unchecked_ref())?;
    cb.forget();
    Ok(())
}
