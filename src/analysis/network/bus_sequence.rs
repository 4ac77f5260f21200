//! The three positive-sequence admittances `Y_dq+` at a bus that the page
//! draws as SimplusGT does (MODEL.md section 13): the device there alone,
//! the rest of the system seen from the bus (with the bus's own shunt
//! capacitor, which sits beside the network as seen from the device), and
//! the closed loop, over negative and positive frequency, pu of the system
//! base.
//!
//! Only positive frequencies are evaluated: for a real dq model
//! `Y_dq+(-f) = conj(Y_dq-(f))` (the tests check it against a direct
//! evaluation at `-f`), so one evaluation gives both sides.
//!
//! The closed loop is SimplusGT's where a machine sits at the bus (the
//! joint model, [`super::bus_admittance::closed_loop_at_bus`]); at one of
//! the paper's inverters it is the same perturbation written as the device
//! and the rest in series, `Y = Y_dev (Y_dev + Y_rest)^-1 Y_rest`; at a bus
//! without a device there is nothing in series and it is the rest itself.

use super::bus_admittance::{sequence_diagonal, BusAdmittancePu};
use super::port::{BusAdmittancePoint, BusCut};
use crate::analysis::admittance::s_of;
use crate::analysis::port::inverse2;
use nalgebra::Matrix2;
use num_complex::Complex64;

/// What the closed loop at a bus is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClosedLoopKind {
    /// SimplusGT's joint model, a machine at the bus.
    Machine,
    /// One of the paper's inverters and the rest in series.
    Series,
    /// No device at the bus: the rest alone.
    RestOnly,
}

/// `Y_dq+` of the three at one signed dq-frame frequency, pu.
#[derive(Clone, Debug, PartialEq)]
pub struct BusSequencePoint {
    /// dq-frame Hz, negative or positive.
    pub f_hz: f64,
    /// The device at the bus alone (none without one).
    pub device: Option<Complex64>,
    /// The rest of the system seen from the bus, its shunt C included.
    pub rest: Complex64,
    /// The closed loop.
    pub closed_loop: Complex64,
}

/// Both sides from the cut's points at positive frequencies (`pts`, S, as
/// [`BusCut::curve`] gives them) and, at a machine's bus, the closed loop
/// at the same frequencies (`closed`, pu). Points are in the order
/// `-f_n .. -f_1, f_1 .. f_n` for ascending `pts`; non-positive and
/// non-finite frequencies are left out.
pub fn bus_sequence(
    cut: &BusCut,
    pts: &[BusAdmittancePoint],
    closed: Option<&[BusAdmittancePu]>,
) -> (ClosedLoopKind, Vec<BusSequencePoint>) {
    let zb = Complex64::new(cut.zbase, 0.0);
    let kind = match (closed.is_some(), pts.iter().any(|p| p.y_device.is_some())) {
        (true, _) => ClosedLoopKind::Machine,
        (false, true) => ClosedLoopKind::Series,
        (false, false) => ClosedLoopKind::RestOnly,
    };
    let mut neg = Vec::new();
    let mut pos = Vec::new();
    for (k, p) in pts.iter().enumerate() {
        let Ok(s) = s_of(p.f_hz) else { continue };
        if p.f_hz <= 0.0 {
            continue;
        }
        let dev = p.y_device.map(|y| y * zb);
        let rest: Matrix2<Complex64> = p.y_rest * zb + cut.y_shunt_c(s) * zb;
        let cl = match kind {
            ClosedLoopKind::Machine => closed.and_then(|c| c.get(k)).map(|c| (c.y_plus, c.y_minus)),
            ClosedLoopKind::Series => dev.and_then(|d| series(&d, &rest)).map(|y| sequence_diagonal(&y)),
            ClosedLoopKind::RestOnly => Some(sequence_diagonal(&rest)),
        };
        let Some((cl_p, cl_m)) = cl else { continue };
        let dev_pm = dev.map(|d| sequence_diagonal(&d));
        let rest_pm = sequence_diagonal(&rest);
        pos.push(BusSequencePoint { f_hz: p.f_hz, device: dev_pm.map(|d| d.0), rest: rest_pm.0, closed_loop: cl_p });
        neg.push(BusSequencePoint {
            f_hz: -p.f_hz,
            device: dev_pm.map(|d| d.1.conj()),
            rest: rest_pm.1.conj(),
            closed_loop: cl_m.conj(),
        });
    }
    neg.reverse();
    neg.extend(pos);
    (kind, neg)
}

/// `Y_dev (Y_dev + Y_rest)^-1 Y_rest`, i.e. `(Y_dev^-1 + Y_rest^-1)^-1`
/// without inverting either alone (a device or rest may be singular).
fn series(dev: &Matrix2<Complex64>, rest: &Matrix2<Complex64>) -> Option<Matrix2<Complex64>> {
    Some(dev * inverse2(&(dev + rest))? * rest)
}
