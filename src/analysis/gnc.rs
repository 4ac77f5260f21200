//! Impedance-based stability: the generalised Nyquist criterion (GNC) for
//! the device (port model of `admittance`) in series with the RL line.
//!
//! # The loop
//! Device: `dx/dt = A x + B i_g`, `v = C x`, so `v = -Z(s) i_g` with
//! `Z = -C (sI - A)^-1 B` (load convention). Line: `v = Zg(s) i_g` (the
//! infinite bus is a small-signal short). The closed-loop state matrix is
//! `[[A, B], [B_g C, A_g]]` with `Zg(s) = Lg (sI - A_g)`, `B_g = I / Lg`,
//! and the Schur complement gives the exact identity
//!
//! `det(sI - A_cl) = det(sI - A) det(sI - A_g) det(I + L(s))`,
//! `L(s) = Z(s) Zg(s)^-1` (device impedance over grid impedance).
//!
//! So the return ratio used here is `L = Z Zg^-1`. Its open-loop poles are
//! exactly the eigenvalues of the device's own `A` (current-terminated
//! device) and the zeros of `det Zg` (`-Rg/Lg +- j w0`, stable when
//! `Rg > 0`); the identity holds even if some device modes do not show at
//! the port, so `P` = RHP eigenvalues of `A` plus RHP zeros of `det Zg` is
//! exact. `L` is strictly proper (`Z ~ 1/(s Cf)`, `Zg^-1 ~ 1/(s Lg)`), so
//! `det(I + L) -> 1` on the large semicircle and only the axis counts.
//! The common form `Zg Y` (grid impedance times device admittance) has the
//! reciprocal eigenvalues, `eig(Zg Y) = 1 / eig(Z Zg^-1)`, and different open-loop
//! poles (the zeros of `Z`); it is not used for the count.
//!
//! # The count
//! `F(s) = det(I + L(s)) = det(Zg + Z) / det(Zg)` along `s = sigma0 + j w`,
//! `w` from `-W` to `+W` (dq frame; the 2x2 dq model is real, so
//! `F(sigma0 - j w) = conj F(sigma0 + j w)` and the net phase change is
//! twice that over `[0, W]`). Clockwise encirclements of the origin
//! `N = -(phase change) / 2 pi`, closed-loop RHP poles `Z = N + P`; stable
//! iff `Z = 0`. Equivalent to counting encirclements of `-1` by the
//! eigenloci of `L`. The phase is tracked by adaptive bisection: an
//! interval is split until the chord `|F_b - F_a|` is below
//! `CHORD * min(|F_a|, |F_b|)`, which bounds the phase step by ~17 degrees
//! and cannot miss a loop around the origin. `sigma0` is 0 unless an
//! open-loop pole lies within a tolerance of the axis (integrators often
//! give exact zeros); then the contour is moved by the smallest power-of-two
//! multiple of the tolerance that clears every open-loop pole, and the
//! result reports it.

use super::admittance::{device_admittance, AdmittanceError, DeviceAdmittance};
use super::eigen::eigenvalues;
use super::port::{det2, Workspace};
use crate::model::params::Params;
use nalgebra::Matrix2;
use num_complex::Complex64;
use std::f64::consts::PI;
use std::fmt;

/// Chord-to-radius ratio below which an interval's phase step is accepted.
pub const CHORD: f64 = 0.3;
/// Default number of initial frequencies on `[0, W]`.
pub const DEFAULT_POINTS: usize = 400;
/// Largest bisection depth of one initial interval.
const MAX_DEPTH: u32 = 60;
/// Cap on evaluations of `F` in one check.
const MAX_EVALS: usize = 200_000;
/// `||L(j W)||` (largest entry magnitude) required at the top frequency.
const L_AT_TOP: f64 = 0.02;

/// Why the GNC check could not give a verdict.
#[derive(Clone, Debug, PartialEq)]
pub enum GncError {
    /// The port model could not be built or evaluated.
    Admittance(AdmittanceError),
    /// The device's open-loop eigenvalues could not be computed.
    Eigen(String),
    /// `F` is zero or singular on the contour at `s` (1/s): a closed-loop pole
    /// sits on the axis (marginal case), or the refinement budget ran out.
    Inconclusive { s: [f64; 2], reason: String },
}

