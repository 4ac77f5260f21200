//! The network view's controls: filling its selects and boxes from the
//! state, wiring their handlers, reading what is typed (every bad value a
//! sentence next to its control, the last good network kept), picking poles,
//! and the network file's export and import.

use super::super::{fmt_num, App};
use crate::page::network::a11y::locus_value_text;
use crate::page::network::editor::Edit;
use crate::page::network::view_controls::{net_controls, parse_value, slider_value, value_slider};
use crate::page::selection::{next_in_direction, pole_map_label, Direction};
use crate::plot::diagram::DiagramHit;
use crate::web::dom::{by_id, download_text, el, on, on_event};
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, HtmlInputElement, HtmlSelectElement};

impl App {
    /// Fills every control of the view from its state.
    pub(in super::super) fn net_refresh_controls(&self) {
        let c = net_controls(&self.inner.borrow().net);
        // What a SimplusGT import added (cleared by a preset).
        let notes = self.inner.borrow().net.import_notes.join(" ");
        self.set_text("net-import-note", &notes);
        for (id, html, value) in [
            ("net-preset", &c.presets_html, &c.preset),
            ("locus-param", &c.paths_html, &c.path),
            ("net-trip", &c.trips_html, &String::new()),
            ("net-bus", &c.buses_html, &c.bus),
        ] {
            if let Some(s) = self.select(id) {
                s.set_inner_html(html);
                if id != "net-trip" {
                    s.set_value(value);
                }
            }
        }
        self.set_text("net-preset-text", &c.preset_text);
        // The label table names the parameter; the boxes show its unit.
        self.set_text("net-locus-name", &c.label.text());
        self.set_text("net-value-label", &c.label.title());
        self.net_refresh_value(c.value, c.range);
        let (from, to) = (fmt_num(c.label.shown_of(c.range.0)), fmt_num(c.label.shown_of(c.range.1)));
        for (id, v) in [("net-from", from), ("net-to", to), ("net-step-to", c.step_to_shown)] {
            if let Some(i) = self.input(id) {
                i.set_value(&v);
            }
        }
        for (id, v) in [("net-step-kind", c.step_kind), ("net-entry", &c.entry), ("net-signal", &c.signal)] {
            if let Some(s) = self.select(id) {
                s.set_value(v);
            }
        }
        self.net_show_step_rows(c.step_kind == "trip");
        for id in ["net-value-error", "net-range-error", "net-step-to-error", "net-edit-error"] {
            self.set_text(id, "");
        }
    }

    /// The step's value box or its line select.
    fn net_show_step_rows(&self, trip: bool) {
        for (id, hide) in [("row-net-step-to", trip), ("row-net-trip", !trip)] {
            if let Some(e) = self.doc.get_element_by_id(id) {
                let _ = e.toggle_attribute_with_force("hidden", hide);
            }
        }
    }

    /// The value slider and box at `value` over `range`.
    fn net_refresh_value(&self, value: f64, range: (f64, f64)) {
        let sl = value_slider(range);
        let (min, max, step) = sl.attrs();
        if let Some(i) = self.input("net-value") {
            let _ = i.set_attribute("min", &min.to_string());
            let _ = i.set_attribute("max", &max.to_string());
            let _ = i.set_attribute("step", &step.to_string());
            i.set_value(&sl.pos_of(value).to_string());
        }
        if let Some(i) = self.input("net-value-number") {
            i.set_value(&fmt_num(self.inner.borrow().net.label().shown_of(value)));
        }
        self.net_value_text(value);
    }

    /// What a screen reader says for the value slider: the value with its unit.
    fn net_value_text(&self, value: f64) {
        let text = locus_value_text(&self.inner.borrow().net, value);
        if let Some(i) = self.input("net-value") {
            let _ = i.set_attribute("aria-valuetext", &text);
        }
    }

