//! Rendering the pole map and the selected pole: keeping the selection on
//! its mode as Zg moves, drawing the map (a cached off-screen background of
//! axes and loci, then the current poles on top) with its data attributes
//! (`data-zg`, `data-poles`, `data-loci-points`, `data-view`), and the
//! selected pole's reading and participation bars (`#pf-chart`).

use super::{fmt_num, hex, js_text, App};
use crate::analysis::modal::ModeInfo;
use crate::model::mode::Mode;
use crate::page::selection::{follow, other_pole_note, Selection};
use crate::page::snapshot::PF_BARS;
use crate::plot::bars::{draw_bar_chart, BarChart};
use crate::plot::palette::{mode_color, GRID};
use crate::plot::pole_map::{
    draw_pole_map_with, ranges_for, PlotFrame, PoleLocus, PoleMapData, PoleMapExtras, PoleMapLayers, PoleMapRanges,
    PoleSeries,
};
use crate::web::canvas::{copy_canvas, draw_on, draw_raw, fit_canvas, plot_scale};
use wasm_bindgen::prelude::*;

impl App {
    /// Keeps a pole the user clicked on its mode, moved to the nearest pole
    /// at the new operating point; otherwise selects the pole that decides
    /// stability ([`crate::page::selection::follow`]).
    pub(super) fn keep_selection(&self) {
        let mut inner = self.inner.borrow_mut();
        let shown: Vec<usize> = (0..4).filter(|&i| inner.st.shown[i]).collect();
        let prev = inner.selected.map(|(mode, pole)| Selection { mode, pole, picked: inner.pole_picked });
        let sel = follow(prev, &shown, |i| match &inner.slots[i].now {
            Some(Ok(n)) => Some(n),
            _ => None,
        });
        inner.selected = sel.map(|s| (s.mode, s.pole));
        inner.pole_picked = sel.is_some_and(|s| s.picked);
    }

    /// Draws the pole map and writes the `data-*` snapshot.
    pub(super) fn draw_pole_map(&self) {
        self.paint_pole_map();
        self.write_snapshot();
    }

