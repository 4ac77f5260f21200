//! The closed-loop bus admittance of SimplusGT's figures (MODEL.md
//! section 13): a voltage perturbation at a machine's input, its drawn
//! current out, everything else in the loop.

mod common;

use common::{StiffSource, SHUNT, W0};
use hvc::analysis::network::bus_admittance::{closed_loop, machine_alone, BusAdmittance, MachineTap};
use hvc::analysis::port::{inverse2, Workspace};
use hvc::model::apparatus::{Apparatus, Gfl, GflParams, Gfm, GfmParams, Machine, Sg, SgParams};
use hvc::model::Dynamics;
use nalgebra::Matrix2;
use num_complex::Complex64;
use std::f64::consts::PI;

/// The default case's line, pu.
const Z_LINE: Complex64 = Complex64::new(0.01, 0.3);

/// Bus voltage and drawn current (global frame, pu, load convention) of
/// a device generating `p + j q` at `v = |v| e^{j theta}`.
fn op(v_mag: f64, theta: f64, p: f64, q: f64) -> (Complex64, Complex64) {
    let v = Complex64::from_polar(v_mag, theta);
    (v, -(Complex64::new(p, q) / v).conj())
}

fn machine(kind: usize, v: Complex64, i: Complex64) -> (Machine, Vec<f64>) {
    match kind {
        0 => {
            let (m, x) = Sg::init(&SgParams::default(), W0, v, i);
            (Machine::Sg(m), x)
        }
        1 => {
            let (m, x) = Gfm::init(&GfmParams::default(), W0, v, i);
            (Machine::Gfm(m), x)
        }
        _ => {
            let (m, x) = Gfl::init(&GflParams::default(), W0, v, i);
            (Machine::Gfl(m), x)
        }
    }
}

/// Each kind at a stiff source behind the default line, its closed loop
/// and the machine alone.
fn setups(theta: f64) -> Vec<(&'static [&'static str], BusAdmittance, BusAdmittance)> {
    let (v, i) = op(1.0, theta, 0.5, -0.1);
    (0..3)
        .map(|kind| {
            let (m, xm) = machine(kind, v, i);
            let nm = m.n();
            let alone = machine_alone(&m, &xm, [v.re, v.im]).expect("machine alone");
            let names = m.names();
            let (sys, x0) = StiffSource::at(m, xm, v, i, Z_LINE, SHUNT);
            let tap = MachineTap { offset: 0, v_state: nm, v_per_pu: 1.0 };
            let cl = closed_loop(&sys, &x0, &sys.scales(), &sys.m, tap).expect("closed loop");
            (names, cl, alone)
        })
        .collect()
}

/// `Y_rest` of the harness seen from the bus: the shunt `G || C` and the
/// line to the stiff source, dq frame at `W0` (`J = [[0, -1], [1, 0]]`).
fn y_rest(s: Complex64) -> Matrix2<Complex64> {
    let c = SHUNT.im / W0;
    let l = Z_LINE.im / W0;
    let sym = |a: Complex64, b: f64| Matrix2::new(a, Complex64::new(-b, 0.0), Complex64::new(b, 0.0), a);
    let shunt = sym(Complex64::new(SHUNT.re, 0.0) + s * c, SHUNT.im);
    let line = sym(Complex64::new(Z_LINE.re, 0.0) + s * l, Z_LINE.im);
    shunt + inverse2(&line).unwrap()
}

const FREQS: [f64; 10] = [-700.0, -55.0, -12.0, -1.3, -0.2, 0.2, 2.5, 9.0, 48.0, 1300.0];

