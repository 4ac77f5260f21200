//! The network scenario file (MODEL.md section 12): named buses, RL lines
//! between any two of them, one device per bus, an infinite bus. The
//! single-device file of section 9 stays valid and reads as the one-device
//! network `inv` at bus `pcc` behind line `line` to `grid`.
//!
//! This file holds the types and what follows from them alone; reading a
//! file is [`super::read`], the checks are [`super::validate`] (parts and
//! topology) and [`super::read`] (the step), parameter paths
//! [`super::path`].

use super::machine::MachineSpec;
use crate::model::mode::Mode;
use crate::model::scenario::{
    de_mode, de_op, ser_mode, BaseSpec, CtrlSpec, DelaySpec, FilterSpec, OpSpec, Scenario, SimSpec,
};
use serde::{Deserialize, Serialize, Serializer};

/// Device, bus and line names of the single-device network.
pub const SINGLE_DEVICE: &str = "inv";
/// The PCC bus of the single-device network.
pub const SINGLE_BUS: &str = "pcc";
/// The line of the single-device network.
pub const SINGLE_LINE: &str = "line";

/// A whole network scenario. Read by [`NetworkSpec::from_json`] (device
/// blocks of a SimplusGT kind need more than a derive); written by its
/// `Serialize`, which omits `grid` when a device is the slack.
#[derive(Clone, Debug, PartialEq)]
pub struct NetworkSpec {
    /// System base (voltage level, Sbase for line pu values, f0); shared by
    /// every device.
    pub base: BaseSpec,
    /// The infinite bus (none when a device is the slack, see
    /// [`NetworkSpec::slack`]).
    pub grid: GridSpec,
    /// Floating buses (shunt `C` required), shunt buses of machines and
    /// shunt conductances of device buses.
    pub buses: Vec<BusSpec>,
    /// The devices, at most one per bus.
    pub devices: Vec<DeviceSpec>,
    /// RL lines, current positive from -> to.
    pub lines: Vec<LineSpec>,
    /// The disturbance of a time-domain run.
    pub step: Option<NetStepSpec>,
    /// Run length.
    pub sim: SimSpec,
}

/// A device block as the file holds it: the inverter's derived form, or a
/// SimplusGT kind's flat block.
struct DeviceOut<'a>(&'a DeviceSpec);

impl Serialize for DeviceOut<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let d = self.0;
        match &d.machine {
            None => d.serialize(s),
            Some(m) => {
                let mut obj = serde_json::Map::new();
                obj.insert("name".into(), d.name.clone().into());
                obj.insert("bus".into(), d.bus.clone().into());
                obj.insert("kind".into(), m.kind.word().into());
                m.to_entries(&mut obj);
                if !d.in_service {
                    obj.insert("in_service".into(), false.into());
                }
                serde_json::Value::Object(obj).serialize(s)
            }
        }
    }
}

impl Serialize for NetworkSpec {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut st = s.serialize_struct("NetworkSpec", 7)?;
        st.serialize_field("base", &self.base)?;
        if self.slack().is_none() {
            st.serialize_field("grid", &self.grid)?;
        }
        st.serialize_field("buses", &self.buses)?;
        let devices: Vec<DeviceOut> = self.devices.iter().map(DeviceOut).collect();
        st.serialize_field("devices", &devices)?;
        st.serialize_field("lines", &self.lines)?;
        if let Some(step) = &self.step {
            st.serialize_field("step", step)?;
        }
        st.serialize_field("sim", &self.sim)?;
        st.end()
    }
}

/// The infinite bus: its name and voltage (angle 0, the grid frame's D axis).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GridSpec {
    pub bus: String,
    /// Voltage magnitude, pu of the rated voltage.
    #[serde(rename = "V")]
    pub v: f64,
}

impl Default for GridSpec {
    fn default() -> Self {
        GridSpec { bus: "grid".into(), v: 1.0 }
    }
}

/// A bus with a shunt: a floating bus (no device; `C > 0` required), the
/// shunt bus of a machine (`C > 0` required) or a device bus with a
/// resistive load `G`. The shunt in SI (`C`, `G`) or in pu of the system
/// base (`G_pu`, `B_pu = W0 C Zbase`, SimplusGT's `wC`), not both.
#[derive(Clone, Debug, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BusSpec {
    pub name: String,
    /// Shunt capacitance, F.
    #[serde(rename = "C", default)]
    pub c: f64,
    /// Shunt conductance, S.
    #[serde(rename = "G", default)]
    pub g: f64,
    /// Shunt conductance, pu of the system base.
    #[serde(rename = "G_pu", default)]
    pub g_pu: Option<f64>,
    /// Shunt susceptance `W0 C` at f0, pu of the system base.
    #[serde(rename = "B_pu", default)]
    pub b_pu: Option<f64>,
}

