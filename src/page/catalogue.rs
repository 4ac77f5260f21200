//! The control catalogue: every numeric control (slider + number box) and
//! every select of the four-mode view, with its range, slider mapping,
//! group and what its value invalidates. Plain data and functions on
//! [`PageState`]; the browser layer builds the DOM from it.

use super::state::PageState;
use crate::model::mode::{AxisLoop, Mode, SyncKind};
use crate::model::options::{Choice, DelayKind, DqKind, PiForm, PowerPoint, Units, VgKind};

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
            // `clamp` panics on a NaN or reversed range: never here.
            Slider::Lin { min, max, .. } if min <= max => v.clamp(min, max),
            Slider::Lin { min, .. } => {
                if min.is_finite() {
                    min
                } else {
                    0.0
                }
            }
            Slider::Log { min, max, .. } => {
                if !(v > 0.0 && min > 0.0 && max > min) {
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
    /// Whether the controls of this group act in a device of `mode`,
    /// decided by the mode's parts (not its name, so that every legal
    /// combination gets the gains it has): the voltage loop where an axis
    /// is voltage-controlled, the PLL where the PLL synchronises, the
    /// droops where the droop does (Q-V droop only with a voltage-controlled
    /// d axis, where its `nq` acts), the HYB_PLL law (rv, kqp, wpf) on a
    /// PLL with a voltage-controlled d axis. Groups that are not device
    /// parameters (grid, operating point, sweep, step) apply to none.
    pub fn applies_to(self, mode: Mode) -> bool {
        let voltage_d = mode.d_loop == AxisLoop::Voltage;
        match self {
            Group::Current | Group::Delay | Group::Advanced => true,
            Group::Voltage => voltage_d || mode.q_loop == AxisLoop::Voltage,
            Group::Pll => mode.sync == SyncKind::Pll,
            Group::Droop => mode.sync == SyncKind::Droop,
            Group::QvDroop => mode.sync == SyncKind::Droop && voltage_d,
            Group::HybPll => mode.sync == SyncKind::Pll && voltage_d,
            Group::Grid | Group::Operating | Group::Sweep | Group::Step => false,
        }
    }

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

/// The texts a numeric control shows for a state, as the page writes
/// them: equal for two states, the control needs no rewrite (a preset
/// change rewrites only the controls it changes: each write costs the page
/// a style recalculation of that control).
#[derive(Clone, Debug, PartialEq)]
pub struct ControlShown {
    /// The number box's text (`{id}-number`; empty for a switch).
    pub number: String,
    /// The slider's `value`: its position (the value itself on a linear
    /// slider, 0..1000 on a log one; empty for a switch).
    pub slider: String,
    /// The slider's `aria-valuetext` ([`NumSpec::value_text`]; empty for a
    /// switch).
    pub value_text: String,
    /// The unit beside the box, HTML without the parentheses
    /// ([`NumSpec::unit_in`]; empty for a dimensionless control or a switch).
    pub unit: &'static str,
    /// A switch's check box state and note
    /// ([`crate::page::switch::switch_note`]).
    pub switch: Option<(bool, String)>,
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
        self.unit_for(&st.sc.ctrl)
    }

    /// [`Self::unit_in`] for a device whose gains follow `ctrl`'s unit
    /// choices (a network device's own).
    pub fn unit_for(&self, ctrl: &crate::model::scenario::CtrlSpec) -> &'static str {
        let units = match self.id {
            "kpi" | "kii" | "kpv" | "kiv" => &ctrl.loop_units,
            "kp-pll" | "ki-pll" => &ctrl.pll_units,
            "mp" => &ctrl.droop_units,
            _ => return self.unit,
        };
        if *units == Units::Pu {
            "pu"
        } else {
            self.unit
        }
    }

    /// Whether the control is an on/off feature (`vff`, `dec`,
    /// [`crate::page::switch`]): the page shows a check box, the scenario
    /// holds 1 or 0.
    pub fn is_switch(&self) -> bool {
        param_by_id(self.id).is_some_and(|p| crate::page::switch::is_switch_key(p.path))
    }

    /// What a screen reader says for this control's slider at value `v`
    /// (in the control's own unit): the number and its plain-text unit in
    /// the units `st` uses, e.g. `"0.7 pu"`, `"12 V/A"`; the number alone
    /// for a dimensionless control. The slider's position is not the value
    /// on a log slider, so the page sets this as the slider's
    /// `aria-valuetext`.
    pub fn value_text(&self, st: &PageState, v: f64) -> String {
        let unit = if self.unit_in(st) == "pu" { "pu" } else { self.unit_text };
        // As the page's number boxes show it (`html::fmt_num`, which reads this module).
        let num = format!("{}", round_sig(v, 6));
        if unit.is_empty() {
            num
        } else {
            format!("{num} {unit}")
        }
    }

    /// What this control shows in state `st` ([`ControlShown`]): the page
    /// writes a control only where this differs from what it shows.
    pub fn shown(&self, st: &PageState) -> ControlShown {
        let v = (self.get)(st);
        if self.is_switch() {
            let on = crate::page::switch::switch_on(v);
            return ControlShown {
                number: String::new(),
                slider: String::new(),
                value_text: String::new(),
                unit: "",
                switch: Some((on, crate::page::switch::switch_note(self.name, v))),
            };
        }
        ControlShown {
            // As `html::fmt_num` writes them (which reads this module).
            number: format!("{}", round_sig(v, 6)),
            slider: format!("{}", round_sig(self.slider.pos_of(v), 6)),
            value_text: self.value_text(st, v),
            unit: if self.unit.is_empty() { "" } else { self.unit_in(st) },
            switch: None,
        }
    }
}

