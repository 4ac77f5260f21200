//! What happens at the step of a single-device run, and the system after it.

// `!(x > 0.0)` is meant: it rejects NaN as well as the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::error::SimError;
use crate::model::operating_point::{solve, OperatingPoint};
use crate::model::params::Params;
use crate::model::scenario::OpSpec;
use crate::model::system::InverterSystem;
use serde::Serialize;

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