    /// Attaches the view's handlers.
    pub(in super::super) fn net_wire(app: &Rc<App>, doc: &Document) -> Result<(), JsValue> {
        let a = app.clone();
        on(by_id::<HtmlSelectElement>(doc, "view")?.as_ref(), "change", move || {
            let v = a.select("view").map(|s| s.value()).unwrap_or_default();
            a.set_view(&v);
        })?;
        let a = app.clone();
        on(by_id::<HtmlSelectElement>(doc, "net-preset")?.as_ref(), "change", move || {
            let v = a.select("net-preset").map(|s| s.value()).unwrap_or_default();
            a.net_load_preset(&v);
        })?;
        let a = app.clone();
        on(by_id::<HtmlSelectElement>(doc, "locus-param")?.as_ref(), "change", move || {
            let v = a.select("locus-param").map(|s| s.value()).unwrap_or_default();
            a.net_set_path(&v);
        })?;
        let a = app.clone();
        on(by_id::<HtmlInputElement>(doc, "net-value")?.as_ref(), "input", move || a.net_on_slider())?;
        let a = app.clone();
        on(by_id::<HtmlInputElement>(doc, "net-value-number")?.as_ref(), "input", move || a.net_on_value_box())?;
        for id in ["net-from", "net-to"] {
            let a = app.clone();
            on(by_id::<HtmlInputElement>(doc, id)?.as_ref(), "change", move || a.net_on_range())?;
        }
        let a = app.clone();
        on(by_id::<HtmlSelectElement>(doc, "net-step-kind")?.as_ref(), "change", move || a.net_on_step())?;
        let a = app.clone();
        on(by_id::<HtmlInputElement>(doc, "net-step-to")?.as_ref(), "change", move || a.net_on_step())?;
        let a = app.clone();
        on(by_id::<HtmlSelectElement>(doc, "net-trip")?.as_ref(), "change", move || a.net_on_step())?;
        let a = app.clone();
        on(by_id::<HtmlSelectElement>(doc, "net-bus")?.as_ref(), "change", move || {
            let v = a.select("net-bus").map(|s| s.value()).unwrap_or_default();
            a.inner.borrow_mut().net.bus = v;
            a.net_recompute(false);
        })?;
        let a = app.clone();
        on(by_id::<HtmlSelectElement>(doc, "net-entry")?.as_ref(), "change", move || {
            let v = a.select("net-entry").map(|s| s.value()).unwrap_or_default();
            a.inner.borrow_mut().net.entry = v;
            a.net_draw_bode();
        })?;
        let a = app.clone();
        on(by_id::<HtmlSelectElement>(doc, "net-signal")?.as_ref(), "change", move || {
            let v = a.select("net-signal").map(|s| s.value()).unwrap_or_default();
            a.inner.borrow_mut().net.signal = v;
            a.net_draw_td();
            a.write_url();
        })?;
        let pole: web_sys::HtmlCanvasElement = by_id(doc, "net-pole-map")?;
        let a = app.clone();
        on_event(&pole, "pointermove", move |e| a.net_on_pointer(e, false))?;
        let a = app.clone();
        on_event(&pole, "pointerdown", move |e| a.net_on_pointer(e, true))?;
        let a = app.clone();
        on_event(&pole, "keydown", move |e| a.net_on_pole_key(e))?;
        let a = app.clone();
        on(el(doc, "net-export-json")?.as_ref(), "click", move || a.net_export_json())?;
        let a = app.clone();
        on(by_id::<HtmlInputElement>(doc, "net-import-file")?.as_ref(), "change", move || a.net_on_import())?;
        for id in [
            "csv-net-pole",
            "png-net-pole",
            "csv-net-pf",
            "png-net-pf",
            "csv-net-bode",
            "png-net-bode",
            "csv-net-td",
            "png-net-td",
            "png-diagram",
        ] {
            let a = app.clone();
            on(el(doc, id)?.as_ref(), "click", move || a.net_export(id))?;
        }
        Self::net_wire_editor(app, doc)?;
        Self::net_map_wire(app, doc)?;
        Ok(())
    }

