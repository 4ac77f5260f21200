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
//! view's controls.

mod controls;
mod diagram;
mod draw;
mod export;

use super::App;
use crate::analysis::eigen::eigenvalues;
use crate::analysis::network::modal::{linearise_network, network_modes, NetLinearisation, NetMode};
use crate::analysis::network::port::{cut_at_bus, BusAdmittancePoint};
use crate::model::network::presets::NETWORK_PRESETS;
use crate::model::network::NetworkSpec;
use crate::page::catalogue::round_sig;
use crate::page::compute::Locus;
use crate::page::jobs::{JobKind, JobSpec, NetTdResult, Ranking};
use crate::page::network::editor::{has_states, NetworkEditor};
use crate::page::network::url::{decode, encode, NetUrlState, NetView as UrlView};
use crate::plot::diagram::DiagramHit;
use crate::plot::palette::device_color;
use crate::plot::pole_map::PlotFrame;
use crate::web::dom::{performance_now, set_timeout};
use num_complex::Complex64;
use std::rc::Rc;
use wasm_bindgen::JsValue;

/// Points of the network locus.
pub const NET_LOCUS_POINTS: usize = 100;
/// Frequencies of the bus Bode plot (log-spaced, 0.5 Hz to 2 kHz).
const NET_BODE_POINTS: usize = 120;

/// What the time-domain run does at its step.
#[derive(Clone, Debug, PartialEq)]
pub enum NetStep {
    /// The locus parameter moves to this value.
    Param(f64),
    /// This line is switched out.
    Trip(String),
}

/// The reading at the current value: poles, modes, the operating point.
pub struct NetNow {
    pub lin: NetLinearisation,
    pub eigs: Vec<Complex64>,
    /// One per eigenvalue with `Im >= 0`, rightmost first.
    pub modes: Vec<NetMode>,
    pub max_re: f64,
}

impl NetNow {
    /// The mode nearest `z` (either sign of Im).
    pub fn nearest(&self, z: Complex64) -> Option<&NetMode> {
        let zc = Complex64::new(z.re, z.im.abs());
        self.modes.iter().min_by(|a, b| {
            let da = (Complex64::new(a.eigenvalue[0], a.eigenvalue[1]) - zc).norm();
            let db = (Complex64::new(b.eigenvalue[0], b.eigenvalue[1]) - zc).norm();
            da.total_cmp(&db)
        })
    }
}

/// The network view's state and results.
pub struct NetView {
    /// Whether the view has been shown (its results computed) yet.
    pub live: bool,
    /// The preset the network started from (`custom` after an import).
    pub preset: String,
    /// The last good network (every edit goes through it).
    pub ed: NetworkEditor,
    /// The locus parameter's path and range.
    pub path: String,
    pub range: (f64, f64),
    pub step: NetStep,
    /// The bus of the Bode plot.
    pub bus: String,
    /// Bode entry: `yp`, `ym`, `dd`, `dq`, `qd`, `qq`.
    pub entry: String,
    /// Time-domain signal: `p`, `q`, `v`, `w`.
    pub signal: String,
    /// The selected pole (1/s).
    pub selected: Option<Complex64>,
    /// What the editor shows (a device, line or bus), or nothing.
    pub editing: Option<DiagramHit>,
    pub now: Option<Result<NetNow, String>>,
    pub loci: Option<(String, Rc<Locus>)>,
    /// The admittances at `bus` and the system's impedance base (ohm).
    pub bode: Option<Result<(Vec<BusAdmittancePoint>, f64), String>>,
    pub td: Option<Result<NetTdResult, String>>,
    /// The ranked parameters of the selected pole (worker job `net-sens`):
    /// the key they are for and the ranking.
    pub sens: Option<(String, Result<Ranking, String>)>,
    pub frame: Option<PlotFrame>,
    pub freqs: Vec<f64>,
    pub draws: u64,
    pub defer_gen: u64,
    /// Where the last synchronous recompute spent its time (ms).
    pub timing: String,
    /// Bumped by every recompute (a pending admittance update is stale).
    pub bode_gen: u64,
    /// What the diagram on screen shows (skip identical redraws).
    pub diagram_key: String,
    /// The pole map's held view, its off-screen background (axes, loci)
    /// and what that shows.
    pub held_view: Option<crate::plot::pole_map::PoleMapRanges>,
    pub bg: Option<web_sys::HtmlCanvasElement>,
    pub bg_key: String,
    pub bg_draws: u64,
}

