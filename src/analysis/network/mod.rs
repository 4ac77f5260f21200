//! Analyses of a network (MODEL.md section 12), all derived from the one
//! network state equation: eigenvalues and participation (by state and by
//! device), sweeps and boundaries over any parameter path, the admittance
//! of a device at its PCC and of the rest of the system seen from a bus,
//! the GNC verdict at a bus, and time-domain runs.

pub mod modal;
pub mod port;

pub use modal::{linearise_network, network_eigenvalues, network_modes, NetLinearisation, NetMode, PathModel};
