//! The steady state for a requested P, Q (or P, V) at the PCC
//! (MODEL.md section 5), and the equilibrium state vector of the closed loop.

use super::device::{Device, InverterParts};
use super::error::ModelError;
use super::params::Params;
use super::scenario::OpSpec;
use super::system::InverterSystem;
use super::Dynamics;
use num_complex::Complex64;
use serde::Serialize;

/// The solved steady state, in physical terms (all pu unless stated).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct OperatingPoint {
    /// Grid reactance, pu.
    pub zg: f64,
    /// Active and reactive power from the PCC into the line, pu.
    pub p: f64,
    pub q: f64,
    /// PCC voltage magnitude, pu.
    pub v_pcc: f64,
    /// PCC voltage angle against the infinite bus, rad.
    pub delta: f64,
    /// Line current magnitude, pu.
    pub i_line: f64,
    /// Inverter voltage magnitude, pu.
    pub v_inv: f64,
    /// Largest scaled residual `|f_i(x0)| / (scale_i w0)`.
    pub residual: f64,
}

impl OperatingPoint {
    /// The reading of a device on a line of `zg` pu from its terminal
    /// quantities.
    pub fn from_terminal(zg: f64, t: &Terminal, residual: f64) -> OperatingPoint {
        OperatingPoint { zg, p: t.p, q: t.q, v_pcc: t.v_pcc, delta: t.delta, i_line: t.i_out, v_inv: t.v_inv, residual }
    }
}

/// Largest residual accepted for an equilibrium, relative to
/// `scale_i * w0` per state.
pub const RESIDUAL_TOL: f64 = 1e-9;

/// Solves the PCC voltage for the requested power flow, grid frame, V.
fn pcc_voltage(p: &Params) -> Result<Complex64, ModelError> {
    let b = &p.base;
    let z = Complex64::new(p.line.rg, b.w0 * p.line.lg);
    let e = b.vdq;
    match p.op {
        OpSpec::PQ { p: pp, q } => {
            let s = Complex64::new(pp, q) * (b.sbase / b.kp);
            let sz = s * z.conj();
            let bq = -sz.im / e;
            let disc = e * e - 4.0 * (bq * bq - sz.re);
            if !(disc >= 0.0) {
                let pmax = e * e / (2.0 * z.norm()) * b.kp / b.sbase;
                return Err(ModelError::Infeasible {
                    reason: format!(
                        "P = {pp} pu, Q = {q} pu is beyond the static transfer limit of this line (Zg = {:.4} pu; P_max at Q = 0 is about {pmax:.3} pu)",
                        p.zg()
                    ),
                });
            }
            let a = 0.5 * (e + disc.sqrt());
            Ok(Complex64::new(a, bq))
        }
        OpSpec::PV { p: pp, v } => {
            let vm = v * e;
            let zn = z.norm();
            let ps = pp * b.sbase / b.kp;
            let arg = (ps * zn * zn - p.line.rg * vm * vm) / (e * vm * zn);
            if !(arg.abs() <= 1.0) {
                return Err(ModelError::Infeasible {
                    reason: format!(
                        "P = {pp} pu at V = {v} pu is beyond the static transfer limit of this line (Zg = {:.4} pu)",
                        p.zg()
                    ),
                });
            }
            let d = p.line.rg.atan2(b.w0 * p.line.lg) + arg.asin();
            Ok(Complex64::from_polar(vm, d))
        }
    }
}

/// Builds the closed-loop system at its operating point: setpoints frozen
/// from the power flow and the equilibrium state `x0`, checked against
/// `f(x0) = 0`.
pub fn solve(params: &Params) -> Result<(InverterSystem, Vec<f64>, OperatingPoint), ModelError> {
    let b = params.base;
    let z = Complex64::new(params.line.rg, b.w0 * params.line.lg);
    let vc = pcc_voltage(params)?;
    let ig = (vc - b.vdq) / z;
    let (device, mut x) = Device::init(params, vc, ig);
    let sys = InverterSystem::on_line(device);
    x.extend([ig.re, ig.im]);
    let (residual, worst) = scaled_residual(&sys, &x);
    if !(residual <= RESIDUAL_TOL) {
        return Err(ModelError::Residual { max_scaled: residual, state: sys.layout.names[worst].to_string() });
    }
    let op = OperatingPoint::from_terminal(params.zg(), &terminal(&sys, &x), residual);
    Ok((sys, x, op))
}

/// A device's terminal reading (from its states and the current it sends
/// out, grid frame), pu of its own base.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Terminal {
    /// Active and reactive power at the measurement point, pu.
    pub p: f64,
    pub q: f64,
    /// PCC voltage magnitude, pu.
    pub v_pcc: f64,
    /// PCC voltage angle against the grid frame, rad.
    pub delta: f64,
    /// Magnitude of the current sent into the network, pu.
    pub i_out: f64,
    /// Inverter voltage magnitude, pu.
    pub v_inv: f64,
}

/// The terminal reading of the single-device system at `x` (see
/// [`Terminal`]).
pub fn terminal(sys: &InverterSystem, x: &[f64]) -> Terminal {
    let k = sys.layout.ig;
    terminal_of(&sys.params, &sys.layout.device.parts, x, [x[k], x[k + 1]])
}

/// The terminal reading of a device at `x`: its states followed by the
/// current it sends out, grid frame (see [`Terminal`]).
pub fn device_terminal(device: &Device, x: &[f64]) -> Terminal {
    let n = device.layout.n;
    terminal_of(&device.params, &device.layout.parts, x, [x[n], x[n + 1]])
}

fn terminal_of(p: &Params, parts: &InverterParts, x: &[f64], ig: [f64; 2]) -> Terminal {
    let b = &p.base;
    let (pm, qm, _) = parts.power_and_frequency(p, x, ig);
    let vc_g = parts.pcc_voltage_grid(x);
    let vc = Complex64::new(vc_g[0], vc_g[1]);
    let (s, c) = x[parts.sync.delta].sin_cos();
    let k = parts.filter.il;
    let il = Complex64::new(x[k], x[k + 1]) * Complex64::new(c, s);
    let ig = Complex64::new(ig[0], ig[1]);
    let vi = vc + Complex64::new(p.filter.rf, b.w0 * p.filter.lf) * il;
    Terminal {
        p: pm / b.sbase,
        q: qm / b.sbase,
        v_pcc: vc.norm() / b.vdq,
        delta: vc.arg(),
        i_out: ig.norm() / b.idq,
        v_inv: vi.norm() / b.vdq,
    }
}

/// `max_i |f_i(x)| / (scale_i w0)` and the state where it occurs.
pub fn scaled_residual(sys: &InverterSystem, x: &[f64]) -> (f64, usize) {
    let mut dx = vec![0.0; sys.dim()];
    sys.rhs(x, &mut dx);
    let scales = sys.layout.scales(&sys.params);
    let w0 = sys.params.base.w0;
    let mut worst: (f64, usize) = (0.0, 0);
    for (i, (d, s)) in dx.iter().zip(&scales).enumerate() {
        let r = d.abs() / (s * w0);
        // A NaN residual wins and stays: it must never be hidden by a finite one.
        if !worst.0.is_nan() && !(r <= worst.0) {
            worst = (r, i);
        }
    }
    worst
}
