//! The one-line diagram (`#diagram`) and the editor it opens (`#net-editor`):
//! a click on a device, a line or a bus shows its fields; the add buttons
//! show a form for a new one. Every field is applied through the
//! [`NetworkEditor`](crate::page::network::editor::NetworkEditor): a
//! rejected edit keeps the last good network and its sentence goes next to
//! the field it names.

use super::super::{fmt_num, js_text, App};
use crate::page::network::a11y::{diagram_keys_html, diagram_targets, value_text};
use crate::page::network::catalogue::{net_control, row_path};
use crate::page::network::diagram_data::diagram_data;
use crate::page::network::editor::{Edit, EditError};
use crate::page::network::editor_form::{
    add_edit, add_form, edit_form, error_field, field_edit, field_id, read_row_box, NewElement,
};
use crate::page::network::readouts::top_element;
use crate::page::switch::{is_switch_key, switch_note, switch_on, switch_value};
use crate::plot::diagram::{draw_diagram, hit_test, DiagramHit, DiagramLayout, PowerUnits};
use crate::web::canvas::draw_on;
use crate::web::dom::{by_id, el, on, on_event};
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, HtmlElement, HtmlInputElement, HtmlSelectElement};

thread_local! {
    /// Where the diagram put each element, for clicks.
    static LAYOUT: RefCell<Option<DiagramLayout>> = const { RefCell::new(None) };
}

impl App {
    pub(in super::super) fn net_draw_diagram(&self) {
        let Some(canvas) = self.canvas("diagram") else { return };
        let inner = self.inner.borrow();
        let net = &inner.net;
        let highlight = match (&net.now, net.selected) {
            (Some(Ok(now)), Some(z)) => top_element(&now.lin, z),
            _ => None,
        };
        let spec = net.spec().clone();
        let op = net.ed.operating_point().cloned();
        let (w, h) = (canvas.client_width(), canvas.client_height());
        let key = format!("{}|{:?}|{highlight:?}|{w}x{h}", spec.compact_json(), op.as_ref().map(|o| format!("{o:?}")));
        if key == net.diagram_key {
            return;
        }
        drop(inner);
        self.inner.borrow_mut().net.diagram_key = key;
        let res = draw_on(&canvas, |area, ratio| {
            let data = diagram_data(&spec, op.as_ref(), highlight.clone(), PowerUnits::Pu, ratio);
            draw_diagram(area, &data)
        });
        match res {
            Ok(l) => {
                // The keyboard's targets over the canvas, where the elements landed.
                let px_per_css = canvas.width() as f64 / canvas.client_width().max(1) as f64;
                self.set_html("diagram-keys", &diagram_keys_html(&diagram_targets(&l, px_per_css)));
                LAYOUT.with(|c| *c.borrow_mut() = Some(l))
            }
            Err(e) => self.set_text("net-edit-error", &format!("The diagram could not be drawn: {}.", js_text(&e))),
        }
        {
            let mut inner = self.inner.borrow_mut();
            let d = &mut inner.net.drawn;
            d.highlight = highlight;
            d.diagram_devices = spec.devices.len();
            d.diagram_lines = spec.lines.len();
            d.diagram_draws += 1;
        }
        self.net_write_snapshot();
    }