/// The machine and the rest of the system are in series for a
/// perturbation at the machine's input: `Y^-1 = Y_dev^-1 + Y_rest^-1`,
/// with `Y_dev` from the machine alone and `Y_rest` written by hand.
#[test]
fn closed_loop_is_the_device_in_series_with_the_rest() {
    let mut ws = Workspace::default();
    for (names, cl, alone) in setups(0.3) {
        for f in FREQS {
            let s = Complex64::new(0.0, 2.0 * PI * f);
            let y = cl.y_global(s, &mut ws).unwrap();
            let yd = alone.y_global(s, &mut ws).unwrap();
            let want = inverse2(&(inverse2(&yd).unwrap() + inverse2(&y_rest(s)).unwrap())).unwrap();
            let scale = want.iter().map(|z| z.norm()).fold(0.0, f64::max);
            let err = (y - want).iter().map(|z| z.norm()).fold(0.0, f64::max);
            assert!(err < 1e-7 * scale, "{names:?} at {f} Hz: Y {y} vs series {want}");
        }
    }
}

/// A real dq model: `Y_dq+` at `-f` is the conjugate of `Y_dq-` at `+f`.
#[test]
fn y_plus_at_minus_f_is_the_conjugate_of_y_minus_at_f() {
    for (names, cl, _) in setups(-0.4) {
        let pos = cl.curve(&FREQS.map(f64::abs)).unwrap();
        let neg = cl.curve(&FREQS.map(|f| -f.abs())).unwrap();
        for (p, n) in pos.iter().zip(&neg) {
            let d = (n.y_plus - p.y_minus.conj()).norm();
            assert!(d < 1e-9 * p.y_minus.norm().max(1e-3), "{names:?} at {} Hz: {} vs {}", p.f_hz, n.y_plus, p.y_minus);
        }
    }
}

fn rot(a: f64) -> Matrix2<Complex64> {
    let (s, c) = a.sin_cos();
    Matrix2::new(c, -s, s, c).map(|v| Complex64::new(v, 0.0))
}

/// Moving the whole operating point by an angle leaves `Y_dq+`, `Y_dq-`
/// and `Y_dq` in the bus-voltage frame unchanged; the global-frame `Y_dq`
/// turns with it (`R Y R^T`).
#[test]
fn sequence_admittances_do_not_depend_on_the_frame_angle() {
    let a = setups(0.0);
    let b = setups(1.1);
    for ((names, ca, _), (_, cb, _)) in a.iter().zip(&b) {
        let pa = ca.curve(&FREQS).unwrap();
        let pb = cb.curve(&FREQS).unwrap();
        for (x, y) in pa.iter().zip(&pb) {
            let tol = 1e-8 * x.y_plus.norm().max(x.y_minus.norm());
            assert!((x.y_plus - y.y_plus).norm() < tol, "{names:?} at {} Hz", x.f_hz);
            assert!((x.y_minus - y.y_minus).norm() < tol, "{names:?} at {} Hz", x.f_hz);
            let d = (x.y_dq_bus - y.y_dq_bus).iter().map(|z| z.norm()).fold(0.0, f64::max);
            assert!(d < 1e-8 * x.y_dq_bus.iter().map(|z| z.norm()).fold(0.0, f64::max));
            let turned = rot(1.1) * x.y_dq * rot(1.1).transpose();
            let d = (turned - y.y_dq).iter().map(|z| z.norm()).fold(0.0, f64::max);
            assert!(d < 1e-8 * x.y_dq.iter().map(|z| z.norm()).fold(0.0, f64::max), "{names:?} at {} Hz", x.f_hz);
        }
    }
}

/// A tap outside the state vector is a typed error, not a panic.
#[test]
fn a_tap_outside_the_system_is_refused() {
    let (v, i) = op(1.0, 0.0, 0.5, 0.0);
    let (m, xm) = machine(1, v, i);
    let (sys, x0) = StiffSource::at(m, xm, v, i, Z_LINE, SHUNT);
    let tap = MachineTap { offset: 0, v_state: sys.dim() - 1, v_per_pu: 1.0 };
    assert!(closed_loop(&sys, &x0, &sys.scales(), &sys.m, tap).is_err());
    let tap = MachineTap { offset: 5, v_state: 12, v_per_pu: 1.0 };
    assert!(closed_loop(&sys, &x0, &sys.scales(), &sys.m, tap).is_err());
}
