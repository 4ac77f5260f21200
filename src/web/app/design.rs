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
//! `data-ms` (the computation), `data-top` (the top parameter's path) and
//! one `li[data-param][data-re]` per ranked parameter (with `data-kind`,
//! `data-advice`: raise / lower / at-max / at-min / switch / none, and
//! `data-to` with a `button.sens-try` where "try it" is offered), the
//! toggle `#sens-all` (the grid, ratings and switches too), and after a
//! "try it" a `.sens-try-out` with `data-from`, `data-to`,
//! `data-predicted`, `data-actual` (`re,im`, 1/s) and `data-unstable`
//! (modes the step made unstable); `#map-robust` has
//! `data-state` and `data-ranges` (JSON, control units); `#map-readout`
//! (the cell under the pointer, [`crate::page::design_text::MapReadout`])
//! has `data-cell` (`ix,iy`), `data-x`, `data-y`, `data-verdict` and, for
//! a computed cell, `data-max-re`, `data-zeta`, `data-hz`, `data-zeta-hz`,
//! and, once found (the pointer rests [`LEADER_AFTER_MS`] on the cell),
//! `data-lead` (`device|state`).

use super::map_image::{pointer_on, write_readout, MapImage};
use super::{fmt_num, App, Inner};
use crate::model::mode::Mode;
use crate::page::design::{param_by_id, MapRequest};
use crate::page::design_text::{
    axis_label, design_map_readout, map_options, map_plot, ranking_error_html, ranking_html_in, robust_text, try_html,
};
use crate::page::design_view::{
    map_current, ranking_key, ranking_rows, robust_request, set_controls, try_step, MapCells, MapChoice, MapPointer,
    MapSelect, PoleSens, RankedRow, TryOutcome,
};
use crate::page::input::parse_number;
use crate::page::jobs::{decode_map, decode_robust, JobKind, JobSpec};
use crate::page::map_redraw::{MapRedraw, Redraw};
use crate::plot::stability_map::{ColourBy, StabilityMapPlot};
use crate::web::dom::{by_id, el, on, on_event, performance_now, set_options};
use num_complex::Complex64;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, HtmlInputElement, HtmlSelectElement};

/// The state a "try it" outcome is of: the model and Zg (a step of Zg is
/// a step too).
fn try_key(st: &crate::page::state::PageState) -> String {
    format!("{}|{}", st.model_key(), st.sc.zg)
}

/// The design aids on the page: what the user asked for, the cells on
/// screen, and what only the page holds (the map's frame and cached image).
#[derive(Default)]
pub(super) struct DesignView {
    choice: MapChoice,
    cells: MapCells,
    /// The map's cached image and frame.
    image: MapImage,
    /// The map's plot (every cell) as last built, with what it was built
    /// from: an input that changes neither the cells nor the axes only
    /// moves the marker, so it reuses it.
    plot_cache: Option<(String, std::rc::Rc<StabilityMapPlot>)>,
    robust_key: String,
    /// The ranking on screen: its key.
    sens_key: String,
    /// The worker's last sensitivities, with their [`ranking_key`].
    sens_numbers: Option<(String, PoleSens)>,
    /// Whether the ranking shows the grid, ratings and switches too
    /// (`#sens-all`).
    sens_all: bool,
    /// The ranking on screen: its rows and the pole (mode, eigenvalue with
    /// `Im >= 0`) they are of, for "try it".
    sens_rows: Vec<RankedRow>,
    sens_pole: Option<(usize, Complex64)>,
    /// The last "try it": the state's [`try_key`] after it, and its outcome.
    last_try: Option<(String, TryOutcome)>,
    /// The pointer over the map: the cell read out (`#map-readout`) and
    /// the point tapped (what `#map-readout-set` sets).
    pointer: MapPointer,
    /// When the card redraws while slices come in.
    redraw: MapRedraw,
    /// The map job the state calls for waits for the run of inputs to end
    /// ([`crate::page::queue::HelperHold::in_run`]; the robust range's
    /// does too, [`App::request_robust`] finds it missing then), and
    /// whether a timer to post them is set.
    map_waiting: bool,
    posts_timer: bool,
}

