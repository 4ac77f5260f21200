//! Nonlinear time-domain runs of the one state equation
//! ([`InverterSystem`]'s `rhs`) through a disturbance at `t_step`, sampled on
//! a uniform output grid, with divergence detection (MODEL.md section 8).
//!
//! A run starts at the operating point `solve(params)` (an exact
//! equilibrium), integrates up to `t_step` with the pre-disturbance system,
//! switches to the post-disturbance system (same state vector: every state,
//! the line current `i_g` included, is continuous) and integrates on to
//! `t_end` with [`super::integrator`] (ROS34PW2, L-stable Rosenbrock-W).
//! The integration restarts at the switch, so the discontinuity in `f` is
//! never stepped across.

// `!(x > 0.0)` is meant: it rejects NaN as well as the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::equilibrium::{describe_equilibrium, find_equilibrium};
use super::integrator::{integrate, Flow, IntegratorError, IntegratorOptions, Stats, StepRecord};
use crate::model::error::ModelError;
use crate::model::operating_point::{solve, OperatingPoint};
use crate::model::params::Params;
use crate::model::scenario::{OpSpec, Scenario};
use crate::model::system::InverterSystem;
use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::PI;
use std::fmt;

/// What happens at `t_step`. Power and voltage steps re-dispatch the
/// references: the setpoints become those of the operating point the
/// solver finds for the changed request on the same line (so each mode's
/// controller is told consistently where to go, and the run ends at that
/// operating point if it is stable). Which references actually move
/// depends on what the mode uses:
///
/// | mode | references used |
/// |---|---|
/// | GFM (droop + V + V) | `Pset` (droop), `Vd` (and `Qset` with Q-V droop) |
/// | GFL (PLL + I + I) | `Id`, `Iq` |
/// | HYB_DROOP (droop + V + I) | `Pset`, `Vd`, `Iq` (and `Qset`) |
/// | HYB_PLL (PLL + V + I) | `Vd`, `Iq` (and `Id0` with `rv`, `Pset` with `kqp`) |
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(tag = "kind")]
pub enum Disturbance {
    /// Nothing happens (the run must stay at its equilibrium).
    None,
    /// Grid impedance step: `Lg` switched to `zg_to` pu (`Rg` unchanged),
    /// `i_g` continuous, every reference frozen (MODEL.md section 8).
    GridStep {
        /// Zg after the step, pu.
        zg_to: f64,
    },
    /// Active power request `P -> P + dp_pu` (pu), with the same `Q` (or the
    /// same `V` if the scenario's `op` gives P, V).
    PowerStep {
        /// pu of Sbase.
        dp_pu: f64,
    },
    /// Reactive power request `Q -> Q + dq_pu` (pu) at the same `P`.
    ReactiveStep {
        /// pu of Sbase.
        dq_pu: f64,
    },
    /// PCC voltage request `|v_c| -> |v_c| + dv_pu` (pu) at the same `P`.
    VoltageStep {
        /// pu of the rated voltage.
        dv_pu: f64,
    },
}

/// Bounds beyond which a run counts as diverged.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Limits {
    /// Largest `|v_c|`, pu.
    pub v_max_pu: f64,
    /// Largest `|i_l|` or `|i_g|`, pu.
    pub i_max_pu: f64,
    /// Largest `|w - w0|` of the controller frame, rad/s.
    pub dw_max: f64,
    /// Largest drift of the controller angle `delta` from its value at the
    /// start, rad (2 pi: a pole slip).
    pub slip_max: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits { v_max_pu: 5.0, i_max_pu: 20.0, dw_max: 2.0 * PI * 25.0, slip_max: 2.0 * PI }
    }
}

/// Settings of one run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SimOptions {
    /// Run length, s.
    pub t_end: f64,
    /// Time of the disturbance, s (at or beyond `t_end`: none happens).
    pub t_step: f64,
    /// What happens at `t_step`.
    pub disturbance: Disturbance,
    /// Output sample interval, s.
    pub dt_out: f64,
    /// Integrator tolerance: relative, and absolute in pu of each state's
    /// scale (A, V, rad/s, rad per [`crate::model::system::StateLayout::scales`]).
    pub tol: f64,
    /// Divergence bounds.
    pub limits: Limits,
}

