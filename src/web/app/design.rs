//! Design aids of the four-mode view (issue 14): the selected pole's
//! ranked parameters (`#pole-sens`, beside its participation bars), the
//! stability map card (`#stability-map`, computed in the worker as `map`
//! jobs: a coarse grid, then slices of rows, each drawn as it comes) and the
//! robust range of the map's y parameter (`#map-robust`, a `robust` job).
//!
//! Data attributes for the tests: `#stability-map` has `data-state`
//! (pending / running / done / error), `data-cells-done` (cells of the full
//! grid computed and drawn), `data-cells`, `data-coarse` (whether the coarse
//! pass is drawn), `data-job` (the job whose cells are on screen),
//! `data-posted` (the newest map job), `data-x`, `data-y` (control ids),
//! `data-mode`, `data-current` (`x,y`), `data-segments` (boundary
//! segments drawn), `data-coarse-ms`, `data-full-ms` (from the request);
//! `#pole-sens` has `data-key` (`mode|re|im` of the pole ranked),
//! `data-ms` (the worker's own time for it), `data-state` (pending: a new
//! ranking is on its way, the old one still shown; done; none: no pole
//! selected), `data-top` (the top parameter's path) and one
//! `li[data-param][data-re]` per ranked parameter (a `pole-sens` job, so an
//! input never waits for it); `#map-robust` has
//! `data-state` and `data-ranges` (JSON, control units).

use super::{fmt_num, App, Inner};
use crate::model::mode::Mode;
use crate::page::design::{param_by_id, MapRequest};
use crate::page::design_text::{axis_label, map_options, map_plot, ranking_error_html, ranking_html, robust_text};
use crate::page::design_view::{
    map_current, ranked_rows, ranking_key, robust_request, set_controls, MapCells, MapChoice, MapSelect, PoleRanking,
};
use crate::page::input::parse_number;
use crate::page::jobs::{decode_map, decode_robust, JobKind, JobSpec};
use crate::plot::stability_map::{draw_stability_map, zero_contour, ColourBy, MapCell, MapFrame, StabilityMapPlot};
use crate::web::canvas::{draw_raw, fit_canvas, plot_scale};
use crate::web::dom::{by_id, el, on, on_event, performance_now};
use num_complex::Complex64;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, HtmlCanvasElement, HtmlInputElement, HtmlSelectElement, MouseEvent};

/// The design aids on the page: what the user asked for, the cells on
/// screen, and what only the page holds (the map's frame and cached image).
#[derive(Default)]
pub(super) struct DesignView {
    choice: MapChoice,
    cells: MapCells,
    frame: Option<MapFrame>,
    /// The cached images of the cells: `[0]` with the current point off
    /// the map (the legend says so), `[1]` on it.
    images: [Option<MapImage>; 2],
    /// Boundary segments of the cells drawn last.
    segments: usize,
    /// The map card's select options as last written.
    options: String,
    robust_key: String,
    /// The ranking on screen: its key.
    sens_key: String,
}

/// One cached image of the map's cells (everything but the marker).
pub(super) struct MapImage {
    /// What it shows (cells' version, size, colouring, request, labels).
    key: String,
    canvas: HtmlCanvasElement,
    frame: MapFrame,
}

/// Sets attribute `name` of `e` unless it already has `value` (an
/// attribute write is a DOM mutation even when the value is the same).
fn set_changed(e: &web_sys::Element, name: &str, value: &str) {
    if e.get_attribute(name).as_deref() != Some(value) {
        let _ = e.set_attribute(name, value);
    }
}