    /// Draws the pole map (the snapshot is the caller's).
    pub(super) fn paint_pole_map(&self) {
        let mut guard = self.inner.borrow_mut();
        let inner = &mut *guard;
        let st = &inner.st;
        let mut extras = PoleMapExtras::default();
        let mut dominant = Vec::new();
        let shown = st.shown_modes();
        for &(i, name, _) in &shown {
            if let Some(Ok(n)) = &inner.slots[i].now {
                let points: Vec<(f64, f64)> = n.eigs.iter().map(|z| (z.re, z.im)).collect();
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
        let view = if !st.full_view && !dominant.is_empty() {
            let mut r = ranges_for(dominant.iter().copied());
            // At least 10 1/s and 5 Hz, so a lone pole at the origin has room.
            r.re.0 = r.re.0.min(-10.0);
            r.re.1 = r.re.1.max(3.0);
            r.im_hz.1 = r.im_hz.1.max(5.0);
            r.im_hz.0 = -r.im_hz.1;
            // Hold the view while the poles stay inside it and fill at least
            // half of it each way: the axes do not jump about during a drag
            // (and the cached background with the loci is not redrawn).
            match inner.held_view {
                Some(h) if holds(&h, &r) => h,
                _ => r,
            }
        } else {
            ranges_for(extras.current.iter().flat_map(|s| s.points.iter().copied()).chain(loci_points()))
        };
        inner.held_view = (!st.full_view && !dominant.is_empty()).then_some(view);
        extras.view = Some(view);
        extras.selected = inner.selected.map(|(_, z)| (z.re, z.im));

        let ratio = fit_canvas(&self.pole) * plot_scale();
        let (w, h) = (self.pole.width(), self.pole.height());
        let key = format!("{view:?}|{w}x{h}|{ratio}|{}|{:?}", inner.loci_gen, st.shown);
        let data = PoleMapData { series: vec![], pixel_ratio: ratio };
        let mut res: Result<PlotFrame, JsValue> = Ok(PlotFrame { x_px: (0, 0), y_px: (0, 0), ranges: view });
        // The loci: drawn in the cached background, and known to the
        // foreground too, whose legend goes where it covers the least of
        // them (and of the poles).
        let mut loci = Vec::new();
        for &(i, name, _) in &shown {
            if let Some(l) = &inner.slots[i].locus {
                for b in &l.branches {
                    loci.push(PoleLocus {
                        color: mode_color(name),
                        points: b.iter().map(|p| p.map_or((f64::NAN, f64::NAN), |z| (z.re, z.im))).collect(),
                    });
                }
            }
        }
        if key != inner.bg_key {
            let mut bg = extras.clone();
            bg.layers = PoleMapLayers::Background;
            bg.loci = loci.clone();
            self.pole_bg.set_width(w);
            self.pole_bg.set_height(h);
            res = draw_raw(&self.pole_bg, ratio, |area, _| draw_pole_map_with(area, &data, &bg));
            inner.bg_key = if res.is_ok() { key } else { String::new() };
        }
        if res.is_ok() {
            res = copy_canvas(&self.pole, &self.pole_bg).and_then(|_| {
                extras.layers = PoleMapLayers::Foreground;
                extras.loci = loci;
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
    }

    /// The selected pole: its ranked parameters, reading and participation
    /// bars.
    pub(super) fn draw_pole_info(&self) {
        self.draw_pole_sens();
        self.draw_pole_reading();
    }

    /// The selected pole's reading and participation bars (and the pole
    /// map's accessible name, which says which pole is selected).
    pub(super) fn draw_pole_reading(&self) {
        self.write_pole_reading();
        self.draw_pole_bars();
    }

    /// The selected pole's mode, if it still has one at this operating
    /// point: its index, reading and the note on another unstable pole.
    fn selected_mode(&self) -> Option<(usize, ModeInfo, Option<String>)> {
        let inner = self.inner.borrow();
        let (i, z) = inner.selected?;
        let Some(Ok(n)) = &inner.slots[i].now else { return None };
        Some((i, n.nearest(z)?.clone(), other_pole_note(n, z)))
    }

    /// The selected pole's reading (`#pole-info`) and the pole map's
    /// accessible name.
    pub(super) fn write_pole_reading(&self) {
        self.pole_label();
        let html = match self.selected_mode() {
            Some((i, m, note)) => {
                let name = Mode::PAPER[i].0;
                let [re, im] = m.eigenvalue;
                let pm = if im.abs() > 0.0 { format!(" &plusmn; j{:.1}", im.abs()) } else { String::new() };
                let verdict = if re < 0.0 { "stable" } else { "<b class=\"bad\">unstable</b>" };
                let note = note
                    .as_ref()
                    .map_or(String::new(), |t| format!("<p class=\"bad\" id=\"pole-other-unstable\">{t}</p>"));
                let f0 = self.inner.borrow().st.sc.base.f0;
                format!(
                    "<p><span class=\"swatch\" style=\"background:{c}\"></span><b>{name}</b> pole, {verdict}</p>{note}\
                     <dl class=\"params\"><dt>&lambda;</dt><dd>{re:.2}{pm} 1/s</dd>\
                     <dt>damped frequency |Im&nbsp;&lambda;|/2&pi;</dt><dd>{f}</dd>\
                     <dt>natural frequency |&lambda;|/2&pi;</dt><dd>{fn_:.2} Hz</dd>\
                     <dt>damping ratio &zeta;</dt><dd>{z:.4}</dd></dl>",
                    c = hex(mode_color(name)),
                    f = crate::page::readouts::hz_dq_abc(m.freq_hz, f0),
                    fn_ = m.natural_hz,
                    z = m.damping,
                )
            }
            None => "<p class=\"help\">Point at or click a pole on the map.</p>".to_string(),
        };
        self.put_html("pole-info", html);
    }

    /// The selected pole's participation bars (`#pf-chart`), redrawn only
    /// when what they show changes.
    pub(super) fn draw_pole_bars(&self) {
        let (bars, title, color) = match self.selected_mode() {
            Some((i, m, _)) => {
                let name = Mode::PAPER[i].0;
                let bars: Vec<(String, f64)> = m.participation.iter().take(PF_BARS).cloned().collect();
                (bars, format!("{name}: participation at {:.2} Hz", m.freq_hz), mode_color(name))
            }
            None => (vec![], String::new(), GRID),
        };
        // The chart shows two decimals: redraw only when those change.
        let shown: Vec<String> = bars.iter().map(|(n, v)| format!("{n}:{v:.2}")).collect();
        let key = format!("{title}|{}", shown.join(","));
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
}

/// Whether the held view `h` still suits the view `r` the poles ask for:
/// `r` lies inside `h` and spans at least half of it on both axes.
fn holds(h: &PoleMapRanges, r: &PoleMapRanges) -> bool {
    let inside = h.re.0 <= r.re.0 && r.re.1 <= h.re.1 && r.im_hz.1 <= h.im_hz.1;
    let fills = (r.re.1 - r.re.0) >= 0.5 * (h.re.1 - h.re.0) && r.im_hz.1 >= 0.5 * h.im_hz.1;
    inside && fills
}
