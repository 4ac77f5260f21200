//! Zg sweeps: eigenvalues at each point, branches followed between
//! neighbouring points by a minimum-distance assignment, and the critical
//! Zg where stability first changes, found by bisection.

use super::assignment::assign;
use super::error::AnalysisError;
use super::modal::{closed_loop_eigenvalues, linearise, mode, rightmost, spectrum};
use crate::model::params::Params;
use crate::model::small_signal::SystemParams;
use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::PI;

/// Bracket width at which the critical-Zg bisection stops, pu.
pub const CRITICAL_TOL: f64 = 1e-5;

/// A mode's eigenvalue `[re, im]` (1/s) and its participating states,
/// largest first.
pub type ModeReading = ([f64; 2], Vec<(String, f64)>);

/// Something whose eigenvalues can be computed at any value of one scalar
/// parameter: the single-device model over Zg ([`ZgModel`]), or any
/// scenario over a parameter path (`analysis::network::PathModel`). The
/// sweep, its branch tracking and the stability boundaries are written once
/// against this.
pub trait SweepModel {
    /// Eigenvalues (1/s) at parameter value `v`, or why there are none.
    fn eigenvalues_at(&self, v: f64) -> Result<Vec<Complex64>, AnalysisError>;
    /// The rightmost mode at `v`: its eigenvalue (`Im >= 0` of a pair) and
    /// its top participating states.
    fn rightmost_mode_at(&self, v: f64) -> Result<ModeReading, AnalysisError>;
}

/// The single-device model over Zg (pu), the operating point re-solved at
/// every value.
pub struct ZgModel<'a>(pub &'a Params);

impl SweepModel for ZgModel<'_> {
    fn eigenvalues_at(&self, zg: f64) -> Result<Vec<Complex64>, AnalysisError> {
        closed_loop_eigenvalues(&self.0.with_zg(zg))
    }
    fn rightmost_mode_at(&self, zg: f64) -> Result<ModeReading, AnalysisError> {
        rightmost_mode_of(&self.0.with_zg(zg))
    }
}

/// The rightmost mode of the system `params` build (its eigenvalue with
/// `Im >= 0` and its participating states, largest first): what every
/// [`SweepModel`] reports at a boundary.
pub fn rightmost_mode_of<P: SystemParams>(params: &P) -> Result<ModeReading, AnalysisError> {
    let lin = linearise(params)?;
    let eigs = spectrum(&lin)?.counted();
    let r = rightmost(&eigs).ok_or(AnalysisError::NoEigenvalues)?;
    let m = mode(&lin, Complex64::new(r.re, r.im.abs()));
    Ok((m.eigenvalue, m.participation))
}

/// One point of a sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepPoint {
    /// The swept parameter's value (Zg in pu for a Zg sweep).
    pub value: f64,
    /// Eigenvalues (1/s), or why there are none at this value.
    pub eigenvalues: Result<Vec<Complex64>, AnalysisError>,
}

impl SweepPoint {
    /// Largest real part, if the point solved.
    pub fn max_re(&self) -> Option<f64> {
        self.eigenvalues.as_ref().ok().and_then(|e| rightmost(e)).map(|l| l.re)
    }
}

/// Eigenvalues along a branch: `None` where the point did not solve.
pub type Branch = Vec<Option<Complex64>>;

/// A sweep: the points and the branches followed through them.
#[derive(Clone, Debug)]
pub struct Sweep {
    pub points: Vec<SweepPoint>,
    pub branches: Vec<Branch>,
}

/// `n` values from `from` to `to` inclusive (either direction).
pub fn grid(from: f64, to: f64, n: usize) -> Vec<f64> {
    match n {
        0 => vec![],
        1 => vec![from],
        _ => (0..n).map(|i| from + (to - from) * i as f64 / (n - 1) as f64).collect(),
    }
}