impl App {
    /// Fills the map card's selects and attaches its handlers.
    pub(super) fn design_wire(app: &Rc<App>, doc: &Document) -> Result<(), JsValue> {
        let Some(canvas) = doc.get_element_by_id("stability-map") else { return Ok(()) };
        for id in ["map-mode", "map-x", "map-y", "map-metric"] {
            let a = app.clone();
            let id2 = id.to_string();
            on(by_id::<HtmlSelectElement>(doc, id)?.as_ref(), "change", move || a.on_map_select(&id2))?;
        }
        for id in ["map-x-from", "map-x-to", "map-y-from", "map-y-to"] {
            let a = app.clone();
            on(by_id::<HtmlInputElement>(doc, id)?.as_ref(), "change", move || a.on_map_range())?;
        }
        let a = app.clone();
        on_event(&canvas, "pointerdown", move |e| a.on_map_click(e))?;
        let a = app.clone();
        on_event(el(doc, "pole-sens")?.as_ref(), "click", move |e| a.on_sens_click(e))?;
        Ok(())
    }

    /// The view settings of the URL (map, metric, clicked pole) put on
    /// the page.
    pub(super) fn apply_view_settings(&self, v: &crate::page::view_url::ViewSettings) {
        let mut inner = self.inner.borrow_mut();
        v.apply_to(&mut inner.design.choice);
        if let Some(p) = v.pole {
            inner.selected = Some((p.mode, p.pole));
            inner.pole_picked = true;
        }
    }

    /// The view settings on screen as URL parameters (empty: none).
    pub(super) fn view_query(inner: &Inner) -> String {
        let pole = inner.selected.map(|(mode, pole)| crate::page::selection::Selection {
            mode,
            pole,
            picked: inner.pole_picked,
        });
        crate::page::view_url::ViewSettings::of(&inner.design.choice, pole).to_query()
    }

    /// The request the page's state calls for (kept valid, see
    /// [`MapChoice::request_now`]).
    fn map_request_now(inner: &mut Inner) -> MapRequest {
        let Inner { st, design, .. } = inner;
        design.choice.request_now(st)
    }

    /// The key the page's state has now for the map (`robust`: its robust
    /// range).
    pub(super) fn design_key_now(&self, inner: &Inner, robust: bool) -> String {
        let Some(req) = &inner.design.choice.req else { return String::new() };
        if robust {
            robust_request(&inner.st, req).key(&inner.st)
        } else {
            req.key(&inner.st)
        }
    }

    /// Asks the worker for the map (and the robust range) the state calls
    /// for, unless the one on screen or on its way is for it.
    pub(super) fn request_map(&self) {
        let Some(canvas) = self.canvas("stability-map") else { return };
        let (req, key, sc) = {
            let mut inner = self.inner.borrow_mut();
            let req = Self::map_request_now(&mut inner);
            (req.clone(), req.key(&inner.st), req.scenario(&inner.st))
        };
        self.write_map_controls(&req);
        if let Err(e) = req.check() {
            self.set_text("map-error", &e);
            let _ = canvas.set_attribute("data-state", "error");
            self.cancel_job(JobKind::Map);
            self.cancel_job(JobKind::Robust);
            return;
        }
        self.set_text("map-error", "");
        let same = {
            let inner = self.inner.borrow();
            inner.design.cells.key == key || inner.off.posted.current(JobKind::Map).is_some_and(|c| c.job.key == key)
        };
        if !same {
            self.inner.borrow_mut().design.cells.restart(&req, &key);
            let id = self.post_job(key, JobSpec::Map { req: req.clone() }, vec![(req.mode, sc.to_json())]);
            let _ = canvas.set_attribute("data-posted", &id.to_string());
            let _ = canvas.set_attribute("data-job", "");
            let _ = canvas.set_attribute("data-state", "pending");
            let _ = canvas.set_attribute("data-cells-done", "0");
            let _ = canvas.set_attribute("data-coarse", "false");
            self.set_map_status(0, req.x.n * req.y.n);
        }
        self.request_robust(&req);
        self.draw_map();
    }

