//! The number type the state equation is written in.
//!
//! `f(x)` is generic over [`Scalar`] so that one copy of the dynamics serves
//! both plain evaluation (`f64`) and the complex-step derivative
//! (`Complex64`): `df/dx_j = Im f(x + i h e_j) / h`, exact to rounding for any
//! analytic `f`, with no subtractive cancellation.

use num_complex::Complex64;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// Arithmetic needed by the model equations. Only analytic operations are
/// allowed (no `abs`, no comparisons), so the complex step stays exact.
pub trait Scalar:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
{
    /// A constant.
    fn cst(x: f64) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
    /// The real part (the value itself for `f64`).
    fn re(self) -> f64;
}

impl Scalar for f64 {
    #[inline]
    fn cst(x: f64) -> Self {
        x
    }
    #[inline]
    fn sin(self) -> Self {
        f64::sin(self)
    }
    #[inline]
    fn cos(self) -> Self {
        f64::cos(self)
    }
    #[inline]
    fn re(self) -> f64 {
        self
    }
}

impl Scalar for Complex64 {
    #[inline]
    fn cst(x: f64) -> Self {
        Complex64::new(x, 0.0)
    }
    #[inline]
    fn sin(self) -> Self {
        Complex64::sin(self)
    }
    #[inline]
    fn cos(self) -> Self {
        Complex64::cos(self)
    }
    #[inline]
    fn re(self) -> f64 {
        self.re
    }
}
