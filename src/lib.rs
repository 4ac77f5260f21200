//! # hvc: stability of grid-forming, grid-following and hybrid inverters
//!
//! One three-phase inverter with an LC filter (`Lf`, `Rf`, `Cf`) feeds an
//! infinite bus through a line (`Lg`, `Rg`). The controller is assembled from
//! parts: a synchronisation method (P-omega droop or PLL) and, per dq axis,
//! either a voltage loop feeding a current loop or a current loop alone.
//! The four modes of the paper are named combinations of these parts:
//!
//! | mode        | sync  | d axis  | q axis  |
//! |-------------|-------|---------|---------|
//! | `GFM`       | droop | voltage | voltage |
//! | `GFL`       | PLL   | current | current |
//! | `HYB_DROOP` | droop | voltage | current |
//! | `HYB_PLL`   | PLL   | voltage | current |
//!
//! The crate computes, from one nonlinear state equation `f(x)` per mode,
//! the operating point, the exact Jacobian (complex step), eigenvalues with
//! participation factors, Zg/SCR sweeps with tracked branches and the
//! critical grid impedance. Units are SI internally; per unit (pu) is used
//! for Zg, the operating point and, on request, the gains. Conventions follow
//! `MODEL.md` (power-invariant dq transform by default, grid frame aligned
//! with the infinite bus, frequencies of dq-frame quantities in Hz).
//!
//! The `model` and `analysis` modules know nothing of the browser; the `web`
//! module (wasm32 only) is a thin layer over them.

// `!(x <= tol)` is used on purpose throughout: unlike `x > tol` it is also
// true for NaN, so a NaN residual or range is rejected, never accepted.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod analysis;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
pub mod csv;
pub mod model;
pub mod page;
pub mod plot;
#[cfg(not(target_arch = "wasm32"))]
pub mod reproduce;

#[cfg(target_arch = "wasm32")]
pub mod web;