/// A page control that is a scenario parameter: its id in [`NUMS`], the
/// single-device scenario path it sets, and `per_si`, the control's units
/// per SI unit of the path (the page shows Lf in mH: 1e3; Cf in uF and Td
/// in us: 1e6), so that `shown = per_si * SI` and `SI = shown / per_si`.
/// The one table of this fact: the map axes, the sensitivities' names and
/// the network editor's device gains all read it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamControl {
    pub id: &'static str,
    pub path: &'static str,
    pub per_si: f64,
}

const fn pc(id: &'static str, path: &'static str, per_si: f64) -> ParamControl {
    ParamControl { id, path, per_si }
}

/// Every page control that is a model parameter, in page order. (SCR is
/// Zg's reciprocal and left out: the map's Zg axis covers it.)
pub const PARAM_CONTROLS: [ParamControl; 24] = [
    pc("zg", "Zg", 1.0),
    pc("rg", "Rg", 1.0),
    pc("p", "op.P", 1.0),
    pc("q", "op.Q", 1.0),
    pc("v", "op.V", 1.0),
    pc("kpi", "ctrl.kpi", 1.0),
    pc("kii", "ctrl.kii", 1.0),
    pc("kpv", "ctrl.kpv", 1.0),
    pc("kiv", "ctrl.kiv", 1.0),
    pc("kp-pll", "ctrl.kp_pll", 1.0),
    pc("ki-pll", "ctrl.ki_pll", 1.0),
    pc("tau-pll", "ctrl.tau_pll", 1.0),
    pc("mp", "ctrl.mp", 1.0),
    pc("wf", "ctrl.wf", 1.0),
    pc("nq", "ctrl.nq", 1.0),
    pc("rv", "ctrl.hpll.rv", 1.0),
    pc("kqp", "ctrl.hpll.kqp", 1.0),
    pc("wpf", "ctrl.hpll.wpf", 1.0),
    pc("td", "delay.Td", 1e6),
    pc("vff", "ctrl.vff", 1.0),
    pc("dec", "ctrl.dec", 1.0),
    pc("lf", "filter.Lf", 1e3),
    pc("rf", "filter.Rf", 1.0),
    pc("cf", "filter.Cf", 1e6),
];

