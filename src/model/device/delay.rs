//! The modulation-delay part: from the current loop's reference `v*` to
//! the inverter voltage `v_i`, per axis (MODEL.md section 4).

use super::signals::{Alloc, Signals, Steady};
use crate::model::params::{Base, DelayKind, Params};
use crate::model::scalar::Scalar;

/// The delay approximation and, unless it is none, its states `u_d, u_q`
/// (V).
#[derive(Clone, Debug, PartialEq)]
pub enum Delay {
    /// `v_i = v*`.
    None,
    /// First-order Pade: `du/dt = (2/Td)(v* - u)`, `v_i = 2u - v*`.
    Pade1 { u: usize },
    /// First-order lag: `du/dt = (v* - u)/Td`, `v_i = u`.
    Lag1 { u: usize },
}

impl Delay {
    pub(super) fn new(p: &Params, a: &mut Alloc) -> Delay {
        match p.delay {
            DelayKind::None => Delay::None,
            DelayKind::Pade1 => Delay::Pade1 { u: a.pair("u_d", "u_q") },
            DelayKind::Lag1 => Delay::Lag1 { u: a.pair("u_d", "u_q") },
        }
    }

    /// First of its two states, if it has any.
    pub fn state(&self) -> Option<usize> {
        match *self {
            Delay::None => None,
            Delay::Pade1 { u } | Delay::Lag1 { u } => Some(u),
        }
    }

    pub(super) fn scales(&self, b: &Base, s: &mut [f64]) {
        if let Some(u) = self.state() {
            s[u..u + 2].fill(b.vdq);
        }
    }

    /// Reads `v*`, writes `v_i` and its own derivatives (`Td` read from
    /// the parameters at every call, so a step of `Td` acts).
    #[inline]
    pub(super) fn rhs<T: Scalar>(&self, p: &Params, x: &[T], s: &mut Signals<T>, dx: &mut [T]) {
        let v_star = s.v_star;
        s.vi = match *self {
            Delay::None => v_star,
            Delay::Pade1 { u } => {
                let k = 2.0 / p.td;
                dx[u] = (v_star[0] - x[u]) * k;
                dx[u + 1] = (v_star[1] - x[u + 1]) * k;
                [x[u] * 2.0 - v_star[0], x[u + 1] * 2.0 - v_star[1]]
            }
            Delay::Lag1 { u } => {
                dx[u] = (v_star[0] - x[u]) / p.td;
                dx[u + 1] = (v_star[1] - x[u + 1]) / p.td;
                [x[u], x[u + 1]]
            }
        };
    }

    /// At equilibrium `u = v_i` for both approximations.
    pub(super) fn init(&self, st: &Steady, x: &mut [f64]) {
        if let Some(u) = self.state() {
            x[u] = st.vi.re;
            x[u + 1] = st.vi.im;
        }
    }
}
