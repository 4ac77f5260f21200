//! Port admittance: closed forms through the real code path, frame
//! conventions, and consistency with the closed-loop eigenvalues.
// Native only: the wasm32 build runs the browser tests (web_canvas.rs).
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::admittance::{
    complex_vector, device_admittance, grid_impedance_dq, log_grid, rotation, s_of, symmetric_log_grid, AdmittanceError,
};
use hvc::analysis::modal::closed_loop_eigenvalues;
use hvc::analysis::port::{det2, PortDevice, PortModel, Workspace};
use hvc::model::params::DelayKind;
use hvc::model::presets::preset;
use hvc::model::scenario::OpSpec;
use hvc::model::{InverterSystem, Mode, Params, Scalar};
use nalgebra::Matrix2;
use num_complex::Complex64;
use std::f64::consts::PI;

const W0: f64 = 2.0 * PI * 50.0;
const TEST_FREQS: [f64; 7] = [-700.0, -30.0, 5.0, 20.0, 100.0, 500.0, 3000.0];

fn rel(a: Complex64, b: Complex64) -> f64 {
    (a - b).norm() / b.norm()
}

/// A bare capacitor in the dq frame: the smallest device with a current
/// input and a voltage output.
struct Capacitor {
    cf: f64,
}

impl PortDevice for Capacitor {
    fn port_dim(&self) -> usize {
        2
    }
    fn port_rhs<T: Scalar>(&self, x: &[T], i: [T; 2], dx: &mut [T]) {
        dx[0] = -i[0] / self.cf + x[1] * W0;
        dx[1] = -i[1] / self.cf - x[0] * W0;
    }
    fn port_voltage<T: Scalar>(&self, x: &[T]) -> [T; 2] {
        [x[0], x[1]]
    }
}

#[test]
fn a_bare_capacitor_has_y_plus_cf_times_s_plus_j_w0() {
    let cf = 30e-6;
    let m = PortModel::from_device(&Capacitor { cf }, &[200.0, 10.0], [1.0, 2.0]).unwrap();
    let mut ws = Workspace::default();
    for f in TEST_FREQS {
        let s = s_of(f).unwrap();
        let (yp, ym) = complex_vector(&m.admittance(s, &mut ws).unwrap());
        let want = (s + Complex64::new(0.0, W0)) * cf;
        assert!(rel(yp, want) < 1e-12, "f {f}: {yp} vs {want}");
        assert!(ym.norm() < 1e-12 * want.norm(), "f {f}: Y- = {ym}");
    }
}

/// GFL with every gain zero and no delay: the inverter terminal is a
/// constant voltage in a frame that does not move, so the device is the LC
/// filter with the inverter side shorted.
fn zero_gain_params() -> Params {
    let mut p = Params::from_scenario(&preset("paper-demo", Mode::GFL).unwrap()).unwrap();
    let g = &mut p.gains;
    (g.kpi, g.kii, g.kp_pll, g.ki_pll, g.vff, g.dec) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    p.delay = DelayKind::None;
    p
}

#[test]
fn zero_gain_inverter_is_cf_parallel_with_the_rl_branch() {
    let p = zero_gain_params();
    let (lf, rf, cf) = (p.filter.lf, p.filter.rf, p.filter.cf);
    let dev = device_admittance(&p).unwrap();
    let j = Complex64::i();
    for pt in dev.curve(&TEST_FREQS).unwrap() {
        let s = s_of(pt.f_hz).unwrap();
        let sn = s + j * W0; // natural-frame s
        let want = sn * cf + 1.0 / (rf + sn * lf);
        assert!(rel(pt.y_plus, want) < 1e-9, "f {}: {} vs {want}", pt.f_hz, pt.y_plus);
        assert!(pt.y_minus.norm() < 1e-9 * want.norm(), "f {}: Y- = {}", pt.f_hz, pt.y_minus);
        assert_eq!(pt.f_natural_hz, pt.f_hz + 50.0);
    }
}

