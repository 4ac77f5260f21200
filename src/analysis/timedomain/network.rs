//! Nonlinear runs of a network (MODEL.md section 12): from the operating
//! point, through a step of any parameter path (references frozen; a step
//! of a device's `op` re-dispatches that device) or a line switched out,
//! with per-device waveforms (P, Q, |v|, omega) and divergence checks that
//! name the device.

// `!(x > 0.0)` is meant: it rejects NaN as well as the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::run::{SimInput, Start};
use super::{Disturbance, DivergenceReason, Limits, SimError, SimOptions, Simulated, DEFAULT_DT_OUT, DEFAULT_TOL};
use crate::analysis::equilibrium::damped_newton;
use crate::analysis::error::AnalysisError;
use crate::analysis::linearise::jacobian;
use crate::analysis::modal::{reference_index_of, scale_to_pu};
use crate::model::device::DeviceLayout;
use crate::model::error::{ModelError, NetworkProblem};
use crate::model::network::init::{describe, network_residual, solve_network, NetworkOperatingPoint};
use crate::model::network::path::network_path;
use crate::model::network::system::NetMachine;
use crate::model::network::{NetworkParams, NetworkSpec, NetworkSystem};
use crate::model::operating_point::RESIDUAL_TOL;
use crate::model::Dynamics;
use nalgebra::DMatrix;
use num_complex::Complex64;
use serde::Serialize;

impl SimOptions {
    /// The scenario's `step` and `sim.T`, default output grid and tolerance.
    pub fn from_spec(spec: &NetworkSpec) -> SimOptions {
        let (t_step, disturbance) = match &spec.step {
            None => (spec.sim.t, Disturbance::None),
            Some(st) => match (&st.param, st.to, &st.trip) {
                (Some(p), Some(to), _) => (st.t, Disturbance::Param { path: network_path(p), to }),
                (_, _, Some(l)) => (st.t, Disturbance::Trip { line: l.clone() }),
                _ => (st.t, Disturbance::None),
            },
        };
        SimOptions {
            t_end: spec.sim.t,
            t_step,
            disturbance,
            dt_out: DEFAULT_DT_OUT,
            tol: DEFAULT_TOL,
            limits: Limits::default(),
        }
    }
}

/// One device at one output time, pu of its own rating.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct DeviceSample {
    pub p: f64,
    pub q: f64,
    /// `|v_c|`, pu.
    pub v: f64,
    /// Controller frequency, rad/s.
    pub w: f64,
}

/// One output time of a network run: every device's sample.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DeviceSamples {
    /// s.
    pub t: f64,
    /// In device order.
    pub devices: Vec<DeviceSample>,
}

impl Simulated for NetworkSystem {
    type Sample = DeviceSamples;

    fn sample_time(s: &DeviceSamples) -> f64 {
        s.t
    }

    fn sample_p(s: &DeviceSamples, k: usize) -> f64 {
        s.devices[k].p
    }

    /// Devices first, then machines (the order of
    /// [`crate::model::SmallSignalSystem::device_names`]).
    fn steady_p(op: &NetworkOperatingPoint, k: usize) -> f64 {
        match op.devices.get(k) {
            Some(d) => d.terminal.p,
            None => op.machines.get(k - op.devices.len()).map_or(f64::NAN, |m| m.p),
        }
    }

    fn equilibrium_near(&self, guess: &[f64]) -> Result<(Vec<f64>, NetworkOperatingPoint), ModelError> {
        let x = find_network_equilibrium(self, guess)?;
        let (res, _) = network_residual(self, &x);
        let op = describe(self, &x, 0.0, res);
        Ok((x, op))
    }

    fn eigenvalues_at(&self, x: &[f64]) -> Result<Vec<Complex64>, AnalysisError> {
        network_eigenvalues_at(self, x)
    }

    fn sample(&self, t: f64, x: &[f64]) -> DeviceSamples {
        let (states, v) = self.device_states(x);
        let devices = self
            .devices
            .iter()
            .zip(&states)
            .map(|(d, xd)| {
                let (p, q, w) = d.sys.power_and_frequency(xd);
                let b = &d.sys.params.base;
                DeviceSample { p: p / b.sbase, q: q / b.sbase, v: v[d.bus][0].hypot(v[d.bus][1]) / b.vdq, w }
            })
            .chain(self.machines.iter().map(|mc| machine_sample(self, mc, x, &v)))
            .collect();
        DeviceSamples { t, devices }
    }

