//! The network view (`#view` = `network`): several inverters on one small
//! network. The state is a [`NetView`] inside the page's one `Inner`, so the
//! view shares the page's worker, URL and canvases machinery with the
//! four-mode view; the physics is the network core's
//! ([`crate::model::network`], [`crate::analysis::network`]).
//!
//! On every input the poles at the current value of the locus parameter,
//! their readings and the admittances at the chosen bus are recomputed
//! here; the locus over the parameter's range (with its stability
//! boundaries) and the time-domain run go to the worker (`net-loci`,
//! `net-td`; newest request wins).
//!
//! Child modules: [`draw`] renders the pole map, the pole reading, the Bode
//! plot, the waveforms and the readouts; [`controls`] builds and wires the
//! view's controls; [`map`] is the stability map card (`net-map` and
//! `net-robust` jobs, asked for once the input settles).

mod controls;
mod diagram;
mod draw;
mod export;
mod map;

use super::App;
use crate::page::compute::Locus;
use crate::page::jobs::{JobKind, JobSpec, Ranking};
use crate::page::network::editor::has_states;
use crate::page::network::snapshot::Drawn;
use crate::page::network::view::NET_LOCUS_POINTS;
pub use crate::page::network::view::{page_from_query as from_query, NetView};
use crate::page::run::TdResult;
use crate::plot::pole_map::PlotFrame;
use crate::web::dom::performance_now;
use std::ops::{Deref, DerefMut};
use std::rc::Rc;
use wasm_bindgen::JsValue;

/// The network view on the page: its [`NetView`] (state, results, keys)
/// and what only the page holds (the plots' frames and cached images, the
/// redraw counters and generations).
#[derive(Default)]
pub struct NetPage {
    pub view: NetView,
    pub frame: Option<PlotFrame>,
    /// What the plots on screen were drawn from (the `data-*` snapshot's).
    pub drawn: Drawn,
    pub defer_gen: u64,
    /// Bumped by every recompute (a pending admittance update is stale).
    pub bode_gen: u64,
    /// What the diagram on screen shows (skip identical redraws).
    pub diagram_key: String,
    /// The pole map's held view, its off-screen background (axes, loci)
    /// and what that shows.
    pub held_view: Option<crate::plot::pole_map::PoleMapRanges>,
    pub bg: Option<web_sys::HtmlCanvasElement>,
    pub bg_key: String,
    /// The stability map card.
    pub(in crate::web::app) map_card: map::NetMapPage,
}

impl Deref for NetPage {
    type Target = NetView;
    fn deref(&self) -> &NetView {
        &self.view
    }
}

impl DerefMut for NetPage {
    fn deref_mut(&mut self) -> &mut NetView {
        &mut self.view
    }
}

/// Idle time after the last input before the URL is written and the run
/// starts, ms.
const DEFER_MS: i32 = 150;

impl App {
    /// Shows view `view` (`modes` or `network`) and writes the URL.
    pub(super) fn set_view(&self, view: &str) {
        let net = view == "network";
        if let Some(e) = self.doc.get_element_by_id("modes-view") {
            let _ = e.toggle_attribute_with_force("hidden", net);
        }
        if let Some(e) = self.doc.get_element_by_id("net-view") {
            let _ = e.toggle_attribute_with_force("hidden", !net);
        }
        if let Some(b) = self.doc.body() {
            let _ = b.set_attribute("data-view", if net { "network" } else { "modes" });
        }
        if let Some(sel) = self.doc.get_element_by_id("view") {
            let _ =
                js_sys::Reflect::set(&sel, &"value".into(), &JsValue::from_str(if net { "network" } else { "modes" }));
        }
        self.inner.borrow_mut().view_network = net;
        if net {
            let first = !std::mem::replace(&mut self.inner.borrow_mut().net.live, true);
            crate::web::canvas::forget_canvas_sizes();
            if first {
                self.net_refresh_controls();
                // A link may name the element being edited.
                if self.inner.borrow().net.editing.is_some() {
                    self.net_show_editor();
                }
            }
            self.net_recompute(true);
        } else {
            crate::web::canvas::forget_canvas_sizes();
            self.redraw_all();
        }
        self.write_url();
    }