#[test]
fn huge_lf_with_zero_inverter_current_leaves_the_capacitor() {
    // Operating point with i_l = 0: v_c = Vdq / (1 + j w0 Cf Z).
    let mut p = Params::from_scenario(&preset("paper-demo", Mode::GFL).unwrap()).unwrap();
    let b = p.base;
    let z = Complex64::new(p.line.rg, W0 * p.line.lg);
    let vc = b.vdq / (1.0 + Complex64::i() * W0 * p.filter.cf * z);
    let ig = (vc - b.vdq) / z;
    let s = vc * ig.conj() * b.kp / b.sbase;
    p.op = OpSpec::PQ { p: s.re, q: s.im };
    p.filter.lf = 1e4;
    let dev = device_admittance(&p).unwrap();
    for pt in dev.curve(&[-400.0, 5.0, 20.0, 100.0, 500.0, 2000.0]).unwrap() {
        let sn = s_of(pt.f_hz).unwrap() + Complex64::new(0.0, W0);
        let want = sn * p.filter.cf;
        assert!(rel(pt.y_plus, want) < 1e-4, "f {}: {} vs {want}", pt.f_hz, pt.y_plus);
        assert!(pt.y_minus.norm() < 1e-4 * want.norm(), "f {}: Y- = {}", pt.f_hz, pt.y_minus);
    }
}

/// The inverter with its port expressed in a fixed frame rotated by `a`
/// from the grid frame: `i_grid = R(a) i`, `v = R(a)^T v_grid`.
struct Rotated<'a> {
    sys: &'a InverterSystem,
    a: f64,
}

impl PortDevice for Rotated<'_> {
    fn port_dim(&self) -> usize {
        self.sys.port_dim()
    }
    fn port_rhs<T: Scalar>(&self, x: &[T], i: [T; 2], dx: &mut [T]) {
        let (s, c) = self.a.sin_cos();
        self.sys.port_rhs(x, [i[0] * c - i[1] * s, i[0] * s + i[1] * c], dx);
    }
    fn port_voltage<T: Scalar>(&self, x: &[T]) -> [T; 2] {
        let (s, c) = self.a.sin_cos();
        let v = self.sys.port_voltage(x);
        [v[0] * c + v[1] * s, -v[0] * s + v[1] * c]
    }
    fn state_scales(&self) -> Vec<f64> {
        self.sys.state_scales()
    }
}

#[test]
fn reported_y_dq_is_the_admittance_seen_in_the_pcc_voltage_frame() {
    for mode in [Mode::GFL, Mode::GFM] {
        let mut p = Params::from_scenario(&preset("paper-demo", mode).unwrap()).unwrap();
        p.op = OpSpec::PQ { p: 0.6, q: 0.2 }; // a clearly non-zero PCC angle
        let dev = device_admittance(&p).unwrap();
        assert!(dev.op.delta.abs() > 0.05);
        let n = dev.system.layout.n;
        let rot = Rotated { sys: &dev.system, a: dev.op.delta };
        let ig = [dev.x0[n - 2], dev.x0[n - 1]];
        let (s, c) = dev.op.delta.sin_cos();
        let m = PortModel::from_device(&rot, &dev.x0[..n - 2], [c * ig[0] + s * ig[1], c * ig[1] - s * ig[0]]).unwrap();
        let mut ws = Workspace::default();
        for f in TEST_FREQS {
            let s = s_of(f).unwrap();
            let direct = m.admittance(s, &mut ws).unwrap();
            let reported = dev.admittance_pcc(s, &mut ws).unwrap();
            let scale = direct.iter().map(|v| v.norm()).fold(0.0, f64::max);
            assert!((direct - reported).iter().all(|v| v.norm() < 1e-9 * scale), "{mode} f {f}");
        }
        // And the rotation itself: R(a) takes controller-frame d to (cos a, sin a).
        let r = rotation(0.3);
        assert!((r[(1, 0)].re - 0.3f64.sin()).abs() < 1e-15);
    }
}

#[test]
fn negative_frequency_is_the_conjugate_of_the_2x2() {
    let p = Params::from_scenario(&preset("paper-demo", Mode::GFM).unwrap()).unwrap();
    let dev = device_admittance(&p).unwrap();
    let mut ws = Workspace::default();
    for f in [3.0, 47.0, 800.0] {
        let yp = dev.point(f, &mut ws).unwrap().y_dq;
        let ym = dev.point(-f, &mut ws).unwrap().y_dq;
        assert!((yp.map(|v| v.conj()) - ym).iter().all(|v| v.norm() < 1e-12 * yp.norm()));
    }
}