/// Default output interval, s.
pub const DEFAULT_DT_OUT: f64 = 5e-4;
/// Default integrator tolerance: the paper-demo runs of all four modes stay
/// within 4e-5 pu of a tol = 1e-10 reference (every waveform, `w` in pu of
/// `w0`).
pub const DEFAULT_TOL: f64 = 1e-7;

impl SimOptions {
    /// The scenario's grid step (`step.t`, `step.Zg_to`) and run length
    /// (`sim.T`), default output grid and tolerance.
    pub fn from_scenario(sc: &Scenario) -> SimOptions {
        SimOptions {
            t_end: sc.sim.t,
            t_step: sc.step.t,
            disturbance: Disturbance::GridStep { zg_to: sc.step.zg_to },
            dt_out: DEFAULT_DT_OUT,
            tol: DEFAULT_TOL,
            limits: Limits::default(),
        }
    }
}

/// Why a time-domain run could not start.
#[derive(Clone, Debug, PartialEq)]
pub enum SimError {
    /// No operating point before (or, for a re-dispatch, after) the step.
    Model(ModelError),
    /// A run setting outside its range, named.
    BadOption { name: &'static str, value: f64, expected: &'static str },
    /// The integrator refused its settings.
    Integrator(IntegratorError),
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::Model(e) => write!(f, "{e}"),
            SimError::BadOption { name, value, expected } => write!(f, "{name}: {value} is out of range ({expected})"),
            SimError::Integrator(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for SimError {}

impl From<ModelError> for SimError {
    fn from(e: ModelError) -> Self {
        SimError::Model(e)
    }
}

/// Why a run stopped before `t_end`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(tag = "kind")]
pub enum DivergenceReason {
    /// Loss of synchronism: `w - w0` beyond the limit.
    FrequencyExcursion {
        /// rad/s.
        dw: f64,
    },
    /// Loss of synchronism: `delta` drifted from its start (a pole slip).
    PoleSlip {
        /// rad.
        ddelta: f64,
    },
    /// `|v_c|` beyond the limit.
    Overvoltage {
        /// pu.
        v_pu: f64,
    },
    /// `|i_l|` or `|i_g|` beyond the limit.
    Overcurrent {
        /// pu.
        i_pu: f64,
        /// The line current `i_g` (else the inverter current `i_l`).
        line: bool,
    },
    /// The integrator's step size collapsed.
    StepSizeCollapse {
        /// s.
        h: f64,
    },
    /// The integrator's step budget ran out.
    StepLimit,
    /// A state became NaN or infinite.
    NonFinite,
}

impl fmt::Display for DivergenceReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DivergenceReason::FrequencyExcursion { dw } => write!(
                f,
                "loss of synchronism: the controller frequency deviates by {:.1} Hz from the grid",
                dw / (2.0 * PI)
            ),
            DivergenceReason::PoleSlip { ddelta } => {
                write!(f, "loss of synchronism: the controller angle slipped by {ddelta:.2} rad")
            }
            DivergenceReason::Overvoltage { v_pu } => write!(f, "PCC voltage {v_pu:.2} pu beyond the limit"),
            DivergenceReason::Overcurrent { i_pu, line } => {
                write!(f, "{} current {i_pu:.2} pu beyond the limit", if *line { "line" } else { "inverter" })
            }
            DivergenceReason::StepSizeCollapse { h } => write!(f, "the integrator step size collapsed to {h:.2e} s"),
            DivergenceReason::StepLimit => write!(f, "the integrator step budget ran out"),
            DivergenceReason::NonFinite => write!(f, "a state became NaN or infinite"),
        }
    }
}

/// When and why a run diverged.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Divergence {
    /// s.
    pub t: f64,
    /// Why.
    pub reason: DivergenceReason,
}

impl Divergence {
    /// A divergence record.
    pub fn new(t: f64, reason: DivergenceReason) -> Divergence {
        Divergence { t, reason }
    }
}