    fn request_robust(&self, req: &MapRequest) {
        let (rr, key, sc) = {
            let inner = self.inner.borrow();
            let rr = robust_request(&inner.st, req);
            let key = rr.key(&inner.st);
            (rr, key, req.scenario(&inner.st))
        };
        let same = {
            let inner = self.inner.borrow();
            inner.design.robust_key == key
                || inner.off.posted.current(JobKind::Robust).is_some_and(|c| c.job.key == key)
        };
        if same {
            return;
        }
        self.inner.borrow_mut().design.robust_key = String::new();
        let target = el(&self.doc, "map-robust");
        if rr.p.id == "zg" {
            self.cancel_job(JobKind::Robust);
            self.set_text("map-robust", "Robust range: the map's y parameter is Zg itself, which the robust range runs over; choose another y parameter.");
            if let Ok(t) = target {
                let _ = t.set_attribute("data-state", "none");
            }
            return;
        }
        self.set_text("map-robust", "Robust range: computing\u{2026}");
        if let Ok(t) = target {
            let _ = t.set_attribute("data-state", "pending");
        }
        let mode = rr.mode;
        self.post_job(key, JobSpec::Robust { req: rr }, vec![(mode, sc.to_json())]);
    }

    /// Writes the request into the map card's selects and boxes.
    fn write_map_controls(&self, req: &MapRequest) {
        let (modes, axes) = map_options(&self.inner.borrow().st);
        // The options as last written (reading a select's innerHTML back
        // serialises its DOM on every input).
        let options = format!("{modes}|{axes}");
        let fresh = std::mem::replace(&mut self.inner.borrow_mut().design.options, options.clone()) != options;
        let inner = self.inner.borrow();
        for (id, html, value) in [
            ("map-mode", &modes, req.mode.to_string()),
            ("map-x", &axes, req.x.id.clone()),
            ("map-y", &axes, req.y.id.clone()),
        ] {
            if let Some(s) = self.select(id) {
                if fresh && s.inner_html() != *html {
                    s.set_inner_html(html);
                }
                if s.value() != value {
                    s.set_value(&value);
                }
            }
        }
        if let Some(s) = self.select("map-metric") {
            s.set_value(if inner.design.choice.colour_by == Some(ColourBy::MinDamping) { "zeta" } else { "re" });
        }
        for (id, v) in
            [("map-x-from", req.x.from), ("map-x-to", req.x.to), ("map-y-from", req.y.from), ("map-y-to", req.y.to)]
        {
            if let Some(i) = self.input(id) {
                if self.doc.active_element().map(|a| a.id()) != Some(id.to_string()) {
                    i.set_value(&fmt_num(v));
                }
            }
        }
    }

    fn on_map_select(&self, id: &str) {
        let Some(v) = self.select(id).map(|s| s.value()) else { return };
        let which = match id {
            "map-mode" => MapSelect::Mode,
            "map-x" => MapSelect::X,
            "map-y" => MapSelect::Y,
            _ => MapSelect::Metric,
        };
        let again = {
            let mut inner = self.inner.borrow_mut();
            let Inner { st, design, .. } = &mut *inner;
            design.choice.select(st, which, &v)
        };
        if again {
            self.request_map();
        } else if which == MapSelect::Metric {
            self.draw_map();
        }
        self.write_url();
    }

    fn on_map_range(&self) {
        let read = |id: &str, ax: &str| -> Result<f64, String> {
            let text = self.input(id).map(|i| i.value()).unwrap_or_default();
            match param_by_id(ax) {
                Some(p) => parse_number(&text, p.num()),
                None => Err("no such parameter".into()),
            }
        };
        let req = {
            let mut inner = self.inner.borrow_mut();
            Self::map_request_now(&mut inner)
        };
        let vals = (
            read("map-x-from", &req.x.id),
            read("map-x-to", &req.x.id),
            read("map-y-from", &req.y.id),
            read("map-y-to", &req.y.id),
        );
        match vals {
            (Ok(a), Ok(b), Ok(c), Ok(d)) => {
                let set = {
                    let mut inner = self.inner.borrow_mut();
                    let Inner { st, design, .. } = &mut *inner;
                    design.choice.set_ranges(st, (a, b), (c, d))
                };
                match set {
                    Ok(()) => {
                        self.request_map();
                        self.write_url();
                    }
                    Err(e) => self.set_text("map-error", &e),
                }
            }
            (Err(e), ..) | (_, Err(e), ..) | (_, _, Err(e), _) | (.., Err(e)) => self.set_text("map-error", &e),
        }
    }

