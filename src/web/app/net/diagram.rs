//! The one-line diagram (`#diagram`) and the editor it opens (`#net-editor`):
//! a click on a device, a line or a bus shows its fields; the add buttons
//! show a form for a new one. Every field is applied through the
//! [`NetworkEditor`](crate::page::network::editor::NetworkEditor): a
//! rejected edit keeps the last good network and its sentence goes next to
//! the field it names.

use super::super::{esc, fmt_num, js_text, App};
use crate::model::mode::Mode;
use crate::model::scenario::OpSpec;
use crate::page::network::catalogue::device_controls;
use crate::page::network::diagram_data::diagram_data;
use crate::page::network::editor::{parse_number, Edit, EditError, Element, NewDevice, NewLine};
use crate::page::network::readouts::top_element;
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

/// A text box with its label, error line and `data-key` (the path suffix
/// a rejection names).
fn field(key: &str, label: &str, value: &str) -> String {
    let id = format!("ed-{}", key.replace('.', "-"));
    format!(
        "<div class=\"ctl\"><label for=\"{id}\">{label}</label><input type=\"text\" class=\"num wide\" id=\"{id}\" \
         data-key=\"{key}\" value=\"{}\" spellcheck=\"false\" autocomplete=\"off\">\
         <p class=\"error\" id=\"{id}-error\" role=\"alert\"></p></div>",
        esc(value)
    )
}

fn select(key: &str, label: &str, opts: &[(String, String)], sel: &str) -> String {
    let id = format!("ed-{}", key.replace('.', "-"));
    let o: String = opts
        .iter()
        .map(|(v, l)| {
            let s = if v == sel { " selected" } else { "" };
            format!("<option value=\"{}\"{s}>{}</option>", esc(v), esc(l))
        })
        .collect();
    format!(
        "<div class=\"ctl choice\"><label for=\"{id}\">{label}</label><select id=\"{id}\" data-key=\"{key}\">{o}</select>\
         <p class=\"error\" id=\"{id}-error\" role=\"alert\"></p></div>"
    )
}

fn modes_opts() -> Vec<(String, String)> {
    Mode::PAPER.iter().map(|(n, _)| (n.to_string(), n.to_string())).collect()
}

/// A name not yet used: `stem1`, `stem2`, ...
fn fresh(stem: &str, taken: &[String]) -> String {
    (1..).map(|k| format!("{stem}{k}")).find(|n| !taken.contains(n)).unwrap_or_else(|| stem.into())
}

