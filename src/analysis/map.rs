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