    /// A click on the map sets both controls to the point clicked.
    fn on_map_click(&self, e: web_sys::Event) {
        let (Some(canvas), Ok(me)) = (self.canvas("stability-map"), e.dyn_into::<MouseEvent>()) else { return };
        let ratio = if canvas.client_width() > 0 { canvas.width() as f64 / canvas.client_width() as f64 } else { 1.0 };
        let (px, py) = (me.offset_x() as f64 * ratio, me.offset_y() as f64 * ratio);
        let (frame, req) = {
            let inner = self.inner.borrow();
            (inner.design.frame, inner.design.choice.req.clone())
        };
        let (Some(frame), Some(req)) = (frame, req) else { return };
        let Some((x, y)) = frame.value_at(px, py) else { return };
        self.set_controls(&[(&req.x.id, x), (&req.y.id, y)]);
    }

    /// Sets controls by id (each value rounded to 4 significant digits and
    /// kept in its control's range), if the scenario stays valid; then
    /// everything redraws and the URL follows.
    pub(super) fn set_controls(&self, values: &[(&str, f64)]) {
        let set = set_controls(&self.inner.borrow().st, values);
        let affects = match set {
            Ok((st, affects)) => {
                self.inner.borrow_mut().st = st;
                affects
            }
            Err(e) => return self.set_text("map-error", &e),
        };
        self.set_text("map-error", "");
        self.refresh_controls(None);
        self.recompute(affects);
        self.schedule_deferred();
    }

    /// A fresh map slice: into the grid, then redraw.
    pub(super) fn map_result(&self, id: f64, error: Option<String>, data: &[f64]) {
        let canvas = self.canvas("stability-map");
        if let Some(e) = error {
            self.set_text("map-error", &format!("The map could not be computed: {e}"));
            if let Some(c) = &canvas {
                let _ = c.set_attribute("data-state", "error");
            }
            return;
        }
        let slice = match decode_map(data) {
            Ok(s) => s,
            Err(e) => return self.set_text("map-error", &e),
        };
        let coarse = slice.coarse;
        let (coarse_ms, done, total) = {
            let mut inner = self.inner.borrow_mut();
            let posted = inner.off.posted.current(JobKind::Map).map_or(f64::NAN, |c| c.posted_at);
            let d = &mut inner.design;
            d.cells.take(id, slice);
            (coarse.then(|| performance_now() - posted), d.cells.cells_done, d.cells.total(d.choice.req.as_ref()))
        };
        if let Some(c) = &canvas {
            let _ = c.set_attribute("data-state", "running");
            let _ = c.set_attribute("data-job", &id.to_string());
            let _ = c.set_attribute("data-cells-done", &done.to_string());
            if let Some(ms) = coarse_ms {
                let _ = c.set_attribute("data-coarse", "true");
                let _ = c.set_attribute("data-coarse-ms", &format!("{ms:.1}"));
            }
        }
        self.set_map_status(done, total);
        self.draw_map();
    }

    pub(super) fn map_done(&self, ms: f64) {
        if let Some(c) = self.canvas("stability-map") {
            let _ = c.set_attribute("data-state", "done");
            let _ = c.set_attribute("data-full-ms", &format!("{ms:.1}"));
        }
        let (done, total) = {
            let inner = self.inner.borrow();
            let d = &inner.design;
            (d.cells.cells_done, d.cells.total(d.choice.req.as_ref()))
        };
        if let Some(p) = self.doc.get_element_by_id("map-progress") {
            let _ = p.toggle_attribute_with_force("hidden", true);
        }
        self.set_text("map-status-text", &format!("{done} of {total} cells in {ms:.0} ms"));
    }

