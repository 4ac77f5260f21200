//! The scenario file (MODEL.md section 9): the tool's interchange format,
//! shared by the CLI, the page and the tests. Every key is optional; unknown
//! keys and out-of-range values are errors that name the key.

use super::error::ModelError;
use super::mode::Mode;
use super::options::{DelayKind, DqKind, PiForm, PowerPoint, Units, VgKind};
use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// A complete scenario: mode, grid, base, filter, controller, delay,
/// operating point, step and run length.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Scenario {
    /// Control mode: a paper name or an explicit `{sync, d_loop, q_loop}`.
    #[serde(serialize_with = "ser_mode", deserialize_with = "de_mode")]
    pub mode: Mode,
    /// Grid reactance `w0 Lg`, pu of `Zbase`. Ignored when `Lg` is given.
    #[serde(rename = "Zg")]
    pub zg: f64,
    /// Line inductance, H (overrides `Zg`).
    #[serde(rename = "Lg")]
    pub lg: Option<f64>,
    /// Line resistance, ohm.
    #[serde(rename = "Rg")]
    pub rg: f64,
    /// Line resistance, pu (overrides `Rg`).
    #[serde(rename = "Rg_pu")]
    pub rg_pu: Option<f64>,
    pub base: BaseSpec,
    pub filter: FilterSpec,
    pub ctrl: CtrlSpec,
    pub delay: DelaySpec,
    /// Operating point at the PCC; replaces rather than merges.
    #[serde(deserialize_with = "de_op")]
    pub op: OpSpec,
    pub step: StepSpec,
    pub sim: SimSpec,
}

/// Per-unit base.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BaseSpec {
    /// Rated grid voltage, V, read as `Vg_kind` says.
    #[serde(rename = "Vg")]
    pub vg: f64,
    /// `ll_rms` (line-line RMS), `ph_rms` or `ph_peak`.
    #[serde(rename = "Vg_kind")]
    pub vg_kind: VgKind,
    /// Base power, VA.
    #[serde(rename = "Sbase")]
    pub sbase: f64,
    /// Grid frequency, Hz.
    pub f0: f64,
}

/// LC filter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FilterSpec {
    /// H.
    #[serde(rename = "Lf")]
    pub lf: f64,
    /// ohm.
    #[serde(rename = "Rf")]
    pub rf: f64,
    /// F.
    #[serde(rename = "Cf")]
    pub cf: f64,
}

/// Controller gains and conventions. Units as `loop_units`, `pll_units`,
/// `droop_units` say (SI by default: kpi V/A, kii V/(A s), kpv A/V,
/// kiv A/(V s), kp_pll rad/s per V, ki_pll rad/s^2 per V, mp rad/s per W,
/// wf rad/s).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CtrlSpec {
    pub kpi: f64,
    pub kii: f64,
    pub kpv: f64,
    pub kiv: f64,
    pub kp_pll: f64,
    pub ki_pll: f64,
    pub mp: f64,
    pub wf: f64,
    pub loop_units: Units,
    pub pll_units: Units,
    pub droop_units: Units,
    /// `pow` (power invariant) or `amp` (amplitude invariant).
    pub dq: DqKind,
    /// `pcc` (line current) or `inv` (inverter-side current).
    pub p_meas: PowerPoint,
    /// PLL output filter time constant, s (0: none).
    pub tau_pll: f64,
    /// Voltage feed-forward gain in the current loop (0 or 1 typically).
    pub vff: f64,
    /// Cross-coupling decoupling gain (0 or 1 typically).
    pub dec: f64,
    /// `parallel` (kp + ki/s) or `series` (kp (1 + ki/s)).
    pub pi_form: PiForm,
    /// Q-V droop, V/var (0: off).
    pub nq: f64,
    /// Modes the Q-V droop applies to.
    pub nq_modes: Vec<String>,
    pub hpll: HpllSpec,
}

