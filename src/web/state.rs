//! The page state (every control's value) and its URL form. No DOM here:
//! the state is plain data, the URL is a query string, and every bad value
//! becomes a sentence naming the parameter.

use super::input::parse_number;
use crate::model::mode::Mode;
use crate::model::options::{Choice, DelayKind, DqKind, PiForm, PowerPoint, Units, VgKind};
use crate::model::presets::preset;
use crate::model::scenario::{OpSpec, Scenario};

/// What a control's value changes (which caches it invalidates).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Affects {
    /// The grid impedance: poles at the current Zg, Bode, readouts (loci stay).
    Zg,
    /// A model parameter or the sweep: loci and critical values too.
    Model,
    /// Only the time-domain run.
    TimeDomain,
    /// Only what is drawn (which entry, which signal, zoom).
    View,
}

/// How a slider maps to a value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Slider {
    /// Linear from `min` to `max` in steps of `step`.
    Lin { min: f64, max: f64, step: f64 },
    /// Logarithmic from `min` to `max` (both > 0). With `zero`, the leftmost
    /// position means 0.
    Log { min: f64, max: f64, zero: bool },
}

/// Positions of a logarithmic slider (0..=LOG_STEPS).
pub const LOG_STEPS: f64 = 1000.0;

impl Slider {
    /// The `min`, `max` and `step` attributes of the range input.
    pub fn attrs(&self) -> (f64, f64, f64) {
        match *self {
            Slider::Lin { min, max, step } => (min, max, step),
            Slider::Log { .. } => (0.0, LOG_STEPS, 1.0),
        }
    }
    /// Range-input position -> value.
    pub fn value_at(&self, pos: f64) -> f64 {
        match *self {
            Slider::Lin { .. } => pos,
            Slider::Log { min, max, zero } => {
                if zero && pos <= 0.0 {
                    return 0.0;
                }
                let f = (pos / LOG_STEPS).clamp(0.0, 1.0);
                let v = (min.ln() + f * (max.ln() - min.ln())).exp();
                round_sig(v, 3)
            }
        }
    }
    /// Value -> range-input position.
    pub fn pos_of(&self, v: f64) -> f64 {
        match *self {
            Slider::Lin { min, max, .. } => v.clamp(min, max),
            Slider::Log { min, max, .. } => {
                if !(v > 0.0) {
                    return 0.0;
                }
                ((v.ln() - min.ln()) / (max.ln() - min.ln()) * LOG_STEPS).clamp(0.0, LOG_STEPS).round()
            }
        }
    }
}

/// `v` rounded to `n` significant digits.
pub fn round_sig(v: f64, n: i32) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let p = 10f64.powi(n - 1 - v.abs().log10().floor() as i32);
    (v * p).round() / p
}

/// Groups of controls, in the order the page shows them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    Grid,
    Operating,
    Current,
    Voltage,
    Pll,
    Droop,
    QvDroop,
    HybPll,
    Delay,
    Sweep,
    Step,
    Advanced,
}

impl Group {
    /// Every group in page order: id of its container and its heading (HTML).
    pub const ALL: [(Group, &'static str, &'static str); 12] = [
        (Group::Grid, "g-grid", "Grid"),
        (Group::Operating, "g-op", "Operating point at the PCC"),
        (Group::Current, "g-current", "Current loop (all modes)"),
        (Group::Voltage, "g-voltage", "Voltage loop (GFM d+q, hybrids d)"),
        (Group::Pll, "g-pll", "PLL (GFL, HYB_PLL)"),
        (Group::Droop, "g-droop", "P&ndash;&omega; droop (GFM, HYB_DROOP)"),
        (Group::QvDroop, "g-qv", "Q&ndash;V droop (GFM, HYB_DROOP)"),
        (Group::HybPll, "g-hpll", "HYB_PLL law"),
        (Group::Delay, "g-delay", "Modulation delay"),
        (Group::Sweep, "g-sweep", "Z<sub>g</sub> sweep (loci, critical values)"),
        (Group::Step, "g-step", "Grid step (time domain)"),
        (Group::Advanced, "g-advanced", "Advanced: MODEL.md conventions"),
    ];
}

/// A numeric control: slider plus number box.
#[derive(Clone, Copy, Debug)]
pub struct NumSpec {
    /// Element id of the slider (the number box is `{id}-number`) and the
    /// URL key.
    pub id: &'static str,
    /// Label, HTML.
    pub label: &'static str,
    /// Unit, HTML (shown beside the box and in messages).
    pub unit: &'static str,
    /// Plain-text name and unit for messages.
    pub name: &'static str,
    pub unit_text: &'static str,
    /// Range the number box accepts (inclusive).
    pub min: f64,
    pub max: f64,
    pub slider: Slider,
    pub group: Group,
    pub affects: Affects,
    pub get: fn(&PageState) -> f64,
    pub set: fn(&mut PageState, f64),
}

