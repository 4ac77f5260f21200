//! Port admittance of the inverter at the PCC (MODEL.md section 7).
//!
//! Device = inverter + controls + delay + `Lf` + `Cf`; the line states are
//! removed and the line current `i_g` (grid frame, A, leaving the device
//! towards the line) becomes the input, the PCC voltage `v_c` (grid frame,
//! V) the output. `A`, `B`, `C` come by complex step from the same
//! `InverterSystem::device_rhs` and `pcc_voltage_grid` that the eigen
//! analysis and the time-domain runs use. Then, in the load convention
//! (current into the device),
//! `Z(s) = -C (sI - A)^-1 B` (ohm) and `Y(s) = Z(s)^-1` (S).
//!
//! Reported frame: the steady-state PCC voltage frame,
//! `Y_pcc = R(delta0)^T Y_grid R(delta0)`, `delta0` the PCC angle against
//! the infinite bus. Complex-vector form (`i = Y+ v + Y- conj(v)` with
//! `x = x_d + j x_q`): `Y+ = ((Ydd + Yqq) + j (Yqd - Ydq)) / 2`,
//! `Y- = ((Ydd - Yqq) + j (Yqd + Ydq)) / 2`. All frequencies are dq-frame
//! Hz; `Y+` at dq frequency `f` is the positive-sequence admittance at
//! natural-frame frequency `f + f0`.

use super::port::{PortDevice, PortError, PortModel, Workspace};
use crate::model::error::ModelError;
use crate::model::operating_point::{solve, OperatingPoint};
use crate::model::params::{Base, Params};
use crate::model::plant::GridLine;
use crate::model::{Device, InverterSystem, Scalar};
use nalgebra::Matrix2;
use num_complex::Complex64;
use std::f64::consts::PI;
use std::fmt;

/// Default lowest frequency of an admittance curve, Hz (dq frame).
pub const DEFAULT_F_MIN: f64 = 0.1;
/// Default highest frequency of an admittance curve, Hz (dq frame).
pub const DEFAULT_F_MAX: f64 = 5000.0;
/// Default number of frequencies of an admittance curve.
pub const DEFAULT_POINTS: usize = 400;
/// Largest accepted |frequency|, Hz.
pub const F_LIMIT: f64 = 1e7;

/// Why an admittance could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum AdmittanceError {
    /// No operating point or no valid model.
    Model(ModelError),
    /// The port model failed (singular at a frequency, non-finite).
    Port(PortError),
    /// A requested frequency is not finite or beyond `F_LIMIT`, Hz.
    BadFrequency { f_hz: f64 },
    /// A frequency grid request is malformed.
    BadGrid { reason: String },
}

impl fmt::Display for AdmittanceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AdmittanceError::Model(e) => write!(f, "{e}"),
            AdmittanceError::Port(e) => write!(f, "{e}"),
            AdmittanceError::BadFrequency { f_hz } => {
                write!(f, "frequency {f_hz} Hz is not usable (finite, |f| <= {F_LIMIT:e} Hz)")
            }
            AdmittanceError::BadGrid { reason } => write!(f, "frequency grid: {reason}"),
        }
    }
}

impl std::error::Error for AdmittanceError {}

impl From<ModelError> for AdmittanceError {
    fn from(e: ModelError) -> Self {
        AdmittanceError::Model(e)
    }
}

impl From<PortError> for AdmittanceError {
    fn from(e: PortError) -> Self {
        AdmittanceError::Port(e)
    }
}

/// The inverter seen from the PCC: every state but the line current.
impl PortDevice for InverterSystem {
    fn port_dim(&self) -> usize {
        self.layout.n - 2
    }
    fn port_rhs<T: Scalar>(&self, x: &[T], i: [T; 2], dx: &mut [T]) {
        self.device_rhs(x, i, dx);
    }
    fn port_voltage<T: Scalar>(&self, x: &[T]) -> [T; 2] {
        self.pcc_voltage_grid(x)
    }
    fn state_scales(&self) -> Vec<f64> {
        let mut s = self.layout.scales(&self.params);
        s.truncate(self.layout.n - 2);
        s
    }
}

