//! A stiff ODE integrator for `dx/dt = f(x)`: the L-stable Rosenbrock-W
//! method ROS34PW2 (Rang & Angermann 2005; 4 stages, order 3, embedded
//! order-2 error estimate, stiffly accurate) with adaptive steps and cubic
//! Hermite dense output.
//!
//! Why this method. The inverter model is stiff: the delay states sit at
//! `2/Td` (27 000 rad/s at 75 us), the LC filter resonates near 0.5-1 kHz,
//! but the dynamics of interest are 1-40 Hz over seconds. An explicit method
//! would be held to ~10 us steps by stability alone; an L-stable
//! linearly-implicit method steps at ~0.1-1 ms once the fast transient has
//! died, and L-stability damps the stiff modes instead of letting them
//! ring. A *W*-method keeps its order with any approximation of the
//! Jacobian, so the exact complex-step Jacobian
//! ([`crate::analysis::linearise::jacobian`]) is computed only every few
//! dozen steps and the LU of `I/(h gamma) - J` is reused while `h` is kept
//! (a small step-size hysteresis). Each step then costs four evaluations of
//! `f` and four triangular solves. No Newton iteration, so no convergence
//! control to tune.
//!
//! Pure Rust, no clocks, no threads: runs unchanged on wasm32.

use crate::analysis::linearise::jacobian;
use crate::model::Dynamics;
use nalgebra::DVector;
use std::fmt;

/// Step control and tolerances.
#[derive(Clone, Debug, PartialEq)]
pub struct IntegratorOptions {
    /// Relative tolerance (dimensionless).
    pub rtol: f64,
    /// Absolute tolerance per state, in the state's own unit (A, V, rad/s,
    /// rad, ...). Length = number of states.
    pub atol: Vec<f64>,
    /// First step size, s.
    pub h_init: f64,
    /// Largest step size, s.
    pub h_max: f64,
    /// A step below `h_min * max(1, |t|)` (s) means the step size collapsed.
    pub h_min: f64,
    /// Cap on attempted steps (accepted + rejected).
    pub max_steps: usize,
    /// Accepted steps between two Jacobian evaluations.
    pub jacobian_every: usize,
}

impl IntegratorOptions {
    /// Tolerance `tol` relative, and `tol * scale_i` absolute per state.
    pub fn with_scales(tol: f64, scales: &[f64]) -> IntegratorOptions {
        IntegratorOptions {
            rtol: tol,
            atol: scales.iter().map(|s| tol * s).collect(),
            h_init: 1e-6,
            h_max: 1e-2,
            h_min: 1e-13,
            max_steps: 500_000,
            jacobian_every: 40,
        }
    }
}

/// Why an integration stopped early.
#[derive(Clone, Debug, PartialEq)]
pub enum IntegratorError {
    /// Options that cannot work (named, with the reason).
    BadOption { name: &'static str, reason: String },
    /// The initial state or its derivative is not finite.
    NonFiniteStart,
    /// The step size fell below `h_min` at time `t` (s): the solution is
    /// singular or blowing up there.
    StepSizeCollapse { t: f64, h: f64 },
    /// `max_steps` attempted steps were used up at time `t` (s).
    StepLimit { t: f64, steps: usize },
}

impl fmt::Display for IntegratorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IntegratorError::BadOption { name, reason } => write!(f, "integrator option {name}: {reason}"),
            IntegratorError::NonFiniteStart => write!(f, "the initial state or its derivative is not finite"),
            IntegratorError::StepSizeCollapse { t, h } => {
                write!(f, "the step size collapsed to {h:.3e} s at t = {t:.6} s")
            }
            IntegratorError::StepLimit { t, steps } => write!(f, "gave up after {steps} steps at t = {t:.6} s"),
        }
    }
}

impl std::error::Error for IntegratorError {}

/// Work counters of one integration.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Stats {
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Evaluations of `f` (Jacobians not included).
    pub rhs: usize,
    /// Complex-step Jacobians.
    pub jacobians: usize,
    /// LU factorisations of `I/(h gamma) - J`.
    pub factorisations: usize,
}

