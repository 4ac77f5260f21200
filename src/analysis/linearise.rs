//! The Jacobian `A = df/dx`, by complex step on the one copy of `f`.

use crate::model::Dynamics;
use nalgebra::DMatrix;
use num_complex::Complex64;

/// Complex-step size. Any tiny value works: there is no subtraction, so the
/// derivative is exact to rounding (the second-order error is `h^2 f'''`).
const H: f64 = 1e-30;

/// `A[i][j] = d f_i / d x_j` at `x0`, exact to rounding.
pub fn jacobian<D: Dynamics>(sys: &D, x0: &[f64]) -> DMatrix<f64> {
    let n = sys.dim();
    let mut a = DMatrix::zeros(n, n);
    let mut xc: Vec<Complex64> = x0.iter().map(|&v| Complex64::new(v, 0.0)).collect();
    let mut fc = vec![Complex64::new(0.0, 0.0); n];
    for j in 0..n {
        xc[j].im = H;
        sys.rhs(&xc, &mut fc);
        xc[j].im = 0.0;
        for i in 0..n {
            a[(i, j)] = fc[i].im / H;
        }
    }
    a
}

/// Central-difference Jacobian, used only to check [`jacobian`] in tests.
pub fn jacobian_central_difference<D: Dynamics>(sys: &D, x0: &[f64], rel_step: f64) -> DMatrix<f64> {
    let n = sys.dim();
    let mut a = DMatrix::zeros(n, n);
    let mut x = x0.to_vec();
    let mut fp = vec![0.0; n];
    let mut fm = vec![0.0; n];
    for j in 0..n {
        let h = rel_step * x0[j].abs().max(1.0);
        x[j] = x0[j] + h;
        sys.rhs(&x, &mut fp);
        x[j] = x0[j] - h;
        sys.rhs(&x, &mut fm);
        x[j] = x0[j];
        for i in 0..n {
            a[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    a
}
