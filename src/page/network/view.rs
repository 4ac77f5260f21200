//! The network view's view-model (`#view` = `network`): the network being
//! edited, the locus parameter and its range, the step of the run, the
//! Bode bus and entry, the shown signal, the selected pole and element, and
//! the results on screen; its cache keys (what the loci, the run and the
//! ranking depend on), the preset defaults and its URL form. Plain Rust:
//! `web/app/net` wraps it with the DOM and the canvases.

use super::catalogue::{known_from_catalogue, locus_params};
use super::editor::{has_states, NetworkEditor};
use super::map_request::NetMapChoice;
use super::url::{decode, encode, NetUrlState, NetUrlView};
use crate::analysis::eigen::eigenvalues;
use crate::analysis::modal::modes;
use crate::analysis::network::bus_admittance::{closed_loop_at_bus, BusAdmittancePu};
use crate::analysis::network::bus_sequence::{bus_sequence, BusSequencePoint, ClosedLoopKind};
use crate::analysis::network::modal::linearise_network;
use crate::analysis::network::port::{cut_at_bus, BusAdmittancePoint};
use crate::model::network::presets::NETWORK_PRESETS;
use crate::model::network::NetworkSpec;
use crate::model::network::NetworkSystem;
use crate::page::catalogue::round_sig;
use crate::page::compute::{Locus, Now};
use crate::page::input::{read_number, Decimal};
use crate::page::jobs::Ranking;
use crate::page::run::TdResult;
use crate::plot::diagram::DiagramHit;
use crate::plot::palette::device_color;
use num_complex::Complex64;
use std::rc::Rc;

/// Points of the network locus.
pub const NET_LOCUS_POINTS: usize = 100;
/// Frequencies of the bus Bode plot (log-spaced, 0.5 Hz to 2 kHz).
pub const NET_BODE_POINTS: usize = 120;

/// What the time-domain run does at its step.
#[derive(Clone, Debug, PartialEq)]
pub enum NetStep {
    /// The locus parameter moves to this value.
    Param(f64),
    /// This line is switched out.
    Trip(String),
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
    /// The reading at the current value: poles, modes, the linearisation.
    pub now: Option<Result<Now<NetworkSystem>, String>>,
    /// The loci on screen and the key they are for.
    pub loci: Option<(String, Rc<Locus>)>,
    /// The admittances at `bus` and the system's impedance base (ohm).
    pub bode: Option<Result<(Vec<BusAdmittancePoint>, f64), String>>,
    /// SimplusGT's closed-loop bus admittance (MODEL.md section 13) when a
    /// SimplusGT device sits at `bus`, pu of the system base.
    pub closed_loop: Option<Vec<BusAdmittancePu>>,
    /// `Y_dq+` of the device at `bus`, the rest and the closed loop over
    /// negative and positive frequency (what the `yp` plot draws), and
    /// what the closed loop is there.
    pub sequence: Option<(ClosedLoopKind, Vec<BusSequencePoint>)>,
    pub td: Option<Result<TdResult, String>>,
    /// The ranked parameters of the selected pole (worker job `net-sens`):
    /// the key they are for and the ranking.
    pub sens: Option<(String, Result<Ranking, String>)>,
    /// Frequencies of the Bode plot, Hz.
    pub freqs: Vec<f64>,
    /// Where the last [`Self::compute_now`] spent its time (ms).
    pub timing: String,
    /// What the import of a SimplusGT file added that is not in the file
    /// (a shunt at a bus SimplusGT solves algebraically), one sentence
    /// each; empty for any other network.
    pub import_notes: Vec<String>,
    /// The stability map card's axes, ranges and metric.
    pub map: NetMapChoice,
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
            closed_loop: None,
            sequence: None,
            td: None,
            sens: None,
            freqs: crate::analysis::admittance::log_grid(0.5, 2000.0, NET_BODE_POINTS).unwrap_or_default(),
            timing: String::new(),
            import_notes: Vec::new(),
            map: NetMapChoice::default(),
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
            self.range = if v.is_finite() { locus_range(self.spec(), &self.path) } else { (0.0, 1.0) };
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

    /// After an accepted edit: a locus parameter the network lost falls
    /// back to the preset's, a Bode bus without a device in service moves
    /// to one with, and the preset is labelled as edited.
    pub fn after_edit(&mut self) {
        if self.spec().get_param(&self.path).is_err() {
            let p = self.preset.clone();
            self.adopt_preset_settings(&p);
        }
        if !self.spec().devices.iter().any(|d| d.bus == self.bus && d.in_service) {
            self.bus = self.spec().devices.iter().find(|d| d.in_service).map(|d| d.bus.clone()).unwrap_or_default();
        }
        if !self.preset.ends_with("(edited)") && self.preset != "custom" {
            self.preset = format!("{} (edited)", self.preset);
        }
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
        format!("{}|{}|{}|{}", s.compact_json(), self.path, self.range.0, self.range.1)
    }

    /// What a run depends on: the whole network and its step.
    pub fn td_key(&self) -> String {
        self.spec_with_step().compact_json()
    }

    /// What the ranking of the selected pole depends on: the network and
    /// the pole.
    pub fn sens_key(&self) -> String {
        match self.selected {
            Some(z) => format!("{}|{:.9e}|{:.9e}", self.spec().compact_json(), z.re, z.im.abs()),
            None => String::new(),
        }
    }