/// A device alone seen from its PCC: all its states, driven by the
/// current it sends out.
impl PortDevice for Device {
    fn port_dim(&self) -> usize {
        self.layout.n
    }
    fn port_rhs<T: Scalar>(&self, x: &[T], i: [T; 2], dx: &mut [T]) {
        self.rhs(x, i, dx);
    }
    fn port_voltage<T: Scalar>(&self, x: &[T]) -> [T; 2] {
        self.pcc_voltage_grid(x)
    }
    fn state_scales(&self) -> Vec<f64> {
        self.scales()
    }
}

/// One frequency of an admittance curve.
#[derive(Clone, Debug, PartialEq)]
pub struct AdmittancePoint {
    /// dq-frame frequency, Hz (may be negative).
    pub f_hz: f64,
    /// Natural-frame frequency of the positive-sequence component, `f + f0`, Hz.
    pub f_natural_hz: f64,
    /// `Y_dq` in the PCC-voltage frame, S; rows d, q (current), columns d, q (voltage).
    pub y_dq: Matrix2<Complex64>,
    /// `Y+`, S.
    pub y_plus: Complex64,
    /// `Y-`, S.
    pub y_minus: Complex64,
    /// The grid (line) impedance `Zg` at the same frequency, ohm, dq frame.
    pub zg_dq: Matrix2<Complex64>,
}

/// The linearised device at its operating point, ready for frequency scans.
#[derive(Clone, Debug)]
pub struct DeviceAdmittance {
    /// The closed-loop system the device was cut from.
    pub system: InverterSystem,
    /// Equilibrium of the full system (device states then `i_gD, i_gQ`).
    pub x0: Vec<f64>,
    /// Its operating point.
    pub op: OperatingPoint,
    /// The port state-space model (grid frame).
    pub port: PortModel,
}

/// Solves the operating point and linearises the device at the PCC.
pub fn device_admittance(params: &Params) -> Result<DeviceAdmittance, AdmittanceError> {
    let (system, x0, op) = solve(params)?;
    let n = system.layout.n;
    let ig = [x0[n - 2], x0[n - 1]];
    let port = PortModel::from_device(&system, &x0[..n - 2], ig)?;
    Ok(DeviceAdmittance { system, x0, op, port })
}

/// `s = j 2 pi f` (1/s) for a dq-frame frequency in Hz, checked.
pub fn s_of(f_hz: f64) -> Result<Complex64, AdmittanceError> {
    if !(f_hz.is_finite() && f_hz.abs() <= F_LIMIT) {
        return Err(AdmittanceError::BadFrequency { f_hz });
    }
    Ok(Complex64::new(0.0, 2.0 * PI * f_hz))
}

/// `R(a) = [[cos a, -sin a], [sin a, cos a]]` (controller -> grid frame).
pub fn rotation(a: f64) -> Matrix2<Complex64> {
    let (s, c) = a.sin_cos();
    let r = |v: f64| Complex64::new(v, 0.0);
    Matrix2::new(r(c), r(-s), r(s), r(c))
}

/// `(Y+, Y-)` of a real-coefficient 2x2 dq matrix.
pub fn complex_vector(y: &Matrix2<Complex64>) -> (Complex64, Complex64) {
    let j = Complex64::i();
    let (ydd, ydq, yqd, yqq) = (y[(0, 0)], y[(0, 1)], y[(1, 0)], y[(1, 1)]);
    (((ydd + yqq) + j * (yqd - ydq)) * 0.5, ((ydd - yqq) + j * (yqd + ydq)) * 0.5)
}

/// The RL line in the dq frame rotating at `w0` (rad/s):
/// `Zg(s) = (Rg + s Lg) I + w0 Lg J`, `J = [[0, -1], [1, 0]]`, ohm.
/// It commutes with rotations, so it is the same in every dq frame.
pub fn grid_impedance_dq(line: &GridLine, w0: f64, s: Complex64) -> Matrix2<Complex64> {
    let diag = Complex64::new(line.rg, 0.0) + s * line.lg;
    let x = Complex64::new(w0 * line.lg, 0.0);
    Matrix2::new(diag, -x, x, diag)
}