    /// Recomputes the network view (the loci too when `model` changed) and
    /// redraws; the run follows once the input settles.
    pub(super) fn net_recompute(&self, model: bool) {
        self.hold_helpers();
        let t0 = performance_now();
        self.inner.borrow_mut().net.compute_now(performance_now);
        let t1 = performance_now();
        if model {
            self.net_request_loci();
        }
        self.inner.borrow_mut().net.keep_selection();
        self.net_redraw();
        // The admittances and the diagram follow in the next task: the
        // poles and readouts are on screen first.
        let gen = {
            let mut inner = self.inner.borrow_mut();
            inner.net.bode_gen += 1;
            inner.net.bode_gen
        };
        App::later(0, move |app| {
            if app.inner.borrow().net.bode_gen != gen {
                return;
            }
            let mut t = [performance_now(); 5];
            app.inner.borrow_mut().net.compute_bode();
            t[1] = performance_now();
            app.net_draw_bode();
            t[2] = performance_now();
            app.net_draw_diagram();
            t[3] = performance_now();
            app.net_draw_map();
            t[4] = performance_now();
            if let Some(body) = app.doc.body() {
                let _ = body.set_attribute("data-net-bode-ms", &format!("{:.3}", t[4] - t[0]));
                let _ = body.set_attribute(
                    "data-net-bode-parts",
                    &format!(
                        "compute {:.2} bode {:.2} diagram {:.2} map {:.2}",
                        t[1] - t[0],
                        t[2] - t[1],
                        t[3] - t[2],
                        t[4] - t[3]
                    ),
                );
            }
        });
        if let Some(body) = self.doc.body() {
            let _ = body.set_attribute("data-net-compute-ms", &format!("{:.3}", t1 - t0));
            let _ = body.set_attribute("data-net-compute-parts", &self.inner.borrow().net.timing);
            let _ = body.set_attribute("data-net-sync-ms", &format!("{:.3}", performance_now() - t0));
        }
        self.net_schedule_deferred();
        // The jobs this input asked for, one message per worker.
        super::offload::flush_posts();
    }

    pub(super) fn net_redraw(&self) {
        let mut t = [performance_now(); 4];
        self.net_draw_pole_map();
        t[1] = performance_now();
        self.net_draw_pole_info();
        t[2] = performance_now();
        self.net_write_readouts();
        t[3] = performance_now();
        if let Some(body) = self.doc.body() {
            let _ = body.set_attribute(
                "data-net-draw-ms",
                &format!("pole {:.2} info {:.2} readouts {:.2}", t[1] - t[0], t[2] - t[1], t[3] - t[2]),
            );
        }
        self.inner.borrow_mut().net.drawn.pole_draws += 1;
        self.net_write_snapshot();
    }

    /// Every plot of the view, as it is (after a resize).
    pub(super) fn net_redraw_everything(&self) {
        self.inner.borrow_mut().net.diagram_key.clear();
        self.net_redraw();
        self.net_draw_diagram();
        self.net_draw_bode();
        self.net_draw_td();
    }

    fn net_request_loci(&self) {
        let (key, json, path, range) = {
            let inner = self.inner.borrow();
            let n = &inner.net;
            let key = n.loci_key();
            if n.loci.as_ref().is_some_and(|l| l.0 == key) {
                return;
            }
            if n.path.is_empty() || !has_states(n.spec()) {
                drop(inner);
                self.cancel_job(JobKind::NetLoci);
                self.inner.borrow_mut().net.loci = None;
                if let Some(c) = self.doc.get_element_by_id("net-pole-map") {
                    let _ = c.set_attribute("data-loci-state", "done");
                }
                return;
            }
            if inner.off.posted.on_its_way(JobKind::NetLoci, &key) {
                return; // already on its way
            }
            let mut s = n.spec().clone();
            s.step = None;
            (key, s.compact_json(), n.path.clone(), n.range)
        };
        let id = self.post_job(
            key,
            JobSpec::NetLoci { path, from: range.0, to: range.1, n: NET_LOCUS_POINTS },
            vec![(0, json)],
        );
        if let Some(c) = self.doc.get_element_by_id("net-pole-map") {
            let _ = c.set_attribute("data-loci-state", "pending");
            let _ = c.set_attribute("data-loci-posted", &id.to_string());
        }
        self.set_text("net-loci-status-text", "locus and boundaries\u{2026}");
        self.show_progress_later(JobKind::NetLoci, id, "net-loci-status");
    }

    /// After [`DEFER_MS`] without input: the URL, then the run.
    fn net_schedule_deferred(&self) {
        let gen = {
            let mut inner = self.inner.borrow_mut();
            inner.net.defer_gen += 1;
            inner.net.defer_gen
        };
        self.cancel_job(JobKind::NetTd);
        self.set_text("net-td-status", "waiting for input to settle\u{2026}");
        if let Some(c) = self.doc.get_element_by_id("net-waveforms") {
            let _ = c.set_attribute("data-state", "pending");
        }
        App::later(DEFER_MS, move |app| {
            if app.inner.borrow().net.defer_gen != gen {
                return;
            }
            app.net_request_map();
            app.write_url();
            app.net_request_sens();
            app.net_request_td();
        });
    }