impl BusSpec {
    /// Whether the shunt is given in pu (`G_pu` or `B_pu`).
    pub fn in_pu(&self) -> bool {
        self.g_pu.is_some() || self.b_pu.is_some()
    }

    /// Whether it has a shunt capacitance (`C > 0` or `B_pu > 0`).
    pub fn has_c(&self) -> bool {
        self.c > 0.0 || self.b_pu.is_some_and(|b| b > 0.0)
    }

    /// The shunt `(C, G)` in F and S, on a system base of `zbase` ohm and
    /// `w0` rad/s.
    pub fn shunt_si(&self, zbase: f64, w0: f64) -> (f64, f64) {
        if self.in_pu() {
            (self.b_pu.unwrap_or(0.0) / (w0 * zbase), self.g_pu.unwrap_or(0.0) / zbase)
        } else {
            (self.c, self.g)
        }
    }
}

impl Serialize for BusSpec {
    /// `{name, C, G}` as always, or `{name, G_pu, B_pu}` for a bus given in
    /// pu.
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(Some(3))?;
        m.serialize_entry("name", &self.name)?;
        if self.in_pu() {
            m.serialize_entry("G_pu", &self.g_pu.unwrap_or(0.0))?;
            m.serialize_entry("B_pu", &self.b_pu.unwrap_or(0.0))?;
        } else {
            m.serialize_entry("C", &self.c)?;
            m.serialize_entry("G", &self.g)?;
        }
        m.end()
    }
}

fn yes() -> bool {
    true
}

fn is_true(b: &bool) -> bool {
    *b
}

/// An RL line. `Zg` (pu reactance on the system base) or `Lg` (H); `Rg`
/// (ohm, default 0.33 as the single-device line) or `Rg_pu`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LineSpec {
    pub name: String,
    pub from: String,
    pub to: String,
    #[serde(rename = "Zg", default, skip_serializing_if = "Option::is_none")]
    pub zg: Option<f64>,
    #[serde(rename = "Lg", default, skip_serializing_if = "Option::is_none")]
    pub lg: Option<f64>,
    #[serde(rename = "Rg", default, skip_serializing_if = "Option::is_none")]
    pub rg: Option<f64>,
    #[serde(rename = "Rg_pu", default, skip_serializing_if = "Option::is_none")]
    pub rg_pu: Option<f64>,
    /// Off-nominal ratio at the FROM end (MODEL.md section 13; default 1):
    /// `L di/dt = v_from / T - v_to - (R + j w0 L) i`, the from bus sends
    /// `i / T`.
    #[serde(rename = "T", default, skip_serializing_if = "Option::is_none")]
    pub t: Option<f64>,
    /// `false`: the line carries nothing and has no states.
    #[serde(default = "yes", skip_serializing_if = "is_true")]
    pub in_service: bool,
}

impl LineSpec {
    /// The off-nominal ratio (1 unless given).
    pub fn ratio(&self) -> f64 {
        self.t.unwrap_or(1.0)
    }
}

/// Default line resistance, ohm (the single-device default of section 1).
pub const DEFAULT_RG: f64 = 0.33;

fn default_op() -> OpSpec {
    OpSpec::PQ { p: 0.5, q: 0.0 }
}

/// One inverter: the device of sections 3-4 with its own rating.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DeviceSpec {
    pub name: String,
    /// The bus its PCC (capacitor node) is.
    pub bus: String,
    #[serde(serialize_with = "ser_mode", deserialize_with = "de_mode")]
    pub mode: Mode,
    /// Rating, VA (default `base.Sbase`): the base of its pu gains, `op` and
    /// outputs.
    #[serde(rename = "S", default, skip_serializing_if = "Option::is_none")]
    pub s: Option<f64>,
    /// The rating its SI values are given at, VA (default `base.Sbase`);
    /// `S != S_ref` scales the design (MODEL.md section 12).
    #[serde(rename = "S_ref", default, skip_serializing_if = "Option::is_none")]
    pub s_ref: Option<f64>,
    #[serde(default)]
    pub filter: FilterSpec,
    #[serde(default)]
    pub ctrl: CtrlSpec,
    #[serde(default)]
    pub delay: DelaySpec,
    /// Power from its PCC into the network, pu of its own `S`: `{P, Q}` (a
    /// PQ bus) or `{P, V}` (a PV bus).
    #[serde(default = "default_op", deserialize_with = "de_op")]
    pub op: OpSpec,
    /// `false`: no states, no injection.
    #[serde(default = "yes", skip_serializing_if = "is_true")]
    pub in_service: bool,
    /// A SimplusGT apparatus (`"kind"` in the file) instead of the paper's
    /// inverter; then the inverter's fields above (`mode`, `S`, `S_ref`,
    /// `filter`, `ctrl`, `delay`, `op`) are not read and keep their
    /// defaults, and the machine's own `op` applies.
    #[serde(skip)]
    pub machine: Option<MachineSpec>,
}

