//! Nonlinear time-domain runs of the one state equation of a system (the
//! single device's [`InverterSystem`], a network's
//! [`crate::model::network::NetworkSystem`]) through a disturbance at
//! `t_step`, sampled on a uniform output grid, with divergence detection
//! (MODEL.md section 8).
//!
//! A run starts at the operating point (an exact equilibrium), integrates
//! up to `t_step` with the pre-disturbance system, switches to the
//! post-disturbance system (same state vector: every state, the line
//! currents included, is continuous, but for a tripped line's) and
//! integrates on to `t_end` with [`super::integrator`] (ROS34PW2, L-stable
//! Rosenbrock-W). The integration restarts at the switch, so the
//! discontinuity in `f` is never stepped across. One loop
//! (`run_phases`), one [`SimRun`], one [`SimReport`] for both kinds of
//! system, one [`simulate`] for whatever [`SimInput`] builds it; what
//! differs (samples, limits, the equilibrium after) is [`Simulated`]. The
//! single device keeps its own system underneath (`single.rs`): its run
//! costs less than its one-device network's.
//!
//! [`InverterSystem`]: crate::model::system::InverterSystem

// `!(x > 0.0)` is meant: it rejects NaN as well as the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod disturbance;
pub mod divergence;
pub mod error;
pub mod network;
pub mod report;
pub mod run;
pub mod sample;
pub mod single;

pub use disturbance::{post_disturbance_system, Disturbance, GRID_STEP_PATH};
pub use divergence::{Divergence, DivergenceReason, Limits};
pub use error::SimError;
pub use report::{
    analyse, buses_outside_band, linear_prediction, pencil_fft_disagreement, DeviceOscillation, LinearPrediction,
    SimReport, BUS_VOLTAGE_BAND, FREQUENCY_DISAGREEMENT,
};
use run::check_options;
pub use run::{SimInput, SimOptions, SimRun, Simulated, Start, DEFAULT_DT_OUT, DEFAULT_TOL};
pub use sample::{sample, Sample};

use super::integrator::{integrate, Flow, IntegratorError, IntegratorOptions, Stats};

/// Runs a system from its operating point through `opts.disturbance` at
/// `opts.t_step`: the single device from its [`Params`] (its own system,
/// the fast path), a network from its [`NetworkSpec`]. Bad settings, a
/// disturbance the system cannot take and a missing operating point are
/// errors; a run that diverges is not: it returns the samples up to the
/// divergence and the record of when, where and why.
///
/// [`Params`]: crate::model::Params
/// [`NetworkSpec`]: crate::model::network::NetworkSpec
pub fn simulate<I: SimInput>(input: &I, opts: &SimOptions) -> Result<SimRun<I::System>, SimError> {
    check_options(opts)?;
    let Start { pre, x0, before, post } = input.start(&opts.disturbance)?;
    run_phases(pre, post, x0, before, opts)
}

/// The run both kinds of system share: from `x0` (an equilibrium of
/// `sys0`, whose operating point is `before`) with `sys0` up to `t_step`,
/// then with `sys1` to `t_end`, sampled every `dt_out` (dense output) and
/// checked against the limits after every accepted step.
fn run_phases<S: Simulated>(
    sys0: S,
    sys1: S,
    x0: Vec<f64>,
    before: S::OperatingPoint,
    opts: &SimOptions,
) -> Result<SimRun<S>, SimError> {
    let iopts = IntegratorOptions::with_scales(opts.tol, &sys0.state_scales());
    let n_out = (opts.t_end / opts.dt_out + 1e-9).floor() as usize + 1;
    let delta0 = sys0.angles(&x0);
    let mut samples = Vec::with_capacity(n_out);
    samples.push(sys0.sample(0.0, &x0));
    let mut diverged: Option<Divergence> = None;
    let mut stats = Stats::default();
    let mut y = x0.clone();
    let mut x_last = x0.clone();
    let mut t = 0.0;
    let mut t_last = 0.0;
    let mut next_k = 1;
    let mut buf = vec![0.0; x0.len()];
    let eps = 1e-9 * opts.dt_out;
    let t_switch = opts.t_step.min(opts.t_end);
    for (phase, (sys, t_to)) in [(&sys0, t_switch), (&sys1, opts.t_end)].into_iter().enumerate() {
        if t_to <= t || diverged.is_some() {
            continue;
        }
        if phase == 1 {
            sys.switch_state(&mut y);
        }
        // Each phase starts with a small step: the switch excites the fast modes.
        let result = integrate(sys, t, &y, t_to, &iopts, |r| {
            while next_k < n_out {
                let tk = next_k as f64 * opts.dt_out;
                if tk > r.t1 + eps {
                    break;
                }
                r.interpolate(tk, &mut buf);
                samples.push(sys.sample(tk, &buf));
                next_k += 1;
            }
            t_last = r.t1;
            x_last.copy_from_slice(r.y1);
            match sys.beyond_limits(r.y1, &delta0, &opts.limits) {
                Some((device, reason)) => {
                    diverged = Some(Divergence { t: r.t1, device, reason });
                    Flow::Stop
                }
                None => Flow::Continue,
            }
        });
        match result {
            Ok(out) => {
                stats += out.stats;
                y = out.y;
                t = out.t;
            }
            Err(e) => {
                let (te, reason) = match e {
                    IntegratorError::StepSizeCollapse { h, t } => (t, DivergenceReason::StepSizeCollapse { h }),
                    IntegratorError::StepLimit { t, .. } => (t, DivergenceReason::StepLimit),
                    IntegratorError::NonFiniteStart => (t_last, DivergenceReason::NonFinite),
                    IntegratorError::BadOption { .. } => return Err(SimError::Integrator(e)),
                };
                diverged = Some(Divergence::new(te, reason));
            }
        }
    }
    Ok(SimRun {
        devices: sys0.device_names(),
        samples,
        diverged,
        before,
        pre_system: sys0,
        post_system: sys1,
        x0,
        x_end: x_last,
        t_last,
        stats,
    })
}
