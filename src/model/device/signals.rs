//! The record the parts share: the signals of one evaluation of `f`, the
//! steady terminal quantities and frozen setpoints they initialise from,
//! and the allocator that numbers their states. In a file of its own so
//! that every part depends on it and it on no part.

use crate::model::scalar::Scalar;
use num_complex::Complex64;

/// References frozen at the operating point (MODEL.md section 5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Setpoints {
    /// Current references of current-controlled axes, A.
    pub id: f64,
    pub iq: f64,
    /// d-axis voltage reference, V.
    pub vd: f64,
    /// Active and reactive power setpoints, dq units (`kp` included), W/var.
    pub pset: f64,
    pub qset: f64,
    /// d-axis inductor current at the operating point (virtual resistance), A.
    pub id0: f64,
}

/// The signals the parts exchange during one evaluation of `f`, all in
/// the controller frame. Each is written by one part, before the parts
/// that read it run (the order of [`super::InverterParts::rhs`]).
#[derive(Clone, Copy, Debug)]
pub struct Signals<T> {
    /// Inductor current `i_l` (A) and capacitor voltage `v_c` (V): the
    /// filter's states.
    pub il: [T; 2],
    pub vc: [T; 2],
    /// The current sent out of the device (A), turned into the controller
    /// frame by the synchronisation.
    pub ig: [T; 2],
    /// The controller frame's frequency (rad/s), from the synchronisation.
    pub w: T,
    /// Measured active and reactive power (dq units, `kp` included), from
    /// the device's measurement point.
    pub p_m: T,
    pub q_m: T,
    /// Current references `[d, q]` (A), from the two outer loops.
    pub il_ref: [T; 2],
    /// Modulation reference `v*` (V), from the current loop.
    pub v_star: [T; 2],
    /// Inverter voltage `v_i` (V), from the delay.
    pub vi: [T; 2],
}

impl<T: Scalar> Signals<T> {
    pub(super) fn zero() -> Signals<T> {
        let z = T::cst(0.0);
        Signals { il: [z; 2], vc: [z; 2], ig: [z; 2], w: z, p_m: z, q_m: z, il_ref: [z; 2], v_star: [z; 2], vi: [z; 2] }
    }
}

/// The steady state at the device's terminals in the controller frame
/// (frame on the PCC voltage): what each part initialises from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Steady {
    /// PCC voltage (V), inductor current (A), inverter voltage (V) and the
    /// current sent out (A), controller frame.
    pub vc: Complex64,
    pub il: Complex64,
    pub vi: Complex64,
    pub ig: Complex64,
    /// The frame's angle against the grid frame (rad).
    pub delta: f64,
}

/// Numbers the states as the parts ask for them, and keeps their names.
#[derive(Default)]
pub(crate) struct Alloc {
    pub(super) names: Vec<&'static str>,
}

impl Alloc {
    pub(super) fn one(&mut self, name: &'static str) -> usize {
        self.names.push(name);
        self.names.len() - 1
    }

    pub(super) fn pair(&mut self, d: &'static str, q: &'static str) -> usize {
        let k = self.one(d);
        self.one(q);
        k
    }
}
