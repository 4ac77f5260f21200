//! The interface every SimplusGT apparatus implements ([`Apparatus`]) and
//! the frame rotation they share; the conventions are in the module docs
//! of [`super`].

use crate::model::scalar::Scalar;
use num_complex::Complex64;

/// One SimplusGT apparatus kind: its states, its `f` and its equilibrium.
pub trait Apparatus: Sized {
    /// Its parameters, pu on the system base, under SimplusGT's names.
    type Params;

    /// The equilibrium at bus voltage `v` and drawn current `i` (global
    /// frame, pu, load convention) at frequency `w0` (rad/s): fixes the
    /// references the operating point determines (SimplusGT's equilibrium
    /// formulas) and returns the apparatus with its states.
    fn init(p: &Self::Params, w0: f64, v: Complex64, i: Complex64) -> (Self, Vec<f64>);

    /// State names, in state order.
    fn names(&self) -> &'static [&'static str];

    /// Derivatives of the states `x` given the bus voltage `v` (global
    /// frame, pu).
    fn rhs<T: Scalar>(&self, x: &[T], v: [T; 2], dx: &mut [T]);

    /// The current drawn from the bus (global frame, pu, load convention).
    fn current<T: Scalar>(&self, x: &[T]) -> [T; 2];

    /// Index of the angle state `delta` (rad, against the global frame).
    fn angle(&self) -> usize;

    /// Its frame's frequency at `x`, rad/s.
    fn frequency(&self, x: &[f64]) -> f64;

    /// Typical magnitude of each state (pu quantities 1, frequencies `W0`).
    fn scales(&self) -> Vec<f64>;
}

/// `e^{j a} x` for a dq pair.
#[inline]
pub(crate) fn rotate<T: Scalar>(x: [T; 2], a: T) -> [T; 2] {
    let (s, c) = (a.sin(), a.cos());
    [c * x[0] - s * x[1], s * x[0] + c * x[1]]
}

/// Test check shared by every kind: `x` is an equilibrium of `m` at bus
/// voltage `v` (`|f| < 1e-10`) and `m` draws `i` there (to 1e-12).
#[cfg(test)]
pub(crate) fn assert_rests_drawing<A: Apparatus>(m: &A, x: &[f64], v: Complex64, i: Complex64) {
    let mut dx = vec![0.0; x.len()];
    m.rhs(x, [v.re, v.im], &mut dx);
    let worst = dx.iter().fold(0.0f64, |a, d| a.max(d.abs()));
    assert!(worst < 1e-10, "residual {worst} at v {v}, i {i}");
    let ig = m.current(x);
    assert!((ig[0] - i.re).abs() < 1e-12 && (ig[1] - i.im).abs() < 1e-12, "draws {ig:?}, not {i}");
}
