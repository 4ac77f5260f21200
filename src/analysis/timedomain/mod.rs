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

pub mod disturbance;
pub mod divergence;
pub mod error;
pub mod network;
pub mod report;
pub mod run;
pub mod sample;

pub use disturbance::{post_disturbance_system, Disturbance, GRID_STEP_PATH};
pub use divergence::{Divergence, DivergenceReason, Limits};
pub use error::SimError;
pub use report::{analyse, linear_prediction, DeviceOscillation, LinearPrediction, SimReport};
pub(crate) use run::check_options;
pub use run::{SimOptions, SimRun, Simulated, DEFAULT_DT_OUT, DEFAULT_TOL};
pub use sample::{sample, Sample};

use super::integrator::{integrate, Flow, IntegratorError, IntegratorOptions, Stats, StepRecord};
use crate::model::network::spec::SINGLE_DEVICE;
use crate::model::operating_point::solve;
use crate::model::params::Params;
use crate::model::system::InverterSystem;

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
                // A limit names the device, as in its one-device network; a
                // non-finite state is the whole state's.
                let device = (reason != DivergenceReason::NonFinite).then(|| SINGLE_DEVICE.to_string());
                self.diverged = Some(Divergence { t: r.t1, device, reason });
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
        devices: vec![SINGLE_DEVICE.into()],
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
