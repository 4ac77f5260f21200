//! `(sI - T) X = B` for a real quasi-upper-triangular `T` (a real Schur
//! form: 1x1 and 2x2 blocks on the diagonal) and complex `s`, by block
//! back substitution.
//!
//! Why: a port model's transfer matrix is evaluated at hundreds of
//! frequencies per input. With `A = Q T Q^T` computed once, each frequency
//! costs one back substitution, about `n^2` real-by-complex products for
//! two right-hand sides, where the Hessenberg solve it replaces copied the
//! matrix (`n^2`), eliminated (`n^2 / 2`) and back substituted (`n^2`, all
//! complex). Both are backward stable (orthogonal reductions, then a
//! triangular solve).

use nalgebra::DMatrix;
use num_complex::Complex64;

/// A real Schur form `T` (row-major, `n x n`) with its diagonal blocks.
#[derive(Clone, Debug)]
pub struct QuasiTriangular {
    n: usize,
    t: Vec<f64>,
    /// The first row of each diagonal block, bottom block first, and
    /// whether it is 2x2.
    blocks: Vec<(usize, bool)>,
}

impl QuasiTriangular {
    /// `T` from a real Schur decomposition, or `None` if it is not
    /// quasi-triangular (an entry below the subdiagonal, two subdiagonal
    /// entries in a row) or not finite.
    pub fn new(t: &DMatrix<f64>) -> Option<QuasiTriangular> {
        let n = t.nrows();
        if t.ncols() != n || t.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let below = (0..n).any(|i| (0..i.saturating_sub(1)).any(|j| t[(i, j)] != 0.0));
        if below {
            return None;
        }
        let mut blocks = Vec::new();
        let mut i = n;
        while i > 0 {
            let two = i >= 2 && t[(i - 1, i - 2)] != 0.0;
            if two && i >= 3 && t[(i - 2, i - 3)] != 0.0 {
                return None;
            }
            let first = if two { i - 2 } else { i - 1 };
            blocks.push((first, two));
            i = first;
        }
        let rows = (0..n * n).map(|k| t[(k / n, k % n)]).collect();
        Some(QuasiTriangular { n, t: rows, blocks })
    }

    /// Solves `(sI - T) X = B` in place: `x` holds `B` (row-major `n x 2`)
    /// on entry and `X` on return. `false` if `sI - T` is singular at `s`.
    pub fn solve(&self, s: Complex64, x: &mut [Complex64]) -> bool {
        let (n, t) = (self.n, &self.t);
        let zero = Complex64::new(0.0, 0.0);
        // `b_p + sum_{j > last} t_pj x_j` for both right-hand sides.
        let rest = |p: usize, last: usize, x: &[Complex64]| {
            let (mut r0, mut r1) = (x[2 * p], x[2 * p + 1]);
            for j in last + 1..n {
                let tpj = t[p * n + j];
                r0 += x[2 * j] * tpj;
                r1 += x[2 * j + 1] * tpj;
            }
            (r0, r1)
        };
        for &(p, two) in &self.blocks {
            if two {
                let q = p + 1;
                let (spp, sqq) = (s - t[p * n + p], s - t[q * n + q]);
                let (tpq, tqp) = (t[p * n + q], t[q * n + p]);
                let det = spp * sqq - tpq * tqp;
                if det == zero {
                    return false;
                }
                let (rp, rq) = (rest(p, q, x), rest(q, q, x));
                x[2 * p] = (rp.0 * sqq + rq.0 * tpq) / det;
                x[2 * p + 1] = (rp.1 * sqq + rq.1 * tpq) / det;
                x[2 * q] = (rq.0 * spp + rp.0 * tqp) / det;
                x[2 * q + 1] = (rq.1 * spp + rp.1 * tqp) / det;
            } else {
                let piv = s - t[p * n + p];
                if piv == zero {
                    return false;
                }
                let r = rest(p, p, x);
                x[2 * p] = r.0 / piv;
                x[2 * p + 1] = r.1 / piv;
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::QuasiTriangular;
    use nalgebra::DMatrix;
    use num_complex::Complex64;

    /// `(sI - T) X` for row-major `X` (`n x 2`).
    fn apply(t: &DMatrix<f64>, s: Complex64, x: &[Complex64]) -> Vec<Complex64> {
        let n = t.nrows();
        let mut out = vec![Complex64::new(0.0, 0.0); 2 * n];
        for i in 0..n {
            for k in 0..2 {
                let mut acc = s * x[2 * i + k];
                for j in 0..n {
                    acc -= x[2 * j + k] * t[(i, j)];
                }
                out[2 * i + k] = acc;
            }
        }
        out
    }

    #[test]
    fn block_back_substitution_solves_the_system() {
        // 1x1, 2x2 (complex pair), 1x1, 2x2 blocks.
        #[rustfmt::skip]
        let t = DMatrix::from_row_slice(6, 6, &[
            -1.0, 2.0, 0.5, -3.0, 1.0, 0.2,
             0.0, -2.0, 5.0, 1.0, -1.0, 0.3,
             0.0, -4.0, -2.0, 0.7, 2.0, -0.4,
             0.0, 0.0, 0.0, -0.5, 1.5, 2.5,
             0.0, 0.0, 0.0, 0.0, -3.0, 7.0,
             0.0, 0.0, 0.0, 0.0, -1.0, -3.0,
        ]);
        let q = QuasiTriangular::new(&t).expect("quasi-triangular");
        for s in [Complex64::new(0.0, 0.3), Complex64::new(0.0, 50.0), Complex64::new(-1.0, 2.0)] {
            let b: Vec<Complex64> = (0..12).map(|k| Complex64::new(k as f64 - 5.0, 0.5 * k as f64)).collect();
            let mut x = b.clone();
            assert!(q.solve(s, &mut x));
            let back = apply(&t, s, &x);
            for (u, v) in back.iter().zip(&b) {
                assert!((u - v).norm() <= 1e-12 * (1.0 + v.norm()), "{u} vs {v} at s = {s}");
            }
        }
    }

    #[test]
    fn a_pole_is_singular_and_a_non_schur_matrix_is_refused() {
        let t = DMatrix::from_row_slice(2, 2, &[-2.0, 1.0, 0.0, -3.0]);
        let q = QuasiTriangular::new(&t).unwrap();
        let mut x = vec![Complex64::new(1.0, 0.0); 4];
        assert!(!q.solve(Complex64::new(-3.0, 0.0), &mut x));
        let full = DMatrix::from_row_slice(3, 3, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
        assert!(QuasiTriangular::new(&full).is_none());
        let chain = DMatrix::from_row_slice(3, 3, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 0.0, 8.0, 9.0]);
        assert!(QuasiTriangular::new(&chain).is_none());
        assert!(QuasiTriangular::new(&DMatrix::from_row_slice(1, 1, &[f64::NAN])).is_none());
    }
}
