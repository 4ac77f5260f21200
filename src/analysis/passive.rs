//! Poles of the passive network (LC filter + line), the first thing the page
//! shows and the plant that every control mode contains.

use super::eigen::{eigenvalues, EigenError};
use super::linearise::jacobian;
use crate::model::passive::PassiveNetwork;
use crate::model::plant::{Filter, GridLine};
use num_complex::Complex64;

/// The paper's filter and base (MODEL.md section 9 defaults): `Lf` 3.6 mH,
/// `Rf` 0.08 ohm, `Cf` 30 uF, `Rg` 0.33 ohm, 200 V line-line, 1500 VA, 50 Hz.
pub fn paper_network(zg_pu: f64) -> PassiveNetwork {
    let w0 = 2.0 * std::f64::consts::PI * 50.0;
    let zbase = 200.0_f64 * 200.0 / 1500.0;
    PassiveNetwork {
        filter: Filter { lf: 3.6e-3, rf: 0.08, cf: 30e-6 },
        line: GridLine { lg: zg_pu * zbase / w0, rg: 0.33 },
        w0,
    }
}

/// Eigenvalues (1/s, dq frame) of the passive network.
pub fn passive_poles(net: &PassiveNetwork) -> Result<Vec<Complex64>, EigenError> {
    let a = jacobian(net, &[0.0; 6]);
    eigenvalues(&a)
}