    fn angles(&self, x: &[f64]) -> Vec<f64> {
        self.devices.iter().map(|d| x[d.offset + d.sys.layout.delta]).collect()
    }

    fn beyond_limits(&self, x: &[f64], delta0: &[f64], lim: &Limits) -> Option<(Option<String>, DivergenceReason)> {
        if !x.iter().all(|v| v.is_finite()) {
            return Some((None, DivergenceReason::NonFinite));
        }
        let (states, v) = self.device_states(x);
        for (k, (d, xd)) in self.devices.iter().zip(&states).enumerate() {
            let l = &d.sys.layout;
            let b = &d.sys.params.base;
            let vm = v[d.bus][0].hypot(v[d.bus][1]) / b.vdq;
            let il = xd[l.il].hypot(xd[l.il + 1]) / b.idq;
            let igm = xd[d.n].hypot(xd[d.n + 1]) / b.idq;
            let (_, _, w) = d.sys.power_and_frequency(xd);
            let dw = w - b.w0;
            let ddelta = xd[l.delta] - delta0[k];
            let reason = if vm > lim.v_max_pu {
                Some(DivergenceReason::Overvoltage { v_pu: vm })
            } else if il > lim.i_max_pu || igm > lim.i_max_pu {
                Some(DivergenceReason::Overcurrent { i_pu: il.max(igm), line: igm >= il })
            } else if dw.abs() > lim.dw_max {
                Some(DivergenceReason::FrequencyExcursion { dw })
            } else if ddelta.abs() > lim.slip_max {
                Some(DivergenceReason::PoleSlip { ddelta })
            } else {
                None
            };
            if let Some(r) = reason {
                return Some((Some(d.name.clone()), r));
            }
        }
        // A machine: its bus voltage and its frequency (its current is
        // the machine's own, a generator's may be large by design).
        for mc in &self.machines {
            let s = machine_sample(self, mc, x, &v);
            let dw = s.w - self.base.w0;
            let reason = if s.v > lim.v_max_pu {
                Some(DivergenceReason::Overvoltage { v_pu: s.v })
            } else if dw.abs() > lim.dw_max {
                Some(DivergenceReason::FrequencyExcursion { dw })
            } else {
                None
            };
            if let Some(r) = reason {
                return Some((Some(mc.name.clone()), r));
            }
        }
        None
    }

    fn switch_state(&self, y: &mut [f64]) {
        for l in self.lines.iter().filter(|l| !l.active) {
            y[l.offset] = 0.0;
            y[l.offset + 1] = 0.0;
        }
    }
}

/// A SimplusGT machine's sample: the power it sends into its bus
/// (generator convention) and its bus voltage, pu of the system base; its
/// frame's frequency, rad/s. `v` are the bus voltages (grid frame, V).
fn machine_sample(sys: &NetworkSystem, mc: &NetMachine, x: &[f64], v: &[[f64; 2]]) -> DeviceSample {
    let xm = &x[mc.offset..mc.offset + mc.n];
    let vb = v[mc.bus];
    let vdq = sys.base.vdq;
    let (vd, vq) = (vb[0] / vdq, vb[1] / vdq);
    let [id, iq] = mc.m.current(xm);
    DeviceSample { p: -(vd * id + vq * iq), q: -(vq * id - vd * iq), v: vd.hypot(vq), w: mc.m.frequency(xm) }
}