/// One output sample. dq quantities of the filter are in the controller
/// frame, the line current in the grid frame; abc are instantaneous phase
/// values in pu of the rated phase peak, on the grid angle `w0 t`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Sample {
    /// s.
    pub t: f64,
    /// Active power at the measurement point, pu.
    pub p: f64,
    /// Reactive power, pu.
    pub q: f64,
    /// `|v_c|`, pu.
    pub v_pcc: f64,
    /// Controller frequency, rad/s.
    pub w: f64,
    /// Controller angle against the grid frame, rad.
    pub delta: f64,
    /// `[i_ld, i_lq]`, pu, controller frame.
    pub il_dq: [f64; 2],
    /// `[i_gD, i_gQ]`, pu, grid frame.
    pub ig_dq: [f64; 2],
    /// `[v_cd, v_cq]`, pu, controller frame.
    pub vc_dq: [f64; 2],
    /// Phase currents of `i_l`, pu.
    pub il_abc: [f64; 3],
    /// Phase currents of `i_g`, pu.
    pub ig_abc: [f64; 3],
    /// Phase voltages of `v_c`, pu.
    pub vc_abc: [f64; 3],
}

/// A finished run.
#[derive(Clone, Debug)]
pub struct SimRun {
    /// Samples `k dt_out`, `k = 0, 1, ...` up to `t_end` or the divergence.
    pub samples: Vec<Sample>,
    /// `Some` if the run stopped early.
    pub diverged: Option<Divergence>,
    /// The operating point the run starts from.
    pub before: OperatingPoint,
    /// The system before the disturbance.
    pub pre_system: InverterSystem,
    /// The system after it (new line or new setpoints).
    pub post_system: InverterSystem,
    /// Initial state (an equilibrium of `pre_system`).
    pub x0: Vec<f64>,
    /// State at the last accepted step.
    pub x_end: Vec<f64>,
    /// Time of the last accepted step, s.
    pub t_last: f64,
    /// Integrator work over both phases.
    pub stats: Stats,
}

/// The system after `d`, given the one before and its operating point.
pub fn post_disturbance_system(
    params: &Params,
    sys: &InverterSystem,
    op: &OperatingPoint,
    d: &Disturbance,
) -> Result<InverterSystem, SimError> {
    let redispatch = |spec: OpSpec| -> Result<InverterSystem, SimError> {
        let mut p = params.clone();
        p.op = spec;
        let (s, _, _) = solve(&p)?;
        let mut out = sys.clone();
        out.setpoints = s.setpoints;
        out.params.op = spec;
        Ok(out)
    };
    let finite = |name, v: f64| {
        if v.is_finite() && v.abs() <= 10.0 {
            Ok(())
        } else {
            Err(SimError::BadOption { name, value: v, expected: "finite, at most 10 pu in size" })
        }
    };
    let p0 = params.op.p();
    match *d {
        Disturbance::None => Ok(sys.clone()),
        Disturbance::GridStep { zg_to } => {
            if !(zg_to > 0.0 && zg_to <= 100.0) {
                return Err(SimError::BadOption { name: "step.Zg_to", value: zg_to, expected: "in (0, 100] pu" });
            }
            let mut out = sys.clone();
            out.params.line.lg = params.base.lg_from_zg(zg_to);
            Ok(out)
        }
        Disturbance::PowerStep { dp_pu } => {
            finite("dp_pu", dp_pu)?;
            redispatch(match params.op {
                OpSpec::PQ { q, .. } => OpSpec::PQ { p: p0 + dp_pu, q },
                OpSpec::PV { v, .. } => OpSpec::PV { p: p0 + dp_pu, v },
            })
        }
        Disturbance::ReactiveStep { dq_pu } => {
            finite("dq_pu", dq_pu)?;
            redispatch(OpSpec::PQ { p: p0, q: op.q + dq_pu })
        }
        Disturbance::VoltageStep { dv_pu } => {
            finite("dv_pu", dv_pu)?;
            redispatch(OpSpec::PV { p: p0, v: op.v_pcc + dv_pu })
        }
    }
}