impl ParamControl {
    /// The control's catalogue entry.
    pub fn num(&self) -> &'static NumSpec {
        NUMS.iter().find(|n| n.id == self.id).expect("every parameter control is a page control")
    }

    /// Whether the control applies in state `st` (Q with a PQ operating
    /// point, V with a PV one).
    pub fn applies(&self, st: &PageState) -> bool {
        match self.id {
            "q" => !st.op_v,
            "v" => st.op_v,
            _ => true,
        }
    }

    /// A value in the control's units as the path's SI value.
    pub fn si_of(&self, shown: f64) -> f64 {
        shown / self.per_si
    }

    /// The path's SI value in the control's units.
    pub fn shown_of(&self, si: f64) -> f64 {
        si * self.per_si
    }

    /// Whether the path is a device key (`ctrl.kpv`, `filter.Cf`,
    /// `delay.Td`, `op.P`), the same relative to a network device, rather
    /// than the single-device line (`Zg`, `Rg`).
    pub fn is_device_key(&self) -> bool {
        !matches!(self.path, "Zg" | "Rg")
    }
}

/// The parameter control of control `id`.
pub fn param_by_id(id: &str) -> Option<&'static ParamControl> {
    PARAM_CONTROLS.iter().find(|p| p.id == id)
}

/// The parameter control at single-device path `path`.
pub fn param_by_path(path: &str) -> Option<&'static ParamControl> {
    PARAM_CONTROLS.iter().find(|p| p.path == path)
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
        label: "Voltage feed-forward v<sub>ff</sub>",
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
        label: "dq cross-decoupling",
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

#[cfg(test)]
mod tests {
    use super::*;

    fn groups_of(mode: Mode) -> Vec<Group> {
        Group::ALL.iter().map(|(g, _, _)| *g).filter(|g| g.applies_to(mode)).collect()
    }

    #[test]
    fn a_pll_device_with_voltage_loops_on_both_axes_gets_its_pll_and_voltage_gains() {
        let pll_vv = Mode { sync: SyncKind::Pll, d_loop: AxisLoop::Voltage, q_loop: AxisLoop::Voltage };
        assert_eq!(pll_vv.name(), None, "a combination the paper does not name");
        let g = groups_of(pll_vv);
        assert!(g.contains(&Group::Pll) && g.contains(&Group::Voltage), "{g:?}");
        // Its d axis is voltage-controlled on a PLL: the HYB_PLL law's rv acts.
        assert!(g.contains(&Group::HybPll), "{g:?}");
        assert!(!g.contains(&Group::Droop) && !g.contains(&Group::QvDroop), "{g:?}");
    }

    #[test]
    fn a_droop_device_with_current_loops_gets_droop_gains_and_no_voltage_gains() {
        let droop_ii = Mode { sync: SyncKind::Droop, d_loop: AxisLoop::Current, q_loop: AxisLoop::Current };
        let g = groups_of(droop_ii);
        assert!(g.contains(&Group::Droop) && g.contains(&Group::Current), "{g:?}");
        assert!(!g.contains(&Group::Voltage) && !g.contains(&Group::Pll) && !g.contains(&Group::QvDroop), "{g:?}");
    }

    #[test]
    fn the_paper_modes_get_the_groups_their_headings_name() {
        use Group::*;
        let expect = [
            (Mode::GFM, vec![Current, Voltage, Droop, QvDroop, Delay, Advanced]),
            (Mode::GFL, vec![Current, Pll, Delay, Advanced]),
            (Mode::HYB_DROOP, vec![Current, Voltage, Droop, QvDroop, Delay, Advanced]),
            (Mode::HYB_PLL, vec![Current, Voltage, Pll, HybPll, Delay, Advanced]),
        ];
        for (mode, groups) in expect {
            assert_eq!(groups_of(mode), groups, "{mode}");
        }
    }
}
