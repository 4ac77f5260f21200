//! The single device in the time domain: where its run starts (the fast
//! path: [`InverterSystem`] rather than its one-device network, same
//! samples to 1e-9 pu, `tests/network_time_domain.rs`) and what the generic
//! run and report read of it.

use super::disturbance::post_disturbance_system;
use super::disturbance::Disturbance;
use super::divergence::{DivergenceReason, Limits};
use super::error::SimError;
use super::run::{SimInput, Simulated, Start};
use super::sample::{sample, Sample};
use crate::analysis::equilibrium::{describe_equilibrium, find_equilibrium};
use crate::analysis::error::AnalysisError;
use crate::model::error::ModelError;
use crate::model::network::spec::SINGLE_DEVICE;
use crate::model::operating_point::{solve, OperatingPoint};
use crate::model::params::Params;
use crate::model::system::InverterSystem;
use num_complex::Complex64;

/// The single device's run starts from its parameters; the disturbances it
/// takes are its grid step and the P, Q, V reference steps.
impl SimInput for Params {
    type System = InverterSystem;

    fn start(&self, d: &Disturbance) -> Result<Start<InverterSystem>, SimError> {
        let (pre, x0, before) = solve(self)?;
        let post = post_disturbance_system(self, &pre, &before, d)?;
        Ok(Start { pre, x0, before, post })
    }
}

impl Simulated for InverterSystem {
    type Sample = Sample;

    fn sample_time(s: &Sample) -> f64 {
        s.t
    }

    fn sample_p(s: &Sample, _k: usize) -> f64 {
        s.p
    }

    fn steady_p(op: &OperatingPoint, _k: usize) -> f64 {
        op.p
    }

    fn equilibrium_near(&self, guess: &[f64]) -> Result<(Vec<f64>, OperatingPoint), ModelError> {
        let x = find_equilibrium(self, guess)?;
        let op = describe_equilibrium(self, &x);
        Ok((x, op))
    }

    fn eigenvalues_at(&self, x: &[f64]) -> Result<Vec<Complex64>, AnalysisError> {
        let a = crate::analysis::linearise::jacobian(self, x);
        let a_pu = crate::analysis::modal::scale_to_pu(&a, &self.layout.scales(&self.params));
        Ok(crate::analysis::eigen::eigenvalues(&a_pu)?)
    }

    fn sample(&self, t: f64, x: &[f64]) -> Sample {
        sample(self, t, x)
    }

    fn angles(&self, x: &[f64]) -> Vec<f64> {
        vec![x[self.layout.delta]]
    }

    /// A limit names the device, as in its one-device network.
    fn beyond_limits(&self, x: &[f64], delta0: &[f64], lim: &Limits) -> Option<(Option<String>, DivergenceReason)> {
        if !x.iter().all(|v| v.is_finite()) {
            return Some((None, DivergenceReason::NonFinite));
        }
        let s = sample(self, 0.0, x);
        let il = s.il_dq[0].hypot(s.il_dq[1]);
        let ig = s.ig_dq[0].hypot(s.ig_dq[1]);
        let dw = s.w - self.params.base.w0;
        let ddelta = x[self.layout.delta] - delta0[0];
        let reason = if s.v_pcc > lim.v_max_pu {
            DivergenceReason::Overvoltage { v_pu: s.v_pcc }
        } else if il > lim.i_max_pu || ig > lim.i_max_pu {
            DivergenceReason::Overcurrent { i_pu: il.max(ig), line: ig >= il }
        } else if dw.abs() > lim.dw_max {
            DivergenceReason::FrequencyExcursion { dw }
        } else if ddelta.abs() > lim.slip_max {
            DivergenceReason::PoleSlip { ddelta }
        } else {
            return None;
        };
        Some((Some(SINGLE_DEVICE.to_string()), reason))
    }
}