impl fmt::Display for GncError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GncError::Admittance(e) => write!(f, "{e}"),
            GncError::Eigen(m) => write!(f, "open-loop eigenvalues: {m}"),
            GncError::Inconclusive { s, reason } => {
                write!(f, "Nyquist count inconclusive near s = {:.4e} {:+.4e}j 1/s: {reason}", s[0], s[1])
            }
        }
    }
}

impl std::error::Error for GncError {}

impl From<AdmittanceError> for GncError {
    fn from(e: AdmittanceError) -> Self {
        GncError::Admittance(e)
    }
}

/// One contour point: `w` (rad/s, dq frame), `F = det(I + L)`, and the two
/// eigenvalues of `L(sigma0 + j w)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocusPoint {
    /// rad/s.
    pub w: f64,
    /// `det(I + L)`.
    pub f: Complex64,
    /// Eigenvalues of `L = Z Zg^-1` (dimensionless).
    pub eig: [Complex64; 2],
}

/// The verdict and the pieces of the count.
#[derive(Clone, Debug, PartialEq)]
pub struct GncResult {
    /// Open-loop RHP poles (device `A` and `det Zg` zeros right of `sigma0`).
    pub p: usize,
    /// Clockwise encirclements of the origin by `det(I + L)` (of `-1` by the eigenloci).
    pub n: i64,
    /// Closed-loop poles right of the contour, `Z = N + P`.
    pub z: i64,
    /// `Z == 0`.
    pub stable: bool,
    /// Real part of the contour, 1/s (0 unless moved off an open-loop pole).
    pub sigma0: f64,
    /// Top of the contour, rad/s.
    pub w_max: f64,
    /// Net phase change of `F` over `w` in `[-W, W]`, rad.
    pub phase_change: f64,
    /// Contour points on `w >= 0`, ascending, after refinement (the mirror
    /// `w -> -w` has the conjugate values).
    pub locus: Vec<LocusPoint>,
}

/// The loop `L(s) = Z(s) Zg(s)^-1`, and `det(I + L)`.
pub fn loop_gain(dev: &DeviceAdmittance, s: Complex64, ws: &mut Workspace) -> Option<(Matrix2<Complex64>, Complex64)> {
    let z = dev.impedance_grid(s, ws).ok()?;
    let zg = dev.grid_impedance(s);
    let yg = super::port::inverse2(&zg)?;
    let l = z * yg;
    let f = det2(&(Matrix2::identity() + l));
    (f.re.is_finite() && f.im.is_finite()).then_some((l, f))
}

/// Eigenvalues of a complex 2x2 matrix.
pub fn eig2(m: &Matrix2<Complex64>) -> [Complex64; 2] {
    let half_tr = (m[(0, 0)] + m[(1, 1)]) * 0.5;
    let root = (half_tr * half_tr - det2(m)).sqrt();
    [half_tr + root, half_tr - root]
}

/// Open-loop poles of `L`: eigenvalues of the device `A` and the two zeros
/// of `det Zg`, 1/s.
pub fn open_loop_poles(dev: &DeviceAdmittance) -> Result<Vec<Complex64>, GncError> {
    let mut poles = eigenvalues(&dev.port.a_scaled).map_err(|e| GncError::Eigen(e.to_string()))?;
    let line = dev.system.params.line;
    let w0 = dev.base().w0;
    let re = -line.rg / line.lg;
    poles.push(Complex64::new(re, w0));
    poles.push(Complex64::new(re, -w0));
    Ok(poles)
}

/// Picks `sigma0`: 0, or the smallest `+-2^k tol` clearing every pole by `tol`.
fn contour_shift(poles: &[Complex64], tol: f64) -> f64 {
    let clear = |s: f64| poles.iter().all(|p| (p.re - s).abs() > tol);
    if clear(0.0) {
        return 0.0;
    }
    let mut k = 2.0;
    for _ in 0..40 {
        for s in [-k * tol, k * tol] {
            if clear(s) {
                return s;
            }
        }
        k *= 2.0;
    }
    -k * tol
}

/// The GNC check at `params` with `n_points` initial frequencies.
pub fn gnc(params: &Params, n_points: usize) -> Result<GncResult, GncError> {
    let dev = device_admittance(params)?;
    gnc_device(&dev, n_points)
}

/// The GNC check of an already linearised device.
pub fn gnc_device(dev: &DeviceAdmittance, n_points: usize) -> Result<GncResult, GncError> {
    let poles = open_loop_poles(dev)?;
    let mut ws = Workspace::default();
    gnc_count(&poles, n_points, |s| loop_gain(dev, s, &mut ws))
}

