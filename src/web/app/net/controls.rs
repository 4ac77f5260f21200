//! The network view's controls: filling its selects and boxes from the
//! state, wiring their handlers, reading what is typed (every bad value a
//! sentence next to its control, the last good network kept), picking poles,
//! and the network file's export and import.

use super::super::{fmt_num, App};
use super::NetStep;
use crate::model::network::presets::NETWORK_PRESETS;
use crate::model::network::NetworkSpec;
use crate::page::catalogue::{round_sig, Slider};
use crate::page::input::{read_number, BadNumber, Decimal};
use crate::page::network::catalogue::{known_from_catalogue, locus_params};
use crate::page::network::editor::{Edit, NetworkEditor};
use crate::page::network::view::locus_range;
use crate::web::dom::{by_id, download_text, el, on, on_event};
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, HtmlInputElement, HtmlSelectElement};

/// Options of a select: `(value, label)`.
fn options_html(opts: &[(String, String)], selected: &str) -> String {
    opts.iter()
        .map(|(v, l)| {
            let sel = if v == selected { " selected" } else { "" };
            format!("<option value=\"{}\"{sel}>{}</option>", super::super::esc(v), super::super::esc(l))
        })
        .collect()
}

/// A finite number from a box, or a sentence naming `what`.
pub fn parse_value(text: &str, what: &str) -> Result<f64, String> {
    let t = text.trim();
    match read_number(t, Decimal::PointOrComma) {
        Ok(v) => Ok(v),
        Err(BadNumber::Empty) => Err(format!("Enter a value for {what}.")),
        Err(BadNumber::Ambiguous) => Err(BadNumber::ambiguous_sentence(t)),
        Err(BadNumber::NotFinite) => {
            Err(format!("\u{201c}{t}\u{201d} is not a finite number; enter {what} as a number."))
        }
        Err(BadNumber::NotANumber) => {
            Err(format!("\u{201c}{t}\u{201d} is not a number; enter {what} as a number, for example 0.5."))
        }
    }
}

/// How the value slider maps to the locus range: logarithmic when the range
/// is positive and spans a decade or more.
pub fn value_slider(range: (f64, f64)) -> Slider {
    let (lo, hi) = (range.0.min(range.1), range.0.max(range.1));
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Slider::Lin { min: 0.0, max: 1.0, step: 0.001 };
    }
    if lo > 0.0 && hi / lo >= 10.0 {
        Slider::Log { min: lo, max: hi, zero: false }
    } else {
        Slider::Lin { min: lo, max: hi, step: ((hi - lo) / 1000.0).max(f64::MIN_POSITIVE) }
    }
}

impl App {
    fn net_select(&self, id: &str) -> Option<HtmlSelectElement> {
        self.doc.get_element_by_id(id).and_then(|e| e.dyn_into().ok())
    }

