//! Why a time-domain run could not start (its own file so that the
//! disturbance, the run types and the runs all depend on it, and it on none).

use crate::analysis::integrator::IntegratorError;
use crate::model::error::ModelError;
use std::fmt;

/// Why a time-domain run could not start.
#[derive(Clone, Debug, PartialEq)]
pub enum SimError {
    /// No operating point before (or, for a re-dispatch, after) the step.
    Model(ModelError),
    /// A run setting outside its range, named.
    BadOption { name: &'static str, value: f64, expected: &'static str },
    /// The integrator refused its settings.
    Integrator(IntegratorError),
    /// A disturbance this kind of system cannot take (a reference step of a
    /// network, a line trip or a path step other than the grid step of the
    /// single device).
    NotApplicable {
        /// The disturbance's kind (`Trip`, `PowerStep`, ...).
        disturbance: &'static str,
        /// The system it was given to (`the single device`, `a network`).
        system: &'static str,
    },
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::Model(e) => write!(f, "{e}"),
            SimError::BadOption { name, value, expected } => write!(f, "{name}: {value} is out of range ({expected})"),
            SimError::Integrator(e) => write!(f, "{e}"),
            SimError::NotApplicable { disturbance, system } => write!(
                f,
                "a {disturbance} disturbance does not apply to {system} (the single device takes its grid step \
                 and P, Q, V reference steps; a network a step of any parameter path or a line trip)"
            ),
        }
    }
}

impl std::error::Error for SimError {}

impl From<ModelError> for SimError {
    fn from(e: ModelError) -> Self {
        SimError::Model(e)
    }
}
