//! The network view's stability map card (`#net-map-card`, issue 20): any
//! two parameter paths of the network, computed in the worker as
//! `net-map` jobs (a coarse grid, then slices of rows, each drawn as it
//! comes; the map on screen stays until the new one's first cells are in)
//! and the robust range of the y path over the x axis (a `net-robust`
//! job). The decisions are `page::network::map_card`'s; the drawing is the
//! four-mode card's ([`MapImage`], `plot::stability_map`).
//!
//! Data attributes for the tests, on `#net-stability-map`: `data-state`
//! (pending / running / done / error), `data-posted` (the newest map
//! job), `data-job` (the job whose cells are on screen), `data-cells-done`,
//! `data-cells`, `data-coarse`, `data-coarse-ms` and `data-full-ms` (from
//! posting the job), `data-x`, `data-y` (paths), `data-x-range`,
//! `data-y-range`, `data-current` (`x,y`), `data-segments` (boundary
//! segments drawn), `data-frame` (plot area: pixels and ranges); on
//! `#net-map-robust`: `data-state` and `data-ranges` (JSON); on
//! `#net-map-readout` (the cell under the pointer) the four-mode card's
//! readout attributes (`data-cell`, `data-verdict`, `data-hz`,
//! `data-lead`, ...).

use super::super::design::LEADER_AFTER_MS;
use super::super::map_image::{pointer_on, write_readout, MapImage};
use super::super::{fmt_num, js_text, App};
use crate::page::design_view::{MapCells, MapPointer};
use crate::page::html::options;
use crate::page::jobs::{decode_map, decode_robust, JobKind, JobSpec};
use crate::page::map_redraw::{MapRedraw, Redraw};
use crate::page::network::map_card::{
    axis_label, axis_options, click_edits, net_boundary_sentence, net_map_plot, net_map_readout, net_robust_sentence,
    NetMapRequest, NetMapSelect, NetRobustRequest,
};
use crate::page::network::view_controls::parse_value;
use crate::plot::stability_map::ColourBy;
use crate::web::dom::{by_id, on, on_event, performance_now, set_options};
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use web_sys::{Document, HtmlInputElement, HtmlSelectElement};

/// The card on the page: the cells on screen and the request they are
/// of, the job on its way, the cached image, the robust range's key.
#[derive(Default)]
pub(in crate::web::app) struct NetMapPage {
    cells: MapCells,
    shown: Option<NetMapRequest>,
    /// The newest map job posted: its id, request and key.
    pending: Option<(f64, NetMapRequest, String)>,
    image: MapImage,
    robust_key: String,
    /// The pointer over the map: the cell read out (`#net-map-readout`)
    /// and the point tapped (what `#net-map-readout-set` sets).
    pointer: MapPointer,
    /// When the card redraws while slices come in.
    redraw: MapRedraw,
}

const CANVAS: &str = "net-stability-map";

impl App {
    /// Attaches the card's handlers.
    pub(in crate::web::app) fn net_map_wire(app: &Rc<App>, doc: &Document) -> Result<(), JsValue> {
        let Some(canvas) = doc.get_element_by_id(CANVAS) else { return Ok(()) };
        for (id, which) in
            [("net-map-x", NetMapSelect::X), ("net-map-y", NetMapSelect::Y), ("net-map-metric", NetMapSelect::Metric)]
        {
            let a = app.clone();
            on(by_id::<HtmlSelectElement>(doc, id)?.as_ref(), "change", move || a.net_on_map_select(id, which))?;
        }
        for id in ["net-map-x-from", "net-map-x-to", "net-map-y-from", "net-map-y-to"] {
            let a = app.clone();
            on(by_id::<HtmlInputElement>(doc, id)?.as_ref(), "change", move || a.net_on_map_range())?;
        }
        let a = app.clone();
        on_event(&canvas, "pointerdown", move |e| a.net_on_map_pointer(e, true))?;
        let a = app.clone();
        on_event(&canvas, "pointermove", move |e| a.net_on_map_pointer(e, false))?;
        let a = app.clone();
        on_event(&canvas, "pointerleave", move |e| a.net_on_map_leave(e))?;
        if let Some(b) = doc.get_element_by_id("net-map-readout-set") {
            let a = app.clone();
            on(b.as_ref(), "click", move || a.net_on_map_readout_set())?;
        }
        Ok(())
    }