/// The disturbance of a network run at `t`: a parameter path moved to `to`
/// (references frozen; an `op` step re-dispatches that device), or a line
/// switched out (`trip`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NetStepSpec {
    /// s.
    #[serde(default = "one")]
    pub t: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub param: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub to: Option<f64>,
    /// A line name.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trip: Option<String>,
}

fn one() -> f64 {
    1.0
}

impl DeviceSpec {
    /// The paper's inverter with every key at its default (mode GFL, the
    /// scenario defaults, `op {P 0.5, Q 0}`), in service.
    pub fn inverter(name: String, bus: String) -> DeviceSpec {
        DeviceSpec {
            name,
            bus,
            mode: Mode::GFL,
            s: None,
            s_ref: None,
            filter: FilterSpec::default(),
            ctrl: CtrlSpec::default(),
            delay: DelaySpec::default(),
            op: default_op(),
            in_service: true,
            machine: None,
        }
    }
}

impl NetworkSpec {
    /// The one-device network of a single-device scenario: device `inv` at
    /// bus `pcc`, line `line` from `pcc` to `grid` (same Zg or Lg, Rg or
    /// Rg_pu), rating `base.Sbase`, grid voltage 1 pu, the grid step as a
    /// step of `lines.line.Zg`.
    pub fn from_single(sc: &Scenario) -> NetworkSpec {
        NetworkSpec {
            base: sc.base.clone(),
            grid: GridSpec::default(),
            buses: vec![],
            devices: vec![DeviceSpec {
                name: SINGLE_DEVICE.into(),
                bus: SINGLE_BUS.into(),
                mode: sc.mode,
                s: None,
                s_ref: None,
                filter: sc.filter.clone(),
                ctrl: sc.ctrl.clone(),
                delay: sc.delay.clone(),
                op: sc.op,
                in_service: true,
                machine: None,
            }],
            lines: vec![LineSpec {
                name: SINGLE_LINE.into(),
                from: SINGLE_BUS.into(),
                to: GridSpec::default().bus,
                zg: if sc.lg.is_none() { Some(sc.zg) } else { None },
                lg: sc.lg,
                rg: if sc.rg_pu.is_none() { Some(sc.rg) } else { None },
                rg_pu: sc.rg_pu,
                t: None,
                in_service: true,
            }],
            step: Some(NetStepSpec {
                t: sc.step.t,
                param: Some(format!("lines.{SINGLE_LINE}.Zg")),
                to: Some(sc.step.zg_to),
                trip: None,
            }),
            sim: sc.sim.clone(),
        }
    }

    /// The scenario as pretty JSON (the format `from_json` reads).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a network always serialises")
    }

    /// The same JSON on one line: for the page's keys and job payloads,
    /// which are made on every input and never read by a person (about half
    /// the length of [`Self::to_json`]'s, and quicker to make and compare).
    pub fn compact_json(&self) -> String {
        serde_json::to_string(self).expect("a network always serialises")
    }

    /// The slack device, if any (a machine with `op {V, theta}`): then the
    /// network has no infinite bus.
    pub fn slack(&self) -> Option<&DeviceSpec> {
        self.devices.iter().find(|d| d.machine.as_ref().is_some_and(|m| m.op.is_slack()))
    }

    /// The bus the network's angle reference sits at: the infinite bus, or
    /// the slack device's bus.
    pub fn reference_bus(&self) -> &str {
        self.slack().map_or(self.grid.bus.as_str(), |d| d.bus.as_str())
    }

    /// The infinite bus's name, unless a device is the slack.
    pub fn grid_bus(&self) -> Option<&str> {
        if self.slack().is_some() {
            None
        } else {
            Some(&self.grid.bus)
        }
    }

    /// A device by name.
    pub fn device(&self, name: &str) -> Option<&DeviceSpec> {
        self.devices.iter().find(|d| d.name == name)
    }

    /// A line by name.
    pub fn line(&self, name: &str) -> Option<&LineSpec> {
        self.lines.iter().find(|l| l.name == name)
    }

    /// The rating of a device, VA.
    pub fn rating(&self, d: &DeviceSpec) -> f64 {
        d.s.unwrap_or(self.base.sbase)
    }

    /// The rating a device's SI values are given at, VA.
    pub fn rating_ref(&self, d: &DeviceSpec) -> f64 {
        d.s_ref.unwrap_or(self.base.sbase)
    }

    /// The device's own scenario (its mode, filter, controller, delay and
    /// op on its own base `S`), before rating scaling. The line keys are
    /// placeholders: a network device has no line of its own.
    pub fn device_scenario(&self, d: &DeviceSpec) -> Scenario {
        Scenario {
            mode: d.mode,
            base: BaseSpec { sbase: self.rating(d), ..self.base.clone() },
            filter: d.filter.clone(),
            ctrl: d.ctrl.clone(),
            delay: d.delay.clone(),
            op: d.op,
            ..Scenario::default()
        }
    }
}
