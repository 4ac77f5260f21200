//! A stability map over any two parameter paths (issue 14): the rightmost
//! real part and the smallest damping ratio on a grid, infeasible cells
//! (no operating point, no eigenvalues) marked as such rather than coloured.
//! Any scenario: a single-device scenario is mapped as its one-device
//! network, so `Zg` and `ctrl.kpv` are paths like any other.

use super::modal::rightmost;
use super::network::modal::network_eigenvalues;
use crate::model::network::NetworkSpec;
use serde::Serialize;

/// One axis of a map: a parameter path and its values.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MapAxis {
    pub path: String,
    pub values: Vec<f64>,
}

/// The map: `max_re[iy][ix]` at `(x.values[ix], y.values[iy])`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StabilityMap {
    pub x: MapAxis,
    pub y: MapAxis,
    /// Largest real part, 1/s (`None`: infeasible).
    pub max_re: Vec<Vec<Option<f64>>>,
    /// Smallest damping ratio `-Re / |lambda|` over the eigenvalues.
    pub min_damping: Vec<Vec<Option<f64>>>,
    /// Whether the cell has an operating point and eigenvalues.
    pub feasible: Vec<Vec<bool>>,
}

/// Evaluates the map cell by cell (rows of `y`, columns of `x`). Setting
/// either path to a value it does not take (out of range, a broken
/// topology) or a point without an operating point gives an infeasible
/// cell, never an error.
pub fn stability_map(spec: &NetworkSpec, x: MapAxis, y: MapAxis) -> StabilityMap {
    let (nx, ny) = (x.values.len(), y.values.len());
    let mut max_re = vec![vec![None; nx]; ny];
    let mut min_damping = vec![vec![None; nx]; ny];
    let mut feasible = vec![vec![false; nx]; ny];
    for (iy, &vy) in y.values.iter().enumerate() {
        let Ok(row_spec) = spec.with_param(&y.path, vy) else { continue };
        for (ix, &vx) in x.values.iter().enumerate() {
            let Ok(cell) = row_spec.with_param(&x.path, vx) else { continue };
            let Ok(e) = network_eigenvalues(&cell) else { continue };
            let Some(r) = rightmost(&e) else { continue };
            max_re[iy][ix] = Some(r.re);
            min_damping[iy][ix] = e
                .iter()
                .map(|l| if l.norm() > 0.0 { -l.re / l.norm() } else { 1.0 })
                .fold(None, |m: Option<f64>, d| Some(m.map_or(d, |m| m.min(d))));
            feasible[iy][ix] = true;
        }
    }
    StabilityMap { x, y, max_re, min_damping, feasible }
}

/// Whether the scenario at `p = vp` is stable at every point of the `over`
/// axis (an infeasible point counts as not stable: a design must hold over
/// the whole range).
fn stable_over(spec: &NetworkSpec, p_path: &str, vp: f64, over: &MapAxis) -> bool {
    let Ok(s) = spec.with_param(p_path, vp) else { return false };
    over.values.iter().all(|&q| {
        s.with_param(&over.path, q)
            .ok()
            .and_then(|c| network_eigenvalues(&c).ok())
            .and_then(|e| rightmost(&e))
            .is_some_and(|r| r.re < 0.0)
    })
}

/// A robust range: the intervals of parameter `p` (scanned over `p.values`,
/// edges bisected to `tol`) over which the system is stable for every
/// value of the `over` axis, e.g. the kpv range that keeps GFL stable for
/// every SCR from 1.3 to 10. Each interval is `[lo, hi]`; an interval that
/// reaches an end of the scan is open there (the scan end is reported).
pub fn robust_range(spec: &NetworkSpec, p: &MapAxis, over: &MapAxis, tol: f64) -> Vec<[f64; 2]> {
    let ok: Vec<bool> = p.values.iter().map(|&v| stable_over(spec, &p.path, v, over)).collect();
    let edge = |mut a: f64, mut b: f64, sa: bool| {
        // Invariant: robustly stable at a iff sa, at b iff !sa.
        while (b - a).abs() > tol {
            let m = 0.5 * (a + b);
            if stable_over(spec, &p.path, m, over) == sa {
                a = m;
            } else {
                b = m;
            }
        }
        0.5 * (a + b)
    };
    let mut out = vec![];
    let mut start: Option<f64> = None;
    for (k, (&v, &stable)) in p.values.iter().zip(&ok).enumerate() {
        match (stable, start) {
            (true, None) => {
                start = Some(if k == 0 { v } else { edge(p.values[k - 1], v, false) });
            }
            (false, Some(s)) => {
                out.push([s, edge(p.values[k - 1], v, true)]);
                start = None;
            }
            _ => {}
        }
    }
    if let (Some(s), Some(&last)) = (start, p.values.last()) {
        out.push([s, last]);
    }
    out
}
