//! What happens at the step of a run (one type for the single device and
//! networks), and the single device's system after it. A network's system
//! after its step is [`super::network::post_disturbance_network`].

// `!(x > 0.0)` is meant: it rejects NaN as well as the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::error::SimError;
use crate::model::network::path::network_path;
use crate::model::operating_point::{solve, OperatingPoint};
use crate::model::params::Params;
use crate::model::scenario::OpSpec;
use crate::model::system::InverterSystem;
use serde::Serialize;

/// The path of the single device's grid impedance in its one-device
/// network: its grid step is a step of this path.
pub const GRID_STEP_PATH: &str = "lines.line.Zg";

/// What happens at `t_step`, to a single device or a network.
///
/// A parameter step keeps the references frozen (MODEL.md section 8), but
/// for a step of a device's `op` (a network) and the reference steps of
/// the single device, which re-dispatch: the setpoints become those of the
/// operating point the solver finds for the changed request on the same
/// line (so each mode's controller is told consistently where to go, and
/// the run ends at that operating point if it is stable). Which references
/// actually move depends on what the mode uses:
///
/// | mode | references used |
/// |---|---|
/// | GFM (droop + V + V) | `Pset` (droop), `Vd` (and `Qset` with Q-V droop) |
/// | GFL (PLL + I + I) | `Id`, `Iq` |
/// | HYB_DROOP (droop + V + I) | `Pset`, `Vd`, `Iq` (and `Qset`) |
/// | HYB_PLL (PLL + V + I) | `Vd`, `Iq` (and `Id0` with `rv`, `Pset` with `kqp`) |
///
/// The single device takes `None`, the grid step (`Param` of
/// [`GRID_STEP_PATH`]) and the reference steps; a network takes `None`,
/// `Param` of any path and `Trip`. Any other pairing is
/// [`SimError::NotApplicable`].
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind")]
pub enum Disturbance {
    /// Nothing happens (the run must stay at its equilibrium).
    None,
    /// A parameter path moved to `to` (in the path's unit). The single
    /// device's grid impedance step (`Lg` switched to `to` pu, `Rg`
    /// unchanged, `i_g` continuous) is the step of [`GRID_STEP_PATH`].
    Param {
        /// A parameter path (`lines.L1.Zg`, `devices.gfm.S`, ...).
        path: String,
        /// The value after the step.
        to: f64,
    },
    /// A line switched out: its current drops to zero and stays there.
    Trip {
        /// The line's name.
        line: String,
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

impl Disturbance {
    /// The single device's grid step to `zg_to` pu: the step of
    /// [`GRID_STEP_PATH`] of its one-device network.
    pub fn grid_step(zg_to: f64) -> Disturbance {
        Disturbance::Param { path: GRID_STEP_PATH.into(), to: zg_to }
    }

    /// The Zg after the step (pu), if this is a grid step (a step of
    /// [`GRID_STEP_PATH`], under any spelling of the path such as `Zg`).
    pub fn grid_step_to(&self) -> Option<f64> {
        match self {
            Disturbance::Param { path, to } if network_path(path) == GRID_STEP_PATH => Some(*to),
            _ => None,
        }
    }

    /// The variant's name, as `kind` in JSON.
    pub fn kind(&self) -> &'static str {
        match self {
            Disturbance::None => "None",
            Disturbance::Param { .. } => "Param",
            Disturbance::Trip { .. } => "Trip",
            Disturbance::PowerStep { .. } => "PowerStep",
            Disturbance::ReactiveStep { .. } => "ReactiveStep",
            Disturbance::VoltageStep { .. } => "VoltageStep",
        }
    }
}

/// The single device's system after `d`, given the one before and its
/// operating point.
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
    if let Some(zg_to) = d.grid_step_to() {
        if !(zg_to > 0.0 && zg_to <= 100.0) {
            return Err(SimError::BadOption { name: "step.Zg_to", value: zg_to, expected: "in (0, 100] pu" });
        }
        let mut out = sys.clone();
        out.params.line.lg = params.base.lg_from_zg(zg_to);
        return Ok(out);
    }
    match d {
        Disturbance::None => Ok(sys.clone()),
        Disturbance::Param { .. } | Disturbance::Trip { .. } => {
            Err(SimError::NotApplicable { disturbance: d.kind(), system: "the single device" })
        }
        Disturbance::PowerStep { dp_pu } => {
            finite("dp_pu", *dp_pu)?;
            redispatch(match params.op {
                OpSpec::PQ { q, .. } => OpSpec::PQ { p: p0 + dp_pu, q },
                OpSpec::PV { v, .. } => OpSpec::PV { p: p0 + dp_pu, v },
            })
        }
        Disturbance::ReactiveStep { dq_pu } => {
            finite("dq_pu", *dq_pu)?;
            redispatch(OpSpec::PQ { p: p0, q: op.q + dq_pu })
        }
        Disturbance::VoltageStep { dv_pu } => {
            finite("dv_pu", *dv_pu)?;
            redispatch(OpSpec::PV { p: p0, v: op.v_pcc + dv_pu })
        }
    }
}