/// Sweeps Zg over `zgs`, re-solving the operating point at each value.
pub fn sweep(params: &Params, zgs: &[f64]) -> Sweep {
    sweep_model(&ZgModel(params), zgs)
}

/// Sweeps any model over `values`, with tracked branches.
pub fn sweep_model<M: SweepModel>(m: &M, values: &[f64]) -> Sweep {
    let points: Vec<SweepPoint> =
        values.iter().map(|&value| SweepPoint { value, eigenvalues: m.eigenvalues_at(value) }).collect();
    let branches = track_branches(&points);
    Sweep { points, branches }
}

/// Follows branches: at each point the eigenvalues are permuted to match a
/// prediction from the previous points (linear extrapolation from the last
/// two, or the last one at a branch start) by minimum total distance,
/// relative to magnitude so fast and slow modes weigh alike. Extrapolating
/// keeps two branches apart where they pass through the same point. A point
/// that did not solve breaks the branches; they restart at the next solved
/// point.
pub fn track_branches(points: &[SweepPoint]) -> Vec<Branch> {
    let n = points.iter().filter_map(|p| p.eigenvalues.as_ref().ok().map(|e| e.len())).max().unwrap_or(0);
    let mut branches: Vec<Branch> = vec![Vec::with_capacity(points.len()); n];
    let mut last: Option<Vec<Complex64>> = None;
    let mut before_last: Option<Vec<Complex64>> = None;
    let mut predicted = vec![Complex64::new(0.0, 0.0); n];
    let mut cost = vec![0.0; n * n];
    for p in points {
        match &p.eigenvalues {
            Ok(e) if e.len() == n => {
                let ordered: Vec<Complex64> = match &last {
                    None => {
                        let mut e = e.clone();
                        e.sort_by(|a, b| b.re.total_cmp(&a.re).then(b.im.total_cmp(&a.im)));
                        e
                    }
                    Some(l1) => {
                        for (k, pr) in predicted.iter_mut().enumerate() {
                            *pr = match &before_last {
                                Some(l0) => l1[k] * 2.0 - l0[k],
                                None => l1[k],
                            };
                        }
                        for (i, a) in predicted.iter().enumerate() {
                            for (j, b) in e.iter().enumerate() {
                                // sqrt of norm_sqr: hypot's overflow care is not
                                // needed here and costs as much as the eigen solve.
                                let mag = l1[i].norm_sqr().min(b.norm_sqr()).sqrt();
                                cost[i * n + j] = (a - b).norm_sqr().sqrt() / (1.0 + mag);
                            }
                        }
                        // When every row's cheapest column is a different
                        // one, taking them is the optimal assignment (each
                        // row pays its minimum): O(n^2) instead of the
                        // Hungarian method's O(n^3), the usual case between
                        // close sweep points.
                        let mut best: Vec<usize> = (0..n)
                            .map(|i| {
                                let row = &cost[i * n..(i + 1) * n];
                                (0..n).fold(0, |b, j| if row[j] < row[b] { j } else { b })
                            })
                            .collect();
                        let mut taken = vec![false; n];
                        let distinct = best.iter().all(|&j| !std::mem::replace(&mut taken[j], true));
                        if !distinct {
                            best = assign(&cost, n);
                        }
                        best.iter().map(|&j| e[j]).collect()
                    }
                };
                for (b, l) in branches.iter_mut().zip(&ordered) {
                    b.push(Some(*l));
                }
                before_last = last.take();
                last = Some(ordered);
            }
            _ => {
                branches.iter_mut().for_each(|b| b.push(None));
                last = None;
                before_last = None;
            }
        }
    }
    branches
}