#[test]
fn zg_plus_z_is_singular_at_every_closed_loop_eigenvalue() {
    for mode in [Mode::GFM, Mode::GFL, Mode::HYB_DROOP, Mode::HYB_PLL] {
        let p = Params::from_scenario(&preset("paper-demo", mode).unwrap()).unwrap();
        let dev = device_admittance(&p).unwrap();
        let mut ws = Workspace::default();
        for l in closed_loop_eigenvalues(&p).unwrap() {
            if l.norm() < 1.0 {
                continue;
            }
            let zg = grid_impedance_dq(&p.line, W0, l);
            let Ok(z) = dev.impedance_grid(l, &mut ws) else { continue };
            let sum: Matrix2<Complex64> = z + zg;
            // Relative determinant: |det| against the product of column norms.
            let cols = sum.column(0).norm() * sum.column(1).norm();
            assert!(det2(&sum).norm() < 1e-6 * cols, "{mode} at {l}: {}", det2(&sum).norm() / cols);
        }
    }
}

#[test]
fn grid_impedance_is_the_rl_line_in_dq() {
    let p = Params::from_scenario(&preset("paper-demo", Mode::GFL).unwrap()).unwrap();
    let s = s_of(10.0).unwrap();
    let z = grid_impedance_dq(&p.line, W0, s);
    let (zp, zm) = complex_vector(&z);
    let want = p.line.rg + (s + Complex64::new(0.0, W0)) * p.line.lg;
    assert!(rel(zp, want) < 1e-14 && zm.norm() < 1e-14);
}

#[test]
fn bad_frequencies_and_grids_are_typed_errors() {
    let p = Params::from_scenario(&preset("paper-demo", Mode::GFL).unwrap()).unwrap();
    let dev = device_admittance(&p).unwrap();
    for f in [f64::NAN, f64::INFINITY, 1e9] {
        assert!(matches!(dev.curve(&[f]), Err(AdmittanceError::BadFrequency { .. })));
    }
    assert!(matches!(log_grid(0.0, 10.0, 5), Err(AdmittanceError::BadGrid { .. })));
    assert!(matches!(log_grid(1.0, 10.0, 0), Err(AdmittanceError::BadGrid { .. })));
    let g = symmetric_log_grid(0.1, 5000.0, 400).unwrap();
    assert_eq!(g.len(), 800);
    assert!(g.windows(2).all(|w| w[0] < w[1]));
    assert!((g[799] - 5000.0).abs() < 1e-9 && (g[0] + 5000.0).abs() < 1e-9);
    // No operating point: a typed model error, not a panic.
    let mut far = p.with_zg(5.0);
    far.op = OpSpec::PQ { p: 0.9, q: 0.0 };
    assert!(matches!(device_admittance(&far), Err(AdmittanceError::Model(_))));
}

/// The Schur path of `PortModel::impedance` (block back substitution) and
/// the Hessenberg path it replaced agree for every mode of every preset
/// over 200 frequencies of either sign, and the presets do take the Schur
/// path (else the speed-up is not there).
#[test]
fn schur_and_hessenberg_solves_agree_on_every_preset() {
    // Not 0 Hz: a device with an integrator in its droop or PLL has a pole
    // there, and |Z| ~ 1e16 is rounding on either path.
    let freqs = symmetric_log_grid(0.01, 20_000.0, 100).unwrap();
    let mut checked = 0;
    for name in hvc::model::presets::PRESETS.map(|p| p.name) {
        for (label, mode) in Mode::PAPER {
            for zg in [0.05, 0.3, 0.8] {
                let params = Params::from_scenario(&preset(name, mode).unwrap()).unwrap().with_zg(zg);
                let Ok(dev) = device_admittance(&params) else { continue };
                checked += 1;
                let name = format!("{name} {label} Zg {zg} pu");
                check_schur(&dev.port, &freqs, &name);
            }
        }
    }
    assert!(checked >= 30, "{checked} models checked");
}

/// `port`'s Schur path against its Hessenberg path over `freqs`.
fn check_schur(port: &PortModel, freqs: &[f64], name: &str) {
    assert!(port.has_schur(), "{name}: no Schur form");
    let slow = port.clone().hessenberg_only();
    let (mut w1, mut w2) = (Workspace::default(), Workspace::default());
    for &f in freqs {
        let s = Complex64::new(0.0, 2.0 * PI * f);
        let (a, b) = (port.impedance(s, &mut w1).unwrap(), slow.impedance(s, &mut w2).unwrap());
        let scale = b.iter().map(|v| v.norm()).fold(0.0, f64::max);
        let err = (a - b).iter().map(|v| v.norm()).fold(0.0, f64::max);
        assert!(err <= 1e-9 * scale, "{name} at {f} Hz: {err:e} vs |Z| {scale:e}");
    }
}
