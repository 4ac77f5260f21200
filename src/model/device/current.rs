//! The current-loop part: the current PIs of both axes (integrators
//! `gi_d, gi_q`), with voltage feed-forward `vff` and decoupling `dec`,
//! producing the modulation reference `v*` from the current references.

use super::signals::{Alloc, Signals, Steady};
use crate::model::params::{Base, Params};
use crate::model::scalar::Scalar;

/// The current PIs; states `gi_d, gi_q` (V).
#[derive(Clone, Debug, PartialEq)]
pub struct CurrentLoop {
    /// First of `gi_d, gi_q`.
    pub gi: usize,
}

impl CurrentLoop {
    pub(super) fn new(a: &mut Alloc) -> CurrentLoop {
        CurrentLoop { gi: a.pair("gi_d", "gi_q") }
    }

    pub(super) fn scales(&self, b: &Base, s: &mut [f64]) {
        s[self.gi..self.gi + 2].fill(b.vdq);
    }

    /// Reads the current references, `i_l`, `v_c` and `w`; writes `v*` and
    /// the integrators' derivatives.
    #[inline]
    pub(super) fn rhs<T: Scalar>(&self, p: &Params, x: &[T], s: &mut Signals<T>, dx: &mut [T]) {
        let g = &p.gains;
        let (il, vc, w) = (s.il, s.vc, s.w);
        let e_i = [s.il_ref[0] - il[0], s.il_ref[1] - il[1]];
        s.v_star = [
            e_i[0] * g.kpi + x[self.gi] + vc[0] * g.vff - w * il[1] * (g.dec * p.filter.lf),
            e_i[1] * g.kpi + x[self.gi + 1] + vc[1] * g.vff + w * il[0] * (g.dec * p.filter.lf),
        ];
        dx[self.gi] = e_i[0] * g.kii;
        dx[self.gi + 1] = e_i[1] * g.kii;
    }

    /// `v* = v_i` at equilibrium: the integrators hold what the P terms
    /// (zero error), the feed-forward and the decoupling do not.
    pub(super) fn init(&self, p: &Params, st: &Steady, x: &mut [f64]) {
        let g = &p.gains;
        let (w0, lf) = (p.base.w0, p.filter.lf);
        x[self.gi] = st.vi.re - g.vff * st.vc.re + g.dec * w0 * lf * st.il.im;
        x[self.gi + 1] = st.vi.im - g.vff * st.vc.im - g.dec * w0 * lf * st.il.re;
    }
}
