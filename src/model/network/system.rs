//! The network state equation: every device's own equation
//! ([`Device::rhs`], fed the current it sends into the network),
//! Kirchhoff's current law at floating buses and the RL line equation
//! ([`branch_rhs`]) of every line. One `f` for the whole network;
//! linearisation, admittance and time domain all evaluate it.
//!
//! State order: each device's states (its own layout), then the
//! floating-bus voltages `v_D, v_Q` (V, grid frame), then the line
//! currents `i_D, i_Q` (A, grid frame, from -> to). With one device and
//! one line this is exactly the single-device model.

use super::resolve::BusKind;
use crate::model::device::Device;
use crate::model::params::Base;
use crate::model::plant::{branch_rhs, GridLine};
use crate::model::scalar::Scalar;
use crate::model::Dynamics;

/// A device placed in the network.
#[derive(Clone, Debug, PartialEq)]
pub struct NetDevice {
    pub name: String,
    /// Bus index.
    pub bus: usize,
    /// First state.
    pub offset: usize,
    /// Number of its states (its own layout's).
    pub n: usize,
    /// The device: parameters on its own base, part set, frozen setpoints.
    pub sys: Device,
}

/// A bus of the network.
#[derive(Clone, Debug, PartialEq)]
pub struct NetBus {
    pub name: String,
    pub kind: BusKind,
    /// Shunt capacitance, F.
    pub c: f64,
    /// Shunt conductance, S.
    pub g: f64,
    /// First of its two voltage states (floating buses).
    pub offset: Option<usize>,
}

/// A line of the network.
#[derive(Clone, Debug, PartialEq)]
pub struct NetLine {
    pub name: String,
    pub from: usize,
    pub to: usize,
    pub line: GridLine,
    /// First of its two current states.
    pub offset: usize,
    /// `false` after a trip: it carries nothing and its states are frozen
    /// (at zero: a trip sets them there).
    pub active: bool,
}

/// Who a state belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Owner {
    /// Device `k`.
    Device(usize),
    /// A line or a floating bus.
    Network,
}

/// The whole network's closed loop.
#[derive(Clone, Debug, PartialEq)]
pub struct NetworkSystem {
    /// System base.
    pub base: Base,
    /// Infinite-bus voltage, dq V.
    pub v_grid: f64,
    pub devices: Vec<NetDevice>,
    pub buses: Vec<NetBus>,
    pub lines: Vec<NetLine>,
    /// Number of states.
    pub n: usize,
    /// State names (`inv1.i_ld`, `B0.v_D`, `L1.i_D`).
    pub names: Vec<String>,
    /// Owner of each state.
    pub owners: Vec<Owner>,
    /// Typical magnitude of each state (A, V, rad/s, rad, W).
    pub scales: Vec<f64>,
}

impl NetworkSystem {
    /// Assembles the system from placed parts, numbering the states.
    pub fn assemble(
        base: Base,
        v_grid: f64,
        devices: Vec<Device>,
        names: Vec<String>,
        buses: Vec<NetBus>,
        lines: Vec<(String, usize, usize, GridLine)>,
        device_bus: Vec<usize>,
    ) -> NetworkSystem {
        let mut n = 0;
        let mut state_names = vec![];
        let mut owners = vec![];
        let mut scales = vec![];
        let mut devs = vec![];
        for (k, (sys, name)) in devices.into_iter().zip(names).enumerate() {
            let nd = sys.layout.n;
            for (state, scale) in sys.layout.names.iter().zip(sys.scales()) {
                state_names.push(format!("{name}.{state}"));
                owners.push(Owner::Device(k));
                scales.push(scale);
            }
            devs.push(NetDevice { name, bus: device_bus[k], offset: n, n: nd, sys });
            n += nd;
        }
        let mut buses = buses;
        for b in buses.iter_mut().filter(|b| b.kind == BusKind::Floating) {
            b.offset = Some(n);
            for a in ["v_D", "v_Q"] {
                state_names.push(format!("{}.{a}", b.name));
                owners.push(Owner::Network);
                scales.push(base.vdq);
            }
            n += 2;
        }
        let mut net_lines = vec![];
        for (name, from, to, line) in lines {
            for a in ["i_D", "i_Q"] {
                state_names.push(format!("{name}.{a}"));
                owners.push(Owner::Network);
                scales.push(base.idq);
            }
            net_lines.push(NetLine { name, from, to, line, offset: n, active: true });
            n += 2;
        }
        NetworkSystem { base, v_grid, devices: devs, buses, lines: net_lines, n, names: state_names, owners, scales }
    }

