//! Virtual frequency scan: the admittance measured on the NONLINEAR model.
//!
//! A small sinusoidal current `i_inj = eps e_k cos(w t)` (dq frame of the
//! steady-state PCC voltage, `k` = d or q, `eps` a fraction of rated
//! current) is injected into the PCC node of the full closed loop (device,
//! line and infinite bus). The device then sees the port current
//! `i_g - i_inj` leaving it. Time is appended as a state (`dt/dt = 1`), so
//! the forced system is autonomous and runs through the same stiff
//! integrator as the time-domain runs ([`super::integrator`], ROS34PW2).
//! After a settling time (from the slowest closed-loop decay rate: the
//! starting transient must have died to ~1e-4), the Fourier component at
//! `w` of the PCC voltage and of the current into the device
//! (`i_inj - i_g`, load convention) is taken over a whole number of
//! periods, after removing the mean and linear trend. Two runs (d and q)
//! give the 2x2 `V` and `I`, and `Y_scan = I V^-1` (S, PCC-voltage frame),
//! to lay over [`super::admittance`].
//!
//! Second-order distortion lands at 0 and `2w`, not at `w`; the error at
//! `w` is third order in `eps` (1e-4 relative for `eps` = 1 %).

use super::admittance::{complex_vector, rotation};
use super::integrator::{integrate, Flow, IntegratorError, IntegratorOptions};
use super::modal::closed_loop_eigenvalues;
use super::port::inverse2;
use crate::model::error::ModelError;
use crate::model::operating_point::solve;
use crate::model::params::Params;
use crate::model::plant::line_rhs;
use crate::model::{Dynamics, InverterSystem, Scalar};
use nalgebra::Matrix2;
use num_complex::Complex64;
use std::f64::consts::PI;
use std::fmt;

/// Scan settings.
#[derive(Clone, Debug, PartialEq)]
pub struct ScanOptions {
    /// Injection amplitude, fraction of rated dq current (pu).
    pub amplitude_pu: f64,
    /// Integrator tolerance (relative; absolute `tol * state scale`).
    pub tol: f64,
    /// Settling time before the analysis window, s; `None`: from the
    /// slowest closed-loop decay rate, `ln(1e4) / sigma`, within `[0.2, 20]` s.
    pub settle_s: Option<f64>,
    /// Shortest analysis window, s (rounded up to whole periods, at least 4).
    pub window_s: f64,
    /// Samples per period of the injection in the window.
    pub samples_per_period: usize,
}

impl Default for ScanOptions {
    fn default() -> Self {
        ScanOptions { amplitude_pu: 0.01, tol: 1e-5, settle_s: None, window_s: 0.2, samples_per_period: 64 }
    }
}

/// Why a scan failed.
#[derive(Clone, Debug, PartialEq)]
pub enum ScanError {
    /// No operating point or model.
    Model(ModelError),
    /// The eigenvalues of the closed loop could not be computed.
    Analysis(String),
    /// The closed loop is not asymptotically stable: no periodic steady
    /// state to measure. Carries the largest real part, 1/s.
    Unstable { max_re: f64 },
    /// Frequency not usable (0, not finite, or above 1e5 Hz), Hz.
    BadFrequency { f_hz: f64 },
    /// An option out of range.
    BadOption { name: &'static str, reason: String },
    /// The integration failed.
    Integrator(IntegratorError),
    /// The measured voltage responses are (numerically) dependent.
    Singular { f_hz: f64 },
}

impl fmt::Display for ScanError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ScanError::Model(e) => write!(f, "{e}"),
            ScanError::Analysis(e) => write!(f, "{e}"),
            ScanError::Unstable { max_re } => write!(
                f,
                "the closed loop is unstable (max Re lambda = {max_re:.4} 1/s): no periodic steady state to scan"
            ),
            ScanError::BadFrequency { f_hz } => {
                write!(f, "scan frequency {f_hz} Hz: must be finite, non-zero, |f| <= 1e5")
            }
            ScanError::BadOption { name, reason } => write!(f, "scan option {name}: {reason}"),
            ScanError::Integrator(e) => write!(f, "scan run: {e}"),
            ScanError::Singular { f_hz } => write!(f, "scan at {f_hz} Hz: the voltage responses are singular"),
        }
    }
}

impl std::error::Error for ScanError {}

impl From<ModelError> for ScanError {
    fn from(e: ModelError) -> Self {
        ScanError::Model(e)
    }
}

/// One measured frequency.
#[derive(Clone, Debug, PartialEq)]
pub struct ScanPoint {
    /// dq-frame frequency, Hz.
    pub f_hz: f64,
    /// Measured `Y_dq`, PCC-voltage frame, S.
    pub y_dq: Matrix2<Complex64>,
    /// `Y+`, S.
    pub y_plus: Complex64,
    /// `Y-`, S.
    pub y_minus: Complex64,
    /// Settling time used, s.
    pub settle_s: f64,
    /// Periods in the analysis window.
    pub periods: usize,
    /// Accepted integrator steps over both runs.
    pub steps: usize,
}

