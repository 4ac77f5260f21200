//! The run types shared by the single device and networks: the settings of a
//! run, what a system must say to be run, and a finished run.

use super::disturbance::Disturbance;
use super::divergence::{Divergence, DivergenceReason, Limits};
use super::error::SimError;
use crate::analysis::error::AnalysisError;
use crate::analysis::integrator::Stats;
use crate::model::error::ModelError;
use crate::model::scenario::Scenario;
use crate::model::small_signal::SmallSignalSystem;
use crate::model::system::InverterSystem;
use num_complex::Complex64;
use serde::Serialize;

/// Settings of one run, of a single device or of a network.
#[derive(Clone, Debug, PartialEq, Serialize)]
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
    /// The scenario's grid step (`step.t`, `step.Zg_to`: the step of
    /// `lines.line.Zg`, as in its one-device network) and run length
    /// (`sim.T`), default output grid and tolerance.
    pub fn from_scenario(sc: &Scenario) -> SimOptions {
        SimOptions {
            t_end: sc.sim.t,
            t_step: sc.step.t,
            disturbance: Disturbance::grid_step(sc.step.zg_to),
            dt_out: DEFAULT_DT_OUT,
            tol: DEFAULT_TOL,
            limits: Limits::default(),
        }
    }
}

/// A system that can be run in the time domain: what one output sample of
/// it holds, and what [`super::analyse`] reads of a finished run. The
/// single device records its full state reading ([`super::Sample`]); a network
/// each device's P, Q, |v| and frequency
/// ([`super::network::DeviceSamples`]).
pub trait Simulated: SmallSignalSystem {
    /// One output sample.
    type Sample: Clone + std::fmt::Debug + PartialEq + Serialize;

    /// The time of a sample, s.
    fn sample_time(s: &Self::Sample) -> f64;

    /// Device `k`'s active power in a sample, pu of its rating.
    fn sample_p(s: &Self::Sample, k: usize) -> f64;

    /// Device `k`'s active power at an operating point, pu of its rating.
    fn steady_p(op: &Self::OperatingPoint, k: usize) -> f64;

    /// An equilibrium of this system near `guess` with every reference
    /// frozen (damped Newton), and its reading.
    fn equilibrium_near(&self, guess: &[f64]) -> Result<(Vec<f64>, Self::OperatingPoint), ModelError>;

    /// The eigenvalues of this system linearised at `x`, over the states
    /// that evolve, 1/s.
    fn eigenvalues_at(&self, x: &[f64]) -> Result<Vec<Complex64>, AnalysisError>;

    /// The output sample of state `x` at time `t`.
    fn sample(&self, t: f64, x: &[f64]) -> Self::Sample;

    /// Each device's controller angle `delta` in `x`, rad (at the start: the
    /// reference of the pole-slip limit).
    fn angles(&self, x: &[f64]) -> Vec<f64>;

    /// The first device (in device order) beyond a limit in state `x`, and
    /// why; no device (`None`) for a non-finite state, which is the whole
    /// state's. `delta0`: [`Simulated::angles`] at the start.
    fn beyond_limits(&self, x: &[f64], delta0: &[f64], lim: &Limits) -> Option<(Option<String>, DivergenceReason)>;

    /// The state as this (post-disturbance) system starts from it at the
    /// switch: unchanged, but for a tripped line's current, which drops to
    /// zero.
    fn switch_state(&self, _y: &mut [f64]) {}
}

/// What a run starts from: the parameters of a system ([`Params`] for the
/// single device, [`NetworkSpec`] for a network), which build it at its
/// operating point and after a disturbance.
///
/// [`Params`]: crate::model::Params
/// [`NetworkSpec`]: crate::model::network::NetworkSpec
pub trait SimInput {
    /// The system these parameters build.
    type System: Simulated;

    /// The system at its operating point and the system after `d`, or why
    /// there is none (no operating point, a bad or inapplicable
    /// disturbance).
    fn start(&self, d: &Disturbance) -> Result<Start<Self::System>, SimError>;
}

/// Where a run starts: the system before the disturbance at its operating
/// point, and the system after it.
#[derive(Clone, Debug)]
pub struct Start<S: Simulated> {
    /// The system before the disturbance.
    pub pre: S,
    /// Its equilibrium state.
    pub x0: Vec<f64>,
    /// Its operating point.
    pub before: S::OperatingPoint,
    /// The system after the disturbance.
    pub post: S,
}

/// A finished run of a single device (the default) or a network.
#[derive(Clone, Debug)]
pub struct SimRun<S: Simulated = InverterSystem> {
    /// Device names (the single device: its one-device network's name).
    pub devices: Vec<String>,
    /// Samples `k dt_out`, `k = 0, 1, ...` up to `t_end` or the divergence.
    pub samples: Vec<S::Sample>,
    /// `Some` if the run stopped early.
    pub diverged: Option<Divergence>,
    /// The operating point the run starts from.
    pub before: S::OperatingPoint,
    /// The system before the disturbance.
    pub pre_system: S,
    /// The system after it (new line or new setpoints).
    pub post_system: S,
    /// Initial state (an equilibrium of `pre_system`).
    pub x0: Vec<f64>,
    /// State at the last accepted step.
    pub x_end: Vec<f64>,
    /// Time of the last accepted step, s.
    pub t_last: f64,
    /// Integrator work over both phases.
    pub stats: Stats,
}

pub(crate) fn check_options(o: &SimOptions) -> Result<(), SimError> {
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