impl Default for NetView {
    fn default() -> Self {
        let p = &NETWORK_PRESETS[1];
        let ed = NetworkEditor::from_preset(p.name).unwrap_or_else(|_| NetworkEditor::empty());
        let mut v = NetView {
            live: false,
            preset: p.name.into(),
            ed,
            path: String::new(),
            range: (0.0, 1.0),
            step: NetStep::Param(0.0),
            bus: String::new(),
            entry: "yp".into(),
            signal: "p".into(),
            selected: None,
            editing: None,
            now: None,
            loci: None,
            bode: None,
            td: None,
            sens: None,
            frame: None,
            freqs: crate::analysis::admittance::log_grid(0.5, 2000.0, NET_BODE_POINTS).unwrap_or_default(),
            draws: 0,
            defer_gen: 0,
            timing: String::new(),
            bode_gen: 0,
            diagram_key: String::new(),
            held_view: None,
            bg: None,
            bg_key: String::new(),
            bg_draws: 0,
        };
        v.adopt_preset_settings(p.name);
        v
    }
}

impl NetView {
    /// The last good network.
    pub fn spec(&self) -> &NetworkSpec {
        self.ed.spec()
    }

    /// The preset's locus parameter, step and a bus with a device.
    pub fn adopt_preset_settings(&mut self, name: &str) {
        if let Some(p) = NETWORK_PRESETS.iter().find(|p| p.name == name) {
            self.path = p.locus.0.into();
            self.range = (p.locus.1, p.locus.2);
        } else {
            self.path = self.spec().param_paths().into_iter().find(|p| p.starts_with("lines.")).unwrap_or_default();
            let v = self.value();
            self.range = if v.is_finite() { controls::locus_range(self.spec(), &self.path) } else { (0.0, 1.0) };
        }
        // The preset's own step where it moves the locus parameter or trips
        // a line; otherwise the parameter 10 % down.
        let st = self.spec().step.clone();
        self.step = match st {
            Some(s) if s.trip.is_some() => NetStep::Trip(s.trip.unwrap_or_default()),
            Some(s)
                if s.param.as_deref().map(crate::model::network::path::network_path).as_deref()
                    == Some(self.path.as_str())
                    && s.to.is_some() =>
            {
                NetStep::Param(s.to.unwrap_or(0.0))
            }
            _ => NetStep::Param(round_sig(self.value() * 0.9, 3)),
        };
        self.bus = self.spec().devices.iter().find(|d| d.in_service).map(|d| d.bus.clone()).unwrap_or_default();
        self.selected = None;
        self.editing = None;
        self.loci = None;
        self.td = None;
    }

    /// The current value of the locus parameter (NaN if the path is gone).
    pub fn value(&self) -> f64 {
        self.spec().get_param(&self.path).unwrap_or(f64::NAN)
    }

    /// The network the run and the export use: the spec with its step.
    pub fn spec_with_step(&self) -> NetworkSpec {
        let mut s = self.spec().clone();
        let t = s.step.as_ref().map(|st| st.t).unwrap_or(1.0);
        s.step = Some(match &self.step {
            NetStep::Param(to) => crate::model::network::spec::NetStepSpec {
                t,
                param: Some(self.path.clone()),
                to: Some(*to),
                trip: None,
            },
            NetStep::Trip(l) => {
                crate::model::network::spec::NetStepSpec { t, param: None, to: None, trip: Some(l.clone()) }
            }
        });
        s
    }

    /// What the loci depend on: the network with the parameter's own value
    /// blanked, the path and the range.
    pub fn loci_key(&self) -> String {
        let mut s = self.spec().clone();
        s.step = None;
        if let Ok(v) = s.param_mut(&self.path) {
            *v = 0.0;
        }
        format!("{}|{}|{}|{}", s.to_json(), self.path, self.range.0, self.range.1)
    }

    /// What a run depends on: the whole network and its step.
    pub fn td_key(&self) -> String {
        self.spec_with_step().to_json()
    }

    /// What the ranking of the selected pole depends on: the network and
    /// the pole.
    pub fn sens_key(&self) -> String {
        match self.selected {
            Some(z) => format!("{}|{:.9e}|{:.9e}", self.spec().to_json(), z.re, z.im.abs()),
            None => String::new(),
        }
    }

    /// The colour of device `name` (its mode's hue, shaded by how many
    /// devices of that mode come before it); grey for the network.
    pub fn color_of(&self, name: &str) -> (u8, u8, u8) {
        let Some(k) = self.spec().devices.iter().position(|d| d.name == name) else {
            return crate::plot::palette::NETWORK;
        };
        let mode = self.spec().devices[k].mode;
        let nth = self.spec().devices[..k].iter().filter(|d| d.mode == mode).count();
        device_color(mode_name(mode), nth)
    }

    /// The admittances at the chosen bus, from the linearisation of
    /// [`Self::compute_now`].
    pub fn compute_bode(&mut self) {
        let bode = match &self.now {
            Some(Ok(now)) => cut_at_bus(&now.lin, &self.bus)
                .and_then(|c| Ok((c.curve(&self.freqs)?, c.zbase)))
                .map_err(|e| e.to_string()),
            Some(Err(e)) => Err(e.clone()),
            None => return,
        };
        self.bode = Some(bode);
    }

