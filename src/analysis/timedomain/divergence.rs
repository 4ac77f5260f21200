//! When a run counts as diverged, and how it says why.

use serde::Serialize;
use std::f64::consts::PI;
use std::fmt;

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

/// When, where and why a run diverged (a single device's run is a
/// one-device run: its device is named as in its one-device network).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Divergence {
    /// s.
    pub t: f64,
    /// The device whose limit tripped (`None`: the whole state, e.g. the
    /// integrator's step collapsed or a state became non-finite).
    pub device: Option<String>,
    /// Why.
    pub reason: DivergenceReason,
}

impl Divergence {
    /// A divergence of the whole state (no one device to blame).
    pub fn new(t: f64, reason: DivergenceReason) -> Divergence {
        Divergence { t, device: None, reason }
    }
}

impl fmt::Display for Divergence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.device {
            Some(d) => write!(f, "{d} at t = {:.4} s: {}", self.t, self.reason),
            None => write!(f, "t = {:.4} s: {}", self.t, self.reason),
        }
    }
}
