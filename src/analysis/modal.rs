//! Small-signal analysis of a closed loop at its operating point, written
//! once for every [`SmallSignalSystem`] (the single device and a network):
//! the state matrix, eigenvalues, right and left eigenvectors and
//! participation factors, by state and summed per device.

use super::eigen::{eigenvalues, EigenError};
use super::error::AnalysisError;
use super::linearise::jacobian;
use crate::model::error::ModelError;
use crate::model::small_signal::{Operating, Owner, SmallSignalSystem, SystemParams};
use crate::model::system::InverterSystem;
use nalgebra::DMatrix;
use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::PI;

/// The name participation of line and floating-bus states (and the single
/// device's line current) is summed under.
pub const NETWORK_OWNER: &str = "network";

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
    /// `(device, factor)` summed over each device's states, and
    /// [`NETWORK_OWNER`] for lines and floating buses (the single device's
    /// line current); largest first.
    pub participation_by_device: Vec<(String, f64)>,
    /// The reference mode of a network without an infinite bus: the
    /// common rotation of every angle with the network (eigenvalue 0),
    /// which stability is not judged on. Written only when true.
    #[serde(skip_serializing_if = "is_false")]
    pub reference: bool,
}

fn is_false(b: &bool) -> bool {
    !*b
}

/// The eigenvalues of a linearised closed loop with its reference mode
/// marked. Stability is judged here and only here ([`Spectrum::counted`],
/// [`Spectrum::stable`]): every eigenvalue but the reference mode.
#[derive(Clone, Debug, PartialEq)]
pub struct Spectrum {
    /// Every eigenvalue of `A` (1/s).
    pub eigenvalues: Vec<Complex64>,
    /// Index in `eigenvalues` of the reference mode, if the system has one
    /// (a network without an infinite bus).
    pub reference: Option<usize>,
}

impl Spectrum {
    /// The eigenvalues stability is judged on: all but the reference mode.
    pub fn counted(&self) -> Vec<Complex64> {
        let keep = |k: &usize| Some(*k) != self.reference;
        (0..self.eigenvalues.len()).filter(keep).map(|k| self.eigenvalues[k]).collect()
    }

    /// Every counted eigenvalue in the open left half plane.
    pub fn stable(&self) -> bool {
        self.counted().iter().all(|l| l.re < 0.0)
    }
}

/// The common rotation in the per-unit states of `lin.a_pu`, if the system
/// has one.
fn rotation_pu<S: SmallSignalSystem>(system: &S, x0: &[f64]) -> Option<Vec<f64>> {
    let r = system.rotation(x0)?;
    let scales = system.state_scales();
    Some(r.iter().zip(scales.iter()).map(|(r, s)| r / s).collect())
}

/// Which of `eigs` is the reference mode of `lin`: the eigenvalue whose
/// eigenvector is the common rotation `r`. `A r = 0` is checked first (so
/// `r` is an eigenvector of 0); the eigenvalue nearest 0 is then the one,
/// unless another lies about as near, when the right eigenvectors of the
/// near ones are compared with `r` (the best aligned, cosine above 0.9).
pub fn reference_index<S: SmallSignalSystem>(lin: &Linearisation<S>, eigs: &[Complex64]) -> Option<usize> {
    reference_index_at(&lin.system, &lin.x0, &lin.a_pu, eigs)
}

/// [`reference_index`] from its parts: `system` at `x0`, its per-unit
/// state matrix `a_pu` (for a caller that has no [`Linearisation`], a map
/// cell that skips the operating point's description).
pub fn reference_index_at<S: SmallSignalSystem>(
    system: &S,
    x0: &[f64],
    a_pu: &DMatrix<f64>,
    eigs: &[Complex64],
) -> Option<usize> {
    reference_index_of(a_pu, &rotation_pu(system, x0)?, eigs)
}