/// The count for any loop: `poles` are the open-loop poles of `L` (1/s),
/// `loop_at(s)` gives `L(s)` and `det(I + L(s))`, `None` where it cannot
/// be evaluated. The device-and-line check and the network check at a bus
/// (`L = Z_device Y_rest`) both use it.
pub fn gnc_count<E>(poles: &[Complex64], n_points: usize, mut loop_at: E) -> Result<GncResult, GncError>
where
    E: FnMut(Complex64) -> Option<(Matrix2<Complex64>, Complex64)>,
{
    let scale = poles.iter().map(|p| p.norm()).fold(1.0, f64::max);
    let sigma0 = contour_shift(poles, 1e-8 * scale);
    let p = poles.iter().filter(|l| l.re > sigma0).count();
    let mut eval = |w: f64| -> Result<LocusPoint, GncError> {
        let s = Complex64::new(sigma0, w);
        let bad = |reason: &str| GncError::Inconclusive { s: [s.re, s.im], reason: reason.into() };
        let (l, f) = loop_at(s).ok_or_else(|| bad("an open-loop pole sits on the contour"))?;
        if f.norm() == 0.0 {
            return Err(bad("det(I + L) = 0: a closed-loop pole sits on the contour"));
        }
        Ok(LocusPoint { w, f, eig: eig2(&l) })
    };
    // Top of the contour: well above every pole, and where L is small.
    let mut w_max = (20.0 * scale).max(2.0 * PI * 5e3);
    let mut top = eval(w_max)?;
    let mut tries = 0;
    while top.eig.iter().map(|e| e.norm()).fold(0.0, f64::max) > L_AT_TOP && tries < 20 {
        w_max *= 4.0;
        top = eval(w_max)?;
        tries += 1;
    }
    let n = n_points.clamp(8, 1_000_000);
    let w_lo = 1e-3 * 2.0 * PI;
    let (a, b) = (w_lo.ln(), w_max.ln());
    let mut ws_init: Vec<f64> = vec![0.0];
    ws_init.extend((0..n - 1).map(|i| (a + (b - a) * i as f64 / (n - 2) as f64).exp()));
    let mut locus: Vec<LocusPoint> = Vec::with_capacity(2 * n);
    let mut phase = 0.0;
    let mut evals = 0usize;
    let mut prev = eval(0.0)?;
    locus.push(prev);
    for &w in &ws_init[1..] {
        let next = eval(w)?;
        refine(&mut eval, prev, next, 0, &mut locus, &mut phase, &mut evals)?;
        prev = next;
    }
    let phase_change = 2.0 * phase;
    let turns = -phase_change / (2.0 * PI);
    let n_cw = turns.round();
    if (turns - n_cw).abs() > 0.05 {
        let s = [sigma0, w_max];
        return Err(GncError::Inconclusive { s, reason: format!("the phase change is not a whole turn ({turns:.3})") });
    }
    let z = n_cw as i64 + p as i64;
    Ok(GncResult { p, n: n_cw as i64, z, stable: z == 0, sigma0, w_max, phase_change, locus })
}

/// Adds the phase step from `a` to `b`, bisecting while the chord is long.
fn refine<E>(
    eval: &mut E,
    a: LocusPoint,
    b: LocusPoint,
    depth: u32,
    locus: &mut Vec<LocusPoint>,
    phase: &mut f64,
    evals: &mut usize,
) -> Result<(), GncError>
where
    E: FnMut(f64) -> Result<LocusPoint, GncError>,
{
    let chord = (b.f - a.f).norm();
    if chord <= CHORD * a.f.norm().min(b.f.norm()) {
        *phase += (b.f / a.f).arg();
        locus.push(b);
        return Ok(());
    }
    *evals += 1;
    if depth >= MAX_DEPTH || *evals > MAX_EVALS {
        return Err(GncError::Inconclusive {
            s: [0.0, a.w],
            reason: "det(I + L) changes too fast: a pole sits (nearly) on the contour".into(),
        });
    }
    let mid = eval(0.5 * (a.w + b.w))?;
    refine(eval, a, mid, depth + 1, locus, phase, evals)?;
    refine(eval, mid, b, depth + 1, locus, phase, evals)
}