    /// The key the view has now for the map (`robust`: its robust range).
    pub(in crate::web::app) fn net_map_key_now(&self, robust: bool) -> String {
        let inner = self.inner.borrow();
        let n = &inner.net;
        match &n.map.req {
            Some(r) if robust => NetRobustRequest::of_map(r).key(n.spec()),
            Some(r) => r.key(n.spec()),
            None => String::new(),
        }
    }

    /// Asks the worker for the map (and the robust range) the view calls
    /// for, unless the one on screen or on its way is for it.
    pub(in crate::web::app) fn net_request_map(&self) {
        let Some(canvas) = self.canvas(CANVAS) else { return };
        let req = self.inner.borrow_mut().net.view.map_request_now();
        let Some(req) = req else {
            self.set_text("net-map-error", "The network has no two parameters to map over.");
            let _ = canvas.set_attribute("data-state", "error");
            self.cancel_job(JobKind::NetMap);
            self.cancel_job(JobKind::NetRobust);
            return;
        };
        self.net_write_map_controls(&req);
        let (checked, key, json) = {
            let inner = self.inner.borrow();
            let spec = inner.net.spec();
            (req.check(spec), req.key(spec), spec.compact_json())
        };
        if let Err(e) = checked {
            self.set_text("net-map-error", &e);
            let _ = canvas.set_attribute("data-state", "error");
            self.cancel_job(JobKind::NetMap);
            self.cancel_job(JobKind::NetRobust);
            return;
        }
        self.set_text("net-map-error", "");
        let same = {
            let inner = self.inner.borrow();
            inner.net.map_card.cells.key == key || inner.off.posted.on_its_way(JobKind::NetMap, &key)
        };
        if !same {
            let id = self.post_job(key.clone(), JobSpec::NetMap { req: req.clone() }, vec![(0, json.clone())]);
            self.inner.borrow_mut().net.map_card.pending = Some((id, req.clone(), key));
            let _ = canvas.set_attribute("data-posted", &id.to_string());
            let _ = canvas.set_attribute("data-state", "pending");
            self.net_set_map_status(0, req.x.n * req.y.n);
        }
        self.net_request_robust(&req, json);
        self.net_draw_map();
    }

    fn net_request_robust(&self, req: &NetMapRequest, json: String) {
        let rr = NetRobustRequest::of_map(req);
        let key = rr.key(self.inner.borrow().net.spec());
        let same = {
            let inner = self.inner.borrow();
            inner.net.map_card.robust_key == key || inner.off.posted.on_its_way(JobKind::NetRobust, &key)
        };
        if same {
            return;
        }
        if let Some(t) = self.doc.get_element_by_id("net-map-robust") {
            let _ = t.set_attribute("data-state", "pending");
        }
        // The old sentence stays (marked) until the new one is in.
        if let Some(t) = self.doc.get_element_by_id("net-map-robust-status") {
            t.set_text_content(Some(" (computing the robust range for the new map\u{2026})"));
        }
        self.post_job(key, JobSpec::NetRobust { req: rr }, vec![(0, json)]);
    }

    /// Writes the request into the card's selects and boxes.
    fn net_write_map_controls(&self, req: &NetMapRequest) {
        let (opts, colour) = {
            let inner = self.inner.borrow();
            (axis_options(inner.net.spec()), inner.net.map.colour_by)
        };
        for (id, value) in [("net-map-x", &req.x.path), ("net-map-y", &req.y.path)] {
            if let Some(s) = self.select(id) {
                let html = options(&opts, value);
                set_options(&s, &html);
                if s.value() != *value {
                    s.set_value(value);
                }
            }
        }
        if let Some(s) = self.select("net-map-metric") {
            let v = if colour == Some(ColourBy::MinDamping) { "zeta" } else { "re" };
            if s.value() != v {
                s.set_value(v);
            }
        }
        let active = self.doc.active_element().map(|a| a.id());
        for (id, v) in [
            ("net-map-x-from", req.x.from),
            ("net-map-x-to", req.x.to),
            ("net-map-y-from", req.y.from),
            ("net-map-y-to", req.y.to),
        ] {
            if let Some(i) = self.input(id) {
                if active.as_deref() != Some(id) {
                    i.set_value(&fmt_num(v));
                }
            }
        }
    }

    fn net_on_map_select(&self, id: &str, which: NetMapSelect) {
        let Some(v) = self.select(id).map(|s| s.value()) else { return };
        let again = self.inner.borrow_mut().net.view.map_select(which, &v);
        if again {
            self.net_request_map();
        } else {
            self.net_draw_map();
        }
        self.write_url();
    }