impl std::ops::AddAssign for Stats {
    fn add_assign(&mut self, o: Stats) {
        self.accepted += o.accepted;
        self.rejected += o.rejected;
        self.rhs += o.rhs;
        self.jacobians += o.jacobians;
        self.factorisations += o.factorisations;
    }
}

/// One accepted step `[t0, t1]` with the states and derivatives at both
/// ends, enough for cubic Hermite interpolation inside it.
#[derive(Debug)]
pub struct StepRecord<'a> {
    /// Start of the step, s.
    pub t0: f64,
    /// End of the step, s.
    pub t1: f64,
    /// State at `t0` (the system's units).
    pub y0: &'a [f64],
    /// `f(y0)`, state units per s.
    pub f0: &'a [f64],
    /// State at `t1`.
    pub y1: &'a [f64],
    /// `f(y1)`, state units per s.
    pub f1: &'a [f64],
}

impl StepRecord<'_> {
    /// The state at `t` in `[t0, t1]` by cubic Hermite interpolation
    /// (third order, matching the method).
    pub fn interpolate(&self, t: f64, out: &mut [f64]) {
        let h = self.t1 - self.t0;
        let s = if h > 0.0 { ((t - self.t0) / h).clamp(0.0, 1.0) } else { 1.0 };
        let s2 = s * s;
        let s3 = s2 * s;
        let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
        let h10 = (s3 - 2.0 * s2 + s) * h;
        let h01 = -2.0 * s3 + 3.0 * s2;
        let h11 = (s3 - s2) * h;
        for (i, o) in out.iter_mut().enumerate() {
            *o = h00 * self.y0[i] + h10 * self.f0[i] + h01 * self.y1[i] + h11 * self.f1[i];
        }
    }
}

/// What the step callback wants next.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Flow {
    /// Go on integrating.
    Continue,
    /// End the integration after this step.
    Stop,
}

/// Where an integration ended.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// Final time, s (`t_end`, or where the callback stopped).
    pub t: f64,
    /// Final state.
    pub y: Vec<f64>,
    /// Last step size the controller proposed, s (a good first step for a
    /// continuation).
    pub h_next: f64,
    /// Work done.
    pub stats: Stats,
}

/// ROS34PW2 in the transformed form of Hairer & Wanner (IV.7.25):
/// `(I/(h gamma) - J) u_i = f(y + sum a_ij u_j) + sum (c_ij / h) u_j`,
/// `y1 = y + sum m_i u_i`, error `sum e_i u_i`.
struct Tableau {
    gamma: f64,
    a: [[f64; 4]; 4],
    c: [[f64; 4]; 4],
    m: [f64; 4],
    e: [f64; 4],
}

/// The coefficients as published (alpha, Gamma, b, b-hat), transformed.
#[allow(clippy::needless_range_loop)] // triangular index arithmetic
fn ros34pw2() -> Tableau {
    let g = 4.358_665_215_084_59e-1;
    let alpha = [
        [0.0; 4],
        [8.717_330_430_169_18e-1, 0.0, 0.0, 0.0],
        [8.445_706_001_536_942e-1, -1.129_906_423_648_418_5e-1, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
    ];
    let gam = [
        [g, 0.0, 0.0, 0.0],
        [-8.717_330_430_169_18e-1, g, 0.0, 0.0],
        [-9.033_805_701_304_408e-1, 5.418_067_238_809_533e-2, g, 0.0],
        [2.421_238_070_609_534_6e-1, -1.223_250_583_904_514_7, 5.452_602_553_351_021e-1, g],
    ];
    let b = [2.421_238_070_609_534_6e-1, -1.223_250_583_904_514_7, 1.545_260_255_335_102, g];
    let bhat = [3.781_090_314_581_937e-1, -9.604_229_221_242_318e-2, 0.5, 2.179_332_607_542_295e-1];
    // Inverse of the lower-triangular Gamma by forward substitution.
    let mut inv = [[0.0; 4]; 4];
    for j in 0..4 {
        for i in j..4 {
            let mut s = if i == j { 1.0 } else { 0.0 };
            for k in j..i {
                s -= gam[i][k] * inv[k][j];
            }
            inv[i][j] = s / gam[i][i];
        }
    }
    let mut a = [[0.0; 4]; 4];
    let mut c = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..i {
            a[i][j] = (0..4).map(|k| alpha[i][k] * inv[k][j]).sum();
            c[i][j] = -inv[i][j];
        }
    }
    let mut m = [0.0; 4];
    let mut e = [0.0; 4];
    for j in 0..4 {
        m[j] = (0..4).map(|k| b[k] * inv[k][j]).sum();
        e[j] = m[j] - (0..4).map(|k| bhat[k] * inv[k][j]).sum::<f64>();
    }
    Tableau { gamma: g, a, c, m, e }
}

fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// Integrates `sys` from `(t0, y0)` to `t_end`, calling `on_step` after
/// every accepted step (for output and divergence checks; it may stop the
/// run). Never panics on bad input: options and non-finite states are
/// reported as [`IntegratorError`].
#[allow(clippy::needless_range_loop)] // stage sums over several arrays
pub fn integrate<D, F>(
    sys: &D,
    t0: f64,
    y0: &[f64],
    t_end: f64,
    opts: &IntegratorOptions,
    mut on_step: F,
) -> Result<Outcome, IntegratorError>
where
    D: Dynamics,
    F: FnMut(&StepRecord<'_>) -> Flow,
{
    let n = sys.dim();
    check_options(n, t0, y0, t_end, opts)?;
    let tab = ros34pw2();
    let mut stats = Stats::default();
    let mut t = t0;
    let mut y = y0.to_vec();
    let mut f0 = vec![0.0; n];
    sys.rhs(&y, &mut f0);
    stats.rhs += 1;
    if !all_finite(&y) || !all_finite(&f0) {
        return Err(IntegratorError::NonFiniteStart);
    }
    let mut jac = jacobian(sys, &y);
    stats.jacobians += 1;
    let mut jac_age = 0usize;
    let mut lu: Option<nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>> = None;
    let mut lu_h = f64::NAN;

    let mut h = opts.h_init.min(opts.h_max);
    let mut u: Vec<DVector<f64>> = (0..4).map(|_| DVector::zeros(n)).collect();
    let mut ys = vec![0.0; n];
    let mut fs = vec![0.0; n];
    let mut y1 = vec![0.0; n];
    let mut f1 = vec![0.0; n];
    let mut last_rejected = false;
    let mut attempts = 0usize;

    while t < t_end {
        if attempts >= opts.max_steps {
            return Err(IntegratorError::StepLimit { t, steps: attempts });
        }
        attempts += 1;
        let remaining = t_end - t;
        // Land exactly on t_end; avoid a sliver of a last step.
        let h_try = if remaining <= 1.05 * h { remaining } else { h };
        if h_try < opts.h_min * t.abs().max(1.0) && remaining > h_try {
            return Err(IntegratorError::StepSizeCollapse { t, h: h_try });
        }
        if lu.is_none() || lu_h != h_try {
            let mut w = -jac.clone();
            let d = 1.0 / (h_try * tab.gamma);
            for i in 0..n {
                w[(i, i)] += d;
            }
            lu = Some(w.lu());
            lu_h = h_try;
            stats.factorisations += 1;
        }
        let lu_ref = lu.as_ref().expect("factorised just above");

        // Stages.
        let mut ok = true;
        for i in 0..4 {
            if i == 0 {
                fs.copy_from_slice(&f0);
            } else {
                ys.copy_from_slice(&y);
                for j in 0..i {
                    let a = tab.a[i][j];
                    if a != 0.0 {
                        for (k, v) in ys.iter_mut().enumerate() {
                            *v += a * u[j][k];
                        }
                    }
                }
                sys.rhs(&ys, &mut fs);
                stats.rhs += 1;
            }
            let (done, rest) = u.split_at_mut(i);
            let ui = &mut rest[0];
            for k in 0..n {
                let mut v = fs[k];
                for (j, uj) in done.iter().enumerate() {
                    v += tab.c[i][j] / h_try * uj[k];
                }
                ui[k] = v;
            }
            if !lu_ref.solve_mut(ui) || !ui.iter().all(|x| x.is_finite()) {
                ok = false;
                break;
            }
        }

        let mut err = f64::INFINITY;
        if ok {
            let mut acc = 0.0;
            for k in 0..n {
                let mut yk = y[k];
                let mut ek = 0.0;
                for (i, ui) in u.iter().enumerate() {
                    yk += tab.m[i] * ui[k];
                    ek += tab.e[i] * ui[k];
                }
                y1[k] = yk;
                let sc = opts.atol[k] + opts.rtol * y[k].abs().max(yk.abs());
                acc += (ek / sc) * (ek / sc);
            }
            err = (acc / n as f64).sqrt();
            if err.is_finite() {
                sys.rhs(&y1, &mut f1);
                stats.rhs += 1;
                if !all_finite(&f1) {
                    err = f64::INFINITY;
                }
            } else {
                err = f64::INFINITY;
            }
        }

        if err <= 1.0 {
            stats.accepted += 1;
            let rec = StepRecord { t0: t, t1: t + h_try, y0: &y, f0: &f0, y1: &y1, f1: &f1 };
            let flow = on_step(&rec);
            t = if h_try == remaining { t_end } else { t + h_try };
            std::mem::swap(&mut y, &mut y1);
            std::mem::swap(&mut f0, &mut f1);
            let mut fac = (0.9 * err.max(1e-10).powf(-1.0 / 3.0)).clamp(0.2, 5.0);
            if last_rejected {
                fac = fac.min(1.0);
            }
            // Hysteresis: keep h (and its LU) for modest proposed growth.
            let proposed = h_try * fac;
            if h_try >= h && (1.0..=1.3).contains(&fac) {
                // h unchanged
            } else if h_try < h && proposed <= h {
                // A step shortened to land on t_end: keep the old h.
            } else {
                h = proposed.min(opts.h_max);
            }
            last_rejected = false;
            jac_age += 1;
            if flow == Flow::Stop {
                return Ok(Outcome { t, y, h_next: h, stats });
            }
            if jac_age >= opts.jacobian_every {
                jac = jacobian(sys, &y);
                stats.jacobians += 1;
                jac_age = 0;
                lu = None;
            }
        } else {
            stats.rejected += 1;
            let fac = if err.is_finite() { (0.9 * err.powf(-1.0 / 3.0)).clamp(0.1, 0.9) } else { 0.1 };
            h = h_try * fac;
            last_rejected = true;
            if jac_age > 0 {
                jac = jacobian(sys, &y);
                stats.jacobians += 1;
                jac_age = 0;
                lu = None;
            }
            if h < opts.h_min * t.abs().max(1.0) {
                return Err(IntegratorError::StepSizeCollapse { t, h });
            }
        }
    }
    Ok(Outcome { t, y, h_next: h, stats })
}

fn check_options(n: usize, t0: f64, y0: &[f64], t_end: f64, o: &IntegratorOptions) -> Result<(), IntegratorError> {
    let bad = |name, reason: &str| Err(IntegratorError::BadOption { name, reason: reason.to_string() });
    if y0.len() != n {
        return bad("y0", "length differs from the number of states");
    }
    if o.atol.len() != n {
        return bad("atol", "length differs from the number of states");
    }
    if !(o.rtol > 0.0 && o.rtol < 1.0) {
        return bad("rtol", "must be in (0, 1)");
    }
    if !o.atol.iter().all(|a| *a > 0.0 && a.is_finite()) {
        return bad("atol", "every entry must be positive and finite");
    }
    if !(o.h_init > 0.0 && o.h_max > 0.0 && o.h_min > 0.0 && o.h_init.is_finite() && o.h_max.is_finite()) {
        return bad("h_init/h_max/h_min", "must be positive and finite");
    }
    if o.jacobian_every == 0 {
        return bad("jacobian_every", "must be at least 1");
    }
    if !(t0.is_finite() && t_end.is_finite() && t_end >= t0) {
        return bad("t_end", "must be finite and not before t0");
    }
    Ok(())
}