/// The closed loop with a current injected into the PCC node, time as the
/// last state. States: the deviation `z = x - x0` from the equilibrium
/// (units of `InverterSystem`'s states), then `t` (s). Integrating the
/// deviation lets the error control act on the small response itself.
pub struct Injected<'a> {
    /// The closed loop.
    pub sys: &'a InverterSystem,
    /// Its equilibrium.
    pub x0: &'a [f64],
    /// Injection amplitude in the grid frame, A.
    pub amp: [f64; 2],
    /// Injection angular frequency, rad/s.
    pub w: f64,
}

impl Dynamics for Injected<'_> {
    fn dim(&self) -> usize {
        self.sys.layout.n + 1
    }

    fn rhs<T: Scalar>(&self, z: &[T], dx: &mut [T]) {
        let n = self.sys.layout.n;
        let c = (z[n] * self.w).cos();
        let x: Vec<T> = z[..n].iter().zip(self.x0).map(|(&zi, &xi)| zi + xi).collect();
        let ig = [x[n - 2], x[n - 1]];
        self.sys.device_rhs(&x, [ig[0] - c * self.amp[0], ig[1] - c * self.amp[1]], &mut dx[..n]);
        let p = &self.sys.params;
        let vc = self.sys.pcc_voltage_grid(&x);
        let d = line_rhs(&p.line, p.base.w0, p.base.vdq, vc, ig);
        dx[n - 2] = d[0];
        dx[n - 1] = d[1];
        dx[n] = T::cst(1.0);
    }
}

fn check(opts: &ScanOptions) -> Result<(), ScanError> {
    let bad = |name, reason: &str| Err(ScanError::BadOption { name, reason: reason.into() });
    if !(opts.amplitude_pu > 0.0 && opts.amplitude_pu <= 0.2) {
        return bad("amplitude_pu", "must be in (0, 0.2]");
    }
    if !(opts.tol >= 1e-13 && opts.tol <= 1e-3) {
        return bad("tol", "must be in [1e-13, 1e-3]");
    }
    if let Some(s) = opts.settle_s {
        if !(s.is_finite() && (0.0..=100.0).contains(&s)) {
            return bad("settle_s", "must be in [0, 100] s");
        }
    }
    if !(opts.window_s.is_finite() && opts.window_s > 0.0 && opts.window_s <= 100.0) {
        return bad("window_s", "must be in (0, 100] s");
    }
    if !(8..=4096).contains(&opts.samples_per_period) {
        return bad("samples_per_period", "must be in 8..=4096");
    }
    Ok(())
}

/// Scans the admittance at each of `freqs` (dq-frame Hz, non-zero; a
/// negative `f` is the conjugate of `|f|`).
pub fn scan(params: &Params, freqs: &[f64], opts: &ScanOptions) -> Result<Vec<ScanPoint>, ScanError> {
    check(opts)?;
    for &f in freqs {
        if !(f.is_finite() && f != 0.0 && f.abs() <= 1e5) {
            return Err(ScanError::BadFrequency { f_hz: f });
        }
    }
    let (sys, x0, op) = solve(params)?;
    let eigs = closed_loop_eigenvalues(params).map_err(|e| ScanError::Analysis(e.to_string()))?;
    let max_re = eigs.iter().map(|l| l.re).fold(f64::NEG_INFINITY, f64::max);
    if max_re.is_nan() || max_re >= 0.0 {
        return Err(ScanError::Unstable { max_re });
    }
    let settle = opts.settle_s.unwrap_or_else(|| ((1e4f64).ln() / -max_re).clamp(0.2, 20.0));
    let r = rotation(op.delta);
    freqs
        .iter()
        .map(|&f| {
            let mut pt = scan_one(&sys, &x0, &r, f.abs(), settle, opts)?;
            if f < 0.0 {
                pt.f_hz = f;
                pt.y_dq = pt.y_dq.map(|v| v.conj());
                (pt.y_plus, pt.y_minus) = complex_vector(&pt.y_dq);
            }
            Ok(pt)
        })
        .collect()
}

