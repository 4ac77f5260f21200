//! The network state equation: every device's own equation
//! ([`Device::rhs`], fed the current it sends into the network), every
//! machine's (a SimplusGT apparatus, [`Machine::rhs`], fed its bus
//! voltage), Kirchhoff's current law at floating and shunt buses and the
//! RL line equation ([`branch_rhs`], with the off-nominal ratio at the
//! from end) of every line. One `f` for the whole network; linearisation,
//! admittance and time domain all evaluate it.
//!
//! State order: each device's states (its own layout), then each
//! machine's (pu, its own frame), then the floating- and shunt-bus
//! voltages `v_D, v_Q` (V, grid frame), then the line currents `i_D, i_Q`
//! (A, grid frame, from -> to). With one device and one line this is
//! exactly the single-device model.
//!
//! Machines work in pu of the system base; the network in SI dq. The
//! conversion is at the machine's port: `v_pu = v / Vdq`, `i = i_pu Idq`.
//! Without an infinite bus (a slack machine) the grid frame still rotates
//! at `w0` and its angle is set by the slack's power-flow angle.

use super::resolve::BusKind;
use crate::model::apparatus::Machine;
use crate::model::device::Device;
use crate::model::params::Base;
use crate::model::plant::{branch_rhs, GridLine};
use crate::model::scalar::Scalar;
use crate::model::Dynamics;
use std::sync::OnceLock;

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

/// A SimplusGT apparatus placed at a shunt bus.
#[derive(Clone, Debug, PartialEq)]
pub struct NetMachine {
    pub name: String,
    /// Bus index.
    pub bus: usize,
    /// First state.
    pub offset: usize,
    /// Number of its states.
    pub n: usize,
    /// The apparatus with its operating-point references (pu).
    pub m: Machine,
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
    /// First of its two voltage states (floating and shunt buses).
    pub offset: Option<usize>,
    /// The machine drawing current from it (index into `machines`).
    pub machine: Option<usize>,
}

/// A line of the network.
#[derive(Clone, Debug, PartialEq)]
pub struct NetLine {
    pub name: String,
    pub from: usize,
    pub to: usize,
    pub line: GridLine,
    /// Off-nominal ratio at the from end (1: none).
    pub t: f64,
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
    /// The SimplusGT apparatus.
    pub machines: Vec<NetMachine>,
    pub buses: Vec<NetBus>,
    pub lines: Vec<NetLine>,
    /// Number of states.
    pub n: usize,
    /// State names (`inv1.i_ld`, `B0.v_D`, `L1.i_D`), built on first
    /// use ([`Self::names`]): a map cell never reads them, and formatting
    /// them was a twentieth of its cost.
    names: OnceLock<Vec<String>>,
    /// Owner of each state.
    pub owners: Vec<Owner>,
    /// Typical magnitude of each state (A, V, rad/s, rad, W; 1 for a pu
    /// machine quantity).
    pub scales: Vec<f64>,
}

/// A line as [`NetworkSystem::assemble`] takes it: name, from and to bus
/// indices, RL, off-nominal ratio.
pub type LinePlacement = (String, usize, usize, GridLine, f64);

