//! The network's operating point: the power flow, then each device's
//! states from its own PCC voltage and current ([`Device::init`]), each
//! machine's from its bus voltage and the current it draws
//! ([`Machine::init`]: all its bus sends into the network and its shunt),
//! floating bus voltages and line currents from the solution, and the check
//! that the whole `f(x0)` is zero.

use super::powerflow::{power_flow, PowerFlow};
use super::resolve::NetworkParams;
use super::system::{NetBus, NetworkSystem};
use crate::model::apparatus::Machine;
use crate::model::device::Device;
use crate::model::error::ModelError;
use crate::model::operating_point::{device_terminal, Terminal, RESIDUAL_TOL};
use crate::model::Dynamics;
use num_complex::Complex64;
use serde::Serialize;

/// A device's steady state in the network.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DeviceOperatingPoint {
    pub name: String,
    pub bus: String,
    /// Its terminal reading, pu of its own rating (`i_out`: the current it
    /// sends into the network).
    #[serde(flatten)]
    pub terminal: Terminal,
}

/// A machine's steady state, pu of the system base.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MachineOperatingPoint {
    pub name: String,
    pub bus: String,
    /// Active and reactive power from the machine into its bus (generator
    /// convention), pu.
    pub p: f64,
    pub q: f64,
    /// Its bus voltage magnitude, pu.
    pub v: f64,
    /// Its frame's frequency, rad/s.
    pub w: f64,
}

/// A bus's steady state.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BusOperatingPoint {
    pub name: String,
    /// pu.
    pub v: f64,
    /// rad, against the infinite bus.
    pub angle: f64,
}

/// A line's steady state. With an off-nominal ratio `T` at the from end
/// (MODEL.md section 13) the from bus sends `i/T` into an ideal
/// transformer whose far side is at `v_from/T`, so the power into the line
/// there is `v_from conj(i/T)`; the to bus sends `-i`. What goes in at
/// both ends is what the series branch consumes, `(R + jX) |i|^2`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LineOperatingPoint {
    pub name: String,
    /// Its end buses' names.
    pub from: String,
    pub to: String,
    /// Active and reactive power into the line at its `from` end, pu of the
    /// system base.
    pub p_from: f64,
    pub q_from: f64,
    /// Active and reactive power into the line at its `to` end, pu of the
    /// system base (negative where the line delivers power to that bus).
    pub p_to: f64,
    pub q_to: f64,
    /// Magnitude of the series branch's current `i` (the current leaving
    /// the to bus; the from bus sends `|i|/T`), pu of the system base.
    pub i: f64,
    /// What the series branch consumes, `R |i|^2` and `X |i|^2` (the
    /// ratio's ideal transformer takes nothing), pu of the system base:
    /// `p_from + p_to` and `q_from + q_to`.
    pub p_loss: f64,
    pub q_loss: f64,
}

/// The solved network.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct NetworkOperatingPoint {
    pub devices: Vec<DeviceOperatingPoint>,
    /// The SimplusGT apparatus (written only when there are any).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub machines: Vec<MachineOperatingPoint>,
    pub buses: Vec<BusOperatingPoint>,
    pub lines: Vec<LineOperatingPoint>,
    /// Largest power-flow mismatch, pu.
    pub mismatch: f64,
    /// Largest scaled residual `|f_i(x0)| / (scale_i w0)`.
    pub residual: f64,
}

/// Builds the network's closed loop at its operating point: power flow,
/// device initialisations, and the check `max |f(x0)|` of the whole chain.
pub fn solve_network(np: &NetworkParams) -> Result<(NetworkSystem, Vec<f64>, NetworkOperatingPoint), ModelError> {
    let (sys, x, solved) = solve_network_state(np)?;
    let op = describe(&sys, &x, solved.mismatch, solved.residual);
    Ok((sys, x, op))
}

/// How well a network's operating point holds: the power-flow mismatch
/// (pu) and `max |f(x0)|` scaled as [`RESIDUAL_TOL`] is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solved {
    pub mismatch: f64,
    pub residual: f64,
}

/// [`solve_network`] without the operating point's description (names,
/// powers, angles): the system and its equilibrium, checked the same way.
/// What a map cell needs.
pub fn solve_network_state(np: &NetworkParams) -> Result<(NetworkSystem, Vec<f64>, Solved), ModelError> {
    let pf = power_flow(np)?;
    let (sys, x) = build(np, &pf);
    let (residual, worst) = network_residual(&sys, &x);
    if !(residual <= RESIDUAL_TOL) {
        return Err(ModelError::Residual { max_scaled: residual, state: sys.names()[worst].clone() });
    }
    Ok((sys, x, Solved { mismatch: pf.mismatch, residual }))
}