    pub(in super::super) fn net_wire_editor(app: &Rc<App>, doc: &Document) -> Result<(), JsValue> {
        let canvas: web_sys::HtmlCanvasElement = by_id(doc, "diagram")?;
        let a = app.clone();
        let c2 = canvas.clone();
        on_event(&canvas, "pointerdown", move |e| {
            let Some(me) = e.dyn_ref::<web_sys::MouseEvent>() else { return };
            let dpr = c2.width() as f64 / c2.client_width().max(1) as f64;
            let hit = LAYOUT.with(|l| {
                l.borrow().as_ref().and_then(|l| hit_test(l, me.offset_x() as f64 * dpr, me.offset_y() as f64 * dpr))
            });
            if let Some(h) = hit {
                if h != DiagramHit::Grid {
                    a.inner.borrow_mut().net.editing = Some(h);
                    a.net_show_editor();
                    a.write_url();
                }
            }
        })?;
        // Tab reaches each element's button over the diagram; Enter (or a
        // click on it, which a keyboard's Enter is) opens its editor.
        let a = app.clone();
        on_event(el(doc, "diagram-keys")?.as_ref(), "click", move |e| a.net_on_diagram_key(&e))?;
        // Enter and Space as well, for engines that do not turn them into a
        // click on a button the pointer passes through (Firefox).
        let a = app.clone();
        on_event(el(doc, "diagram-keys")?.as_ref(), "keydown", move |e| {
            let key = super::super::events::event_key(&e);
            if matches!(key.as_deref(), Some("Enter") | Some(" ")) {
                e.prevent_default();
                a.net_on_diagram_key(&e);
            }
        })?;
        for (id, what) in [
            ("net-add-device", NewElement::Device),
            ("net-add-line", NewElement::Line),
            ("net-add-bus", NewElement::Bus),
        ] {
            let a = app.clone();
            on(el(doc, id)?.as_ref(), "click", move || a.net_show_add_form(what))?;
        }
        let ed = el(doc, "net-editor")?;
        let a = app.clone();
        on_event(ed.as_ref(), "change", move |e| a.net_on_editor_event(e, false))?;
        let a = app.clone();
        on_event(ed.as_ref(), "input", move |e| a.net_on_editor_event(e, true))?;
        let a = app.clone();
        on_event(ed.as_ref(), "click", move |e| {
            let Some(t) = e.target().and_then(|t| t.dyn_into::<HtmlElement>().ok()) else { return };
            if let Some(act) = t.get_attribute("data-act") {
                a.net_on_editor_action(&act);
            }
        })?;
        Ok(())
    }

    /// A diagram element's keyboard target activated (Enter, Space or a
    /// click on it): its editor opens as a click on the element opens it,
    /// and the editor's first field takes the focus.
    fn net_on_diagram_key(&self, e: &web_sys::Event) {
        let Some(k) = e
            .target()
            .and_then(|t| t.dyn_into::<web_sys::Element>().ok())
            .and_then(|t| t.get_attribute("data-k"))
            .and_then(|k| k.parse::<usize>().ok())
        else {
            return;
        };
        let Some(c) = self.canvas("diagram") else { return };
        let px_per_css = c.width() as f64 / c.client_width().max(1) as f64;
        let hit = LAYOUT.with(|l| l.borrow().as_ref().and_then(|l| diagram_targets(l, px_per_css).get(k).cloned()));
        let Some(t) = hit else { return };
        self.inner.borrow_mut().net.editing = Some(t.hit);
        self.net_show_editor();
        self.write_url();
        if let Some(f) = self
            .doc
            .query_selector("#net-editor input, #net-editor select")
            .ok()
            .flatten()
            .and_then(|f| f.dyn_into::<HtmlElement>().ok())
        {
            let _ = f.focus();
        }
    }

    /// The editor of the element being edited (or nothing).
    pub(in super::super) fn net_show_editor(&self) {
        let html = {
            let inner = self.inner.borrow();
            inner.net.editing.as_ref().map(|h| edit_form(inner.net.spec(), h)).unwrap_or_default()
        };
        self.net_set_editor(&html, if html.is_empty() { "" } else { "edit" });
    }

    /// The form for a new device, line or bus.
    fn net_show_add_form(&self, what: NewElement) {
        let html = add_form(self.inner.borrow().net.spec(), what);
        self.inner.borrow_mut().net.editing = None;
        self.net_set_editor(&html, what.name());
    }

    /// The editor's form and its `data-form`; no error shown.
    fn net_set_editor(&self, html: &str, form: &str) {
        self.set_html("net-editor", html);
        if let Some(e) = self.doc.get_element_by_id("net-editor") {
            let _ = e.set_attribute("data-form", form);
            let _ = crate::web::forms::own_forms(&self.doc, &e);
        }
        self.set_text("net-edit-error", "");
    }

