//! The page: controls built from [`super::state`]'s tables, events, the
//! synchronous redraw (pole map, Bode, readouts) on every `input`, and the
//! time-domain runs in timer slices after it (newest request wins).

use super::canvas::{draw_on, draw_raw, fit_canvas, forget_canvas_sizes};
use super::compute::{admittance, locus, now, Locus, Now};
use super::dom::{by_id, download_data_url, download_text, el, on, on_event, performance_now, set_timeout};
use super::input::parse_number;
use super::state::{Affects, Group, NumSpec, PageState, Slider, CHOICES, LOCUS_POINTS, NUMS, PAGE_PRESETS};
use crate::analysis::admittance::{complex_vector, log_grid, AdmittancePoint};
use crate::analysis::timedomain::{analyse, simulate, to_csv, SimOptions, SimReport, SimRun};
use crate::model::mode::Mode;
use crate::model::params::Params;
use crate::model::scenario::Scenario;
use crate::plot::bars::{draw_bar_chart, BarChart};
use crate::plot::lines::{draw_line_chart, LineChart, LineSeries};
use crate::plot::palette::{mode_color, GRID};
use crate::plot::pole_map::{
    draw_pole_map_with, ranges_for, PlotFrame, PoleLocus, PoleMapData, PoleMapExtras, PoleMapLayers, PoleSeries,
};
use nalgebra::Matrix2;
use num_complex::Complex64;
use plotters::prelude::*;
use std::cell::RefCell;
use std::f64::consts::PI;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, Element, HtmlCanvasElement, HtmlElement, HtmlInputElement, HtmlSelectElement, MouseEvent};

/// Frequencies of the Bode plot: 300 log-spaced, 1 Hz to 5 kHz (dq frame).
const BODE_POINTS: usize = 300;
/// Idle time after the last input before the URL is written and the
/// time-domain run starts, ms.
const DEFER_MS: i32 = 150;

/// Points of one curve.
type Curve = Vec<(f64, f64)>;

/// Per-mode results.
#[derive(Default)]
struct Slot {
    /// `model_key` the locus was computed for.
    key: String,
    locus: Option<Rc<Locus>>,
    now: Option<Result<Now, String>>,
    bode: Option<Result<(Vec<AdmittancePoint>, f64), String>>,
    td: Option<Result<(SimRun, SimReport), String>>,
}

struct Inner {
    st: PageState,
    slots: [Slot; 4],
    /// Selected pole: mode index and eigenvalue (1/s).
    selected: Option<(usize, Complex64)>,
    frame: Option<PlotFrame>,
    draws: u64,
    /// Bumped whenever a locus is recomputed (the pole map's background).
    loci_gen: u64,
    /// What the cached background shows.
    bg_key: String,
    /// Last participation chart drawn (skip identical redraws).
    pf_key: String,
    defer_gen: u64,
    td_gen: u64,
    freqs: Vec<f64>,
}

pub struct App {
    doc: Document,
    pole: HtmlCanvasElement,
    bode: HtmlCanvasElement,
    td: HtmlCanvasElement,
    pf: HtmlCanvasElement,
    /// Off-screen canvas holding the pole map's background (axes, loci).
    pole_bg: HtmlCanvasElement,
    inner: RefCell<Inner>,
}

/// Shortest decimal that reads back as `v`, rounded to 6 significant digits.
fn fmt_num(v: f64) -> String {
    format!("{}", super::state::round_sig(v, 6))
}