fn check_options(o: &SimOptions) -> Result<(), SimError> {
    let bad = |name, value, expected| Err(SimError::BadOption { name, value, expected });
    if !(o.t_end > 0.0 && o.t_end <= 60.0) {
        return bad("sim.T", o.t_end, "in (0, 60] s");
    }
    if !(o.t_step >= 0.0 && o.t_step.is_finite()) {
        return bad("step.t", o.t_step, "finite, >= 0 s");
    }
    if !(o.dt_out >= 1e-6 && o.dt_out <= o.t_end) {
        return bad("dt_out", o.dt_out, "between 1 us and the run length");
    }
    if o.t_end / o.dt_out > 2e6 {
        return bad("dt_out", o.dt_out, "at most 2e6 samples per run");
    }
    if !(o.tol >= 1e-12 && o.tol <= 1e-1) {
        return bad("tol", o.tol, "between 1e-12 and 0.1");
    }
    let l = &o.limits;
    for (name, v) in [
        ("limits.v_max_pu", l.v_max_pu),
        ("limits.i_max_pu", l.i_max_pu),
        ("limits.dw_max", l.dw_max),
        ("limits.slip_max", l.slip_max),
    ] {
        if !(v > 0.0) {
            return bad(name, v, "positive");
        }
    }
    Ok(())
}

/// The output sample of state `x` at time `t`.
pub fn sample(sys: &InverterSystem, t: f64, x: &[f64]) -> Sample {
    let b = &sys.params.base;
    let l = &sys.layout;
    let (pm, qm, w) = sys.power_and_frequency(x);
    let (vb, ib) = (b.vdq, b.idq);
    let delta = x[l.delta];
    let rot = Complex64::from_polar(1.0, delta);
    let il = Complex64::new(x[l.il], x[l.il + 1]) / ib;
    let vc = Complex64::new(x[l.vc], x[l.vc + 1]) / vb;
    let ig = Complex64::new(x[l.ig], x[l.ig + 1]) / ib;
    let th = b.w0 * t;
    let abc = |z: Complex64| {
        let k = 2.0 * PI / 3.0;
        [
            (z * Complex64::from_polar(1.0, th)).re,
            (z * Complex64::from_polar(1.0, th - k)).re,
            (z * Complex64::from_polar(1.0, th + k)).re,
        ]
    };
    Sample {
        t,
        p: pm / b.sbase,
        q: qm / b.sbase,
        v_pcc: vc.norm(),
        w,
        delta,
        il_dq: [il.re, il.im],
        ig_dq: [ig.re, ig.im],
        vc_dq: [vc.re, vc.im],
        il_abc: abc(il * rot),
        ig_abc: abc(ig),
        vc_abc: abc(vc * rot),
    }
}

/// Collects samples and checks the limits after every accepted step.
struct Recorder {
    samples: Vec<Sample>,
    next_k: usize,
    n_out: usize,
    dt_out: f64,
    limits: Limits,
    delta_ref: f64,
    diverged: Option<Divergence>,
    t_last: f64,
    x_last: Vec<f64>,
    buf: Vec<f64>,
}

impl Recorder {
    fn on_step(&mut self, sys: &InverterSystem, r: &StepRecord<'_>) -> Flow {
        let eps = 1e-9 * self.dt_out;
        while self.next_k < self.n_out {
            let tk = self.next_k as f64 * self.dt_out;
            if tk > r.t1 + eps {
                break;
            }
            r.interpolate(tk, &mut self.buf);
            self.samples.push(sample(sys, tk, &self.buf));
            self.next_k += 1;
        }
        self.t_last = r.t1;
        self.x_last.copy_from_slice(r.y1);
        match self.check(sys, r.y1) {
            Some(reason) => {
                self.diverged = Some(Divergence::new(r.t1, reason));
                Flow::Stop
            }
            None => Flow::Continue,
        }
    }

    fn check(&self, sys: &InverterSystem, x: &[f64]) -> Option<DivergenceReason> {
        if !x.iter().all(|v| v.is_finite()) {
            return Some(DivergenceReason::NonFinite);
        }
        let s = sample(sys, 0.0, x);
        let lim = &self.limits;
        let il = s.il_dq[0].hypot(s.il_dq[1]);
        let ig = s.ig_dq[0].hypot(s.ig_dq[1]);
        let dw = s.w - sys.params.base.w0;
        let ddelta = x[sys.layout.delta] - self.delta_ref;
        if s.v_pcc > lim.v_max_pu {
            Some(DivergenceReason::Overvoltage { v_pu: s.v_pcc })
        } else if il > lim.i_max_pu || ig > lim.i_max_pu {
            Some(DivergenceReason::Overcurrent { i_pu: il.max(ig), line: ig >= il })
        } else if dw.abs() > lim.dw_max {
            Some(DivergenceReason::FrequencyExcursion { dw })
        } else if ddelta.abs() > lim.slip_max {
            Some(DivergenceReason::PoleSlip { ddelta })
        } else {
            None
        }
    }
}