impl NetworkSystem {
    /// Assembles the system from placed parts, numbering the states;
    /// `machines` are `(name, bus, apparatus)`.
    #[allow(clippy::too_many_arguments)]
    pub fn assemble(
        base: Base,
        v_grid: f64,
        devices: Vec<Device>,
        names: Vec<String>,
        machines: Vec<(String, usize, Machine)>,
        buses: Vec<NetBus>,
        lines: Vec<LinePlacement>,
        device_bus: Vec<usize>,
    ) -> NetworkSystem {
        let mut n = 0;
        let mut owners = vec![];
        let mut scales = vec![];
        let mut devs = vec![];
        for (k, (sys, name)) in devices.into_iter().zip(names).enumerate() {
            let nd = sys.layout.n;
            for scale in sys.scales() {
                owners.push(Owner::Device(k));
                scales.push(scale);
            }
            devs.push(NetDevice { name, bus: device_bus[k], offset: n, n: nd, sys });
            n += nd;
        }
        let first_machine_owner = devs.len();
        let mut machs = vec![];
        for (k, (name, bus, m)) in machines.into_iter().enumerate() {
            let nm = m.n();
            for scale in m.scales() {
                owners.push(Owner::Device(first_machine_owner + k));
                scales.push(scale);
            }
            machs.push(NetMachine { name, bus, offset: n, n: nm, m });
            n += nm;
        }
        let mut buses = buses;
        for b in buses.iter_mut().filter(|b| b.kind == BusKind::Floating) {
            b.offset = Some(n);
            for _ in 0..2 {
                owners.push(Owner::Network);
                scales.push(base.vdq);
            }
            n += 2;
        }
        let mut net_lines = vec![];
        for (name, from, to, line, t) in lines {
            for _ in 0..2 {
                owners.push(Owner::Network);
                scales.push(base.idq);
            }
            net_lines.push(NetLine { name, from, to, line, t, offset: n, active: true });
            n += 2;
        }
        NetworkSystem {
            base,
            v_grid,
            devices: devs,
            machines: machs,
            buses,
            lines: net_lines,
            n,
            names: OnceLock::new(),
            owners,
            scales,
        }
    }

    /// State names in state order (`inv1.i_ld`, `B0.v_D`, `L1.i_D`):
    /// devices, machines, floating buses, lines, as [`Self::assemble`]
    /// numbers them.
    pub fn names(&self) -> &[String] {
        self.names.get_or_init(|| {
            let mut names = Vec::with_capacity(self.n);
            for d in &self.devices {
                names.extend(d.sys.layout.names.iter().map(|s| format!("{}.{s}", d.name)));
            }
            for m in &self.machines {
                names.extend(m.m.names().iter().map(|s| format!("{}.{s}", m.name)));
            }
            for b in self.buses.iter().filter(|b| b.offset.is_some()) {
                names.extend(["v_D", "v_Q"].map(|a| format!("{}.{a}", b.name)));
            }
            for l in &self.lines {
                names.extend(["i_D", "i_Q"].map(|a| format!("{}.{a}", l.name)));
            }
            names
        })
    }

    /// Bus voltages (grid frame, V) at state `x`.
    pub fn bus_voltages<T: Scalar>(&self, x: &[T]) -> Vec<[T; 2]> {
        let mut v = vec![[T::cst(0.0), T::cst(0.0)]; self.buses.len()];
        self.bus_voltages_into(x, &mut v);
        v
    }

    /// [`Self::bus_voltages`] into `v` (one slot per bus).
    fn bus_voltages_into<T: Scalar>(&self, x: &[T], v: &mut [[T; 2]]) {
        for (slot, b) in v.iter_mut().zip(&self.buses) {
            *slot = match b.kind {
                BusKind::Grid => [T::cst(self.v_grid), T::cst(0.0)],
                BusKind::Floating => {
                    let o = b.offset.expect("floating buses have states");
                    [x[o], x[o + 1]]
                }
                BusKind::Device(k) => {
                    let d = &self.devices[k];
                    d.sys.pcc_voltage_grid(&x[d.offset..d.offset + d.n])
                }
            };
        }
    }

    /// The current each bus sends into the network (lines leaving minus
    /// entering, plus its shunt `G v`, plus what its machine draws), grid
    /// frame, A; `None` for a bus with nothing attached.
    pub fn injections<T: Scalar>(&self, x: &[T], v: &[[T; 2]]) -> Vec<Option<[T; 2]>> {
        let mut inj: Vec<Option<[T; 2]>> = vec![None; self.buses.len()];
        self.injections_into(x, v, &mut inj);
        inj
    }