/// The system and its equilibrium state from a solved power flow.
fn build(np: &NetworkParams, pf: &PowerFlow) -> (NetworkSystem, Vec<f64>) {
    let b = &np.base;
    let (vdq, idq) = (b.vdq, b.idq);
    let mut devices = vec![];
    let mut dev_x = vec![];
    for d in &np.devices {
        let vc = pf.v[d.bus] * vdq;
        let ig = pf.i_inj[d.bus] * idq;
        let (sys, x) = Device::init(&d.params, vc, ig);
        devices.push(sys);
        dev_x.push(x);
    }
    let mut machines = vec![];
    let mut machine_x = vec![];
    for m in &np.machines {
        // Load convention: the machine draws what its bus does not send.
        let (mc, xm) = Machine::init(&m.params, b.w0, pf.v[m.bus], -pf.i_inj[m.bus]);
        machines.push((m.name.clone(), m.bus, mc));
        machine_x.push(xm);
    }
    let buses: Vec<NetBus> = np
        .buses
        .iter()
        .map(|x| NetBus { name: x.name.clone(), kind: x.kind, c: x.c, g: x.g, offset: None, machine: x.machine })
        .collect();
    let lines = np.lines.iter().map(|l| (l.name.clone(), l.from, l.to, l.line, l.t)).collect();
    let sys = NetworkSystem::assemble(
        *b,
        np.v_grid,
        devices,
        np.devices.iter().map(|d| d.name.clone()).collect(),
        machines,
        buses,
        lines,
        np.devices.iter().map(|d| d.bus).collect(),
    );
    let mut x = vec![0.0; sys.n];
    for (d, xd) in sys.devices.iter().zip(&dev_x) {
        x[d.offset..d.offset + d.n].copy_from_slice(xd);
    }
    for (m, xm) in sys.machines.iter().zip(&machine_x) {
        x[m.offset..m.offset + m.n].copy_from_slice(xm);
    }
    for (k, bus) in sys.buses.iter().enumerate() {
        if let Some(o) = bus.offset {
            let v = pf.v[k] * vdq;
            x[o] = v.re;
            x[o + 1] = v.im;
        }
    }
    for l in &sys.lines {
        let z = Complex64::new(l.line.rg, b.w0 * l.line.lg);
        let v_from = if l.t == 1.0 { pf.v[l.from] } else { pf.v[l.from] / l.t };
        let i = (v_from - pf.v[l.to]) * vdq / z;
        x[l.offset] = i.re;
        x[l.offset + 1] = i.im;
    }
    (sys, x)
}

/// `max_i |f_i(x)| / (scale_i w0)` and the state where it occurs.
pub fn network_residual(sys: &NetworkSystem, x: &[f64]) -> (f64, usize) {
    let mut dx = vec![0.0; sys.n];
    sys.rhs(x, &mut dx);
    let w0 = sys.base.w0;
    let mut worst: (f64, usize) = (0.0, 0);
    for (i, (d, s)) in dx.iter().zip(&sys.scales).enumerate() {
        let r = d.abs() / (s * w0);
        if !worst.0.is_nan() && !(r <= worst.0) {
            worst = (r, i);
        }
    }
    worst
}

/// The physical reading of a network state `x`.
pub fn describe(sys: &NetworkSystem, x: &[f64], mismatch: f64, residual: f64) -> NetworkOperatingPoint {
    let b = &sys.base;
    let (states, v) = sys.device_states(x);
    let devices = sys
        .devices
        .iter()
        .zip(&states)
        .map(|(d, xd)| DeviceOperatingPoint {
            name: d.name.clone(),
            bus: sys.buses[d.bus].name.clone(),
            terminal: device_terminal(&d.sys, xd),
        })
        .collect();
    let buses = sys
        .buses
        .iter()
        .zip(&v)
        .map(|(bus, v)| {
            let z = Complex64::new(v[0], v[1]) / b.vdq;
            BusOperatingPoint { name: bus.name.clone(), v: z.norm(), angle: z.arg() }
        })
        .collect();
    let lines = sys
        .lines
        .iter()
        .map(|l| {
            let i = Complex64::new(x[l.offset], x[l.offset + 1]) / b.idq;
            let vf = Complex64::new(v[l.from][0], v[l.from][1]) / b.vdq;
            let vt = Complex64::new(v[l.to][0], v[l.to][1]) / b.vdq;
            // The from bus sends i/T through the ratio (T real), the to bus -i.
            let s_from = vf * (i / l.t).conj();
            let s_to = vt * (-i).conj();
            let loss = Complex64::new(l.line.rg, b.w0 * l.line.lg) / b.zbase * i.norm_sqr();
            LineOperatingPoint {
                name: l.name.clone(),
                from: sys.buses[l.from].name.clone(),
                to: sys.buses[l.to].name.clone(),
                p_from: s_from.re,
                q_from: s_from.im,
                p_to: s_to.re,
                q_to: s_to.im,
                i: i.norm(),
                p_loss: loss.re,
                q_loss: loss.im,
            }
        })
        .collect();
    let machines = sys
        .machines
        .iter()
        .map(|m| {
            let xm = &x[m.offset..m.offset + m.n];
            let vb = Complex64::new(v[m.bus][0], v[m.bus][1]) / b.vdq;
            let drawn = m.m.current(xm);
            // Generator convention: the power it sends is minus what it draws.
            let s = -(vb * Complex64::new(drawn[0], drawn[1]).conj());
            MachineOperatingPoint {
                name: m.name.clone(),
                bus: sys.buses[m.bus].name.clone(),
                p: s.re,
                q: s.im,
                v: vb.norm(),
                w: m.m.frequency(xm),
            }
        })
        .collect();
    NetworkOperatingPoint { devices, machines, buses, lines, mismatch, residual }
}