    fn net_on_map_range(&self) {
        let text = |id: &str| self.input(id).map(|i| i.value()).unwrap_or_default();
        let read = |id: &str, what: &str| parse_value(&text(id), what);
        let vals = (
            read("net-map-x-from", "the map's x from"),
            read("net-map-x-to", "the map's x to"),
            read("net-map-y-from", "the map's y from"),
            read("net-map-y-to", "the map's y to"),
        );
        match vals {
            (Ok(a), Ok(b), Ok(c), Ok(d)) => {
                let set = self.inner.borrow_mut().net.view.map_set_ranges((a, b), (c, d));
                match set {
                    Ok(()) => {
                        self.net_request_map();
                        self.write_url();
                    }
                    Err(e) => self.set_text("net-map-error", &e),
                }
            }
            (Err(e), ..) | (_, Err(e), ..) | (_, _, Err(e), _) | (.., Err(e)) => self.set_text("net-map-error", &e),
        }
    }

    /// The pointer on the map ([`MapPointer`], as the four-mode card's).
    fn net_on_map_pointer(&self, e: web_sys::Event, down: bool) {
        let Some(canvas) = self.canvas(CANVAS) else { return };
        let Some(((px, py), touch)) = pointer_on(&canvas, &e) else { return };
        let (act, req) = {
            let mut inner = self.inner.borrow_mut();
            let m = &mut inner.net.map_card;
            let (Some(frame), Some(req)) = (m.image.frame, m.shown.clone()) else { return };
            (m.pointer.event(&req.x.values(), &req.y.values(), frame.value_at(px, py), down, touch), req)
        };
        if act.rewrite {
            self.net_write_map_readout();
        }
        if let Some((x, y)) = act.set {
            self.net_set_map_point(&req, x, y);
        }
    }

    /// The pointer left the map.
    fn net_on_map_leave(&self, e: web_sys::Event) {
        let Some(canvas) = self.canvas(CANVAS) else { return };
        let touch = pointer_on(&canvas, &e).is_some_and(|p| p.1);
        if self.inner.borrow_mut().net.map_card.pointer.leave(touch) {
            self.net_write_map_readout();
        }
    }

    /// `#net-map-readout-set`: both paths set to the point tapped.
    fn net_on_map_readout_set(&self) {
        let (req, tapped) = {
            let inner = self.inner.borrow();
            (inner.net.map_card.shown.clone(), inner.net.map_card.pointer.tapped)
        };
        if let (Some(req), Some((x, y))) = (req, tapped) {
            self.net_set_map_point(&req, x, y);
        }
    }

    /// Both paths of `req` set to `(x, y)`.
    fn net_set_map_point(&self, req: &NetMapRequest, x: f64, y: f64) {
        let res = self.inner.borrow_mut().net.ed.apply_all(&click_edits(req, x, y));
        match res {
            Ok(()) => {
                self.set_text("net-map-error", "");
                self.net_refresh_controls();
                self.net_recompute(true);
            }
            Err(e) => self.set_text("net-map-error", &format!("{}; the last good network is kept.", e.message)),
        }
    }

    /// `#net-map-readout`: the cell read out, as the cells on screen show
    /// it.
    fn net_write_map_readout(&self) {
        let (readout, touch) = {
            let inner = self.inner.borrow();
            let n = &inner.net;
            let m = &n.map_card;
            let r = match (&m.shown, m.pointer.hover) {
                (Some(req), Some((ix, iy))) => net_map_readout(&n.view, &n.map, &m.cells, req, ix, iy),
                _ => None,
            };
            (r, m.pointer.touch)
        };
        write_readout(&self.doc, "net-map", readout.as_ref(), touch);
        let ask = {
            let m = &mut self.inner.borrow_mut().net.map_card;
            m.cells.ask_leader(m.pointer.hover)
        };
        if ask {
            App::later(LEADER_AFTER_MS, |app| app.net_find_map_leader());
        }
    }

    /// Finds who leads the mode of the cell under the pointer (if it is
    /// still wanted) and reads the cell out again.
    fn net_find_map_leader(&self) {
        let found = {
            let mut inner = self.inner.borrow_mut();
            let n = &mut inner.net;
            let m = &mut n.map_card;
            match (&m.shown, m.cells.leader_due(m.pointer.hover)) {
                (Some(req), Some((ix, iy))) => {
                    let leading = req.leader(n.view.spec(), ix, iy);
                    m.cells.set_leader(m.cells.job, (ix, iy), leading);
                    true
                }
                _ => false,
            }
        };
        if found {
            self.net_write_map_readout();
        }
    }

