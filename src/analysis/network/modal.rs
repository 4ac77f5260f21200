//! Small-signal analysis of a network scenario: the spec-level entry points
//! of the one modal analysis ([`crate::analysis::modal`]), which reads any
//! [`crate::model::SmallSignalSystem`], and sweeps of any parameter path.

use crate::analysis::error::AnalysisError;
use crate::analysis::modal::{closed_loop_eigenvalues, linearise, Linearisation};
use crate::analysis::sweep::{rightmost_mode_of, ModeReading, SweepModel};
use crate::model::error::ModelError;
use crate::model::network::{NetworkParams, NetworkSpec, NetworkSystem};
use num_complex::Complex64;

pub use crate::analysis::modal::{by_device, NETWORK_OWNER};

/// Resolves, solves and linearises a network scenario.
pub fn linearise_network(spec: &NetworkSpec) -> Result<Linearisation<NetworkSystem>, ModelError> {
    linearise(&NetworkParams::from_spec(spec)?)
}

/// Eigenvalues of a network scenario (1/s).
pub fn network_eigenvalues(spec: &NetworkSpec) -> Result<Vec<Complex64>, AnalysisError> {
    closed_loop_eigenvalues(&NetworkParams::from_spec(spec)?)
}

/// A network scenario over one parameter path, re-solved at every value.
pub struct PathModel<'a> {
    pub spec: &'a NetworkSpec,
    pub path: &'a str,
}

impl PathModel<'_> {
    /// The scenario at value `v` of the path.
    pub fn at(&self, v: f64) -> Result<NetworkSpec, ModelError> {
        self.spec.with_param(self.path, v)
    }
}

impl SweepModel for PathModel<'_> {
    fn eigenvalues_at(&self, v: f64) -> Result<Vec<Complex64>, AnalysisError> {
        network_eigenvalues(&self.at(v)?)
    }
    fn rightmost_mode_at(&self, v: f64) -> Result<ModeReading, AnalysisError> {
        rightmost_mode_of(&NetworkParams::from_spec(&self.at(v)?)?)
    }
}
