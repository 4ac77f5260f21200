//! The network power flow (MODEL.md sections 12-13): the static network at
//! `f0` (lines `R + j w0 L` with the off-nominal ratio `T` at the from end,
//! shunts `G + j w0 C`), the grid bus or the slack machine (`op {V,
//! theta}`) as slack, devices and machines with `op {P, Q}` as PQ buses and
//! `{P, V}` as PV buses (power from the device into the network, pu of the
//! device's own rating; a machine's on the system base), floating buses
//! injecting nothing. Newton's method in rectangular coordinates from
//! a flat start, with the exact Jacobian and a halving line search; used
//! only to seed the device initialisations.

use super::machine::MachineOp;
use super::resolve::{BusKind, NetworkParams};
use crate::model::error::ModelError;
use crate::model::scenario::OpSpec;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// Mismatch (pu of the system base) Newton stops at.
const STOP: f64 = 1e-14;
/// Largest mismatch accepted, pu of the system base.
pub const MISMATCH_TOL: f64 = 1e-12;
/// Newton iterations before giving up.
const MAX_ITER: usize = 50;

/// A solved power flow, pu of the system base.
#[derive(Clone, Debug, PartialEq)]
pub struct PowerFlow {
    /// Bus voltages (grid frame, pu of the rated dq voltage), bus order of
    /// [`NetworkParams::buses`].
    pub v: Vec<Complex64>,
    /// Current each bus sends into the network (lines and its shunt), pu.
    pub i_inj: Vec<Complex64>,
    /// Largest power mismatch, pu.
    pub mismatch: f64,
    /// Newton iterations used.
    pub iterations: usize,
}

/// The bus admittance matrix in pu of the system base.
pub fn ybus(np: &NetworkParams) -> DMatrix<Complex64> {
    let nb = np.buses.len();
    let zb = np.base.zbase;
    let w0 = np.base.w0;
    let mut y = DMatrix::from_element(nb, nb, Complex64::new(0.0, 0.0));
    for l in &np.lines {
        let yl = Complex64::new(1.0, 0.0) / (Complex64::new(l.line.rg, w0 * l.line.lg) / zb);
        // Ratio T at the from end: Y_ff += y / T^2, Y_ft = Y_tf = -y / T
        // (T = 1: the plain line, bit for bit).
        let (yff, yft) = if l.t == 1.0 { (yl, yl) } else { (yl / (l.t * l.t), yl / l.t) };
        y[(l.from, l.from)] += yff;
        y[(l.to, l.to)] += yl;
        y[(l.from, l.to)] -= yft;
        y[(l.to, l.from)] -= yft;
    }
    for (k, b) in np.buses.iter().enumerate() {
        y[(k, k)] += Complex64::new(b.g, w0 * b.c) * zb;
    }
    y
}

/// What each non-grid bus asks for.
#[derive(Clone, Copy, Debug)]
enum Spec {
    /// Injected `P + jQ`, pu.
    Pq(Complex64),
    /// Injected `P` and `|v|`, pu.
    Pv(f64, f64),
}

