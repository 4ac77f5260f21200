//! The time-domain run scheduling and plot: after the input settles (see
//! [`DEFER_MS`]) the URL is written and the runs of the shown modes are
//! asked of the worker (one job, one slice per mode, see [`super::offload`]);
//! any newer input cancels the job under way. Also the waveform plot (`#waveforms`, its
//! `data-state` pending / running / done) and its notes.

use super::{esc, js_text, say_once, App};
use crate::page::td_notes::mode_note;
use crate::page::td_view::TdWindow;
use crate::plot::lines::LineSeries;
use crate::plot::palette::mode_color;
use crate::plot::waveforms::{draw_waveforms, shown_range, TraceScale, Waveforms};
use crate::web::canvas::draw_on;
use crate::web::dom::{by_id, on};
use plotters::prelude::*;
use std::f64::consts::PI;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, HtmlCanvasElement, HtmlElement, HtmlSelectElement};

/// Idle time after the last input before the URL is written and the
/// time-domain run starts, ms.
const DEFER_MS: i32 = 150;

impl App {
    /// After [`DEFER_MS`] without input: write the URL and start the
    /// time-domain runs. A newer input supersedes a pending one.
    pub(super) fn schedule_deferred(&self) {
        let gen = {
            let mut inner = self.inner.borrow_mut();
            inner.defer_gen += 1;
            inner.defer_gen
        };
        // The runs under way are for an older state: the worker drops them.
        self.cancel_job(crate::page::jobs::JobKind::Td);
        self.set_text("td-status", "waiting for input to settle\u{2026}");
        let _ = self.td.set_attribute("data-state", "pending");
        App::later(DEFER_MS, move |app| {
            if app.inner.borrow().defer_gen != gen {
                return;
            }
            app.write_url();
            app.request_td();
        });
    }

    pub(super) fn write_url(&self) {
        let q = {
            let inner = self.inner.borrow();
            if inner.view_network {
                inner.net.to_query()
            } else {
                let view = Self::view_query(&inner);
                let q = inner.st.to_query();
                if view.is_empty() {
                    q
                } else {
                    format!("{q}&{view}")
                }
            }
        };
        let q = self.lesson_url(q);
        if let Some(w) = web_sys::window() {
            if let Ok(h) = w.history() {
                let _ = h.replace_state_with_url(&JsValue::NULL, "", Some(&format!("?{q}")));
            }
        }
        if let Some(e) = self.doc.get_element_by_id("share-link").and_then(|e| e.dyn_into::<HtmlElement>().ok()) {
            let _ = e.set_attribute("href", &format!("?{q}"));
        }
    }

    /// "link to this view": writes the URL, copies it without leaving the
    /// page and says so (on a local file, where the link works).
    pub(super) fn on_share(&self, e: web_sys::Event) {
        e.prevent_default();
        self.write_url();
        let Some(w) = web_sys::window() else { return };
        let (href, protocol) = (w.location().href().unwrap_or_default(), w.location().protocol().unwrap_or_default());
        let say = move |copied: bool| {
            if let Some(app) = App::global() {
                app.set_text("share-note", &crate::page::view_url::share_message(&protocol, copied));
            }
        };
        // navigator.clipboard.writeText, where the browser offers it (a
        // secure context or file://); the message says when it did not.
        let clip = js_sys::Reflect::get(&w, &JsValue::from_str("navigator"))
            .and_then(|n| js_sys::Reflect::get(&n, &JsValue::from_str("clipboard")))
            .ok()
            .filter(|c| c.is_object());
        let write = clip.as_ref().and_then(|c| js_sys::Reflect::get(c, &JsValue::from_str("writeText")).ok());
        let promise = match (clip, write.and_then(|f| f.dyn_into::<js_sys::Function>().ok())) {
            (Some(c), Some(f)) => {
                f.call1(&c, &JsValue::from_str(&href)).ok().and_then(|p| p.dyn_into::<js_sys::Promise>().ok())
            }
            _ => None,
        };
        match promise {
            Some(p) => {
                let (ok, err) = (say.clone(), say);
                let on_ok: Closure<dyn FnMut(JsValue)> = Closure::once(move |_: JsValue| ok(true));
                let on_err: Closure<dyn FnMut(JsValue)> = Closure::once(move |_: JsValue| err(false));
                let _ = p.then2(&on_ok, &on_err);
                // Each runs at most once; the page lives as long as they may.
                on_ok.forget();
                on_err.forget();
            }
            None => say(false),
        }
    }