    fn set_map_status(&self, done: usize, total: usize) {
        if let Some(p) = self.doc.get_element_by_id("map-progress") {
            let _ = p.toggle_attribute_with_force("hidden", false);
            let _ = p.set_attribute("max", &total.max(1).to_string());
            let _ = p.set_attribute("value", &done.to_string());
        }
        let text = if done == 0 {
            "computing the coarse map\u{2026}".to_string()
        } else {
            format!("{done} of {total} cells\u{2026}")
        };
        self.set_text("map-status-text", &text);
    }

    /// A fresh robust range.
    pub(super) fn robust_result(&self, error: Option<String>, data: &[f64]) {
        let target = el(&self.doc, "map-robust");
        let (text, ranges, key) = {
            let inner = self.inner.borrow();
            let Some(req) = &inner.design.choice.req else { return };
            let key = robust_request(&inner.st, req).key(&inner.st);
            let r = decode_robust(data);
            let ranges = if error.is_some() { String::new() } else { serde_json::json!(r).to_string() };
            (robust_text(&inner.st, req, error.as_deref().map_or(Ok(&r), Err)), ranges, key)
        };
        self.inner.borrow_mut().design.robust_key = key;
        self.set_text("map-robust", &text);
        if let Ok(t) = target {
            let _ = t.set_attribute("data-state", "done");
            let _ = t.set_attribute("data-ranges", &ranges);
        }
    }

    /// Draws the map on screen: full rows where computed, the coarse grid
    /// (nearest cell) elsewhere, pending where neither is in. An input that
    /// only moves the current point redraws the marker alone (the cells'
    /// image and its boundary count are cached).
    pub(super) fn draw_map(&self) {
        let Some(canvas) = self.canvas("stability-map") else { return };
        let (req, current) = {
            let inner = self.inner.borrow();
            let Some(req) = inner.design.choice.req.clone() else { return };
            let current = map_current(&inner.st, &req);
            (req, current)
        };
        let t0 = performance_now();
        let res = self.draw_map_cached(&canvas, &req, current);
        match res {
            Ok(f) => {
                let v = format!(
                    "{},{},{},{},{},{},{},{}",
                    f.x_px.0, f.x_px.1, f.y_px.0, f.y_px.1, f.x.0, f.x.1, f.y.0, f.y.1
                );
                set_changed(&canvas, "data-frame", &v);
                self.inner.borrow_mut().design.frame = Some(f)
            }
            Err(e) => self.set_text("map-error", &format!("The map could not be drawn: {}.", super::js_text(&e))),
        }
        set_changed(&canvas, "data-x", &req.x.id);
        set_changed(&canvas, "data-y", &req.y.id);
        set_changed(&canvas, "data-mode", Mode::PAPER[req.mode].0);
        set_changed(&canvas, "data-cells", &(req.x.n * req.y.n).to_string());
        set_changed(&canvas, "data-x-range", &format!("{},{}", fmt_num(req.x.from), fmt_num(req.x.to)));
        set_changed(&canvas, "data-y-range", &format!("{},{}", fmt_num(req.y.from), fmt_num(req.y.to)));
        set_changed(&canvas, "data-current", &format!("{},{}", fmt_num(current.0), fmt_num(current.1)));
        let segments = self.inner.borrow().design.segments;
        set_changed(&canvas, "data-segments", &segments.to_string());
        let _ = canvas.set_attribute("data-draw-ms", &format!("{:.1}", performance_now() - t0));
        self.write_boundary_line();
    }