    fn net_request_td(&self) {
        let key = self.inner.borrow().net.td_key();
        let same =
            self.inner.borrow().off.posted.done_for(JobKind::NetTd, &key) && self.inner.borrow().net.td.is_some();
        if same {
            self.set_text("net-td-status", "run done (unchanged)");
            if let Some(c) = self.doc.get_element_by_id("net-waveforms") {
                let _ = c.set_attribute("data-state", "done");
            }
            return;
        }
        self.inner.borrow_mut().net.td = None;
        self.net_draw_td();
        let json = self.inner.borrow().net.spec_with_step().compact_json();
        self.set_text("net-td-status", "running\u{2026}");
        if let Some(c) = self.doc.get_element_by_id("net-waveforms") {
            let _ = c.set_attribute("data-state", "running");
        }
        self.post_job(key, JobSpec::NetTd, vec![(0, json)]);
    }

    /// A fresh `net-loci` result of job `id`, for `key`.
    pub(super) fn net_loci_result(&self, id: f64, key: String, locus: Result<Locus, String>) {
        let l = locus.unwrap_or_else(|e| Locus { first_error: Some(e), ..Default::default() });
        self.inner.borrow_mut().net.loci = Some((key, Rc::new(l)));
        if let Some(c) = self.doc.get_element_by_id("net-pole-map") {
            let _ = c.set_attribute("data-loci-job", &id.to_string());
        }
        self.net_draw_pole_map();
        self.net_write_readouts();
    }

    /// A fresh `net-sens` ranking, for `key`, computed in `ms`.
    pub(super) fn net_sens_result(&self, key: String, ranking: Result<Ranking, String>, ms: f64) {
        self.inner.borrow_mut().net.sens = Some((key, ranking));
        self.net_draw_sens();
        // The worker's own time for the ranking (`data-ms` on done also
        // counts the wait behind loci and runs).
        if let Some(e) = self.doc.get_element_by_id("net-pole-sens") {
            let _ = e.set_attribute("data-compute-ms", &format!("{ms:.1}"));
        }
    }

    /// A fresh `net-td` run.
    pub(super) fn net_td_result(&self, run: Result<TdResult, String>) {
        self.inner.borrow_mut().net.td = Some(run);
        self.net_draw_td();
    }

    /// Asks the worker which parameters move the selected pole (unless the
    /// ranking shown is already for it).
    pub(super) fn net_request_sens(&self) {
        let (key, json, z) = {
            let inner = self.inner.borrow();
            let n = &inner.net;
            let key = n.sens_key();
            let Some(z) = n.selected else { return };
            if n.sens.as_ref().is_some_and(|s| s.0 == key) || !matches!(n.now, Some(Ok(_))) {
                return;
            }
            if inner.off.posted.on_its_way(JobKind::NetSens, &key) {
                return;
            }
            (key, n.spec().compact_json(), z)
        };
        if let Some(e) = self.doc.get_element_by_id("net-pole-sens") {
            let _ = e.set_attribute("data-state", "pending");
        }
        self.net_draw_sens();
        self.post_job(key, JobSpec::NetSens { re: z.re, im: z.im.abs() }, vec![(0, json)]);
    }

    pub(super) fn net_sens_done(&self, ms: f64) {
        if let Some(e) = self.doc.get_element_by_id("net-pole-sens") {
            let _ = e.set_attribute("data-state", "done");
            let _ = e.set_attribute("data-ms", &format!("{ms:.1}"));
        }
    }

    pub(super) fn net_loci_done(&self, ms: f64) {
        if let Some(s) = self.doc.get_element_by_id("net-loci-status") {
            let _ = s.toggle_attribute_with_force("hidden", true);
        }
        if let Some(c) = self.doc.get_element_by_id("net-pole-map") {
            let _ = c.set_attribute("data-loci-state", "done");
            let _ = c.set_attribute("data-loci-ms", &format!("{ms:.1}"));
        }
    }

    pub(super) fn net_td_done(&self, ms: f64) {
        self.set_text("net-td-status", &format!("run done in {ms:.0} ms"));
        if let Some(c) = self.doc.get_element_by_id("net-waveforms") {
            let _ = c.set_attribute("data-state", "done");
            let _ = c.set_attribute("data-ms", &format!("{ms:.1}"));
        }
    }
}