    /// The text of editor field `key`.
    fn ed_value(&self, key: &str) -> String {
        match self.doc.get_element_by_id(&field_id(key)) {
            Some(e) => match e.dyn_ref::<HtmlInputElement>() {
                Some(i) => i.value(),
                None => e.dyn_ref::<HtmlSelectElement>().map(|s| s.value()).unwrap_or_default(),
            },
            None => String::new(),
        }
    }

    /// Applies `edit`; on success redraws everything, on rejection puts the
    /// sentence next to the field it names (or under the buttons).
    fn net_apply_edit(&self, edit: Edit) -> bool {
        let res = self.inner.borrow_mut().net.ed.apply(&edit);
        self.net_after_edit(res)
    }

    fn net_after_edit(&self, res: Result<(), EditError>) -> bool {
        for e in self
            .doc
            .query_selector_all("#net-editor p.error")
            .ok()
            .into_iter()
            .flat_map(|l| (0..l.length()).filter_map(move |i| l.item(i)))
        {
            e.set_text_content(Some(""));
        }
        match res {
            Ok(()) => {
                self.set_text("net-edit-error", "");
                self.inner.borrow_mut().net.after_edit();
                self.net_refresh_controls();
                self.net_recompute(true);
                true
            }
            Err(e) => {
                self.net_show_edit_error(&e);
                false
            }
        }
    }

    /// The sentence of a rejected edit next to the field whose key the
    /// error's field ends with (the longest match), else under the buttons.
    fn net_show_edit_error(&self, e: &EditError) {
        let fields: Vec<(String, String)> = match self.doc.query_selector_all("#net-editor [data-key]") {
            Ok(list) => (0..list.length())
                .filter_map(|i| list.item(i).and_then(|n| n.dyn_into::<web_sys::Element>().ok()))
                .map(|n| (n.get_attribute("data-key").unwrap_or_default(), n.id()))
                .collect(),
            Err(_) => Vec::new(),
        };
        let best = error_field(&e.field, fields);
        let msg = format!("{}. The last good network is kept.", e.message.trim_end_matches('.'));
        match best {
            Some(id) => self.set_text(&format!("{id}-error"), &msg),
            None => self.set_text("net-edit-error", &msg),
        }
        if let Some(el) = self.doc.get_element_by_id("net-editor") {
            let _ = el.set_attribute("data-error-field", &e.field);
        }
    }