/// [`reference_index`] for a per-unit state matrix `a`, its eigenvalues
/// `eigs` and the common rotation `r` in the same per-unit states (a run's
/// post-disturbance system reduced to its evolving states, say).
pub fn reference_index_of(a: &DMatrix<f64>, r: &[f64], eigs: &[Complex64]) -> Option<usize> {
    let r_norm = r.iter().map(|x| x * x).sum::<f64>().sqrt();
    let a_max = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let ar: f64 =
        (0..a.nrows()).map(|i| (0..a.ncols()).map(|j| a[(i, j)] * r[j]).sum::<f64>().powi(2)).sum::<f64>().sqrt();
    if !(r_norm > 0.0 && ar <= 1e-9 * a_max * r_norm * (a.nrows() as f64)) {
        return None;
    }
    let mut near: Vec<usize> = (0..eigs.len()).collect();
    near.sort_by(|&i, &j| eigs[i].norm().total_cmp(&eigs[j].norm()));
    let first = *near.first()?;
    // Eigenvalues within this of 0 cannot be told apart by their size: a
    // computed zero is off by about eps |A| n.
    let tie = 100.0 * f64::EPSILON * a_max.max(1.0) * a.nrows() as f64 + 1e3 * eigs[first].norm();
    let close: Vec<usize> = near.iter().copied().take_while(|&k| eigs[k].norm() <= tie).take(4).collect();
    if close.len() <= 1 {
        return Some(first);
    }
    let cosine = |k: usize| -> f64 {
        let Ok(p) = crate::analysis::eigvec::eigen_pair(a, eigs[k]) else { return 0.0 };
        let dot: Complex64 = p.right.iter().zip(r).map(|(v, x)| v.conj() * *x).sum();
        let vn = p.right.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
        dot.norm() / (vn * r_norm)
    };
    close
        .into_iter()
        .map(|k| (cosine(k), k))
        .filter(|(c, _)| *c > 0.9)
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, k)| k)
}

/// The eigenvalues of a linearisation, its reference mode marked.
pub fn spectrum<S: SmallSignalSystem>(lin: &Linearisation<S>) -> Result<Spectrum, EigenError> {
    let eigenvalues = eigenvalues(&lin.a_pu)?;
    let reference = reference_index(lin, &eigenvalues);
    Ok(Spectrum { eigenvalues, reference })
}

/// A linearised closed loop: the single device (the default) or a network.
#[derive(Clone, Debug)]
pub struct Linearisation<S: SmallSignalSystem = InverterSystem> {
    pub system: S,
    /// The operating point, SI states.
    pub x0: Vec<f64>,
    pub op: S::OperatingPoint,
    /// State matrix in per-unit states: `D^-1 A D`, D the state scales. Same
    /// eigenvalues as the SI matrix, far better conditioned.
    pub a_pu: DMatrix<f64>,
}

/// Solves the operating point and linearises there.
pub fn linearise<P: SystemParams>(params: &P) -> Result<Linearisation<P::System>, ModelError> {
    let (system, x0, op): (P::System, Vec<f64>, Operating<P>) = params.solve()?;
    let mut a_pu = jacobian(&system, &x0);
    scale_to_pu_in_place(&mut a_pu, &system.state_scales());
    Ok(Linearisation { a_pu, system, x0, op })
}

/// `D^-1 A D` for `D = diag(scales)`.
pub fn scale_to_pu(a: &DMatrix<f64>, scales: &[f64]) -> DMatrix<f64> {
    let mut b = a.clone();
    scale_to_pu_in_place(&mut b, scales);
    b
}

/// [`scale_to_pu`] without a second matrix: `a` becomes `D^-1 a D`
/// (the same products in the same order, so bit for bit the same).
pub fn scale_to_pu_in_place(a: &mut DMatrix<f64>, scales: &[f64]) {
    let n = a.nrows();
    for j in 0..n {
        for i in 0..n {
            a[(i, j)] = a[(i, j)] * scales[j] / scales[i];
        }
    }
}

