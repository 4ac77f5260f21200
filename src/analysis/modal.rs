//! Small-signal analysis of the closed loop at its operating point:
//! the state matrix, eigenvalues, right and left eigenvectors and
//! participation factors.

use super::eigen::eigenvalues;
use super::error::AnalysisError;
use super::linearise::jacobian;
use crate::model::error::ModelError;
use crate::model::operating_point::{solve, OperatingPoint};
use crate::model::params::Params;
use crate::model::system::InverterSystem;
use nalgebra::DMatrix;
use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::PI;

/// One eigenvalue with its reading.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModeInfo {
    /// `[re, im]`, 1/s.
    pub eigenvalue: [f64; 2],
    /// Damped frequency `|Im lambda| / 2 pi`, Hz (dq frame).
    pub freq_hz: f64,
    /// Natural frequency `|lambda| / 2 pi`, Hz.
    pub natural_hz: f64,
    /// Damping ratio `-Re lambda / |lambda|` (1 for lambda = 0).
    pub damping: f64,
    /// `(state, factor)`, factors summing to 1, largest first.
    pub participation: Vec<(String, f64)>,
}

/// A linearised closed loop.
#[derive(Clone, Debug)]
pub struct Linearisation {
    pub system: InverterSystem,
    pub x0: Vec<f64>,
    pub op: OperatingPoint,
    /// State matrix in per-unit states: `D^-1 A D`, D the state scales. Same
    /// eigenvalues as the SI matrix, far better conditioned.
    pub a_pu: DMatrix<f64>,
}

/// Solves the operating point and linearises there.
pub fn linearise(params: &Params) -> Result<Linearisation, ModelError> {
    let (system, x0, op) = solve(params)?;
    let a = jacobian(&system, &x0);
    let scales = system.layout.scales(&system.params);
    Ok(Linearisation { a_pu: scale_to_pu(&a, &scales), system, x0, op })
}

/// `D^-1 A D` for `D = diag(scales)`.
pub fn scale_to_pu(a: &DMatrix<f64>, scales: &[f64]) -> DMatrix<f64> {
    let n = a.nrows();
    DMatrix::from_fn(n, n, |i, j| a[(i, j)] * scales[j] / scales[i])
}

/// Eigenvalues of the closed loop at `params` (1/s).
pub fn closed_loop_eigenvalues(params: &Params) -> Result<Vec<Complex64>, AnalysisError> {
    let lin = linearise(params)?;
    Ok(eigenvalues(&lin.a_pu)?)
}

/// Damped frequency (Hz), natural frequency (Hz) and damping ratio.
pub fn mode_reading(l: Complex64) -> (f64, f64, f64) {
    let mag = l.norm();
    let damping = if mag > 0.0 { -l.re / mag } else { 1.0 };
    (l.im.abs() / (2.0 * PI), mag / (2.0 * PI), damping)
}

/// Eigenvector of `m` (already `A - lambda I`, or its transpose) by two steps
/// of inverse iteration with a complex LU. The shift is nudged off the exact
/// eigenvalue so the factorisation is not exactly singular.
fn inverse_iteration(m: &DMatrix<Complex64>) -> Vec<Complex64> {
    let n = m.nrows();
    let lu = m.clone().lu();
    let mut v = nalgebra::DVector::from_fn(n, |i, _| Complex64::new(1.0 + 0.1 * i as f64, 0.05 * i as f64));
    for _ in 0..3 {
        if let Some(w) = lu.solve(&v) {
            let norm = w.norm();
            if norm.is_finite() && norm > 0.0 {
                v = w / Complex64::new(norm, 0.0);
            }
        }
    }
    v.iter().copied().collect()
}

/// Participation factors of eigenvalue `lambda` of `a`: `|l_k r_k|`
/// normalised to sum 1, with `r`, `l` right and left eigenvectors.
pub fn participation(a: &DMatrix<f64>, lambda: Complex64) -> Vec<f64> {
    let n = a.nrows();
    let eps = Complex64::new(1e-10 * (1.0 + lambda.norm()), 1e-10 * (1.0 + lambda.norm()));
    let shift = lambda + eps;
    let m = DMatrix::from_fn(n, n, |i, j| {
        Complex64::new(a[(i, j)], 0.0) - if i == j { shift } else { Complex64::new(0.0, 0.0) }
    });
    let r = inverse_iteration(&m);
    let l = inverse_iteration(&m.transpose());
    let p: Vec<f64> = r.iter().zip(&l).map(|(rk, lk)| (rk * lk).norm()).collect();
    let sum: f64 = p.iter().sum();
    if sum > 0.0 && sum.is_finite() {
        p.iter().map(|v| v / sum).collect()
    } else {
        vec![0.0; n]
    }
}

/// The full modal reading: one entry per eigenvalue with `Im >= 0` (a
/// conjugate pair appears once), rightmost first.
pub fn modes(lin: &Linearisation, eigs: &[Complex64]) -> Vec<ModeInfo> {
    let mut picked: Vec<Complex64> = eigs.iter().copied().filter(|l| l.im >= 0.0).collect();
    picked.sort_by(|a, b| b.re.total_cmp(&a.re));
    picked
        .into_iter()
        .map(|l| {
            let (freq_hz, natural_hz, damping) = mode_reading(l);
            let pf = participation(&lin.a_pu, l);
            let mut named: Vec<(String, f64)> = lin.system.layout.names.iter().map(|s| s.to_string()).zip(pf).collect();
            named.sort_by(|a, b| b.1.total_cmp(&a.1));
            ModeInfo { eigenvalue: [l.re, l.im], freq_hz, natural_hz, damping, participation: named }
        })
        .collect()
}

/// The rightmost eigenvalue (largest real part; the one with `Im >= 0` of a
/// pair).
pub fn rightmost(eigs: &[Complex64]) -> Option<Complex64> {
    eigs.iter().copied().max_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)))
}
