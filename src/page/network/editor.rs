//! Editing a network: the last good scenario and the edits a page applies
//! to it. Every edit is checked by the core (the scenario's validation, then
//! resolution, power flow and operating point) and either becomes the new
//! state or is rejected with an [`EditError`] that names the cause and the
//! field it belongs to, the state kept as it was.

use crate::model::error::{ModelError, NetworkProblem as P};
use crate::model::mode::Mode;
use crate::model::network::init::solve_network;
use crate::model::network::machine::{MachineKind, MachineOp, MachineSpec};
use crate::model::network::presets::network_preset;
use crate::model::network::spec::{BusSpec, DeviceSpec, GridSpec, LineSpec};
use crate::model::network::{NetworkOperatingPoint, NetworkParams, NetworkSpec};
use crate::model::presets::preset;
use crate::model::scenario::{BaseSpec, OpSpec, SimSpec};
use crate::page::input::{read_number, BadNumber, Decimal};
use std::fmt;

/// What kind of mistake an edit made.
#[derive(Clone, Debug, PartialEq)]
pub enum EditErrorKind {
    /// A line end or device names a bus that does not exist.
    UnknownBus,
    /// These buses have no path to the grid bus.
    Island { buses: Vec<String> },
    /// The power flow has no solution; these devices' requests cannot be met.
    Infeasible { devices: Vec<String> },
    /// A name is already taken.
    Duplicate,
    /// A number box holds text that is not a number.
    NotANumber,
    /// A value outside its range.
    OutOfRange,
    /// No such device, line, bus or parameter.
    UnknownName,
    /// Anything else the core rejects (a floating bus without C, mixed dq
    /// conventions, an unusable name, ...).
    Invalid,
}

/// A rejected edit.
#[derive(Clone, Debug, PartialEq)]
pub struct EditError {
    pub kind: EditErrorKind,
    /// The field it belongs to, as a parameter path or a key of the same
    /// form: `devices.gfm.S`, `devices.gfm.bus`, `lines.L1.to`,
    /// `buses.B0.C`, `devices.gfm.name` (the page shows the sentence next
    /// to that control).
    pub field: String,
    /// A sentence naming the cause (the core's message where it has one).
    pub message: String,
}

impl fmt::Display for EditError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.message)
    }
}

impl std::error::Error for EditError {}

/// A line to add.
#[derive(Clone, Debug, PartialEq)]
pub struct NewLine {
    pub name: String,
    pub from: String,
    pub to: String,
    /// Reactance, pu of the system base.
    pub zg: f64,
    /// Resistance, ohm.
    pub rg: f64,
}

/// A device to add. Its filter, controller and delay come from `preset`
/// (for its mode); `bus` may be a new bus, then `connect` (a line from it
/// to an existing bus) is what keeps it from being an island.
#[derive(Clone, Debug, PartialEq)]
pub struct NewDevice {
    pub name: String,
    pub bus: String,
    pub mode: Mode,
    /// Rating, VA.
    pub s: f64,
    /// The rating its preset's SI values are for, VA (`None`: the system
    /// base; a rating below it then scales the design down).
    pub s_ref: Option<f64>,
    pub op: OpSpec,
    /// A single-device preset name (`paper-demo`, `paper-literal`, ...).
    pub preset: String,
    pub connect: Option<NewLine>,
    /// A SimplusGT kind instead of the paper's inverter: the default case's
    /// parameters, `op` as a PQ machine in pu of the system base (mode,
    /// rating and preset unused); a new bus for it gets SimplusGT's shunt
    /// `B_pu` 1e-5.
    pub machine: Option<MachineKind>,
}

/// Which kind of element an edit names: the model's own
/// [`Part`](crate::model::error::Part), so
/// that an edit and a core error name parts alike.
pub use crate::model::error::Part as Element;

