//! The state-space model of a device seen from one dq port: a 2-vector
//! current input and a 2-vector voltage output, linearised by complex step
//! on its own equations, and its transfer matrix evaluated fast.
//!
//! `dx/dt = f(x, i)`, `v = g(x)` with `i` the current *leaving* the device
//! at the port. Linearised: `A = df/dx`, `B = df/di`, `C = dg/dx` (no
//! feed-through: the port voltage is a state, the capacitor voltage).
//! Then `v = C (sI - A)^-1 B i`, and with the load convention (current
//! *into* the device, `-i`) the port impedance is
//! `Z(s) = -C (sI - A)^-1 B`.
//!
//! Speed: `A` is balanced and reduced to real Schur form `T = Q^T A Q`
//! once; each frequency then needs one block back substitution of
//! `(sI - T) X = Q^T B` ([`super::schur_solve`], about `n^2` operations)
//! instead of an `O(n^3)` LU. Where the Schur iteration does not converge,
//! the upper Hessenberg form `H` is used instead (one `O(n^2)` Hessenberg
//! solve per frequency, about three times the work).

use super::eigen::balance;
use super::schur_solve::QuasiTriangular;
use crate::model::Scalar;
use nalgebra::{DMatrix, Matrix2};
use num_complex::Complex64;
use std::fmt;

/// Complex-step size (see `linearise`): exact to rounding.
const H: f64 = 1e-30;

/// A device seen from one (dq, two-wire) port.
pub trait PortDevice {
    /// Number of device states.
    fn port_dim(&self) -> usize;
    /// `dx/dt` given the port current `i` leaving the device (A, the frame
    /// the port quantities are expressed in).
    fn port_rhs<T: Scalar>(&self, x: &[T], i: [T; 2], dx: &mut [T]);
    /// The port voltage `v` (V, same frame as `i`).
    fn port_voltage<T: Scalar>(&self, x: &[T]) -> [T; 2];
    /// Typical magnitude of each state, used to scale `A` before the
    /// Hessenberg reduction. Default: all 1.
    fn state_scales(&self) -> Vec<f64> {
        vec![1.0; self.port_dim()]
    }
}

/// Why a port model could not be built or evaluated.
#[derive(Clone, Debug, PartialEq)]
pub enum PortError {
    /// The equilibrium has the wrong length or a non-finite entry.
    BadState { expected: usize, got: usize },
    /// A Jacobian entry is NaN or infinite.
    NotFinite,
    /// `sI - A` (or `Z(s)`, for the admittance) is singular at `s` (1/s).
    Singular { s: [f64; 2] },
}

impl fmt::Display for PortError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PortError::BadState { expected, got } => {
                write!(f, "port model: equilibrium has {got} states, expected {expected} (or a non-finite entry)")
            }
            PortError::NotFinite => write!(f, "port model: the linearisation has a NaN or infinite entry"),
            PortError::Singular { s } => write!(
                f,
                "port model: singular at s = {:.6e} {:+.6e}j 1/s (a pole or zero sits exactly there)",
                s[0], s[1]
            ),
        }
    }
}

impl std::error::Error for PortError {}

/// The linearised port model, prepared for fast frequency evaluation.
#[derive(Clone, Debug)]
pub struct PortModel {
    n: usize,
    /// Upper Hessenberg `H = Q^T D^-1 A D Q`, row-major, 1/s.
    h: Vec<f64>,
    /// `Q^T D^-1 B`, row-major `n x 2`.
    b: Vec<f64>,
    /// `C D Q`, row-major `2 x n`.
    c: Vec<f64>,
    /// The real Schur form of the balanced `D^-1 A D` with its `B` and `C`
    /// (`Q_s^T D^-1 B`, `C D Q_s`, row-major), when it was found.
    schur: Option<(QuasiTriangular, Vec<f64>, Vec<f64>)>,
    /// The scaled state matrix `D^-1 A D` (same eigenvalues as `A`), 1/s.
    pub a_scaled: DMatrix<f64>,
}

/// `(A, B, C)`: state (1/s), input and output matrices, SI.
pub type StateSpace = (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>);

/// `(A, B, C)` of a port device at `x0`, by complex step, SI.
pub fn port_matrices<D: PortDevice>(dev: &D, x0: &[f64], i0: [f64; 2]) -> Result<StateSpace, PortError> {
    let n = dev.port_dim();
    if x0.len() != n || x0.iter().chain(&i0).any(|v| !v.is_finite()) {
        return Err(PortError::BadState { expected: n, got: x0.len() });
    }
    let c0 = |v: f64| Complex64::new(v, 0.0);
    let mut xc: Vec<Complex64> = x0.iter().map(|&v| c0(v)).collect();
    let mut ic = [c0(i0[0]), c0(i0[1])];
    let mut fc = vec![c0(0.0); n];
    let mut a = DMatrix::zeros(n, n);
    let mut b = DMatrix::zeros(n, 2);
    let mut c = DMatrix::zeros(2, n);
    for j in 0..n {
        xc[j].im = H;
        dev.port_rhs(&xc, ic, &mut fc);
        let v = dev.port_voltage(&xc);
        xc[j].im = 0.0;
        for i in 0..n {
            a[(i, j)] = fc[i].im / H;
        }
        c[(0, j)] = v[0].im / H;
        c[(1, j)] = v[1].im / H;
    }
    for k in 0..2 {
        ic[k].im = H;
        dev.port_rhs(&xc, ic, &mut fc);
        ic[k].im = 0.0;
        for i in 0..n {
            b[(i, k)] = fc[i].im / H;
        }
    }
    if a.iter().chain(b.iter()).chain(c.iter()).any(|v| !v.is_finite()) {
        return Err(PortError::NotFinite);
    }
    Ok((a, b, c))
}