/// Eigenvalues of the closed loop at `params` that stability is judged on
/// (1/s): all of them but the reference mode of a network without an
/// infinite bus ([`Spectrum::counted`]).
pub fn closed_loop_eigenvalues<P: SystemParams>(params: &P) -> Result<Vec<Complex64>, AnalysisError> {
    let lin = linearise(params)?;
    Ok(spectrum(&lin)?.counted())
}

/// Damped frequency (Hz), natural frequency (Hz) and damping ratio.
pub fn mode_reading(l: Complex64) -> (f64, f64, f64) {
    let mag = l.norm();
    let damping = if mag > 0.0 { -l.re / mag } else { 1.0 };
    (l.im.abs() / (2.0 * PI), mag / (2.0 * PI), damping)
}

/// The fixed start vector of the inverse iteration.
fn start_vector(n: usize) -> Vec<Complex64> {
    (0..n).map(|i| Complex64::new(1.0 + 0.1 * i as f64, 0.05 * i as f64)).collect()
}

/// `H - shift I` for an upper Hessenberg `h`, factored as `E (H - shift I) = U`
/// with `E` the product of adjacent-row swaps and eliminations (partial
/// pivoting between rows `k` and `k + 1` only): O(n^2).
struct HessLu {
    n: usize,
    /// Row-major `U` (upper triangular; entries below the diagonal unused).
    u: Vec<Complex64>,
    /// Multiplier of step `k` (row `k + 1` -= `mult[k]` row `k`, after the
    /// optional swap).
    mult: Vec<Complex64>,
    swap: Vec<bool>,
    /// A zero pivot: the solves fail, as nalgebra's LU solve does.
    singular: bool,
}

impl HessLu {
    /// `h` is row-major and upper Hessenberg.
    fn new(h: &[f64], n: usize, shift: Complex64) -> Self {
        let zero = Complex64::new(0.0, 0.0);
        let mut u: Vec<Complex64> = h.iter().map(|&x| Complex64::new(x, 0.0)).collect();
        for i in 0..n {
            u[i * n + i] -= shift;
        }
        let mut mult = vec![zero; n.saturating_sub(1)];
        let mut swap = vec![false; n.saturating_sub(1)];
        for k in 0..n.saturating_sub(1) {
            let (top, rest) = u.split_at_mut((k + 1) * n);
            let row_k = &mut top[k * n..k * n + n];
            let row_k1 = &mut rest[..n];
            if row_k1[k].norm_sqr() > row_k[k].norm_sqr() {
                row_k[k..].swap_with_slice(&mut row_k1[k..]);
                swap[k] = true;
            }
            let sub = row_k1[k];
            if sub != zero {
                let m = sub / row_k[k];
                mult[k] = m;
                row_k1[k] = zero;
                for (t, &r) in row_k1[k + 1..].iter_mut().zip(&row_k[k + 1..]) {
                    *t -= m * r;
                }
            }
        }
        let singular = (0..n).any(|i| u[i * n + i] == zero);
        HessLu { n, u, mult, swap, singular }
    }

    /// Solves `(H - shift I) x = b` in place; false if singular.
    fn solve(&self, b: &mut [Complex64]) -> bool {
        if self.singular {
            return false;
        }
        let n = self.n;
        for k in 0..n.saturating_sub(1) {
            if self.swap[k] {
                b.swap(k, k + 1);
            }
            let bk = b[k];
            b[k + 1] -= self.mult[k] * bk;
        }
        for i in (0..n).rev() {
            let row = &self.u[i * n..i * n + n];
            let acc: Complex64 = row[i + 1..].iter().zip(&b[i + 1..]).map(|(r, x)| r * x).sum();
            b[i] = (b[i] - acc) / row[i];
        }
        true
    }