/// One edit of the network.
#[derive(Clone, Debug, PartialEq)]
pub enum Edit {
    AddDevice(NewDevice),
    /// Removes the device and, when its bus then exists no more (no buses[]
    /// entry), the lines that end there.
    RemoveDevice(String),
    AddLine(NewLine),
    RemoveLine(String),
    /// A floating bus: shunt C (F) and G (S), with the line that connects
    /// it (a bus without one is an island).
    AddBus {
        name: String,
        c: f64,
        g: f64,
        connect: Option<NewLine>,
    },
    /// Removes the buses[] entry and, when the bus then exists no more,
    /// the lines that end there.
    RemoveBus(String),
    /// A number at a parameter path (`devices.gfm.S`, `lines.L1.Zg`).
    Set {
        path: String,
        value: f64,
    },
    /// The text of a number box at a parameter path: parsed here, so
    /// letters are a typed error.
    SetText {
        path: String,
        text: String,
    },
    /// A device's operating point form and values (PQ or PV).
    SetOp {
        device: String,
        op: OpSpec,
    },
    SetMode {
        device: String,
        mode: Mode,
    },
    InService {
        element: Element,
        name: String,
        on: bool,
    },
    /// Renames a device, line or bus everywhere it is referred to.
    Rename {
        element: Element,
        from: String,
        to: String,
    },
}

impl Edit {
    /// The field a rejection of this edit is shown next to when the core
    /// names none.
    pub fn field(&self) -> String {
        match self {
            Edit::AddDevice(d) => format!("devices.{}.bus", d.name),
            Edit::RemoveDevice(n) => format!("devices.{n}"),
            Edit::AddLine(l) => format!("lines.{}.to", l.name),
            Edit::RemoveLine(n) => format!("lines.{n}"),
            Edit::AddBus { name, .. } => format!("buses.{name}.C"),
            Edit::RemoveBus(n) => format!("buses.{n}"),
            Edit::Set { path, .. } | Edit::SetText { path, .. } => path.clone(),
            Edit::SetOp { device, .. } => format!("devices.{device}.op"),
            Edit::SetMode { device, .. } => format!("devices.{device}.mode"),
            Edit::InService { element, name, .. } => format!("{}.{name}.in_service", group(*element)),
            Edit::Rename { element, from, .. } => format!("{}.{from}.name", group(*element)),
        }
    }
}

/// Why an inverter's mode or `{P, Q}`/`{P, V}` set-point cannot be set on
/// a SimplusGT device.
const NOT_AN_INVERTER: &str =
    "a SimplusGT device has no inverter mode or set-point of the paper's inverter; set its own parameters";

fn group(e: Element) -> &'static str {
    match e {
        Element::Device => "devices",
        Element::Line => "lines",
        Element::Bus => "buses",
    }
}

fn err(kind: EditErrorKind, field: impl Into<String>, message: impl Into<String>) -> EditError {
    EditError { kind, field: field.into(), message: message.into() }
}

/// Reads a number box as every page box does ([`read_number`] with a
/// decimal comma); anything else (letters, empty, `inf`, `NaN`) is
/// [`EditErrorKind::NotANumber`] for `field`.
pub fn parse_number(text: &str, field: &str) -> Result<f64, EditError> {
    read_number(text, Decimal::PointOrComma).map_err(|why| {
        let message = match why {
            BadNumber::Empty => format!("{field}: enter a number"),
            BadNumber::Ambiguous => format!("{field}: {}", BadNumber::ambiguous_sentence(text.trim())),
            BadNumber::NotANumber | BadNumber::NotFinite => {
                format!("{field}: \"{}\" is not a number (letters are not allowed; e.g. 0.05 or 1e-5)", text.trim())
            }
        };
        err(EditErrorKind::NotANumber, field, message)
    })
}

/// `devices[1].name` -> `devices.NAME.name` (the core names list entries
/// by index while parsing and by name afterwards).
fn by_name(spec: &NetworkSpec, key: &str) -> String {
    for (group, names) in [
        ("devices", spec.devices.iter().map(|d| d.name.as_str()).collect::<Vec<_>>()),
        ("lines", spec.lines.iter().map(|l| l.name.as_str()).collect()),
        ("buses", spec.buses.iter().map(|b| b.name.as_str()).collect()),
    ] {
        if let Some(rest) = key.strip_prefix(&format!("{group}[")) {
            if let Some((i, tail)) = rest.split_once(']') {
                if let Some(name) = i.parse::<usize>().ok().and_then(|i| names.get(i)) {
                    return format!("{group}.{name}{tail}");
                }
            }
        }
    }
    key.to_string()
}

