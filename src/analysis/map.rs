//! A stability map over any two parameter paths (issue 14): the rightmost
//! real part and the smallest damping ratio on a grid, infeasible cells
//! (no operating point, no eigenvalues) marked as such rather than coloured.
//! Any scenario: a single-device scenario is mapped as its one-device
//! network, so `Zg` and `ctrl.kpv` are paths like any other.
//!
//! A cell needs only the eigenvalues (the bounded Hessenberg QR of
//! [`super::hqr`], through `cell_eigenvalues`: the operating point and
//! the Jacobian, never the point's description), never eigenvectors or
//! participation: [`CellReading`] is read off the spectrum. Each cell also
//! carries the frequency of the mode that decides it (issue 24 item 16),
//! and [`stability_map_leading`] adds, at the price of one inverse
//! iteration per cell, the device and state that lead that mode (the CLI's
//! `hvc map`); [`leader_at`] finds them for one cell (the page's readout).

use super::eigen::eigenvalues;
use super::linearise::jacobian;
use super::modal::{mode, mode_reading, reference_index_at, rightmost, scale_to_pu_in_place, spectrum, Spectrum};
use super::network::modal::linearise_network;
use crate::model::network::init::solve_network_state;
use crate::model::network::{NetworkParams, NetworkSpec};
use num_complex::Complex64;
use serde::Serialize;

/// One axis of a map: a parameter path and its values.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MapAxis {
    pub path: String,
    pub values: Vec<f64>,
}

/// What a map cell reads of its spectrum (the counted eigenvalues: all but
/// a network's reference mode).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CellReading {
    /// Largest real part, 1/s.
    pub max_re: f64,
    /// Damped frequency `|Im| / 2 pi` of that (rightmost) eigenvalue, Hz,
    /// dq frame: the mode that decides stability.
    pub max_re_hz: f64,
    /// Smallest damping ratio `-Re / |lambda|` (1 for lambda = 0).
    pub min_damping: f64,
    /// Damped frequency of the least-damped eigenvalue, Hz, dq frame.
    pub min_damping_hz: f64,
}

impl CellReading {
    /// The reading of `eigs`; `None` when there are none. Ties keep the
    /// first eigenvalue of [`rightmost`]'s order (a pair's `Im >= 0` one).
    pub fn of(eigs: &[Complex64]) -> Option<CellReading> {
        let r = rightmost(eigs)?;
        let mut least = (f64::INFINITY, 0.0);
        for &l in eigs {
            let (hz, _, zeta) = mode_reading(l);
            if zeta < least.0 {
                least = (zeta, hz);
            }
        }
        Some(CellReading { max_re: r.re, max_re_hz: mode_reading(r).0, min_damping: least.0, min_damping_hz: least.1 })
    }
}

/// The cell of `spec`: its reading, or `None` when it has no operating
/// point or no eigenvalues.
pub fn cell(spec: &NetworkSpec) -> Option<CellReading> {
    CellReading::of(&cell_eigenvalues(spec)?)
}

/// The counted eigenvalues of `spec`, 1/s: those of
/// [`super::network::modal::network_eigenvalues`] bit for bit (the same
/// operating point, Jacobian, scaling and QR), without describing the
/// operating point (names, powers, angles), which a cell never reads.
fn cell_eigenvalues(spec: &NetworkSpec) -> Option<Vec<Complex64>> {
    let np = NetworkParams::from_spec(spec).ok()?;
    let (sys, x0, _) = solve_network_state(&np).ok()?;
    let mut a_pu = jacobian(&sys, &x0);
    scale_to_pu_in_place(&mut a_pu, &sys.scales);
    let eigenvalues = eigenvalues(&a_pu).ok()?;
    let reference = reference_index_at(&sys, &x0, &a_pu, &eigenvalues);
    Some(Spectrum { eigenvalues, reference }.counted())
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
    /// Damped frequency of the rightmost eigenvalue, Hz (dq frame).
    pub max_re_hz: Vec<Vec<Option<f64>>>,
    /// Damped frequency of the least-damped eigenvalue, Hz (dq frame).
    pub min_damping_hz: Vec<Vec<Option<f64>>>,
    /// Whether the cell has an operating point and eigenvalues.
    pub feasible: Vec<Vec<bool>>,
}

impl StabilityMap {
    /// Cell `(ix, iy)`'s reading (`None`: infeasible or off the grid).
    pub fn reading(&self, ix: usize, iy: usize) -> Option<CellReading> {
        let at = |g: &Vec<Vec<Option<f64>>>| g.get(iy).and_then(|r| r.get(ix)).copied().flatten();
        Some(CellReading {
            max_re: at(&self.max_re)?,
            max_re_hz: at(&self.max_re_hz)?,
            min_damping: at(&self.min_damping)?,
            min_damping_hz: at(&self.min_damping_hz)?,
        })
    }
}