/// How long the pointer rests on a cell before the page finds who leads
/// its mode (one eigen-decomposition with eigenvectors on the main thread:
/// ~1 ms for one inverter, more for a network), ms.
pub(super) const LEADER_AFTER_MS: i32 = 40;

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
        on_event(&canvas, "pointerdown", move |e| a.on_map_pointer(e, true))?;
        let a = app.clone();
        on_event(&canvas, "pointermove", move |e| a.on_map_pointer(e, false))?;
        let a = app.clone();
        on_event(&canvas, "pointerleave", move |e| a.on_map_leave(e))?;
        if let Some(b) = doc.get_element_by_id("map-readout-set") {
            let a = app.clone();
            on(b.as_ref(), "click", move || a.on_map_readout_set())?;
        }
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

    /// The map request the state calls for now, its key and its scenario.
    fn map_job_now(&self) -> (MapRequest, String, crate::model::scenario::Scenario) {
        let mut inner = self.inner.borrow_mut();
        let req = Self::map_request_now(&mut inner);
        let (key, sc) = (req.key(&inner.st), req.scenario(&inner.st));
        (req, key, sc)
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
        let (req, key, sc) = self.map_job_now();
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
        // During a run of inputs (a drag, presets stepped through) the jobs
        // wait for its end: the workers hold them anyway, the next input
        // supersedes them, and posting them cost every input of the run.
        let wait = self.inner.borrow().off.hold.in_run();
        if !same {
            self.inner.borrow_mut().design.cells.restart(&req, &key);
            let _ = canvas.set_attribute("data-state", "pending");
            let _ = canvas.set_attribute("data-cells-done", "0");
            let _ = canvas.set_attribute("data-coarse", "false");
            self.set_map_status(0, req.x.n * req.y.n);
            if wait {
                self.cancel_job(JobKind::Map);
                self.inner.borrow_mut().design.map_waiting = true;
                self.post_jobs_later();
            } else {
                self.inner.borrow_mut().design.map_waiting = false;
                self.post_map(&canvas, &req, key, &sc);
            }
        }
        self.request_robust(&req, wait);
        // A map over new axes has nothing to show until its coarse grid
        // comes (tens of ms): the old map stays on screen until then, not a
        // blank one, and the input (a preset moving the Zg sweep) does not
        // pay for drawing it. Over the same axes the held cells and the
        // moved marker are drawn from the cache.
        let blank = {
            let d = &self.inner.borrow().design;
            !same && !d.cells.held() && d.image.frame.is_some()
        };
        if !blank {
            self.draw_map();
        }
    }

    /// Posts the map job for `req` (under `key`) and marks the card pending.
    fn post_map(
        &self,
        canvas: &web_sys::HtmlCanvasElement,
        req: &MapRequest,
        key: String,
        sc: &crate::model::scenario::Scenario,
    ) {
        let id = self.post_job(key, JobSpec::Map { req: req.clone() }, vec![(req.mode, sc.compact_json())]);
        let _ = canvas.set_attribute("data-posted", &id.to_string());
        let _ = canvas.set_attribute("data-job", "");
    }

    /// Sets the timer that posts the map and robust jobs once the run of
    /// inputs has ended (unless it is set).
    fn post_jobs_later(&self) {
        if !std::mem::replace(&mut self.inner.borrow_mut().design.posts_timer, true) {
            Self::post_jobs_in(crate::page::queue::HelperHold::HOLD_MS);
        }
    }

    fn post_jobs_in(ms: f64) {
        App::later(ms.ceil() as i32, |app| app.post_waiting_jobs());
    }

    /// The timer of [`Self::post_jobs_later`]: once no input came for the
    /// hold's time, the map (if it waits) and the robust range the state
    /// calls for now.
    fn post_waiting_jobs(&self) {
        if let Some(ms) = self.inner.borrow().off.hold.quiet_for(performance_now()) {
            return Self::post_jobs_in(ms);
        }
        let map_waiting = {
            let d = &mut self.inner.borrow_mut().design;
            d.posts_timer = false;
            std::mem::replace(&mut d.map_waiting, false)
        };
        let Some(canvas) = self.canvas("stability-map") else { return };
        let (req, key, sc) = self.map_job_now();
        if req.check().is_err() {
            return;
        }
        if map_waiting {
            if self.inner.borrow().design.cells.key != key {
                self.inner.borrow_mut().design.cells.restart(&req, &key);
            }
            self.post_map(&canvas, &req, key, &sc);
        }
        self.request_robust(&req, false);
    }

    /// Asks for the robust range the state calls for unless it is on
    /// screen or on its way; `wait`: during a run of inputs, later
    /// ([`Self::post_jobs_later`]).
    fn request_robust(&self, req: &MapRequest, wait: bool) {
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
        if wait {
            self.cancel_job(JobKind::Robust);
            return self.post_jobs_later();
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
        self.post_job(key, JobSpec::Robust { req: rr }, vec![(mode, sc.compact_json())]);
    }

    /// Writes the request into the map card's selects and boxes.
    fn write_map_controls(&self, req: &MapRequest) {
        let inner = self.inner.borrow();
        let st = &inner.st;
        let (modes, axes) = map_options(st);
        for (id, html, value) in [
            ("map-mode", &modes, req.mode.to_string()),
            ("map-x", &axes, req.x.id.clone()),
            ("map-y", &axes, req.y.id.clone()),
        ] {
            if let Some(s) = self.select(id) {
                set_options(&s, html);
                // Setting a select's value makes it look its options up
                // (on every input of the page): only when it changes.
                if s.value() != value {
                    s.set_value(&value);
                }
            }
        }
        if let Some(s) = self.select("map-metric") {
            let v = if inner.design.choice.colour_by == Some(ColourBy::MinDamping) { "zeta" } else { "re" };
            if s.value() != v {
                s.set_value(v);
            }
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

    /// The pointer on the map ([`MapPointer`]): moving reads the cell
    /// under it out (nothing else is drawn); a mouse click also sets both
    /// controls; a tap only reads the cell out.
    fn on_map_pointer(&self, e: web_sys::Event, down: bool) {
        let Some(canvas) = self.canvas("stability-map") else { return };
        let Some(((px, py), touch)) = pointer_on(&canvas, &e) else { return };
        let (act, req) = {
            let mut inner = self.inner.borrow_mut();
            let d = &mut inner.design;
            let (Some(frame), Some(req)) = (d.image.frame, d.choice.req.clone()) else { return };
            (d.pointer.event(&req.x.values(), &req.y.values(), frame.value_at(px, py), down, touch), req)
        };
        if act.rewrite {
            self.write_map_readout();
        }
        if let Some((x, y)) = act.set {
            self.set_controls(&[(&req.x.id, x), (&req.y.id, y)]);
        }
    }

    /// The pointer left the map.
    fn on_map_leave(&self, e: web_sys::Event) {
        let Some(canvas) = self.canvas("stability-map") else { return };
        let touch = pointer_on(&canvas, &e).is_some_and(|p| p.1);
        if self.inner.borrow_mut().design.pointer.leave(touch) {
            self.write_map_readout();
        }
    }

    /// `#map-readout-set`: both controls set to the point tapped.
    fn on_map_readout_set(&self) {
        let (req, tapped) = {
            let inner = self.inner.borrow();
            (inner.design.choice.req.clone(), inner.design.pointer.tapped)
        };
        if let (Some(req), Some((x, y))) = (req, tapped) {
            self.set_controls(&[(&req.x.id, x), (&req.y.id, y)]);
        }
    }

    /// `#map-readout`: the cell read out, as the cells on screen show it.
    fn write_map_readout(&self) {
        let (readout, touch) = {
            let inner = self.inner.borrow();
            let d = &inner.design;
            let r = match (&d.choice.req, d.pointer.hover) {
                (Some(req), Some((ix, iy))) => design_map_readout(&inner.st, &d.choice, &d.cells, req, ix, iy),
                _ => None,
            };
            (r, d.pointer.touch)
        };
        write_readout(&self.doc, "map", readout.as_ref(), touch);
        let ask = {
            let d = &mut self.inner.borrow_mut().design;
            d.cells.ask_leader(d.pointer.hover)
        };
        if ask {
            App::later(LEADER_AFTER_MS, |app| app.find_map_leader());
        }
    }

    /// Finds who leads the mode of the cell under the pointer (if it is
    /// still wanted) and reads the cell out again.
    fn find_map_leader(&self) {
        let found = {
            let mut inner = self.inner.borrow_mut();
            let Inner { st, design: d, .. } = &mut *inner;
            match (&d.choice.req, d.cells.leader_due(d.pointer.hover)) {
                (Some(req), Some((ix, iy))) => {
                    let leading = req.leader(st, ix, iy);
                    d.cells.set_leader(d.cells.job, (ix, iy), leading);
                    true
                }
                _ => false,
            }
        };
        if found {
            self.write_map_readout();
        }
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
        let (coarse_ms, done, first) = {
            let mut inner = self.inner.borrow_mut();
            let posted = inner.off.posted.current(JobKind::Map).map_or(f64::NAN, |c| c.posted_at);
            let wants_coarse = inner.design.choice.req.as_ref().is_some_and(|r| r.coarse > 0);
            // Rows a helper worker sent before the first worker's coarse
            // grid wait for it: the coarse grid is what shows first.
            if !coarse && wants_coarse && (inner.design.cells.coarse.is_none() || inner.design.cells.job != id) {
                inner.off.early_map.keep(JobKind::Map, id, slice);
                return;
            }
            let d = &mut inner.design;
            let first = coarse || d.cells.job != id;
            d.cells.take(id, slice);
            (coarse.then(|| performance_now() - posted), d.cells.cells_done, first)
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
        let redraw = self.inner.borrow_mut().design.redraw.on_slice(performance_now(), first);
        if coarse && self.inner.borrow().off.early_map.any(JobKind::Map) {
            // The rows that waited go in on the next task, after the coarse
            // grid has been drawn on its own (or sooner, if the job's end
            // comes first: `map_done` flushes them).
            App::later(0, move |app| app.flush_early_map(id));
        }
        match redraw {
            Redraw::Now => self.draw_map_slices(),
            Redraw::After(ms) => App::later(ms, |app| {
                if app.inner.borrow_mut().design.redraw.on_timer() {
                    app.draw_map_slices();
                }
            }),
            Redraw::Waiting => {}
        }
    }

    /// The card as the cells now are: the map, its progress and the
    /// readout of the cell under the pointer.
    fn draw_map_slices(&self) {
        let (done, total) = {
            let inner = self.inner.borrow();
            let d = &inner.design;
            (d.cells.cells_done, d.cells.total(d.choice.req.as_ref()))
        };
        self.set_map_status(done, total);
        self.draw_map();
        if self.inner.borrow().design.pointer.hover.is_some() {
            self.write_map_readout();
        }
    }

    /// The rows of job `id` that came before its coarse grid, into the
    /// cells (once: taken from the queue).
    fn flush_early_map(&self, id: f64) {
        let early = self.inner.borrow_mut().off.early_map.take(JobKind::Map, id);
        let fresh = self.inner.borrow().off.posted.current(JobKind::Map).is_some_and(|c| c.job.id == id);
        for s in early.into_iter().filter(|_| fresh) {
            self.map_result(id, None, &s.encode());
        }
    }

    pub(super) fn map_done(&self, ms: f64) {
        // Rows still waiting for a task go in first: after `done` they
        // would set the card running again (seen in WebKit: a map that
        // never said done).
        let id = self.inner.borrow().off.posted.current(JobKind::Map).map(|c| c.job.id);
        if let Some(id) = id {
            self.flush_early_map(id);
        }
        if self.inner.borrow().design.redraw.on_done() {
            self.draw_map_slices();
        }
        if let Some(c) = self.canvas("stability-map") {
            let _ = c.set_attribute("data-state", "done");
            let _ = c.set_attribute("data-full-ms", &format!("{ms:.1}"));
        }
        let (done, total) = {
            let inner = self.inner.borrow();
            let d = &inner.design;
            (d.cells.cells_done, d.cells.total(d.choice.req.as_ref()))
        };
        self.write_map_finished("map", done, total, ms);
    }

    /// A map card's progress (`{card}-progress`) hidden and its status line
    /// (`{card}-status-text`) saying how many cells took how long; `card`
    /// is `map` (four-mode view) or `net-map` (network view).
    pub(super) fn write_map_finished(&self, card: &str, done: usize, total: usize, ms: f64) {
        if let Some(p) = self.doc.get_element_by_id(&format!("{card}-progress")) {
            let _ = p.toggle_attribute_with_force("hidden", true);
        }
        self.set_text(&format!("{card}-status-text"), &format!("{done} of {total} cells in {ms:.0} ms"));
    }

    fn set_map_status(&self, done: usize, total: usize) {
        self.write_map_progress("map", done, total);
    }

    /// A map card's progress bar and status line while its cells come in
    /// (`card` as in [`Self::write_map_finished`]).
    pub(super) fn write_map_progress(&self, card: &str, done: usize, total: usize) {
        if let Some(p) = self.doc.get_element_by_id(&format!("{card}-progress")) {
            let _ = p.toggle_attribute_with_force("hidden", false);
            let _ = p.set_attribute("max", &total.max(1).to_string());
            let _ = p.set_attribute("value", &done.to_string());
        }
        let text = if done == 0 {
            "computing the coarse map\u{2026}".to_string()
        } else {
            format!("{done} of {total} cells\u{2026}")
        };
        self.set_text(&format!("{card}-status-text"), &text);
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
    /// (nearest cell) elsewhere, pending where neither is in.
    pub(super) fn draw_map(&self) {
        let t_start = performance_now();
        let Some(canvas) = self.canvas("stability-map") else { return };
        let plot = {
            let mut inner = self.inner.borrow_mut();
            let Inner { st, design: d, .. } = &mut *inner;
            let Some(req) = &d.choice.req else { return };
            // The cells' version, not their key: a map restarted over the
            // same axes holds the old cells on screen (same version) and
            // must not rebuild the plot on every input.
            let key = format!(
                "{}|{:?}|{req:?}|{}|{}",
                d.cells.version,
                d.choice.colour_by,
                axis_label(st, &req.x.id),
                axis_label(st, &req.y.id)
            );
            match d.plot_cache.as_ref().filter(|(k, _)| *k == key) {
                Some((_, plot)) => {
                    let mut plot = StabilityMapPlot::clone(plot);
                    plot.current = Some(map_current(st, req));
                    plot
                }
                None => {
                    let plot = map_plot(st, &d.choice, &d.cells, req);
                    d.plot_cache = Some((key, std::rc::Rc::new(plot.clone())));
                    plot
                }
            }
        };
        let t0 = performance_now();
        let res = {
            let mut inner = self.inner.borrow_mut();
            let d = &mut inner.design;
            let cells = d.cells.version.to_string();
            d.image.draw(&self.doc, &canvas, &plot, &cells)
        };
        match res {
            Ok(f) => {
                let v = format!(
                    "{},{},{},{},{},{},{},{}",
                    f.x_px.0, f.x_px.1, f.y_px.0, f.y_px.1, f.x.0, f.x.1, f.y.0, f.y.1
                );
                let _ = canvas.set_attribute("data-frame", &v);
                let _ = canvas.set_attribute("data-segments", &f.segments.to_string());
            }
            Err(e) => self.set_text("map-error", &format!("The map could not be drawn: {}.", super::js_text(&e))),
        }
        let inner = self.inner.borrow();
        if let Some(req) = &inner.design.choice.req {
            let _ = canvas.set_attribute("data-x", &req.x.id);
            let _ = canvas.set_attribute("data-y", &req.y.id);
            let _ = canvas.set_attribute("data-mode", Mode::PAPER[req.mode].0);
            let _ = canvas.set_attribute("data-cells", &(req.x.n * req.y.n).to_string());
            let _ = canvas.set_attribute("data-x-range", &format!("{},{}", fmt_num(req.x.from), fmt_num(req.x.to)));
            let _ = canvas.set_attribute("data-y-range", &format!("{},{}", fmt_num(req.y.from), fmt_num(req.y.to)));
        }
        if let Some((x, y)) = plot.current {
            let _ = canvas.set_attribute("data-current", &format!("{},{}", fmt_num(x), fmt_num(y)));
        }
        let _ = canvas.set_attribute("data-draw-ms", &format!("{:.1}", performance_now() - t0));
        drop(inner);
        let now = performance_now();
        self.inner.borrow_mut().design.redraw.drawn(now, now - t_start);
        self.write_boundary_line();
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
    /// moves its real part; computed here (a few ms) only when the pole or
    /// the model changes.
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
            let _ = self.pole.set_attribute("data-frame", &v);
        }
        let (rkey, i, z, all) = {
            let inner = self.inner.borrow();
            let Some((i, z)) = inner.selected else {
                drop(inner);
                self.inner.borrow_mut().design.sens_key.clear();
                self.cancel_job(JobKind::Sens);
                target.set_inner_html("");
                let _ = target.set_attribute("data-key", "");
                let _ = target.set_attribute("data-state", "done");
                return;
            };
            let all = inner.design.sens_all;
            let rkey = ranking_key(&inner.st, i, z);
            if format!("{rkey}|{all}") == inner.design.sens_key {
                return;
            }
            (rkey, i, Complex64::new(z.re, z.im.abs()), all)
        };
        // The numbers come from the worker (a Jacobian per parameter: 1-14
        // ms, too long for an input's handler); the table on screen stays
        // until they are in. Numbers already in for this pole (the
        // `#sens-all` toggle) only make new rows.
        let cached = {
            let inner = self.inner.borrow();
            inner.design.sens_numbers.as_ref().filter(|(k, _)| *k == rkey).map(|(_, m)| m.clone())
        };
        if let Some(m) = cached {
            return self.show_ranking(rkey, i, z, all, Ok(m), None);
        }
        let json = {
            let inner = self.inner.borrow();
            (!inner.off.posted.on_its_way(JobKind::Sens, &rkey))
                .then(|| Mode::PAPER.get(i).map(|m| inner.st.scenario(m.1).compact_json()).unwrap_or_default())
        };
        if let Some(json) = json {
            self.post_job(rkey, JobSpec::Sens { re: z.re, im: z.im }, vec![(i, json)]);
        }
        let _ = target.set_attribute("data-state", "pending");
    }

    /// The worker's sensitivities for the selected pole (fresh: `key` is
    /// the selection's [`ranking_key`] now), into the ranking.
    pub(super) fn sens_result(&self, key: String, sens: Result<PoleSens, String>, ms: f64) {
        let (sel, all) = {
            let mut inner = self.inner.borrow_mut();
            if let Ok(m) = &sens {
                inner.design.sens_numbers = Some((key.clone(), m.clone()));
            }
            (inner.selected, inner.design.sens_all)
        };
        let Some((i, z)) = sel else { return };
        self.show_ranking(key, i, Complex64::new(z.re, z.im.abs()), all, sens, Some(ms));
    }

    /// The ranking of mode `i`'s pole `z` (`Im >= 0`) from its numbers, on
    /// screen (`ms`: the worker's time for them, when they are new).
    fn show_ranking(
        &self,
        rkey: String,
        i: usize,
        z: Complex64,
        all: bool,
        res: Result<PoleSens, String>,
        ms: Option<f64>,
    ) {
        let Some(target) = self.doc.get_element_by_id("pole-sens") else { return };
        let name = Mode::PAPER[i].0;
        // The last "try it", while the model is the one it made and this
        // is the pole it moved.
        let tried = {
            let inner = self.inner.borrow();
            inner
                .design
                .last_try
                .as_ref()
                .filter(|(k, o)| {
                    *k == try_key(&inner.st) && o.mode == i && (o.actual - z).norm() <= 1e-6 * o.actual.norm().max(1.0)
                })
                .map(|(_, o)| try_html(o))
                .unwrap_or_default()
        };
        let res = res.map(|m| ranking_rows(&self.inner.borrow().st, &m, all));
        let (html, top, rows) = match res {
            Err(e) => (ranking_error_html(&e), None, vec![]),
            Ok((rows, top)) => (format!("{tried}{}", ranking_html_in(name, &rows, all)), top, rows),
        };
        target.set_inner_html(&html);
        let _ = target.set_attribute("data-key", &format!("{name}|{:.6}|{:.6}", z.re, z.im));
        if let Some(ms) = ms {
            let _ = target.set_attribute("data-ms", &format!("{ms:.2}"));
        }
        let _ = target.set_attribute("data-top", &top.unwrap_or_default());
        let _ = target.set_attribute("data-state", "done");
        let mut inner = self.inner.borrow_mut();
        inner.design.sens_key = format!("{rkey}|{all}");
        inner.design.sens_rows = rows;
        inner.design.sens_pole = Some((i, z));
    }

    /// "try it" on ranked row `k`: the step decided natively
    /// ([`try_step`]), its control moved, the moved pole selected, and the
    /// outcome shown above the ranking once the page has redrawn.
    fn on_try(&self, k: usize) {
        let res = {
            let inner = self.inner.borrow();
            let (Some((i, z)), Some(row)) = (inner.design.sens_pole, inner.design.sens_rows.get(k)) else { return };
            try_step(&inner.st, i, z, row)
        };
        let (st, affects, outcome) = match res {
            Ok(r) => r,
            Err(e) => {
                if let Some(t) = self.doc.get_element_by_id("pole-sens") {
                    let _ = t.insert_adjacent_html("afterbegin", &ranking_error_html(&e));
                }
                return;
            }
        };
        {
            let mut inner = self.inner.borrow_mut();
            inner.design.last_try = Some((try_key(&st), outcome.clone()));
            inner.st = st;
            inner.selected = Some((outcome.mode, outcome.actual));
            inner.pole_picked = true;
            inner.design.sens_key.clear();
        }
        self.refresh_controls(None);
        self.recompute(affects);
        self.schedule_deferred();
    }

    /// A click in the ranking: the `#sens-all` toggle, a "try it", or a
    /// ranked parameter (bring its control into view and focus it).
    fn on_sens_click(&self, e: web_sys::Event) {
        let Some(t) = e.target().and_then(|t| t.dyn_into::<web_sys::Element>().ok()) else { return };
        if t.id() == "sens-all" {
            let all = t.dyn_ref::<HtmlInputElement>().is_some_and(|i| i.checked());
            {
                let mut inner = self.inner.borrow_mut();
                inner.design.sens_all = all;
                inner.design.sens_key.clear();
            }
            return self.draw_pole_sens();
        }
        if let Some(k) = t.closest("[data-try]").ok().flatten().and_then(|b| b.get_attribute("data-try")) {
            if let Ok(k) = k.parse::<usize>() {
                self.on_try(k);
            }
            return;
        }
        let Some(b) = t.closest("[data-focus]").ok().flatten() else { return };
        let Some(id) = b.get_attribute("data-focus") else { return };
        if self.toggle_switch(&id) {
            return;
        }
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
