//! Analyses of a network (MODEL.md section 12), all derived from the one
//! network state equation: the spec-level entry points of the one modal
//! analysis, sweeps and boundaries over any parameter path, the admittance
//! of a device at its PCC and of the rest of the system seen from a bus,
//! the GNC verdict at a bus.

pub mod bus_admittance;
pub mod bus_sequence;
pub mod modal;
pub mod port;

pub use modal::{linearise_network, network_eigenvalues, PathModel};
