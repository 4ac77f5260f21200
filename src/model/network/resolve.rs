//! Network scenario -> resolved SI parameters: bus indices, live lines and
//! devices, each device's parameters on its own base with its design
//! scaled to its rating.

use super::machine::MachineOp;
use super::spec::{NetworkSpec, DEFAULT_RG};
use crate::model::apparatus::MachineParams;
use crate::model::error::{ModelError, NetworkProblem};
use crate::model::options::{PiForm, Units};
use crate::model::params::{Base, Params};
use crate::model::plant::GridLine;
use crate::model::scenario::{CtrlSpec, FilterSpec, OpSpec, Scenario};

/// What sits at a bus.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BusKind {
    /// The infinite bus (slack; fixed voltage).
    Grid,
    /// The PCC of device `k` (index into [`NetworkParams::devices`]).
    Device(usize),
    /// A voltage state on its shunt capacitance: no device, or the shunt
    /// bus of a machine ([`BusParams::machine`]) that draws its current
    /// from it.
    Floating,
}

/// A live bus.
#[derive(Clone, Debug, PartialEq)]
pub struct BusParams {
    pub name: String,
    pub kind: BusKind,
    /// Shunt capacitance, F (floating buses).
    pub c: f64,
    /// Shunt conductance, S.
    pub g: f64,
    /// The machine at this shunt bus (index into
    /// [`NetworkParams::machines`]).
    pub machine: Option<usize>,
}

/// A live SimplusGT apparatus (a machine) at a shunt bus.
#[derive(Clone, Debug, PartialEq)]
pub struct MachineDeviceParams {
    pub name: String,
    /// Index into [`NetworkParams::buses`].
    pub bus: usize,
    /// pu on the system base.
    pub params: MachineParams,
    /// Its power-flow request, pu on the system base, generator convention.
    pub op: MachineOp,
}

/// A live device.
#[derive(Clone, Debug, PartialEq)]
pub struct DeviceParams {
    pub name: String,
    /// Index into [`NetworkParams::buses`].
    pub bus: usize,
    /// Its own parameters: base on its rating `S`, design scaled from
    /// `S_ref` (the line inside is unused).
    pub params: Params,
}

/// A live line.
#[derive(Clone, Debug, PartialEq)]
pub struct LineParams {
    pub name: String,
    /// Indices into [`NetworkParams::buses`].
    pub from: usize,
    pub to: usize,
    /// Inductance (H) and resistance (ohm).
    pub line: GridLine,
    /// Off-nominal ratio at the from end (1: none).
    pub t: f64,
}

/// Everything the network state equation needs, in SI. Only what is in
/// service and connected appears: out-of-service devices and lines, and
/// buses left without a device or a shunt C (with their lines), are gone.
#[derive(Clone, Debug, PartialEq)]
pub struct NetworkParams {
    /// System base.
    pub base: Base,
    /// Infinite-bus voltage, dq V (grid frame D axis); unused without one.
    pub v_grid: f64,
    /// Bus 0 is the grid bus, or without an infinite bus the slack's bus.
    pub buses: Vec<BusParams>,
    pub devices: Vec<DeviceParams>,
    /// The SimplusGT apparatus, each at its shunt bus.
    pub machines: Vec<MachineDeviceParams>,
    /// The slack machine (index into `machines`) of a network without an
    /// infinite bus.
    pub slack: Option<usize>,
    pub lines: Vec<LineParams>,
    /// Devices taken out of service (their names), for reports.
    pub out_of_service: Vec<String>,
}