    /// Loads a network preset.
    pub(in super::super) fn net_load_preset(&self, name: &str) {
        let res = self.inner.borrow_mut().net.load_preset(name);
        self.net_after_control(res, "net-edit-error");
    }

    /// Puts another parameter on the slider, with a range around its value.
    fn net_set_path(&self, path: &str) {
        let res = self.inner.borrow_mut().net.set_path(path);
        self.net_after_control(res, "net-value-error");
    }

    /// After a control changed the view: every control and plot follows,
    /// or the sentence goes to `error_id`.
    fn net_after_control(&self, res: Result<(), String>, error_id: &str) {
        match res {
            Ok(()) => {
                self.net_refresh_controls();
                self.net_recompute(true);
            }
            Err(e) => self.set_text(error_id, &e),
        }
    }

    fn net_on_slider(&self) {
        let Some(sl) = self.input("net-value") else { return };
        let pos: f64 = sl.value().parse().unwrap_or(0.0);
        let v = slider_value(self.inner.borrow().net.range, pos);
        if let Some(n) = self.input("net-value-number") {
            n.set_value(&fmt_num(self.inner.borrow().net.label().shown_of(v)));
        }
        self.net_apply_value(v);
    }

    fn net_on_value_box(&self) {
        let Some(n) = self.input("net-value-number") else { return };
        let label = self.inner.borrow().net.label();
        match parse_value(&n.value(), &label.text()).map(|shown| label.si_of(shown)) {
            Ok(v) => {
                if let Some(sl) = self.input("net-value") {
                    let range = self.inner.borrow().net.range;
                    sl.set_value(&value_slider(range).pos_of(v).to_string());
                }
                self.net_apply_value(v);
            }
            Err(msg) => self.set_text("net-value-error", &msg),
        }
    }

    /// Sets the locus parameter to `v` if the network takes it; otherwise
    /// says why next to the box and keeps the last good network.
    fn net_apply_value(&self, v: f64) {
        let res = {
            let mut inner = self.inner.borrow_mut();
            let net = &mut inner.net;
            let path = net.path.clone();
            net.ed.apply(&Edit::Set { path, value: v })
        };
        match res {
            Ok(()) => {
                self.set_text("net-value-error", "");
                self.net_value_text(v);
                self.net_recompute(false);
            }
            Err(e) => self.set_text("net-value-error", &format!("{}; the last good value is kept.", e.message)),
        }
    }

    fn net_on_range(&self) {
        let text = |id: &str| self.input(id).map(|i| i.value()).unwrap_or_default();
        let res = self.inner.borrow_mut().net.set_range(&text("net-from"), &text("net-to"));
        match res {
            Ok(()) => {
                self.set_text("net-range-error", "");
                let (v, r) = {
                    let inner = self.inner.borrow();
                    (inner.net.value(), inner.net.range)
                };
                self.net_refresh_value(v, r);
                self.net_recompute(true);
            }
            Err(msg) => self.set_text("net-range-error", &msg),
        }
    }

    fn net_on_step(&self) {
        let value = |id: &str| self.select(id).map(|s| s.value()).unwrap_or_default();
        let (kind, line) = (value("net-step-kind"), value("net-trip"));
        let to = self.input("net-step-to").map(|i| i.value()).unwrap_or_default();
        let res = self.inner.borrow_mut().net.set_step(&kind, &line, &to);
        match res {
            Ok(()) => {
                self.set_text("net-step-to-error", "");
                self.net_show_step_rows(kind == "trip");
                self.net_schedule_deferred();
            }
            Err(msg) => self.set_text("net-step-to-error", &msg),
        }
    }