/// The core's error as an edit error: its kind, the field (the key it names
/// or, if none, `fallback`) and its sentence.
pub fn from_model(e: &ModelError, spec: &NetworkSpec, fallback: &str) -> EditError {
    let message = e.to_string();
    match e {
        ModelError::Network { key, problem } => {
            let field = by_name(spec, key);
            let kind = match problem {
                P::UnknownBus { .. } => EditErrorKind::UnknownBus,
                P::Island { buses, .. } => EditErrorKind::Island { buses: buses.clone() },
                P::Duplicate { .. } | P::BusTaken { .. } => EditErrorKind::Duplicate,
                P::NotAPath { .. } | P::UnknownLine { .. } => EditErrorKind::UnknownName,
                P::PresetNotAName
                | P::Preset(_)
                | P::UnusableName { .. }
                | P::ShuntAtGridBus { .. }
                | P::ShuntCAtDeviceBus { .. }
                | P::FloatingBusWithoutC { .. }
                | P::DeviceOnGridBus { .. }
                | P::MixedDq { .. }
                | P::LineToItself
                | P::BothGiven { .. }
                | P::NoLineImpedance
                | P::NoStates
                | P::StepParam(_)
                | P::StepShape
                | P::LineNotInService { .. }
                | P::StepChangesParts
                | P::StepChangesStates { .. }
                | P::UnknownKind { .. }
                | P::NotAKindKey { .. }
                | P::MachineOpShape
                | P::TwoSlacks { .. }
                | P::GridWithSlack { .. }
                | P::MixedShuntUnits { .. }
                | P::MachineBusWithoutC { .. }
                | P::SlackOutOfService => EditErrorKind::Invalid,
            };
            let message = if field != *key { format!("{field}: {problem}") } else { message };
            EditError { kind, field, message }
        }
        ModelError::OutOfRange { key, .. } => err(EditErrorKind::OutOfRange, by_name(spec, key), message),
        ModelError::UnknownChoice { key, .. } | ModelError::Parse { path: key, .. } => {
            let field = if key.is_empty() { fallback.to_string() } else { by_name(spec, key) };
            err(EditErrorKind::Invalid, field, message)
        }
        ModelError::PowerFlow { devices, .. } => {
            // The sentence names the devices; a moved control keeps it,
            // otherwise it goes next to the first device's set-point.
            let field = if fallback.contains(".op") || fallback.ends_with(".S") || fallback.starts_with("lines.") {
                fallback.to_string()
            } else {
                devices.first().map(|d| format!("devices.{d}.op.P")).unwrap_or_else(|| fallback.to_string())
            };
            err(EditErrorKind::Infeasible { devices: devices.clone() }, field, message)
        }
        ModelError::Residual { state, .. } => {
            // Network state names are `OWNER.state` (`inv1.i_ld`); the
            // owner, when a device, is the one whose equilibrium failed.
            let owner = state.split_once('.').map_or(state.as_str(), |(o, _)| o);
            let devices = spec.devices.iter().filter(|d| d.name == owner).map(|d| d.name.clone()).collect();
            err(EditErrorKind::Infeasible { devices }, fallback, message)
        }
        ModelError::Infeasible { .. } | ModelError::NoEquilibrium { .. } => {
            // The error names no device: the one the edited field belongs
            // to, else every device in service (whose requests together
            // have no solution).
            let devices = match spec.devices.iter().find(|d| fallback.starts_with(&format!("devices.{}.", d.name))) {
                Some(d) => vec![d.name.clone()],
                None => spec.devices.iter().filter(|d| d.in_service).map(|d| d.name.clone()).collect(),
            };
            err(EditErrorKind::Infeasible { devices }, fallback, message)
        }
        ModelError::Simplus { .. } => err(EditErrorKind::Invalid, fallback, message),
    }
}

/// Whether a network has states to analyse (a device in service or a
/// floating bus); one without is a valid, empty network.
pub fn has_states(spec: &NetworkSpec) -> bool {
    spec.devices.iter().any(|d| d.in_service) || spec.buses.iter().any(|b| b.c > 0.0)
}