/// The topology of a network after service flags: live buses (grid first)
/// and the in-service lines among them, as names. Errors on islands.
pub(crate) fn topology(spec: &NetworkSpec) -> Result<(Vec<String>, Vec<usize>), ModelError> {
    let grid = spec.reference_bus().to_string();
    let mut live: Vec<String> = vec![grid.clone()];
    let mut add = |n: &str| {
        if !live.iter().any(|b| b == n) {
            live.push(n.to_string());
        }
    };
    for d in spec.devices.iter().filter(|d| d.in_service) {
        add(&d.bus);
    }
    for b in spec.buses.iter().filter(|b| b.has_c()) {
        add(&b.name);
    }
    // A bus without a device in service and without a shunt C is dead: the
    // lines that end there are open at that end and carry nothing.
    let lines: Vec<usize> = (0..spec.lines.len())
        .filter(|&i| {
            let l = &spec.lines[i];
            l.in_service && live.contains(&l.from) && live.contains(&l.to)
        })
        .collect();
    // Every live bus needs a path to the grid bus.
    let mut reached = vec![false; live.len()];
    reached[0] = true;
    let idx = |n: &str| live.iter().position(|b| b == n).expect("live bus");
    let mut changed = true;
    while changed {
        changed = false;
        for &i in &lines {
            let (a, b) = (idx(&spec.lines[i].from), idx(&spec.lines[i].to));
            if reached[a] != reached[b] {
                reached[a] = true;
                reached[b] = true;
                changed = true;
            }
        }
    }
    let island: Vec<&str> = live.iter().zip(&reached).filter(|(_, r)| !**r).map(|(b, _)| b.as_str()).collect();
    // Buses with a device out of service and no shunt C: dead (see above).
    let dead: Vec<&str> =
        spec.devices.iter().filter(|d| !d.in_service && !live.contains(&d.bus)).map(|d| d.bus.as_str()).collect();
    if let Some(first) = island.first() {
        let what = spec
            .devices
            .iter()
            .find(|d| d.in_service && d.bus == *first)
            .map(|d| format!("devices.{}.bus", d.name))
            .unwrap_or_else(|| format!("buses.{first}"));
        return Err(ModelError::network(
            what,
            NetworkProblem::Island {
                buses: island.iter().map(|b| b.to_string()).collect(),
                grid,
                dead: dead.iter().map(|b| b.to_string()).collect(),
            },
        ));
    }
    Ok((live, lines))
}

/// MODEL.md section 12, "rating scales the design": the SI values of a
/// design given at `S_ref`, for a unit of rating `S` (`n = S_ref / S`).
/// Impedances (Lf, Rf, SI kpi and kii, rv) and per-watt gains (SI mp, nq)
/// scale by `n`, admittances (Cf, SI kpv and kiv) by `1/n`; the series-form
/// integral gains are ratios and stay, as do PLL gains, kqp (A/W is
/// rating-free), filters, Td and every pu gain.
pub fn scale_design(filter: &mut FilterSpec, ctrl: &mut CtrlSpec, n: f64) {
    if n == 1.0 {
        return;
    }
    filter.lf *= n;
    filter.rf *= n;
    filter.cf /= n;
    let parallel = ctrl.pi_form == PiForm::Parallel;
    if ctrl.loop_units == Units::Si {
        ctrl.kpi *= n;
        ctrl.kpv /= n;
        if parallel {
            ctrl.kii *= n;
            ctrl.kiv /= n;
        }
    }
    if ctrl.droop_units == Units::Si {
        ctrl.mp *= n;
    }
    ctrl.nq *= n;
    ctrl.hpll.rv *= n;
}

