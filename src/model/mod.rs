//! The physical model: parameters, control parts, the state equation and the
//! operating point. Pure Rust, SI units inside.

pub mod apparatus;
pub mod device;
pub mod dynamics;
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
pub mod simplus;
pub mod small_signal;
pub mod system;

pub use device::Device;
pub use dynamics::Dynamics;
pub use error::ModelError;
pub use mode::{AxisLoop, Mode, SyncKind};
pub use operating_point::OperatingPoint;
pub use params::Params;
pub use scalar::Scalar;
pub use scenario::Scenario;
pub use small_signal::{Owner, SmallSignalSystem, SystemParams};
pub use system::InverterSystem;