/// Runs `params` (from its operating point) through `opts.disturbance` at
/// `opts.t_step`. Bad settings and a missing operating point are errors; a
/// run that diverges is not: it returns the samples up to the divergence
/// and the record of when and why.
pub fn simulate(params: &Params, opts: &SimOptions) -> Result<SimRun, SimError> {
    check_options(opts)?;
    let (sys0, x0, before) = solve(params)?;
    let sys1 = post_disturbance_system(params, &sys0, &before, &opts.disturbance)?;
    let scales = sys0.layout.scales(params);
    let iopts = IntegratorOptions::with_scales(opts.tol, &scales);
    let n_out = (opts.t_end / opts.dt_out + 1e-9).floor() as usize + 1;
    let mut rec = Recorder {
        samples: Vec::with_capacity(n_out),
        next_k: 1,
        n_out,
        dt_out: opts.dt_out,
        limits: opts.limits,
        delta_ref: x0[sys0.layout.delta],
        diverged: None,
        t_last: 0.0,
        x_last: x0.clone(),
        buf: vec![0.0; x0.len()],
    };
    rec.samples.push(sample(&sys0, 0.0, &x0));
    let mut stats = Stats::default();
    let t_switch = opts.t_step.min(opts.t_end);
    let mut y = x0.clone();
    let mut t = 0.0;
    let phases: [(&InverterSystem, f64); 2] = [(&sys0, t_switch), (&sys1, opts.t_end)];
    for (sys, t_to) in phases {
        if t_to <= t || rec.diverged.is_some() {
            continue;
        }
        // Each phase starts with a small step: the switch excites the fast modes.
        match integrate(sys, t, &y, t_to, &iopts, |r| rec.on_step(sys, r)) {
            Ok(out) => {
                stats += out.stats;
                y = out.y;
                t = out.t;
            }
            Err(e) => {
                let reason = match e {
                    IntegratorError::StepSizeCollapse { h, .. } => DivergenceReason::StepSizeCollapse { h },
                    IntegratorError::StepLimit { .. } => DivergenceReason::StepLimit,
                    IntegratorError::NonFiniteStart => DivergenceReason::NonFinite,
                    IntegratorError::BadOption { .. } => return Err(SimError::Integrator(e)),
                };
                let te = match e {
                    IntegratorError::StepSizeCollapse { t, .. } | IntegratorError::StepLimit { t, .. } => t,
                    _ => rec.t_last,
                };
                rec.diverged = Some(Divergence::new(te, reason));
            }
        }
    }
    Ok(SimRun {
        samples: rec.samples,
        diverged: rec.diverged,
        before,
        pre_system: sys0,
        post_system: sys1,
        x0,
        x_end: rec.x_last,
        t_last: rec.t_last,
        stats,
    })
}

/// The small-signal prediction after the disturbance: eigenvalues of the
/// post-disturbance system at its new equilibrium (references frozen, found
/// by Newton).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LinearPrediction {
    /// Rightmost eigenvalue `[re, im]`, 1/s.
    pub rightmost: [f64; 2],
    /// The oscillatory (`Im > 0.05 Hz`) eigenvalue of largest real part,
    /// `[re, im]`, 1/s.
    pub least_damped_oscillatory: Option<[f64; 2]>,
    /// Its damped frequency `Im / 2 pi`, Hz.
    pub freq_hz: Option<f64>,
    /// Its real part, 1/s.
    pub sigma: Option<f64>,
    /// Every eigenvalue in the left half plane.
    pub stable: bool,
}

/// The eigenvalues of `sys` linearised at `x` (1/s).
pub fn linear_prediction(sys: &InverterSystem, x: &[f64]) -> Result<LinearPrediction, ModelError> {
    let a = super::linearise::jacobian(sys, x);
    let a_pu = super::modal::scale_to_pu(&a, &sys.layout.scales(&sys.params));
    let eigs = super::eigen::eigenvalues(&a_pu)?;
    let r = super::modal::rightmost(&eigs).ok_or(ModelError::Eigen("no eigenvalues".into()))?;
    let osc = eigs.iter().copied().filter(|l| l.im > 2.0 * PI * 0.05).max_by(|a, b| a.re.total_cmp(&b.re));
    Ok(LinearPrediction {
        rightmost: [r.re, r.im],
        least_damped_oscillatory: osc.map(|l| [l.re, l.im]),
        freq_hz: osc.map(|l| l.im / (2.0 * PI)),
        sigma: osc.map(|l| l.re),
        stable: eigs.iter().all(|l| l.re < 0.0),
    })
}

