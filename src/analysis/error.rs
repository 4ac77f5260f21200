//! The analysis layer's error: a model error (no operating point, a bad
//! scenario) wrapped, or a failure of the analysis itself. The model layer
//! knows nothing of this type.

use super::eigen::EigenError;
use crate::model::error::ModelError;
use std::fmt;

/// Everything that can go wrong between a solved model and an analysis
/// result.
#[derive(Clone, Debug, PartialEq)]
pub enum AnalysisError {
    /// The model could not be built or solved.
    Model(ModelError),
    /// The eigen solver failed.
    Eigen(EigenError),
    /// The state matrix has no eigenvalues (an empty model).
    NoEigenvalues,
    /// A derived computation failed (a figure, a frequency grid), in words.
    Failed(String),
}

impl fmt::Display for AnalysisError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AnalysisError::Model(e) => write!(f, "{e}"),
            AnalysisError::Eigen(e) => write!(f, "eigen analysis failed: {e}"),
            AnalysisError::NoEigenvalues => write!(f, "the model has no states, so no eigenvalues"),
            AnalysisError::Failed(m) => write!(f, "{m}"),
        }
    }
}

impl std::error::Error for AnalysisError {}

impl From<ModelError> for AnalysisError {
    fn from(e: ModelError) -> Self {
        AnalysisError::Model(e)
    }
}

impl From<EigenError> for AnalysisError {
    fn from(e: EigenError) -> Self {
        AnalysisError::Eigen(e)
    }
}
