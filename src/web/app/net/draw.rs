//! Rendering the network view: the pole map (loci over the locus
//! parameter, poles coloured by the device that takes most part in each),
//! the selected pole's reading with participation by device, the
//! admittances at the chosen bus, the waveforms per device and the
//! readouts, all from [`crate::page::network::present`]; and the view's
//! `data-*` attributes, written from one [`NetSnapshot`] after each redraw.

use super::super::{esc, js_text, App};
use crate::page::network::present::{
    bode_curves, bus_admittance_plot, holds_loosely, locus_lines, pole_info, pole_map_now, ranking_html, readouts,
    waveforms,
};
use crate::page::network::snapshot::NetSnapshot;
use crate::page::td_notes::network_notes;
use crate::plot::bars::{draw_bar_chart, BarChart};
use crate::plot::bus_admittance::draw_two_sided_bode;
use crate::plot::lines::draw_bode;
use crate::plot::pole_map::{draw_pole_map_with, PlotFrame, PoleMapData, PoleMapExtras, PoleMapLayers};
use crate::web::canvas::{draw_on, draw_raw, fit_canvas, plot_scale};
use wasm_bindgen::{JsCast, JsValue};

impl App {
    /// Writes the view's `data-*` attributes from one snapshot.
    pub(super) fn net_write_snapshot(&self) {
        let snap = {
            let inner = self.inner.borrow();
            NetSnapshot::of(&inner.net.view, &inner.net.drawn)
        };
        for (id, name, value) in &snap.attrs {
            if let Some(e) = self.doc.get_element_by_id(id) {
                if e.get_attribute(name).as_deref() != Some(value.as_str()) {
                    let _ = e.set_attribute(name, value);
                }
            }
        }
    }

    pub(super) fn net_draw_pole_map(&self) {
        let Some(canvas) = self.canvas("net-pole-map") else { return };
        let mut inner = self.inner.borrow_mut();
        let net = &mut inner.net;
        let now = pole_map_now(net);
        // Hold the view while the poles stay inside it and fill enough of
        // it: the axes keep still during a drag and the cached background
        // (axes, loci) is reused.
        let view = match net.held_view {
            Some(h) if holds_loosely(&h, &now.view) => h,
            _ => now.view,
        };
        net.held_view = Some(view);
        let mut extras = PoleMapExtras {
            view: Some(view),
            selected: net.selected.map(|z| (z.re, z.im)),
            current: now.series,
            note_offscale: true,
            ..Default::default()
        };
        let ratio = fit_canvas(&canvas) * plot_scale();
        let data = PoleMapData { series: vec![], pixel_ratio: ratio };
        let (w, h) = (canvas.width(), canvas.height());
        let loci_key = net.loci.as_ref().map(|l| l.0.clone()).unwrap_or_default();
        let key = format!("{view:?}|{w}x{h}|{ratio}|{loci_key}");
        let mut res: Result<PlotFrame, JsValue> = Ok(PlotFrame { x_px: (0, 0), y_px: (0, 0), ranges: view });
        if net.bg.is_none() {
            net.bg = self.doc.create_element("canvas").ok().and_then(|e| e.dyn_into().ok());
        }
        let Some(bg_canvas) = net.bg.clone() else { return };
        if key != net.bg_key {
            // The loci only when the background is redrawn: a value move
            // keeps them.
            let mut bg = extras.clone();
            bg.loci = locus_lines(net);
            bg.layers = PoleMapLayers::Background;
            bg_canvas.set_width(w);
            bg_canvas.set_height(h);
            res = draw_raw(&bg_canvas, ratio, |area, _| draw_pole_map_with(area, &data, &bg));
            net.bg_key = if res.is_ok() { key } else { String::new() };
            net.drawn.bg_draws += 1;
        }
        if res.is_ok() {
            res = canvas
                .get_context("2d")
                .ok()
                .flatten()
                .and_then(|c| c.dyn_into::<web_sys::CanvasRenderingContext2d>().ok())
                .ok_or_else(|| JsValue::from_str("the canvas has no 2D context"))
                .and_then(|ctx| ctx.draw_image_with_html_canvas_element(&bg_canvas, 0.0, 0.0))
                .and_then(|_| {
                    extras.layers = PoleMapLayers::Foreground;
                    draw_raw(&canvas, ratio, |area, _| draw_pole_map_with(area, &data, &extras))
                });
        }
        let err = match res {
            Ok(frame) => {
                net.frame = Some(frame);
                match &net.now {
                    Some(Err(e)) => format!("No operating point: {e}."),
                    _ => String::new(),
                }
            }
            Err(e) => format!("The pole map could not be drawn: {}.", js_text(&e)),
        };
        drop(inner);
        self.set_text("net-pole-error", &err);
        self.net_write_snapshot();
    }