impl NumSpec {
    /// The unit shown beside the control in state `st`: a gain reads "pu"
    /// when its loop's gain units are set to pu (MODEL.md section 4), its
    /// SI unit otherwise.
    pub fn unit_in(&self, st: &PageState) -> &'static str {
        let units = match self.id {
            "kpi" | "kii" | "kpv" | "kiv" => &st.sc.ctrl.loop_units,
            "kp-pll" | "ki-pll" => &st.sc.ctrl.pll_units,
            "mp" => &st.sc.ctrl.droop_units,
            _ => return self.unit,
        };
        if *units == Units::Pu {
            "pu"
        } else {
            self.unit
        }
    }
}

/// A choice control (select).
#[derive(Clone, Copy, Debug)]
pub struct ChoiceSpec {
    pub id: &'static str,
    pub label: &'static str,
    /// `(value, label)`.
    pub options: &'static [(&'static str, &'static str)],
    pub group: Group,
    pub affects: Affects,
    pub get: fn(&PageState) -> String,
    pub set: fn(&mut PageState, &str),
}

/// Everything the page's controls hold.
#[derive(Clone, Debug, PartialEq)]
pub struct PageState {
    /// The preset the state started from (URL keys are differences from it).
    pub preset: String,
    /// Model parameters; `mode` is ignored (each shown mode gets its own
    /// copy), `zg` is the current grid reactance.
    pub sc: Scenario,
    /// Whether the operating point gives Q (`false`) or V (`true`).
    pub op_v: bool,
    /// Remembered Q and V (pu), so switching between them keeps both.
    pub q: f64,
    pub v: f64,
    /// Which of [`Mode::PAPER`] are shown.
    pub shown: [bool; 4],
    /// Zg sweep range, pu (any order).
    pub sweep: (f64, f64),
    /// Bode entry: `dd`, `dq`, `qd`, `qq`, `yp` (Y+), `ym` (Y-).
    pub bode: String,
    /// Time-domain signal: `p`, `q`, `v`, `w`.
    pub signal: String,
    /// Pole map shows everything instead of following the dominant modes.
    pub full_view: bool,
}

/// Points of every locus.
pub const LOCUS_POINTS: usize = 100;

/// Presets the page offers: `(value, label)`. The `fig-*` ones open the
/// views of the paper's figures that REPRODUCTION.md discusses.
pub const PAGE_PRESETS: [(&str, &str); 8] = [
    ("paper-demo", "paper-demo: the paper's phenomena"),
    ("paper-literal", "paper-literal: the table read literally"),
    ("weak-grid", "weak grid (SCR 1.25): GFL fails, hybrid holds"),
    ("strong-grid", "strong grid (SCR 7.7): GFM fails, hybrid holds"),
    ("fig-5-7", "Figs. 5 and 7: GFL vs HYB_PLL, Zg 0.2 -> 0.9, step 0.7 -> 0.8"),
    ("fig-6-8", "Figs. 6 and 8: GFM vs HYB_DROOP, Zg 0.2 -> 0.14, step 0.15 -> 0.14"),
    ("fig-2", "Fig. 2: port admittance Y+ of the four modes"),
    ("hyb-pll-fig2", "hyb-pll-fig2: HYB_PLL stable over 0.2 -> 0.9 with |Y+| above GFM's at 0.1-5 Hz (PLL modes)"),
];