/// Solves the power flow; errors name the devices whose requests cannot
/// be met.
pub fn power_flow(np: &NetworkParams) -> Result<PowerFlow, ModelError> {
    let nb = np.buses.len();
    let y = ybus(np);
    let sbase = np.base.sbase;
    // The fixed bus: the infinite bus at angle 0, or the slack machine's.
    let slack_bus = np.slack.map(|m| np.machines[m].bus);
    let fixed = |k: usize| np.buses[k].kind == BusKind::Grid || Some(k) == slack_bus;
    let unknown: Vec<usize> = (0..nb).filter(|&k| !fixed(k)).collect();
    let specs: Vec<Spec> = unknown
        .iter()
        .map(|&k| match (np.buses[k].kind, np.buses[k].machine) {
            (BusKind::Device(d), _) => {
                let s = np.devices[d].params.base.sbase / sbase;
                match np.op(d) {
                    OpSpec::PQ { p, q } => Spec::Pq(Complex64::new(p * s, q * s)),
                    OpSpec::PV { p, v } => Spec::Pv(p * s, v),
                }
            }
            (_, Some(m)) => match np.machines[m].op {
                MachineOp::PQ { p, q } => Spec::Pq(Complex64::new(p, q)),
                MachineOp::PV { p, v } => Spec::Pv(p, v),
                MachineOp::Slack { .. } => unreachable!("the slack's bus is fixed"),
            },
            _ => Spec::Pq(Complex64::new(0.0, 0.0)),
        })
        .collect();
    let v_fixed = match np.slack.map(|m| np.machines[m].op) {
        Some(MachineOp::Slack { v, theta }) => Complex64::from_polar(v, theta.to_radians()),
        _ => Complex64::new(np.v_grid / np.base.vdq, 0.0),
    };
    // A flat start at the fixed voltage.
    let mut v = vec![v_fixed; nb];
    let m = unknown.len();
    // Writes the mismatch `f` and the injected currents `i` at `v` into
    // buffers the Newton loop reuses (no allocation per trial step).
    let residual = |v: &[Complex64], f: &mut [f64], i: &mut [Complex64]| {
        for (r, ir) in i.iter_mut().enumerate() {
            *ir = (0..nb).map(|c| y[(r, c)] * v[c]).sum();
        }
        for (u, &k) in unknown.iter().enumerate() {
            let s = v[k] * i[k].conj();
            match specs[u] {
                Spec::Pq(want) => {
                    f[2 * u] = s.re - want.re;
                    f[2 * u + 1] = s.im - want.im;
                }
                Spec::Pv(p, vm) => {
                    f[2 * u] = s.re - p;
                    f[2 * u + 1] = v[k].norm_sqr() - vm * vm;
                }
            }
        }
    };
    let norm = |f: &[f64]| f.iter().fold(0.0f64, |a, b| if b.is_nan() { f64::NAN } else { a.max(b.abs()) });
    let (mut f, mut i) = (vec![0.0; 2 * m], vec![Complex64::new(0.0, 0.0); nb]);
    residual(&v, &mut f, &mut i);
    let mut r = norm(&f);
    let (mut vt, mut ft, mut it) = (v.clone(), f.clone(), i.clone());
    let mut iterations = 0;
    let devices_at = |k: usize| match (np.buses[k].kind, np.buses[k].machine) {
        (BusKind::Device(d), _) => Some(np.devices[d].name.clone()),
        (_, Some(m)) => Some(np.machines[m].name.clone()),
        _ => None,
    };
    let all_devices = || {
        let inverters = np.devices.iter().filter(|d| d.params.op.p() != 0.0).map(|d| d.name.clone());
        inverters.chain(np.machines.iter().filter(|m| !m.op.is_slack()).map(|m| m.name.clone())).collect()
    };
    while m > 0 && !(r <= STOP) && iterations < MAX_ITER {
        iterations += 1;
        let mut jac = DMatrix::zeros(2 * m, 2 * m);
        for (u, &k) in unknown.iter().enumerate() {
            for (w, &j) in unknown.iter().enumerate() {
                let ykj = y[(k, j)];
                if ykj == Complex64::new(0.0, 0.0) && k != j {
                    continue;
                }
                let mut ds_de = v[k] * ykj.conj();
                let mut ds_df = -Complex64::i() * v[k] * ykj.conj();
                if k == j {
                    ds_de += i[k].conj();
                    ds_df += Complex64::i() * i[k].conj();
                }
                jac[(2 * u, 2 * w)] = ds_de.re;
                jac[(2 * u, 2 * w + 1)] = ds_df.re;
                match specs[u] {
                    Spec::Pq(_) => {
                        jac[(2 * u + 1, 2 * w)] = ds_de.im;
                        jac[(2 * u + 1, 2 * w + 1)] = ds_df.im;
                    }
                    Spec::Pv(..) => {
                        if k == j {
                            jac[(2 * u + 1, 2 * w)] = 2.0 * v[k].re;
                            jac[(2 * u + 1, 2 * w + 1)] = 2.0 * v[k].im;
                        }
                    }
                }
            }
        }
        let rhs = DVector::from_iterator(2 * m, f.iter().map(|x| -x));
        let step = jac.lu().solve(&rhs).filter(|s| s.iter().all(|x| x.is_finite()));
        let Some(step) = step else {
            return Err(ModelError::PowerFlow {
                devices: all_devices(),
                reason: "the power-flow Jacobian is singular (the requested injections sit at or beyond the transfer limit of the network)".into(),
            });
        };
        let mut lambda = 1.0;
        let mut improved = false;
        for _ in 0..30 {
            vt.copy_from_slice(&v);
            for (u, &k) in unknown.iter().enumerate() {
                vt[k] += Complex64::new(step[2 * u], step[2 * u + 1]) * lambda;
            }
            residual(&vt, &mut ft, &mut it);
            let rt = norm(&ft);
            if rt < r {
                std::mem::swap(&mut v, &mut vt);
                std::mem::swap(&mut f, &mut ft);
                std::mem::swap(&mut i, &mut it);
                r = rt;
                improved = true;
                break;
            }
            lambda *= 0.5;
        }
        if !improved {
            break;
        }
    }
    if !(r <= MISMATCH_TOL) {
        // Name the devices at the buses whose balance failed worst.
        let mut worst: Vec<(f64, usize)> =
            unknown.iter().enumerate().map(|(u, &k)| (f[2 * u].abs().max(f[2 * u + 1].abs()), k)).collect();
        worst.sort_by(|a, b| b.0.total_cmp(&a.0));
        let mut named: Vec<String> =
            worst.iter().filter(|(e, _)| *e > 1e-6).filter_map(|(_, k)| devices_at(*k)).collect();
        if named.is_empty() {
            named = all_devices();
        }
        let at = worst.first().map(|(e, k)| format!("; largest mismatch {e:.3} pu at bus {}", np.buses[*k].name));
        return Err(ModelError::PowerFlow {
            devices: named,
            reason: format!(
                "Newton's method from a flat start did not converge in {iterations} iterations: the requested injections are beyond what the network can transfer{}",
                at.unwrap_or_default()
            ),
        });
    }
    Ok(PowerFlow { v, i_inj: i, mismatch: r, iterations })
}