impl PortModel {
    /// Linearises `dev` at `(x0, i0)` and prepares the fast evaluation.
    pub fn from_device<D: PortDevice>(dev: &D, x0: &[f64], i0: [f64; 2]) -> Result<PortModel, PortError> {
        let (a, b, c) = port_matrices(dev, x0, i0)?;
        Ok(PortModel::from_matrices(&a, &b, &c, &dev.state_scales()))
    }

    /// From `A` (n x n), `B` (n x 2), `C` (2 x n) and state scales `d`
    /// (length n, positive; states are divided by them before balancing).
    pub fn from_matrices(a: &DMatrix<f64>, b: &DMatrix<f64>, c: &DMatrix<f64>, d: &[f64]) -> PortModel {
        let n = a.nrows();
        let mut sa = DMatrix::from_fn(n, n, |i, j| a[(i, j)] * d[j] / d[i]);
        let mut sb = DMatrix::from_fn(n, 2, |i, k| b[(i, k)] / d[i]);
        let mut sc = DMatrix::from_fn(2, n, |k, j| c[(k, j)] * d[j]);
        let a_scaled = sa.clone();
        // Balancing: sa <- Db^-1 sa Db, so B <- Db^-1 B, C <- C Db.
        let mut rows: Vec<f64> = (0..n * n).map(|k| sa[(k / n, k % n)]).collect();
        let db = balance(&mut rows, n);
        sa = DMatrix::from_row_slice(n, n, &rows);
        for i in 0..n {
            for k in 0..2 {
                sb[(i, k)] /= db[i];
                sc[(k, i)] *= db[i];
            }
        }
        let schur = schur_form(&sa, &sb, &sc);
        let (q, hm) = nalgebra::linalg::Hessenberg::new(sa).unpack();
        let bq = q.transpose() * sb;
        let cq = sc * q;
        let mut h = vec![0.0; n * n];
        for i in 0..n {
            for j in i.saturating_sub(1)..n {
                h[i * n + j] = hm[(i, j)];
            }
        }
        let b = (0..n).flat_map(|i| [bq[(i, 0)], bq[(i, 1)]]).collect();
        let c = (0..2).flat_map(|k| (0..n).map(move |j| (k, j))).map(|(k, j)| cq[(k, j)]).collect();
        PortModel { n, h, b, c, schur, a_scaled }
    }

    /// Whether the fast Schur path is used (else the Hessenberg one).
    pub fn has_schur(&self) -> bool {
        self.schur.is_some()
    }

    /// The same model without its Schur form: every evaluation takes the
    /// Hessenberg path (the reference the Schur path is tested against).
    pub fn hessenberg_only(mut self) -> PortModel {
        self.schur = None;
        self
    }

    /// Number of states.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// `Z(s) = -C (sI - A)^-1 B` (ohm for SI inputs), `s` in 1/s.
    pub fn impedance(&self, s: Complex64, ws: &mut Workspace) -> Result<Matrix2<Complex64>, PortError> {
        let Some((t, b, c)) = &self.schur else { return self.impedance_hessenberg(s, ws) };
        ws.x.clear();
        ws.x.extend(b.iter().map(|&v| Complex64::new(v, 0.0)));
        if !t.solve(s, &mut ws.x) {
            return Err(PortError::Singular { s: [s.re, s.im] });
        }
        output(&ws.x, c, self.n, s)
    }