/// Where stability first changes along a sweep of any parameter.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Crossing {
    /// The parameter value (bisected to [`CRITICAL_TOL`] relative to the
    /// range's scale).
    pub value: f64,
    /// Damped frequency of the crossing mode, Hz (dq frame).
    pub freq_hz: f64,
    /// The crossing eigenvalue just on the unstable side, `[re, im]` 1/s.
    pub eigenvalue: [f64; 2],
    /// `true` if the system becomes unstable in the sweep direction.
    pub loses_stability: bool,
    /// Top participating states of the crossing mode.
    pub states: Vec<(String, f64)>,
    /// The end of the final bracket on the unstable side.
    pub unstable_value: f64,
}

/// Where stability first changes along a Zg sweep.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Critical {
    /// Critical Zg, pu (bisected to [`CRITICAL_TOL`]).
    pub zg: f64,
    /// SCR = 1/Zg.
    pub scr: f64,
    /// Damped frequency of the crossing mode, Hz (dq frame).
    pub freq_hz: f64,
    /// The crossing eigenvalue just on the unstable side, `[re, im]` 1/s.
    pub eigenvalue: [f64; 2],
    /// `true` if the system becomes unstable in the sweep direction.
    pub loses_stability: bool,
    /// Top participating states of the crossing mode.
    pub states: Vec<(String, f64)>,
}

impl From<Crossing> for Critical {
    fn from(c: Crossing) -> Critical {
        Critical {
            zg: c.value,
            scr: 1.0 / c.value,
            freq_hz: c.freq_hz,
            eigenvalue: c.eigenvalue,
            loses_stability: c.loses_stability,
            states: c.states,
        }
    }
}

fn is_stable<M: SweepModel>(m: &M, v: f64) -> Option<bool> {
    m.eigenvalues_at(v).ok().and_then(|e| rightmost(&e)).map(|l| l.re < 0.0)
}

/// Scans `n` points from `from` to `to`, then bisects the first change of
/// stability. `None` when stability does not change over the solvable part
/// of the range (the first run of points with an operating point).
pub fn critical(params: &Params, from: f64, to: f64, n: usize) -> Result<Option<Critical>, AnalysisError> {
    Ok(critical_model(&ZgModel(params), from, to, n, CRITICAL_TOL)?.map(Critical::from))
}

/// The bisection tolerance of a sweep over `from..to` of any parameter:
/// [`CRITICAL_TOL`] relative to the range's scale.
pub fn relative_tol(from: f64, to: f64) -> f64 {
    CRITICAL_TOL * from.abs().max(to.abs())
}

/// [`critical`] for any model; the bisection stops when the bracket is
/// below `tol`.
pub fn critical_model<M: SweepModel>(
    m: &M,
    from: f64,
    to: f64,
    n: usize,
    tol: f64,
) -> Result<Option<Crossing>, AnalysisError> {
    let vs = grid(from, to, n.max(2));
    let mut prev: Option<(f64, bool)> = None;
    for &v in &vs {
        // Points without an operating point before the first solvable one
        // are skipped; after it, the scan stops at the feasibility edge.
        let Some(stable) = is_stable(m, v) else {
            if prev.is_some() {
                break;
            }
            continue;
        };
        if let Some((v0, s0)) = prev {
            if s0 != stable {
                return bisect(m, v0, s0, v, tol).map(Some);
            }
        }
        prev = Some((v, stable));
    }
    Ok(None)
}

/// [`critical_model`] read off an already computed sweep: the same scan
/// rule (points without an operating point before the first solvable one
/// are skipped, the scan stops at the feasibility edge after it) on the
/// sweep's own points, so a sweep and its critical value cost one pass.
pub fn critical_from_sweep<M: SweepModel>(m: &M, s: &Sweep, tol: f64) -> Result<Option<Crossing>, AnalysisError> {
    let mut prev: Option<(f64, bool)> = None;
    for p in &s.points {
        let Some(stable) = p.max_re().map(|r| r < 0.0) else {
            if prev.is_some() {
                break;
            }
            continue;
        };
        if let Some((v0, s0)) = prev {
            if s0 != stable {
                return bisect(m, v0, s0, p.value, tol).map(Some);
            }
        }
        prev = Some((p.value, stable));
    }
    Ok(None)
}