/// The core's whole check of a scenario: validation, resolution, power
/// flow and operating point (none for an empty network).
pub fn check(spec: &NetworkSpec, fallback: &str) -> Result<Option<NetworkOperatingPoint>, EditError> {
    spec.validate().map_err(|e| from_model(&e, spec, fallback))?;
    if !has_states(spec) {
        return Ok(None);
    }
    let np = NetworkParams::from_spec(spec).map_err(|e| from_model(&e, spec, fallback))?;
    let (_, _, op) = solve_network(&np).map_err(|e| from_model(&e, spec, fallback))?;
    Ok(Some(op))
}

/// The empty network: the infinite bus alone (1 pu), the paper's base
/// (200 V line-to-line, 1.5 kVA, 50 Hz).
pub fn empty_network() -> NetworkSpec {
    NetworkSpec {
        base: BaseSpec::default(),
        grid: GridSpec::default(),
        buses: vec![],
        devices: vec![],
        lines: vec![],
        step: None,
        sim: SimSpec::default(),
    }
}

/// The last good network and its operating point.
#[derive(Clone, Debug)]
pub struct NetworkEditor {
    spec: NetworkSpec,
    op: Option<NetworkOperatingPoint>,
}

impl NetworkEditor {
    /// Starts from a scenario, checked as every edit is.
    pub fn new(spec: NetworkSpec) -> Result<NetworkEditor, EditError> {
        let op = check(&spec, "")?;
        Ok(NetworkEditor { spec, op })
    }

    /// Starts from a network preset (`net-single`, `net-feeder`, `net-ring`).
    pub fn from_preset(name: &str) -> Result<NetworkEditor, EditError> {
        let spec = network_preset(name).map_err(|e| from_model(&e, &empty_network(), "preset"))?;
        NetworkEditor::new(spec)
    }

    /// Starts from [`empty_network`].
    pub fn empty() -> NetworkEditor {
        NetworkEditor { spec: empty_network(), op: None }
    }

    /// The last good scenario.
    pub fn spec(&self) -> &NetworkSpec {
        &self.spec
    }

    /// Its operating point (`None` for a network without states).
    pub fn operating_point(&self) -> Option<&NetworkOperatingPoint> {
        self.op.as_ref()
    }

    /// Applies an edit; on rejection nothing changes.
    pub fn apply(&mut self, edit: &Edit) -> Result<(), EditError> {
        let fallback = edit.field();
        let mut next = self.spec.clone();
        apply_to(&mut next, edit)?;
        drop_stale_step(&mut next);
        let op = check(&next, &fallback)?;
        self.spec = next;
        self.op = op;
        Ok(())
    }

    /// Applies edits in order, all or none: the first rejection leaves the
    /// state as it was before the first edit.
    pub fn apply_all(&mut self, edits: &[Edit]) -> Result<(), EditError> {
        let saved = (self.spec.clone(), self.op.clone());
        for e in edits {
            if let Err(x) = self.apply(e) {
                (self.spec, self.op) = saved;
                return Err(x);
            }
        }
        Ok(())
    }
}

/// A step that names a device or line no longer there is dropped (the
/// time-domain view sets a new one).
fn drop_stale_step(spec: &mut NetworkSpec) {
    let stale = match &spec.step {
        Some(st) => {
            st.trip.as_ref().is_some_and(|t| spec.line(t).is_none())
                || st.param.as_ref().is_some_and(|p| spec.get_param(p).is_err())
        }
        None => false,
    };
    if stale {
        spec.step = None;
    }
}

fn unknown_name(kind: &str, name: &str, field: String) -> EditError {
    err(EditErrorKind::UnknownName, field, format!("there is no {kind} \"{name}\""))
}

fn new_line(l: &NewLine) -> LineSpec {
    LineSpec {
        name: l.name.clone(),
        from: l.from.clone(),
        to: l.to.clone(),
        zg: Some(l.zg),
        lg: None,
        rg: Some(l.rg),
        rg_pu: None,
        t: None,
        in_service: true,
    }
}

fn bus_exists(spec: &NetworkSpec, b: &str) -> bool {
    b == spec.grid.bus || spec.devices.iter().any(|d| d.bus == b) || spec.buses.iter().any(|x| x.name == b)
}