    /// Fills every control of the view from its state.
    pub(in super::super) fn net_refresh_controls(&self) {
        let inner = self.inner.borrow();
        let net = &inner.net;
        if let Some(s) = self.net_select("net-preset") {
            let mut opts: Vec<(String, String)> =
                NETWORK_PRESETS.iter().map(|p| (p.name.to_string(), p.name.to_string())).collect();
            opts.push(("empty".into(), "empty: build your own".into()));
            if !opts.iter().any(|p| p.0 == net.preset) {
                opts.push((net.preset.clone(), net.preset.clone()));
            }
            s.set_inner_html(&options_html(&opts, &net.preset));
            s.set_value(&net.preset);
        }
        let text = NETWORK_PRESETS
            .iter()
            .find(|p| p.name == net.preset)
            .map(|p| p.description.to_string())
            .unwrap_or_else(|| {
                if net.preset == "empty" {
                    "The infinite bus alone: add devices, lines and buses with the buttons below, then click them in the diagram to edit them.".into()
                } else {
                    "Your own network (edited or imported).".into()
                }
            });
        let paths: Vec<(String, String)> =
            locus_params(net.spec(), &known_from_catalogue).into_iter().map(|p| (p.path.clone(), p.title())).collect();
        let lines: Vec<(String, String)> =
            net.spec().lines.iter().filter(|l| l.in_service).map(|l| (l.name.clone(), l.name.clone())).collect();
        let buses: Vec<(String, String)> = net
            .spec()
            .devices
            .iter()
            .filter(|d| d.in_service)
            .map(|d| (d.bus.clone(), format!("{} ({})", d.bus, d.name)))
            .chain(
                net.spec()
                    .buses
                    .iter()
                    .filter(|b| b.c > 0.0)
                    .map(|b| (b.name.clone(), format!("{} (floating)", b.name))),
            )
            .collect();
        let (path, range, value, step, bus, entry, signal) = (
            net.path.clone(),
            net.range,
            net.value(),
            net.step.clone(),
            net.bus.clone(),
            net.entry.clone(),
            net.signal.clone(),
        );
        drop(inner);
        self.set_text("net-preset-text", &text);
        if let Some(s) = self.net_select("locus-param") {
            s.set_inner_html(&options_html(&paths, &path));
            s.set_value(&path);
        }
        self.set_text("net-locus-name", &path);
        self.set_text("net-value-label", &path);
        self.net_refresh_value(value, range);
        for (id, v) in [("net-from", range.0), ("net-to", range.1)] {
            if let Some(i) = self.input(id) {
                i.set_value(&fmt_num(v));
            }
        }
        if let Some(s) = self.net_select("net-trip") {
            let sel = if let NetStep::Trip(l) = &step { l.clone() } else { String::new() };
            s.set_inner_html(&options_html(&lines, &sel));
        }
        let (kind, to) = match &step {
            NetStep::Param(to) => ("param", fmt_num(*to)),
            NetStep::Trip(_) => ("trip", String::new()),
        };
        if let Some(s) = self.net_select("net-step-kind") {
            s.set_value(kind);
        }
        if let Some(i) = self.input("net-step-to") {
            i.set_value(&to);
        }
        for (id, hide) in [("row-net-step-to", kind != "param"), ("row-net-trip", kind != "trip")] {
            if let Some(e) = self.doc.get_element_by_id(id) {
                let _ = e.toggle_attribute_with_force("hidden", hide);
            }
        }
        if let Some(s) = self.net_select("net-bus") {
            s.set_inner_html(&options_html(&buses, &bus));
            s.set_value(&bus);
        }
        if let Some(s) = self.net_select("net-entry") {
            s.set_value(&entry);
        }
        if let Some(s) = self.net_select("net-signal") {
            s.set_value(&signal);
        }
        for id in ["net-value-error", "net-range-error", "net-step-to-error", "net-edit-error"] {
            self.set_text(id, "");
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
            i.set_value(&fmt_num(value));
        }
    }