    /// The selected pole's reading and its participation by device.
    pub(super) fn net_draw_pole_info(&self) {
        self.net_draw_sens();
        self.net_pole_label();
        let Some(pf) = self.canvas("net-pf") else { return };
        let info = pole_info(&self.inner.borrow().net);
        self.set_html("net-pole-info", &info.html);
        let _ = draw_on(&pf, |area, ratio| {
            draw_bar_chart(
                area,
                &BarChart {
                    title: info.title,
                    x_label: "participation factor".into(),
                    bars: info.bars,
                    color: info.color,
                    pixel_ratio: ratio,
                },
            )
        });
    }

    pub(super) fn net_draw_bode(&self) {
        let Some(canvas) = self.canvas("net-bode") else { return };
        let c = bode_curves(&self.inner.borrow().net);
        // Y+ as SimplusGT draws it, over negative and positive frequency;
        // the other entries over positive frequency.
        let two_sided = {
            let inner = self.inner.borrow();
            if inner.net.entry == "yp" {
                bus_admittance_plot(&inner.net)
            } else {
                None
            }
        };
        let (n, mut err, note) = match &two_sided {
            Some((p, note)) => (p.curves.iter().map(|c| c.points.len()).max().unwrap_or(0), c.error, note.clone()),
            None => (c.mag.iter().map(|s| s.points.len()).max().unwrap_or(0), c.error, String::new()),
        };
        let res = match two_sided {
            Some((mut p, _)) => draw_on(&canvas, |area, ratio| {
                p.pixel_ratio = ratio;
                draw_two_sided_bode(area, &p)
            }),
            None => draw_on(&canvas, |area, ratio| draw_bode(area, &c.symbol, c.mag, c.phase, ratio)),
        };
        if let Err(e) = res {
            err = format!("The Bode plot could not be drawn: {}. {err}", js_text(&e));
        }
        let _ = canvas.set_attribute("data-sides", if note.is_empty() { "1" } else { "2" });
        self.set_text("net-bode-error", &err);
        self.set_text("net-bode-note", &note);
        {
            let mut inner = self.inner.borrow_mut();
            inner.net.drawn.bode_points = n;
            inner.net.drawn.bode_draws += 1;
        }
        self.net_write_snapshot();
    }

    pub(in crate::web::app) fn net_draw_td(&self) {
        let Some(canvas) = self.canvas("net-waveforms") else { return };
        let ((y_label, series), mut notes, t_step, diverged_at) = {
            let inner = self.inner.borrow();
            let net = &inner.net;
            let notes = net.td.as_ref().map(|run| network_notes(run, |d| net.color_of(d))).unwrap_or_default();
            let run = net.td.as_ref().and_then(|r| r.as_ref().ok());
            (waveforms(net), notes, run.map(|r| r.note.after.t_step), run.and_then(|r| r.diverged_at()))
        };
        if let Err(e) = self.draw_waveform_card(&canvas, "net-td", y_label, series, t_step, diverged_at) {
            notes.push(format!("<li class=\"bad\">The plot could not be drawn: {}</li>", esc(&js_text(&e))));
        }
        self.set_html("net-td-notes", &notes.join(""));
        self.inner.borrow_mut().net.drawn.td_draws += 1;
        self.net_write_snapshot();
    }

    /// Stable or not, the least-damped mode, the boundary of the locus
    /// parameter in its range.
    pub(super) fn net_write_readouts(&self) {
        let r = readouts(&self.inner.borrow().net);
        self.set_html("net-readouts", &r.html);
        self.net_write_snapshot();
    }

    /// The ranked parameters of the selected pole, when the ranking is for
    /// it (else "computing" or nothing).
    pub(super) fn net_draw_sens(&self) {
        let html = ranking_html(&self.inner.borrow().net);
        self.set_html("net-pole-sens", &html);
    }
}