impl PageState {
    /// The state of a named page preset.
    pub fn from_preset(name: &str) -> Result<PageState, String> {
        const ALL: [bool; 4] = [true; 4];
        const PLL: [bool; 4] = [false, true, false, true];
        const DROOP: [bool; 4] = [true, false, true, false];
        const WIDE: (f64, f64) = (0.05, 0.95);
        #[allow(clippy::type_complexity)]
        let (base, zg, zg_to, shown, sweep, bode): (&str, f64, f64, [bool; 4], (f64, f64), &str) = match name {
            "paper-demo" => ("paper-demo", 0.7, 0.8, ALL, WIDE, "dd"),
            "paper-literal" => ("paper-literal", 0.7, 0.8, ALL, WIDE, "dd"),
            "weak-grid" => ("paper-demo", 0.8, 0.85, PLL, WIDE, "dd"),
            "strong-grid" => ("paper-demo", 0.13, 0.12, DROOP, WIDE, "dd"),
            "fig-5-7" => ("paper-demo", 0.7, 0.8, PLL, (0.2, 0.9), "yp"),
            "fig-6-8" => ("paper-demo", 0.15, 0.14, DROOP, (0.2, 0.14), "yp"),
            "fig-2" => ("paper-demo", 0.7, 0.8, ALL, WIDE, "yp"),
            // HYB_PLL's own voltage PI: only the PLL modes are shown (GFL has
            // no voltage loop, so it is paper-demo's GFL). A droop mode ticked
            // here takes HYB_PLL's voltage PI; paper-demo's GFM is the one
            // REPRODUCTION.md compares against.
            "hyb-pll-fig2" => ("hyb-pll-fig2", 0.7, 0.8, PLL, (0.2, 0.9), "yp"),
            _ => {
                let names: Vec<&str> = PAGE_PRESETS.iter().map(|p| p.0).collect();
                return Err(format!("Unknown preset \u{201c}{name}\u{201d}; the page knows {}.", names.join(", ")));
            }
        };
        // The page holds one parameter set for every shown mode; a preset
        // with per-mode values is read as HYB_PLL's.
        let seed = if base == "hyb-pll-fig2" { Mode::HYB_PLL } else { Mode::GFL };
        let mut sc = preset(base, seed).map_err(|e| e.to_string())?;
        sc.zg = zg;
        sc.step.zg_to = zg_to;
        let (q, v, op_v) = match sc.op {
            OpSpec::PQ { q, .. } => (q, 1.0, false),
            OpSpec::PV { v, .. } => (0.0, v, true),
        };
        Ok(PageState {
            preset: name.into(),
            sc,
            op_v,
            q,
            v,
            shown,
            sweep,
            bode: bode.into(),
            signal: "p".into(),
            full_view: false,
        })
    }

    /// The default page: paper-demo, all four modes.
    pub fn default_page() -> PageState {
        PageState::from_preset("paper-demo").expect("the default preset exists")
    }

    /// The modes shown, with their names.
    pub fn shown_modes(&self) -> Vec<(usize, &'static str, Mode)> {
        Mode::PAPER.iter().enumerate().filter(|(i, _)| self.shown[*i]).map(|(i, (n, m))| (i, *n, *m)).collect()
    }

    /// The scenario of one mode (what the CLI would read).
    pub fn scenario(&self, mode: Mode) -> Scenario {
        Scenario { mode, ..self.sc.clone() }
    }

    /// Rebuilds `sc.op` from P and the remembered Q or V.
    pub fn set_op(&mut self, p: f64) {
        self.sc.op = if self.op_v { OpSpec::PV { p, v: self.v } } else { OpSpec::PQ { p, q: self.q } };
    }

    /// Applies a scenario read from a file: every model value, the mode
    /// shown (added to those shown).
    pub fn apply_scenario(&mut self, sc: &Scenario) {
        self.sc = sc.clone();
        if let Some(lg) = sc.lg {
            self.sc.zg = crate::model::params::Base::from_scenario(sc).zg_from_lg(lg);
            self.sc.lg = None;
        }
        match sc.op {
            OpSpec::PQ { q, .. } => {
                self.q = q;
                self.op_v = false;
            }
            OpSpec::PV { v, .. } => {
                self.v = v;
                self.op_v = true;
            }
        }
        if let Some(i) = Mode::PAPER.iter().position(|(_, m)| *m == sc.mode) {
            self.shown[i] = true;
        }
        self.preset = "custom".into();
    }

    /// The state as a query string (without `?`): the preset, then every
    /// value that differs from it.
    pub fn to_query(&self) -> String {
        let base = PageState::from_preset(&self.preset).unwrap_or_else(|_| PageState::default_page());
        let mut parts = vec![format!("preset={}", if self.preset == "custom" { "paper-demo" } else { &self.preset })];
        for s in NUMS {
            let (a, b) = ((s.get)(self), (s.get)(&base));
            if s.id != "scr" && a != b {
                parts.push(format!("{}={}", s.id, a));
            }
        }
        for c in CHOICES {
            let (a, b) = ((c.get)(self), (c.get)(&base));
            if a != b {
                parts.push(format!("{}={}", c.id, a));
            }
        }
        if self.shown != base.shown {
            let names: Vec<&str> = self.shown_modes().iter().map(|m| m.1).collect();
            parts.push(format!("modes={}", if names.is_empty() { "none".into() } else { names.join(",") }));
        }
        if self.full_view != base.full_view {
            parts.push(format!("full={}", if self.full_view { 1 } else { 0 }));
        }
        parts.join("&")
    }

