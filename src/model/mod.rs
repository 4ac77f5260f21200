//! The physical model: parameters, control parts, the state equation and the
//! operating point. Pure Rust, SI units inside.

pub mod device;
pub mod error;
pub mod mode;
pub mod network;
pub mod operating_point;
pub mod options;
pub mod params;
pub mod passive;
pub mod plant;
pub mod presets;
pub mod scalar;
pub mod scenario;
pub mod system;

pub use device::Device;
pub use error::ModelError;
pub use mode::{AxisLoop, Mode, SyncKind};
pub use operating_point::OperatingPoint;
pub use params::Params;
pub use scalar::Scalar;
pub use scenario::Scenario;
pub use system::InverterSystem;

/// A set of autonomous ODEs `dx/dt = f(x)`, written once, generic over the
/// number type so that plain evaluation and the complex-step Jacobian share
/// the same code.
pub trait Dynamics {
    /// Number of states.
    fn dim(&self) -> usize;
    /// Writes `f(x)` into `dx` (both of length `dim()`).
    fn rhs<T: Scalar>(&self, x: &[T], dx: &mut [T]);
}
