//! Eigenvalues of a real state matrix: balance, then a real Schur form with
//! a bounded number of QR iterations.
//!
//! nalgebra's `Schur::new` iterates without bound and its accuracy suffers on
//! badly scaled SI matrices, so the matrix is first balanced
//! (Parlett-Reinsch, powers of two, so it is exact) and every QR iteration
//! here is capped.

use super::hqr::{hessenberg, hessenberg_eigenvalues, MAX_SWEEPS_PER_EIGENVALUE};
use nalgebra::DMatrix;
use num_complex::Complex64;
use std::fmt;

/// Why an eigen solve failed.
#[derive(Clone, Debug, PartialEq)]
pub enum EigenError {
    /// The matrix has a NaN or infinite entry.
    NotFinite,
    /// The QR iteration did not converge within the cap.
    NoConvergence { iterations: usize },
}

impl fmt::Display for EigenError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EigenError::NotFinite => write!(f, "the state matrix has a NaN or infinite entry"),
            EigenError::NoConvergence { iterations } => {
                write!(f, "the eigenvalue iteration did not converge in {iterations} sweeps")
            }
        }
    }
}

impl std::error::Error for EigenError {}

/// Balances the row-major `n x n` matrix `a` in place by a diagonal
/// similarity with powers of two (exact in floating point), so that each
/// row and its column have comparable norms. Returns the scaling `d` with
/// `a_balanced = D^-1 a D`.
pub fn balance(a: &mut [f64], n: usize) -> Vec<f64> {
    const RADIX: f64 = 2.0;
    const SQRDX: f64 = RADIX * RADIX;
    let mut d = vec![1.0; n];
    // Each pass scales by powers of two only when it reduces the norm by 5 %,
    // so it terminates; the cap only guards against pathological input.
    for _ in 0..100 {
        let mut done = true;
        for i in 0..n {
            // Off-diagonal row and column norms, summed in the order of j
            // on either side of the diagonal (no branch in the loops).
            let row = &a[i * n..i * n + n];
            let mut r = 0.0;
            for v in &row[..i] {
                r += v.abs();
            }
            for v in &row[i + 1..] {
                r += v.abs();
            }
            let mut c = 0.0;
            for j in 0..i {
                c += a[j * n + i].abs();
            }
            for j in i + 1..n {
                c += a[j * n + i].abs();
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            let g = r / RADIX;
            while c < g {
                f *= RADIX;
                c *= SQRDX;
            }
            let g = r * RADIX;
            while c > g {
                f /= RADIX;
                c /= SQRDX;
            }
            if (c + r) / f < 0.95 * s {
                done = false;
                d[i] *= f;
                let g = 1.0 / f;
                for j in 0..n {
                    a[i * n + j] *= g;
                }
                for j in 0..n {
                    a[j * n + i] *= f;
                }
            }
        }
        if done {
            break;
        }
    }
    d
}

/// [`balance`] on an nalgebra matrix: `a` becomes `D^-1 a D`;
/// returns `d`.
pub fn balance_matrix(a: &mut DMatrix<f64>) -> Vec<f64> {
    let n = a.nrows();
    let mut buf: Vec<f64> = a.transpose().as_slice().to_vec();
    let d = balance(&mut buf, n);
    *a = DMatrix::from_row_slice(n, n, &buf);
    d
}

/// All eigenvalues of the real matrix `a` (1/s if `a` is a state matrix in
/// 1/s), conjugate pairs adjacent, in no particular order.
///
/// Balancing, Hessenberg reduction and a capped Francis QR (see
/// [`super::hqr`]); should that ever hit its cap, nalgebra's capped real
/// Schur decomposition is tried before giving up.
pub fn eigenvalues(a: &DMatrix<f64>) -> Result<Vec<Complex64>, EigenError> {
    if a.iter().any(|v| !v.is_finite()) {
        return Err(EigenError::NotFinite);
    }
    let n = a.nrows();
    // nalgebra stores column-major, so this buffer read row-major is A^T,
    // which has the same eigenvalues.
    let mut buf: Vec<f64> = a.as_slice().to_vec();
    balance(&mut buf, n);
    hessenberg(&mut buf, n);
    if let Some(e) = hessenberg_eigenvalues(&mut buf, n) {
        if e.iter().all(|l| l.re.is_finite() && l.im.is_finite()) {
            return Ok(e);
        }
    }
    eigenvalues_schur(a)
}

/// The same through nalgebra's real Schur form (balanced, capped). Slower;
/// kept as the fallback and as an independent check in tests.
pub fn eigenvalues_schur(a: &DMatrix<f64>) -> Result<Vec<Complex64>, EigenError> {
    if a.iter().any(|v| !v.is_finite()) {
        return Err(EigenError::NotFinite);
    }
    let n = a.nrows();
    let mut buf: Vec<f64> = a.transpose().as_slice().to_vec();
    balance(&mut buf, n);
    let b = DMatrix::from_row_slice(n, n, &buf);
    let max_iter = MAX_SWEEPS_PER_EIGENVALUE * n.max(1);
    let schur = nalgebra::linalg::Schur::try_new(b, f64::EPSILON, max_iter)
        .ok_or(EigenError::NoConvergence { iterations: max_iter })?;
    let t = schur.unpack().1;
    Ok(quasi_triangular_eigenvalues(&t))
}

/// Eigenvalues of a real quasi-upper-triangular matrix (1x1 and 2x2 blocks).
fn quasi_triangular_eigenvalues(t: &DMatrix<f64>) -> Vec<Complex64> {
    let n = t.nrows();
    let mut out = Vec::with_capacity(n);
    let mut i = 0;
    while i < n {
        if i + 1 < n && t[(i + 1, i)] != 0.0 {
            let (p, q, r, s) = (t[(i, i)], t[(i, i + 1)], t[(i + 1, i)], t[(i + 1, i + 1)]);
            let mean = 0.5 * (p + s);
            let disc = 0.25 * (p - s) * (p - s) + q * r;
            if disc < 0.0 {
                let im = (-disc).sqrt();
                out.push(Complex64::new(mean, im));
                out.push(Complex64::new(mean, -im));
            } else {
                let root = disc.sqrt();
                out.push(Complex64::new(mean + root, 0.0));
                out.push(Complex64::new(mean - root, 0.0));
            }
            i += 2;
        } else {
            out.push(Complex64::new(t[(i, i)], 0.0));
            i += 1;
        }
    }
    out
}
