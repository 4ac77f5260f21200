//! The closed-loop bus admittance SimplusGT plots (its Figures 200/201,
//! MODEL.md section 13): a voltage perturbation `u` added at a machine's
//! voltage input (global frame, pu), the machine's drawn current `i`
//! (global frame, pu, load convention) as output, with the network and
//! every other device in the loop. From the one joint state equation by
//! complex step: `dx/dt = f(x) + B u`, `i = C x`, so
//! `Y(s) = C (sI - A)^-1 B` (no feed-through: the drawn current is a state).
//!
//! For a machine at a bus whose rest of the system has the admittance
//! `Y_rest`, `Y = Y_dev (Y_dev + Y_rest)^-1 Y_rest`, i.e.
//! `Y^-1 = Y_dev^-1 + Y_rest^-1`: the device and the rest in series, which
//! is what the tests check. The device-only admittance `Y_dev` (the machine
//! alone, its bus voltage as input) is [`machine_alone`].
//!
//! Sequence form: `T Y T^-1` with `T = [[1, j], [1, -j]]`; `Y_dq+` is its
//! `[0, 0]` entry, `Y_dq-` its `[1, 1]` entry. For a real dq model
//! `Y_dq+(-f) = conj(Y_dq-(f))`. `Y_dq+` does not depend on the frame's
//! angle; the 2x2 `Y_dq` does, and is given in the global frame and in the
//! frame of the bus's steady-state voltage.

use crate::analysis::admittance::{rotation, s_of, AdmittanceError};
use crate::analysis::port::{PortDevice, PortError, PortModel, Workspace};
use crate::model::apparatus::Machine;
use crate::model::{Dynamics, Scalar};
use nalgebra::Matrix2;
use num_complex::Complex64;

/// Where a machine sits in a joint state vector.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MachineTap {
    /// Its first state; it has `Machine::n` of them.
    pub offset: usize,
    /// The first of the two states holding its bus voltage (global frame).
    pub v_state: usize,
    /// The bus-voltage states' unit per pu (the system's dq voltage base,
    /// V; 1 for a pu system).
    pub v_per_pu: f64,
}

/// The joint system with `u` added at one machine's voltage input.
struct PerturbedAtMachine<'a, D: Dynamics> {
    sys: &'a D,
    m: &'a Machine,
    tap: MachineTap,
    scales: &'a [f64],
}

impl<D: Dynamics> PerturbedAtMachine<'_, D> {
    fn machine_states(&self) -> std::ops::Range<usize> {
        self.tap.offset..self.tap.offset + self.m.n()
    }
}

/// In [`PortDevice`] terms the "current" input is `u` and the "voltage"
/// output the drawn current, so the port model's `impedance` is `-Y`.
impl<D: Dynamics> PortDevice for PerturbedAtMachine<'_, D> {
    fn port_dim(&self) -> usize {
        self.sys.dim()
    }
    fn port_rhs<T: Scalar>(&self, x: &[T], u: [T; 2], dx: &mut [T]) {
        self.sys.rhs(x, dx);
        // The machine's rows again, its input shifted by u (with u = 0 the
        // same numbers as the joint f: the tests check it).
        let o = self.tap.v_state;
        let k = self.tap.v_per_pu;
        let v = [x[o] / k + u[0], x[o + 1] / k + u[1]];
        let r = self.machine_states();
        self.m.rhs(&x[r.clone()], v, &mut dx[r]);
    }
    fn port_voltage<T: Scalar>(&self, x: &[T]) -> [T; 2] {
        self.m.current(&x[self.machine_states()])
    }
    fn state_scales(&self) -> Vec<f64> {
        self.scales.to_vec()
    }
}

/// A machine alone, its bus voltage (global frame, pu) as input.
struct Alone<'a>(&'a Machine);

impl PortDevice for Alone<'_> {
    fn port_dim(&self) -> usize {
        self.0.n()
    }
    fn port_rhs<T: Scalar>(&self, x: &[T], v: [T; 2], dx: &mut [T]) {
        self.0.rhs(x, v, dx);
    }
    fn port_voltage<T: Scalar>(&self, x: &[T]) -> [T; 2] {
        self.0.current(x)
    }
    fn state_scales(&self) -> Vec<f64> {
        self.0.scales()
    }
}

/// A linearised transfer from a voltage (pu) to a machine's drawn current
/// (pu), ready for frequency evaluation.
#[derive(Clone, Debug)]
pub struct BusAdmittance {
    /// Angle of the bus's steady-state voltage against the global frame, rad.
    pub angle: f64,
    /// The port model (its `impedance` is `-Y`).
    pub model: PortModel,
}

