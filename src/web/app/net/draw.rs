//! Rendering the network view: the pole map (loci over the locus
//! parameter, poles coloured by the device that takes most part in each),
//! the selected pole's reading with participation by device and by state,
//! the admittances at the chosen bus, the waveforms per device and the
//! readouts.

use super::super::{esc, fmt_num, hex, js_text, App};
use super::NetView;
use crate::analysis::admittance::complex_vector;
use crate::analysis::modal::ModeInfo;
use crate::analysis::network::modal::NETWORK_OWNER;
use crate::model::network::NetworkSystem;
use crate::page::compute::Now;
use crate::page::network::readouts::{stability_of_modes, who};
use crate::page::td_notes::network_notes;
use crate::plot::bars::{draw_bar_chart, BarChart};
use crate::plot::lines::{draw_bode, draw_line_chart, LineChart, LineSeries};
use crate::plot::palette::GRID;
use crate::plot::pole_map::{
    draw_pole_map_with, ranges_for, PoleLocus, PoleMapData, PoleMapExtras, PoleMapLayers, PoleSeries,
};
use crate::web::canvas::{draw_on, draw_raw, fit_canvas, plot_scale};
use nalgebra::Matrix2;
use num_complex::Complex64;
use std::f64::consts::PI;
use wasm_bindgen::JsCast;
use web_sys::HtmlCanvasElement;

/// The device (or `network`) that takes most part in a mode.
pub fn dominant(m: &ModeInfo) -> &str {
    m.participation_by_device.first().map(|p| p.0.as_str()).unwrap_or(NETWORK_OWNER)
}

/// The loci over the locus parameter, each branch in the colour of the
/// device leading the pole it passes nearest to at the current value.
fn locus_lines(net: &NetView) -> Vec<PoleLocus> {
    let (Some(Ok(now)), Some((_, l))) = (&net.now, &net.loci) else { return Vec::new() };
    l.branches
        .iter()
        .map(|b| {
            let near = b
                .iter()
                .flatten()
                .flat_map(|z| now.eigs.iter().map(move |e| ((e - z).norm(), *e)))
                .min_by(|a, b| a.0.total_cmp(&b.0))
                .map(|p| p.1);
            let color = near.and_then(|e| now.nearest(e)).map(|m| net.color_of(dominant(m))).unwrap_or(GRID);
            PoleLocus { color, points: b.iter().map(|p| p.map_or((f64::NAN, f64::NAN), |z| (z.re, z.im))).collect() }
        })
        .collect()
}

/// A label for an owner: the device's name and mode, or "lines and buses".
fn owner_label(net: &NetView, name: &str) -> String {
    match net.spec().device(name) {
        Some(d) => format!("{name} ({})", super::mode_name(d.mode)),
        None => "lines and buses".into(),
    }
}

/// Entry `which` of a 2x2 admittance, or of its complex-vector form.
fn entry(y: &Matrix2<Complex64>, which: &str) -> Complex64 {
    match which {
        "dd" => y[(0, 0)],
        "dq" => y[(0, 1)],
        "qd" => y[(1, 0)],
        "qq" => y[(1, 1)],
        "ym" => complex_vector(y).1,
        _ => complex_vector(y).0,
    }
}

impl App {
    pub(super) fn net_canvas(&self, id: &str) -> Option<HtmlCanvasElement> {
        self.doc.get_element_by_id(id).and_then(|e| e.dyn_into().ok())
    }

