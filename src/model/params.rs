//! Scenario -> resolved SI parameters: base quantities, gains converted to SI
//! parallel form, which optional parts are active.

use super::error::ModelError;
use super::mode::{AxisLoop, Mode, SyncKind};
use super::options::{DqKind, PiForm, Units, VgKind};
use super::plant::{Filter, GridLine};
use super::scenario::{OpSpec, Scenario};
use std::f64::consts::PI;

/// Per-unit base and dq-transform constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Base {
    /// Line-line RMS rated voltage, V.
    pub v_ll: f64,
    /// VA.
    pub sbase: f64,
    /// Hz.
    pub f0: f64,
    /// rad/s.
    pub w0: f64,
    /// ohm.
    pub zbase: f64,
    /// H.
    pub lbase: f64,
    /// dq magnitude of the rated grid voltage, V.
    pub vdq: f64,
    /// Power factor of the transform: `p = kp (vd id + vq iq)`.
    pub kp: f64,
    /// dq magnitude of rated current, A (`Sbase / (kp Vdq)`).
    pub idq: f64,
}

impl Base {
    /// Zg (pu reactance) -> line inductance, H.
    pub fn lg_from_zg(&self, zg: f64) -> f64 {
        zg * self.lbase
    }
    /// Line inductance, H -> Zg (pu reactance).
    pub fn zg_from_lg(&self, lg: f64) -> f64 {
        lg / self.lbase
    }
}

pub use super::options::{DelayKind, PowerPoint};

/// Controller gains in SI, parallel PI form, after unit conversion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    /// V/A.
    pub kpi: f64,
    /// V/(A s).
    pub kii: f64,
    /// A/V.
    pub kpv: f64,
    /// A/(V s).
    pub kiv: f64,
    /// rad/s per V.
    pub kp_pll: f64,
    /// rad/s^2 per V.
    pub ki_pll: f64,
    /// PLL output filter, s (0: none).
    pub tau_pll: f64,
    /// rad/s per W.
    pub mp: f64,
    /// Droop power filter (also the Q-V filter), rad/s.
    pub wf: f64,
    /// Voltage feed-forward gain.
    pub vff: f64,
    /// Decoupling gain.
    pub dec: f64,
    /// Q-V droop in effect for this mode, V/var (0 if off).
    pub nq: f64,
    /// HYB_PLL d-axis virtual resistance in effect, ohm (0 if off).
    pub rv: f64,
    /// HYB_PLL active-power feedback in effect, A/W (0 if off).
    pub kqp: f64,
    /// Its filter, rad/s.
    pub wpf: f64,
}

/// Everything the state equation needs, in SI.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    pub mode: Mode,
    pub base: Base,
    pub filter: Filter,
    pub line: GridLine,
    pub gains: Gains,
    pub delay: DelayKind,
    /// s.
    pub td: f64,
    pub p_meas: PowerPoint,
    /// Requested operating point (pu).
    pub op: OpSpec,
}

impl Base {
    /// Base quantities from the scenario's `base` and `ctrl.dq`.
    pub fn from_scenario(sc: &Scenario) -> Base {
        let b = &sc.base;
        let v_ll = match b.vg_kind {
            VgKind::PhRms => b.vg * 3f64.sqrt(),
            VgKind::PhPeak => b.vg * 1.5f64.sqrt(),
            VgKind::LlRms => b.vg,
        };
        let (vdq, kp) = match sc.ctrl.dq {
            DqKind::Amp => (v_ll * (2.0f64 / 3.0).sqrt(), 1.5),
            DqKind::Pow => (v_ll, 1.0),
        };
        let w0 = 2.0 * PI * b.f0;
        let zbase = v_ll * v_ll / b.sbase;
        Base { v_ll, sbase: b.sbase, f0: b.f0, w0, zbase, lbase: zbase / w0, vdq, kp, idq: b.sbase / (kp * vdq) }
    }
}

impl Params {
    /// Resolves a (validated) scenario into SI parameters.
    pub fn from_scenario(sc: &Scenario) -> Result<Params, ModelError> {
        sc.validate()?;
        let base = Base::from_scenario(sc);
        let c = &sc.ctrl;
        let lg = sc.lg.unwrap_or_else(|| base.lg_from_zg(sc.zg));
        let rg = sc.rg_pu.map(|r| r * base.zbase).unwrap_or(sc.rg);
        // Unit conversion first, then the PI form (MODEL.md section 4).
        let (mut kpi, mut kii, mut kpv, mut kiv) = (c.kpi, c.kii, c.kpv, c.kiv);
        if c.loop_units == Units::Pu {
            kpi *= base.zbase;
            kii *= base.zbase;
            kpv /= base.zbase;
            kiv /= base.zbase;
        }
        if c.pi_form == PiForm::Series {
            kii *= kpi;
            kiv *= kpv;
        }
        let (mut kp_pll, mut ki_pll) = (c.kp_pll, c.ki_pll);
        if c.pll_units == Units::Pu {
            kp_pll *= base.w0 / base.vdq;
            ki_pll *= base.w0 / base.vdq;
        }
        let mp = if c.droop_units == Units::Pu { c.mp * base.w0 / base.sbase } else { c.mp };
        let mode = sc.mode;
        let named = mode.name();
        let nq_applies =
            named.is_some_and(|n| c.nq_modes.iter().any(|m| Mode::from_name(m).and_then(|x| x.name()) == Some(n)));
        // The HYB_PLL law variants act where they make sense: a PLL-synchronised
        // inverter with a voltage-controlled d axis (rv) and a
        // current-controlled q axis (kqp).
        let hpll_like = mode.sync == SyncKind::Pll && mode.d_loop == AxisLoop::Voltage;
        let gains = Gains {
            kpi,
            kii,
            kpv,
            kiv,
            kp_pll,
            ki_pll,
            tau_pll: c.tau_pll,
            mp,
            wf: c.wf,
            vff: c.vff,
            dec: c.dec,
            nq: if nq_applies && mode.d_loop == AxisLoop::Voltage { c.nq } else { 0.0 },
            rv: if hpll_like { c.hpll.rv } else { 0.0 },
            kqp: if hpll_like && mode.q_loop == AxisLoop::Current { c.hpll.kqp } else { 0.0 },
            wpf: c.hpll.wpf,
        };
        let delay = sc.delay.kind;
        Ok(Params {
            mode,
            base,
            filter: Filter { lf: sc.filter.lf, rf: sc.filter.rf, cf: sc.filter.cf },
            line: GridLine { lg, rg },
            gains,
            delay,
            td: sc.delay.td,
            p_meas: c.p_meas,
            op: sc.op,
        })
    }

    /// The grid reactance in pu.
    pub fn zg(&self) -> f64 {
        self.base.zg_from_lg(self.line.lg)
    }

    /// A copy with the line reactance set to `zg` pu (resistance unchanged).
    pub fn with_zg(&self, zg: f64) -> Params {
        let mut p = self.clone();
        p.line.lg = self.base.lg_from_zg(zg);
        p
    }
}