fn scan_one(
    sys: &InverterSystem,
    x0: &[f64],
    r: &Matrix2<Complex64>,
    f_hz: f64,
    settle: f64,
    opts: &ScanOptions,
) -> Result<ScanPoint, ScanError> {
    let n = sys.layout.n;
    let w = 2.0 * PI * f_hz;
    let period = 1.0 / f_hz;
    let periods = ((opts.window_s / period).ceil() as usize).max(4);
    // Start the window on a whole period so the injection phase is known.
    let t_start = (settle / period).ceil() * period;
    let t_end = t_start + periods as f64 * period;
    let m = periods * opts.samples_per_period;
    let dt = (t_end - t_start) / m as f64;
    let eps = opts.amplitude_pu * sys.params.base.idq;
    // Absolute tolerances on the scale of the response, not of the states.
    let mut scales: Vec<f64> = sys.layout.scales(&sys.params).iter().map(|s| s * opts.amplitude_pu).collect();
    scales.push(period);
    let mut iopts = IntegratorOptions::with_scales(opts.tol, &scales);
    iopts.h_max = period / 16.0;
    iopts.max_steps = 5_000_000;
    let y0 = vec![0.0; n + 1];
    let mut x = vec![0.0; n];
    let mut v_cols = Matrix2::zeros();
    let mut i_cols = Matrix2::zeros();
    let mut steps = 0;
    for k in 0..2 {
        // Injection along PCC-frame axis k, expressed in the grid frame.
        let amp = [r[(0, k)].re * eps, r[(1, k)].re * eps];
        let inj = Injected { sys, x0, amp, w };
        // Fourier sums (grid frame) of v_D, v_Q, i_D, i_Q with mean and
        // trend removed afterwards: accumulate sum x, sum x tau, sum x e^{-jwt}.
        let mut acc = Accum::new(m, dt, t_start, w);
        let mut buf = vec![0.0; n + 1];
        let mut next = 0usize;
        let out = integrate(&inj, 0.0, &y0, t_end, &iopts, |rec| {
            while next < m {
                let t = t_start + (next as f64 + 0.5) * dt;
                if t > rec.t1 {
                    break;
                }
                rec.interpolate(t, &mut buf);
                // Deviations only: the equilibrium parts are constant and
                // would be removed with the mean anyway.
                for (xi, (bi, x0i)) in x.iter_mut().zip(buf.iter().zip(x0)) {
                    *xi = bi + x0i;
                }
                let v = sys.pcc_voltage_grid(&x);
                let c = (w * t).cos();
                let i_dev = [c * amp[0] - buf[n - 2], c * amp[1] - buf[n - 1]];
                acc.add(t, [v[0], v[1], i_dev[0], i_dev[1]]);
                next += 1;
            }
            Flow::Continue
        })
        .map_err(ScanError::Integrator)?;
        steps += out.stats.accepted;
        let ph = acc.phasors();
        let vg = nalgebra::Vector2::new(ph[0], ph[1]);
        let ig = nalgebra::Vector2::new(ph[2], ph[3]);
        // Into the PCC-voltage frame.
        let vp = r.transpose() * vg;
        let ip = r.transpose() * ig;
        v_cols.set_column(k, &vp);
        i_cols.set_column(k, &ip);
    }
    let vinv = inverse2(&v_cols).ok_or(ScanError::Singular { f_hz })?;
    let y_dq = i_cols * vinv;
    let (y_plus, y_minus) = complex_vector(&y_dq);
    Ok(ScanPoint { f_hz, y_dq, y_plus, y_minus, settle_s: t_start, periods, steps })
}

/// Least-squares fit of `a + b tau + c cos(wt) + d sin(wt)` to four
/// signals sampled uniformly over the window (`tau` in (-1, 1)): the
/// sinusoid is fitted jointly with the mean and trend, so neither leaks
/// into the other over a short window.
struct Accum {
    w: f64,
    t_mid: f64,
    half: f64,
    /// Normal matrix of the basis.
    g: nalgebra::Matrix4<f64>,
    /// Right-hand sides, one column per signal.
    r: nalgebra::Matrix4<f64>,
}

impl Accum {
    fn new(m: usize, dt: f64, t_start: f64, w: f64) -> Accum {
        let half = 0.5 * m as f64 * dt;
        Accum { w, t_mid: t_start + half, half, g: nalgebra::Matrix4::zeros(), r: nalgebra::Matrix4::zeros() }
    }

    fn add(&mut self, t: f64, x: [f64; 4]) {
        let tau = (t - self.t_mid) / self.half;
        let (s, c) = (self.w * t).sin_cos();
        let phi = nalgebra::Vector4::new(1.0, tau, c, s);
        self.g += phi * phi.transpose();
        for (i, xi) in x.iter().enumerate() {
            let col = phi * *xi;
            let mut rc = self.r.column_mut(i);
            rc += col;
        }
    }

    /// Complex amplitudes `X` with `x(t) ~ Re(X e^{jwt})`.
    fn phasors(&self) -> [Complex64; 4] {
        let mut out = [Complex64::new(0.0, 0.0); 4];
        if let Some(sol) = self.g.lu().solve(&self.r) {
            for (i, o) in out.iter_mut().enumerate() {
                *o = Complex64::new(sol[(2, i)], -sol[(3, i)]);
            }
        }
        out
    }
}
