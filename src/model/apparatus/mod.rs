//! SimplusGT's apparatus (MODEL.md section 13): a synchronous machine
//! (Type 0), a droop grid-forming inverter with an LCL filter (Type 20) and
//! a grid-following inverter with a DC link (Type 10).
//!
//! Conventions, shared by every kind here and unlike section 3's inverter:
//! per unit on the system base; time in seconds; the global frame rotates
//! at `W0`; each apparatus has its own frame at angle `delta` to it
//! (`d delta/dt = w - W0`); its port is driven by the bus voltage `v`
//! (global frame) and its output is the current `i` it draws from the bus
//! (load convention, global frame), which is always a state. So an
//! apparatus sits at a bus with a shunt `G || C` whose voltage is a state.
//!
//! Each kind implements [`Apparatus`]; [`Machine`] is the one type the
//! network holds.

mod gfl;
mod gfm;
mod sg;

pub use gfl::{Gfl, GflParams};
pub use gfm::{Gfm, GfmParams};
pub use sg::{Sg, SgParams};

use crate::model::scalar::Scalar;
use num_complex::Complex64;

/// One SimplusGT apparatus kind: its states, its `f` and its equilibrium.
pub trait Apparatus: Sized {
    /// Its parameters, pu on the system base, under SimplusGT's names.
    type Params;

    /// The equilibrium at bus voltage `v` and drawn current `i` (global
    /// frame, pu, load convention) at frequency `w0` (rad/s): fixes the
    /// references the operating point determines (SimplusGT's equilibrium
    /// formulas) and returns the apparatus with its states.
    fn init(p: &Self::Params, w0: f64, v: Complex64, i: Complex64) -> (Self, Vec<f64>);

    /// State names, in state order.
    fn names(&self) -> &'static [&'static str];

    /// Derivatives of the states `x` given the bus voltage `v` (global
    /// frame, pu).
    fn rhs<T: Scalar>(&self, x: &[T], v: [T; 2], dx: &mut [T]);

    /// The current drawn from the bus (global frame, pu, load convention).
    fn current<T: Scalar>(&self, x: &[T]) -> [T; 2];

    /// Index of the angle state `delta` (rad, against the global frame).
    fn angle(&self) -> usize;

    /// Its frame's frequency at `x`, rad/s.
    fn frequency(&self, x: &[f64]) -> f64;

    /// Typical magnitude of each state (pu quantities 1, frequencies `W0`).
    fn scales(&self) -> Vec<f64>;
}

/// `e^{j a} x` for a dq pair.
#[inline]
pub(crate) fn rotate<T: Scalar>(x: [T; 2], a: T) -> [T; 2] {
    let (s, c) = (a.sin(), a.cos());
    [c * x[0] - s * x[1], s * x[0] + c * x[1]]
}

/// Any SimplusGT apparatus.
#[derive(Clone, Debug, PartialEq)]
pub enum Machine {
    /// Synchronous machine (Type 0).
    Sg(Sg),
    /// Droop grid-forming inverter with an LCL filter (Type 20).
    Gfm(Gfm),
    /// Grid-following inverter with a DC link (Type 10).
    Gfl(Gfl),
}

/// The parameters of any SimplusGT apparatus.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MachineParams {
    Sg(SgParams),
    Gfm(GfmParams),
    Gfl(GflParams),
}

impl Machine {
    /// See [`Apparatus::init`]: the apparatus of parameters `p` at bus
    /// voltage `v` drawing `i` (global frame, pu, load convention).
    pub fn init(p: &MachineParams, w0: f64, v: Complex64, i: Complex64) -> (Machine, Vec<f64>) {
        match p {
            MachineParams::Sg(p) => {
                let (m, x) = Sg::init(p, w0, v, i);
                (Machine::Sg(m), x)
            }
            MachineParams::Gfm(p) => {
                let (m, x) = Gfm::init(p, w0, v, i);
                (Machine::Gfm(m), x)
            }
            MachineParams::Gfl(p) => {
                let (m, x) = Gfl::init(p, w0, v, i);
                (Machine::Gfl(m), x)
            }
        }
    }

    /// State names.
    pub fn names(&self) -> &'static [&'static str] {
        match self {
            Machine::Sg(m) => m.names(),
            Machine::Gfm(m) => m.names(),
            Machine::Gfl(m) => m.names(),
        }
    }

    /// Number of states.
    pub fn n(&self) -> usize {
        self.names().len()
    }

    /// See [`Apparatus::rhs`].
    #[inline]
    pub fn rhs<T: Scalar>(&self, x: &[T], v: [T; 2], dx: &mut [T]) {
        match self {
            Machine::Sg(m) => m.rhs(x, v, dx),
            Machine::Gfm(m) => m.rhs(x, v, dx),
            Machine::Gfl(m) => m.rhs(x, v, dx),
        }
    }

    /// See [`Apparatus::current`].
    #[inline]
    pub fn current<T: Scalar>(&self, x: &[T]) -> [T; 2] {
        match self {
            Machine::Sg(m) => m.current(x),
            Machine::Gfm(m) => m.current(x),
            Machine::Gfl(m) => m.current(x),
        }
    }

    /// See [`Apparatus::angle`].
    pub fn angle(&self) -> usize {
        match self {
            Machine::Sg(m) => m.angle(),
            Machine::Gfm(m) => m.angle(),
            Machine::Gfl(m) => m.angle(),
        }
    }

    /// See [`Apparatus::frequency`].
    pub fn frequency(&self, x: &[f64]) -> f64 {
        match self {
            Machine::Sg(m) => m.frequency(x),
            Machine::Gfm(m) => m.frequency(x),
            Machine::Gfl(m) => m.frequency(x),
        }
    }

    /// See [`Apparatus::scales`].
    pub fn scales(&self) -> Vec<f64> {
        match self {
            Machine::Sg(m) => m.scales(),
            Machine::Gfm(m) => m.scales(),
            Machine::Gfl(m) => m.scales(),
        }
    }
}
