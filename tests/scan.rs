//! The virtual frequency scan on the nonlinear model against the
//! state-space admittance.
// Native only: the wasm32 build runs the browser tests (web_canvas.rs).
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::admittance::device_admittance;
use hvc::analysis::scan::{scan, ScanError, ScanOptions};
use hvc::model::presets::preset;
use hvc::model::{Mode, Params};
use nalgebra::Matrix2;
use num_complex::Complex64;

fn max_abs(m: &Matrix2<Complex64>) -> f64 {
    m.iter().map(|v| v.norm()).fold(0.0, f64::max)
}

fn check_mode(mode: Mode, zg: f64) {
    let p = Params::from_scenario(&preset("paper-demo", mode).unwrap()).unwrap().with_zg(zg);
    let freqs = [5.0, 20.0, 100.0, 500.0];
    let analytic = device_admittance(&p).unwrap().curve(&freqs).unwrap();
    let measured = scan(&p, &freqs, &ScanOptions::default()).unwrap();
    for (a, m) in analytic.iter().zip(&measured) {
        let err = max_abs(&(a.y_dq - m.y_dq)) / max_abs(&a.y_dq);
        assert!(err < 0.01, "{mode} f {} Hz: 2x2 differs by {err:.2e}", a.f_hz);
        assert!((a.y_plus - m.y_plus).norm() < 0.01 * a.y_plus.norm(), "{mode} f {}: Y+", a.f_hz);
        assert!((a.y_minus - m.y_minus).norm() < 0.01 * a.y_plus.norm(), "{mode} f {}: Y-", a.f_hz);
    }
}

#[test]
fn scan_of_the_nonlinear_gfm_matches_the_state_space_admittance() {
    check_mode(Mode::GFM, 0.2);
}

#[test]
fn scan_of_the_nonlinear_gfl_matches_the_state_space_admittance() {
    check_mode(Mode::GFL, 0.5);
}

#[test]
fn negative_frequency_scan_is_the_conjugate() {
    let p = Params::from_scenario(&preset("paper-demo", Mode::GFL).unwrap()).unwrap().with_zg(0.5);
    let r = scan(&p, &[-100.0, 100.0], &ScanOptions::default()).unwrap();
    assert_eq!(r[0].f_hz, -100.0);
    assert!(max_abs(&(r[0].y_dq - r[1].y_dq.map(|v| v.conj()))) < 1e-12 * max_abs(&r[1].y_dq));
}

#[test]
fn unstable_points_and_bad_input_are_typed_errors() {
    let p = Params::from_scenario(&preset("paper-demo", Mode::GFL).unwrap()).unwrap();
    assert!(matches!(scan(&p.with_zg(0.85), &[10.0], &ScanOptions::default()), Err(ScanError::Unstable { .. })));
    for f in [0.0, f64::NAN, 1e6] {
        assert!(matches!(scan(&p, &[f], &ScanOptions::default()), Err(ScanError::BadFrequency { .. })));
    }
    let bad = ScanOptions { amplitude_pu: -1.0, ..ScanOptions::default() };
    assert!(matches!(scan(&p, &[10.0], &bad), Err(ScanError::BadOption { .. })));
}