    /// A change in an edited element's field.
    fn net_on_editor_event(&self, e: web_sys::Event, live: bool) {
        let Some(t) = e.target().and_then(|t| t.dyn_into::<web_sys::Element>().ok()) else { return };
        let editing = self.inner.borrow().net.editing.clone();
        // Add forms apply on their button only.
        let Some(hit) = editing else { return };
        if let Some(g) = t.get_attribute("data-gain") {
            let Some(c) = net_control(&g) else { return };
            let name = match &hit {
                DiagramHit::Device(n) | DiagramHit::Line(n) | DiagramHit::Bus(n) => n,
                DiagramHit::Grid => return,
            };
            let path = row_path(c, name);
            let sid = format!("ed-g-{g}");
            if is_switch_key(c.key) {
                // A switch applies once, on its change: 1 checked, 0 not.
                let Some(cb) = t.dyn_ref::<HtmlInputElement>().filter(|_| !live) else { return };
                let value = switch_value(cb.checked());
                let res = self.inner.borrow_mut().net.ed.apply(&Edit::Set { path: path.clone(), value });
                let kept = self.inner.borrow().net.spec().get_param(&path).unwrap_or(value);
                cb.set_checked(switch_on(kept));
                self.set_text(&format!("{sid}-note"), &switch_note(c.key.rsplit('.').next().unwrap_or(c.key), kept));
                self.net_after_edit_inline(res, &format!("{sid}-error"));
                return;
            }
            let v = if t.id() == sid {
                // The slider: its position to a value, shown in the box.
                let pos: f64 =
                    t.dyn_ref::<HtmlInputElement>().map(|i| i.value()).unwrap_or_default().parse().unwrap_or(0.0);
                let v = c.slider.value_at(pos);
                let _ = t.set_attribute("aria-valuetext", &value_text(v, c.unit_text));
                if let Some(b) = self
                    .doc
                    .get_element_by_id(&format!("{sid}-number"))
                    .and_then(|b| b.dyn_into::<HtmlInputElement>().ok())
                {
                    b.set_value(&fmt_num(v));
                }
                Ok(v)
            } else {
                if live {
                    return; // the box applies on change (Enter or leaving it)
                }
                let text = t.dyn_ref::<HtmlInputElement>().map(|i| i.value()).unwrap_or_default();
                let r = read_row_box(self.inner.borrow().net.spec(), c, name, &text);
                if let (Ok(v), Some(s)) =
                    (&r, self.doc.get_element_by_id(&sid).and_then(|b| b.dyn_into::<HtmlInputElement>().ok()))
                {
                    s.set_value(&c.slider.pos_of(*v).to_string());
                    let _ = s.set_attribute("aria-valuetext", &value_text(*v, c.unit_text));
                }
                r
            };
            let res = v.and_then(|v| self.inner.borrow_mut().net.ed.apply(&Edit::Set { path, value: c.si_of(v) }));
            self.net_after_edit_inline(res, &format!("{sid}-number-error"));
            return;
        }
        if live {
            return;
        }
        let key = t.get_attribute("data-key").unwrap_or_default();
        let checked = t.dyn_ref::<HtmlInputElement>().map(|i| i.checked()).unwrap_or(true);
        let edit = {
            let inner = self.inner.borrow();
            field_edit(inner.net.spec(), &hit, &key, |k| self.ed_value(k), checked)
        };
        let Some(edit) = edit else { return };
        let ok = match edit {
            Ok(ed) => {
                let toggled = if let Edit::InService { on, .. } = &ed { Some(*on) } else { None };
                let ok = self.net_apply_edit(ed);
                // A refused switch shows the state that was kept.
                if let (false, Some(on), Some(c)) = (ok, toggled, t.dyn_ref::<HtmlInputElement>()) {
                    c.set_checked(!on);
                }
                ok
            }
            Err(e) => {
                self.net_show_edit_error(&e);
                false
            }
        };
        if ok && (key == "mode" || key == "op.kind") {
            self.net_show_editor();
        }
    }

    /// After a live gain edit: everything but the editor redrawn.
    fn net_after_edit_inline(&self, res: Result<(), EditError>, error_id: &str) {
        match res {
            Ok(()) => {
                self.set_text(error_id, "");
                self.net_recompute(true);
            }
            Err(e) => {
                self.set_text(error_id, &format!("{}. The last good network is kept.", e.message.trim_end_matches('.')))
            }
        }
    }

    fn net_on_editor_action(&self, act: &str) {
        let editing = self.inner.borrow().net.editing.clone();
        match act {
            "close" => {
                self.inner.borrow_mut().net.editing = None;
                self.set_html("net-editor", "");
                self.set_text("net-edit-error", "");
            }
            "remove" => {
                let edit = match editing {
                    Some(DiagramHit::Device(n)) => Edit::RemoveDevice(n),
                    Some(DiagramHit::Line(n)) => Edit::RemoveLine(n),
                    Some(DiagramHit::Bus(n)) => Edit::RemoveBus(n),
                    _ => return,
                };
                if self.net_apply_edit(edit) {
                    self.inner.borrow_mut().net.editing = None;
                    self.set_html("net-editor", "");
                }
            }
            "add-device" | "add-line" | "add-bus" => {
                let what = match act {
                    "add-device" => NewElement::Device,
                    "add-line" => NewElement::Line,
                    _ => NewElement::Bus,
                };
                let edit = add_edit(self.inner.borrow().net.spec(), what, |k| self.ed_value(k));
                match edit {
                    Ok((e, hit)) => {
                        if self.net_apply_edit(e) {
                            self.inner.borrow_mut().net.editing = Some(hit);
                            self.net_show_editor();
                        }
                    }
                    Err(e) => self.net_show_edit_error(&e),
                }
            }
            _ => {}
        }
    }
}