    pub(super) fn net_draw_pole_map(&self) {
        let Some(canvas) = self.net_canvas("net-pole-map") else { return };
        let mut inner = self.inner.borrow_mut();
        let net = &mut inner.net;
        let mut extras = PoleMapExtras::default();
        let mut poles_json = serde_json::Map::new();
        let mut dominant_pts = Vec::new();
        let mut legend_owner: Vec<String> = Vec::new();
        if let Some(Ok(now)) = &net.now {
            // One series per owner, in device order, so the legend reads
            // like the diagram.
            let owners: Vec<String> = net
                .spec()
                .devices
                .iter()
                .map(|d| d.name.clone())
                .chain(std::iter::once(NETWORK_OWNER.to_string()))
                .collect();
            let owner_of = |z: Complex64| -> String {
                now.nearest(z).map(|m| dominant(m).to_string()).unwrap_or_else(|| NETWORK_OWNER.into())
            };
            let mut per: Vec<Vec<(f64, f64)>> = vec![Vec::new(); owners.len()];
            for z in &now.eigs {
                let o = owner_of(*z);
                let k = owners.iter().position(|x| *x == o).unwrap_or(owners.len() - 1);
                per[k].push((z.re, z.im));
            }
            for (k, pts) in per.into_iter().enumerate() {
                if pts.is_empty() {
                    continue;
                }
                poles_json
                    .insert(owners[k].clone(), serde_json::json!(pts.iter().map(|p| [p.0, p.1]).collect::<Vec<_>>()));
                legend_owner.push(owners[k].clone());
                extras.current.push(PoleSeries {
                    label: owner_label(net, &owners[k]),
                    color: net.color_of(&owners[k]),
                    points: pts,
                });
            }
            // The view follows the rightmost control-band modes (below
            // 300 Hz; the lines' own LC resonances sit far above) and any
            // unstable one.
            let view_modes: Vec<&ModeInfo> =
                now.modes.iter().filter(|m| m.freq_hz < 300.0 || m.eigenvalue[0] >= 0.0).take(6).collect();
            for m in view_modes {
                dominant_pts.push((m.eigenvalue[0], m.eigenvalue[1]));
                dominant_pts.push((m.eigenvalue[0], -m.eigenvalue[1]));
            }
        }
        let n_loci: usize =
            net.loci.as_ref().map_or(0, |(_, l)| l.branches.iter().map(|b| b.iter().flatten().count()).sum());
        let mut view = ranges_for(dominant_pts.iter().copied());
        view.re.0 = view.re.0.min(-10.0);
        view.re.1 = view.re.1.max(3.0);
        view.im_hz.1 = view.im_hz.1.max(5.0);
        view.im_hz.0 = -view.im_hz.1;
        // Hold the view while the poles stay inside it and fill half of it:
        // the axes keep still during a drag and the cached background
        // (axes, loci) is reused.
        let view = match net.held_view {
            Some(h) if holds_loosely(&h, &view) => h,
            _ => view,
        };
        net.held_view = Some(view);
        extras.view = Some(view);
        extras.selected = net.selected.map(|z| (z.re, z.im));
        let ratio = fit_canvas(&canvas) * plot_scale();
        let data = PoleMapData { series: vec![], pixel_ratio: ratio };
        let (w, h) = (canvas.width(), canvas.height());
        let loci_key = net.loci.as_ref().map(|l| l.0.clone()).unwrap_or_default();
        let key = format!("{view:?}|{w}x{h}|{ratio}|{loci_key}");
        let mut res: Result<crate::plot::pole_map::PlotFrame, wasm_bindgen::JsValue> =
            Ok(crate::plot::pole_map::PlotFrame { x_px: (0, 0), y_px: (0, 0), ranges: view });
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
            net.bg_draws += 1;
        }
        if res.is_ok() {
            res = canvas
                .get_context("2d")
                .ok()
                .flatten()
                .and_then(|c| c.dyn_into::<web_sys::CanvasRenderingContext2d>().ok())
                .ok_or_else(|| wasm_bindgen::JsValue::from_str("the canvas has no 2D context"))
                .and_then(|ctx| ctx.draw_image_with_html_canvas_element(&bg_canvas, 0.0, 0.0))
                .and_then(|_| {
                    extras.layers = PoleMapLayers::Foreground;
                    draw_raw(&canvas, ratio, |area, _| draw_pole_map_with(area, &data, &extras))
                });
        }
        match res {
            Ok(frame) => {
                net.frame = Some(frame);
                let err = match &net.now {
                    Some(Err(e)) => format!("No operating point: {e}."),
                    _ => String::new(),
                };
                drop(inner);
                self.set_text("net-pole-error", &err);
            }
            Err(e) => {
                drop(inner);
                self.set_text("net-pole-error", &format!("The pole map could not be drawn: {}.", js_text(&e)));
            }
        }
        let inner = self.inner.borrow();
        let net = &inner.net;
        let _ = canvas.set_attribute("data-poles", &serde_json::Value::Object(poles_json).to_string());
        let _ = canvas.set_attribute("data-loci-points", &n_loci.to_string());
        let _ = canvas.set_attribute("data-param", &net.path);
        let _ = canvas.set_attribute("data-value", &fmt_num(net.value()));
        let _ = canvas.set_attribute("data-owners", &legend_owner.join(","));
        let _ = canvas.set_attribute("data-bg-draws", &net.bg_draws.to_string());
        let _ = canvas.set_attribute(
            "data-selected",
            &net.selected.map(|z| format!("{},{}", z.re, z.im.abs())).unwrap_or_default(),
        );
    }

    /// The selected pole's reading and its participation by device.
    pub(super) fn net_draw_pole_info(&self) {
        self.net_draw_sens();
        let Some(pf) = self.net_canvas("net-pf") else { return };
        let inner = self.inner.borrow();
        let net = &inner.net;
        let mode = match (&net.now, net.selected) {
            (Some(Ok(now)), Some(z)) => now.nearest(z).cloned(),
            _ => None,
        };
        let (bars, title, color) = match &mode {
            Some(m) => {
                let [re, im] = m.eigenvalue;
                let owner = dominant(m).to_string();
                let pm = if im.abs() > 0.0 { format!(" &plusmn; j{:.1}", im.abs()) } else { String::new() };
                let verdict = if re < 0.0 { "stable" } else { "<b class=\"bad\">unstable</b>" };
                let states: String = m
                    .participation
                    .iter()
                    .take(5)
                    .map(|(s, p)| format!("{} {:.0}&nbsp;%", esc(s), 100.0 * p))
                    .collect::<Vec<_>>()
                    .join(", ");
                let html = format!(
                    "<p><span class=\"swatch\" style=\"background:{c}\"></span>pole led by <b>{o}</b>, {verdict}</p>\
                     <dl class=\"params\"><dt>&lambda;</dt><dd>{re:.2}{pm} 1/s</dd>\
                     <dt>damped frequency |Im&nbsp;&lambda;|/2&pi;</dt><dd>{f:.2} Hz</dd>\
                     <dt>natural frequency |&lambda;|/2&pi;</dt><dd>{fn_:.2} Hz</dd>\
                     <dt>damping ratio &zeta;</dt><dd>{z:.4}</dd></dl>\
                     <p class=\"help states\">top states: {states}</p>",
                    c = hex(net.color_of(&owner)),
                    o = esc(&owner_label(net, &owner)),
                    f = m.freq_hz,
                    fn_ = m.natural_hz,
                    z = m.damping,
                );
                let bars: Vec<(String, f64)> = m
                    .participation_by_device
                    .iter()
                    .filter(|(_, p)| *p > 0.0005)
                    .map(|(n, p)| (if n == NETWORK_OWNER { "network".to_string() } else { n.clone() }, *p))
                    .collect();
                drop(inner);
                self.set_html("net-pole-info", &html);
                let inner = self.inner.borrow();
                (bars, format!("participation by device at {:.2} Hz", m.freq_hz), inner.net.color_of(&owner))
            }
            None => {
                drop(inner);
                self.set_html("net-pole-info", "<p class=\"help\">Point at or click a pole on the map.</p>");
                (vec![], String::new(), GRID)
            }
        };
        let _ = pf.set_attribute("data-bars", &bars.len().to_string());
        let _ = pf.set_attribute(
            "data-devices",
            &bars.iter().map(|(n, p)| format!("{n}:{p:.3}")).collect::<Vec<_>>().join(","),
        );
        let _ = draw_on(&pf, |area, ratio| {
            draw_bar_chart(
                area,
                &BarChart { title, x_label: "participation factor".into(), bars, color, pixel_ratio: ratio },
            )
        });
    }

    pub(super) fn net_draw_bode(&self) {
        let Some(canvas) = self.net_canvas("net-bode") else { return };
        let inner = self.inner.borrow();
        let net = &inner.net;
        let which = net.entry.clone();
        let (mut mag, mut phase) = (Vec::new(), Vec::new());
        let mut err = String::new();
        match &net.bode {
            Some(Ok((pts, zbase))) => {
                let dev_color = net
                    .spec()
                    .devices
                    .iter()
                    .find(|d| d.bus == net.bus && d.in_service)
                    .map(|d| (d.name.clone(), net.color_of(&d.name)));
                let zb = Complex64::new(*zbase, 0.0);
                let mut push = |label: String, color, ys: Vec<(f64, Complex64)>| {
                    mag.push(LineSeries {
                        label,
                        color,
                        points: ys.iter().map(|(f, v)| (*f, v.norm())).collect(),
                        dashed: false,
                    });
                    phase.push(LineSeries {
                        label: String::new(),
                        color,
                        points: ys.iter().map(|(f, v)| (*f, v.arg() * 180.0 / PI)).collect(),
                        dashed: false,
                    });
                };
                if let Some((name, c)) = dev_color {
                    let ys: Vec<(f64, Complex64)> =
                        pts.iter().filter_map(|p| p.y_device.map(|y| (p.f_hz, entry(&(y * zb), &which)))).collect();
                    push(format!("{name} (device at {})", net.bus), c, ys);
                }
                let ys: Vec<(f64, Complex64)> = pts.iter().map(|p| (p.f_hz, entry(&(p.y_rest * zb), &which))).collect();
                push(format!("rest of the system seen from {}", net.bus), GRID, ys);
            }
            Some(Err(e)) => err = format!("No admittance at bus {}: {e}.", net.bus),
            None => {}
        }
        drop(inner);
        let sym = match which.as_str() {
            "yp" => "Y+".to_string(),
            "ym" => "Y\u{2212}".to_string(),
            w => format!("Y{w}"),
        };
        let n = mag.iter().map(|s| s.points.len()).max().unwrap_or(0);
        let res = draw_on(&canvas, |area, ratio| draw_bode(area, &sym, mag, phase, ratio));
        if let Err(e) = res {
            err = format!("The Bode plot could not be drawn: {}. {err}", js_text(&e));
        }
        self.set_text("net-bode-error", &err);
        let _ = canvas.set_attribute("data-points", &n.to_string());
        let d: u64 = canvas.get_attribute("data-draws").and_then(|v| v.parse().ok()).unwrap_or(0);
        let _ = canvas.set_attribute("data-draws", &(d + 1).to_string());
    }

    pub(super) fn net_draw_td(&self) {
        let Some(canvas) = self.net_canvas("net-waveforms") else { return };
        let inner = self.inner.borrow();
        let net = &inner.net;
        let k = match net.signal.as_str() {
            "q" => 1,
            "v" => 2,
            "w" => 3,
            _ => 0,
        };
        let y_label = ["P  (pu of its rating)", "Q  (pu of its rating)", "|v|  (pu)", "\u{03c9}/2\u{03c0}  (Hz)"][k];
        let mut series = Vec::new();
        if let Some(Ok(r)) = &net.td {
            for (d, s) in r.devices.iter().zip(&r.series) {
                let pts: Vec<(f64, f64)> =
                    r.t.iter().zip(s).map(|(t, x)| (*t, if k == 3 { x[3] / (2.0 * PI) } else { x[k] })).collect();
                series.push(LineSeries { label: d.clone(), color: net.color_of(d), points: pts, dashed: false });
            }
        }
        let mut notes = net.td.as_ref().map(|run| network_notes(run, |d| net.color_of(d))).unwrap_or_default();
        drop(inner);
        let res = draw_on(&canvas, |area, ratio| {
            draw_line_chart(
                area,
                &LineChart {
                    title: String::new(),
                    x_label: "t  (s)".into(),
                    y_label: y_label.into(),
                    x_log: false,
                    y_log: false,
                    series,
                    pixel_ratio: ratio,
                },
            )
        });
        if let Err(e) = res {
            notes.push(format!("<li class=\"bad\">The plot could not be drawn: {}</li>", esc(&js_text(&e))));
        }
        self.set_html("net-td-notes", &notes.join(""));
        let d: u64 = canvas.get_attribute("data-draws").and_then(|v| v.parse().ok()).unwrap_or(0);
        let _ = canvas.set_attribute("data-draws", &(d + 1).to_string());
    }

    /// Stable or not, the least-damped mode, the boundary of the locus
    /// parameter in its range.
    pub(super) fn net_write_readouts(&self) {
        let inner = self.inner.borrow();
        let net = &inner.net;
        let mut rows = Vec::new();
        let (stable, html) = match &net.now {
            Some(Ok(now)) => (Some(now.max_re < 0.0), Self::net_now_html(net, now)),
            Some(Err(e)) => (None, format!("<p class=\"bad\">No operating point: {}.</p>", esc(e))),
            None => (None, String::new()),
        };
        rows.push(html);
        let loci_fresh = net.loci.as_ref().is_some_and(|l| l.0 == net.loci_key());
        let (crit_value, crit_f) = match &net.loci {
            Some((_, l)) => {
                let pending = if loci_fresh { "" } else { " <span class=\"help\">(updating\u{2026})</span>" };
                let name = esc(&net.path);
                let body = if l.crossings.is_empty() {
                    match l.stable_ends {
                        (Some(true), Some(true)) => format!("stable over the whole range of {name}"),
                        (Some(false), Some(false)) => format!("unstable over the whole range of {name}"),
                        _ => match &l.first_error {
                            Some(e) => format!(
                                "no boundary found in the range of {name} ({} points without an operating point: {})",
                                l.failed,
                                esc(e)
                            ),
                            None => format!("no change of stability in the range of {name}"),
                        },
                    }
                } else {
                    l.crossings
                        .iter()
                        .map(|c| {
                            let devices = devices_of(&c.states);
                            format!(
                                "<b>{name} = {}</b> (unstable {} it), a {:.1} Hz mode of {}",
                                fmt_num(c.zg),
                                if c.unstable_above { "above" } else { "below" },
                                c.freq_hz,
                                esc(&devices)
                            )
                        })
                        .collect::<Vec<_>>()
                        .join("; ")
                };
                rows.push(format!(
                    "<p><b>Boundary</b> of {name} in {} .. {}: {body}{pending}</p>",
                    fmt_num(net.range.0.min(net.range.1)),
                    fmt_num(net.range.0.max(net.range.1))
                ));
                let c = l.crossings.first();
                (
                    c.map(|c| fmt_num(c.zg)).unwrap_or_default(),
                    c.map(|c| format!("{:.3}", c.freq_hz)).unwrap_or_default(),
                )
            }
            None => {
                rows.push("<p class=\"help\">Boundary: computing the locus\u{2026}</p>".into());
                (String::new(), String::new())
            }
        };
        drop(inner);
        self.set_html("net-readouts", &rows.join(""));
        if let Some(e) = self.doc.get_element_by_id("net-readouts") {
            let _ = e.set_attribute("data-stable", &stable.map(|s| s.to_string()).unwrap_or_else(|| "none".into()));
            let _ = e.set_attribute("data-crit", &crit_value);
            let _ = e.set_attribute("data-crit-f", &crit_f);
            let _ = e.set_attribute("data-crit-pending", if loci_fresh { "false" } else { "true" });
        }
    }

    fn net_now_html(net: &NetView, now: &Now<NetworkSystem>) -> String {
        let verdict = if now.max_re < 0.0 {
            format!("<b class=\"good\">stable</b> (rightmost real part {:.2} 1/s)", now.max_re)
        } else {
            format!("<b class=\"bad\">unstable</b> (rightmost real part +{:.2} 1/s)", now.max_re)
        };
        // The least-damped oscillatory mode, as the readouts module reads it.
        let least = stability_of_modes(&now.modes)
            .map(|r| {
                let m = &r.least_damped;
                format!(
                    "<p><b>Least-damped mode</b>: &lambda; = {:.2} &plusmn; j{:.1} 1/s, {:.2} Hz, &zeta; = {:.3}; {}</p>",
                    m.eigenvalue[0],
                    m.eigenvalue[1].abs(),
                    m.freq_hz,
                    m.damping,
                    esc(&who(&m.devices))
                )
            })
            .unwrap_or_default();
        format!(
            "<p><b>At {} = {}</b>: {verdict}; {} states.</p>{least}",
            esc(&net.path),
            fmt_num(net.value()),
            now.eigs.len()
        )
    }
}

