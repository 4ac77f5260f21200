//! Zg sweeps: eigenvalues at each point, branches followed between
//! neighbouring points by a minimum-distance assignment, and the critical
//! Zg where stability first changes, found by bisection.

use super::assignment::assign;
use super::eigen::eigenvalues;
use super::modal::{closed_loop_eigenvalues, linearise, modes, rightmost};
use crate::model::error::ModelError;
use crate::model::params::Params;
use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::PI;

/// Bracket width at which the critical-Zg bisection stops, pu.
pub const CRITICAL_TOL: f64 = 1e-5;

/// One point of a sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepPoint {
    /// pu.
    pub zg: f64,
    /// Eigenvalues (1/s), or why there are none at this Zg.
    pub eigenvalues: Result<Vec<Complex64>, ModelError>,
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
    let points: Vec<SweepPoint> =
        zgs.iter().map(|&zg| SweepPoint { zg, eigenvalues: closed_loop_eigenvalues(&params.with_zg(zg)) }).collect();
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
                        assign(&cost, n).iter().map(|&j| e[j]).collect()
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

/// Where stability first changes along a sweep.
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

fn is_stable(params: &Params, zg: f64) -> Option<bool> {
    closed_loop_eigenvalues(&params.with_zg(zg)).ok().and_then(|e| rightmost(&e)).map(|l| l.re < 0.0)
}

/// Scans `n` points from `from` to `to`, then bisects the first change of
/// stability. `None` when stability does not change over the solvable part
/// of the range (the first run of points with an operating point).
pub fn critical(params: &Params, from: f64, to: f64, n: usize) -> Result<Option<Critical>, ModelError> {
    let zgs = grid(from, to, n.max(2));
    let mut prev: Option<(f64, bool)> = None;
    for &zg in &zgs {
        // Points without an operating point before the first solvable one
        // are skipped; after it, the scan stops at the feasibility edge.
        let Some(stable) = is_stable(params, zg) else {
            if prev.is_some() {
                break;
            }
            continue;
        };
        if let Some((z0, s0)) = prev {
            if s0 != stable {
                return bisect(params, z0, s0, zg).map(Some);
            }
        }
        prev = Some((zg, stable));
    }
    Ok(None)
}

/// Every change of stability between neighbouring solved points of a sweep
/// (in the sweep's order), each bisected to [`CRITICAL_TOL`]. A change whose
/// unstable side cannot be linearised is left out.
pub fn crossings(params: &Params, s: &Sweep) -> Vec<Critical> {
    let stable: Vec<Option<bool>> = s.points.iter().map(|p| p.max_re().map(|r| r < 0.0)).collect();
    (1..stable.len())
        .filter_map(|k| match (stable[k - 1], stable[k]) {
            (Some(a), Some(b)) if a != b => bisect(params, s.points[k - 1].zg, a, s.points[k].zg).ok(),
            _ => None,
        })
        .collect()
}

fn bisect(params: &Params, mut za: f64, sa: bool, mut zb: f64) -> Result<Critical, ModelError> {
    // Invariant: stability at za is sa, at zb it is !sa.
    while (zb - za).abs() > CRITICAL_TOL {
        let zm = 0.5 * (za + zb);
        match is_stable(params, zm) {
            Some(s) if s == sa => za = zm,
            Some(_) => zb = zm,
            None => break,
        }
    }
    let z_unstable = if sa { zb } else { za };
    let lin = linearise(&params.with_zg(z_unstable))?;
    let eigs = eigenvalues(&lin.a_pu)?;
    let all = modes(&lin, &eigs);
    let crossing = all.first().cloned().ok_or_else(|| ModelError::Eigen("no eigenvalues".into()))?;
    let zg = 0.5 * (za + zb);
    Ok(Critical {
        zg,
        scr: 1.0 / zg,
        freq_hz: crossing.eigenvalue[1].abs() / (2.0 * PI),
        eigenvalue: crossing.eigenvalue,
        loses_stability: sa,
        states: crossing.participation.into_iter().take(4).collect(),
    })
}
