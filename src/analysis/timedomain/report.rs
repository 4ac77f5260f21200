//! Reading a finished run: the equilibrium after the step, the linear
//! prediction there and the dominant oscillation of P.

use super::disturbance::Disturbance;
use super::divergence::Divergence;
use super::run::{SimOptions, SimRun};
use super::sample::Sample;
use crate::analysis::equilibrium::{describe_equilibrium, find_equilibrium};
use crate::analysis::error::AnalysisError;
use crate::analysis::integrator::Stats;
use crate::model::operating_point::OperatingPoint;
use crate::model::system::InverterSystem;
use serde::Serialize;
use std::f64::consts::PI;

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
pub fn linear_prediction(sys: &InverterSystem, x: &[f64]) -> Result<LinearPrediction, AnalysisError> {
    let a = crate::analysis::linearise::jacobian(sys, x);
    let a_pu = crate::analysis::modal::scale_to_pu(&a, &sys.layout.scales(&sys.params));
    let eigs = crate::analysis::eigen::eigenvalues(&a_pu)?;
    let r = crate::analysis::modal::rightmost(&eigs).ok_or(AnalysisError::NoEigenvalues)?;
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
    pub oscillation: crate::analysis::oscillation::OscillationReport,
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
    let oscillation =
        crate::analysis::oscillation::dominant_oscillation(&y, opts.dt_out, t0, after.as_ref().map(|o| o.p), 0.2);
    SimReport {
        disturbance: opts.disturbance,
        t_step: opts.t_step,
        before: run.before.clone(),
        after,
        after_error,
        linear,
        oscillation,
        diverged: run.diverged.clone(),
        stats: run.stats,
    }
}
