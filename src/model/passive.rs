//! The passive network alone: LC filter plus line to the infinite bus, with
//! the inverter terminal and the infinite bus shorted (both are ideal
//! voltage sources, so they vanish from the small-signal network).
//!
//! Everything sits in the grid frame rotating at `w0`, so the eigenvalues are
//! the natural-frame poles of the RLC network shifted by `-j w0` together with
//! their conjugates. This is the plant that every control mode contains.

use super::plant::{filter_rhs, line_rhs, Filter, GridLine};
use super::scalar::Scalar;
use super::Dynamics;

/// The passive network in the dq frame. States `[i_ld, i_lq, v_cd, v_cq,
/// i_gD, i_gQ]` (A, V, A).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PassiveNetwork {
    pub filter: Filter,
    pub line: GridLine,
    /// Frame speed, rad/s.
    pub w0: f64,
}

impl Dynamics for PassiveNetwork {
    fn dim(&self) -> usize {
        6
    }

    fn rhs<T: Scalar>(&self, x: &[T], dx: &mut [T]) {
        let zero = T::cst(0.0);
        let il = [x[0], x[1]];
        let vc = [x[2], x[3]];
        let ig = [x[4], x[5]];
        let dfil = filter_rhs(&self.filter, il, vc, [zero, zero], ig, T::cst(self.w0));
        let dline = line_rhs(&self.line, self.w0, 0.0, vc, ig);
        dx[..4].copy_from_slice(&dfil);
        dx[4..6].copy_from_slice(&dline);
    }
}

/// Names of the passive network's states, in order.
pub const PASSIVE_STATES: [&str; 6] = ["i_ld", "i_lq", "v_cd", "v_cq", "i_gD", "i_gQ"];