    /// Bus voltages (grid frame, V) at state `x`.
    pub fn bus_voltages<T: Scalar>(&self, x: &[T]) -> Vec<[T; 2]> {
        self.buses
            .iter()
            .map(|b| match b.kind {
                BusKind::Grid => [T::cst(self.v_grid), T::cst(0.0)],
                BusKind::Floating => {
                    let o = b.offset.expect("floating buses have states");
                    [x[o], x[o + 1]]
                }
                BusKind::Device(k) => {
                    let d = &self.devices[k];
                    d.sys.pcc_voltage_grid(&x[d.offset..d.offset + d.n])
                }
            })
            .collect()
    }

    /// The current each bus sends into the network (lines leaving minus
    /// entering, plus its shunt `G v`), grid frame, A; `None` for a bus
    /// with nothing attached.
    pub fn injections<T: Scalar>(&self, x: &[T], v: &[[T; 2]]) -> Vec<Option<[T; 2]>> {
        let mut inj: Vec<Option<[T; 2]>> = vec![None; self.buses.len()];
        let add = |slot: &mut Option<[T; 2]>, i: [T; 2]| {
            *slot = Some(match *slot {
                None => i,
                Some(p) => [p[0] + i[0], p[1] + i[1]],
            });
        };
        for l in self.lines.iter().filter(|l| l.active) {
            let i = [x[l.offset], x[l.offset + 1]];
            add(&mut inj[l.from], i);
            add(&mut inj[l.to], [-i[0], -i[1]]);
        }
        for (k, b) in self.buses.iter().enumerate() {
            if b.g != 0.0 {
                add(&mut inj[k], [v[k][0] * b.g, v[k][1] * b.g]);
            }
        }
        inj
    }

    /// Every device's states with the current it sends into the network
    /// appended (what [`Device::power_and_frequency`] reads), from one
    /// pass over the buses and lines; also the bus voltages (grid frame, V).
    pub fn device_states(&self, x: &[f64]) -> (Vec<Vec<f64>>, Vec<[f64; 2]>) {
        let v = self.bus_voltages(x);
        let inj = self.injections(x, &v);
        let states = self
            .devices
            .iter()
            .map(|d| {
                let mut xd = x[d.offset..d.offset + d.n].to_vec();
                xd.extend_from_slice(&inj[d.bus].unwrap_or([0.0, 0.0]));
                xd
            })
            .collect();
        (states, v)
    }

    /// Index of a device by name.
    pub fn device_index(&self, name: &str) -> Option<usize> {
        self.devices.iter().position(|d| d.name == name)
    }

    /// Index of a bus by name.
    pub fn bus_index(&self, name: &str) -> Option<usize> {
        self.buses.iter().position(|b| b.name == name)
    }

    /// The states that evolve (a tripped line's do not), in order.
    pub fn active_states(&self) -> Vec<usize> {
        let frozen: Vec<usize> =
            self.lines.iter().filter(|l| !l.active).flat_map(|l| [l.offset, l.offset + 1]).collect();
        (0..self.n).filter(|i| !frozen.contains(i)).collect()
    }
}

impl Dynamics for NetworkSystem {
    fn dim(&self) -> usize {
        self.n
    }

    fn rhs<T: Scalar>(&self, x: &[T], dx: &mut [T]) {
        self.rhs_with(x, dx, None);
    }
}

impl NetworkSystem {
    /// `f(x)` with, optionally, the voltage of one bus imposed from outside
    /// (`(bus, v)`, grid frame V): the rest of the system seen from that
    /// bus, whose port input is that voltage. The bus's own states (its
    /// device's or its shunt C's) are then computed but meaningless.
    pub fn rhs_with<T: Scalar>(&self, x: &[T], dx: &mut [T], imposed: Option<(usize, [T; 2])>) {
        let w0 = self.base.w0;
        let mut v = self.bus_voltages(x);
        if let Some((b, vb)) = imposed {
            v[b] = vb;
        }
        let inj = self.injections(x, &v);
        let zero = [T::cst(0.0), T::cst(0.0)];
        for d in &self.devices {
            let ig = inj[d.bus].unwrap_or(zero);
            d.sys.rhs(&x[d.offset..d.offset + d.n], ig, &mut dx[d.offset..d.offset + d.n]);
        }
        for (k, b) in self.buses.iter().enumerate() {
            if let Some(o) = b.offset {
                // C dv/dt = -i_out - G v - j w0 C v (G v is inside i_out).
                let i = inj[k].unwrap_or(zero);
                let c = b.c;
                dx[o] = (-i[0] + v[k][1] * (w0 * c)) / c;
                dx[o + 1] = (-i[1] - v[k][0] * (w0 * c)) / c;
            }
        }
        for l in &self.lines {
            let o = l.offset;
            if l.active {
                let d = branch_rhs(&l.line, w0, v[l.from], v[l.to], [x[o], x[o + 1]]);
                dx[o] = d[0];
                dx[o + 1] = d[1];
            } else {
                dx[o] = T::cst(0.0);
                dx[o + 1] = T::cst(0.0);
            }
        }
    }
}
