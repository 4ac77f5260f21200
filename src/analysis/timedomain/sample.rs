//! The output samples of a single-device run.

use crate::model::system::InverterSystem;
use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::PI;

/// One output sample. dq quantities of the filter are in the controller
/// frame, the line current in the grid frame; abc are instantaneous phase
/// values in pu of the rated phase peak, on the grid angle `w0 t`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Sample {
    /// s.
    pub t: f64,
    /// Active power at the measurement point, pu.
    pub p: f64,
    /// Reactive power, pu.
    pub q: f64,
    /// `|v_c|`, pu.
    pub v_pcc: f64,
    /// Controller frequency, rad/s.
    pub w: f64,
    /// Controller angle against the grid frame, rad.
    pub delta: f64,
    /// `[i_ld, i_lq]`, pu, controller frame.
    pub il_dq: [f64; 2],
    /// `[i_gD, i_gQ]`, pu, grid frame.
    pub ig_dq: [f64; 2],
    /// `[v_cd, v_cq]`, pu, controller frame.
    pub vc_dq: [f64; 2],
    /// Phase currents of `i_l`, pu.
    pub il_abc: [f64; 3],
    /// Phase currents of `i_g`, pu.
    pub ig_abc: [f64; 3],
    /// Phase voltages of `v_c`, pu.
    pub vc_abc: [f64; 3],
}

/// The output sample of state `x` at time `t`.
pub fn sample(sys: &InverterSystem, t: f64, x: &[f64]) -> Sample {
    let b = &sys.params.base;
    let l = &sys.layout;
    let (pm, qm, w) = sys.power_and_frequency(x);
    let (vb, ib) = (b.vdq, b.idq);
    let delta = x[l.delta];
    let rot = Complex64::from_polar(1.0, delta);
    let il = Complex64::new(x[l.il], x[l.il + 1]) / ib;
    let vc = Complex64::new(x[l.vc], x[l.vc + 1]) / vb;
    let ig = Complex64::new(x[l.ig], x[l.ig + 1]) / ib;
    let th = b.w0 * t;
    let abc = |z: Complex64| {
        let k = 2.0 * PI / 3.0;
        [
            (z * Complex64::from_polar(1.0, th)).re,
            (z * Complex64::from_polar(1.0, th - k)).re,
            (z * Complex64::from_polar(1.0, th + k)).re,
        ]
    };
    Sample {
        t,
        p: pm / b.sbase,
        q: qm / b.sbase,
        v_pcc: vc.norm(),
        w,
        delta,
        il_dq: [il.re, il.im],
        ig_dq: [ig.re, ig.im],
        vc_dq: [vc.re, vc.im],
        il_abc: abc(il * rot),
        ig_abc: abc(ig),
        vc_abc: abc(vc * rot),
    }
}