    /// Solves `(H - shift I)^T x = b` (plain transpose) in place; false if
    /// singular.
    fn solve_transpose(&self, b: &mut [Complex64]) -> bool {
        if self.singular {
            return false;
        }
        let n = self.n;
        // U^T y = b, column-oriented so rows of U are read contiguously.
        for j in 0..n {
            let row = &self.u[j * n..j * n + n];
            let yj = b[j] / row[j];
            b[j] = yj;
            for (t, r) in b[j + 1..].iter_mut().zip(&row[j + 1..]) {
                *t -= r * yj;
            }
        }
        // x = E^T y, E = L_{n-2} P_{n-2} ... L_0 P_0.
        for k in (0..n.saturating_sub(1)).rev() {
            let bk1 = b[k + 1];
            b[k] -= self.mult[k] * bk1;
            if self.swap[k] {
                b.swap(k, k + 1);
            }
        }
        true
    }
}

/// Three steps of inverse iteration from `v`, normalising each step; a
/// failed solve or a non-finite or zero norm leaves `v` as it was.
fn iterate(v: &mut [Complex64], solve: impl Fn(&mut [Complex64]) -> bool) {
    let mut w = v.to_vec();
    for _ in 0..3 {
        w.copy_from_slice(v);
        if solve(&mut w) {
            let norm = w.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
            if norm.is_finite() && norm > 0.0 {
                let s = Complex64::new(norm, 0.0);
                for (t, x) in v.iter_mut().zip(&w) {
                    *t = x / s;
                }
            }
        }
    }
}

/// `|l_k r_k|` normalised to sum 1 (all zeros if the sum is zero or not
/// finite).
fn normalised_products(r: &[Complex64], l: &[Complex64]) -> Vec<f64> {
    let p: Vec<f64> = r.iter().zip(l).map(|(rk, lk)| (rk * lk).norm()).collect();
    let sum: f64 = p.iter().sum();
    if sum > 0.0 && sum.is_finite() {
        p.iter().map(|v| v / sum).collect()
    } else {
        vec![0.0; r.len()]
    }
}

/// Participation factors of each eigenvalue in `lambdas` of `a`: `|l_k r_k|`
/// normalised to sum 1, with `r`, `l` right and left eigenvectors, one
/// vector per eigenvalue in the order given.
///
/// `a` is reduced once to upper Hessenberg form `H = Q^T A Q` (Householder,
/// `Q` orthogonal); per eigenvalue, three steps of inverse iteration on
/// `H - lambda I` with one O(n^2) Hessenberg LU give the right vector and,
/// by the transposed solve through the same factors, the left one; both map
/// back by `Q`. The start vector is the old one taken into `H`'s basis, so
/// the iterates are those of inverse iteration on `A` itself. The shift is
/// nudged off the exact eigenvalue so the factorisation is not exactly
/// singular. O(n^3) once plus O(n^2) per eigenvalue.
pub fn participations(a: &DMatrix<f64>, lambdas: &[Complex64]) -> Vec<Vec<f64>> {
    let n = a.nrows();
    if n == 0 || a.ncols() != n {
        return vec![vec![0.0; n]; lambdas.len()];
    }
    let (q, h) = nalgebra::linalg::Hessenberg::new(a.clone()).unpack();
    // Row-major H, zero below the subdiagonal.
    let h_rows: Vec<f64> = (0..n * n).map(|k| if k / n > k % n + 1 { 0.0 } else { h[(k / n, k % n)] }).collect();
    let v0 = start_vector(n);
    // Q^T v0.
    let v0_h: Vec<Complex64> = (0..n).map(|j| (0..n).map(|i| v0[i] * q[(i, j)]).sum::<Complex64>()).collect();
    let to_a = |vh: &[Complex64]| -> Vec<Complex64> {
        let mut out = vec![Complex64::new(0.0, 0.0); n];
        for (j, &x) in vh.iter().enumerate() {
            for (o, &qij) in out.iter_mut().zip(q.column(j).iter()) {
                *o += x * qij;
            }
        }
        out
    };
    lambdas
        .iter()
        .map(|&lambda| {
            let eps = Complex64::new(1e-10 * (1.0 + lambda.norm()), 1e-10 * (1.0 + lambda.norm()));
            let lu = HessLu::new(&h_rows, n, lambda + eps);
            let mut rh = v0_h.clone();
            iterate(&mut rh, |b| lu.solve(b));
            let mut lh = v0_h.clone();
            iterate(&mut lh, |b| lu.solve_transpose(b));
            normalised_products(&to_a(&rh), &to_a(&lh))
        })
        .collect()
}

