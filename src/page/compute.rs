//! What the page asks of the core, per shown mode: the locus over the Zg
//! sweep with its stability boundaries, the modal reading at the current Zg
//! and the admittance curve. Only calls into [`crate::analysis`]; the page
//! calls these on its own thread, the worker's jobs ([`super::jobs`]) in
//! theirs.

use crate::analysis::admittance::{device_admittance, AdmittancePoint};
use crate::analysis::eigen::eigenvalues;
use crate::analysis::modal::{linearise, modes, Linearisation, ModeInfo};
use crate::analysis::sweep::{crossings_model, grid, sweep_model, Branch, SweepModel, ZgModel, CRITICAL_TOL};
use crate::model::params::Params;
use crate::model::small_signal::SmallSignalSystem;
use crate::model::system::InverterSystem;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// A change of stability inside the sweep range.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Crossing {
    /// pu.
    pub zg: f64,
    /// Damped frequency of the crossing mode, Hz (dq frame).
    pub freq_hz: f64,
    /// `true`: unstable for Zg above `zg` (weaker grid); `false`: below.
    pub unstable_above: bool,
    /// Top participating states of the crossing mode.
    pub states: Vec<(String, f64)>,
}

/// The locus of one mode over the sweep.
#[derive(Clone, Debug, Default)]
pub struct Locus {
    /// Zg of each sweep point, ascending, pu.
    pub zgs: Vec<f64>,
    /// Eigenvalue branches (1/s), `None` where the point did not solve.
    pub branches: Vec<Branch>,
    /// Every stability change, ascending in Zg.
    pub crossings: Vec<Crossing>,
    /// Stability at each end (`None`: did not solve).
    pub stable_ends: (Option<bool>, Option<bool>),
    /// Sweep points that did not solve, and the first reason.
    pub failed: usize,
    pub first_error: Option<String>,
}

/// The locus over `n` points of `from..to` (any order; swept ascending),
/// with every stability change bisected by the core.
pub fn locus(params: &Params, from: f64, to: f64, n: usize) -> Locus {
    locus_model(&ZgModel(params), from, to, n, CRITICAL_TOL)
}

/// [`locus`] over any swept parameter, crossings bisected to `tol` (`zgs` then holds its values): a
/// network's line reactance, a device gain, a rating.
pub fn locus_model<M: SweepModel>(m: &M, from: f64, to: f64, n: usize, tol: f64) -> Locus {
    let (lo, hi) = if from <= to { (from, to) } else { (to, from) };
    let zgs = grid(lo, hi, n.max(2));
    let sw = sweep_model(m, &zgs);
    let stab: Vec<Option<bool>> = sw.points.iter().map(|p| p.max_re().map(|r| r < 0.0)).collect();
    let failed = stab.iter().filter(|s| s.is_none()).count();
    let first_error = sw.points.iter().find_map(|p| p.eigenvalues.as_ref().err().map(|e| e.to_string()));
    // Ascending, so "loses stability" means unstable above the crossing.
    let crossings = crossings_model(m, &sw, tol)
        .into_iter()
        .map(|c| Crossing { zg: c.value, freq_hz: c.freq_hz, unstable_above: c.loses_stability, states: c.states })
        .collect();
    Locus {
        zgs,
        branches: sw.branches,
        crossings,
        stable_ends: (stab.first().copied().flatten(), stab.last().copied().flatten()),
        failed,
        first_error,
    }
}

/// The modal reading of a system at its operating point: the single
/// device at the parameters' Zg (`S` = [`InverterSystem`], its one-device
/// case) or a network at the current value of its locus parameter.
#[derive(Clone, Debug)]
pub struct Now<S: SmallSignalSystem = InverterSystem> {
    /// The linearisation the reading is of (the network view cuts its
    /// admittances from it).
    pub lin: Linearisation<S>,
    /// Every eigenvalue, 1/s.
    pub eigs: Vec<Complex64>,
    /// One per eigenvalue with `Im >= 0`, rightmost first, with participation.
    pub modes: Vec<ModeInfo>,
    /// Largest real part of the modes that count (not the reference
    /// mode), 1/s (NaN with no state).
    pub max_re: f64,
}

impl<S: SmallSignalSystem> Now<S> {
    /// The reading of `lin`: its eigenvalues and modes; the error is a
    /// sentence.
    pub fn of(lin: Linearisation<S>) -> Result<Self, String> {
        let eigs = eigenvalues(&lin.a_pu).map_err(|e| e.to_string())?;
        let modes = modes(&lin, &eigs);
        let max_re = max_re_counted(&modes);
        Ok(Now { lin, eigs, modes, max_re })
    }

    /// Every eigenvalue in the open left half plane.
    pub fn stable(&self) -> bool {
        self.max_re < 0.0
    }

    /// The least-damped mode: smallest damping ratio (ties: rightmost),
    /// not the reference mode.
    pub fn least_damped(&self) -> Option<&ModeInfo> {
        self.modes
            .iter()
            .filter(|m| !m.reference)
            .min_by(|a, b| a.damping.total_cmp(&b.damping).then(b.eigenvalue[0].total_cmp(&a.eigenvalue[0])))
    }

    /// The mode nearest `z` (either sign of Im).
    pub fn nearest(&self, z: Complex64) -> Option<&ModeInfo> {
        let zc = Complex64::new(z.re, z.im.abs());
        self.modes.iter().min_by(|a, b| {
            let da = (Complex64::new(a.eigenvalue[0], a.eigenvalue[1]) - zc).norm();
            let db = (Complex64::new(b.eigenvalue[0], b.eigenvalue[1]) - zc).norm();
            da.total_cmp(&db)
        })
    }
}

/// The largest real part of the modes that count for stability (all but
/// the reference mode of a network without an infinite bus), 1/s; NaN
/// with none.
pub fn max_re_counted(modes: &[ModeInfo]) -> f64 {
    modes.iter().filter(|m| !m.reference).map(|m| m.eigenvalue[0]).fold(f64::NAN, f64::max)
}

/// Eigenvalues and modes at the parameters' Zg; the error is a sentence.
pub fn now(params: &Params) -> Result<Now, String> {
    Now::of(linearise(params).map_err(|e| e.to_string())?)
}

/// The device admittance over `freqs` (dq-frame Hz) at the parameters' Zg,
/// with `Zbase` (ohm) for per-unit display.
pub fn admittance(params: &Params, freqs: &[f64]) -> Result<(Vec<AdmittancePoint>, f64), String> {
    let dev = device_admittance(params).map_err(|e| e.to_string())?;
    let zbase = dev.base().zbase;
    Ok((dev.curve(freqs).map_err(|e| e.to_string())?, zbase))
}
