//! Reading a finished run, of the single device or a network: the
//! equilibrium after the step, the linear prediction there and the dominant
//! oscillation of each device's P.

use super::disturbance::Disturbance;
use super::divergence::Divergence;
use super::run::{SimOptions, SimRun, Simulated};
use crate::analysis::error::AnalysisError;
use crate::analysis::integrator::Stats;
use crate::analysis::oscillation::{dominant_oscillation_at_scale, OscillationReport};
use crate::model::system::InverterSystem;
use num_complex::Complex64;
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

impl LinearPrediction {
    /// The prediction read from eigenvalues (1/s); `None` if there are none.
    pub fn from_eigenvalues(eigs: &[Complex64]) -> Option<LinearPrediction> {
        let r = crate::analysis::modal::rightmost(eigs)?;
        let osc = eigs.iter().copied().filter(|l| l.im > 2.0 * PI * 0.05).max_by(|a, b| a.re.total_cmp(&b.re));
        Some(LinearPrediction {
            rightmost: [r.re, r.im],
            least_damped_oscillatory: osc.map(|l| [l.re, l.im]),
            freq_hz: osc.map(|l| l.im / (2.0 * PI)),
            sigma: osc.map(|l| l.re),
            stable: eigs.iter().all(|l| l.re < 0.0),
        })
    }
}

/// The eigenvalues of `sys` linearised at `x` (1/s), read as a prediction.
pub fn linear_prediction<S: Simulated>(sys: &S, x: &[f64]) -> Result<LinearPrediction, AnalysisError> {
    LinearPrediction::from_eigenvalues(&sys.eigenvalues_at(x)?).ok_or(AnalysisError::NoEigenvalues)
}

/// The dominant oscillation of one device's P after the step.
#[derive(Clone, Debug, Serialize)]
pub struct DeviceOscillation {
    /// The device's name (the single device: `inv`, as in its one-device
    /// network).
    pub device: String,
    /// Its P (pu of its rating) read by matrix pencil and FFT.
    pub oscillation: OscillationReport,
}

/// Everything read from a run of the single device (the default) or a
/// network: operating points, the linear prediction and the dominant
/// oscillation of each device's P after the disturbance.
#[derive(Clone, Debug, Serialize)]
#[serde(bound = "")]
pub struct SimReport<S: Simulated = InverterSystem> {
    /// What happened at `t_step`.
    pub disturbance: Disturbance,
    /// s.
    pub t_step: f64,
    /// Operating point before the disturbance.
    pub before: S::OperatingPoint,
    /// Equilibrium after it (references frozen or re-dispatched), if one exists.
    pub after: Option<S::OperatingPoint>,
    /// Why there is none.
    pub after_error: Option<String>,
    /// Eigenvalues at the new equilibrium.
    pub linear: Option<LinearPrediction>,
    /// Per device, in device order, the dominant oscillation of its P.
    pub oscillations: Vec<DeviceOscillation>,
    /// When and why the run stopped early, if it did.
    pub diverged: Option<Divergence>,
    /// Integrator work.
    pub stats: Stats,
}

impl SimReport<InverterSystem> {
    /// The single device's oscillation (its report holds exactly one, of
    /// device `inv`).
    pub fn oscillation(&self) -> &OscillationReport {
        &self.oscillations[0].oscillation
    }
}

/// The smallest scale of a device's P trace, pu of its rating: the noise
/// floor of the oscillation fit is [`crate::analysis::oscillation::NOISE_REL`]
/// of the trace's largest |P|, or of this where the trace stays below it.
pub const P_SCALE_MIN: f64 = 1.0;

/// Reads a finished run (see [`SimReport`]). The window for the oscillation
/// starts 50 ms after the disturbance (or a quarter of what is left, if
/// less), so the kHz transients of the switch have died out; an oscillation
/// below the noise floor (an undisturbed run's round-off) is not reported.
pub fn analyse<S: Simulated>(run: &SimRun<S>, opts: &SimOptions) -> SimReport<S> {
    let (after, after_error, linear) = match run.post_system.equilibrium_near(&run.x0) {
        Ok((x, op)) => (Some(op), None, linear_prediction(&run.post_system, &x).ok()),
        Err(e) => (None, Some(e.to_string()), None),
    };
    let t_last = run.samples.last().map_or(0.0, S::sample_time);
    let skip = (0.25 * (t_last - opts.t_step)).clamp(0.0, 0.05);
    let t_from = opts.t_step + skip;
    let win: Vec<&S::Sample> = run.samples.iter().filter(|s| S::sample_time(s) >= t_from - 1e-12).collect();
    let t0 = win.first().map_or(t_from, |s| S::sample_time(s));
    let oscillations = run
        .devices
        .iter()
        .enumerate()
        .map(|(k, name)| {
            let y: Vec<f64> = win.iter().map(|s| S::sample_p(s, k)).collect();
            let base = after.as_ref().map(|a| S::steady_p(a, k));
            // P is pu of the device's rating: a device idling at P = 0 has
            // the scale of its rating, so its round-off is not a mode.
            let scale = y.iter().fold(P_SCALE_MIN, |m, v| m.max(v.abs()));
            DeviceOscillation {
                device: name.clone(),
                oscillation: dominant_oscillation_at_scale(&y, opts.dt_out, t0, base, 0.2, scale),
            }
        })
        .collect();
    SimReport {
        disturbance: opts.disturbance.clone(),
        t_step: opts.t_step,
        before: run.before.clone(),
        after,
        after_error,
        linear,
        oscillations,
        diverged: run.diverged.clone(),
        stats: run.stats,
    }
}

/// The relative gap above which the matrix pencil's dominant frequency and
/// the FFT peak are said to disagree (10 %).
pub const FREQUENCY_DISAGREEMENT: f64 = 0.10;

/// The pencil's dominant frequency and the FFT peak `[pencil, fft]` (Hz,
/// dq frame) when they differ by more than [`FREQUENCY_DISAGREEMENT`] of
/// the larger: the fit then is not a clean single mode (two modes close in
/// energy, a short window, or a transient that is not a ringing mode).
/// `None` when they agree or either is missing.
pub fn pencil_fft_disagreement(osc: &OscillationReport) -> Option<[f64; 2]> {
    let pencil = osc.dominant.as_ref()?.freq_hz;
    let fft = osc.fft_peak_hz?;
    let larger = pencil.abs().max(fft.abs());
    ((pencil - fft).abs() > FREQUENCY_DISAGREEMENT * larger).then_some([pencil, fft])
}

/// The band of bus voltages an operating point is expected in, pu.
pub const BUS_VOLTAGE_BAND: [f64; 2] = [0.9, 1.1];

/// The buses whose |V| (pu) lies outside [`BUS_VOLTAGE_BAND`], as
/// `(name, |V|)`, in bus order.
pub fn buses_outside_band(op: &crate::model::network::NetworkOperatingPoint) -> Vec<(String, f64)> {
    let [lo, hi] = BUS_VOLTAGE_BAND;
    op.buses.iter().filter(|b| !(b.v >= lo && b.v <= hi)).map(|b| (b.name.clone(), b.v)).collect()
}