/// Participation factors of eigenvalue `lambda` of `a`: `|l_k r_k|`
/// normalised to sum 1, with `r`, `l` right and left eigenvectors. One
/// eigenvalue of [`participations`].
pub fn participation(a: &DMatrix<f64>, lambda: Complex64) -> Vec<f64> {
    participations(a, &[lambda]).pop().unwrap_or_default()
}

/// The full modal reading: one entry per eigenvalue with `Im >= 0` (a
/// conjugate pair appears once), rightmost first; the reference mode (if
/// any, marked) last, since stability is not judged on it.
pub fn modes<S: SmallSignalSystem>(lin: &Linearisation<S>, eigs: &[Complex64]) -> Vec<ModeInfo> {
    let reference = reference_index(lin, eigs);
    let mut picked: Vec<(Complex64, bool)> = (0..eigs.len())
        .filter(|&k| eigs[k].im >= 0.0 || Some(k) == reference)
        .map(|k| (eigs[k], Some(k) == reference))
        .collect();
    picked.sort_by(|a, b| a.1.cmp(&b.1).then(b.0.re.total_cmp(&a.0.re)));
    let lambdas: Vec<Complex64> = picked.iter().map(|p| p.0).collect();
    let pfs = participations(&lin.a_pu, &lambdas);
    picked
        .into_iter()
        .zip(pfs)
        .map(|((l, is_ref), pf)| ModeInfo { reference: is_ref, ..mode_with(&lin.system, l, pf) })
        .collect()
}

/// The reading of one eigenvalue `l` of a linearised system.
pub fn mode<S: SmallSignalSystem>(lin: &Linearisation<S>, l: Complex64) -> ModeInfo {
    mode_with(&lin.system, l, participation(&lin.a_pu, l))
}

/// The reading of eigenvalue `l` with its participation factors `pf`.
fn mode_with<S: SmallSignalSystem>(sys: &S, l: Complex64, pf: Vec<f64>) -> ModeInfo {
    let (freq_hz, natural_hz, damping) = mode_reading(l);
    let participation_by_device = by_device(sys, &pf);
    let mut named: Vec<(String, f64)> = sys.state_names().iter().cloned().zip(pf).collect();
    named.sort_by(|a, b| b.1.total_cmp(&a.1));
    ModeInfo {
        eigenvalue: [l.re, l.im],
        freq_hz,
        natural_hz,
        damping,
        participation: named,
        participation_by_device,
        reference: false,
    }
}

/// Participation factors `pf` (one per state) summed per owner: each device
/// by name, then [`NETWORK_OWNER`]; largest first.
pub fn by_device<S: SmallSignalSystem>(sys: &S, pf: &[f64]) -> Vec<(String, f64)> {
    let mut sums: Vec<(String, f64)> = sys.device_names().into_iter().map(|d| (d, 0.0)).collect();
    sums.push((NETWORK_OWNER.into(), 0.0));
    let last = sums.len() - 1;
    for (o, p) in sys.owners().iter().zip(pf) {
        match o {
            Owner::Device(k) => sums[*k].1 += p,
            Owner::Network => sums[last].1 += p,
        }
    }
    sums.sort_by(|a, b| b.1.total_cmp(&a.1));
    sums
}

/// The rightmost eigenvalue (largest real part; the one with `Im >= 0` of a
/// pair).
pub fn rightmost(eigs: &[Complex64]) -> Option<Complex64> {
    eigs.iter().copied().max_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)))
}
