//! The cheaper map cell (issue 20): the grouped complex-step Jacobian is
//! the column-by-column one bit for bit, and the eigenvalue routine a cell
//! uses agrees with nalgebra's Schur form on the cells the page maps.
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::eigen::{balance, eigenvalues, eigenvalues_schur};
use hvc::analysis::hqr::{hessenberg, hessenberg_eigenvalues_counted};
use hvc::analysis::linearise::{jacobian, jacobian_by_columns};
use hvc::analysis::modal::scale_to_pu_in_place;
use hvc::model::network::init::solve_network_state;
use hvc::model::network::presets::{network_preset, NETWORK_PRESETS};
use hvc::model::network::{NetworkParams, NetworkSpec};
use hvc::model::presets::preset;
use hvc::model::Mode;
use nalgebra::DMatrix;
use num_complex::Complex64;

const MODES: [Mode; 4] = [Mode::GFL, Mode::GFM, Mode::HYB_PLL, Mode::HYB_DROOP];

/// The per-unit state matrix of `spec`'s cell, by the grouped Jacobian and
/// by one column at a time (`None`: no operating point).
fn both_jacobians(spec: &NetworkSpec) -> Option<(DMatrix<f64>, DMatrix<f64>)> {
    let np = NetworkParams::from_spec(spec).ok()?;
    let (sys, x0, _) = solve_network_state(&np).ok()?;
    let mut grouped = jacobian(&sys, &x0);
    let mut single = jacobian_by_columns(&sys, &x0);
    scale_to_pu_in_place(&mut grouped, &sys.scales);
    scale_to_pu_in_place(&mut single, &sys.scales);
    Some((grouped, single))
}

/// Every entry equal to the bit (a zero may differ in sign only: the
/// grouped Jacobian writes the zeros no row reads as +0).
fn assert_same_bits(a: &DMatrix<f64>, b: &DMatrix<f64>, what: &str) {
    assert_eq!(a.shape(), b.shape());
    for (k, (x, y)) in a.iter().zip(b.iter()).enumerate() {
        assert!(x.to_bits() == y.to_bits() || (*x == 0.0 && *y == 0.0), "{what}: entry {k}: {x:e} vs {y:e}");
    }
}

fn single_device(mode: Mode) -> NetworkSpec {
    NetworkSpec::from_single(&preset("paper-demo", mode).unwrap())
}

#[test]
fn grouped_jacobian_is_the_column_by_column_one_bit_for_bit_on_every_preset() {
    for p in NETWORK_PRESETS {
        let spec = network_preset(p.name).unwrap();
        let mut compared = 0;
        for t in [0.0, 0.25, 0.5, 0.75, 1.0] {
            let v = p.locus.1 + t * (p.locus.2 - p.locus.1);
            let Some((g, c)) = both_jacobians(&spec.with_param(p.locus.0, v).unwrap()) else { continue };
            assert_same_bits(&g, &c, &format!("{} at {} = {v}", p.name, p.locus.0));
            compared += 1;
        }
        assert!(compared >= 3, "{}: {compared} points have an operating point", p.name);
    }
    for mode in MODES {
        let (g, c) = both_jacobians(&single_device(mode)).unwrap();
        assert_same_bits(&g, &c, &format!("{mode:?}"));
    }
}

/// Largest distance from an eigenvalue of `a` to the nearest of `b`, and
/// back, relative to the spectral radius.
fn relative_distance(a: &[Complex64], b: &[Complex64]) -> f64 {
    let one_way = |a: &[Complex64], b: &[Complex64]| {
        a.iter().map(|x| b.iter().map(|y| (x - y).norm()).fold(f64::INFINITY, f64::min)).fold(0.0, f64::max)
    };
    let scale = b.iter().map(|z| z.norm()).fold(1e-300, f64::max);
    one_way(a, b).max(one_way(b, a)) / scale
}

fn assert_agrees_with_schur(spec: &NetworkSpec, what: &str) {
    let (a, _) = both_jacobians(spec).unwrap();
    let ours = eigenvalues(&a).unwrap();
    let schur = eigenvalues_schur(&a).unwrap();
    assert_eq!(ours.len(), schur.len());
    let d = relative_distance(&ours, &schur);
    assert!(d < 1e-9, "{what}: relative distance {d:e}");
}

#[test]
fn cell_eigenvalues_agree_with_nalgebra_schur_on_ring_cells_and_single_inverter_cells() {
    let ring = network_preset("net-ring").unwrap();
    for zg in [0.1, 0.25, 0.4, 0.6] {
        for kp in [0.1, 0.55, 1.0] {
            let s = ring.with_param("lines.Lfeed.Zg", zg).unwrap().with_param("devices.gfl.ctrl.kp_pll", kp).unwrap();
            assert_agrees_with_schur(&s, &format!("net-ring at Zg {zg}, kp_pll {kp}"));
        }
    }
    for mode in MODES {
        let spec = single_device(mode);
        for zg in [0.15, 0.5, 0.9] {
            assert_agrees_with_schur(&spec.with_param("Zg", zg).unwrap(), &format!("{mode:?} at Zg {zg}"));
        }
    }
}

/// The Francis QR deflates about one eigenvalue per sweep on a ring cell
/// (71 sweeps for 54 eigenvalues measured; EISPACK allows 30 each): a
/// deflation test that never fires, or shifts that stall, would need many
/// more.
#[test]
fn ring_cells_converge_in_about_one_qr_sweep_per_eigenvalue() {
    let ring = network_preset("net-ring").unwrap();
    for (zg, kp) in [(0.1, 0.1), (0.35, 0.55), (0.6, 1.0)] {
        let s = ring.with_param("lines.Lfeed.Zg", zg).unwrap().with_param("devices.gfl.ctrl.kp_pll", kp).unwrap();
        let (a, _) = both_jacobians(&s).unwrap();
        let n = a.nrows();
        // The buffer eigen::eigenvalues builds: A^T row-major, balanced.
        let mut buf = a.as_slice().to_vec();
        balance(&mut buf, n);
        hessenberg(&mut buf, n);
        let (eigs, sweeps) = hessenberg_eigenvalues_counted(&mut buf, n).unwrap();
        assert_eq!(eigs, eigenvalues(&a).unwrap(), "the counted QR is the QR a cell runs");
        assert!(sweeps <= 3 * n / 2, "Zg {zg}, kp_pll {kp}: {sweeps} sweeps for {n} eigenvalues");
    }
}
