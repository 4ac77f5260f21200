//! The one trait every state equation implements (its own file, so that the
//! model's parts can use it without depending on the module that gathers
//! them).

use super::scalar::Scalar;

/// A set of autonomous ODEs `dx/dt = f(x)`, written once, generic over the
/// number type so that plain evaluation and the complex-step Jacobian share
/// the same code.
pub trait Dynamics {
    /// Number of states.
    fn dim(&self) -> usize;
    /// Writes `f(x)` into `dx` (both of length `dim()`).
    fn rhs<T: Scalar>(&self, x: &[T], dx: &mut [T]);
}
