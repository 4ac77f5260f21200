//! The time-domain run scheduling and plot: after the input settles (see
//! [`DEFER_MS`]) the URL is written and the runs of the shown modes are
//! asked of the worker (one job, one slice per mode, see [`super::offload`]);
//! any newer input cancels the job under way. Also the waveform plot (`#waveforms`, its
//! `data-state` pending / running / done) and its notes.

use super::{esc, js_text, say_once, App};
use crate::page::td_notes::mode_note;
use crate::plot::lines::{draw_line_chart, LineChart, LineSeries};
use crate::plot::palette::mode_color;
use crate::web::canvas::draw_on;
use crate::web::dom::set_timeout;
use plotters::prelude::*;
use std::f64::consts::PI;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::HtmlElement;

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
        set_timeout(DEFER_MS, move || {
            let Some(app) = App::global() else { return };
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
        drop(inner);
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
        self.inner.borrow_mut().drawn.td_draws += 1;
        self.write_snapshot();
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