    /// Recomputes the poles and modes at the current value.
    pub fn compute_now(&mut self) {
        if !has_states(self.spec()) {
            let why = "the network has no device in service yet: add one (Add device) or pick a preset".to_string();
            self.bode = Some(Err(why.clone()));
            self.now = Some(Err(why));
            return;
        }
        let lin = match linearise_network(self.spec()) {
            Ok(l) => l,
            Err(e) => {
                self.bode = Some(Err(e.to_string()));
                self.now = Some(Err(e.to_string()));
                return;
            }
        };
        let t1 = performance_now();
        self.now = Some(match eigenvalues(&lin.a_pu) {
            Ok(eigs) => {
                let t2 = performance_now();
                let modes = network_modes(&lin, &eigs);
                self.timing = format!("eig {:.2} modes {:.2}", t2 - t1, performance_now() - t2);
                let max_re = eigs.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
                Ok(NetNow { lin, eigs, modes, max_re })
            }
            Err(e) => Err(e.to_string()),
        });
    }
}

/// The paper name of a mode.
pub fn mode_name(m: crate::model::mode::Mode) -> &'static str {
    crate::model::mode::Mode::PAPER.iter().find(|(_, x)| *x == m).map(|(n, _)| *n).unwrap_or("mode")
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
        let t0 = performance_now();
        self.inner.borrow_mut().net.compute_now();
        let t1 = performance_now();
        if model {
            self.net_request_loci();
        }
        self.net_keep_selection();
        self.net_redraw();
        // The admittances and the diagram follow in the next task: the
        // poles and readouts are on screen first.
        let gen = {
            let mut inner = self.inner.borrow_mut();
            inner.net.bode_gen += 1;
            inner.net.bode_gen
        };
        set_timeout(0, move || {
            let Some(app) = App::global() else { return };
            if app.inner.borrow().net.bode_gen != gen {
                return;
            }
            let t = performance_now();
            app.inner.borrow_mut().net.compute_bode();
            app.net_draw_bode();
            app.net_draw_diagram();
            if let Some(body) = app.doc.body() {
                let _ = body.set_attribute("data-net-bode-ms", &format!("{:.3}", performance_now() - t));
            }
        });
        if let Some(body) = self.doc.body() {
            let _ = body.set_attribute("data-net-compute-ms", &format!("{:.3}", t1 - t0));
            let _ = body.set_attribute("data-net-compute-parts", &self.inner.borrow().net.timing);
            let _ = body.set_attribute("data-net-sync-ms", &format!("{:.3}", performance_now() - t0));
        }
        self.net_schedule_deferred();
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
        let mut inner = self.inner.borrow_mut();
        inner.net.draws += 1;
        if let Some(c) = self.doc.get_element_by_id("net-pole-map") {
            let _ = c.set_attribute("data-draws", &inner.net.draws.to_string());
        }
    }

    /// Every plot of the view, as it is (after a resize).
    pub(super) fn net_redraw_everything(&self) {
        self.inner.borrow_mut().net.diagram_key.clear();
        self.net_redraw();
        self.net_draw_diagram();
        self.net_draw_bode();
        self.net_draw_td();
    }

    /// Keeps the selected pole on its mode (nearest pole now); the
    /// least-damped one when nothing is selected.
    fn net_keep_selection(&self) {
        let mut inner = self.inner.borrow_mut();
        let net = &mut inner.net;
        let Some(Ok(now)) = &net.now else { return };
        // The rightmost pole by default: the one that decides stability.
        net.selected = match net.selected {
            Some(z) => now.eigs.iter().copied().min_by(|a, b| (a - z).norm().total_cmp(&(b - z).norm())),
            None => now
                .modes
                .iter()
                .find(|m| m.freq_hz < 300.0 || m.eigenvalue[0] >= 0.0)
                .or(now.modes.first())
                .map(|m| Complex64::new(m.eigenvalue[0], m.eigenvalue[1])),
        };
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
            (key, s.to_json(), n.path.clone(), n.range)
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
        set_timeout(DEFER_MS, move || {
            let Some(app) = App::global() else { return };
            if app.inner.borrow().net.defer_gen != gen {
                return;
            }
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
        let json = self.inner.borrow().net.spec_with_step().to_json();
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
    pub(super) fn net_td_result(&self, run: Result<NetTdResult, String>) {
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
            (key, n.spec().to_json(), z)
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

/// Reads the page's URL: `view=network` and the network view's keys, or
/// the four-mode view's query. Returns whether the network view is shown,
/// both views' states and a sentence for every parameter that could not be
/// used.
pub fn from_query(search: &str) -> (bool, crate::page::state::PageState, NetView, Vec<String>) {
    use crate::page::state::PageState;
    let q = search.strip_prefix('?').unwrap_or(search);
    let is_view = |kv: &&str| kv.starts_with("view=");
    let view = q.split('&').find(is_view).map(|kv| crate::page::url::decode(&kv[5..])).unwrap_or_default();
    let rest: Vec<&str> = q.split('&').filter(|kv| !is_view(kv)).collect();
    let mut errors = Vec::new();
    match view.as_str() {
        "network" => {
            let (net_view, errs) = NetView::from_query(&rest.join("&"));
            (true, PageState::default_page(), net_view, errs)
        }
        v => {
            if !v.is_empty() && v != "modes" {
                errors.push(format!("URL parameter view: \u{201c}{v}\u{201d} is not modes or network; showing modes."));
            }
            let (st, errs) = PageState::from_query(&rest.join("&"));
            errors.extend(errs);
            (false, st, NetView::default(), errors)
        }
    }
}

impl NetView {
    /// The view from the network part of the page's query (see
    /// [`crate::page::network::url`]; `step`, `signal` and `entry` are read
    /// here). Anything unusable is a sentence, and the default network is
    /// shown instead.
    pub fn from_query(q: &str) -> (NetView, Vec<String>) {
        let mut v = NetView::default();
        let mut errors = Vec::new();
        let names_network = q.split('&').any(|kv| kv.starts_with("net=") || kv.starts_with("spec="));
        if !names_network {
            return (v, errors);
        }
        let state = match decode(q) {
            Ok(s) => s,
            Err(e) => {
                errors.push(format!("The network in the URL could not be read ({e}); showing {}.", v.preset));
                return (v, errors);
            }
        };
        let ed = match NetworkEditor::new(state.spec) {
            Ok(ed) => ed,
            Err(e) => {
                errors.push(format!("The network in the URL is not usable ({}); showing {}.", e.message, v.preset));
                return (v, errors);
            }
        };
        let pairs: Vec<(String, String)> = q
            .split('&')
            .filter(|kv| !kv.is_empty())
            .map(|kv| {
                let (k, x) = kv.split_once('=').unwrap_or((kv, ""));
                (crate::page::url::decode(k), crate::page::url::decode(x))
            })
            .collect();
        let get = |k: &str| pairs.iter().find(|(a, _)| a == k).map(|(_, b)| b.clone());
        v.ed = ed;
        v.preset = get("net").unwrap_or_else(|| "custom".into());
        let p = v.preset.clone();
        v.adopt_preset_settings(&p);
        if let Some((path, from, to)) = state.view.locus {
            v.path = path;
            v.range = (from, to);
        }
        if let Some(b) = state.view.bus {
            v.bus = b;
        }
        v.editing = state.view.selected;
        match get("step").as_deref().map(|s| s.split_once(':').unwrap_or((s, ""))) {
            None => {}
            Some(("trip", l)) if v.spec().line(l).is_some() => v.step = NetStep::Trip(l.to_string()),
            Some(("to", x)) if x.parse::<f64>().is_ok_and(f64::is_finite) => {
                v.step = NetStep::Param(x.parse().unwrap_or(0.0))
            }
            Some((a, b)) => errors.push(format!(
                "URL parameter step: \u{201c}{a}:{b}\u{201d} is neither to:VALUE nor trip:LINE of this network; kept the preset's."
            )),
        }
        let checks: [(&str, &[&str]); 2] =
            [("signal", &["p", "q", "v", "w"]), ("entry", &["yp", "ym", "dd", "dq", "qd", "qq"])];
        for (key, allowed) in checks {
            if let Some(x) = get(key) {
                if allowed.contains(&x.as_str()) {
                    if key == "signal" {
                        v.signal = x;
                    } else {
                        v.entry = x;
                    }
                } else {
                    errors.push(format!(
                        "URL parameter {key}: \u{201c}{x}\u{201d} is not one of {}.",
                        allowed.join(", ")
                    ));
                }
            }
        }
        (v, errors)
    }

    /// The network view as a query string (without `?`).
    pub fn to_query(&self) -> String {
        let state = NetUrlState {
            spec: self.spec().clone(),
            view: UrlView {
                locus: Some((self.path.clone(), self.range.0, self.range.1)),
                bus: (!self.bus.is_empty()).then(|| self.bus.clone()),
                selected: self.editing.clone(),
            },
        };
        let step = match &self.step {
            NetStep::Param(to) => format!("to:{to}"),
            NetStep::Trip(l) => format!("trip:{}", crate::page::network::url::pct_encode(l)),
        };
        format!("view=network&{}&step={step}&signal={}&entry={}", encode(&state), self.signal, self.entry)
    }
}
