//! The network scenario file (MODEL.md section 12): named buses, RL lines
//! between any two of them, one device per bus, an infinite bus. The
//! single-device file of section 9 stays valid and reads as the one-device
//! network `inv` at bus `pcc` behind line `line` to `grid`.
//!
//! This file holds the types and what follows from them alone; reading a
//! file is [`super::read`], the checks are [`super::validate`] (parts and
//! topology) and [`super::read`] (the step), parameter paths
//! [`super::path`].

use crate::model::mode::Mode;
use crate::model::scenario::{
    de_mode, de_op, ser_mode, BaseSpec, CtrlSpec, DelaySpec, FilterSpec, OpSpec, Scenario, SimSpec,
};
use serde::{Deserialize, Serialize};

/// Device, bus and line names of the single-device network.
pub const SINGLE_DEVICE: &str = "inv";
/// The PCC bus of the single-device network.
pub const SINGLE_BUS: &str = "pcc";
/// The line of the single-device network.
pub const SINGLE_LINE: &str = "line";

/// A whole network scenario.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NetworkSpec {
    /// System base (voltage level, Sbase for line pu values, f0); shared by
    /// every device.
    #[serde(default)]
    pub base: BaseSpec,
    /// The infinite bus.
    #[serde(default)]
    pub grid: GridSpec,
    /// Floating buses (shunt `C` required) and shunt conductances of device
    /// buses.
    #[serde(default)]
    pub buses: Vec<BusSpec>,
    /// The inverters, at most one per bus.
    pub devices: Vec<DeviceSpec>,
    /// RL lines, current positive from -> to.
    #[serde(default)]
    pub lines: Vec<LineSpec>,
    /// The disturbance of a time-domain run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step: Option<NetStepSpec>,
    /// Run length.
    #[serde(default)]
    pub sim: SimSpec,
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

/// A bus with a shunt: a floating bus (no device; `C > 0` required) or a
/// device bus with a resistive load `G`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BusSpec {
    pub name: String,
    /// Shunt capacitance, F (floating buses only).
    #[serde(rename = "C", default)]
    pub c: f64,
    /// Shunt conductance, S.
    #[serde(rename = "G", default)]
    pub g: f64,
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
    /// `false`: the line carries nothing and has no states.
    #[serde(default = "yes", skip_serializing_if = "is_true")]
    pub in_service: bool,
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
            }],
            lines: vec![LineSpec {
                name: SINGLE_LINE.into(),
                from: SINGLE_BUS.into(),
                to: GridSpec::default().bus,
                zg: if sc.lg.is_none() { Some(sc.zg) } else { None },
                lg: sc.lg,
                rg: if sc.rg_pu.is_none() { Some(sc.rg) } else { None },
                rg_pu: sc.rg_pu,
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