/// HYB_PLL law variants (off by default).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct HpllSpec {
    /// d-axis virtual resistance, ohm.
    pub rv: f64,
    /// Active-power feedback into the q-current reference, A/W.
    pub kqp: f64,
    /// Its power filter, rad/s.
    pub wpf: f64,
}

/// The inverter's modulation delay.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DelaySpec {
    /// `pade1`, `lag1` or `none`.
    #[serde(rename = "type")]
    pub kind: DelayKind,
    /// s.
    #[serde(rename = "Td")]
    pub td: f64,
}

/// The operating point at the PCC, pu, power from the PCC into the line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum OpSpec {
    /// Active and reactive power.
    PQ { p: f64, q: f64 },
    /// Active power and PCC voltage magnitude.
    PV { p: f64, v: f64 },
}

/// The grid step of a time-domain run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StepSpec {
    /// When the step happens, s.
    pub t: f64,
    /// Zg after the step, pu.
    #[serde(rename = "Zg_to")]
    pub zg_to: f64,
}

/// Time-domain run settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimSpec {
    /// Run length, s.
    #[serde(rename = "T")]
    pub t: f64,
}

impl Default for Scenario {
    fn default() -> Self {
        Scenario {
            mode: Mode::GFL,
            zg: 0.7,
            lg: None,
            rg: 0.33,
            rg_pu: None,
            base: BaseSpec::default(),
            filter: FilterSpec::default(),
            ctrl: CtrlSpec::default(),
            delay: DelaySpec::default(),
            op: OpSpec::PQ { p: 0.5, q: 0.0 },
            step: StepSpec::default(),
            sim: SimSpec::default(),
        }
    }
}

impl Default for BaseSpec {
    fn default() -> Self {
        BaseSpec { vg: 200.0, vg_kind: VgKind::LlRms, sbase: 1500.0, f0: 50.0 }
    }
}

impl Default for FilterSpec {
    fn default() -> Self {
        FilterSpec { lf: 3.6e-3, rf: 0.08, cf: 30e-6 }
    }
}

impl Default for CtrlSpec {
    // wf = 6.2832 rad/s is the paper's table value (a 1 Hz filter), kept as written.
    #[allow(clippy::approx_constant)]
    fn default() -> Self {
        CtrlSpec {
            kpi: 12.0,
            kii: 5.0,
            kpv: 0.1,
            kiv: 10.0,
            kp_pll: 0.5,
            ki_pll: 12.0,
            mp: 1.5708e-4,
            wf: 6.2832,
            loop_units: Units::Si,
            pll_units: Units::Si,
            droop_units: Units::Si,
            dq: DqKind::Pow,
            p_meas: PowerPoint::Pcc,
            tau_pll: 0.0,
            vff: 0.0,
            dec: 0.0,
            pi_form: PiForm::Parallel,
            nq: 0.0,
            nq_modes: vec!["GFM".into(), "HYB_DROOP".into()],
            hpll: HpllSpec::default(),
        }
    }
}

impl Default for HpllSpec {
    fn default() -> Self {
        HpllSpec { rv: 0.0, kqp: 0.0, wpf: 62.832 }
    }
}

impl Default for DelaySpec {
    fn default() -> Self {
        DelaySpec { kind: DelayKind::Pade1, td: 1.5e-4 }
    }
}

impl Default for StepSpec {
    fn default() -> Self {
        StepSpec { t: 1.0, zg_to: 0.8 }
    }
}

impl Default for SimSpec {
    fn default() -> Self {
        SimSpec { t: 3.0 }
    }
}

impl OpSpec {
    /// Active power, pu.
    pub fn p(&self) -> f64 {
        match *self {
            OpSpec::PQ { p, .. } | OpSpec::PV { p, .. } => p,
        }
    }
}

