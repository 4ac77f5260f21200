//! The synchronisation part: where the controller frame's frequency `w`
//! comes from (P-omega droop with its power filter, or a PLL on `v_cq`
//! with an optional output filter `tau_pll`), and the frame's angle
//! `delta` against the grid frame, which turns the current sent out into
//! the controller frame.

use super::signals::{Alloc, Setpoints, Signals, Steady};
use crate::model::mode::SyncKind;
use crate::model::params::{Base, Params};
use crate::model::scalar::Scalar;

/// The frequency source and its states (rad/s).
#[derive(Clone, Debug, PartialEq)]
pub enum Frequency {
    /// Droop: the frequency `w` itself, through the power filter.
    Droop { w: usize },
    /// PLL: the PI's integrator `w_i`, and the output filter's `w_pll` if
    /// `tau_pll > 0`.
    Pll { w_i: usize, w_pll: Option<usize> },
}

/// The synchronisation part.
#[derive(Clone, Debug, PartialEq)]
pub struct Synchronisation {
    pub frequency: Frequency,
    /// The frame angle `delta` (rad).
    pub delta: usize,
}

impl Synchronisation {
    /// Allocates the frequency states (the synchronisation slot).
    pub(super) fn frequency(p: &Params, a: &mut Alloc) -> Frequency {
        match p.mode.sync {
            SyncKind::Droop => Frequency::Droop { w: a.one("w") },
            SyncKind::Pll => {
                let w_i = a.one("w_i");
                Frequency::Pll { w_i, w_pll: (p.gains.tau_pll > 0.0).then(|| a.one("w_pll")) }
            }
        }
    }

    /// Allocates the angle (the last slot of the device).
    pub(super) fn angle(a: &mut Alloc) -> usize {
        a.one("delta")
    }

    /// The first frequency state (`w` or `w_i`).
    pub fn frequency_state(&self) -> usize {
        match self.frequency {
            Frequency::Droop { w } => w,
            Frequency::Pll { w_i, .. } => w_i,
        }
    }

    /// The PLL output filter's state, if any.
    pub fn w_pll(&self) -> Option<usize> {
        match self.frequency {
            Frequency::Droop { .. } => None,
            Frequency::Pll { w_pll, .. } => w_pll,
        }
    }

    pub(super) fn scales(&self, b: &Base, s: &mut [f64]) {
        s[self.frequency_state()] = b.w0;
        if let Some(k) = self.w_pll() {
            s[k] = b.w0;
        }
        s[self.delta] = 1.0;
    }

    /// Publishes the current sent out in the controller frame and the
    /// frame's frequency `w` (reads `v_c` for the unfiltered PLL).
    #[inline]
    pub(super) fn outputs<T: Scalar>(&self, p: &Params, x: &[T], ig: [T; 2], s: &mut Signals<T>) {
        let delta = x[self.delta];
        let (sn, c) = (delta.sin(), delta.cos());
        s.ig = [c * ig[0] + sn * ig[1], c * ig[1] - sn * ig[0]];
        s.w = match self.frequency {
            Frequency::Droop { w } => x[w],
            Frequency::Pll { w_pll: Some(k), .. } => x[k],
            Frequency::Pll { w_i, w_pll: None } => s.vc[1] * p.gains.kp_pll + x[w_i] + p.base.w0,
        };
    }

    /// Reads `p_m` (droop) or `v_cq` (PLL) and `w`; writes its own
    /// derivatives.
    #[inline]
    pub(super) fn rhs<T: Scalar>(&self, p: &Params, sp: &Setpoints, x: &[T], s: &Signals<T>, dx: &mut [T]) {
        let g = &p.gains;
        let w0 = p.base.w0;
        match self.frequency {
            Frequency::Droop { w } => {
                dx[w] = ((-s.p_m + sp.pset) * g.mp + w0 - x[w]) * g.wf;
            }
            Frequency::Pll { w_i, w_pll } => {
                dx[w_i] = s.vc[1] * g.ki_pll;
                if let Some(k) = w_pll {
                    dx[k] = (s.vc[1] * g.kp_pll + x[w_i] + w0 - x[k]) / g.tau_pll;
                }
            }
        }
        dx[self.delta] = s.w - w0;
    }

    /// Frame on the PCC voltage at the nominal frequency: the droop's `w`
    /// and the PLL filter's at `w0`, the PLL integrator at zero (it holds
    /// the deviation).
    pub(super) fn init(&self, p: &Params, st: &Steady, x: &mut [f64]) {
        let w0 = p.base.w0;
        match self.frequency {
            Frequency::Droop { w } => x[w] = w0,
            Frequency::Pll { w_i, w_pll } => {
                x[w_i] = 0.0;
                if let Some(k) = w_pll {
                    x[k] = w0;
                }
            }
        }
        x[self.delta] = st.delta;
    }
}
