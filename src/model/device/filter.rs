//! The LC filter part: inverter-side inductor current `i_l` and capacitor
//! (PCC) voltage `v_c`, in the controller frame. Its states are the
//! device's first four and the signals every other part reads first.

use super::signals::{Alloc, Signals, Steady};
use crate::model::params::{Base, Params};
use crate::model::plant::filter_rhs;
use crate::model::scalar::Scalar;

/// The filter's states `i_ld, i_lq` (A) and `v_cd, v_cq` (V).
#[derive(Clone, Debug, PartialEq)]
pub struct LcFilter {
    /// First of `i_ld, i_lq`.
    pub il: usize,
    /// First of `v_cd, v_cq`.
    pub vc: usize,
}

impl LcFilter {
    pub(super) fn new(a: &mut Alloc) -> LcFilter {
        LcFilter { il: a.pair("i_ld", "i_lq"), vc: a.pair("v_cd", "v_cq") }
    }

    pub(super) fn scales(&self, b: &Base, s: &mut [f64]) {
        s[self.il..self.il + 2].fill(b.idq);
        s[self.vc..self.vc + 2].fill(b.vdq);
    }

    /// Publishes `i_l` and `v_c` (controller frame) to the signals.
    #[inline]
    pub(super) fn outputs<T: Scalar>(&self, x: &[T], s: &mut Signals<T>) {
        s.il = [x[self.il], x[self.il + 1]];
        s.vc = [x[self.vc], x[self.vc + 1]];
    }

    /// The filter equations in the frame rotating at `w`, driven by the
    /// inverter voltage `v_i` and the current sent out `i_g`.
    #[inline]
    pub(super) fn rhs<T: Scalar>(&self, p: &Params, s: &Signals<T>, dx: &mut [T]) {
        let df = filter_rhs(&p.filter, s.il, s.vc, s.vi, s.ig, s.w);
        dx[self.il..self.il + 2].copy_from_slice(&df[..2]);
        dx[self.vc..self.vc + 2].copy_from_slice(&df[2..]);
    }

    pub(super) fn init(&self, st: &Steady, x: &mut [f64]) {
        x[self.il] = st.il.re;
        x[self.il + 1] = st.il.im;
        x[self.vc] = st.vc.re;
        x[self.vc + 1] = st.vc.im;
    }
}