    /// Reads a query string (with or without `?`). Returns the state and a
    /// sentence for every parameter that could not be used (those keep the
    /// preset's value). Never panics.
    pub fn from_query(query: &str) -> (PageState, Vec<String>) {
        let q = query.strip_prefix('?').unwrap_or(query);
        let pairs: Vec<(String, String)> = q
            .split('&')
            .filter(|kv| !kv.is_empty())
            .map(|kv| {
                let (k, v) = kv.split_once('=').unwrap_or((kv, ""));
                (decode(k), decode(v))
            })
            .collect();
        let mut errors = Vec::new();
        let preset = pairs.iter().find(|(k, _)| k == "preset").map(|(_, v)| v.clone());
        let mut st = match preset.as_deref() {
            None => PageState::default_page(),
            Some(name) => PageState::from_preset(name).unwrap_or_else(|e| {
                errors.push(format!("URL parameter preset: {e}"));
                PageState::default_page()
            }),
        };
        // Choices first (op kind decides whether q or v applies), then numbers.
        for (k, v) in &pairs {
            if let Some(c) = CHOICES.iter().find(|c| c.id == k) {
                if c.options.iter().any(|o| o.0 == v) {
                    (c.set)(&mut st, v);
                } else {
                    let allowed: Vec<&str> = c.options.iter().map(|o| o.0).collect();
                    errors.push(format!(
                        "URL parameter {k}: \u{201c}{v}\u{201d} is not one of {}; kept {}.",
                        allowed.join(", "),
                        (c.get)(&st)
                    ));
                }
            }
        }
        for (k, v) in &pairs {
            if k == "preset" || CHOICES.iter().any(|c| c.id == k) {
                continue;
            }
            if let Some(s) = NUMS.iter().find(|s| s.id == k) {
                match parse_number(v, s) {
                    Ok(x) => (s.set)(&mut st, x),
                    Err(msg) => errors.push(format!("URL parameter {k}: {msg}")),
                }
            } else if k == "modes" {
                let mut shown = [false; 4];
                let mut ok = true;
                for name in v.split(',').filter(|n| !n.is_empty() && *n != "none") {
                    match Mode::PAPER.iter().position(|(n, _)| n.eq_ignore_ascii_case(name)) {
                        Some(i) => shown[i] = true,
                        None => {
                            ok = false;
                            errors.push(format!(
                                "URL parameter modes: \u{201c}{name}\u{201d} is not a mode (GFM, GFL, HYB_DROOP, HYB_PLL)."
                            ));
                        }
                    }
                }
                if ok {
                    st.shown = shown;
                }
            } else if k == "full" {
                st.full_view = v == "1" || v == "true";
            } else {
                errors.push(format!("URL parameter \u{201c}{k}\u{201d} is not known to this page; it was ignored."));
            }
        }
        if let Err(e) = st.scenario(Mode::GFL).validate() {
            errors.push(format!("The URL's values do not form a valid scenario ({e}); the preset was restored."));
            st = PageState::default_page();
        }
        (st, errors)
    }

    /// A fingerprint of everything the loci depend on (all but Zg and the
    /// time-domain settings).
    pub fn model_key(&self) -> String {
        let mut sc = self.sc.clone();
        sc.zg = 1.0;
        sc.step = Default::default();
        sc.sim = Default::default();
        format!("{}|{}|{}", sc.to_json(), self.sweep.0, self.sweep.1)
    }
}