/// One frequency of a bus admittance, pu of the system base.
#[derive(Clone, Debug, PartialEq)]
pub struct BusAdmittancePu {
    /// dq-frame Hz (may be negative).
    pub f_hz: f64,
    /// `Y_dq` in the global frame; rows d, q (current), columns d, q (voltage).
    pub y_dq: Matrix2<Complex64>,
    /// `Y_dq` in the frame of the bus's steady-state voltage.
    pub y_dq_bus: Matrix2<Complex64>,
    /// `(T Y T^-1)[0, 0]`.
    pub y_plus: Complex64,
    /// `(T Y T^-1)[1, 1]`.
    pub y_minus: Complex64,
}

/// `(Y_dq+, Y_dq-)`: the diagonal of `T Y T^-1`, `T = [[1, j], [1, -j]]`.
pub fn sequence_diagonal(y: &Matrix2<Complex64>) -> (Complex64, Complex64) {
    let j = Complex64::i();
    let (ydd, ydq, yqd, yqq) = (y[(0, 0)], y[(0, 1)], y[(1, 0)], y[(1, 1)]);
    let sum = ydd + yqq;
    let cross = j * (yqd - ydq);
    ((sum + cross) * 0.5, (sum - cross) * 0.5)
}

impl BusAdmittance {
    /// `Y(s)` in the global frame, pu; `s` in 1/s.
    pub fn y_global(&self, s: Complex64, ws: &mut Workspace) -> Result<Matrix2<Complex64>, PortError> {
        Ok(-self.model.impedance(s, ws)?)
    }

    /// Every form at dq frequency `f_hz`.
    pub fn point(&self, f_hz: f64, ws: &mut Workspace) -> Result<BusAdmittancePu, AdmittanceError> {
        let y = self.y_global(s_of(f_hz)?, ws)?;
        let r = rotation(self.angle);
        let (y_plus, y_minus) = sequence_diagonal(&y);
        Ok(BusAdmittancePu { f_hz, y_dq: y, y_dq_bus: r.transpose() * y * r, y_plus, y_minus })
    }

    /// The curve over `freqs` (dq-frame Hz).
    pub fn curve(&self, freqs: &[f64]) -> Result<Vec<BusAdmittancePu>, AdmittanceError> {
        let mut ws = Workspace::default();
        freqs.iter().map(|&f| self.point(f, &mut ws)).collect()
    }
}

/// The closed loop at a machine of the joint system `sys` at its
/// equilibrium `x0`: `u` added at the machine's voltage input, its drawn
/// current out. `scales` are the typical state magnitudes (for the
/// balancing before the Hessenberg reduction).
pub fn closed_loop<D: Dynamics>(
    sys: &D,
    x0: &[f64],
    scales: &[f64],
    m: &Machine,
    tap: MachineTap,
) -> Result<BusAdmittance, PortError> {
    let n = sys.dim();
    let fits = tap.offset + m.n() <= n && tap.v_state + 2 <= n && scales.len() == n;
    if !fits || x0.len() != n {
        return Err(PortError::BadState { expected: n, got: x0.len() });
    }
    let p = PerturbedAtMachine { sys, m, tap, scales };
    let model = PortModel::from_device(&p, x0, [0.0, 0.0])?;
    let angle = x0[tap.v_state + 1].atan2(x0[tap.v_state]);
    Ok(BusAdmittance { angle, model })
}

/// The machine alone at its states `xm`, fed its bus voltage `v` (global
/// frame, pu): the device-only admittance, not SimplusGT's closed loop.
pub fn machine_alone(m: &Machine, xm: &[f64], v: [f64; 2]) -> Result<BusAdmittance, PortError> {
    let model = PortModel::from_device(&Alone(m), xm, v)?;
    Ok(BusAdmittance { angle: v[1].atan2(v[0]), model })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sequence diagonal of a rotation-symmetric matrix `a I + b J`
    /// (`J = [[0, -1], [1, 0]]`) is `(a + j b, a - j b)`.
    #[test]
    fn sequence_diagonal_of_a_symmetric_matrix() {
        let (a, b) = (Complex64::new(0.3, -1.2), Complex64::new(2.0, 0.5));
        let y = Matrix2::new(a, -b, b, a);
        let (p, m) = sequence_diagonal(&y);
        let j = Complex64::i();
        assert!((p - (a + j * b)).norm() < 1e-15 && (m - (a - j * b)).norm() < 1e-15);
    }
}