/// The system after the disturbance: the same states, references frozen
/// (but for an `op` step, which re-dispatches its device).
pub fn post_disturbance_network(
    spec: &NetworkSpec,
    pre: &NetworkSystem,
    d: &Disturbance,
) -> Result<NetworkSystem, SimError> {
    let mut post = pre.clone();
    match d {
        Disturbance::None => {}
        Disturbance::PowerStep { .. } | Disturbance::ReactiveStep { .. } | Disturbance::VoltageStep { .. } => {
            return Err(SimError::NotApplicable { disturbance: d.kind(), system: "a network" });
        }
        Disturbance::Trip { line } => {
            // A line the file does not have is "no such line"; one it has
            // but that is out of service (not in the system) is "not in service".
            let known = spec.lines.iter().any(|l| &l.name == line);
            let l = post.lines.iter_mut().find(|l| &l.name == line).ok_or_else(|| {
                let problem = if known {
                    NetworkProblem::LineNotInService { line: line.clone() }
                } else {
                    NetworkProblem::UnknownLine { line: line.clone() }
                };
                SimError::Model(ModelError::network("step.trip", problem))
            })?;
            l.active = false;
        }
        Disturbance::Param { path, to } => {
            let new_spec = spec.with_param(path, *to).map_err(SimError::Model)?;
            let np = NetworkParams::from_spec(&new_spec)?;
            let same = np.devices.len() == pre.devices.len()
                && np.lines.len() == pre.lines.len()
                && np.buses.len() == pre.buses.len();
            if !same {
                return Err(SimError::Model(ModelError::network("step.param", NetworkProblem::StepChangesParts)));
            }
            post.v_grid = np.v_grid;
            for (k, dev) in post.devices.iter_mut().enumerate() {
                let p = np.devices[k].params.clone();
                if DeviceLayout::new(&p) != dev.sys.layout {
                    return Err(SimError::Model(ModelError::network(
                        "step.param",
                        NetworkProblem::StepChangesStates { device: dev.name.clone() },
                    )));
                }
                dev.sys.params = p;
            }
            for (l, p) in post.lines.iter_mut().zip(&np.lines) {
                l.line = p.line;
            }
            for (b, p) in post.buses.iter_mut().zip(&np.buses) {
                b.c = p.c;
                b.g = p.g;
            }
            // A set-point step re-dispatches its device: its references
            // become those of the power flow with the new request.
            if let Some(name) = path.strip_prefix("devices.").and_then(|r| r.split_once(".op.")).map(|(n, _)| n) {
                let (sys1, _, _) = solve_network(&np)?;
                let k = post.device_index(name).expect("the path names a live device");
                post.devices[k].sys.setpoints = sys1.devices[k].sys.setpoints;
            }
        }
    }
    Ok(post)
}

/// A network's run starts from its scenario; the disturbances it takes are
/// a step of any parameter path and a line trip.
impl SimInput for NetworkSpec {
    type System = NetworkSystem;

    fn start(&self, d: &Disturbance) -> Result<Start<NetworkSystem>, SimError> {
        let np = NetworkParams::from_spec(self)?;
        let (pre, x0, before) = solve_network(&np)?;
        let post = post_disturbance_network(self, &pre, d)?;
        Ok(Start { pre, x0, before, post })
    }
}

/// A new equilibrium of a network system near `guess` (references frozen),
/// by damped Newton on the evolving states.
pub fn find_network_equilibrium(sys: &NetworkSystem, guess: &[f64]) -> Result<Vec<f64>, ModelError> {
    let act = sys.active_states();
    let mut start = guess.to_vec();
    for l in sys.lines.iter().filter(|l| !l.active) {
        start[l.offset] = 0.0;
        start[l.offset + 1] = 0.0;
    }
    let x = damped_newton(sys, &sys.scales, sys.base.w0, &act, &start)?;
    let mut f = vec![0.0; sys.n];
    sys.rhs(&x, &mut f);
    let r = act.iter().map(|&i| (f[i] / (sys.scales[i] * sys.base.w0)).abs()).fold(0.0, f64::max);
    if !(r <= RESIDUAL_TOL) {
        let why = if sys.has_grid() {
            "the disturbed network may have no steady state"
        } else {
            "with no infinite bus, a change of the power balance leaves the frequency off f0: no steady state in the frame at f0"
        };
        return Err(ModelError::NoEquilibrium {
            reason: format!("Newton's method stalled with scaled residual {r:.2e} ({why})"),
        });
    }
    Ok(x)
}

/// Eigenvalues of `sys` linearised at `x`, over the evolving states (1/s).
pub fn network_eigenvalues_at(sys: &NetworkSystem, x: &[f64]) -> Result<Vec<Complex64>, AnalysisError> {
    let act = sys.active_states();
    let a = scale_to_pu(&jacobian(sys, x), &sys.scales);
    let ar = DMatrix::from_fn(act.len(), act.len(), |i, j| a[(act[i], act[j])]);
    let mut eigs = crate::analysis::eigen::eigenvalues(&ar)?;
    // Without an infinite bus the common rotation is the reference mode,
    // not counted against stability: found as the linearisation's own
    // reading finds it, over the evolving states.
    if let Some(r) = sys.rotation(x) {
        let r_pu: Vec<f64> = act.iter().map(|&i| r[i] / sys.scales[i]).collect();
        if let Some(k) = reference_index_of(&ar, &r_pu, &eigs) {
            eigs.remove(k);
        }
    }
    Ok(eigs)
}
