//! Several devices on one network (MODEL.md section 12): the scenario
//! format ([`spec`]: types only), reading a file ([`read`]) and its checks
//! ([`validate`]), its resolution into SI parameters ([`resolve`]), the
//! power flow, the one network state equation and its operating point,
//! parameter paths ([`path`]) and the shipped network presets. The files
//! depend on each other one way: `spec` <- `resolve` <- `validate` <-
//! `path` <- `read`.
//!
//! A device is the single-device model's device part
//! ([`crate::model::InverterSystem`]): it owns its states, its equation
//! and its initialisation from terminal quantities. The network owns the
//! topology, the state offsets, Kirchhoff's law at floating buses and the
//! line equations.

pub mod init;
pub mod machine;
pub mod path;
pub mod powerflow;
pub mod presets;
pub mod read;
pub mod resolve;
pub mod spec;
pub mod system;
pub mod validate;

pub use init::{solve_network, NetworkOperatingPoint};
pub use resolve::{BusKind, NetworkParams};
pub use spec::NetworkSpec;
pub use system::{NetworkSystem, Owner};