impl Serialize for OpSpec {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(Some(2))?;
        match *self {
            OpSpec::PQ { p, q } => {
                m.serialize_entry("P", &p)?;
                m.serialize_entry("Q", &q)?;
            }
            OpSpec::PV { p, v } => {
                m.serialize_entry("P", &p)?;
                m.serialize_entry("V", &v)?;
            }
        }
        m.end()
    }
}

impl<'de> Deserialize<'de> for OpSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Raw {
            #[serde(rename = "P")]
            p: Option<f64>,
            #[serde(rename = "Q")]
            q: Option<f64>,
            #[serde(rename = "V")]
            v: Option<f64>,
        }
        let r = Raw::deserialize(d)?;
        let p = r.p.unwrap_or(0.5);
        match (r.q, r.v) {
            (Some(_), Some(_)) => Err(D::Error::custom("give Q or V, not both")),
            (_, Some(v)) => Ok(OpSpec::PV { p, v }),
            (q, None) => Ok(OpSpec::PQ { p, q: q.unwrap_or(0.0) }),
        }
    }
}

pub(crate) fn de_op<'de, D: Deserializer<'de>>(d: D) -> Result<OpSpec, D::Error> {
    OpSpec::deserialize(d)
}

pub(crate) fn ser_mode<S: Serializer>(m: &Mode, s: S) -> Result<S::Ok, S::Error> {
    match m.name() {
        Some(n) => s.serialize_str(n),
        None => m.serialize(s),
    }
}

pub(crate) fn de_mode<'de, D: Deserializer<'de>>(d: D) -> Result<Mode, D::Error> {
    let v = serde_json::Value::deserialize(d)?;
    match &v {
        serde_json::Value::String(name) => Mode::from_name(name).ok_or_else(|| {
            D::Error::custom(format!(
                "unknown mode \"{name}\" (allowed: {}, or {{\"sync\", \"d_loop\", \"q_loop\"}})",
                Mode::paper_names()
            ))
        }),
        serde_json::Value::Object(_) => {
            #[derive(Deserialize)]
            #[serde(deny_unknown_fields)]
            struct Parts {
                sync: super::mode::SyncKind,
                d_loop: super::mode::AxisLoop,
                q_loop: super::mode::AxisLoop,
            }
            let p: Parts = serde_json::from_value(v).map_err(D::Error::custom)?;
            Ok(Mode { sync: p.sync, d_loop: p.d_loop, q_loop: p.q_loop })
        }
        _ => Err(D::Error::custom("expected a mode name or {\"sync\", \"d_loop\", \"q_loop\"}")),
    }
}

impl Scenario {
    /// Parses and validates a scenario from JSON text.
    pub fn from_json(text: &str) -> Result<Scenario, ModelError> {
        let de = &mut serde_json::Deserializer::from_str(text);
        let sc: Scenario = serde_path_to_error::deserialize(de).map_err(|e| {
            let path = e.path().to_string();
            let inner = e.into_inner();
            // serde_json appends " at line L column C"; keep it, it helps.
            ModelError::Parse { path, message: inner.to_string() }
        })?;
        sc.validate()?;
        Ok(sc)
    }