impl DeviceAdmittance {
    /// The per-unit base of the model.
    pub fn base(&self) -> &Base {
        &self.system.params.base
    }

    /// `Z(s)` in the grid frame, ohm, at complex `s` (1/s).
    pub fn impedance_grid(&self, s: Complex64, ws: &mut Workspace) -> Result<Matrix2<Complex64>, PortError> {
        self.port.impedance(s, ws)
    }

    /// `Y_dq` in the PCC-voltage frame at complex `s` (1/s), S.
    pub fn admittance_pcc(&self, s: Complex64, ws: &mut Workspace) -> Result<Matrix2<Complex64>, PortError> {
        let y = self.port.admittance(s, ws)?;
        let r = rotation(self.op.delta);
        Ok(r.transpose() * y * r)
    }

    /// The grid impedance `Zg(s)`, ohm.
    pub fn grid_impedance(&self, s: Complex64) -> Matrix2<Complex64> {
        grid_impedance_dq(&self.system.params.line, self.base().w0, s)
    }

    /// One point of the curve at dq frequency `f_hz`.
    pub fn point(&self, f_hz: f64, ws: &mut Workspace) -> Result<AdmittancePoint, AdmittanceError> {
        let s = s_of(f_hz)?;
        let y_dq = self.admittance_pcc(s, ws)?;
        let (y_plus, y_minus) = complex_vector(&y_dq);
        Ok(AdmittancePoint {
            f_hz,
            f_natural_hz: f_hz + self.base().f0,
            y_dq,
            y_plus,
            y_minus,
            zg_dq: self.grid_impedance(s),
        })
    }

    /// The curve over `freqs` (dq-frame Hz, any sign).
    pub fn curve(&self, freqs: &[f64]) -> Result<Vec<AdmittancePoint>, AdmittanceError> {
        let mut ws = Workspace::default();
        freqs.iter().map(|&f| self.point(f, &mut ws)).collect()
    }
}

/// `n` log-spaced frequencies from `f_lo` to `f_hi` (Hz, both > 0, n >= 1).
pub fn log_grid(f_lo: f64, f_hi: f64, n: usize) -> Result<Vec<f64>, AdmittanceError> {
    if !(f_lo > 0.0 && f_hi > 0.0 && f_lo.is_finite() && f_hi <= F_LIMIT) {
        return Err(AdmittanceError::BadGrid {
            reason: format!("log grid ends must be in (0, {F_LIMIT:e}] Hz, got {f_lo}:{f_hi}"),
        });
    }
    if !(1..=1_000_000).contains(&n) {
        return Err(AdmittanceError::BadGrid { reason: format!("point count must be 1..=1000000, got {n}") });
    }
    if n == 1 {
        return Ok(vec![f_lo]);
    }
    let (a, b) = (f_lo.ln(), f_hi.ln());
    Ok((0..n).map(|i| (a + (b - a) * i as f64 / (n - 1) as f64).exp()).collect())
}

/// The log grid mirrored: `-f_hi .. -f_lo, f_lo .. f_hi` (2n frequencies,
/// ascending), for the complex-vector form where `Y+(-f) != conj(Y+(f))`.
pub fn symmetric_log_grid(f_lo: f64, f_hi: f64, n: usize) -> Result<Vec<f64>, AdmittanceError> {
    let pos = log_grid(f_lo, f_hi, n)?;
    Ok(pos.iter().rev().map(|f| -f).chain(pos.iter().copied()).collect())
}

/// Converts a matrix in S to pu (`Ybase = 1 / Zbase`).
pub fn to_pu(y: &Matrix2<Complex64>, zbase: f64) -> Matrix2<Complex64> {
    y * Complex64::new(zbase, 0.0)
}