    /// Attaches the view's handlers.
    pub(in super::super) fn net_wire(app: &Rc<App>, doc: &Document) -> Result<(), JsValue> {
        let a = app.clone();
        on(by_id::<HtmlSelectElement>(doc, "view")?.as_ref(), "change", move || {
            let v = a.net_select("view").map(|s| s.value()).unwrap_or_default();
            a.set_view(&v);
        })?;
        let a = app.clone();
        on(by_id::<HtmlSelectElement>(doc, "net-preset")?.as_ref(), "change", move || {
            let v = a.net_select("net-preset").map(|s| s.value()).unwrap_or_default();
            a.net_load_preset(&v);
        })?;
        let a = app.clone();
        on(by_id::<HtmlSelectElement>(doc, "locus-param")?.as_ref(), "change", move || {
            let v = a.net_select("locus-param").map(|s| s.value()).unwrap_or_default();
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
            let v = a.net_select("net-bus").map(|s| s.value()).unwrap_or_default();
            a.inner.borrow_mut().net.bus = v;
            a.net_recompute(false);
        })?;
        let a = app.clone();
        on(by_id::<HtmlSelectElement>(doc, "net-entry")?.as_ref(), "change", move || {
            let v = a.net_select("net-entry").map(|s| s.value()).unwrap_or_default();
            a.inner.borrow_mut().net.entry = v;
            a.net_draw_bode();
        })?;
        let a = app.clone();
        on(by_id::<HtmlSelectElement>(doc, "net-signal")?.as_ref(), "change", move || {
            let v = a.net_select("net-signal").map(|s| s.value()).unwrap_or_default();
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
        Ok(())
    }

    /// Loads a network preset.
    pub(in super::super) fn net_load_preset(&self, name: &str) {
        let ed = if name == "empty" { Ok(NetworkEditor::empty()) } else { NetworkEditor::from_preset(name) };
        match ed {
            Ok(ed) => {
                {
                    let mut inner = self.inner.borrow_mut();
                    inner.net.ed = ed;
                    inner.net.preset = name.into();
                    inner.net.adopt_preset_settings(name);
                }
                self.net_refresh_controls();
                self.net_recompute(true);
            }
            Err(e) => self.set_text("net-edit-error", &format!("{e}.")),
        }
    }

    /// Puts another parameter on the slider, with a range around its value.
    fn net_set_path(&self, path: &str) {
        let v = self.inner.borrow().net.spec().get_param(path);
        match v {
            Ok(v) => {
                {
                    let mut inner = self.inner.borrow_mut();
                    let net = &mut inner.net;
                    net.path = path.into();
                    net.range = locus_range(net.spec(), path);
                    if let NetStep::Param(_) = net.step {
                        net.step = NetStep::Param(round_sig(if v != 0.0 { v * 1.1 } else { 0.1 }, 3));
                    }
                }
                self.net_refresh_controls();
                self.net_recompute(true);
            }
            Err(e) => self.set_text("net-value-error", &format!("{e}.")),
        }
    }

    fn net_on_slider(&self) {
        let Some(sl) = self.input("net-value") else { return };
        let pos: f64 = sl.value().parse().unwrap_or(0.0);
        let range = self.inner.borrow().net.range;
        let v = match value_slider(range) {
            s @ Slider::Log { .. } => s.value_at(pos),
            Slider::Lin { .. } => round_sig(pos, 6),
        };
        if let Some(n) = self.input("net-value-number") {
            n.set_value(&fmt_num(v));
        }
        self.net_apply_value(v);
    }

    fn net_on_value_box(&self) {
        let Some(n) = self.input("net-value-number") else { return };
        let path = self.inner.borrow().net.path.clone();
        match parse_value(&n.value(), &path) {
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
                self.net_recompute(false);
            }
            Err(e) => self.set_text("net-value-error", &format!("{}; the last good value is kept.", e.message)),
        }
    }

    fn net_on_range(&self) {
        let path = self.inner.borrow().net.path.clone();
        let read = |id: &str, what: &str| -> Result<f64, String> {
            parse_value(&self.input(id).map(|i| i.value()).unwrap_or_default(), what)
        };
        let r = read("net-from", &format!("the start of the {path} range"))
            .and_then(|a| read("net-to", &format!("the end of the {path} range")).map(|b| (a, b)));
        match r {
            Ok((a, b)) if a == b => self.set_text("net-range-error", "The range needs two different ends."),
            Ok((a, b)) => {
                self.set_text("net-range-error", "");
                let v = {
                    let mut inner = self.inner.borrow_mut();
                    inner.net.range = (a, b);
                    inner.net.value()
                };
                self.net_refresh_value(v, (a, b));
                self.net_recompute(true);
            }
            Err(msg) => self.set_text("net-range-error", &msg),
        }
    }

    fn net_on_step(&self) {
        let kind = self.net_select("net-step-kind").map(|s| s.value()).unwrap_or_default();
        let step = if kind == "trip" {
            let line = self.net_select("net-trip").map(|s| s.value()).unwrap_or_default();
            if line.is_empty() {
                self.set_text("net-step-to-error", "This network has no line in service to trip.");
                return;
            }
            Ok(NetStep::Trip(line))
        } else {
            let path = self.inner.borrow().net.path.clone();
            parse_value(
                &self.input("net-step-to").map(|i| i.value()).unwrap_or_default(),
                &format!("{path} after the step"),
            )
            .map(NetStep::Param)
        };
        match step {
            Ok(s) => {
                self.set_text("net-step-to-error", "");
                self.inner.borrow_mut().net.step = s;
                for (id, hide) in [("row-net-step-to", kind == "trip"), ("row-net-trip", kind != "trip")] {
                    if let Some(e) = self.doc.get_element_by_id(id) {
                        let _ = e.toggle_attribute_with_force("hidden", hide);
                    }
                }
                if kind != "trip" {
                    let to = match &self.inner.borrow().net.step {
                        NetStep::Param(v) => fmt_num(*v),
                        _ => String::new(),
                    };
                    if let Some(i) = self.input("net-step-to") {
                        if parse_value(&i.value(), "").is_err() {
                            i.set_value(&to);
                        }
                    }
                }
                self.net_schedule_deferred();
            }
            Err(msg) => self.set_text("net-step-to-error", &msg),
        }
    }

    /// A press picks the nearest pole; hovering reads the pole under it.
    fn net_on_pointer(&self, e: web_sys::Event, press: bool) {
        let Some(me) = e.dyn_ref::<web_sys::MouseEvent>() else { return };
        let Some(canvas) = self.net_canvas("net-pole-map") else { return };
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
        let ed = NetworkSpec::from_json(text)
            .map_err(|e| e.to_string())
            .and_then(|spec| NetworkEditor::new(spec).map_err(|e| e.message));
        match ed {
            Ok(ed) => {
                {
                    let mut inner = self.inner.borrow_mut();
                    let stem = name.trim_end_matches(".json").to_string();
                    inner.net.ed = ed;
                    inner.net.preset = if stem.is_empty() { "custom".into() } else { stem };
                    let p = inner.net.preset.clone();
                    inner.net.adopt_preset_settings(&p);
                }
                self.set_text("net-import-error", "");
                self.net_refresh_controls();
                self.net_recompute(true);
            }
            Err(e) => self.set_text("net-import-error", &format!("{name} was not loaded: {e}.")),
        }
    }
}