    /// The scenario as pretty JSON (the same format `from_json` reads).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a scenario always serialises")
    }

    /// The same JSON on one line: for the page's keys and job payloads,
    /// which are made on every input and never read by a person (about half
    /// the length of [`Self::to_json`]'s, and quicker to make and compare).
    pub fn compact_json(&self) -> String {
        serde_json::to_string(self).expect("a scenario always serialises")
    }

    /// Checks every value against its documented range, naming the key.
    pub fn validate(&self) -> Result<(), ModelError> {
        if self.lg.is_none() {
            pos("Zg", self.zg, 100.0)?;
        }
        if let Some(lg) = self.lg {
            pos("Lg", lg, 100.0)?;
        }
        nonneg("Rg", self.rg, 1e4)?;
        if let Some(r) = self.rg_pu {
            nonneg("Rg_pu", r, 100.0)?;
        }
        self.base.validate()?;
        pos("filter.Lf", self.filter.lf, 100.0)?;
        nonneg("filter.Rf", self.filter.rf, 1e4)?;
        pos("filter.Cf", self.filter.cf, 1.0)?;
        let c = &self.ctrl;
        for (k, v) in [
            ("ctrl.kpi", c.kpi),
            ("ctrl.kii", c.kii),
            ("ctrl.kpv", c.kpv),
            ("ctrl.kiv", c.kiv),
            ("ctrl.kp_pll", c.kp_pll),
            ("ctrl.ki_pll", c.ki_pll),
            ("ctrl.mp", c.mp),
            ("ctrl.tau_pll", c.tau_pll),
            ("ctrl.nq", c.nq),
            ("ctrl.hpll.rv", c.hpll.rv),
        ] {
            nonneg(k, v, 1e9)?;
        }
        pos("ctrl.wf", c.wf, 1e7)?;
        pos("ctrl.hpll.wpf", c.hpll.wpf, 1e7)?;
        // The sign of the power feedback is a design choice (which way the
        // q current moves the angle), so both signs are allowed.
        check("ctrl.hpll.kqp", c.hpll.kqp, c.hpll.kqp.abs() <= 1e3, "between -1000 and 1000 A/W")?;
        check("ctrl.vff", c.vff, (-10.0..=10.0).contains(&c.vff), "between -10 and 10")?;
        check("ctrl.dec", c.dec, (-10.0..=10.0).contains(&c.dec), "between -10 and 10")?;
        for m in &c.nq_modes {
            if Mode::from_name(m).is_none() {
                return Err(ModelError::UnknownChoice {
                    key: "ctrl.nq_modes".into(),
                    value: m.clone(),
                    allowed: "GFM, GFL, HYB_DROOP, HYB_PLL".into(),
                });
            }
        }
        if self.delay.kind != DelayKind::None {
            pos("delay.Td", self.delay.td, 0.1)?;
        }
        match self.op {
            OpSpec::PQ { p, q } => {
                check("op.P", p, p.abs() <= 10.0, "between -10 and 10 pu")?;
                check("op.Q", q, q.abs() <= 10.0, "between -10 and 10 pu")?;
            }
            OpSpec::PV { p, v } => {
                check("op.P", p, p.abs() <= 10.0, "between -10 and 10 pu")?;
                check("op.V", v, v > 0.1 && v <= 3.0, "between 0.1 and 3 pu")?;
            }
        }
        nonneg("step.t", self.step.t, 1e3)?;
        pos("step.Zg_to", self.step.zg_to, 100.0)?;
        pos("sim.T", self.sim.t, 60.0)?;
        Ok(())
    }
}

impl BaseSpec {
    /// Checks the base values against their documented ranges (the
    /// `base.*` checks of [`Scenario::validate`]).
    pub fn validate(&self) -> Result<(), ModelError> {
        pos("base.Vg", self.vg, 1e7)?;
        pos("base.Sbase", self.sbase, 1e10)?;
        pos("base.f0", self.f0, 1e4)
    }
}

fn check(key: &str, v: f64, ok: bool, expected: &str) -> Result<(), ModelError> {
    if v.is_finite() && ok {
        Ok(())
    } else {
        Err(ModelError::OutOfRange { key: key.into(), value: v, expected: expected.into() })
    }
}
// The expected range is put in words only on failure: validation
// runs at every point of a parameter sweep and every map cell.
fn pos(key: &str, v: f64, max: f64) -> Result<(), ModelError> {
    if v.is_finite() && v > 0.0 && v <= max {
        return Ok(());
    }
    check(key, v, false, &format!("> 0 and <= {max}"))
}
fn nonneg(key: &str, v: f64, max: f64) -> Result<(), ModelError> {
    if v.is_finite() && (0.0..=max).contains(&v) {
        return Ok(());
    }
    check(key, v, false, &format!(">= 0 and <= {max}"))
}
