//! The model's typed errors, with messages a user can act on.

use std::fmt;

/// Everything that can go wrong between a scenario and a solved model.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelError {
    /// The scenario text is not valid JSON or has a wrong type; `path` names
    /// the key (`ctrl.kpi`).
    Parse { path: String, message: String },
    /// A key holds a value outside its documented range.
    OutOfRange { key: String, value: f64, expected: String },
    /// A key holds a name that is not one of the allowed choices.
    UnknownChoice { key: String, value: String, allowed: String },
    /// No steady state exists for the requested power at this grid impedance.
    Infeasible { reason: String },
    /// The equilibrium found does not satisfy `f(x0) = 0`.
    Residual { max_scaled: f64, state: String },
    /// Newton's method for a new equilibrium did not converge.
    NoEquilibrium { reason: String },
    /// The eigen solver failed.
    Eigen(String),
    /// A network scenario is inconsistent (unknown or duplicate names, a
    /// floating bus without C, an island, mixed conventions); `key` names
    /// the place (`lines.L2.to`, `devices.inv1.bus`).
    Network { key: String, message: String },
    /// The network power flow has no solution from a flat start (beyond the
    /// transfer limit, a singular Jacobian or no convergence); `devices`
    /// names the devices whose injections could not be met.
    PowerFlow { devices: Vec<String>, reason: String },
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Parse { path, message } => {
                if path.is_empty() || path == "." {
                    write!(f, "{message}")
                } else {
                    write!(f, "{path}: {message}")
                }
            }
            ModelError::OutOfRange { key, value, expected } => {
                write!(f, "{key}: {value} is out of range ({expected})")
            }
            ModelError::UnknownChoice { key, value, allowed } => {
                write!(f, "{key}: unknown value \"{value}\" (allowed: {allowed})")
            }
            ModelError::Infeasible { reason } => write!(f, "no operating point: {reason}"),
            ModelError::Residual { max_scaled, state } => write!(
                f,
                "the operating point does not satisfy f(x0) = 0 (scaled residual {max_scaled:.2e} in {state})"
            ),
            ModelError::NoEquilibrium { reason } => write!(f, "no equilibrium found: {reason}"),
            ModelError::Eigen(m) => write!(f, "eigen analysis failed: {m}"),
            ModelError::Network { key, message } => write!(f, "{key}: {message}"),
            ModelError::PowerFlow { devices, reason } => {
                if devices.is_empty() {
                    write!(f, "no power-flow solution: {reason}")
                } else {
                    write!(f, "no power-flow solution for {}: {reason}", devices.join(", "))
                }
            }
        }
    }
}

impl std::error::Error for ModelError {}

impl From<crate::analysis::eigen::EigenError> for ModelError {
    fn from(e: crate::analysis::eigen::EigenError) -> Self {
        ModelError::Eigen(e.to_string())
    }
}