    /// A fresh map slice of job `id` (for `key`): the first one of a new
    /// job replaces the map on screen.
    pub(in crate::web::app) fn net_map_result(&self, id: f64, key: String, error: Option<String>, data: &[f64]) {
        let Some(canvas) = self.canvas(CANVAS) else { return };
        if let Some(e) = error {
            self.set_text("net-map-error", &format!("The map could not be computed: {e}"));
            let _ = canvas.set_attribute("data-state", "error");
            return;
        }
        let slice = match decode_map(data) {
            Ok(s) => s,
            Err(e) => return self.set_text("net-map-error", &e),
        };
        let coarse = slice.coarse;
        let (coarse_ms, done, total, first) = {
            let mut inner = self.inner.borrow_mut();
            let posted = inner.off.posted.current(JobKind::NetMap).map_or(f64::NAN, |c| c.posted_at);
            let m = &mut inner.net.map_card;
            // Rows a helper worker sent before the first worker's coarse
            // grid wait for it: the coarse grid is what shows first (and
            // the old map stays until then).
            let wants_coarse = if m.cells.job == id {
                m.cells.coarse.is_none() && m.shown.as_ref().is_some_and(|r| r.coarse > 0)
            } else {
                m.pending.as_ref().is_some_and(|p| p.0 == id && p.1.coarse > 0)
            };
            if !coarse && wants_coarse {
                inner.off.early_map.keep(JobKind::NetMap, id, slice);
                return;
            }
            let m = &mut inner.net.map_card;
            let first = coarse || m.cells.job != id;
            if m.cells.job != id {
                let Some((_, req, _)) = m.pending.take().filter(|p| p.0 == id) else { return };
                m.cells.restart(&req, &key);
                m.shown = Some(req);
            }
            m.cells.take(id, slice);
            (coarse.then(|| performance_now() - posted), m.cells.cells_done, m.cells.total(m.shown.as_ref()), first)
        };
        let _ = canvas.set_attribute("data-state", "running");
        let _ = canvas.set_attribute("data-job", &id.to_string());
        let _ = canvas.set_attribute("data-cells-done", &done.to_string());
        let _ = canvas.set_attribute("data-coarse", if done == 0 && !coarse { "false" } else { "true" });
        if let Some(ms) = coarse_ms {
            let _ = canvas.set_attribute("data-coarse-ms", &format!("{ms:.1}"));
        }
        let redraw = self.inner.borrow_mut().net.map_card.redraw.on_slice(performance_now(), first);
        if coarse && self.inner.borrow().off.early_map.any(JobKind::NetMap) {
            // The rows that waited go in on the next task, after the coarse
            // grid has been drawn on its own (or at the job's end, if that
            // comes first).
            App::later(0, move |app| app.net_flush_early_map(id));
        }
        match redraw {
            Redraw::Now => self.net_draw_map_slices(done, total),
            Redraw::After(ms) => App::later(ms, |app| {
                if app.inner.borrow_mut().net.map_card.redraw.on_timer() {
                    let (done, total) = app.net_map_count();
                    app.net_draw_map_slices(done, total);
                }
            }),
            Redraw::Waiting => {}
        }
    }

    /// Cells of the map on screen computed, and in all.
    fn net_map_count(&self) -> (usize, usize) {
        let inner = self.inner.borrow();
        let m = &inner.net.map_card;
        (m.cells.cells_done, m.cells.total(m.shown.as_ref()))
    }

    /// The card as the cells now are (`done` of `total` computed): the
    /// map, its progress and the readout of the cell under the pointer.
    fn net_draw_map_slices(&self, done: usize, total: usize) {
        self.net_set_map_status(done, total);
        self.net_draw_map();
        if self.inner.borrow().net.map_card.pointer.hover.is_some() {
            self.net_write_map_readout();
        }
    }

    /// The rows of job `id` that came before its coarse grid, into the
    /// cells (once: taken from the queue).
    fn net_flush_early_map(&self, id: f64) {
        let early = self.inner.borrow_mut().off.early_map.take(JobKind::NetMap, id);
        let (fresh, key) = {
            let inner = self.inner.borrow();
            let c = inner.off.posted.current(JobKind::NetMap);
            (c.is_some_and(|c| c.job.id == id), c.map(|c| c.job.key.clone()).unwrap_or_default())
        };
        for s in early.into_iter().filter(|_| fresh) {
            self.net_map_result(id, key.clone(), None, &s.encode());
        }
    }