impl App {
    pub(in super::super) fn net_draw_diagram(&self) {
        let Some(canvas) = self.net_canvas("diagram") else { return };
        let inner = self.inner.borrow();
        let net = &inner.net;
        let highlight = match (&net.now, net.selected) {
            (Some(Ok(now)), Some(z)) => top_element(&now.lin, z),
            _ => None,
        };
        let spec = net.spec().clone();
        let op = net.ed.operating_point().cloned();
        let (w, h) = (canvas.client_width(), canvas.client_height());
        let key = format!("{}|{:?}|{highlight:?}|{w}x{h}", spec.to_json(), op.as_ref().map(|o| format!("{o:?}")));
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
            Ok(l) => LAYOUT.with(|c| *c.borrow_mut() = Some(l)),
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
        for (id, what) in [("net-add-device", "device"), ("net-add-line", "line"), ("net-add-bus", "bus")] {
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

    /// The editor of the element being edited (or nothing).
    pub(in super::super) fn net_show_editor(&self) {
        let html = {
            let inner = self.inner.borrow();
            let net = &inner.net;
            let spec = net.spec();
            match &net.editing {
                Some(DiagramHit::Device(n)) => match spec.device(n) {
                    Some(d) => {
                        let (kind, second) = match d.op {
                            OpSpec::PQ { q, .. } => ("PQ", fmt_num(q)),
                            OpSpec::PV { v, .. } => ("PV", fmt_num(v)),
                        };
                        let mut h =
                            format!("<h3>Device {} <span class=\"help\">at bus {}</span></h3>", esc(n), esc(&d.bus));
                        // A combination the paper does not name (PLL + V + V from a
                        // file) is shown as itself, not as the first paper mode.
                        let mut opts = modes_opts();
                        if d.mode.name().is_none() {
                            opts.push((d.mode.to_string(), format!("{} (as in the file)", d.mode)));
                        }
                        h += &select("mode", "Mode", &opts, &d.mode.to_string());
                        h += &format!(
                            "<div class=\"ctl\"><label><input type=\"checkbox\" id=\"ed-in-service\" data-key=\"in_service\"{}> in service</label><p class=\"error\" id=\"ed-in-service-error\" role=\"alert\"></p></div>",
                            if d.in_service { " checked" } else { "" }
                        );
                        h += &field("S", "Rating S (VA)", &fmt_num(spec.rating(d)));
                        h += &select(
                            "op.kind",
                            "Operating point",
                            &[("PQ".into(), "P and Q".into()), ("PV".into(), "P and |V|".into())],
                            kind,
                        );
                        h += &field("op.P", "P (pu of its rating)", &fmt_num(d.op.p()));
                        h += &field(
                            if kind == "PQ" { "op.Q" } else { "op.V" },
                            if kind == "PQ" { "Q (pu)" } else { "|V| (pu)" },
                            &second,
                        );
                        h += "<h3>Gains and filter</h3>";
                        for c in device_controls() {
                            let (id, key) = (c.id, c.path);
                            if key.starts_with("op.") {
                                continue;
                            }
                            let ns = c.num();
                            if !ns.group.applies_to(d.mode) {
                                continue;
                            }
                            let v = c.shown_of(spec.get_param(&format!("devices.{n}.{key}")).unwrap_or(f64::NAN));
                            let (min, max, step) = ns.slider.attrs();
                            let unit = if ns.unit_text.is_empty() { String::new() } else { format!(" ({})", ns.unit) };
                            let sid = format!("ed-g-{id}");
                            h += &format!(
                                "<div class=\"ctl\"><label for=\"{sid}-number\">{label}{unit}</label>\
                                 <div class=\"slider-row\"><input type=\"range\" id=\"{sid}\" data-gain=\"{id}\" min=\"{min}\" max=\"{max}\" step=\"{step}\" value=\"{pos}\">\
                                 <input type=\"text\" class=\"num\" id=\"{sid}-number\" data-gain=\"{id}\" data-key=\"{key}\" value=\"{val}\" spellcheck=\"false\" autocomplete=\"off\"></div>\
                                 <p class=\"error\" id=\"{sid}-number-error\" role=\"alert\"></p></div>",
                                label = ns.label,
                                pos = ns.slider.pos_of(v),
                                val = fmt_num(v),
                            );
                        }
                        h += "<div class=\"buttons\"><button type=\"button\" data-act=\"remove\">Remove this device</button>\
                              <button type=\"button\" data-act=\"close\">Close</button></div>";
                        h
                    }
                    None => String::new(),
                },
                Some(DiagramHit::Line(n)) => match spec.line(n) {
                    Some(l) => {
                        let mut h = format!(
                            "<h3>Line {} <span class=\"help\">{} &ndash; {}</span></h3>",
                            esc(n),
                            esc(&l.from),
                            esc(&l.to)
                        );
                        h += &format!(
                            "<div class=\"ctl\"><label><input type=\"checkbox\" id=\"ed-in-service\" data-key=\"in_service\"{}> in service</label><p class=\"error\" id=\"ed-in-service-error\" role=\"alert\"></p></div>",
                            if l.in_service { " checked" } else { "" }
                        );
                        h += &field(
                            "Zg",
                            "Reactance X<sub>g</sub> (pu)",
                            &fmt_num(spec.get_param(&format!("lines.{n}.Zg")).unwrap_or(f64::NAN)),
                        );
                        h += &field(
                            "Rg",
                            "Resistance R<sub>g</sub> (&Omega;)",
                            &fmt_num(spec.get_param(&format!("lines.{n}.Rg")).unwrap_or(f64::NAN)),
                        );
                        h += "<div class=\"buttons\"><button type=\"button\" data-act=\"remove\">Remove this line</button>\
                              <button type=\"button\" data-act=\"close\">Close</button></div>";
                        h
                    }
                    None => String::new(),
                },
                Some(DiagramHit::Bus(n)) => {
                    let b = spec.buses.iter().find(|b| b.name == *n);
                    let mut h = format!("<h3>Bus {}</h3>", esc(n));
                    h += &field("C", "Shunt C (F)", &b.map(|b| fmt_num(b.c)).unwrap_or_else(|| "0".into()));
                    h += &field("G", "Shunt G (S)", &b.map(|b| fmt_num(b.g)).unwrap_or_else(|| "0".into()));
                    if b.is_some() {
                        h += "<div class=\"buttons\"><button type=\"button\" data-act=\"remove\">Remove this bus</button>";
                    } else {
                        h += "<div class=\"buttons\">";
                    }
                    h += "<button type=\"button\" data-act=\"close\">Close</button></div>";
                    h
                }
                _ => String::new(),
            }
        };
        self.set_html("net-editor", &html);
        if let Some(e) = self.doc.get_element_by_id("net-editor") {
            let _ = e.set_attribute("data-form", if html.is_empty() { "" } else { "edit" });
        }
        self.set_text("net-edit-error", "");
    }

    /// The form for a new device, line or bus.
    fn net_show_add_form(&self, what: &str) {
        let html = {
            let inner = self.inner.borrow();
            let spec = inner.net.spec();
            let buses: Vec<(String, String)> =
                std::iter::once((spec.grid.bus.clone(), format!("{} (infinite bus)", spec.grid.bus)))
                    .chain(spec.devices.iter().map(|d| (d.bus.clone(), d.bus.clone())))
                    .chain(spec.buses.iter().map(|b| (b.name.clone(), b.name.clone())))
                    .fold(Vec::new(), |mut v: Vec<(String, String)>, b| {
                        if !v.iter().any(|x| x.0 == b.0) {
                            v.push(b);
                        }
                        v
                    });
            let names: Vec<String> = spec.devices.iter().map(|d| d.name.clone()).collect();
            let lines: Vec<String> = spec.lines.iter().map(|l| l.name.clone()).collect();
            let mut bus_names: Vec<String> = buses.iter().map(|b| b.0.clone()).collect();
            bus_names.push(spec.grid.bus.clone());
            let to = buses.last().map(|b| b.0.clone()).unwrap_or_default();
            match what {
                "device" => {
                    let mut h = "<h3>New device</h3>".to_string();
                    h += &field("name", "Name", &fresh("inv", &names));
                    h += &select("mode", "Mode", &modes_opts(), "GFM");
                    h += &field("bus", "At bus (a new name makes a new bus)", &fresh("B", &bus_names));
                    h += &select("connect", "connected to", &buses, &to);
                    h += &field("Zg", "through a line of X<sub>g</sub> (pu)", "0.05");
                    h += &field("Rg", "and R<sub>g</sub> (&Omega;)", "0.05");
                    h += &field("S", "Rating S (VA)", "1000");
                    h += &field("op.P", "P (pu of its rating)", "0");
                    h += &field("op.Q", "Q (pu)", "0");
                    let presets: Vec<(String, String)> = ["paper-demo", "paper-literal", "hyb-pll-fig2"]
                        .iter()
                        .map(|p| (p.to_string(), p.to_string()))
                        .collect();
                    h += &select("preset", "Gains and filter from preset", &presets, "paper-demo");
                    h += "<div class=\"buttons\"><button type=\"button\" data-act=\"add-device\" id=\"ed-add\">Add the device</button>\
                          <button type=\"button\" data-act=\"close\">Cancel</button></div>";
                    h
                }
                "line" => {
                    let mut h = "<h3>New line</h3>".to_string();
                    h += &field("name", "Name", &fresh("L", &lines));
                    h += &field("from", "From bus", buses.get(1).map(|b| b.0.as_str()).unwrap_or(""));
                    h += &field("to", "To bus", &spec.grid.bus);
                    h += &field("Zg", "Reactance X<sub>g</sub> (pu)", "0.1");
                    h += &field("Rg", "Resistance R<sub>g</sub> (&Omega;)", "0.1");
                    h += "<div class=\"buttons\"><button type=\"button\" data-act=\"add-line\" id=\"ed-add\">Add the line</button>\
                          <button type=\"button\" data-act=\"close\">Cancel</button></div>";
                    h
                }
                _ => {
                    let mut h = "<h3>New floating bus</h3>".to_string();
                    h += &field("name", "Name", &fresh("B", &bus_names));
                    h += &field("C", "Shunt C (F)", "1e-5");
                    h += &field("G", "Shunt G (S)", "0");
                    h += &select("connect", "connected to", &buses, &spec.grid.bus);
                    h += &field("Zg", "through a line of X<sub>g</sub> (pu)", "0.5");
                    h += &field("Rg", "and R<sub>g</sub> (&Omega;)", "0.33");
                    h += "<div class=\"buttons\"><button type=\"button\" data-act=\"add-bus\" id=\"ed-add\">Add the bus</button>\
                          <button type=\"button\" data-act=\"close\">Cancel</button></div>";
                    h
                }
            }
        };
        self.inner.borrow_mut().net.editing = None;
        self.set_html("net-editor", &html);
        if let Some(e) = self.doc.get_element_by_id("net-editor") {
            let _ = e.set_attribute("data-form", what);
        }
        self.set_text("net-edit-error", "");
    }

    /// The text of editor field `key`.
    fn ed_value(&self, key: &str) -> String {
        let id = format!("ed-{}", key.replace('.', "-"));
        match self.doc.get_element_by_id(&id) {
            Some(e) => match e.dyn_ref::<HtmlInputElement>() {
                Some(i) => i.value(),
                None => e.dyn_ref::<HtmlSelectElement>().map(|s| s.value()).unwrap_or_default(),
            },
            None => String::new(),
        }
    }

    fn ed_number(&self, key: &str, field: &str) -> Result<f64, EditError> {
        parse_number(&self.ed_value(key), field)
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
                {
                    let mut inner = self.inner.borrow_mut();
                    let net = &mut inner.net;
                    if net.spec().get_param(&net.path).is_err() {
                        let p = net.preset.clone();
                        net.adopt_preset_settings(&p);
                    }
                    if !net.spec().devices.iter().any(|d| d.bus == net.bus && d.in_service) {
                        net.bus =
                            net.spec().devices.iter().find(|d| d.in_service).map(|d| d.bus.clone()).unwrap_or_default();
                    }
                    if !net.preset.ends_with("(edited)") && net.preset != "custom" {
                        net.preset = format!("{} (edited)", net.preset);
                    }
                }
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
        let mut best: Option<(usize, String)> = None;
        if let Ok(list) = self.doc.query_selector_all("#net-editor [data-key]") {
            for i in 0..list.length() {
                let Some(n) = list.item(i).and_then(|n| n.dyn_into::<web_sys::Element>().ok()) else { continue };
                let key = n.get_attribute("data-key").unwrap_or_default();
                if (e.field == key || e.field.ends_with(&format!(".{key}")))
                    && best.as_ref().is_none_or(|b| key.len() > b.0)
                {
                    best = Some((key.len(), n.id()));
                }
            }
        }
        let msg = format!("{}. The last good network is kept.", e.message.trim_end_matches('.'));
        match best {
            Some((_, id)) => self.set_text(&format!("{id}-error"), &msg),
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
            let Some(c) = device_controls().find(|c| c.id == g) else { return };
            let (key, ns) = (c.path, c.num());
            let DiagramHit::Device(n) = &hit else { return };
            let path = format!("devices.{n}.{key}");
            let sid = format!("ed-g-{g}");
            let v = if t.id() == sid {
                // The slider: its position to a value, shown in the box.
                let pos: f64 =
                    t.dyn_ref::<HtmlInputElement>().map(|i| i.value()).unwrap_or_default().parse().unwrap_or(0.0);
                let v = match ns.slider {
                    crate::page::catalogue::Slider::Lin { .. } => pos,
                    s => s.value_at(pos),
                };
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
                let r = parse_number(&t.dyn_ref::<HtmlInputElement>().map(|i| i.value()).unwrap_or_default(), &path);
                if let (Ok(v), Some(s)) =
                    (&r, self.doc.get_element_by_id(&sid).and_then(|b| b.dyn_into::<HtmlInputElement>().ok()))
                {
                    s.set_value(&ns.slider.pos_of(*v).to_string());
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
        let (group, name) = match &hit {
            DiagramHit::Device(n) => ("devices", n.clone()),
            DiagramHit::Line(n) => ("lines", n.clone()),
            DiagramHit::Bus(n) => ("buses", n.clone()),
            DiagramHit::Grid => return,
        };
        let edit = match key.as_str() {
            "in_service" => {
                let on = t.dyn_ref::<HtmlInputElement>().map(|i| i.checked()).unwrap_or(true);
                let element = match group {
                    "devices" => Element::Device,
                    "lines" => Element::Line,
                    _ => Element::Bus,
                };
                Ok(Edit::InService { element, name: name.clone(), on })
            }
            "mode" => match Mode::from_name(&self.ed_value("mode")) {
                Some(m) => Ok(Edit::SetMode { device: name.clone(), mode: m }),
                None => return,
            },
            "op.kind" | "op.P" | "op.Q" | "op.V" => {
                let p = self.ed_number("op.P", &format!("devices.{name}.op.P"));
                let kind = self.ed_value("op.kind");
                let cur = self.inner.borrow().net.spec().device(&name).map(|d| d.op);
                let second_key = if key == "op.kind" {
                    None
                } else if self.doc.get_element_by_id("ed-op-Q").is_some() {
                    Some("op.Q")
                } else {
                    Some("op.V")
                };
                p.and_then(|p| {
                    let op = match (kind.as_str(), second_key, cur) {
                        ("PV", None, _) => OpSpec::PV { p, v: 1.0 },
                        ("PQ", None, _) => OpSpec::PQ { p, q: 0.0 },
                        (_, Some("op.V"), _) => {
                            OpSpec::PV { p, v: self.ed_number("op.V", &format!("devices.{name}.op.V"))? }
                        }
                        _ => OpSpec::PQ { p, q: self.ed_number("op.Q", &format!("devices.{name}.op.Q"))? },
                    };
                    Ok(Edit::SetOp { device: name.clone(), op })
                })
            }
            "" => return,
            k => Ok(Edit::SetText { path: format!("{group}.{name}.{k}"), text: self.ed_value(k) }),
        };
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
                let name = self.ed_value("name").trim().to_string();
                let edit = (|| -> Result<Edit, EditError> {
                    Ok(match act {
                        "add-device" => {
                            let bus = self.ed_value("bus").trim().to_string();
                            let connect_to = self.ed_value("connect");
                            // The select offers the paper's modes only.
                            let mode = Mode::from_name(&self.ed_value("mode")).unwrap_or(Mode::GFM);
                            let exists = {
                                let inner = self.inner.borrow();
                                let s = inner.net.spec();
                                s.buses.iter().any(|b| b.name == bus)
                                    || s.devices.iter().any(|d| d.bus == bus)
                                    || s.grid.bus == bus
                            };
                            let connect = if exists {
                                None
                            } else {
                                let taken: Vec<String> =
                                    self.inner.borrow().net.spec().lines.iter().map(|l| l.name.clone()).collect();
                                Some(NewLine {
                                    name: fresh(&format!("L{bus}_"), &taken),
                                    from: bus.clone(),
                                    to: connect_to,
                                    zg: self.ed_number("Zg", &format!("devices.{name}.bus"))?,
                                    rg: self.ed_number("Rg", &format!("devices.{name}.bus"))?,
                                })
                            };
                            Edit::AddDevice(NewDevice {
                                name: name.clone(),
                                bus,
                                mode,
                                s: self.ed_number("S", &format!("devices.{name}.S"))?,
                                s_ref: None,
                                op: OpSpec::PQ {
                                    p: self.ed_number("op.P", &format!("devices.{name}.op.P"))?,
                                    q: self.ed_number("op.Q", &format!("devices.{name}.op.Q"))?,
                                },
                                preset: self.ed_value("preset"),
                                connect,
                            })
                        }
                        "add-line" => Edit::AddLine(NewLine {
                            name: name.clone(),
                            from: self.ed_value("from").trim().to_string(),
                            to: self.ed_value("to").trim().to_string(),
                            zg: self.ed_number("Zg", &format!("lines.{name}.Zg"))?,
                            rg: self.ed_number("Rg", &format!("lines.{name}.Rg"))?,
                        }),
                        _ => {
                            let taken: Vec<String> =
                                self.inner.borrow().net.spec().lines.iter().map(|l| l.name.clone()).collect();
                            Edit::AddBus {
                                name: name.clone(),
                                c: self.ed_number("C", &format!("buses.{name}.C"))?,
                                g: self.ed_number("G", &format!("buses.{name}.G"))?,
                                connect: Some(NewLine {
                                    name: fresh(&format!("L{name}_"), &taken),
                                    from: name.clone(),
                                    to: self.ed_value("connect"),
                                    zg: self.ed_number("Zg", &format!("buses.{name}.Zg"))?,
                                    rg: self.ed_number("Rg", &format!("buses.{name}.Rg"))?,
                                }),
                            }
                        }
                    })
                })();
                match edit {
                    Ok(e) => {
                        let hit = match &e {
                            Edit::AddDevice(d) => DiagramHit::Device(d.name.clone()),
                            Edit::AddLine(l) => DiagramHit::Line(l.name.clone()),
                            _ => DiagramHit::Bus(name.clone()),
                        };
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