    /// [`Self::injections`] into `inj` (one slot per bus, all `None`).
    fn injections_into<T: Scalar>(&self, x: &[T], v: &[[T; 2]], inj: &mut [Option<[T; 2]>]) {
        let add = |slot: &mut Option<[T; 2]>, i: [T; 2]| {
            *slot = Some(match *slot {
                None => i,
                Some(p) => [p[0] + i[0], p[1] + i[1]],
            });
        };
        for l in self.lines.iter().filter(|l| l.active) {
            let i = [x[l.offset], x[l.offset + 1]];
            // The from end of a line with ratio T sends i / T (T = 1: i
            // itself, bit for bit).
            let i_from = if l.t == 1.0 { i } else { [i[0] / l.t, i[1] / l.t] };
            add(&mut inj[l.from], i_from);
            add(&mut inj[l.to], [-i[0], -i[1]]);
        }
        let idq = self.base.idq;
        for mc in &self.machines {
            let i = mc.m.current(&x[mc.offset..mc.offset + mc.n]);
            add(&mut inj[mc.bus], [i[0] * idq, i[1] * idq]);
        }
        for (k, b) in self.buses.iter().enumerate() {
            if b.g != 0.0 {
                add(&mut inj[k], [v[k][0] * b.g, v[k][1] * b.g]);
            }
        }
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

    /// Whether an infinite bus holds the frame (else a slack machine does,
    /// and the common rotation is an eigenvector of eigenvalue 0).
    pub fn has_grid(&self) -> bool {
        self.buses.iter().any(|b| b.kind == BusKind::Grid)
    }

    /// The common rotation of a network without an infinite bus, at `x`:
    /// every angle `+1`, every global-frame pair `(a, b) -> (-b, a)` (bus
    /// voltages and line currents; the inverters' filter states are in
    /// their own frames, the machines' states in theirs), everything else
    /// 0. `f` is invariant under this rotation, so `A r = 0`. `None` with
    /// an infinite bus.
    pub fn rotation(&self, x: &[f64]) -> Option<Vec<f64>> {
        if self.has_grid() {
            return None;
        }
        let mut r = vec![0.0; self.n];
        for d in &self.devices {
            r[d.offset + d.sys.layout.delta] = 1.0;
        }
        for mc in &self.machines {
            r[mc.offset + mc.m.angle()] = 1.0;
        }
        let pairs = self.buses.iter().filter_map(|b| b.offset).chain(self.lines.iter().map(|l| l.offset));
        for o in pairs {
            r[o] = -x[o + 1];
            r[o + 1] = x[o];
        }
        Some(r)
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
        // The bus voltages and injections of a network of up to
        // STACK_BUSES buses live on the stack: f runs once per Jacobian
        // column of every map cell, and two allocations per call were a
        // tenth of a cell's cost.
        const STACK_BUSES: usize = 16;
        let nb = self.buses.len();
        let zero = [T::cst(0.0), T::cst(0.0)];
        if nb <= STACK_BUSES {
            let (mut v, mut inj) = ([zero; STACK_BUSES], [None; STACK_BUSES]);
            self.rhs_in(x, dx, imposed, &mut v[..nb], &mut inj[..nb]);
        } else {
            self.rhs_in(x, dx, imposed, &mut vec![zero; nb], &mut vec![None; nb]);
        }
    }

    /// [`Self::rhs_with`] with its per-bus scratch given (`inj` all `None`).
    fn rhs_in<T: Scalar>(
        &self,
        x: &[T],
        dx: &mut [T],
        imposed: Option<(usize, [T; 2])>,
        v: &mut [[T; 2]],
        inj: &mut [Option<[T; 2]>],
    ) {
        let w0 = self.base.w0;
        self.bus_voltages_into(x, v);
        if let Some((b, vb)) = imposed {
            v[b] = vb;
        }
        self.injections_into(x, v, inj);
        let zero = [T::cst(0.0), T::cst(0.0)];
        for d in &self.devices {
            let ig = inj[d.bus].unwrap_or(zero);
            d.sys.rhs(&x[d.offset..d.offset + d.n], ig, &mut dx[d.offset..d.offset + d.n]);
        }
        let vdq = self.base.vdq;
        for mc in &self.machines {
            let vb = v[mc.bus];
            let r = mc.offset..mc.offset + mc.n;
            mc.m.rhs(&x[r.clone()], [vb[0] / vdq, vb[1] / vdq], &mut dx[r]);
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
                let vf = v[l.from];
                let vf = if l.t == 1.0 { vf } else { [vf[0] / l.t, vf[1] / l.t] };
                let d = branch_rhs(&l.line, w0, vf, v[l.to], [x[o], x[o + 1]]);
                dx[o] = d[0];
                dx[o + 1] = d[1];
            } else {
                dx[o] = T::cst(0.0);
                dx[o + 1] = T::cst(0.0);
            }
        }
    }
}