    /// A press picks the nearest pole; hovering reads the pole under it.
    fn net_on_pointer(&self, e: web_sys::Event, press: bool) {
        let Some(me) = e.dyn_ref::<web_sys::MouseEvent>() else { return };
        let Some(canvas) = self.canvas("net-pole-map") else { return };
        let dpr = canvas.width() as f64 / canvas.client_width().max(1) as f64;
        let (x, y) = (me.offset_x() as f64 * dpr, me.offset_y() as f64 * dpr);
        let reach = if press { 36.0 } else { 14.0 } * dpr;
        let pick = {
            let inner = self.inner.borrow();
            let net = &inner.net;
            let (Some(frame), Some(Ok(now))) = (net.frame, &net.now) else { return };
            now.eigs
                .iter()
                .map(|z| {
                    let (px, py) = frame.to_px(z.re, z.im);
                    (((px - x).powi(2) + (py - y).powi(2)).sqrt(), *z)
                })
                .filter(|(d, _)| *d <= reach)
                .min_by(|a, b| a.0.total_cmp(&b.0))
                .map(|p| p.1)
        };
        if let Some(z) = pick {
            let changed = self.inner.borrow().net.selected != Some(z);
            if changed {
                self.inner.borrow_mut().net.selected = Some(z);
                self.net_draw_pole_map();
                self.net_draw_pole_info();
                self.net_draw_diagram();
                if press {
                    self.net_request_sens();
                }
            }
        }
    }

    fn net_export_json(&self) {
        let json = self.inner.borrow().net.spec_with_step().to_json();
        let name = format!("{}.json", self.inner.borrow().net.preset);
        if download_text(&self.doc, &name, "application/json", &json).is_err() {
            self.set_text("net-import-error", "The file could not be saved.");
        }
    }

    fn net_on_import(&self) {
        let Some(input) = self.input("net-import-file") else { return };
        let read = crate::web::dom::read_chosen_file(&input, |name, text| {
            if let Some(app) = App::global() {
                app.net_import_text(&name, &text);
            }
        });
        if let Err(msg) = read {
            self.set_text("net-import-error", &msg);
        }
    }

    /// Loads a network file (or a single-device file as its one-device
    /// network), or says what is wrong with it.
    pub fn net_import_text(&self, name: &str, text: &str) {
        let res = self.inner.borrow_mut().net.load_file(name, text);
        if res.is_ok() {
            self.set_text("net-import-error", "");
        }
        self.net_after_control(res, "net-import-error");
    }

    /// An arrow key on the focused network pole map: the next pole that
    /// way is selected ([`next_in_direction`]), as a press selects it.
    fn net_on_pole_key(&self, e: web_sys::Event) {
        let Some(dir) = super::super::events::event_key(&e).as_deref().and_then(Direction::from_key) else { return };
        e.prevent_default();
        e.stop_propagation();
        let pick = {
            let inner = self.inner.borrow();
            let net = &inner.net;
            let (Some(frame), Some(Ok(now))) = (net.frame, &net.now) else { return };
            let px = super::super::events::drawn_at(&frame, &now.eigs);
            match net.selected.and_then(|s| now.eigs.iter().position(|z| *z == s)) {
                Some(from) => next_in_direction(&px, from, dir).map(|k| now.eigs[k]),
                None => now.eigs.iter().zip(&px).find(|(_, p)| p.0.is_finite()).map(|(z, _)| *z),
            }
        };
        let Some(z) = pick else { return };
        self.inner.borrow_mut().net.selected = Some(z);
        self.net_draw_pole_map();
        self.net_draw_pole_info();
        self.net_draw_diagram();
        self.net_pole_label();
        self.net_request_sens();
    }

    /// The network pole map's accessible name with the selected pole (and
    /// the device that leads it, as the diagram highlights it).
    pub(in super::super) fn net_pole_label(&self) {
        let label = {
            let inner = self.inner.borrow();
            let who = match &inner.net.drawn.highlight {
                Some(DiagramHit::Device(n)) => n.clone(),
                _ => "network".to_string(),
            };
            pole_map_label(&who, inner.net.selected)
        };
        if let Some(c) = self.canvas("net-pole-map") {
            let _ = c.set_attribute("aria-label", &label);
        }
    }
}
