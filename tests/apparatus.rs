//! SimplusGT's apparatus (MODEL.md section 13) on their own: each one's
//! initialisation is an equilibrium that draws the current it was given,
//! each is stable fed by a stiff source at the default case's operating
//! points, and each is blind to the choice of the global frame's angle.

mod common;

use common::{StiffSource, SHUNT, W0};
use hvc::analysis::eigen::eigenvalues;
use hvc::analysis::linearise::{jacobian, jacobian_central_difference};
use hvc::analysis::modal::scale_to_pu;
use hvc::model::apparatus::{Apparatus, Gfl, GflParams, Gfm, GfmParams, Machine, Sg, SgParams};
use hvc::model::Dynamics;
use num_complex::Complex64;
use std::f64::consts::PI;

/// A small series RL between the stiff source and the bus, pu.
const Z_SMALL: Complex64 = Complex64::new(0.002, 0.02);
/// The default case's line, pu (R 0.01, wL 0.3).
const Z_LINE: Complex64 = Complex64::new(0.01, 0.3);

/// Bus voltage and drawn current (global frame, pu, load convention) for
/// a device that generates `p + j q` at `v = |v| e^{j theta}`.
fn op(v_mag: f64, theta_deg: f64, p: f64, q: f64) -> (Complex64, Complex64) {
    let v = Complex64::from_polar(v_mag, theta_deg.to_radians());
    let i_gen = (Complex64::new(p, q) / v).conj();
    (v, -i_gen)
}

/// Each kind initialised at `(v, i)`.
fn machines(v: Complex64, i: Complex64) -> Vec<(Machine, Vec<f64>)> {
    let (sg, xs) = Sg::init(&SgParams::default(), W0, v, i);
    let (gfm, xm) = Gfm::init(&GfmParams::default(), W0, v, i);
    let (gfl, xl) = Gfl::init(&GflParams::default(), W0, v, i);
    vec![(Machine::Sg(sg), xs), (Machine::Gfm(gfm), xm), (Machine::Gfl(gfl), xl)]
}

fn worst(x: &[f64]) -> f64 {
    x.iter().fold(0.0f64, |a, d| a.max(d.abs()))
}

/// Generating with reactive power out and in, absorbing, far off angle 0.
fn operating_points() -> Vec<(Complex64, Complex64)> {
    vec![
        op(1.0, 0.0, 0.5, 0.0),
        op(1.0, 12.0, 0.5, 0.3),
        op(0.98, -35.0, 0.5, -0.2),
        op(1.03, 170.0, -0.4, 0.1),
        op(1.0, -120.0, 0.2, -0.5),
    ]
}

#[test]
fn every_init_is_an_equilibrium_drawing_the_current_it_was_given() {
    for (v, i) in operating_points() {
        for (m, x) in machines(v, i) {
            assert_eq!(x.len(), m.n());
            let mut dx = vec![0.0; m.n()];
            m.rhs(&x, [v.re, v.im], &mut dx);
            assert!(worst(&dx) < 1e-10, "{:?}: residual {:e} at v {v}, i {i}", m.names(), worst(&dx));
            let ig = m.current(&x);
            assert!(
                (ig[0] - i.re).abs() < 1e-12 && (ig[1] - i.im).abs() < 1e-12,
                "{:?}: drew {ig:?}, not {i}",
                m.names()
            );
            assert!((m.frequency(&x) - W0).abs() < 1e-9);
        }
    }
}

/// SimplusGT's state counts without its constant states: the 4-bus case's
/// 45 = 2 x 4 (SG) + 12 (GFM) + 9 (GFL) + 4 x 2 (buses) + 4 x 2 (lines).
#[test]
fn state_counts_add_up_to_the_default_case() {
    let (v, i) = op(1.0, 0.0, 0.5, 0.0);
    let n: Vec<usize> = machines(v, i).iter().map(|(m, _)| m.n()).collect();
    assert_eq!(n, vec![4, 12, 9]);
    assert_eq!(2 * n[0] + n[1] + n[2] + 8 + 8, 45);
}

/// At the default case's operating points (MODEL.md section 13: the GFM
/// at bus 3 generating 0.5 at V 1, the GFL at bus 4 generating 0.5 and
/// absorbing 0.2 of reactive power, each machine generating 0.5), behind
/// the default case's line and half of it, every eigenvalue of the
/// apparatus on a stiff source is in the left half plane. (Behind
/// `Z_SMALL` the droop GFM and the undamped SG are not: a P-w droop on a
/// stiff grid has a large power-angle gain, measured +33 1/s at 12.7 Hz.)
#[test]
fn each_apparatus_on_a_stiff_source_is_stable_at_the_default_case_points() {
    let cases: Vec<(usize, (Complex64, Complex64))> = vec![
        (0, op(1.0, 5.0, 0.5, 0.1)),
        (1, op(1.0, 0.0, 0.5, 0.0)),
        (1, op(1.0, 8.0, 0.5, 0.15)),
        (2, op(1.0, -3.0, 0.5, -0.2)),
        (2, op(0.98, 10.0, 0.5, -0.2)),
    ];
    for z in [Z_LINE, Z_LINE * 0.5] {
        for &(kind, (v, i)) in &cases {
            let (m, xm) = machines(v, i).swap_remove(kind);
            let names = m.names();
            let (sys, x0) = StiffSource::at(m, xm, v, i, z, SHUNT);
            let mut dx = vec![0.0; sys.dim()];
            sys.rhs(&x0, &mut dx);
            assert!(worst(&dx) < 1e-8, "{names:?}: not at rest, {:e}", worst(&dx));
            let a = scale_to_pu(&jacobian(&sys, &x0), &sys.scales());
            let eigs = eigenvalues(&a).expect("eigenvalues");
            assert_eq!(eigs.len(), sys.dim());
            let right = eigs.iter().map(|l| l.re).fold(f64::NEG_INFINITY, f64::max);
            assert!(right < -1e-2, "{names:?} behind {z}: rightmost real part {right} (eigenvalues {eigs:?})");
        }
    }
}

