//! The right and left eigenvectors of a real matrix for one eigenvalue that
//! is already known (from [`super::eigen::eigenvalues`]), by inverse
//! iteration on `A - sigma I` and on its transpose with a complex LU; the
//! shift `sigma` is the eigenvalue nudged by `1e-10 (1 + |lambda|)` so the
//! factorisation is not exactly singular.
//!
//! The left eigenvector is returned as the row `l` with `l A = lambda l`
//! (that is `w^H` for the `w` of `A^H w = conj(lambda) w`), scaled so that
//! `l v = 1`; then `d lambda = l dA v` needs no division and no conjugate.

use super::error::AnalysisError;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// A right eigenvector `v` (`|v| = 1`) and the left row `l` with `l v = 1`.
#[derive(Clone, Debug, PartialEq)]
pub struct EigenPair {
    pub lambda: Complex64,
    pub right: DVector<Complex64>,
    pub left: DVector<Complex64>,
    /// The eigenvalue's condition number `|l| |v| / |l v|` (1 for a normal
    /// matrix; large when the eigenvalue is nearly defective or nearly
    /// coincides with another, and so are its sensitivities).
    pub condition: f64,
    /// `|A v - lambda v| / (|A| |v|)`, the relative residual of `v`.
    pub residual: f64,
}

/// Three inverse-iteration steps on an LU of `m`, from a fixed start.
fn inverse_iteration(m: DMatrix<Complex64>) -> Option<DVector<Complex64>> {
    let n = m.nrows();
    let lu = m.lu();
    let mut v = DVector::from_fn(n, |i, _| Complex64::new(1.0 + 0.1 * i as f64, 0.05 * i as f64));
    for _ in 0..3 {
        let w = lu.solve(&v)?;
        let norm = w.norm();
        if !(norm.is_finite() && norm > 0.0) {
            return None;
        }
        v = w.unscale(norm);
    }
    Some(v)
}

/// Right and left eigenvectors of `a` for its eigenvalue `lambda`.
///
/// Errors (never panics): an empty or non-finite matrix, or an inverse
/// iteration that breaks down, as [`AnalysisError::Failed`].
pub fn eigen_pair(a: &DMatrix<f64>, lambda: Complex64) -> Result<EigenPair, AnalysisError> {
    let n = a.nrows();
    if n == 0 || a.ncols() != n {
        return Err(AnalysisError::NoEigenvalues);
    }
    if a.iter().any(|v| !v.is_finite()) || !(lambda.re.is_finite() && lambda.im.is_finite()) {
        return Err(AnalysisError::Failed("eigenvectors: the matrix or the eigenvalue is not finite".into()));
    }
    let nudge = 1e-10 * (1.0 + lambda.norm());
    let shift = lambda + Complex64::new(nudge, nudge);
    let m = DMatrix::from_fn(n, n, |i, j| Complex64::new(a[(i, j)], 0.0) - if i == j { shift } else { 0.0.into() });
    let fail = || AnalysisError::Failed(format!("eigenvectors of {lambda:.6}: inverse iteration broke down"));
    let v = inverse_iteration(m.clone()).ok_or_else(fail)?;
    // Row l with l A = lambda l: (A^T - lambda I) l^T = 0.
    let l = inverse_iteration(m.transpose()).ok_or_else(fail)?;
    let lv: Complex64 = l.iter().zip(v.iter()).map(|(a, b)| a * b).sum();
    if !(lv.norm() > 0.0 && lv.norm().is_finite()) {
        return Err(AnalysisError::Failed(format!(
            "eigenvectors of {lambda:.6}: left and right eigenvectors are orthogonal (a defective eigenvalue)"
        )));
    }
    let left = l / lv;
    let ac = a.map(|x| Complex64::new(x, 0.0));
    let res = (&ac * &v - &v * lambda).norm() / a.norm().max(f64::MIN_POSITIVE);
    let condition = left.norm() * v.norm();
    Ok(EigenPair { lambda, right: v, left, condition, residual: res })
}
