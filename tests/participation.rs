//! The participation factors (one Hessenberg reduction, one O(n^2) LU per
//! mode) against the old implementation (two dense complex LUs per mode,
//! kept here as the reference): equal to 1e-9 per factor on the four paper
//! modes and on network presets, for every eigenvalue with `Im >= 0`; and
//! the factors sum to 1.

use hvc::analysis::eigen::eigenvalues;
use hvc::analysis::modal::{linearise, mode, modes, participation, participations};
use hvc::analysis::network::modal::linearise_network;
use hvc::model::network::presets::network_preset;
use hvc::model::presets::preset;
use hvc::model::{Mode, Params};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

const MODES: [Mode; 4] = [Mode::GFM, Mode::GFL, Mode::HYB_DROOP, Mode::HYB_PLL];
const TOL: f64 = 1e-9;

/// The old `inverse_iteration`, verbatim.
fn reference_inverse_iteration(m: &DMatrix<Complex64>) -> Vec<Complex64> {
    let n = m.nrows();
    let lu = m.clone().lu();
    let mut v = DVector::from_fn(n, |i, _| Complex64::new(1.0 + 0.1 * i as f64, 0.05 * i as f64));
    for _ in 0..3 {
        if let Some(w) = lu.solve(&v) {
            let norm = w.norm();
            if norm.is_finite() && norm > 0.0 {
                v = w / Complex64::new(norm, 0.0);
            }
        }
    }
    v.iter().copied().collect()
}

/// The old `participation`, verbatim.
fn reference_participation(a: &DMatrix<f64>, lambda: Complex64) -> Vec<f64> {
    let n = a.nrows();
    let eps = Complex64::new(1e-10 * (1.0 + lambda.norm()), 1e-10 * (1.0 + lambda.norm()));
    let shift = lambda + eps;
    let m = DMatrix::from_fn(n, n, |i, j| {
        Complex64::new(a[(i, j)], 0.0) - if i == j { shift } else { Complex64::new(0.0, 0.0) }
    });
    let r = reference_inverse_iteration(&m);
    let l = reference_inverse_iteration(&m.transpose());
    let p: Vec<f64> = r.iter().zip(&l).map(|(rk, lk)| (rk * lk).norm()).collect();
    let sum: f64 = p.iter().sum();
    if sum > 0.0 && sum.is_finite() {
        p.iter().map(|v| v / sum).collect()
    } else {
        vec![0.0; n]
    }
}

/// Checks every eigenvalue with `Im >= 0` of `a`; returns the largest
/// difference seen.
fn check_matrix(label: &str, a: &DMatrix<f64>) -> f64 {
    let eigs: Vec<Complex64> = eigenvalues(a).unwrap().into_iter().filter(|l| l.im >= 0.0).collect();
    assert!(!eigs.is_empty(), "{label}: no eigenvalues");
    let all = participations(a, &eigs);
    assert_eq!(all.len(), eigs.len());
    let mut worst: f64 = 0.0;
    for (l, new) in eigs.iter().zip(&all) {
        let old = reference_participation(a, *l);
        assert_eq!(new.len(), a.nrows());
        for (k, (x, y)) in new.iter().zip(&old).enumerate() {
            let d = (x - y).abs();
            worst = worst.max(d);
            assert!(d <= TOL, "{label}: lambda {l}, factor {k}: new {x} old {y} (diff {d:e})");
        }
        let sum: f64 = new.iter().sum();
        assert!((sum - 1.0).abs() < 1e-12, "{label}: lambda {l}: sum {sum}");
        assert!(new.iter().all(|p| p.is_finite() && *p >= 0.0));
        // The single-eigenvalue wrapper gives the same.
        let one = participation(a, *l);
        for (x, y) in one.iter().zip(new) {
            assert!((x - y).abs() <= 1e-12, "{label}: wrapper differs at lambda {l}");
        }
    }
    eprintln!("{label}: n {}, {} modes, max diff {worst:e}", a.nrows(), eigs.len());
    worst
}

#[test]
fn matches_reference_on_paper_modes() {
    for mode in MODES {
        let lin = linearise(&Params::from_scenario(&preset("paper-demo", mode).unwrap()).unwrap()).unwrap();
        check_matrix(&format!("paper-demo {mode:?}"), &lin.a_pu);
        // `modes` carries the same factors, by state name.
        let eigs = eigenvalues(&lin.a_pu).unwrap();
        for m in modes(&lin, &eigs) {
            let l = Complex64::new(m.eigenvalue[0], m.eigenvalue[1]);
            let old = reference_participation(&lin.a_pu, l);
            for (name, p) in &m.participation {
                let k = lin.system.layout.names.iter().position(|s| s == name).unwrap();
                assert!((p - old[k]).abs() <= TOL, "{mode:?} {l} {name}");
            }
        }
    }
}

#[test]
fn matches_reference_on_network_presets() {
    let mut ring4 = network_preset("net-ring").unwrap();
    for d in &mut ring4.devices {
        d.in_service = true;
    }
    for (label, spec) in [("net-ring", network_preset("net-ring").unwrap()), ("net-ring (4 units)", ring4)] {
        let lin = linearise_network(&spec).unwrap();
        check_matrix(label, &lin.a_pu);
        let eigs = eigenvalues(&lin.a_pu).unwrap();
        for m in modes(&lin, &eigs) {
            let l = Complex64::new(m.eigenvalue[0], m.eigenvalue[1]);
            assert_eq!(m, mode(&lin, l), "{label}: mode differs at {l}");
            let old = reference_participation(&lin.a_pu, l);
            for (name, p) in &m.participation {
                let k = lin.system.names().iter().position(|s| s == name).unwrap();
                assert!((p - old[k]).abs() <= TOL, "{label} {l} {name}");
            }
        }
    }
}

#[test]
fn degenerate_inputs_do_not_panic() {
    let empty = DMatrix::<f64>::zeros(0, 0);
    assert!(participation(&empty, Complex64::new(0.0, 0.0)).is_empty());
    let a = DMatrix::from_row_slice(2, 2, &[-1.0, 2.0, 0.5, -3.0]);
    for l in [Complex64::new(f64::NAN, 0.0), Complex64::new(f64::INFINITY, 1.0), Complex64::new(0.0, 0.0)] {
        let new = participation(&a, l);
        let old = reference_participation(&a, l);
        assert_eq!(new.len(), 2);
        for (x, y) in new.iter().zip(&old) {
            assert!(x.is_finite() == y.is_finite());
            if x.is_finite() {
                assert!((x - y).abs() <= 1e-9, "{l}: new {new:?} old {old:?}");
            }
        }
    }
    let one = DMatrix::from_row_slice(1, 1, &[-2.0]);
    assert_eq!(participation(&one, Complex64::new(-2.0, 0.0)), vec![1.0]);
    assert!(participations(&a, &[]).is_empty());
}