/// Removes the lines ending at `bus` if it no longer exists.
fn drop_orphan_lines(spec: &mut NetworkSpec, bus: &str) {
    if !bus_exists(spec, bus) {
        spec.lines.retain(|l| l.from != bus && l.to != bus);
    }
}

fn check_new_name(taken: bool, kind: &str, name: &str, field: String) -> Result<(), EditError> {
    if taken {
        Err(err(EditErrorKind::Duplicate, field, format!("the name \"{name}\" is taken by another {kind}")))
    } else {
        Ok(())
    }
}

/// The edit on a copy (the caller checks the result).
fn apply_to(spec: &mut NetworkSpec, edit: &Edit) -> Result<(), EditError> {
    match edit {
        Edit::AddDevice(nd) => {
            let field = format!("devices.{}.name", nd.name);
            check_new_name(spec.device(&nd.name).is_some(), "device", &nd.name, field)?;
            let sc = preset(&nd.preset, nd.mode)
                .map_err(|e| from_model(&e, spec, &format!("devices.{}.preset", nd.name)))?;
            if let Some(l) = &nd.connect {
                check_new_name(spec.line(&l.name).is_some(), "line", &l.name, format!("lines.{}.name", l.name))?;
            }
            if let Some(other) = spec.devices.iter().find(|d| d.bus == nd.bus) {
                let taken = P::BusTaken { bus: nd.bus.clone(), holder: other.name.clone() };
                return Err(err(EditErrorKind::Duplicate, format!("devices.{}.bus", nd.name), taken.to_string()));
            }
            let machine = nd.machine.map(|kind| {
                let (p, q) = match nd.op {
                    OpSpec::PQ { p, q } => (p, q),
                    OpSpec::PV { p, .. } => (p, 0.0),
                };
                MachineSpec::default_of(kind, MachineOp::PQ { p, q })
            });
            if machine.is_some() && !spec.buses.iter().any(|b| b.name == nd.bus) {
                // A machine draws its current from a shunt bus (MODEL.md
                // section 13): SimplusGT's default shunt.
                spec.buses.push(BusSpec {
                    name: nd.bus.clone(),
                    g_pu: Some(0.0),
                    b_pu: Some(1e-5),
                    ..BusSpec::default()
                });
            }
            spec.devices.push(DeviceSpec {
                name: nd.name.clone(),
                bus: nd.bus.clone(),
                mode: nd.mode,
                s: Some(nd.s),
                s_ref: nd.s_ref,
                filter: sc.filter,
                ctrl: sc.ctrl,
                delay: sc.delay,
                op: nd.op,
                in_service: true,
                machine,
            });
            if let Some(l) = &nd.connect {
                spec.lines.push(new_line(l));
            }
        }
        Edit::RemoveDevice(name) => {
            let k = spec
                .devices
                .iter()
                .position(|d| &d.name == name)
                .ok_or_else(|| unknown_name("device", name, format!("devices.{name}")))?;
            let d = spec.devices.remove(k);
            drop_orphan_lines(spec, &d.bus);
        }
        Edit::AddLine(l) => {
            check_new_name(spec.line(&l.name).is_some(), "line", &l.name, format!("lines.{}.name", l.name))?;
            spec.lines.push(new_line(l));
        }
        Edit::RemoveLine(name) => {
            let k = spec
                .lines
                .iter()
                .position(|l| &l.name == name)
                .ok_or_else(|| unknown_name("line", name, format!("lines.{name}")))?;
            spec.lines.remove(k);
        }
        Edit::AddBus { name, c, g, connect } => {
            let taken = bus_exists(spec, name);
            check_new_name(taken, "bus", name, format!("buses.{name}.name"))?;
            spec.buses.push(BusSpec { name: name.clone(), c: *c, g: *g, ..BusSpec::default() });
            if let Some(l) = connect {
                check_new_name(spec.line(&l.name).is_some(), "line", &l.name, format!("lines.{}.name", l.name))?;
                spec.lines.push(new_line(l));
            }
        }
        Edit::RemoveBus(name) => {
            let k = spec
                .buses
                .iter()
                .position(|b| &b.name == name)
                .ok_or_else(|| unknown_name("bus", name, format!("buses.{name}")))?;
            spec.buses.remove(k);
            drop_orphan_lines(spec, name);
        }
        Edit::Set { path, value } => {
            if !value.is_finite() {
                return Err(err(EditErrorKind::NotANumber, path.clone(), format!("{path}: {value} is not a number")));
            }
            let probe = spec.clone();
            let slot = spec.param_mut(path).map_err(|e| from_model(&e, &probe, path))?;
            *slot = *value;
        }
        Edit::SetText { path, text } => {
            let value = parse_number(text, path)?;
            return apply_to(spec, &Edit::Set { path: path.clone(), value });
        }
        Edit::SetOp { device, op } => {
            let d = spec
                .devices
                .iter_mut()
                .find(|d| &d.name == device)
                .ok_or_else(|| unknown_name("device", device, format!("devices.{device}")))?;
            if d.machine.is_some() {
                // A SimplusGT device's op is set through its own rows.
                return Err(err(EditErrorKind::Invalid, format!("devices.{device}.op"), NOT_AN_INVERTER));
            }
            d.op = *op;
        }
        Edit::SetMode { device, mode } => {
            let d = spec
                .devices
                .iter_mut()
                .find(|d| &d.name == device)
                .ok_or_else(|| unknown_name("device", device, format!("devices.{device}")))?;
            if d.machine.is_some() {
                return Err(err(EditErrorKind::Invalid, format!("devices.{device}.mode"), NOT_AN_INVERTER));
            }
            d.mode = *mode;
        }
        Edit::InService { element, name, on } => {
            let field = format!("{}.{name}", group(*element));
            let slot = match element {
                Element::Device => spec.devices.iter_mut().find(|d| &d.name == name).map(|d| &mut d.in_service),
                Element::Line => spec.lines.iter_mut().find(|l| &l.name == name).map(|l| &mut l.in_service),
                Element::Bus => {
                    return Err(err(EditErrorKind::Invalid, field, "a bus has no service flag (take its lines out)"))
                }
            };
            *slot.ok_or_else(|| unknown_name(element.noun(), name, field))? = *on;
        }
        Edit::Rename { element, from, to } => rename(spec, *element, from, to)?,
    }
    Ok(())
}

