//! Small-signal analysis of a network at its operating point: the joint
//! state matrix, eigenvalues, participation by state and summed per device
//! (`network` for line and floating-bus states), and sweeps of any
//! parameter path.

use crate::analysis::eigen::eigenvalues;
use crate::analysis::error::AnalysisError;
use crate::analysis::linearise::jacobian;
use crate::analysis::modal::{mode_reading, participation, participations, rightmost, scale_to_pu};
use crate::analysis::sweep::{ModeReading, SweepModel};
use crate::model::error::ModelError;
use crate::model::network::init::solve_network;
use crate::model::network::{NetworkOperatingPoint, NetworkParams, NetworkSpec, NetworkSystem, Owner};
use nalgebra::DMatrix;
use num_complex::Complex64;
use serde::Serialize;

/// The name participation of line and floating-bus states is summed under.
pub const NETWORK_OWNER: &str = "network";

/// A linearised network.
#[derive(Clone, Debug)]
pub struct NetLinearisation {
    pub system: NetworkSystem,
    pub x0: Vec<f64>,
    pub op: NetworkOperatingPoint,
    /// State matrix in per-unit states `D^-1 A D` (same eigenvalues as the
    /// SI matrix, better conditioned).
    pub a_pu: DMatrix<f64>,
}

/// Resolves, solves and linearises a network scenario.
pub fn linearise_network(spec: &NetworkSpec) -> Result<NetLinearisation, ModelError> {
    let np = NetworkParams::from_spec(spec)?;
    linearise_params(&np)
}

/// Solves and linearises resolved network parameters.
pub fn linearise_params(np: &NetworkParams) -> Result<NetLinearisation, ModelError> {
    let (system, x0, op) = solve_network(np)?;
    let a = jacobian(&system, &x0);
    Ok(NetLinearisation { a_pu: scale_to_pu(&a, &system.scales), system, x0, op })
}

/// Eigenvalues of a network scenario (1/s).
pub fn network_eigenvalues(spec: &NetworkSpec) -> Result<Vec<Complex64>, AnalysisError> {
    let lin = linearise_network(spec)?;
    Ok(eigenvalues(&lin.a_pu)?)
}

/// One eigenvalue of a network with its reading.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct NetMode {
    /// `[re, im]`, 1/s.
    pub eigenvalue: [f64; 2],
    /// Damped frequency `|Im lambda| / 2 pi`, Hz (dq frame).
    pub freq_hz: f64,
    /// Natural frequency `|lambda| / 2 pi`, Hz.
    pub natural_hz: f64,
    /// Damping ratio `-Re lambda / |lambda|`.
    pub damping: f64,
    /// `(state, factor)`, summing to 1, largest first.
    pub participation: Vec<(String, f64)>,
    /// `(device, factor)` summed over each device's states, and
    /// [`NETWORK_OWNER`] for lines and floating buses; largest first.
    pub participation_by_device: Vec<(String, f64)>,
}

/// Participation factors summed per owner, largest first.
pub fn by_device(sys: &NetworkSystem, pf: &[f64]) -> Vec<(String, f64)> {
    let mut sums: Vec<(String, f64)> = sys.devices.iter().map(|d| (d.name.clone(), 0.0)).collect();
    sums.push((NETWORK_OWNER.into(), 0.0));
    let last = sums.len() - 1;
    for (o, p) in sys.owners.iter().zip(pf) {
        match o {
            Owner::Device(k) => sums[*k].1 += p,
            Owner::Network => sums[last].1 += p,
        }
    }
    sums.sort_by(|a, b| b.1.total_cmp(&a.1));
    sums
}

/// The modal reading of a network: one entry per eigenvalue with
/// `Im >= 0`, rightmost first.
pub fn network_modes(lin: &NetLinearisation, eigs: &[Complex64]) -> Vec<NetMode> {
    let mut picked: Vec<Complex64> = eigs.iter().copied().filter(|l| l.im >= 0.0).collect();
    picked.sort_by(|a, b| b.re.total_cmp(&a.re));
    let pfs = participations(&lin.a_pu, &picked);
    picked.into_iter().zip(pfs).map(|(l, pf)| mode_with(lin, l, pf)).collect()
}

/// The reading of one eigenvalue `l` of a linearised network.
pub fn network_mode(lin: &NetLinearisation, l: Complex64) -> NetMode {
    mode_with(lin, l, participation(&lin.a_pu, l))
}

/// The reading of eigenvalue `l` with its participation factors `pf`.
fn mode_with(lin: &NetLinearisation, l: Complex64, pf: Vec<f64>) -> NetMode {
    let (freq_hz, natural_hz, damping) = mode_reading(l);
    let participation_by_device = by_device(&lin.system, &pf);
    let mut named: Vec<(String, f64)> = lin.system.names.iter().cloned().zip(pf).collect();
    named.sort_by(|a, b| b.1.total_cmp(&a.1));
    NetMode { eigenvalue: [l.re, l.im], freq_hz, natural_hz, damping, participation: named, participation_by_device }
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
        let lin = linearise_network(&self.at(v)?)?;
        let eigs = eigenvalues(&lin.a_pu)?;
        let r = rightmost(&eigs).ok_or(AnalysisError::NoEigenvalues)?;
        let m = network_mode(&lin, Complex64::new(r.re, r.im.abs()));
        Ok((m.eigenvalue, m.participation))
    }
}