    /// The colour of device `name` (its mode's or SimplusGT kind's hue,
    /// shaded by how many devices of that mode or kind come before it);
    /// grey for the network.
    pub fn color_of(&self, name: &str) -> (u8, u8, u8) {
        let Some(k) = self.spec().devices.iter().position(|d| d.name == name) else {
            return crate::plot::palette::NETWORK;
        };
        let kind = super::catalogue::device_kind_name(&self.spec().devices[k]);
        let nth = self.spec().devices[..k].iter().filter(|d| super::catalogue::device_kind_name(d) == kind).count();
        device_color(&kind, nth)
    }

    /// The admittances at the chosen bus, from the linearisation of
    /// [`Self::compute_now`].
    pub fn compute_bode(&mut self) {
        let cut = match &self.now {
            Some(Ok(now)) => {
                cut_at_bus(&now.lin, &self.bus).and_then(|c| Ok((c.curve(&self.freqs)?, c))).map_err(|e| e.to_string())
            }
            Some(Err(e)) => Err(e.clone()),
            None => return,
        };
        // A machine's bus: its closed loop too (none where the bus holds
        // the paper's inverter or nothing; an error just leaves it out).
        let machine_here = self.spec().devices.iter().any(|d| d.bus == self.bus && d.in_service && d.machine.is_some());
        self.closed_loop = match &self.now {
            Some(Ok(now)) if machine_here => {
                closed_loop_at_bus(&now.lin, &self.bus).ok().and_then(|c| c.curve(&self.freqs).ok())
            }
            _ => None,
        };
        self.sequence = cut.as_ref().ok().map(|(pts, c)| bus_sequence(c, pts, self.closed_loop.as_deref()));
        self.bode = Some(cut.map(|(pts, c)| (pts, c.zbase)));
    }

    /// Recomputes the poles and modes at the current value (`now`: a clock
    /// in ms, for [`Self::timing`]).
    pub fn compute_now(&mut self, now: impl Fn() -> f64) {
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
        let t1 = now();
        self.now = Some(match eigenvalues(&lin.a_pu) {
            Ok(eigs) => {
                let t2 = now();
                let modes = modes(&lin, &eigs);
                self.timing = format!("eig {:.2} modes {:.2}", t2 - t1, now() - t2);
                let max_re = crate::page::compute::max_re_counted(&modes);
                Ok(Now { lin, eigs, modes, max_re })
            }
            Err(e) => Err(e.to_string()),
        });
    }

    /// Keeps the selected pole on its mode (the nearest pole now); the
    /// least-damped one of interest when nothing is selected: the first
    /// mode below 300 Hz or unstable, else the rightmost.
    pub fn keep_selection(&mut self) {
        let Some(Ok(now)) = &self.now else { return };
        self.selected = match self.selected {
            Some(z) => now.eigs.iter().copied().min_by(|a, b| (a - z).norm().total_cmp(&(b - z).norm())),
            None => now
                .modes
                .iter()
                .find(|m| m.freq_hz < 300.0 || m.eigenvalue[0] >= 0.0)
                .or(now.modes.first())
                .map(|m| Complex64::new(m.eigenvalue[0], m.eigenvalue[1])),
        };
    }
}

/// The catalogue's default range of the locus parameter `path` (half to
/// twice a value it does not know).
pub fn locus_range(spec: &NetworkSpec, path: &str) -> (f64, f64) {
    locus_params(spec, &known_from_catalogue)
        .into_iter()
        .find(|p| p.path == path)
        .map(|p| (p.range.from, p.range.to))
        .unwrap_or((0.0, 1.0))
}

/// Reads the page's URL: `view=network` and the network view's keys, or
/// the four-mode view's query. Returns whether the network view is shown,
/// both views' states and a sentence for every parameter that could not be
/// used.
pub fn page_from_query(search: &str) -> (bool, crate::page::state::PageState, NetView, Vec<String>) {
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
            Some(("to", x)) if read_number(x, Decimal::Point).is_ok() => {
                v.step = NetStep::Param(read_number(x, Decimal::Point).unwrap_or_default())
            }
            Some((a, b)) => errors.push(format!(
                "URL parameter step: \u{201c}{a}:{b}\u{201d} is neither to:VALUE nor trip:LINE of this network; kept the preset's."
            )),
        }
        for (k, x) in crate::page::url::query_pairs(q) {
            if k == "map" || k == "metric" {
                let spec = v.spec().clone();
                if let Err(e) = v.map.apply_query(&spec, &k, &x) {
                    errors.push(e);
                }
            }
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
            view: NetUrlView {
                locus: Some((self.path.clone(), self.range.0, self.range.1)),
                bus: (!self.bus.is_empty()).then(|| self.bus.clone()),
                selected: self.editing.clone(),
            },
        };
        let step = match &self.step {
            NetStep::Param(to) => format!("to:{to}"),
            NetStep::Trip(l) => format!("trip:{}", crate::page::network::url::pct_encode(l)),
        };
        let map = self.map.to_query();
        let map = if map.is_empty() { map } else { format!("&{map}") };
        format!("view=network&{}&step={step}&signal={}&entry={}{map}", encode(&state), self.signal, self.entry)
    }
}