    /// [`Self::impedance`] by a Hessenberg solve.
    fn impedance_hessenberg(&self, s: Complex64, ws: &mut Workspace) -> Result<Matrix2<Complex64>, PortError> {
        let n = self.n;
        let err = PortError::Singular { s: [s.re, s.im] };
        ws.m.clear();
        ws.m.extend(self.h.iter().map(|&v| Complex64::new(-v, 0.0)));
        for i in 0..n {
            ws.m[i * n + i] += s;
        }
        ws.x.clear();
        ws.x.extend(self.b.iter().map(|&v| Complex64::new(v, 0.0)));
        let (m, x) = (&mut ws.m, &mut ws.x);
        // Gaussian elimination with partial pivoting on an upper Hessenberg
        // matrix: only row k+1 has an entry below the diagonal in column k.
        for k in 0..n.saturating_sub(1) {
            if m[(k + 1) * n + k].norm_sqr() > m[k * n + k].norm_sqr() {
                for j in k..n {
                    m.swap(k * n + j, (k + 1) * n + j);
                }
                x.swap(2 * k, 2 * k + 2);
                x.swap(2 * k + 1, 2 * k + 3);
            }
            let piv = m[k * n + k];
            if piv == Complex64::new(0.0, 0.0) {
                continue;
            }
            let l = m[(k + 1) * n + k] / piv;
            if l != Complex64::new(0.0, 0.0) {
                for j in k + 1..n {
                    let t = m[k * n + j];
                    m[(k + 1) * n + j] -= l * t;
                }
                let (x0, x1) = (x[2 * k], x[2 * k + 1]);
                x[2 * k + 2] -= l * x0;
                x[2 * k + 3] -= l * x1;
            }
        }
        for k in (0..n).rev() {
            let piv = m[k * n + k];
            if piv == Complex64::new(0.0, 0.0) {
                return Err(err);
            }
            let (mut s0, mut s1) = (x[2 * k], x[2 * k + 1]);
            for j in k + 1..n {
                let mkj = m[k * n + j];
                s0 -= mkj * x[2 * j];
                s1 -= mkj * x[2 * j + 1];
            }
            x[2 * k] = s0 / piv;
            x[2 * k + 1] = s1 / piv;
        }
        output(x, &self.c, n, s)
    }

    /// `Y(s) = Z(s)^-1` (S for SI inputs).
    pub fn admittance(&self, s: Complex64, ws: &mut Workspace) -> Result<Matrix2<Complex64>, PortError> {
        inverse2(&self.impedance(s, ws)?).ok_or(PortError::Singular { s: [s.re, s.im] })
    }
}

/// `Z = -C X` for `X` (row-major `n x 2`) and `C` (row-major `2 x n`);
/// singular at `s` if not finite.
fn output(x: &[Complex64], c: &[f64], n: usize, s: Complex64) -> Result<Matrix2<Complex64>, PortError> {
    let mut z = Matrix2::zeros();
    for r in 0..2 {
        for k in 0..2 {
            let mut acc = Complex64::new(0.0, 0.0);
            for j in 0..n {
                acc += x[2 * j + k] * c[r * n + j];
            }
            z[(r, k)] = -acc;
        }
    }
    if z.iter().any(|v| !v.re.is_finite() || !v.im.is_finite()) {
        return Err(PortError::Singular { s: [s.re, s.im] });
    }
    Ok(z)
}

/// Up to this many states the Schur form is computed: its QR iteration
/// costs a few times the Hessenberg reduction (`O(n^3)` both), which a
/// single curve of a few hundred frequencies repays many times over for a
/// device (15-20 states) but not for a large network's rest.
const SCHUR_MAX_STATES: usize = 40;

/// The real Schur form of `a` with `b` and `c` carried along, `None` if
/// the model is larger than [`SCHUR_MAX_STATES`], the iteration does not
/// converge within `30 n` steps (LAPACK's budget) or its `T` is not
/// quasi-triangular.
fn schur_form(a: &DMatrix<f64>, b: &DMatrix<f64>, c: &DMatrix<f64>) -> Option<(QuasiTriangular, Vec<f64>, Vec<f64>)> {
    let n = a.nrows();
    if n == 0 || n > SCHUR_MAX_STATES || a.iter().chain(b.iter()).chain(c.iter()).any(|v| !v.is_finite()) {
        return None;
    }
    let (q, t) = nalgebra::linalg::Schur::try_new(a.clone(), f64::EPSILON, 30 * n)?.unpack();
    let t = QuasiTriangular::new(&t)?;
    let bq = q.transpose() * b;
    let cq = c * q;
    let b = (0..n).flat_map(|i| [bq[(i, 0)], bq[(i, 1)]]).collect();
    let c = (0..2).flat_map(|k| (0..n).map(move |j| (k, j))).map(|(k, j)| cq[(k, j)]).collect();
    Some((t, b, c))
}

/// Scratch space for [`PortModel::impedance`], reused across frequencies.
#[derive(Clone, Debug, Default)]
pub struct Workspace {
    m: Vec<Complex64>,
    x: Vec<Complex64>,
}

/// The inverse of a complex 2x2 matrix, `None` if singular or not finite.
pub fn inverse2(z: &Matrix2<Complex64>) -> Option<Matrix2<Complex64>> {
    let det = z[(0, 0)] * z[(1, 1)] - z[(0, 1)] * z[(1, 0)];
    let scale = z.iter().map(|v| v.norm()).fold(0.0, f64::max);
    if !(det.norm() > 1e-300 && det.norm() > scale * scale * 1e-15) {
        return None;
    }
    let y = Matrix2::new(z[(1, 1)], -z[(0, 1)], -z[(1, 0)], z[(0, 0)]) / det;
    y.iter().all(|v| v.re.is_finite() && v.im.is_finite()).then_some(y)
}

/// `det` of a complex 2x2 matrix.
pub fn det2(m: &Matrix2<Complex64>) -> Complex64 {
    m[(0, 0)] * m[(1, 1)] - m[(0, 1)] * m[(1, 0)]
}