/// Whether the held view `h` still suits the view `r` the poles ask for:
/// `r` inside `h` and spanning at least a quarter of it each way. Looser
/// than the four-mode view's: a network's many poles shift the asked view
/// at every step, and every change of view redraws the loci.
fn holds_loosely(h: &crate::plot::pole_map::PoleMapRanges, r: &crate::plot::pole_map::PoleMapRanges) -> bool {
    let inside = h.re.0 <= r.re.0 && r.re.1 <= h.re.1 && r.im_hz.1 <= h.im_hz.1;
    let fills = (r.re.1 - r.re.0) >= 0.25 * (h.re.1 - h.re.0) && r.im_hz.1 >= 0.25 * h.im_hz.1;
    inside && fills
}

impl App {
    /// The ranked parameters of the selected pole, when the ranking is for
    /// it (else "computing" or nothing).
    pub(super) fn net_draw_sens(&self) {
        let html = {
            let inner = self.inner.borrow();
            let net = &inner.net;
            let key = net.sens_key();
            match &net.sens {
                _ if key.is_empty() => String::new(),
                Some((k, Ok(r))) if *k == key => {
                    let items: String = r
                        .ranked
                        .iter()
                        .take(6)
                        .map(|r| {
                            format!(
                                "<li data-param=\"{}\" data-re=\"{}\">{} <span class=\"sens-v\">{:+} 1/s</span></li>",
                                esc(&r.param),
                                r.re_scaled,
                                esc(&r.direction),
                                crate::page::catalogue::round_sig(r.re_scaled, 3)
                            )
                        })
                        .collect();
                    format!(
                        "<p class=\"sens-h\"><b>What moves this pole</b> (Re of p d&lambda;/dp: the shift of its real part for a +100 % change)</p><ol class=\"sens-list\">{items}</ol>"
                    )
                }
                Some((k, Err(e))) if *k == key => {
                    format!("<p class=\"help\">No ranking for this pole: {}.</p>", esc(e))
                }
                _ => "<p class=\"help\">Ranking the parameters that move this pole\u{2026}</p>".into(),
            }
        };
        self.set_html("net-pole-sens", &html);
    }
}

/// The devices a crossing's top states belong to (`device.state` names),
/// with their summed share.
pub fn devices_of(states: &[(String, f64)]) -> String {
    let mut sums: Vec<(String, f64)> = Vec::new();
    for (s, p) in states {
        let dev = s.split('.').next().unwrap_or(s).to_string();
        match sums.iter_mut().find(|x| x.0 == dev) {
            Some(x) => x.1 += p,
            None => sums.push((dev, *p)),
        }
    }
    sums.sort_by(|a, b| b.1.total_cmp(&a.1));
    sums.truncate(3);
    who(&sums)
}