    /// Draws the map of `req` but its marker from a cached image (one with
    /// the "current point off the map" legend and one without; redrawn when
    /// the cells, the request, the colouring or the size change), then the
    /// marker at `current` over it: moving a control redraws only the
    /// marker.
    fn draw_map_cached(
        &self,
        canvas: &HtmlCanvasElement,
        req: &MapRequest,
        current: (f64, f64),
    ) -> Result<MapFrame, JsValue> {
        let ratio = fit_canvas(canvas) * plot_scale();
        let (w, h) = (canvas.width(), canvas.height());
        let inside = |f: &MapFrame, (x, y): (f64, f64)| {
            x.is_finite() && y.is_finite() && (f.x.0..=f.x.1).contains(&x) && (f.y.0..=f.y.1).contains(&y)
        };
        let (key, on_map, cached) = {
            let inner = self.inner.borrow();
            let d = &inner.design;
            let on_map = d.frame.is_some_and(|f| inside(&f, current));
            let colour_by = d.choice.colour_by.unwrap_or(ColourBy::MaxRe);
            let key = format!(
                "{}|{w}x{h}|{ratio}|{colour_by:?}|{req:?}|{}|{}",
                d.cells.version,
                axis_label(&inner.st, &req.x.id),
                axis_label(&inner.st, &req.y.id)
            );
            let cached =
                d.images[on_map as usize].as_ref().filter(|i| i.key == key).map(|i| (i.canvas.clone(), i.frame));
            (key, on_map, cached)
        };
        let (bg, frame) = match cached {
            Some(c) => c,
            None => {
                let (plot, bg) = {
                    let mut inner = self.inner.borrow_mut();
                    let Inner { st, design: d, .. } = &mut *inner;
                    let plot = map_plot(st, &d.choice, &d.cells, req);
                    let bg = d.images[on_map as usize].as_ref().map(|i| i.canvas.clone());
                    (plot, bg)
                };
                let bg = match bg {
                    Some(b) => b,
                    None => self.doc.create_element("canvas")?.dyn_into()?,
                };
                let segments = zero_contour(&plot.xs, &plot.ys, |ix, iy| match plot.cells[iy][ix] {
                    MapCell::Value { max_re, .. } => Some(max_re),
                    _ => None,
                })
                .len();
                bg.set_width(w);
                bg.set_height(h);
                let p =
                    StabilityMapPlot { pixel_ratio: ratio, current_legend_only: true, current: Some(current), ..plot };
                let f = draw_raw(&bg, ratio, |area, _| draw_stability_map(area, &p))?;
                let mut inner = self.inner.borrow_mut();
                inner.design.segments = segments;
                inner.design.images[on_map as usize] = Some(MapImage { key, canvas: bg.clone(), frame: f });
                (bg, f)
            }
        };
        let ctx = canvas
            .get_context("2d")?
            .and_then(|c| c.dyn_into::<web_sys::CanvasRenderingContext2d>().ok())
            .ok_or_else(|| JsValue::from_str("the canvas has no 2D context"))?;
        ctx.clear_rect(0.0, 0.0, w as f64, h as f64);
        ctx.draw_image_with_html_canvas_element(&bg, 0.0, 0.0)?;
        if let Some((x, y)) = Some(current).filter(|&c| inside(&frame, c)) {
            let px =
                frame.x_px.0 as f64 + (x - frame.x.0) / (frame.x.1 - frame.x.0) * (frame.x_px.1 - frame.x_px.0) as f64;
            let py =
                frame.y_px.1 as f64 - (y - frame.y.0) / (frame.y.1 - frame.y.0) * (frame.y_px.1 - frame.y_px.0) as f64;
            let k = ratio.clamp(0.5, 4.0);
            let r = (6.0 * k).round();
            ctx.begin_path();
            ctx.arc(px, py, r, 0.0, std::f64::consts::TAU)?;
            ctx.set_fill_style_str("#ffffff");
            ctx.fill();
            ctx.set_line_width((2.0 * k).round());
            ctx.set_stroke_style_str("#000000");
            ctx.stroke();
            ctx.begin_path();
            ctx.arc(px, py, (r / 3.0).max(1.0), 0.0, std::f64::consts::TAU)?;
            ctx.set_fill_style_str("#000000");
            ctx.fill();
        }
        Ok(frame)
    }

    /// `#map-boundary`: where the boundary crosses the row of the current
    /// y value, now and before the last change.
    fn write_boundary_line(&self) {
        let text = {
            let inner = self.inner.borrow();
            let Some(req) = &inner.design.choice.req else { return };
            inner.design.cells.boundary_sentence(&inner.st, req)
        };
        if let Some(text) = text {
            self.set_text("map-boundary", &text);
        }
    }