/// The complex-step Jacobian of each apparatus equals central differences.
#[test]
fn complex_step_jacobian_matches_central_differences() {
    let (v, i) = op(1.0, 20.0, 0.5, -0.2);
    for (m, xm) in machines(v, i) {
        let names = m.names();
        let (sys, x0) = StiffSource::at(m, xm, v, i, Z_SMALL, SHUNT);
        let a = jacobian(&sys, &x0);
        let b = jacobian_central_difference(&sys, &x0, 1e-7);
        let scale = a.iter().fold(0.0f64, |s, x| s.max(x.abs()));
        let err = (&a - &b).iter().fold(0.0f64, |s, x| s.max(x.abs()));
        assert!(err < 1e-5 * scale, "{names:?}: |A_cs - A_cd| = {err:e} of {scale:e}");
    }
}

/// Rotating the bus voltage by `a` with `delta + a` leaves every
/// derivative as it was and rotates the drawn current by `a`, at any
/// state (not only at rest); to first order `A r = 0` for the rotation
/// `r` (delta + 1, the voltage `(v_d, v_q) -> (-v_q, v_d)`).
#[test]
fn a_common_rotation_of_the_global_frame_changes_nothing() {
    let (v, i) = op(1.0, 25.0, 0.5, 0.2);
    for (m, xm) in machines(v, i) {
        let names = m.names();
        let n = m.n();
        let k = m.angle();
        // Off the equilibrium, so that the derivatives are not all zero.
        let x: Vec<f64> = xm.iter().enumerate().map(|(j, &s)| s + 0.01 * (j as f64 + 1.0).sin()).collect();
        let vv = [v.re + 0.03, v.im - 0.02];
        let mut f = vec![0.0; n];
        m.rhs(&x, vv, &mut f);
        let ig = m.current(&x);
        assert!(worst(&f) > 1.0, "{names:?}: the test point is at rest");
        for a in [0.7, -2.5, PI] {
            let mut xr = x.clone();
            xr[k] += a;
            let (s, c) = f64::sin_cos(a);
            let vr = [c * vv[0] - s * vv[1], s * vv[0] + c * vv[1]];
            let mut fr = vec![0.0; n];
            m.rhs(&xr, vr, &mut fr);
            let d: Vec<f64> = f.iter().zip(&fr).map(|(p, q)| p - q).collect();
            assert!(worst(&d) < 1e-9 * worst(&f), "{names:?}: f moved by {:e} under a rotation {a}", worst(&d));
            let igr = m.current(&xr);
            let want = [c * ig[0] - s * ig[1], s * ig[0] + c * ig[1]];
            assert!((igr[0] - want[0]).abs() < 1e-12 && (igr[1] - want[1]).abs() < 1e-12);
        }
        // A r = 0 and C r = rotated current, by complex step along r.
        let h = 1e-30;
        let mut xc: Vec<Complex64> = x.iter().map(|&s| Complex64::new(s, 0.0)).collect();
        xc[k].im = h;
        let vc = [Complex64::new(vv[0], -h * vv[1]), Complex64::new(vv[1], h * vv[0])];
        let mut fc = vec![Complex64::new(0.0, 0.0); n];
        m.rhs(&xc, vc, &mut fc);
        let ar: Vec<f64> = fc.iter().map(|z| z.im / h).collect();
        assert!(worst(&ar) < 1e-9 * worst(&f), "{names:?}: A r = {ar:?}");
        let cr = m.current(&xc);
        assert!((cr[0].im / h + ig[1]).abs() < 1e-12 && (cr[1].im / h - ig[0]).abs() < 1e-12);
    }
}

/// The converters' data read under SimplusGT's names; a missing key takes
/// the default case's value (`ftau_pll` 300), an unknown one is refused.
#[test]
fn converter_params_read_under_simplus_names() {
    let gfm: GfmParams = serde_json::from_str(r#"{"wLf": 0.06, "Dw": 0.04, "fidq": 500}"#).unwrap();
    assert_eq!(gfm, GfmParams { wlf: 0.06, dw: 0.04, fidq: 500.0, ..GfmParams::default() });
    let gfl: GflParams = serde_json::from_str(r#"{"Vdc": 2.0, "Cdc": 1.0, "fpll": 10, "R": 0.02}"#).unwrap();
    assert_eq!(gfl.ftau_pll, 300.0);
    assert_eq!(gfl, GflParams { vdc: 2.0, cdc: 1.0, fpll: 10.0, r: 0.02, ..GflParams::default() });
    assert!(serde_json::from_str::<GfmParams>(r#"{"Dx": 1}"#).is_err());
    assert!(serde_json::from_str::<GflParams>(r#"{"ftau": 300}"#).is_err());
}