fn rename(spec: &mut NetworkSpec, element: Element, from: &str, to: &str) -> Result<(), EditError> {
    let field = format!("{}.{from}.name", group(element));
    if from == to {
        return Ok(());
    }
    let swap = |s: &mut String| {
        if s == from {
            *s = to.to_string();
        }
    };
    let repath = |p: &mut String, g: &str| {
        let head = format!("{g}.{from}.");
        if let Some(rest) = p.strip_prefix(&head) {
            *p = format!("{g}.{to}.{rest}");
        }
    };
    match element {
        Element::Device => {
            check_new_name(spec.device(to).is_some(), "device", to, field.clone())?;
            let d =
                spec.devices.iter_mut().find(|d| d.name == from).ok_or_else(|| unknown_name("device", from, field))?;
            d.name = to.to_string();
            if let Some(p) = spec.step.as_mut().and_then(|s| s.param.as_mut()) {
                repath(p, "devices");
            }
        }
        Element::Line => {
            check_new_name(spec.line(to).is_some(), "line", to, field.clone())?;
            let l = spec.lines.iter_mut().find(|l| l.name == from).ok_or_else(|| unknown_name("line", from, field))?;
            l.name = to.to_string();
            if let Some(st) = spec.step.as_mut() {
                if let Some(t) = st.trip.as_mut() {
                    swap(t);
                }
                if let Some(p) = st.param.as_mut() {
                    repath(p, "lines");
                }
            }
        }
        Element::Bus => {
            if !bus_exists(spec, from) {
                return Err(unknown_name("bus", from, field));
            }
            check_new_name(bus_exists(spec, to), "bus", to, field)?;
            swap(&mut spec.grid.bus);
            spec.buses.iter_mut().for_each(|b| swap(&mut b.name));
            spec.devices.iter_mut().for_each(|d| swap(&mut d.bus));
            for l in &mut spec.lines {
                swap(&mut l.from);
                swap(&mut l.to);
            }
            if let Some(p) = spec.step.as_mut().and_then(|s| s.param.as_mut()) {
                repath(p, "buses");
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(name: &str, from: &str, to: &str, zg: f64) -> NewLine {
        NewLine { name: name.into(), from: from.into(), to: to.into(), zg, rg: 0.05 }
    }

    fn gfm(name: &str, bus: &str, connect: Option<NewLine>) -> NewDevice {
        NewDevice {
            name: name.into(),
            bus: bus.into(),
            mode: Mode::GFM,
            s: 1000.0,
            s_ref: None,
            op: OpSpec::PQ { p: 0.0, q: 0.0 },
            preset: "paper-demo".into(),
            connect,
            machine: None,
        }
    }

    fn feeder() -> NetworkEditor {
        NetworkEditor::from_preset("net-feeder").unwrap()
    }

    fn rejects(ed: &mut NetworkEditor, e: Edit) -> EditError {
        let before = ed.spec().clone();
        let x = ed.apply(&e).expect_err("rejected");
        assert_eq!(ed.spec(), &before, "state kept");
        x
    }

    #[test]
    fn an_infeasible_point_names_the_edited_device_else_every_device_in_service() {
        let ed = feeder();
        let spec = ed.spec();
        let e = ModelError::Infeasible { reason: "beyond the static transfer limit".into() };
        let x = from_model(&e, spec, "devices.gfl.op.P");
        assert_eq!(x.kind, EditErrorKind::Infeasible { devices: vec!["gfl".into()] });
        assert_eq!(x.field, "devices.gfl.op.P");
        let e = ModelError::NoEquilibrium { reason: "Newton did not converge".into() };
        let x = from_model(&e, spec, "lines.L1.Zg");
        let all: Vec<String> = spec.devices.iter().filter(|d| d.in_service).map(|d| d.name.clone()).collect();
        assert!(!all.is_empty());
        assert_eq!(x.kind, EditErrorKind::Infeasible { devices: all });
    }

    #[test]
    fn letters_in_a_number_box_name_the_field() {
        let mut ed = feeder();
        let x = rejects(&mut ed, Edit::SetText { path: "devices.gfm.S".into(), text: "abc".into() });
        assert_eq!((x.kind.clone(), x.field.as_str()), (EditErrorKind::NotANumber, "devices.gfm.S"));
        assert!(x.message.contains("\"abc\" is not a number"), "{x}");
        for bad in ["", " ", "1.2.3", "inf", "NaN", "0x10", "5 kVA"] {
            assert!(parse_number(bad, "f").is_err(), "{bad}");
        }
        assert_eq!(parse_number(" 1e-5 ", "f").unwrap(), 1e-5);
        assert_eq!(parse_number("0,5", "f").unwrap(), 0.5);
        ed.apply(&Edit::SetText { path: "devices.gfm.S".into(), text: "1200".into() }).unwrap();
        assert_eq!(ed.spec().get_param("devices.gfm.S").unwrap(), 1200.0);
    }

    #[test]
    fn an_unknown_bus_names_the_line_end() {
        let mut ed = feeder();
        let x = rejects(&mut ed, Edit::AddLine(line("L9", "B1", "nowhere", 0.1)));
        assert_eq!((x.kind.clone(), x.field.as_str()), (EditErrorKind::UnknownBus, "lines.L9.to"));
        assert!(x.message.contains("unknown bus \"nowhere\""), "{x}");
    }

    #[test]
    fn an_island_names_its_buses() {
        let mut ed = feeder();
        let x = rejects(&mut ed, Edit::InService { element: Element::Line, name: "Lfeed".into(), on: false });
        match &x.kind {
            EditErrorKind::Island { buses } => assert_eq!(buses, &["B1", "B2", "B0"]),
            k => panic!("{k:?}: {x}"),
        }
        // A device on a new bus with no line to it.
        let x = rejects(&mut ed, Edit::AddDevice(gfm("g2", "B7", None)));
        assert_eq!(x.kind, EditErrorKind::Island { buses: vec!["B7".into()] });
        assert_eq!(x.field, "devices.g2.bus");
    }

    #[test]
    fn an_infeasible_power_flow_names_the_device() {
        let mut ed = feeder();
        let x = rejects(&mut ed, Edit::Set { path: "devices.gfl.op.P".into(), value: 1.9 });
        match &x.kind {
            EditErrorKind::Infeasible { devices } => assert!(devices.contains(&"gfl".to_string()), "{x}"),
            k => panic!("{k:?}: {x}"),
        }
        assert_eq!(x.field, "devices.gfl.op.P");
        assert!(x.message.contains("gfl"), "{x}");
    }

    #[test]
    fn duplicates_and_out_of_range_values_are_typed() {
        let mut ed = feeder();
        let x = rejects(&mut ed, Edit::AddDevice(gfm("gfl", "B5", Some(line("L5", "B5", "B0", 0.1)))));
        assert_eq!((x.kind.clone(), x.field.as_str()), (EditErrorKind::Duplicate, "devices.gfl.name"));
        let x = rejects(&mut ed, Edit::AddDevice(gfm("g5", "B1", None)));
        assert_eq!((x.kind.clone(), x.field.as_str()), (EditErrorKind::Duplicate, "devices.g5.bus"), "{x}");
        let x = rejects(&mut ed, Edit::Rename { element: Element::Line, from: "L1".into(), to: "L2".into() });
        assert_eq!(x.kind, EditErrorKind::Duplicate);
        let x = rejects(&mut ed, Edit::Set { path: "lines.L1.Zg".into(), value: -0.1 });
        assert_eq!((x.kind.clone(), x.field.as_str()), (EditErrorKind::OutOfRange, "lines.L1.Zg"));
        let x = rejects(&mut ed, Edit::Set { path: "devices.gfm.ctrl.kpx".into(), value: 1.0 });
        assert_eq!(x.kind, EditErrorKind::UnknownName);
        let x = rejects(
            &mut ed,
            Edit::AddBus { name: "F".into(), c: 0.0, g: 0.0, connect: Some(line("LF", "F", "B0", 0.1)) },
        );
        assert_eq!((x.kind.clone(), x.field.as_str()), (EditErrorKind::Invalid, "buses.F.C"), "{x}");
        let x = rejects(&mut ed, Edit::Set { path: "devices.gfm.S".into(), value: f64::NAN });
        assert_eq!(x.kind, EditErrorKind::NotANumber);
        let x = rejects(&mut ed, Edit::RemoveDevice("ghost".into()));
        assert_eq!(x.kind, EditErrorKind::UnknownName);
    }

    #[test]
    fn renames_follow_every_reference() {
        let mut ed = feeder();
        ed.apply(&Edit::Rename { element: Element::Bus, from: "B0".into(), to: "hub".into() }).unwrap();
        ed.apply(&Edit::Rename { element: Element::Line, from: "Lfeed".into(), to: "feed".into() }).unwrap();
        ed.apply(&Edit::Rename { element: Element::Device, from: "gfm".into(), to: "former".into() }).unwrap();
        let s = ed.spec();
        assert_eq!(s.line("feed").unwrap().from, "hub");
        assert_eq!(s.step.as_ref().unwrap().param.as_deref(), Some("lines.feed.Zg"));
        assert!(s.buses.iter().any(|b| b.name == "hub") && s.device("former").is_some());
        // The same network: the same operating point.
        let before = feeder().operating_point().unwrap().devices[0].terminal;
        assert_eq!(ed.operating_point().unwrap().devices[0].terminal, before);
    }

    #[test]
    fn removing_a_device_takes_its_lines_and_the_empty_network_is_valid() {
        let mut ed = feeder();
        ed.apply(&Edit::RemoveDevice("gfm".into())).unwrap();
        assert!(ed.spec().line("L2").is_none() && ed.spec().lines.len() == 2);
        ed.apply(&Edit::RemoveDevice("gfl".into())).unwrap();
        // B0 (floating) still has states.
        assert!(ed.operating_point().is_some());
        ed.apply(&Edit::RemoveBus("B0".into())).unwrap();
        assert!(ed.spec().lines.is_empty() && ed.operating_point().is_none());
        let all_or_none =
            [Edit::AddBus { name: "X".into(), c: 1e-5, g: 0.0, connect: None }, Edit::RemoveLine("nope".into())];
        assert!(ed.apply_all(&all_or_none).is_err());
        assert!(ed.spec().buses.is_empty());
    }
}