    /// The selected pole's parameters, ranked by how far a 100 % raise
    /// moves its real part: asked of the worker (a `pole-sens` job) when
    /// the pole or the model changes, so an input does not wait for it; the
    /// ranking on screen stays, `data-state="pending"`, until the new one
    /// comes ([`Self::pole_sens_result`]).
    pub(super) fn draw_pole_sens(&self) {
        let Some(target) = self.doc.get_element_by_id("pole-sens") else { return };
        // Where the pole map's plotting area is (backend pixels and its
        // ranges, 1/s and Hz), so tests can click a given pole.
        if let Some(f) = self.inner.borrow().frame {
            let r = f.ranges;
            let v = format!(
                "{},{},{},{},{},{},{},{}",
                f.x_px.0, f.x_px.1, f.y_px.0, f.y_px.1, r.re.0, r.re.1, r.im_hz.0, r.im_hz.1
            );
            set_changed(&self.pole, "data-frame", &v);
        }
        let (key, i, z, json) = {
            let inner = self.inner.borrow();
            let Some((i, z)) = inner.selected else {
                drop(inner);
                self.cancel_job(JobKind::PoleSens);
                self.inner.borrow_mut().design.sens_key.clear();
                target.set_inner_html("");
                let _ = target.set_attribute("data-key", "");
                let _ = target.set_attribute("data-state", "none");
                return;
            };
            let key = ranking_key(&inner.st, i, z);
            if key == inner.design.sens_key || inner.off.posted.on_its_way(JobKind::PoleSens, &key) {
                return;
            }
            (key, i, Complex64::new(z.re, z.im.abs()), inner.st.scenario(Mode::PAPER[i].1).to_json())
        };
        let _ = target.set_attribute("data-state", "pending");
        self.post_job(key, JobSpec::PoleSens { re: z.re, im: z.im }, vec![(i, json)]);
    }

    /// The key of the ranking the selected pole calls for ("" when no pole
    /// is selected).
    pub(super) fn pole_sens_key_now(inner: &Inner) -> String {
        inner.selected.map_or(String::new(), |(i, z)| ranking_key(&inner.st, i, z))
    }

    /// A fresh ranking of the selected pole (`ms`: the worker's own time).
    pub(super) fn pole_sens_result(&self, key: String, ranking: Result<PoleRanking, String>, ms: f64) {
        let Some(target) = self.doc.get_element_by_id("pole-sens") else { return };
        let Some((i, z)) = self.inner.borrow().selected else { return };
        let name = Mode::PAPER[i].0;
        let (html, top) = match ranking {
            Err(e) => (ranking_error_html(&e), None),
            Ok(r) => (ranking_html(name, &ranked_rows(&r)), r.top),
        };
        target.set_inner_html(&html);
        let _ = target.set_attribute("data-key", &format!("{name}|{:.6}|{:.6}", z.re, z.im.abs()));
        let _ = target.set_attribute("data-ms", &format!("{ms:.2}"));
        let _ = target.set_attribute("data-top", &top.unwrap_or_default());
        let _ = target.set_attribute("data-state", "done");
        self.inner.borrow_mut().design.sens_key = key;
    }

    /// A ranked parameter clicked: bring its control into view and focus it.
    fn on_sens_click(&self, e: web_sys::Event) {
        let Some(t) = e.target().and_then(|t| t.dyn_into::<web_sys::Element>().ok()) else { return };
        let Some(b) = t.closest("[data-focus]").ok().flatten() else { return };
        let Some(id) = b.get_attribute("data-focus") else { return };
        let Some(n) = self.doc.get_element_by_id(&format!("{id}-number")) else { return };
        if let Ok(Some(d)) = n.closest("details") {
            let _ = d.set_attribute("open", "");
        }
        n.scroll_into_view();
        if let Ok(h) = n.dyn_into::<web_sys::HtmlElement>() {
            let _ = h.focus();
        }
    }
}