/// Everything read from a run: operating points, the linear prediction and
/// the dominant oscillation of P after the disturbance.
#[derive(Clone, Debug, Serialize)]
pub struct SimReport {
    /// What happened at `t_step`.
    pub disturbance: Disturbance,
    /// s.
    pub t_step: f64,
    /// Operating point before the disturbance.
    pub before: OperatingPoint,
    /// Equilibrium after it (references frozen or re-dispatched), if one exists.
    pub after: Option<OperatingPoint>,
    /// Why there is none.
    pub after_error: Option<String>,
    /// Eigenvalues at the new equilibrium.
    pub linear: Option<LinearPrediction>,
    /// Dominant oscillation of P (pu) after the disturbance.
    pub oscillation: super::oscillation::OscillationReport,
    /// When and why the run stopped early, if it did.
    pub diverged: Option<Divergence>,
    /// Integrator work.
    pub stats: Stats,
}

/// Reads a finished run (see [`SimReport`]). The window for the oscillation
/// starts 50 ms after the disturbance (or a quarter of what is left, if
/// less), so the kHz transients of the switch have died out.
pub fn analyse(run: &SimRun, opts: &SimOptions) -> SimReport {
    let (after, after_error, x_eq) = match find_equilibrium(&run.post_system, &run.x0) {
        Ok(x) => (Some(describe_equilibrium(&run.post_system, &x)), None, Some(x)),
        Err(e) => (None, Some(e.to_string()), None),
    };
    let linear = x_eq.as_ref().and_then(|x| linear_prediction(&run.post_system, x).ok());
    let t_last = run.samples.last().map_or(0.0, |s| s.t);
    let skip = (0.25 * (t_last - opts.t_step)).clamp(0.0, 0.05);
    let t_from = opts.t_step + skip;
    let win: Vec<&Sample> = run.samples.iter().filter(|s| s.t >= t_from - 1e-12).collect();
    let y: Vec<f64> = win.iter().map(|s| s.p).collect();
    let t0 = win.first().map_or(t_from, |s| s.t);
    let oscillation = super::oscillation::dominant_oscillation(&y, opts.dt_out, t0, after.as_ref().map(|o| o.p), 0.2);
    SimReport {
        disturbance: opts.disturbance,
        t_step: opts.t_step,
        before: run.before.clone(),
        after,
        after_error,
        linear,
        oscillation,
        diverged: run.diverged,
        stats: run.stats,
    }
}

/// The samples as CSV: a header row with units, then one row per sample.
pub fn to_csv(samples: &[Sample]) -> String {
    let mut s = String::from(
        "t_s,P_pu,Q_pu,Vpcc_pu,w_rad_s,delta_rad,il_d_pu,il_q_pu,ig_D_pu,ig_Q_pu,vc_d_pu,vc_q_pu,\
il_a_pu,il_b_pu,il_c_pu,ig_a_pu,ig_b_pu,ig_c_pu,vc_a_pu,vc_b_pu,vc_c_pu\n",
    );
    for x in samples {
        let vals = [
            x.t,
            x.p,
            x.q,
            x.v_pcc,
            x.w,
            x.delta,
            x.il_dq[0],
            x.il_dq[1],
            x.ig_dq[0],
            x.ig_dq[1],
            x.vc_dq[0],
            x.vc_dq[1],
            x.il_abc[0],
            x.il_abc[1],
            x.il_abc[2],
            x.ig_abc[0],
            x.ig_abc[1],
            x.ig_abc[2],
            x.vc_abc[0],
            x.vc_abc[1],
            x.vc_abc[2],
        ];
        let row: Vec<String> = vals.iter().map(|v| format!("{v:.9e}")).collect();
        s.push_str(&row.join(","));
        s.push('\n');
    }
    s
}
