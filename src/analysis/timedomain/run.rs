//! The run types shared by the single device and networks: the settings of a
//! run, what a system must say to be run, and a finished run.

use super::disturbance::Disturbance;
use super::divergence::{Divergence, Limits};
use super::error::SimError;
use super::sample::Sample;
use crate::analysis::integrator::Stats;
use crate::model::scenario::Scenario;
use crate::model::small_signal::SmallSignalSystem;
use crate::model::system::InverterSystem;
use serde::Serialize;

/// Settings of one run, of a single device (the default: its disturbances
/// are [`Disturbance`]) or of a network (`SimOptions<NetDisturbance>`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SimOptions<D = Disturbance> {
    /// Run length, s.
    pub t_end: f64,
    /// Time of the disturbance, s (at or beyond `t_end`: none happens).
    pub t_step: f64,
    /// What happens at `t_step`.
    pub disturbance: D,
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

/// A system that can be run in the time domain: what one output sample of
/// it holds. The single device records its full state reading
/// ([`Sample`]); a network each device's P, Q, |v| and frequency
/// ([`network::DeviceSamples`]).
pub trait Simulated: SmallSignalSystem {
    /// One output sample.
    type Sample: Clone + std::fmt::Debug + PartialEq + Serialize;
}

impl Simulated for InverterSystem {
    type Sample = Sample;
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

pub(crate) fn check_options<D>(o: &SimOptions<D>) -> Result<(), SimError> {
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