    pub(super) fn draw_td(&self) {
        let inner = self.inner.borrow();
        let st = &inner.st;
        // The one device's [p, q, |v|, omega] (omega shown in Hz).
        let (label, k) = match st.signal.as_str() {
            "q" => ("Q  (pu)", 1),
            "v" => ("|v_c|  (pu)", 2),
            "w" => ("\u{3c9}/2\u{3c0}  (Hz)", 3),
            _ => ("P  (pu)", 0),
        };
        let mut series = Vec::new();
        let mut notes = Vec::new();
        let mut failed = Vec::new();
        for (i, name, _) in st.shown_modes() {
            match &inner.slots[i].td {
                Some(Ok(run)) => {
                    let stride = (run.t.len() / 2500).max(1);
                    let ys = run.series.first().map(Vec::as_slice).unwrap_or(&[]);
                    let points: Vec<(f64, f64)> = run
                        .t
                        .iter()
                        .zip(ys)
                        .step_by(stride)
                        .map(|(t, x)| (*t, if k == 3 { x[3] / (2.0 * PI) } else { x[k] }))
                        .collect();
                    let lbl = match run.diverged_at() {
                        Some(t) => format!("{name} (diverged at {t:.3} s)"),
                        None => name.to_string(),
                    };
                    series.push(LineSeries { label: lbl, color: mode_color(name), points, dashed: false });
                    notes.push(mode_note(name, mode_color(name), &run.note));
                }
                Some(Err(e)) => failed.push((name, inner.seen_in_readouts(i, e))),
                None => {}
            }
        }
        for (who, e) in say_once(&failed, st.shown_modes().len()) {
            notes.push(format!("<li><b>{}</b>: <span class=\"bad\">no run: {}</span></li>", esc(&who), esc(&e)));
        }
        let t_step = Some(st.sc.step.t);
        let diverged_at = st
            .shown_modes()
            .iter()
            .filter_map(|(i, _, _)| {
                inner.slots[*i].td.as_ref().and_then(|r| r.as_ref().ok()).and_then(|r| r.diverged_at())
            })
            .reduce(f64::min);
        drop(inner);
        let td = self.td.clone();
        if let Err(e) = self.draw_waveform_card(&td, "td", label.into(), series, t_step, diverged_at) {
            notes.push(format!("<li class=\"bad\">The waveform plot could not be drawn: {}.</li>", esc(&js_text(&e))));
        }
        self.set_html("td-notes", &notes.concat());
        self.inner.borrow_mut().drawn.td_draws += 1;
        self.write_snapshot();
    }
}

impl App {
    /// The window and trace-scale controls of both time-domain cards
    /// (`#td-window`, `#td-scale`, `#td-reset` and their `net-` twins):
    /// any change redraws that card's waveforms; reset shows the whole run
    /// on one axis.
    pub(super) fn td_view_wire(app: &Rc<App>, doc: &Document) -> Result<(), JsValue> {
        for card in ["td", "net-td"] {
            for what in ["window", "scale"] {
                let a = app.clone();
                let redraw = move || if card == "td" { a.draw_td() } else { a.net_draw_td() };
                on(by_id::<HtmlSelectElement>(doc, &format!("{card}-{what}"))?.as_ref(), "change", redraw)?;
            }
            let a = app.clone();
            on(by_id::<HtmlElement>(doc, &format!("{card}-reset"))?.as_ref(), "click", move || {
                for (what, v) in [("window", TdWindow::Whole.value()), ("scale", "common")] {
                    if let Some(s) = a.select(&format!("{card}-{what}")) {
                        s.set_value(v);
                    }
                }
                if card == "td" {
                    a.draw_td()
                } else {
                    a.net_draw_td()
                }
            })?;
        }
        Ok(())
    }

    /// Draws `traces` (labelled `y_label`) on `canvas` in the window and
    /// scaling card `card`'s controls ask for ([`TdWindow`] around the step
    /// at `t_step` or the first divergence at `diverged_at`), offers the
    /// divergence window only when a run diverged, and records what was
    /// drawn on the canvas (`data-window`, `data-scale`, `data-x-range` in
    /// s) for the tests.
    pub(super) fn draw_waveform_card(
        &self,
        canvas: &HtmlCanvasElement,
        card: &str,
        y_label: String,
        mut traces: Vec<LineSeries>,
        t_step: Option<f64>,
        diverged_at: Option<f64>,
    ) -> Result<(), JsValue> {
        let value = |what: &str| self.select(&format!("{card}-{what}")).map(|s| s.value()).unwrap_or_default();
        let (choice, scale) = (TdWindow::from_value(&value("window")), TraceScale::from_value(&value("scale")));
        if let Ok(Some(o)) = self.doc.query_selector(&format!("#{card}-window option[value=divergence]")) {
            let _ = o.toggle_attribute_with_force("disabled", diverged_at.is_none());
        }
        let ts = traces.iter().flat_map(|s| s.points.iter().map(|p| p.0)).filter(|t| t.is_finite());
        let (t_first, t_last) = ts.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), t| (a.min(t), b.max(t)));
        let window = t_step.and_then(|t| choice.range(t_first, t_last, t, diverged_at));
        // Over the whole run on one axis, a runaway's swing is cut so the
        // other traces stay readable; a window around it shows it whole.
        if window.is_none() && scale == TraceScale::Common {
            clip_outliers(&mut traces);
        }
        let mut w = Waveforms { y_label, traces, window, scale, pixel_ratio: 1.0 };
        let range = shown_range(&w);
        let _ = canvas.set_attribute("data-window", if window.is_some() { choice.value() } else { "all" });
        let _ = canvas.set_attribute("data-scale", if scale == TraceScale::Common { "common" } else { "each" });
        let _ = canvas.set_attribute("data-x-range", &range.map(|(a, b)| format!("{a:.4},{b:.4}")).unwrap_or_default());
        draw_on(canvas, |area, ratio| {
            if w.traces.is_empty() {
                area.fill(&WHITE).map_err(|e| crate::plot::PlotError::Backend(e.to_string()))?;
                return Ok(());
            }
            w.pixel_ratio = ratio;
            draw_waveforms(area, &w)
        })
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
