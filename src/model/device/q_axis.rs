//! The q-axis outer loop: a voltage PI holding `v_cq` at zero (integrator
//! `gv_q`), or the frozen current reference, optionally with the HYB_PLL
//! power feedback through the filtered active power `pf`
//! (`i_q* = iq0 + kqp (pf - P0)`).

use super::signals::{Alloc, Setpoints, Signals};
use crate::model::mode::AxisLoop;
use crate::model::params::{Base, Params};
use crate::model::scalar::Scalar;

/// The q axis's outer loop and its states.
#[derive(Clone, Debug, PartialEq)]
pub struct QAxis {
    /// The voltage PI's integrator `gv_q` (A), if the axis is voltage
    /// controlled.
    pub gv: Option<usize>,
    /// The power feedback's filtered active power `pf` (W in dq units,
    /// `kp` included), if `kqp != 0`. It feeds the reference of a current
    /// controlled axis only, and is filtered whatever the loop, so that the
    /// state set depends on the gain alone.
    pub pf: Option<usize>,
}

impl QAxis {
    /// Allocates the voltage PI's integrator (the outer-loop slot).
    pub(super) fn integrator(p: &Params, a: &mut Alloc) -> Option<usize> {
        (p.mode.q_loop == AxisLoop::Voltage).then(|| a.one("gv_q"))
    }

    /// Allocates the power-feedback filter (the power-filter slot).
    pub(super) fn power_filter(p: &Params, a: &mut Alloc) -> Option<usize> {
        (p.gains.kqp != 0.0).then(|| a.one("pf"))
    }

    pub(super) fn scales(&self, b: &Base, s: &mut [f64]) {
        if let Some(k) = self.gv {
            s[k] = b.idq;
        }
        if let Some(k) = self.pf {
            s[k] = b.sbase / b.kp;
        }
    }

    /// Reads `v_c` and `p_m`; writes the q current reference and its own
    /// derivatives.
    #[inline]
    pub(super) fn rhs<T: Scalar>(&self, p: &Params, sp: &Setpoints, x: &[T], s: &mut Signals<T>, dx: &mut [T]) {
        let g = &p.gains;
        s.il_ref[1] = match (self.gv, self.pf) {
            (Some(k), _) => {
                dx[k] = (-s.vc[1]) * g.kiv;
                (-s.vc[1]) * g.kpv + x[k]
            }
            (None, Some(k)) => (x[k] - sp.pset) * g.kqp + sp.iq,
            (None, None) => T::cst(sp.iq),
        };
        if let Some(k) = self.pf {
            dx[k] = (s.p_m - x[k]) * g.wpf;
        }
    }

    /// The integrator holds the steady q current; the filter holds the
    /// active power setpoint.
    pub(super) fn init(&self, sp: &Setpoints, x: &mut [f64]) {
        if let Some(k) = self.gv {
            x[k] = sp.iq;
        }
        if let Some(k) = self.pf {
            x[k] = sp.pset;
        }
    }
}
