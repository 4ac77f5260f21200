//! One small-signal system: what every analysis above the model needs of a
//! closed loop, whether it is the single inverter on its infinite bus
//! ([`InverterSystem`]) or a network of devices ([`NetworkSystem`]). The
//! linearisation, the mode reading, sweeps and boundaries are written once
//! against [`SmallSignalSystem`].
//!
//! The single inverter is the one-device network with the shape of the
//! single-device model: the same states in the same order (the device's
//! states, then the line current), the same equation and the same operating
//! point. It keeps its own, cheaper system because the network's solve
//! (power flow, per-device assembly) costs more per point; both implement
//! this trait and give results of the same types.

use super::error::ModelError;
use super::network::init::solve_network;
pub use super::network::system::Owner;
use super::network::{NetworkOperatingPoint, NetworkParams, NetworkSystem};
use super::operating_point::{solve, OperatingPoint};
use super::params::Params;
use super::system::InverterSystem;
use super::Dynamics;
use serde::Serialize;
use std::borrow::Cow;
use std::fmt::Debug;

use super::network::spec::SINGLE_DEVICE;

/// A closed loop that can be put at its operating point and linearised:
/// its states (names, owners, typical magnitudes), its devices and its
/// equation `f(x)` ([`Dynamics`]).
pub trait SmallSignalSystem: Dynamics + Clone + Debug {
    /// The solved steady state as it is reported (pu).
    type OperatingPoint: Clone + Debug + PartialEq + Serialize;

    /// State names, in state order (`i_ld` for the single device,
    /// `inv1.i_ld`, `B0.v_D`, `L1.i_D` in a network).
    fn state_names(&self) -> Cow<'_, [String]>;

    /// The owner of each state, in state order: a device, or the network
    /// (lines and floating buses; the single device's line current too).
    fn owners(&self) -> Cow<'_, [Owner]>;

    /// The device names, indexed as [`Owner::Device`] indexes them.
    fn device_names(&self) -> Vec<String>;

    /// Typical magnitude of each state (A, V, rad/s, rad, W): the scaling
    /// to per unit before the eigen solve.
    fn state_scales(&self) -> Cow<'_, [f64]>;

    /// The common rotation at `x` (SI states) of a system whose frame no
    /// infinite bus holds: a direction with `A r = 0`, the reference mode.
    /// `None` (the default) when an infinite bus fixes the frame.
    fn rotation(&self, _x: &[f64]) -> Option<Vec<f64>> {
        None
    }
}

/// Resolved parameters (SI) from which a [`SmallSignalSystem`] is built at
/// its operating point: [`Params`] for the single device, [`NetworkParams`]
/// for a network.
pub trait SystemParams {
    /// The system these parameters build.
    type System: SmallSignalSystem;

    /// Builds the closed loop at its operating point: the system, the state
    /// `x0` with `f(x0) = 0` and the steady state in physical terms.
    #[allow(clippy::type_complexity)]
    fn solve(&self) -> Result<(Self::System, Vec<f64>, Operating<Self>), ModelError>;
}

/// The operating-point type of the system that parameters `P` build.
pub type Operating<P> = <<P as SystemParams>::System as SmallSignalSystem>::OperatingPoint;

impl SystemParams for Params {
    type System = InverterSystem;

    fn solve(&self) -> Result<(InverterSystem, Vec<f64>, OperatingPoint), ModelError> {
        solve(self)
    }
}

impl SystemParams for NetworkParams {
    type System = NetworkSystem;

    fn solve(&self) -> Result<(NetworkSystem, Vec<f64>, NetworkOperatingPoint), ModelError> {
        solve_network(self)
    }
}

impl SmallSignalSystem for InverterSystem {
    type OperatingPoint = OperatingPoint;

    fn state_names(&self) -> Cow<'_, [String]> {
        Cow::Owned(self.layout.names.iter().map(|s| s.to_string()).collect())
    }

    /// Every state is the device's except the line current `i_gD, i_gQ`
    /// (the last two), which is the network's, as in the one-device network.
    fn owners(&self) -> Cow<'_, [Owner]> {
        let n = self.layout.n;
        Cow::Owned((0..n).map(|i| if i + 2 >= n { Owner::Network } else { Owner::Device(0) }).collect())
    }

    fn device_names(&self) -> Vec<String> {
        vec![SINGLE_DEVICE.to_string()]
    }

    fn state_scales(&self) -> Cow<'_, [f64]> {
        Cow::Owned(self.layout.scales(&self.params))
    }
}

impl SmallSignalSystem for NetworkSystem {
    type OperatingPoint = NetworkOperatingPoint;

    fn state_names(&self) -> Cow<'_, [String]> {
        Cow::Borrowed(self.names())
    }

    fn owners(&self) -> Cow<'_, [Owner]> {
        Cow::Borrowed(&self.owners)
    }

    /// The inverters, then the machines (as their states are numbered).
    fn device_names(&self) -> Vec<String> {
        self.devices.iter().map(|d| d.name.clone()).chain(self.machines.iter().map(|m| m.name.clone())).collect()
    }

    fn state_scales(&self) -> Cow<'_, [f64]> {
        Cow::Borrowed(&self.scales)
    }

    fn rotation(&self, x: &[f64]) -> Option<Vec<f64>> {
        NetworkSystem::rotation(self, x)
    }
}
