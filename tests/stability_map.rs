//! The stability map over two parameter paths: its boundary is where a
//! bisection along a line through it finds the crossing, within one cell;
//! cells without an operating point are marked infeasible, not coloured.
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::map::{stability_map, MapAxis};
use hvc::analysis::network::modal::PathModel;
use hvc::analysis::sweep::{critical_model, grid, relative_tol};
use hvc::model::network::NetworkSpec;
use hvc::model::presets::preset;
use hvc::model::Mode;

#[test]
fn map_boundary_agrees_with_bisection_within_one_cell() {
    let spec = NetworkSpec::from_single(&preset("paper-demo", Mode::GFL).unwrap());
    let xs = grid(0.2, 0.9, 36);
    let ys = grid(0.25, 0.7, 6);
    let m = stability_map(
        &spec,
        MapAxis { path: "lines.line.Zg".into(), values: xs.clone() },
        MapAxis { path: "devices.inv.ctrl.kp_pll".into(), values: ys.clone() },
    );
    let mut checked = 0;
    for (iy, &kp) in ys.iter().enumerate() {
        let row = &m.max_re[iy];
        let Some(k) = (1..xs.len()).find(|&k| match (row[k - 1], row[k]) {
            (Some(a), Some(b)) => (a < 0.0) != (b < 0.0),
            _ => false,
        }) else {
            continue;
        };
        let line = spec.with_param("devices.inv.ctrl.kp_pll", kp).unwrap();
        let pm = PathModel { spec: &line, path: "lines.line.Zg" };
        let c = critical_model(&pm, 0.2, 0.9, 200, relative_tol(0.2, 0.9)).unwrap().expect("a crossing");
        assert!(
            c.value >= xs[k - 1] - 1e-9 && c.value <= xs[k] + 1e-9,
            "kp_pll {kp}: {} not in [{}, {}]",
            c.value,
            xs[k - 1],
            xs[k]
        );
        checked += 1;
    }
    assert!(checked >= 3, "the map crosses the boundary on {checked} rows");
}

#[test]
fn infeasible_cells_are_marked_not_coloured() {
    // P_max ~ 1/(2 Zg): P = 1.2 pu has no operating point beyond Zg ~ 0.4.
    let spec = NetworkSpec::from_single(&preset("paper-demo", Mode::GFM).unwrap());
    let m = stability_map(
        &spec,
        MapAxis { path: "lines.line.Zg".into(), values: grid(0.1, 0.8, 8) },
        MapAxis { path: "devices.inv.op.P".into(), values: grid(0.2, 1.2, 3) },
    );
    let mut infeasible = 0;
    for iy in 0..3 {
        for ix in 0..8 {
            assert_eq!(m.feasible[iy][ix], m.max_re[iy][ix].is_some());
            assert_eq!(m.feasible[iy][ix], m.min_damping[iy][ix].is_some());
            infeasible += (!m.feasible[iy][ix]) as usize;
        }
    }
    assert!(infeasible > 0 && m.feasible[0].iter().all(|f| *f), "{:?}", m.feasible);
    assert!(!m.feasible[2][7], "P 1.2 pu at Zg 0.8 pu has no operating point");
}

#[test]
fn robust_range_edges_are_where_some_point_of_the_range_loses_stability() {
    use hvc::analysis::map::robust_range;
    use hvc::analysis::network::modal::network_eigenvalues;
    let spec = NetworkSpec::from_single(&preset("paper-demo", Mode::GFL).unwrap());
    let p = MapAxis { path: "devices.inv.ctrl.kp_pll".into(), values: grid(0.1, 1.5, 29) };
    let over = MapAxis { path: "lines.line.Zg".into(), values: grid(0.1, 0.7, 30) };
    let r = robust_range(&spec, &p, &over, 1e-6);
    assert_eq!(r.len(), 1, "{r:?}");
    let [lo, hi] = r[0];
    assert!(lo > 0.1 && hi < 1.5 && lo < 0.417 && hi > 0.417, "paper-demo's kp_pll 0.417 is inside: {r:?}");
    let all_stable = |kp: f64| {
        let s = spec.with_param("devices.inv.ctrl.kp_pll", kp).unwrap();
        over.values.iter().all(|&z| {
            let e = network_eigenvalues(&s.with_param("lines.line.Zg", z).unwrap()).unwrap();
            e.iter().all(|l| l.re < 0.0)
        })
    };
    for (edge, inside) in [(lo, 1.0), (hi, -1.0)] {
        assert!(all_stable(edge + inside * 1e-4), "just inside {edge}");
        assert!(!all_stable(edge - inside * 1e-4), "just outside {edge}");
    }
}
