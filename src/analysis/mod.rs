//! Analyses derived from the one state equation: linearisation, eigen
//! analysis, sweeps and the critical boundary.

pub mod admittance;
pub mod assignment;
pub mod eigen;
pub mod eigvec;
pub mod error;
pub mod gnc;
pub mod hqr;
pub mod linearise;
pub mod map;
pub mod modal;
pub mod network;
pub mod passive;
pub mod port;
pub mod scan;
pub mod schur_solve;
pub mod sensitivity;
pub mod sweep;
// Time domain: integrator, equilibrium after a step, runs, oscillation reading.
pub mod equilibrium;
pub mod integrator;
pub mod oscillation;
pub mod timedomain;