/// Evaluates `f` at every cell (rows of `y`, columns of `x`): `None` where
/// either path does not take its value (out of range, a broken topology).
fn each_cell<T>(
    spec: &NetworkSpec,
    x: &MapAxis,
    y: &MapAxis,
    f: impl Fn(&NetworkSpec) -> Option<T>,
) -> Vec<Vec<Option<T>>> {
    y.values
        .iter()
        .map(|&vy| match spec.with_param(&y.path, vy) {
            Ok(row_spec) => {
                x.values.iter().map(|&vx| row_spec.with_param(&x.path, vx).ok().and_then(|c| f(&c))).collect()
            }
            Err(_) => x.values.iter().map(|_| None).collect(),
        })
        .collect()
}

fn from_readings(x: MapAxis, y: MapAxis, cells: &[Vec<Option<CellReading>>]) -> StabilityMap {
    let grid = |g: fn(&CellReading) -> f64| -> Vec<Vec<Option<f64>>> {
        cells.iter().map(|row| row.iter().map(|c| c.as_ref().map(g)).collect()).collect()
    };
    StabilityMap {
        max_re: grid(|c| c.max_re),
        min_damping: grid(|c| c.min_damping),
        max_re_hz: grid(|c| c.max_re_hz),
        min_damping_hz: grid(|c| c.min_damping_hz),
        feasible: cells.iter().map(|row| row.iter().map(Option::is_some).collect()).collect(),
        x,
        y,
    }
}

/// Evaluates the map cell by cell (rows of `y`, columns of `x`). Setting
/// either path to a value it does not take (out of range, a broken
/// topology) or a point without an operating point gives an infeasible
/// cell, never an error.
pub fn stability_map(spec: &NetworkSpec, x: MapAxis, y: MapAxis) -> StabilityMap {
    let cells = each_cell(spec, &x, &y, cell);
    from_readings(x, y, &cells)
}

/// Who leads a cell's deciding (rightmost) mode: the device and the state
/// with the largest participation factor.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Leading {
    /// A device's name, or [`super::modal::NETWORK_OWNER`].
    pub device: String,
    pub device_share: f64,
    /// The state's name.
    pub state: String,
    pub state_share: f64,
}

/// The reading of `spec` and who leads its rightmost mode (one right and
/// one left eigenvector, by inverse iteration on that eigenvalue).
fn cell_leading(spec: &NetworkSpec) -> Option<(CellReading, Option<Leading>)> {
    let lin = linearise_network(spec).ok()?;
    let s = spectrum(&lin).ok()?;
    let reading = CellReading::of(&s.counted())?;
    let r = rightmost(&s.counted())?;
    let m = mode(&lin, r);
    let leading = match (m.participation_by_device.first(), m.participation.first()) {
        (Some(d), Some(st)) if d.1.is_finite() && st.1.is_finite() => {
            Some(Leading { device: d.0.clone(), device_share: d.1, state: st.0.clone(), state_share: st.1 })
        }
        _ => None,
    };
    Some((reading, leading))
}

/// Who leads the rightmost mode of cell `(ix, iy)` of the map of `spec`
/// over `x` and `y` (`None` off the grid, infeasible, or no
/// eigenvectors): that cell of [`stability_map_leading`], the paths set in
/// the same order, computed alone (the page asks it of the cell under the
/// pointer, so that a map's cells need the eigenvalues only).
pub fn leader_at(spec: &NetworkSpec, x: &MapAxis, y: &MapAxis, ix: usize, iy: usize) -> Option<Leading> {
    let row = spec.with_param(&y.path, *y.values.get(iy)?).ok()?;
    cell_leading(&row.with_param(&x.path, *x.values.get(ix)?).ok()?)?.1
}

/// [`stability_map`] with, per feasible cell, who leads its rightmost
/// mode (`None` also where the eigenvectors could not be found).
pub fn stability_map_leading(spec: &NetworkSpec, x: MapAxis, y: MapAxis) -> (StabilityMap, Vec<Vec<Option<Leading>>>) {
    let cells = each_cell(spec, &x, &y, cell_leading);
    let readings: Vec<Vec<Option<CellReading>>> =
        cells.iter().map(|row| row.iter().map(|c| c.as_ref().map(|c| c.0)).collect()).collect();
    let leading = cells.into_iter().map(|row| row.into_iter().map(|c| c.and_then(|c| c.1)).collect()).collect();
    (from_readings(x, y, &readings), leading)
}

/// Whether the scenario at `p = vp` is stable at every point of the `over`
/// axis (an infeasible point counts as not stable: a design must hold over
/// the whole range).
fn stable_over(spec: &NetworkSpec, p_path: &str, vp: f64, over: &MapAxis) -> bool {
    let Ok(s) = spec.with_param(p_path, vp) else { return false };
    over.values.iter().all(|&q| {
        s.with_param(&over.path, q)
            .ok()
            .and_then(|c| cell_eigenvalues(&c))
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