/// Every change of stability between neighbouring solved points of a Zg
/// sweep (in the sweep's order), each bisected to [`CRITICAL_TOL`]. A
/// change whose unstable side cannot be linearised is left out.
pub fn crossings(params: &Params, s: &Sweep) -> Vec<Critical> {
    crossings_model(&ZgModel(params), s, CRITICAL_TOL).into_iter().map(Critical::from).collect()
}

/// [`crossings`] for any model, bisected to `tol`.
pub fn crossings_model<M: SweepModel>(m: &M, s: &Sweep, tol: f64) -> Vec<Crossing> {
    let stable: Vec<Option<bool>> = s.points.iter().map(|p| p.max_re().map(|r| r < 0.0)).collect();
    (1..stable.len())
        .filter_map(|k| match (stable[k - 1], stable[k]) {
            (Some(a), Some(b)) if a != b => bisect(m, s.points[k - 1].value, a, s.points[k].value, tol).ok(),
            _ => None,
        })
        .collect()
}

fn max_re_at<M: SweepModel>(m: &M, v: f64) -> Option<f64> {
    m.eigenvalues_at(v).ok().and_then(|e| rightmost(&e)).map(|l| l.re).filter(|r| r.is_finite())
}

/// Narrows a stability change between `va` (stable iff `sa`) and `vb` to a
/// bracket no wider than `tol`. The rightmost real part is continuous along
/// the path, so a regula-falsi step on it (Illinois variant: the end that
/// stays is down-weighted) converges in a handful of solves where halving
/// needs about twenty; every third step is a plain halving if the bracket
/// has not halved since, and a secant point within `tol/4` of an end is
/// pushed to `tol/2` inside, so the bracket closes from both sides.
fn bisect<M: SweepModel>(m: &M, mut va: f64, sa: bool, mut vb: f64, tol: f64) -> Result<Crossing, AnalysisError> {
    // Invariant: stability at va is sa, at vb it is !sa.
    let (mut fa, mut fb) = (max_re_at(m, va), max_re_at(m, vb));
    let mut last_side = 0i8;
    let mut width_before = (vb - va).abs();
    let mut step = 0u32;
    while (vb - va).abs() > tol && step < 200 {
        step += 1;
        let width = (vb - va).abs();
        let halve = step.is_multiple_of(3) && width > 0.5 * width_before;
        if step.is_multiple_of(3) {
            width_before = width;
        }
        let mid = 0.5 * (va + vb);
        let mut vm = match (fa, fb) {
            (Some(a), Some(b)) if !halve && a != b => vb - b * (vb - va) / (b - a),
            _ => mid,
        };
        let (lo, hi) = (va.min(vb), va.max(vb));
        if !(vm > lo && vm < hi) {
            vm = mid;
        }
        let nudge = (0.5 * tol).min(0.25 * width);
        if vm - lo < 0.25 * tol {
            vm = lo + nudge;
        } else if hi - vm < 0.25 * tol {
            vm = hi - nudge;
        }
        let Some(fm) = max_re_at(m, vm) else { break };
        if (fm < 0.0) == sa {
            va = vm;
            fa = Some(fm);
            if last_side == -1 {
                fb = fb.map(|f| 0.5 * f);
            }
            last_side = -1;
        } else {
            vb = vm;
            fb = Some(fm);
            if last_side == 1 {
                fa = fa.map(|f| 0.5 * f);
            }
            last_side = 1;
        }
    }
    let v_unstable = if sa { vb } else { va };
    let (eigenvalue, participation) = m.rightmost_mode_at(v_unstable)?;
    Ok(Crossing {
        value: 0.5 * (va + vb),
        freq_hz: eigenvalue[1].abs() / (2.0 * PI),
        eigenvalue,
        loses_stability: sa,
        states: participation.into_iter().take(4).collect(),
        unstable_value: v_unstable,
    })
}
