//! Branch tracking and sweeps.
// Native only: the wasm32 build runs the browser tests (web_canvas.rs).
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::sweep::{grid, sweep, track_branches, SweepPoint};
use hvc::model::presets::preset;
use hvc::model::{Mode, Params};
use num_complex::Complex64;

#[test]
fn crossing_branches_are_followed_not_swapped() {
    // Two straight lines through the same point at t = 0.5: one rises in
    // imaginary part, one falls. Sorting by imaginary part would swap them at
    // the crossing; following by distance keeps each on its line.
    let points: Vec<SweepPoint> = grid(0.0, 1.0, 21)
        .into_iter()
        .map(|t| SweepPoint {
            value: t,
            eigenvalues: Ok(vec![
                Complex64::new(-1.0 + 2.0 * t, 10.0 * t),
                Complex64::new(-1.0 + 2.0 * t, 10.0 - 10.0 * t),
            ]),
        })
        .collect();
    let b = track_branches(&points);
    assert_eq!(b.len(), 2);
    for branch in &b {
        let first = branch[0].unwrap();
        let last = branch[20].unwrap();
        // Each branch moves monotonically in imaginary part across the crossing.
        assert!((first.im - last.im).abs() > 9.0, "branch swapped: {first} -> {last}");
    }
}

#[test]
fn a_point_without_an_operating_point_breaks_branches_and_the_sweep_continues() {
    let mut sc = preset("paper-demo", Mode::GFL).unwrap();
    sc.op = hvc::model::scenario::OpSpec::PQ { p: 0.65, q: 0.0 };
    // P_max = 1/(2 Zg): 0.65 pu is infeasible above Zg ~ 0.77.
    let s = sweep(&Params::from_scenario(&sc).unwrap(), &grid(0.5, 0.9, 9));
    assert!(s.points.iter().any(|p| p.eigenvalues.is_err()));
    assert!(s.points.iter().any(|p| p.eigenvalues.is_ok()));
    for (k, p) in s.points.iter().enumerate() {
        let solved = p.eigenvalues.is_ok();
        assert!(s.branches.iter().all(|b| b[k].is_some() == solved));
    }
}

#[test]
fn branches_are_continuous_along_the_paper_sweep() {
    let params = Params::from_scenario(&preset("paper-demo", Mode::GFL).unwrap()).unwrap();
    let s = sweep(&params, &grid(0.2, 0.9, 200));
    for b in &s.branches {
        for w in b.windows(2) {
            let (a, c) = (w[0].unwrap(), w[1].unwrap());
            // A step of 0.0035 pu moves no eigenvalue by more than a few % of
            // its magnitude (a swap would jump across the plane).
            assert!((a - c).norm() < 0.05 * (1.0 + a.norm()), "jump {a} -> {c}");
        }
    }
}

#[test]
fn critical_search_skips_infeasible_points_at_the_start_of_the_range() {
    use hvc::analysis::sweep::critical;
    let mut sc = preset("paper-demo", Mode::GFL).unwrap();
    sc.op = hvc::model::scenario::OpSpec::PQ { p: 0.6, q: 0.0 };
    // P = 0.6 pu has no operating point above Zg ~ 0.83; scanning down from
    // 0.95 must still find the GFL boundary below that.
    let c = critical(&Params::from_scenario(&sc).unwrap(), 0.95, 0.2, 150).unwrap().expect("a crossing");
    assert!(c.zg < 0.83 && c.zg > 0.2, "{c:?}");
    assert!(!c.loses_stability, "scanning downwards, stability is regained");
}

#[test]
fn every_crossing_of_a_sweep_is_found_and_the_first_equals_critical() {
    use hvc::analysis::sweep::{critical, crossings};
    let params = Params::from_scenario(&preset("paper-demo", Mode::GFL).unwrap()).unwrap();
    let s = sweep(&params, &grid(0.2, 0.9, 60));
    let all = crossings(&params, &s);
    assert_eq!(all.len(), 1, "{all:?}");
    let first = critical(&params, 0.2, 0.9, 60).unwrap().unwrap();
    assert!((all[0].zg - first.zg).abs() < 2e-5 && all[0].loses_stability);
    // The literal GFM sweep down to 0.01 pu crosses at ~0.031 pu (MODEL.md 11).
    let lit = Params::from_scenario(&preset("paper-literal", Mode::GFM).unwrap()).unwrap();
    let c = crossings(&lit, &sweep(&lit, &grid(0.2, 0.01, 120)));
    assert!(c.iter().any(|c| (c.zg - 0.0314).abs() < 2e-3), "{c:?}");
}