    /// The map job's last slice is in (`ms` from posting it).
    pub(in crate::web::app) fn net_map_done(&self, ms: f64) {
        // Rows still waiting for a task go in first (after `done` they
        // would set the card running again).
        let id = self.inner.borrow().off.posted.current(JobKind::NetMap).map(|c| c.job.id);
        if let Some(id) = id {
            self.net_flush_early_map(id);
        }
        if self.inner.borrow().net.map_card.redraw.on_done() {
            let (done, total) = self.net_map_count();
            self.net_draw_map_slices(done, total);
        }
        if let Some(c) = self.canvas(CANVAS) {
            let _ = c.set_attribute("data-state", "done");
            let _ = c.set_attribute("data-full-ms", &format!("{ms:.1}"));
        }
        let (done, total) = self.net_map_count();
        self.write_map_finished("net-map", done, total, ms);
    }

    fn net_set_map_status(&self, done: usize, total: usize) {
        self.write_map_progress("net-map", done, total);
    }

    /// A fresh robust range (for `key`).
    pub(in crate::web::app) fn net_robust_result(&self, key: String, error: Option<String>, data: &[f64]) {
        let (text, ranges) = {
            let inner = self.inner.borrow();
            let Some(req) = &inner.net.map.req else { return };
            let rr = NetRobustRequest::of_map(req);
            let spec = inner.net.spec();
            match error {
                Some(e) => (format!("Robust range: {e}"), String::new()),
                None => {
                    let r = decode_robust(data);
                    let (p, over) = (axis_label(spec, &rr.p.path), axis_label(spec, &rr.over.path));
                    (net_robust_sentence(&p, &over, &rr, &r), serde_json::json!(r).to_string())
                }
            }
        };
        self.inner.borrow_mut().net.map_card.robust_key = key;
        self.set_text("net-map-robust-text", &text);
        self.set_text("net-map-robust-status", "");
        if let Some(t) = self.doc.get_element_by_id("net-map-robust") {
            let _ = t.set_attribute("data-state", "done");
            let _ = t.set_attribute("data-ranges", &ranges);
        }
    }

    /// Draws the map on screen (the cells of the request they are of; the
    /// newest request's empty grid before any map came in) and its
    /// boundary line.
    pub(in crate::web::app) fn net_draw_map(&self) {
        let t_start = performance_now();
        let Some(canvas) = self.canvas(CANVAS) else { return };
        if !self.inner.borrow().view_network {
            return;
        }
        let drawn = {
            let inner = self.inner.borrow();
            let n = &inner.net;
            let m = &n.map_card;
            let req = m.shown.clone().or_else(|| m.pending.as_ref().map(|p| p.1.clone()));
            req.map(|req| {
                let plot = net_map_plot(&n.view, &n.map, &m.cells, &req);
                let sentence = net_boundary_sentence(&n.view, &m.cells, &req);
                (req, plot, sentence)
            })
        };
        let Some((req, plot, sentence)) = drawn else { return };
        let res = {
            let mut inner = self.inner.borrow_mut();
            let m = &mut inner.net.map_card;
            // The version alone: held cells keep it (see `MapCells::restart`).
            let cells = m.cells.version.to_string();
            m.image.draw(&self.doc, &canvas, &plot, &cells)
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
            Err(e) => self.set_text("net-map-error", &format!("The map could not be drawn: {}.", js_text(&e))),
        }
        let _ = canvas.set_attribute("data-x", &req.x.path);
        let _ = canvas.set_attribute("data-y", &req.y.path);
        let _ = canvas.set_attribute("data-cells", &(req.x.n * req.y.n).to_string());
        let _ = canvas.set_attribute("data-x-range", &format!("{},{}", fmt_num(req.x.from), fmt_num(req.x.to)));
        let _ = canvas.set_attribute("data-y-range", &format!("{},{}", fmt_num(req.y.from), fmt_num(req.y.to)));
        if let Some((x, y)) = plot.current {
            let _ = canvas.set_attribute("data-current", &format!("{},{}", fmt_num(x), fmt_num(y)));
        }
        self.set_text("net-map-boundary", &sentence);
        let now = performance_now();
        self.inner.borrow_mut().net.map_card.redraw.drawn(now, now - t_start);
    }
}
