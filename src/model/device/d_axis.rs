//! The d-axis outer loop: a voltage PI on `v_cd` producing the d current
//! reference (integrator `gv_d`), or the frozen current reference alone;
//! with its reference laws, the Q-V droop through the filtered reactive
//! power `qf` and the virtual resistance `rv`.

use super::signals::{Alloc, Setpoints, Signals};
use crate::model::mode::AxisLoop;
use crate::model::params::{Base, Params};
use crate::model::scalar::Scalar;

/// The d axis's outer loop and its states.
#[derive(Clone, Debug, PartialEq)]
pub struct DAxis {
    /// The voltage PI's integrator `gv_d` (A), if the axis is voltage
    /// controlled.
    pub gv: Option<usize>,
    /// The Q-V droop's filtered reactive power `qf` (var in dq units,
    /// `kp` included), if `nq > 0`. It is filtered whatever the loop, so
    /// that the state set depends on the gain alone.
    pub qf: Option<usize>,
}

impl DAxis {
    /// Allocates the voltage PI's integrator (the outer-loop slot).
    pub(super) fn integrator(p: &Params, a: &mut Alloc) -> Option<usize> {
        (p.mode.d_loop == AxisLoop::Voltage).then(|| a.one("gv_d"))
    }

    /// Allocates the Q-V droop filter (the power-filter slot).
    pub(super) fn droop_filter(p: &Params, a: &mut Alloc) -> Option<usize> {
        (p.gains.nq > 0.0).then(|| a.one("qf"))
    }

    pub(super) fn scales(&self, b: &Base, s: &mut [f64]) {
        if let Some(k) = self.gv {
            s[k] = b.idq;
        }
        if let Some(k) = self.qf {
            s[k] = b.sbase / b.kp;
        }
    }

    /// Reads `v_c`, `i_l` and `q_m`; writes the d current reference and its
    /// own derivatives.
    #[inline]
    pub(super) fn rhs<T: Scalar>(&self, p: &Params, sp: &Setpoints, x: &[T], s: &mut Signals<T>, dx: &mut [T]) {
        let g = &p.gains;
        s.il_ref[0] = match self.gv {
            Some(k) => {
                let mut vd_ref = T::cst(sp.vd);
                if let Some(qf) = self.qf {
                    vd_ref = vd_ref + (T::cst(sp.qset) - x[qf]) * g.nq;
                }
                if g.rv != 0.0 {
                    vd_ref = vd_ref - (s.il[0] - sp.id0) * g.rv;
                }
                dx[k] = (vd_ref - s.vc[0]) * g.kiv;
                (vd_ref - s.vc[0]) * g.kpv + x[k]
            }
            None => T::cst(sp.id),
        };
        if let Some(k) = self.qf {
            dx[k] = (s.q_m - x[k]) * g.wf;
        }
    }

    /// The integrator holds the steady d current (zero voltage error); the
    /// filter holds the reactive power setpoint.
    pub(super) fn init(&self, sp: &Setpoints, x: &mut [f64]) {
        if let Some(k) = self.gv {
            x[k] = sp.id;
        }
        if let Some(k) = self.qf {
            x[k] = sp.qset;
        }
    }
}