/// Percent-decoding of a query component (`+` is a space). Invalid escapes
/// are kept as they are.
pub fn decode(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'+' => out.push(b' '),
            b'%' if i + 2 < b.len() => {
                let hex = std::str::from_utf8(&b[i + 1..i + 3]).ok().and_then(|h| u8::from_str_radix(h, 16).ok());
                match hex {
                    Some(v) => {
                        out.push(v);
                        i += 2;
                    }
                    None => out.push(b'%'),
                }
            }
            c => out.push(c),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

fn p_of(st: &PageState) -> f64 {
    st.sc.op.p()
}

/// Every numeric control, in page order within its group.
pub const NUMS: &[NumSpec] = &[
    NumSpec {
        id: "zg",
        label: "Grid reactance Z<sub>g</sub>",
        unit: "pu",
        name: "Zg",
        unit_text: "pu",
        min: 0.01,
        max: 2.0,
        slider: Slider::Lin { min: 0.01, max: 2.0, step: 0.001 },
        group: Group::Grid,
        affects: Affects::Zg,
        get: |s| s.sc.zg,
        set: |s, v| s.sc.zg = v,
    },
    NumSpec {
        id: "scr",
        label: "Short-circuit ratio SCR = 1/Z<sub>g</sub>",
        unit: "",
        name: "SCR",
        unit_text: "",
        min: 0.5,
        max: 100.0,
        slider: Slider::Log { min: 0.5, max: 100.0, zero: false },
        group: Group::Grid,
        affects: Affects::Zg,
        get: |s| round_sig(1.0 / s.sc.zg, 4),
        set: |s, v| s.sc.zg = 1.0 / v,
    },
    NumSpec {
        id: "rg",
        label: "Line resistance R<sub>g</sub>",
        unit: "&Omega;",
        name: "Rg",
        unit_text: "ohm",
        min: 0.0,
        max: 10.0,
        slider: Slider::Lin { min: 0.0, max: 3.0, step: 0.01 },
        group: Group::Grid,
        affects: Affects::Model,
        get: |s| s.sc.rg_pu.map(|r| r * crate::model::params::Base::from_scenario(&s.sc).zbase).unwrap_or(s.sc.rg),
        set: |s, v| {
            s.sc.rg = v;
            s.sc.rg_pu = None;
        },
    },
    NumSpec {
        id: "p",
        label: "Active power P",
        unit: "pu",
        name: "P",
        unit_text: "pu",
        min: -2.0,
        max: 2.0,
        slider: Slider::Lin { min: -1.5, max: 1.5, step: 0.01 },
        group: Group::Operating,
        affects: Affects::Model,
        get: p_of,
        set: |s, v| s.set_op(v),
    },
    NumSpec {
        id: "q",
        label: "Reactive power Q",
        unit: "pu",
        name: "Q",
        unit_text: "pu",
        min: -2.0,
        max: 2.0,
        slider: Slider::Lin { min: -1.0, max: 1.0, step: 0.01 },
        group: Group::Operating,
        affects: Affects::Model,
        get: |s| s.q,
        set: |s, v| {
            s.q = v;
            let p = s.sc.op.p();
            s.set_op(p);
        },
    },
    NumSpec {
        id: "v",
        label: "PCC voltage |v<sub>c</sub>|",
        unit: "pu",
        name: "V",
        unit_text: "pu",
        min: 0.5,
        max: 1.5,
        slider: Slider::Lin { min: 0.8, max: 1.2, step: 0.001 },
        group: Group::Operating,
        affects: Affects::Model,
        get: |s| s.v,
        set: |s, v| {
            s.v = v;
            let p = s.sc.op.p();
            s.set_op(p);
        },
    },
    NumSpec {
        id: "kpi",
        label: "k<sub>pi</sub> proportional",
        unit: "V/A",
        name: "kpi",
        unit_text: "V/A",
        min: 0.01,
        max: 1000.0,
        slider: Slider::Log { min: 0.1, max: 100.0, zero: false },
        group: Group::Current,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.kpi,
        set: |s, v| s.sc.ctrl.kpi = v,
    },
    NumSpec {
        id: "kii",
        label: "k<sub>ii</sub> integral",
        unit: "V/(A&middot;s)",
        name: "kii",
        unit_text: "V/(A s)",
        min: 0.0,
        max: 1e6,
        slider: Slider::Log { min: 0.1, max: 1e5, zero: true },
        group: Group::Current,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.kii,
        set: |s, v| s.sc.ctrl.kii = v,
    },
    NumSpec {
        id: "kpv",
        label: "k<sub>pv</sub> proportional",
        unit: "A/V",
        name: "kpv",
        unit_text: "A/V",
        min: 0.0,
        max: 10.0,
        slider: Slider::Log { min: 1e-4, max: 1.0, zero: true },
        group: Group::Voltage,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.kpv,
        set: |s, v| s.sc.ctrl.kpv = v,
    },
    NumSpec {
        id: "kiv",
        label: "k<sub>iv</sub> integral",
        unit: "A/(V&middot;s)",
        name: "kiv",
        unit_text: "A/(V s)",
        min: 0.0,
        max: 1e5,
        slider: Slider::Log { min: 0.01, max: 1e3, zero: true },
        group: Group::Voltage,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.kiv,
        set: |s, v| s.sc.ctrl.kiv = v,
    },
    NumSpec {
        id: "kp-pll",
        label: "k<sub>p,PLL</sub> proportional",
        unit: "rad/s per V",
        name: "kp_pll",
        unit_text: "rad/s per V",
        min: 0.0,
        max: 100.0,
        slider: Slider::Log { min: 0.01, max: 10.0, zero: true },
        group: Group::Pll,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.kp_pll,
        set: |s, v| s.sc.ctrl.kp_pll = v,
    },
    NumSpec {
        id: "ki-pll",
        label: "k<sub>i,PLL</sub> integral",
        unit: "rad/s&sup2; per V",
        name: "ki_pll",
        unit_text: "rad/s^2 per V",
        min: 0.0,
        max: 1e5,
        slider: Slider::Log { min: 0.1, max: 1e4, zero: true },
        group: Group::Pll,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.ki_pll,
        set: |s, v| s.sc.ctrl.ki_pll = v,
    },
    NumSpec {
        id: "tau-pll",
        label: "PLL output filter &tau;<sub>PLL</sub>",
        unit: "s",
        name: "tau_pll",
        unit_text: "s",
        min: 0.0,
        max: 1.0,
        slider: Slider::Lin { min: 0.0, max: 0.05, step: 0.0005 },
        group: Group::Pll,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.tau_pll,
        set: |s, v| s.sc.ctrl.tau_pll = v,
    },
    NumSpec {
        id: "mp",
        label: "Droop m<sub>p</sub>",
        unit: "rad/s per W",
        name: "mp",
        unit_text: "rad/s per W",
        min: 0.0,
        max: 1.0,
        slider: Slider::Log { min: 1e-6, max: 0.05, zero: true },
        group: Group::Droop,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.mp,
        set: |s, v| s.sc.ctrl.mp = v,
    },
    NumSpec {
        id: "wf",
        label: "Power filter &omega;<sub>f</sub>",
        unit: "rad/s",
        name: "wf",
        unit_text: "rad/s",
        min: 0.01,
        max: 1e6,
        slider: Slider::Log { min: 0.1, max: 1e4, zero: false },
        group: Group::Droop,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.wf,
        set: |s, v| s.sc.ctrl.wf = v,
    },
    NumSpec {
        id: "nq",
        label: "Q&ndash;V droop n<sub>q</sub> (0: off)",
        unit: "V/var",
        name: "nq",
        unit_text: "V/var",
        min: 0.0,
        max: 10.0,
        slider: Slider::Log { min: 1e-5, max: 0.1, zero: true },
        group: Group::QvDroop,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.nq,
        set: |s, v| s.sc.ctrl.nq = v,
    },
    NumSpec {
        id: "rv",
        label: "Virtual resistance r<sub>v</sub> (d axis)",
        unit: "&Omega;",
        name: "rv",
        unit_text: "ohm",
        min: 0.0,
        max: 1000.0,
        slider: Slider::Lin { min: 0.0, max: 100.0, step: 0.5 },
        group: Group::HybPll,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.hpll.rv,
        set: |s, v| s.sc.ctrl.hpll.rv = v,
    },
    NumSpec {
        id: "kqp",
        label: "Power feedback k<sub>qp</sub> into i<sub>q</sub>*",
        unit: "A/W",
        name: "kqp",
        unit_text: "A/W",
        min: -10.0,
        max: 10.0,
        slider: Slider::Lin { min: -0.05, max: 0.05, step: 0.0005 },
        group: Group::HybPll,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.hpll.kqp,
        set: |s, v| s.sc.ctrl.hpll.kqp = v,
    },
    NumSpec {
        id: "wpf",
        label: "Its power filter &omega;<sub>pf</sub>",
        unit: "rad/s",
        name: "wpf",
        unit_text: "rad/s",
        min: 0.01,
        max: 1e6,
        slider: Slider::Log { min: 1.0, max: 1e4, zero: false },
        group: Group::HybPll,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.hpll.wpf,
        set: |s, v| s.sc.ctrl.hpll.wpf = v,
    },
    NumSpec {
        id: "td",
        label: "Delay T<sub>d</sub>",
        unit: "&micro;s",
        name: "Td",
        unit_text: "us",
        min: 1.0,
        max: 10000.0,
        slider: Slider::Log { min: 5.0, max: 2000.0, zero: false },
        group: Group::Delay,
        affects: Affects::Model,
        get: |s| round_sig(s.sc.delay.td * 1e6, 12),
        set: |s, v| s.sc.delay.td = v * 1e-6,
    },
    NumSpec {
        id: "sweep-from",
        label: "From Z<sub>g</sub>",
        unit: "pu",
        name: "sweep start",
        unit_text: "pu",
        min: 0.01,
        max: 2.0,
        slider: Slider::Lin { min: 0.01, max: 2.0, step: 0.01 },
        group: Group::Sweep,
        affects: Affects::Model,
        get: |s| s.sweep.0,
        set: |s, v| s.sweep.0 = v,
    },
    NumSpec {
        id: "sweep-to",
        label: "To Z<sub>g</sub>",
        unit: "pu",
        name: "sweep end",
        unit_text: "pu",
        min: 0.01,
        max: 2.0,
        slider: Slider::Lin { min: 0.01, max: 2.0, step: 0.01 },
        group: Group::Sweep,
        affects: Affects::Model,
        get: |s| s.sweep.1,
        set: |s, v| s.sweep.1 = v,
    },
    NumSpec {
        id: "zg-to",
        label: "Z<sub>g</sub> after the step",
        unit: "pu",
        name: "Zg after the step",
        unit_text: "pu",
        min: 0.01,
        max: 2.0,
        slider: Slider::Lin { min: 0.01, max: 2.0, step: 0.001 },
        group: Group::Step,
        affects: Affects::TimeDomain,
        get: |s| s.sc.step.zg_to,
        set: |s, v| s.sc.step.zg_to = v,
    },
    NumSpec {
        id: "t-step",
        label: "Step time",
        unit: "s",
        name: "step time",
        unit_text: "s",
        min: 0.0,
        max: 10.0,
        slider: Slider::Lin { min: 0.0, max: 5.0, step: 0.05 },
        group: Group::Step,
        affects: Affects::TimeDomain,
        get: |s| s.sc.step.t,
        set: |s, v| s.sc.step.t = v,
    },
    NumSpec {
        id: "t-end",
        label: "Run length",
        unit: "s",
        name: "run length",
        unit_text: "s",
        min: 0.1,
        max: 10.0,
        slider: Slider::Lin { min: 0.5, max: 10.0, step: 0.1 },
        group: Group::Step,
        affects: Affects::TimeDomain,
        get: |s| s.sc.sim.t,
        set: |s, v| s.sc.sim.t = v,
    },
    NumSpec {
        id: "vff",
        label: "Voltage feed-forward gain",
        unit: "",
        name: "vff",
        unit_text: "",
        min: -10.0,
        max: 10.0,
        slider: Slider::Lin { min: 0.0, max: 1.0, step: 0.01 },
        group: Group::Advanced,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.vff,
        set: |s, v| s.sc.ctrl.vff = v,
    },
    NumSpec {
        id: "dec",
        label: "Cross-decoupling gain",
        unit: "",
        name: "dec",
        unit_text: "",
        min: -10.0,
        max: 10.0,
        slider: Slider::Lin { min: 0.0, max: 1.0, step: 0.01 },
        group: Group::Advanced,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.dec,
        set: |s, v| s.sc.ctrl.dec = v,
    },
    NumSpec {
        id: "lf",
        label: "Filter inductance L<sub>f</sub>",
        unit: "mH",
        name: "Lf",
        unit_text: "mH",
        min: 0.01,
        max: 1000.0,
        slider: Slider::Log { min: 0.1, max: 50.0, zero: false },
        group: Group::Advanced,
        affects: Affects::Model,
        get: |s| round_sig(s.sc.filter.lf * 1e3, 12),
        set: |s, v| s.sc.filter.lf = v * 1e-3,
    },
    NumSpec {
        id: "rf",
        label: "Filter resistance R<sub>f</sub>",
        unit: "&Omega;",
        name: "Rf",
        unit_text: "ohm",
        min: 0.0,
        max: 100.0,
        slider: Slider::Lin { min: 0.0, max: 2.0, step: 0.005 },
        group: Group::Advanced,
        affects: Affects::Model,
        get: |s| s.sc.filter.rf,
        set: |s, v| s.sc.filter.rf = v,
    },
    NumSpec {
        id: "cf",
        label: "Filter capacitance C<sub>f</sub>",
        unit: "&micro;F",
        name: "Cf",
        unit_text: "uF",
        min: 0.01,
        max: 100000.0,
        slider: Slider::Log { min: 1.0, max: 500.0, zero: false },
        group: Group::Advanced,
        affects: Affects::Model,
        get: |s| round_sig(s.sc.filter.cf * 1e6, 12),
        set: |s, v| s.sc.filter.cf = v * 1e-6,
    },
    NumSpec {
        id: "vg",
        label: "Rated voltage V<sub>g</sub>",
        unit: "V",
        name: "Vg",
        unit_text: "V",
        min: 1.0,
        max: 1e6,
        slider: Slider::Log { min: 50.0, max: 50000.0, zero: false },
        group: Group::Advanced,
        affects: Affects::Model,
        get: |s| s.sc.base.vg,
        set: |s, v| s.sc.base.vg = v,
    },
    NumSpec {
        id: "sbase",
        label: "Base power S<sub>base</sub>",
        unit: "VA",
        name: "Sbase",
        unit_text: "VA",
        min: 1.0,
        max: 1e9,
        slider: Slider::Log { min: 100.0, max: 1e7, zero: false },
        group: Group::Advanced,
        affects: Affects::Model,
        get: |s| s.sc.base.sbase,
        set: |s, v| s.sc.base.sbase = v,
    },
    NumSpec {
        id: "f0",
        label: "Grid frequency f<sub>0</sub>",
        unit: "Hz",
        name: "f0",
        unit_text: "Hz",
        min: 1.0,
        max: 1000.0,
        slider: Slider::Lin { min: 40.0, max: 70.0, step: 1.0 },
        group: Group::Advanced,
        affects: Affects::Model,
        get: |s| s.sc.base.f0,
        set: |s, v| s.sc.base.f0 = v,
    },
];

/// Every choice control.
pub const CHOICES: &[ChoiceSpec] = &[
    ChoiceSpec {
        id: "op-kind",
        label: "Second quantity",
        options: &[("Q", "reactive power Q"), ("V", "PCC voltage V")],
        group: Group::Operating,
        affects: Affects::Model,
        get: |s| if s.op_v { "V".into() } else { "Q".into() },
        set: |s, v| {
            s.op_v = v == "V";
            let p = s.sc.op.p();
            s.set_op(p);
        },
    },
    ChoiceSpec {
        id: "delay-type",
        label: "Approximation",
        options: DelayKind::CHOICES,
        group: Group::Delay,
        affects: Affects::Model,
        get: |s| s.sc.delay.kind.as_str().into(),
        set: |s, v| {
            if let Some(x) = DelayKind::parse(v) {
                s.sc.delay.kind = x;
            }
        },
    },
    ChoiceSpec {
        id: "dq",
        label: "dq transform",
        options: DqKind::CHOICES,
        group: Group::Advanced,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.dq.as_str().into(),
        set: |s, v| {
            if let Some(x) = DqKind::parse(v) {
                s.sc.ctrl.dq = x;
            }
        },
    },
    ChoiceSpec {
        id: "p-meas",
        label: "Power measured with",
        options: PowerPoint::CHOICES,
        group: Group::Advanced,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.p_meas.as_str().into(),
        set: |s, v| {
            if let Some(x) = PowerPoint::parse(v) {
                s.sc.ctrl.p_meas = x;
            }
        },
    },
    ChoiceSpec {
        id: "pi-form",
        label: "PI form",
        options: PiForm::CHOICES,
        group: Group::Advanced,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.pi_form.as_str().into(),
        set: |s, v| {
            if let Some(x) = PiForm::parse(v) {
                s.sc.ctrl.pi_form = x;
            }
        },
    },
    ChoiceSpec {
        id: "loop-units",
        label: "Loop gain units",
        options: Units::CHOICES,
        group: Group::Advanced,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.loop_units.as_str().into(),
        set: |s, v| {
            if let Some(x) = Units::parse(v) {
                s.sc.ctrl.loop_units = x;
            }
        },
    },
    ChoiceSpec {
        id: "pll-units",
        label: "PLL gain units",
        options: Units::CHOICES,
        group: Group::Advanced,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.pll_units.as_str().into(),
        set: |s, v| {
            if let Some(x) = Units::parse(v) {
                s.sc.ctrl.pll_units = x;
            }
        },
    },
    ChoiceSpec {
        id: "droop-units",
        label: "Droop gain units",
        options: Units::CHOICES,
        group: Group::Advanced,
        affects: Affects::Model,
        get: |s| s.sc.ctrl.droop_units.as_str().into(),
        set: |s, v| {
            if let Some(x) = Units::parse(v) {
                s.sc.ctrl.droop_units = x;
            }
        },
    },
    ChoiceSpec {
        id: "vg-kind",
        label: "V<sub>g</sub> is",
        options: VgKind::CHOICES,
        group: Group::Advanced,
        affects: Affects::Model,
        get: |s| s.sc.base.vg_kind.as_str().into(),
        set: |s, v| {
            if let Some(x) = VgKind::parse(v) {
                s.sc.base.vg_kind = x;
            }
        },
    },
    ChoiceSpec {
        id: "bode-entry",
        label: "Entry",
        options: &[
            ("dd", "Y<sub>dd</sub>"),
            ("dq", "Y<sub>dq</sub>"),
            ("qd", "Y<sub>qd</sub>"),
            ("qq", "Y<sub>qq</sub>"),
            ("yp", "Y<sub>+</sub>"),
            ("ym", "Y<sub>&minus;</sub>"),
        ],
        group: Group::Advanced,
        affects: Affects::View,
        get: |s| s.bode.clone(),
        set: |s, v| s.bode = v.into(),
    },
    ChoiceSpec {
        id: "td-signal",
        label: "Signal",
        options: &[("p", "P (pu)"), ("q", "Q (pu)"), ("v", "|v<sub>c</sub>| (pu)"), ("w", "&omega;/2&pi; (Hz)")],
        group: Group::Advanced,
        affects: Affects::View,
        get: |s| s.signal.clone(),
        set: |s, v| s.signal = v.into(),
    },
];