impl NetworkParams {
    /// Resolves a validated network scenario.
    pub fn from_spec(spec: &NetworkSpec) -> Result<NetworkParams, ModelError> {
        let (live, line_idx) = topology(spec)?;
        let sys_sc = Scenario {
            base: spec.base.clone(),
            ctrl: spec.devices.iter().find(|d| d.machine.is_none()).map(|d| d.ctrl.clone()).unwrap_or_default(),
            ..Scenario::default()
        };
        let base = Base::from_scenario(&sys_sc);
        let grid = spec.grid_bus();
        let mut buses: Vec<BusParams> = live
            .iter()
            .map(|n| {
                let shunt = spec.buses.iter().find(|b| &b.name == n);
                let (c, g) = shunt.map_or((0.0, 0.0), |b| b.shunt_si(base.zbase, base.w0));
                BusParams {
                    name: n.clone(),
                    kind: if Some(n.as_str()) == grid { BusKind::Grid } else { BusKind::Floating },
                    c,
                    g,
                    machine: None,
                }
            })
            .collect();
        let mut devices = vec![];
        let mut machines = vec![];
        let mut slack = None;
        for d in spec.devices.iter().filter(|d| d.in_service) {
            let bus = live.iter().position(|b| b == &d.bus).expect("in-service device buses are live");
            if let Some(m) = &d.machine {
                let params = m.params().map_err(|e| e.under(&format!("devices.{}", d.name)))?;
                if m.op.is_slack() {
                    slack = Some(machines.len());
                }
                buses[bus].machine = Some(machines.len());
                machines.push(MachineDeviceParams { name: d.name.clone(), bus, params, op: m.op });
                continue;
            }
            let mut sc = spec.device_scenario(d);
            scale_design(&mut sc.filter, &mut sc.ctrl, spec.rating_ref(d) / spec.rating(d));
            // The key is formatted only on failure (every map cell resolves).
            let params = Params::from_scenario(&sc).map_err(|e| e.under(&format!("devices.{}", d.name)))?;
            buses[bus].kind = BusKind::Device(devices.len());
            devices.push(DeviceParams { name: d.name.clone(), bus, params });
        }
        let lines = line_idx
            .iter()
            .map(|&i| {
                let l = &spec.lines[i];
                let lg = l.lg.unwrap_or_else(|| base.lg_from_zg(l.zg.unwrap_or(0.0)));
                let rg = match (l.rg, l.rg_pu) {
                    (_, Some(r)) => r * base.zbase,
                    (Some(r), None) => r,
                    (None, None) => DEFAULT_RG,
                };
                let pos = |n: &str| live.iter().position(|b| b == n).expect("live line ends");
                LineParams {
                    name: l.name.clone(),
                    from: pos(&l.from),
                    to: pos(&l.to),
                    line: GridLine { lg, rg },
                    t: l.ratio(),
                }
            })
            .collect();
        if spec.slack().is_some() && slack.is_none() {
            // The slack is out of service: nothing fixes the angle.
            let name = spec.slack().map(|d| d.name.clone()).unwrap_or_default();
            return Err(ModelError::network(format!("devices.{name}.in_service"), NetworkProblem::SlackOutOfService));
        }
        if devices.is_empty() && !buses.iter().any(|b| b.kind == BusKind::Floating) {
            return Err(ModelError::network("devices", NetworkProblem::NoStates));
        }
        let out_of_service = spec.devices.iter().filter(|d| !d.in_service).map(|d| d.name.clone()).collect();
        Ok(NetworkParams {
            base,
            v_grid: spec.grid.v * base.vdq,
            buses,
            devices,
            machines,
            slack,
            lines,
            out_of_service,
        })
    }

    /// The requested operating point of device `k`, pu of its own rating.
    pub fn op(&self, k: usize) -> OpSpec {
        self.devices[k].params.op
    }

    /// Index of a live bus by name.
    pub fn bus_index(&self, name: &str) -> Option<usize> {
        self.buses.iter().position(|b| b.name == name)
    }

    /// Index of a live machine by name.
    pub fn machine_index(&self, name: &str) -> Option<usize> {
        self.machines.iter().position(|d| d.name == name)
    }

    /// Index of a live device by name.
    pub fn device_index(&self, name: &str) -> Option<usize> {
        self.devices.iter().position(|d| d.name == name)
    }

    /// Index of a live line by name.
    pub fn line_index(&self, name: &str) -> Option<usize> {
        self.lines.iter().position(|l| l.name == name)
    }
}