fn hex((r, g, b): (u8, u8, u8)) -> String {
    format!("#{r:02x}{g:02x}{b:02x}")
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

fn control_html(s: &NumSpec) -> String {
    let (min, max, step) = s.slider.attrs();
    let unit = if s.unit.is_empty() { String::new() } else { format!(" <span class=\"u\">({})</span>", s.unit) };
    format!(
        "<div class=\"ctl\" id=\"row-{id}\"><label for=\"{id}-number\">{label}{unit}</label>\
         <div class=\"slider-row\"><input type=\"range\" id=\"{id}\" min=\"{min}\" max=\"{max}\" step=\"{step}\" \
         aria-label=\"{name} slider\">\
         <input type=\"text\" class=\"num\" id=\"{id}-number\" inputmode=\"decimal\" spellcheck=\"false\" \
         autocomplete=\"off\" aria-describedby=\"{id}-error\"></div>\
         <p class=\"error\" id=\"{id}-error\" role=\"alert\" aria-live=\"polite\"></p></div>",
        id = s.id,
        label = s.label,
        name = esc(s.name),
    )
}

fn choice_html(c: &super::state::ChoiceSpec) -> String {
    let opts: String = c.options.iter().map(|(v, l)| format!("<option value=\"{v}\">{l}</option>")).collect();
    format!(
        "<div class=\"ctl choice\" id=\"row-{id}\"><label for=\"{id}\">{label}</label>\
         <select id=\"{id}\">{opts}</select></div>",
        id = c.id,
        label = c.label
    )
}

thread_local! {
    /// The page's one app, for timer and file-reader callbacks.
    static APP: RefCell<Option<Rc<App>>> = const { RefCell::new(None) };
}

impl App {
    /// The mounted app, if any.
    fn global() -> Option<Rc<App>> {
        APP.with(|a| a.borrow().clone())
    }

    /// Builds the controls into the page's containers, attaches every event
    /// handler, restores the state from the URL and draws.
    pub fn mount(doc: &Document) -> Result<(), JsValue> {
        // Controls from the tables.
        for (g, cid, title) in Group::ALL {
            let Some(container) = doc.get_element_by_id(cid) else { continue };
            let mut html = format!("<h3>{title}</h3>");
            for c in CHOICES.iter().filter(|c| c.group == g && c.affects != Affects::View) {
                html.push_str(&choice_html(c));
            }
            for s in NUMS.iter().filter(|s| s.group == g) {
                html.push_str(&control_html(s));
            }
            container.set_inner_html(&html);
        }
        let modes: String = Mode::PAPER
            .iter()
            .enumerate()
            .map(|(i, (n, m))| {
                format!(
                    "<label class=\"mode\"><input type=\"checkbox\" id=\"show-{id}\" data-mode=\"{i}\">\
                     <span class=\"swatch\" style=\"background:{c}\"></span>{n} <small>{parts}</small></label>",
                    id = n.to_ascii_lowercase().replace('_', "-"),
                    c = hex(mode_color(n)),
                    parts = format!("{:?} + {:?} + {:?}", m.sync, m.d_loop, m.q_loop).to_lowercase()
                )
            })
            .collect();
        el(doc, "modes-list")?.set_inner_html(&modes);
        let presets: String = PAGE_PRESETS.iter().map(|(v, l)| format!("<option value=\"{v}\">{l}</option>")).collect();
        el(doc, "preset")?.set_inner_html(&format!("{presets}<option value=\"custom\" disabled>custom</option>"));

        let search = web_sys::window().and_then(|w| w.location().search().ok()).unwrap_or_default();
        let (st, url_errors) = PageState::from_query(&search);
        let app = Rc::new(App {
            doc: doc.clone(),
            pole: by_id(doc, "pole-map")?,
            bode: by_id(doc, "bode")?,
            td: by_id(doc, "waveforms")?,
            pf: by_id(doc, "pf-chart")?,
            pole_bg: doc.create_element("canvas")?.dyn_into()?,
            inner: RefCell::new(Inner {
                st,
                slots: Default::default(),
                selected: None,
                frame: None,
                draws: 0,
                loci_gen: 0,
                bg_key: String::new(),
                pf_key: String::new(),
                defer_gen: 0,
                td_gen: 0,
                freqs: log_grid(1.0, 5000.0, BODE_POINTS).unwrap_or_default(),
            }),
        });
        APP.with(|a| *a.borrow_mut() = Some(app.clone()));
        let url_error = el(doc, "url-error")?;
        url_error.set_text_content(Some(&url_errors.join(" ")));
        url_error.toggle_attribute_with_force("hidden", url_errors.is_empty())?;

        for (k, s) in NUMS.iter().enumerate() {
            let slider: HtmlInputElement = by_id(doc, s.id)?;
            let a = app.clone();
            on(&slider, "input", move || a.on_slider(k))?;
            let number: HtmlInputElement = by_id(doc, &format!("{}-number", s.id))?;
            let a = app.clone();
            on(&number, "input", move || a.on_number(k))?;
        }
        for (k, c) in CHOICES.iter().enumerate() {
            let sel: HtmlSelectElement = by_id(doc, c.id)?;
            let a = app.clone();
            on(&sel, "change", move || a.on_choice(k))?;
        }
        for i in 0..4 {
            let id = format!("show-{}", Mode::PAPER[i].0.to_ascii_lowercase().replace('_', "-"));
            let cb: HtmlInputElement = by_id(doc, &id)?;
            let a = app.clone();
            on(&cb, "change", move || a.on_mode_toggle(i))?;
        }
        let a = app.clone();
        on(by_id::<HtmlInputElement>(doc, "full-view")?.as_ref(), "change", move || a.on_full_view())?;
        let a = app.clone();
        on(by_id::<HtmlSelectElement>(doc, "preset")?.as_ref(), "change", move || a.on_preset())?;
        let a = app.clone();
        on_event(&app.pole, "mousemove", move |e| a.on_pointer(e, false))?;
        let a = app.clone();
        on_event(&app.pole, "click", move |e| a.on_pointer(e, true))?;
        let a = app.clone();
        on_event(el(doc, "readouts-body")?.as_ref(), "click", move |e| a.on_readout_click(e))?;
        for (id, what) in [
            ("csv-pole", "pole"),
            ("csv-bode", "bode"),
            ("csv-td", "td"),
            ("csv-pf", "pf"),
            ("png-pole", "png-pole"),
            ("png-bode", "png-bode"),
            ("png-td", "png-td"),
            ("png-pf", "png-pf"),
            ("export-json", "json"),
        ] {
            let a = app.clone();
            on(el(doc, id)?.as_ref(), "click", move || a.export(what))?;
        }
        let a = app.clone();
        on(by_id::<HtmlInputElement>(doc, "import-file")?.as_ref(), "change", move || a.on_import())?;
        let a = app.clone();
        let window = web_sys::window().ok_or_else(|| JsValue::from_str("no window"))?;
        on(&window, "resize", move || {
            forget_canvas_sizes();
            a.inner.borrow_mut().pf_key.clear();
            a.redraw_all()
        })?;

        app.refresh_controls(None);
        app.recompute(Affects::Model);
        app.schedule_deferred();
        if let Some(body) = doc.body() {
            body.set_attribute("data-ready", "true")?;
            body.set_attribute("data-ready-at", &format!("{:.1}", performance_now()))?;
        }
        Ok(())
    }

    fn input(&self, id: &str) -> Option<HtmlInputElement> {
        self.doc.get_element_by_id(id).and_then(|e| e.dyn_into().ok())
    }

    fn set_text(&self, id: &str, text: &str) {
        if let Some(e) = self.doc.get_element_by_id(id) {
            e.set_text_content(Some(text));
        }
    }

    fn set_html(&self, id: &str, html: &str) {
        if let Some(e) = self.doc.get_element_by_id(id) {
            e.set_inner_html(html);
        }
    }

    fn show_error(&self, id: &str, msg: &str) {
        self.set_text(&format!("{id}-error"), msg);
        if let Some(n) = self.input(&format!("{id}-number")) {
            let _ = n.set_attribute("aria-invalid", if msg.is_empty() { "false" } else { "true" });
        }
    }

    /// Writes the state into every control (all, or all but `skip`).
    fn refresh_controls(&self, skip: Option<&str>) {
        let inner = self.inner.borrow();
        let st = &inner.st;
        for s in NUMS {
            let v = (s.get)(st);
            if skip != Some(s.id) {
                if let Some(n) = self.input(&format!("{}-number", s.id)) {
                    n.set_value(&fmt_num(v));
                }
                self.show_error(s.id, "");
            }
            if let Some(sl) = self.input(s.id) {
                if skip != Some(s.id) || matches!(s.slider, Slider::Log { .. }) {
                    sl.set_value(&fmt_num(s.slider.pos_of(v)));
                }
            }
        }
        for c in CHOICES {
            if let Some(sel) = self.doc.get_element_by_id(c.id).and_then(|e| e.dyn_into::<HtmlSelectElement>().ok()) {
                sel.set_value(&(c.get)(st));
            }
        }
        for (i, (n, _)) in Mode::PAPER.iter().enumerate() {
            if let Some(cb) = self.input(&format!("show-{}", n.to_ascii_lowercase().replace('_', "-"))) {
                cb.set_checked(st.shown[i]);
            }
        }
        if let Some(cb) = self.input("full-view") {
            cb.set_checked(st.full_view);
        }
        if let Some(sel) = self.doc.get_element_by_id("preset").and_then(|e| e.dyn_into::<HtmlSelectElement>().ok()) {
            sel.set_value(&st.preset);
        }
        // Only the operating-point quantity in use is shown; Td only with a delay.
        for (id, hide) in [("row-q", st.op_v), ("row-v", !st.op_v)] {
            if let Some(e) = self.doc.get_element_by_id(id) {
                let _ = e.toggle_attribute_with_force("hidden", hide);
            }
        }
        let no_delay = st.sc.delay.kind == "none";
        for id in ["td", "td-number"] {
            if let Some(e) = self.input(id) {
                e.set_disabled(no_delay);
            }
        }
    }

    fn on_slider(&self, k: usize) {
        let s = &NUMS[k];
        let Some(sl) = self.input(s.id) else { return };
        let pos: f64 = sl.value().parse().unwrap_or(0.0);
        let v = match s.slider {
            Slider::Lin { .. } => pos,
            Slider::Log { .. } => s.slider.value_at(pos),
        };
        if let Some(n) = self.input(&format!("{}-number", s.id)) {
            n.set_value(&fmt_num(v));
        }
        self.apply(k, v);
    }

    fn on_number(&self, k: usize) {
        let s = &NUMS[k];
        let Some(n) = self.input(&format!("{}-number", s.id)) else { return };
        match parse_number(&n.value(), s) {
            Ok(v) => {
                if let Some(sl) = self.input(s.id) {
                    sl.set_value(&fmt_num(s.slider.pos_of(v)));
                }
                self.apply(k, v);
            }
            Err(msg) => self.show_error(s.id, &msg),
        }
    }

    /// Sets control `k` to `v` if the scenario stays valid, then updates.
    fn apply(&self, k: usize, v: f64) {
        let s = &NUMS[k];
        {
            let mut inner = self.inner.borrow_mut();
            let mut st = inner.st.clone();
            (s.set)(&mut st, v);
            if let Err(e) = st.scenario(Mode::GFL).validate() {
                drop(inner);
                return self.show_error(s.id, &format!("Not applied: {e}."));
            }
            st.preset = if inner.st.preset == "custom" { "custom".into() } else { inner.st.preset.clone() };
            inner.st = st;
        }
        self.show_error(s.id, "");
        if s.id == "zg" || s.id == "scr" {
            // Linked: write the other one.
            self.refresh_linked(s.id);
        }
        self.recompute(s.affects);
        self.schedule_deferred();
    }

    fn refresh_linked(&self, from: &str) {
        let inner = self.inner.borrow();
        for s in NUMS.iter().filter(|s| (s.id == "zg" || s.id == "scr") && s.id != from) {
            let v = (s.get)(&inner.st);
            if let Some(n) = self.input(&format!("{}-number", s.id)) {
                n.set_value(&fmt_num(v));
            }
            if let Some(sl) = self.input(s.id) {
                sl.set_value(&fmt_num(s.slider.pos_of(v)));
            }
            self.show_error(s.id, "");
        }
    }

    fn on_choice(&self, k: usize) {
        let c = &CHOICES[k];
        let Some(sel) = self.doc.get_element_by_id(c.id).and_then(|e| e.dyn_into::<HtmlSelectElement>().ok()) else {
            return;
        };
        (c.set)(&mut self.inner.borrow_mut().st, &sel.value());
        self.refresh_controls(None);
        self.recompute(c.affects);
        self.schedule_deferred();
    }

    fn on_mode_toggle(&self, i: usize) {
        let id = format!("show-{}", Mode::PAPER[i].0.to_ascii_lowercase().replace('_', "-"));
        let checked = self.input(&id).map(|c| c.checked()).unwrap_or(false);
        self.inner.borrow_mut().st.shown[i] = checked;
        self.recompute(Affects::Model);
        self.schedule_deferred();
    }

    fn on_full_view(&self) {
        let checked = self.input("full-view").map(|c| c.checked()).unwrap_or(false);
        self.inner.borrow_mut().st.full_view = checked;
        self.recompute(Affects::View);
        self.schedule_deferred();
    }

    fn on_preset(&self) {
        let Some(sel) = self.doc.get_element_by_id("preset").and_then(|e| e.dyn_into::<HtmlSelectElement>().ok())
        else {
            return;
        };
        match PageState::from_preset(&sel.value()) {
            Ok(st) => {
                let mut inner = self.inner.borrow_mut();
                inner.st = st;
                inner.selected = None;
            }
            Err(msg) => return self.set_text("preset-error", &msg),
        }
        self.set_text("preset-error", "");
        self.refresh_controls(None);
        self.recompute(Affects::Model);
        self.schedule_deferred();
    }

    /// Recomputes what `affects` invalidates for every shown mode, then
    /// redraws the synchronous plots and readouts.
    fn recompute(&self, affects: Affects) {
        let t0 = performance_now();
        if matches!(affects, Affects::Zg | Affects::Model) {
            let mut inner = self.inner.borrow_mut();
            let inner = &mut *inner;
            let key = inner.st.model_key();
            let shown = inner.st.shown;
            for (i, (_, mode)) in Mode::PAPER.iter().enumerate() {
                let slot = &mut inner.slots[i];
                if !shown[i] {
                    continue;
                }
                let params = Params::from_scenario(&inner.st.scenario(*mode)).map_err(|e| e.to_string());
                if slot.key != key || slot.locus.is_none() {
                    slot.locus = params
                        .as_ref()
                        .ok()
                        .map(|p| Rc::new(locus(p, inner.st.sweep.0, inner.st.sweep.1, LOCUS_POINTS)));
                    slot.key = key.clone();
                    inner.loci_gen += 1;
                }
                slot.now = Some(params.as_ref().map_err(|e| e.clone()).and_then(now));
                slot.bode = Some(params.as_ref().map_err(|e| e.clone()).and_then(|p| admittance(p, &inner.freqs)));
            }
        }
        let t1 = performance_now();
        if affects != Affects::TimeDomain {
            self.redraw_sync();
        }
        if let Some(body) = self.doc.body() {
            let _ = body.set_attribute("data-compute-ms", &format!("{:.3}", t1 - t0));
        }
        let ms = performance_now() - t0;
        if let Some(body) = self.doc.body() {
            let _ = body.set_attribute("data-sync-ms", &format!("{ms:.3}"));
        }
    }

    fn redraw_all(&self) {
        self.redraw_sync();
        self.draw_td();
    }

    fn redraw_sync(&self) {
        let t = [performance_now(), 0.0, 0.0, 0.0, 0.0];
        let mut t = t;
        self.keep_selection();
        self.draw_pole_map();
        t[1] = performance_now();
        self.draw_pole_info();
        t[2] = performance_now();
        self.draw_bode();
        t[3] = performance_now();
        self.write_readouts();
        t[4] = performance_now();
        if let Some(body) = self.doc.body() {
            let _ = body.set_attribute(
                "data-draw-ms",
                &format!(
                    "pole {:.2} pf {:.2} bode {:.2} readouts {:.2}",
                    t[1] - t[0],
                    t[2] - t[1],
                    t[3] - t[2],
                    t[4] - t[3]
                ),
            );
        }
        let mut inner = self.inner.borrow_mut();
        inner.draws += 1;
        let _ = self.pole.set_attribute("data-draws", &inner.draws.to_string());
    }

    /// Keeps the selected pole on the same mode, moved to the nearest pole
    /// at the new Zg; selects the least-damped pole of the first shown mode
    /// when nothing (valid) is selected.
    fn keep_selection(&self) {
        let mut inner = self.inner.borrow_mut();
        let shown = inner.st.shown;
        let pick = |inner: &Inner, i: usize, near: Option<Complex64>| -> Option<Complex64> {
            let Some(Ok(n)) = &inner.slots[i].now else { return None };
            match near {
                Some(z) => n.eigs.iter().copied().min_by(|a, b| (a - z).norm().total_cmp(&(b - z).norm())),
                None => n.least_damped().map(|m| Complex64::new(m.eigenvalue[0], m.eigenvalue[1])),
            }
        };
        let sel = match inner.selected {
            Some((i, z)) if shown[i] => pick(&inner, i, Some(z)).map(|z| (i, z)),
            _ => None,
        };
        inner.selected =
            sel.or_else(|| (0..4).filter(|&i| shown[i]).find_map(|i| pick(&inner, i, None).map(|z| (i, z))));
    }

    fn draw_pole_map(&self) {
        let mut inner = self.inner.borrow_mut();
        let inner = &mut *inner;
        let st = &inner.st;
        let mut extras = PoleMapExtras::default();
        let mut dominant = Vec::new();
        let mut poles_json = serde_json::Map::new();
        let shown = st.shown_modes();
        for &(i, name, _) in &shown {
            if let Some(Ok(n)) = &inner.slots[i].now {
                let points: Vec<(f64, f64)> = n.eigs.iter().map(|z| (z.re, z.im)).collect();
                poles_json
                    .insert(name.into(), serde_json::json!(points.iter().map(|p| [p.0, p.1]).collect::<Vec<_>>()));
                extras.current.push(PoleSeries {
                    label: format!("{name}, Zg = {} pu", fmt_num(st.sc.zg)),
                    color: mode_color(name),
                    points,
                });
                dominant.extend(n.modes.iter().take(4).map(|m| (m.eigenvalue[0], m.eigenvalue[1])));
            }
        }
        let loci_points = || {
            shown
                .iter()
                .filter_map(|&(i, _, _)| inner.slots[i].locus.as_ref())
                .flat_map(|l| l.branches.iter().flat_map(|b| b.iter().flatten().map(|z| (z.re, z.im))))
        };
        let n_loci: usize = loci_points().count();
        let view = if !st.full_view && !dominant.is_empty() {
            let mut r = ranges_for(dominant.iter().copied());
            // At least 10 1/s and 5 Hz, so a lone pole at the origin has room.
            r.re.0 = r.re.0.min(-10.0);
            r.re.1 = r.re.1.max(3.0);
            r.im_hz.1 = r.im_hz.1.max(5.0);
            r.im_hz.0 = -r.im_hz.1;
            r
        } else {
            ranges_for(extras.current.iter().flat_map(|s| s.points.iter().copied()).chain(loci_points()))
        };
        extras.view = Some(view);
        extras.selected = inner.selected.map(|(_, z)| (z.re, z.im));

        let ratio = fit_canvas(&self.pole);
        let (w, h) = (self.pole.width(), self.pole.height());
        let key = format!("{view:?}|{w}x{h}|{ratio}|{}|{:?}", inner.loci_gen, st.shown);
        let data = PoleMapData { series: vec![], pixel_ratio: ratio };
        let mut res: Result<PlotFrame, JsValue> = Ok(PlotFrame { x_px: (0, 0), y_px: (0, 0), ranges: view });
        if key != inner.bg_key {
            let mut bg = extras.clone();
            bg.layers = PoleMapLayers::Background;
            for &(i, name, _) in &shown {
                if let Some(l) = &inner.slots[i].locus {
                    for b in &l.branches {
                        bg.loci.push(PoleLocus {
                            color: mode_color(name),
                            points: b.iter().map(|p| p.map_or((f64::NAN, f64::NAN), |z| (z.re, z.im))).collect(),
                        });
                    }
                }
            }
            self.pole_bg.set_width(w);
            self.pole_bg.set_height(h);
            res = draw_raw(&self.pole_bg, ratio, |area, _| draw_pole_map_with(area, &data, &bg));
            inner.bg_key = if res.is_ok() { key } else { String::new() };
        }
        if res.is_ok() {
            res = self
                .pole
                .get_context("2d")
                .ok()
                .flatten()
                .and_then(|c| c.dyn_into::<web_sys::CanvasRenderingContext2d>().ok())
                .ok_or_else(|| JsValue::from_str("the canvas has no 2D context"))
                .and_then(|ctx| ctx.draw_image_with_html_canvas_element(&self.pole_bg, 0.0, 0.0))
                .and_then(|_| {
                    extras.layers = PoleMapLayers::Foreground;
                    draw_raw(&self.pole, ratio, |area, _| draw_pole_map_with(area, &data, &extras))
                });
        }
        match res {
            Ok(frame) => {
                inner.frame = Some(frame);
                self.set_text("pole-error", "");
            }
            Err(e) => {
                inner.bg_key = String::new();
                self.set_text("pole-error", &format!("The pole map could not be drawn: {}.", js_text(&e)))
            }
        }
        let st = &inner.st;
        let _ = self.pole.set_attribute("data-zg", &fmt_num(st.sc.zg));
        let _ = self.pole.set_attribute("data-poles", &serde_json::Value::Object(poles_json).to_string());
        let _ = self.pole.set_attribute("data-loci-points", &n_loci.to_string());
        let _ = self.pole.set_attribute("data-view", if st.full_view { "full" } else { "dominant" });
    }

    /// The selected pole: reading and participation bars.
    fn draw_pole_info(&self) {
        let inner = self.inner.borrow();
        let info = inner.selected.and_then(|(i, z)| {
            let Some(Ok(n)) = &inner.slots[i].now else { return None };
            let zc = Complex64::new(z.re, z.im.abs());
            let m = n.modes.iter().min_by(|a, b| {
                let da = (Complex64::new(a.eigenvalue[0], a.eigenvalue[1]) - zc).norm();
                let db = (Complex64::new(b.eigenvalue[0], b.eigenvalue[1]) - zc).norm();
                da.total_cmp(&db)
            })?;
            Some((i, m.clone()))
        });
        let (bars, title, color) = match &info {
            Some((i, m)) => {
                let name = Mode::PAPER[*i].0;
                let [re, im] = m.eigenvalue;
                let pm = if im.abs() > 0.0 { format!(" &plusmn; j{:.1}", im.abs()) } else { String::new() };
                let verdict = if re < 0.0 { "stable" } else { "<b class=\"bad\">unstable</b>" };
                self.set_html(
                    "pole-info",
                    &format!(
                        "<p><span class=\"swatch\" style=\"background:{c}\"></span><b>{name}</b> pole, {verdict}</p>\
                         <dl class=\"params\"><dt>&lambda;</dt><dd>{re:.2}{pm} 1/s</dd>\
                         <dt>damped frequency |Im &lambda;|/2&pi;</dt><dd>{f:.2} Hz</dd>\
                         <dt>natural frequency |&lambda;|/2&pi;</dt><dd>{fn_:.2} Hz</dd>\
                         <dt>damping ratio &zeta;</dt><dd>{z:.4}</dd></dl>",
                        c = hex(mode_color(name)),
                        f = m.freq_hz,
                        fn_ = m.natural_hz,
                        z = m.damping,
                    ),
                );
                let bars: Vec<(String, f64)> = m.participation.iter().take(8).cloned().collect();
                (bars, format!("{name}: participation at {:.2} Hz", m.freq_hz), mode_color(name))
            }
            None => {
                self.set_html("pole-info", "<p class=\"help\">Point at or click a pole on the map.</p>");
                (vec![], String::new(), GRID)
            }
        };
        let _ = self.pf.set_attribute("data-bars", &bars.len().to_string());
        // The chart shows two decimals: redraw only when those change.
        let shown: Vec<String> = bars.iter().map(|(n, v)| format!("{n}:{v:.2}")).collect();
        let key = format!("{title}|{}", shown.join(","));
        drop(inner);
        if self.inner.borrow().pf_key == key {
            return;
        }
        self.inner.borrow_mut().pf_key = key;
        let _ = draw_on(&self.pf, |area, ratio| {
            draw_bar_chart(
                area,
                &BarChart { title, x_label: "participation factor".into(), bars, color, pixel_ratio: ratio },
            )
        });
    }

    /// Entry `which` of a 2x2 admittance in pu, or of its complex-vector form.
    fn entry(y: &Matrix2<Complex64>, which: &str) -> Complex64 {
        match which {
            "dq" => y[(0, 1)],
            "qd" => y[(1, 0)],
            "qq" => y[(1, 1)],
            "yp" => complex_vector(y).0,
            "ym" => complex_vector(y).1,
            _ => y[(0, 0)],
        }
    }

    fn bode_series(&self) -> (Vec<LineSeries>, Vec<LineSeries>, String) {
        let inner = self.inner.borrow();
        let st = &inner.st;
        let which = st.bode.as_str();
        let (mut mag, mut phase) = (Vec::new(), Vec::new());
        let mut errors = Vec::new();
        let mut grid: Option<(Curve, Curve)> = None;
        for (i, name, _) in st.shown_modes() {
            match &inner.slots[i].bode {
                Some(Ok((pts, zbase))) => {
                    let y: Vec<(f64, Complex64)> = pts
                        .iter()
                        .map(|p| (p.f_hz, Self::entry(&(p.y_dq * Complex64::new(*zbase, 0.0)), which)))
                        .collect();
                    let color = mode_color(name);
                    mag.push(LineSeries {
                        label: name.into(),
                        color,
                        points: y.iter().map(|(f, v)| (*f, v.norm())).collect(),
                        dashed: false,
                    });
                    phase.push(LineSeries {
                        label: String::new(),
                        color,
                        points: y.iter().map(|(f, v)| (*f, v.arg() * 180.0 / PI)).collect(),
                        dashed: false,
                    });
                    if grid.is_none() {
                        // Grid admittance Zg^-1 in pu, same entry.
                        let g: Vec<(f64, Complex64)> = pts
                            .iter()
                            .filter_map(|p| {
                                (p.zg_dq / Complex64::new(*zbase, 0.0))
                                    .try_inverse()
                                    .map(|yg| (p.f_hz, Self::entry(&yg, which)))
                            })
                            .collect();
                        grid = Some((
                            g.iter().map(|(f, v)| (*f, if v.norm() > 1e-12 { v.norm() } else { f64::NAN })).collect(),
                            g.iter()
                                .map(|(f, v)| (*f, if v.norm() > 1e-12 { v.arg() * 180.0 / PI } else { f64::NAN }))
                                .collect(),
                        ));
                    }
                }
                Some(Err(e)) => errors.push(format!("{name}: {e}.")),
                None => {}
            }
        }
        if let Some((gm, gp)) = grid {
            let label = format!("grid 1/Zg (Zg = {} pu)", fmt_num(st.sc.zg));
            if gm.iter().any(|p| p.1.is_finite()) {
                mag.push(LineSeries { label: label.clone(), color: GRID, points: gm, dashed: false });
                phase.push(LineSeries { label: String::new(), color: GRID, points: gp, dashed: false });
            }
        }
        (mag, phase, errors.join(" "))
    }

    fn draw_bode(&self) {
        let (mag, phase, errors) = self.bode_series();
        let which = self.inner.borrow().st.bode.clone();
        let sym = match which.as_str() {
            "yp" => "Y+".to_string(),
            "ym" => "Y\u{2212}".to_string(),
            w => format!("Y{w}"),
        };
        let n = mag.iter().map(|s| s.points.len()).max().unwrap_or(0);
        let res = draw_on(&self.bode, |area, ratio| {
            let (top, bottom) = area.split_vertically(area.dim_in_pixel().1 / 2);
            draw_line_chart(
                &top,
                &LineChart {
                    title: String::new(),
                    x_label: String::new(),
                    y_label: format!("|{sym}|  (pu)"),
                    x_log: true,
                    y_log: true,
                    series: mag,
                    pixel_ratio: ratio,
                },
            )?;
            draw_line_chart(
                &bottom,
                &LineChart {
                    title: String::new(),
                    x_label: "f, dq frame  (Hz)".into(),
                    y_label: format!("\u{2220}{sym}  (deg)"),
                    x_log: true,
                    y_log: false,
                    series: phase,
                    pixel_ratio: ratio,
                },
            )
        });
        let msg = match res {
            Ok(()) => errors,
            Err(e) => format!("The Bode plot could not be drawn: {}. {errors}", js_text(&e)),
        };
        self.set_text("bode-error", &msg);
        let _ = self.bode.set_attribute("data-points", &n.to_string());
        let d: u64 = self.bode.get_attribute("data-draws").and_then(|v| v.parse().ok()).unwrap_or(0);
        let _ = self.bode.set_attribute("data-draws", &(d + 1).to_string());
    }

    fn write_readouts(&self) {
        let inner = self.inner.borrow();
        let st = &inner.st;
        let zg = st.sc.zg;
        let mut rows = String::new();
        let mut op_errors = Vec::new();
        for (i, name, _) in st.shown_modes() {
            let slot = &inner.slots[i];
            let c = hex(mode_color(name));
            let (verdict, stable_attr, least, states) = match &slot.now {
                Some(Ok(n)) => {
                    let v = if n.stable() {
                        format!(
                            "<span class=\"ok\">stable</span><br><small>max Re &lambda; = {:.2} 1/s</small>",
                            n.max_re
                        )
                    } else {
                        format!(
                            "<span class=\"bad\">unstable</span><br><small>max Re &lambda; = {:+.2} 1/s</small>",
                            n.max_re
                        )
                    };
                    let (least, states) = match n.least_damped() {
                        Some(m) => (
                            format!("{:.2} Hz, &zeta; = {:.4}", m.freq_hz, m.damping),
                            m.participation
                                .iter()
                                .take(3)
                                .map(|(s, f)| format!("{} {:.2}", esc(s), f))
                                .collect::<Vec<_>>()
                                .join(", "),
                        ),
                        None => ("&ndash;".into(), String::new()),
                    };
                    (v, if n.stable() { "true" } else { "false" }, least, states)
                }
                Some(Err(e)) => {
                    op_errors.push(format!("{name} at Zg = {} pu: {e}.", fmt_num(zg)));
                    (format!("<span class=\"bad\">{}</span>", esc(e)), "error", "&ndash;".into(), String::new())
                }
                None => ("&ndash;".into(), "", "&ndash;".into(), String::new()),
            };
            let (crit, crit_zg, crit_f) = match &slot.locus {
                Some(l) if !l.crossings.is_empty() => {
                    let text: Vec<String> = l
                        .crossings
                        .iter()
                        .map(|x| {
                            format!(
                                "unstable {} Z<sub>g</sub> = <b>{:.4} pu</b> (SCR {:.3}), {:.2} Hz",
                                if x.unstable_above { "above" } else { "below" },
                                x.zg,
                                1.0 / x.zg,
                                x.freq_hz
                            )
                        })
                        .collect();
                    (text.join("<br>"), format!("{:.6}", l.crossings[0].zg), format!("{:.4}", l.crossings[0].freq_hz))
                }
                Some(l) => {
                    let (lo, hi) = (l.zgs.first().copied().unwrap_or(0.0), l.zgs.last().copied().unwrap_or(0.0));
                    let t = match l.stable_ends.0.or(l.stable_ends.1) {
                        Some(true) => format!("stable throughout {lo:.2}&ndash;{hi:.2} pu"),
                        Some(false) => {
                            format!("<span class=\"bad\">unstable throughout</span> {lo:.2}&ndash;{hi:.2} pu")
                        }
                        None => "no operating point in the range".into(),
                    };
                    let t = if l.failed > 0 {
                        format!(
                            "{t}<br><small title=\"{}\">{} of {} points have no operating point</small>",
                            esc(l.first_error.as_deref().unwrap_or("")),
                            l.failed,
                            l.zgs.len()
                        )
                    } else {
                        t
                    };
                    (t, String::new(), String::new())
                }
                None => ("&ndash;".into(), String::new(), String::new()),
            };
            rows.push_str(&format!(
                "<tr data-mode=\"{name}\" data-stable=\"{stable_attr}\" data-crit-zg=\"{crit_zg}\" data-crit-f=\"{crit_f}\">\
                 <th scope=\"row\"><span class=\"swatch\" style=\"background:{c}\"></span>{name}</th>\
                 <td>{verdict}</td><td>{least}</td><td>{crit}</td><td><small>{states}</small></td>\
                 <td><button type=\"button\" class=\"link\" data-export-mode=\"{i}\">JSON</button></td></tr>"
            ));
        }
        if rows.is_empty() {
            rows = "<tr><td colspan=\"6\" class=\"help\">No mode shown: tick one under &ldquo;Modes shown&rdquo;.</td></tr>".into();
        }
        self.set_html("readouts-body", &rows);
        self.set_text("readouts-zg", &format!("{} pu (SCR {:.3})", fmt_num(zg), 1.0 / zg));
        self.set_text("op-error", &op_errors.join(" "));
    }

    fn on_pointer(&self, e: web_sys::Event, click: bool) {
        let Ok(me) = e.dyn_into::<MouseEvent>() else { return };
        let ratio =
            if self.pole.client_width() > 0 { self.pole.width() as f64 / self.pole.client_width() as f64 } else { 1.0 };
        let (x, y) = (me.offset_x() as f64 * ratio, me.offset_y() as f64 * ratio);
        let hit = {
            let inner = self.inner.borrow();
            let Some(frame) = inner.frame else { return };
            let mut best: Option<(f64, usize, Complex64)> = None;
            for (i, _, _) in inner.st.shown_modes() {
                if let Some(Ok(n)) = &inner.slots[i].now {
                    for z in &n.eigs {
                        let (px, py) = frame.to_px(z.re, z.im);
                        let d = (px - x).hypot(py - y);
                        if best.is_none_or(|b| d < b.0) {
                            best = Some((d, i, *z));
                        }
                    }
                }
            }
            best.filter(|b| b.0 <= (if click { 24.0 } else { 12.0 }) * ratio)
        };
        if let Some((_, i, z)) = hit {
            let same = self.inner.borrow().selected == Some((i, z));
            if !same {
                self.inner.borrow_mut().selected = Some((i, z));
                self.draw_pole_map();
                self.draw_pole_info();
            }
        }
    }

    fn on_readout_click(&self, e: web_sys::Event) {
        let Some(t) = e.target().and_then(|t| t.dyn_into::<Element>().ok()) else { return };
        let Some(i) = t.get_attribute("data-export-mode").and_then(|v| v.parse::<usize>().ok()) else { return };
        if i < 4 {
            let (name, mode) = Mode::PAPER[i];
            let sc = self.inner.borrow().st.scenario(mode);
            let _ = download_text(
                &self.doc,
                &format!("hvc-{}.json", name.to_lowercase()),
                "application/json",
                &sc.to_json(),
            );
        }
    }

    fn export(&self, what: &str) {
        let res = match what {
            "json" => {
                let inner = self.inner.borrow();
                let mode = inner.st.shown_modes().first().map(|m| m.2).unwrap_or(Mode::GFL);
                let sc = inner.st.scenario(mode);
                download_text(&self.doc, &format!("hvc-{mode}.json").to_lowercase(), "application/json", &sc.to_json())
            }
            "pole" => download_text(&self.doc, "hvc-poles.csv", "text/csv", &self.pole_csv()),
            "bode" => download_text(&self.doc, "hvc-bode.csv", "text/csv", &self.bode_csv()),
            "td" => download_text(&self.doc, "hvc-time-domain.csv", "text/csv", &self.td_csv()),
            "pf" => download_text(&self.doc, "hvc-participation.csv", "text/csv", &self.pf_csv()),
            png => {
                let canvas = match png {
                    "png-pole" => &self.pole,
                    "png-bode" => &self.bode,
                    "png-td" => &self.td,
                    _ => &self.pf,
                };
                canvas
                    .to_data_url()
                    .and_then(|url| download_data_url(&self.doc, &format!("hvc-{}.png", &png[4..]), &url))
            }
        };
        if let Err(e) = res {
            self.set_text("export-error", &format!("Export failed: {}.", js_text(&e)));
        }
    }

    fn pole_csv(&self) -> String {
        let inner = self.inner.borrow();
        let mut s =
            String::from("# poles at the current Zg, then the loci\nkind,mode,zg_pu,branch,re_1_per_s,im_rad_per_s\n");
        for (i, name, _) in inner.st.shown_modes() {
            if let Some(Ok(n)) = &inner.slots[i].now {
                for z in &n.eigs {
                    s.push_str(&format!("current,{name},{},,{},{}\n", inner.st.sc.zg, z.re, z.im));
                }
            }
            if let Some(l) = &inner.slots[i].locus {
                for (b, br) in l.branches.iter().enumerate() {
                    for (zg, z) in l.zgs.iter().zip(br) {
                        if let Some(z) = z {
                            s.push_str(&format!("locus,{name},{zg},{b},{},{}\n", z.re, z.im));
                        }
                    }
                }
            }
        }
        s
    }

    fn bode_csv(&self) -> String {
        let inner = self.inner.borrow();
        let mut s = String::from("mode,f_dq_hz,Ydd_re_pu,Ydd_im_pu,Ydq_re_pu,Ydq_im_pu,Yqd_re_pu,Yqd_im_pu,Yqq_re_pu,Yqq_im_pu,Yplus_re_pu,Yplus_im_pu,Yminus_re_pu,Yminus_im_pu\n");
        for (i, name, _) in inner.st.shown_modes() {
            if let Some(Ok((pts, zbase))) = &inner.slots[i].bode {
                for p in pts {
                    let y = p.y_dq * Complex64::new(*zbase, 0.0);
                    let (yp, ym) = complex_vector(&y);
                    s.push_str(&format!(
                        "{name},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                        p.f_hz,
                        y[(0, 0)].re,
                        y[(0, 0)].im,
                        y[(0, 1)].re,
                        y[(0, 1)].im,
                        y[(1, 0)].re,
                        y[(1, 0)].im,
                        y[(1, 1)].re,
                        y[(1, 1)].im,
                        yp.re,
                        yp.im,
                        ym.re,
                        ym.im
                    ));
                }
            }
        }
        s
    }

    fn td_csv(&self) -> String {
        let inner = self.inner.borrow();
        let mut s = String::new();
        for (i, name, _) in inner.st.shown_modes() {
            if let Some(Ok((run, _))) = &inner.slots[i].td {
                let csv = to_csv(&run.samples);
                let mut lines = csv.lines();
                if s.is_empty() {
                    if let Some(h) = lines.next() {
                        s.push_str(&format!("mode,{h}\n"));
                    }
                } else {
                    lines.next();
                }
                for l in lines {
                    s.push_str(&format!("{name},{l}\n"));
                }
            }
        }
        s
    }

    fn pf_csv(&self) -> String {
        let inner = self.inner.borrow();
        let mut s = String::from("mode,re_1_per_s,im_rad_per_s,state,participation\n");
        if let Some((i, z)) = inner.selected {
            if let Some(Ok(n)) = &inner.slots[i].now {
                let zc = Complex64::new(z.re, z.im.abs());
                if let Some(m) = n.modes.iter().min_by(|a, b| {
                    let da = (Complex64::new(a.eigenvalue[0], a.eigenvalue[1]) - zc).norm();
                    let db = (Complex64::new(b.eigenvalue[0], b.eigenvalue[1]) - zc).norm();
                    da.total_cmp(&db)
                }) {
                    for (st, f) in &m.participation {
                        s.push_str(&format!("{},{},{},{st},{f}\n", Mode::PAPER[i].0, m.eigenvalue[0], m.eigenvalue[1]));
                    }
                }
            }
        }
        s
    }

    fn on_import(&self) {
        let Some(input) = self.input("import-file") else { return };
        let Some(file) = input.files().and_then(|f| f.get(0)) else { return };
        let reader = match web_sys::FileReader::new() {
            Ok(r) => r,
            Err(_) => return self.set_text("import-error", "This browser cannot read files."),
        };
        let r2 = reader.clone();
        let name = file.name();
        let cb = Closure::once_into_js(move || {
            let text = r2.result().ok().and_then(|v| v.as_string()).unwrap_or_default();
            if let Some(app) = App::global() {
                app.import_text(&name, &text);
            }
        });
        reader.set_onload(Some(cb.unchecked_ref()));
        if reader.read_as_text(&file).is_err() {
            self.set_text("import-error", "The file could not be read.");
        }
        input.set_value("");
    }

    /// Applies a scenario file's text, or says what is wrong with it.
    pub fn import_text(&self, name: &str, text: &str) {
        match Scenario::from_json(text) {
            Ok(sc) => {
                self.inner.borrow_mut().st.apply_scenario(&sc);
                self.set_text("import-error", "");
                self.set_text("import-status", &format!("Loaded {} ({}).", name, sc.mode));
                self.refresh_controls(None);
                self.recompute(Affects::Model);
                self.schedule_deferred();
            }
            Err(e) => {
                self.set_text("import-status", "");
                self.set_text("import-error", &format!("{name} was not loaded: {e}."));
            }
        }
    }

    /// After [`DEFER_MS`] without input: write the URL and start the
    /// time-domain runs. A newer input supersedes a pending one.
    fn schedule_deferred(&self) {
        let gen = {
            let mut inner = self.inner.borrow_mut();
            inner.defer_gen += 1;
            inner.td_gen += 1; // any running chain stops at its next slice
            inner.defer_gen
        };
        self.set_text("td-status", "waiting for input to settle\u{2026}");
        let _ = self.td.set_attribute("data-state", "pending");
        set_timeout(DEFER_MS, move || {
            let Some(app) = App::global() else { return };
            if app.inner.borrow().defer_gen != gen {
                return;
            }
            app.write_url();
            app.start_td();
        });
    }

    fn write_url(&self) {
        let q = self.inner.borrow().st.to_query();
        if let Some(w) = web_sys::window() {
            if let Ok(h) = w.history() {
                let _ = h.replace_state_with_url(&JsValue::NULL, "", Some(&format!("?{q}")));
            }
        }
        if let Some(e) = self.doc.get_element_by_id("share-link").and_then(|e| e.dyn_into::<HtmlElement>().ok()) {
            let _ = e.set_attribute("href", &format!("?{q}"));
        }
    }

    fn start_td(&self) {
        let (gen, todo) = {
            let mut inner = self.inner.borrow_mut();
            inner.td_gen += 1;
            for s in inner.slots.iter_mut() {
                s.td = None;
            }
            let _ = self.td.set_attribute("data-zg", &fmt_num(inner.st.sc.zg));
            (inner.td_gen, inner.st.shown_modes().iter().map(|m| m.0).collect::<Vec<_>>())
        };
        self.draw_td();
        self.td_slice(gen, todo, 0, performance_now());
    }

    /// One slice: one mode's run, then the next slice on a new timer tick
    /// (so input events and painting get in between).
    fn td_slice(&self, gen: u64, todo: Vec<usize>, k: usize, t0: f64) {
        if self.inner.borrow().td_gen != gen {
            return;
        }
        let n = todo.len();
        if let Some(p) = self.doc.get_element_by_id("td-progress") {
            let _ = p.set_attribute("max", &n.max(1).to_string());
            let _ = p.set_attribute("value", &k.to_string());
        }
        if k >= n {
            let ms = performance_now() - t0;
            self.set_text(
                "td-status",
                &if n == 0 { "no mode shown".to_string() } else { format!("{n} runs done in {ms:.0} ms") },
            );
            let _ = self.td.set_attribute("data-state", "done");
            let _ = self.td.set_attribute("data-ms", &format!("{ms:.1}"));
            let _ = self.td.set_attribute("data-done-at", &format!("{:.1}", performance_now()));
            return;
        }
        let i = todo[k];
        let name = Mode::PAPER[i].0;
        self.set_text("td-status", &format!("running {name} ({} of {n})\u{2026}", k + 1));
        let _ = self.td.set_attribute("data-state", "running");
        set_timeout(0, move || {
            let Some(app) = App::global() else { return };
            if app.inner.borrow().td_gen != gen {
                return;
            }
            let sc = app.inner.borrow().st.scenario(Mode::PAPER[i].1);
            let result = Params::from_scenario(&sc).map_err(|e| e.to_string()).and_then(|p| {
                let opts = SimOptions::from_scenario(&sc);
                simulate(&p, &opts).map_err(|e| e.to_string()).map(|run| {
                    let rep = analyse(&run, &opts);
                    (run, rep)
                })
            });
            if app.inner.borrow().td_gen != gen {
                return;
            }
            app.inner.borrow_mut().slots[i].td = Some(result);
            app.draw_td();
            app.td_slice(gen, todo, k + 1, t0);
        });
    }

    fn draw_td(&self) {
        let inner = self.inner.borrow();
        let st = &inner.st;
        let (label, f): (&str, fn(&crate::analysis::timedomain::Sample) -> f64) = match st.signal.as_str() {
            "q" => ("Q  (pu)", |s| s.q),
            "v" => ("|v_c|  (pu)", |s| s.v_pcc),
            "w" => ("\u{3c9}/2\u{3c0}  (Hz)", |s| s.w / (2.0 * PI)),
            _ => ("P  (pu)", |s| s.p),
        };
        let mut series = Vec::new();
        let mut notes = Vec::new();
        for (i, name, _) in st.shown_modes() {
            match &inner.slots[i].td {
                Some(Ok((run, rep))) => {
                    let stride = (run.samples.len() / 2500).max(1);
                    let points: Vec<(f64, f64)> = run.samples.iter().step_by(stride).map(|s| (s.t, f(s))).collect();
                    let lbl = match &run.diverged {
                        Some(d) => format!("{name} (diverged at {:.3} s)", d.t),
                        None => name.to_string(),
                    };
                    series.push(LineSeries { label: lbl, color: mode_color(name), points, dashed: false });
                    notes.push(td_note(name, run, rep));
                }
                Some(Err(e)) => {
                    notes.push(format!("<li><b>{name}</b>: <span class=\"bad\">no run: {}</span></li>", esc(e)))
                }
                None => {}
            }
        }
        clip_outliers(&mut series);
        let res = draw_on(&self.td, |area, ratio| {
            if series.is_empty() {
                area.fill(&WHITE).map_err(|e| crate::plot::PlotError::Backend(e.to_string()))?;
                return Ok(());
            }
            draw_line_chart(
                area,
                &LineChart {
                    title: String::new(),
                    x_label: "t  (s)".into(),
                    y_label: label.into(),
                    x_log: false,
                    y_log: false,
                    series,
                    pixel_ratio: ratio,
                },
            )
        });
        if let Err(e) = res {
            notes.push(format!("<li class=\"bad\">The waveform plot could not be drawn: {}.</li>", esc(&js_text(&e))));
        }
        self.set_html("td-notes", &notes.concat());
        let d: u64 = self.td.get_attribute("data-draws").and_then(|v| v.parse().ok()).unwrap_or(0);
        let _ = self.td.set_attribute("data-draws", &(d + 1).to_string());
    }
}

/// A diverging run swings far out before it stops; scale the axes to the
/// bulk of the data (2nd to 98th percentile of all points, widened) and cut
/// what leaves it, so the other modes stay readable.
fn clip_outliers(series: &mut [LineSeries]) {
    let mut ys: Vec<f64> = series.iter().flat_map(|s| s.points.iter().map(|p| p.1)).filter(|y| y.is_finite()).collect();
    if ys.len() < 50 {
        return;
    }
    ys.sort_by(f64::total_cmp);
    let (lo, hi) = (ys[ys.len() / 50], ys[ys.len() - 1 - ys.len() / 50]);
    let span = (hi - lo).max(1e-3 * hi.abs().max(1e-6));
    let (lo, hi) = (lo - 1.5 * span, hi + 1.5 * span);
    for s in series.iter_mut() {
        for p in s.points.iter_mut() {
            if p.1 < lo || p.1 > hi {
                p.1 = f64::NAN;
            }
        }
    }
}

/// One line of the time-domain notes: what the run did, and what the
/// linearisation after the step predicts.
fn td_note(name: &str, run: &SimRun, rep: &SimReport) -> String {
    let c = hex(mode_color(name));
    let mut s = format!("<li><span class=\"swatch\" style=\"background:{c}\"></span><b>{name}</b>: ");
    match &run.diverged {
        Some(d) => s.push_str(&format!(
            "<span class=\"bad\">diverged at {:.3} s: {}</span>. ",
            d.t,
            esc(&d.reason.to_string())
        )),
        None => s.push_str("ran to the end. "),
    }
    match &rep.oscillation.dominant {
        Some(d) => s.push_str(&format!(
            "P oscillates at {:.2} Hz, {} (&sigma; = {:+.2} 1/s). ",
            d.freq_hz,
            if d.grows { "<span class=\"bad\">growing</span>" } else { "decaying" },
            d.sigma
        )),
        None => s.push_str("No oscillation in P after the step. "),
    }
    match &rep.linear {
        Some(l) => match (l.freq_hz, l.sigma) {
            (Some(f), Some(sg)) => s.push_str(&format!(
                "Linear prediction after the step: least-damped mode {f:.2} Hz, &sigma; = {sg:+.2} 1/s ({}).",
                if l.stable { "stable" } else { "unstable" }
            )),
            _ => s.push_str(&format!(
                "Linear prediction: {} (no oscillatory mode).",
                if l.stable { "stable" } else { "unstable" }
            )),
        },
        None => s.push_str(&format!(
            "No equilibrium after the step{}.",
            rep.after_error.as_ref().map(|e| format!(": {}", esc(e))).unwrap_or_default()
        )),
    }
    s.push_str("</li>");
    s
}

fn js_text(e: &JsValue) -> String {
    e.as_string().unwrap_or_else(|| format!("{e:?}"))
}
