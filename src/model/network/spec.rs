//! The network scenario file (MODEL.md section 12): named buses, RL lines
//! between any two of them, one device per bus, an infinite bus. The
//! single-device file of section 9 stays valid and reads as the one-device
//! network `inv` at bus `pcc` behind line `line` to `grid`.
//!
//! Parsing is by deserialisation (unknown keys are errors naming their
//! path, e.g. `devices[1].ctrl.kpx`); a device block may start from a
//! preset (`"preset": "paper-demo"`) whose filter, controller, delay and
//! operating point the block's own keys override (`op` replaces). Range
//! and consistency checks then name the key by parameter path
//! (`devices.inv2.ctrl.kpv`, `lines.L1.to`).

use crate::model::error::ModelError;
use crate::model::mode::Mode;
use crate::model::presets::preset;
use crate::model::scenario::{
    de_mode, de_op, ser_mode, BaseSpec, CtrlSpec, DelaySpec, FilterSpec, OpSpec, Scenario, SimSpec,
};
use serde::{Deserialize, Serialize};
use serde_json::Value;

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

fn net_err(key: impl Into<String>, message: impl Into<String>) -> ModelError {
    ModelError::Network { key: key.into(), message: message.into() }
}

/// Deep merge of `over` onto `base` (objects merge key by key; anything
/// else replaces).
fn merge(base: &mut Value, over: Value) {
    match (base, over) {
        (Value::Object(b), Value::Object(o)) => {
            for (k, v) in o {
                match b.get_mut(&k) {
                    Some(slot) if k != "op" => merge(slot, v),
                    _ => {
                        b.insert(k, v);
                    }
                }
            }
        }
        (slot, v) => *slot = v,
    }
}

/// Replaces `"preset"` in each device block by the preset's filter,
/// controller, delay and operating point, the block's keys on top.
fn expand_presets(v: &mut Value) -> Result<(), ModelError> {
    let Some(devs) = v.get_mut("devices").and_then(|d| d.as_array_mut()) else { return Ok(()) };
    for (i, dev) in devs.iter_mut().enumerate() {
        let Some(obj) = dev.as_object_mut() else { continue };
        let Some(p) = obj.remove("preset") else { continue };
        let key = format!("devices[{i}].preset");
        let name = p.as_str().ok_or_else(|| net_err(&key, "expected a preset name (a string)"))?;
        let sc = preset(name, Mode::GFL).map_err(|e| net_err(&key, e.to_string()))?;
        let mut base = serde_json::json!({
            "filter": sc.filter, "ctrl": sc.ctrl, "delay": sc.delay, "op": sc.op,
        });
        merge(&mut base, Value::Object(std::mem::take(obj)));
        *dev = base;
    }
    Ok(())
}

impl NetworkSpec {
    /// Parses a network file, or a single-device file (no `devices` key) as
    /// its one-device network, and validates it.
    pub fn from_json(text: &str) -> Result<NetworkSpec, ModelError> {
        let v: Value = serde_json::from_str(text)
            .map_err(|e| ModelError::Parse { path: String::new(), message: e.to_string() })?;
        NetworkSpec::from_value(v, text)
    }

    /// Whether a JSON text is a network file (an object with `devices`).
    pub fn is_network_json(text: &str) -> bool {
        serde_json::from_str::<Value>(text).ok().is_some_and(|v| v.get("devices").is_some())
    }

    fn from_value(mut v: Value, text: &str) -> Result<NetworkSpec, ModelError> {
        if v.get("devices").is_none() {
            return Ok(NetworkSpec::from_single(&Scenario::from_json(text)?));
        }
        expand_presets(&mut v)?;
        let spec: NetworkSpec = serde_path_to_error::deserialize(v).map_err(|e| {
            let path = e.path().to_string();
            ModelError::Parse { path, message: e.into_inner().to_string() }
        })?;
        spec.validate()?;
        Ok(spec)
    }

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

    /// Checks names, references, ranges, the topology and the step,
    /// naming the key.
    pub fn validate(&self) -> Result<(), ModelError> {
        self.validate_network()?;
        self.validate_step()?;
        let sim = Scenario { sim: self.sim.clone(), ..Scenario::default() };
        sim.validate()
    }

    /// Names, references and ranges of every part.
    fn validate_parts(&self) -> Result<(), ModelError> {
        let base_sc = Scenario { base: self.base.clone(), ..Scenario::default() };
        base_sc.validate()?;
        let gv = self.grid.v;
        if !(gv.is_finite() && gv > 0.1 && gv <= 3.0) {
            return Err(ModelError::OutOfRange {
                key: "grid.V".into(),
                value: gv,
                expected: "between 0.1 and 3 pu".into(),
            });
        }
        let grid = self.grid.bus.as_str();
        let name_ok = |key: String, n: &str| -> Result<(), ModelError> {
            if n.trim().is_empty() || n.len() > 64 || n.contains('.') {
                Err(net_err(key, format!("\"{n}\" is not a usable name (1 to 64 characters, no '.')")))
            } else {
                Ok(())
            }
        };
        name_ok("grid.bus".into(), grid)?;
        let mut seen: Vec<&str> = vec![];
        for (i, d) in self.devices.iter().enumerate() {
            name_ok(format!("devices[{i}].name"), &d.name)?;
            if seen.contains(&d.name.as_str()) {
                return Err(net_err(format!("devices[{i}].name"), format!("duplicate device name \"{}\"", d.name)));
            }
            seen.push(&d.name);
        }
        let mut seen_lines: Vec<&str> = vec![];
        for (i, l) in self.lines.iter().enumerate() {
            name_ok(format!("lines[{i}].name"), &l.name)?;
            if seen_lines.contains(&l.name.as_str()) {
                return Err(net_err(format!("lines[{i}].name"), format!("duplicate line name \"{}\"", l.name)));
            }
            seen_lines.push(&l.name);
        }
        let mut seen_buses: Vec<&str> = vec![];
        for (i, b) in self.buses.iter().enumerate() {
            name_ok(format!("buses[{i}].name"), &b.name)?;
            if b.name == grid {
                return Err(net_err(
                    format!("buses[{i}].name"),
                    format!("\"{grid}\" is the grid bus; it takes no shunt"),
                ));
            }
            if seen_buses.contains(&b.name.as_str()) {
                return Err(net_err(format!("buses[{i}].name"), format!("duplicate bus name \"{}\"", b.name)));
            }
            seen_buses.push(&b.name);
            let key = format!("buses.{}", b.name);
            for (k, v, max) in [("C", b.c, 1.0), ("G", b.g, 1e6)] {
                if !(v.is_finite() && (0.0..=max).contains(&v)) {
                    return Err(ModelError::OutOfRange {
                        key: format!("{key}.{k}"),
                        value: v,
                        expected: format!(">= 0 and <= {max}"),
                    });
                }
            }
            let has_device = self.devices.iter().any(|d| d.bus == b.name);
            // A C at the bus of a device out of service makes that bus
            // floating; with the device in service its capacitor is Cf.
            if self.devices.iter().any(|d| d.bus == b.name && d.in_service) && b.c > 0.0 {
                return Err(net_err(
                    format!("{key}.C"),
                    "a bus with a device in service takes no shunt C (its capacitor is the device's filter.Cf); take the C out, or the device out of service",
                ));
            }
            if !has_device && !(b.c > 0.0) {
                return Err(net_err(
                    format!("{key}.C"),
                    "a bus without a device is floating and needs a shunt C > 0 (F)",
                ));
            }
        }
        let dq = self.devices.first().map(|d| d.ctrl.dq);
        for d in &self.devices {
            let key = format!("devices.{}", d.name);
            if d.bus == grid {
                return Err(net_err(format!("{key}.bus"), format!("a device cannot sit on the grid bus \"{grid}\"")));
            }
            name_ok(format!("{key}.bus"), &d.bus)?;
            if let Some(other) = self.devices.iter().find(|o| o.bus == d.bus && o.name != d.name) {
                return Err(net_err(
                    format!("{key}.bus"),
                    format!("bus \"{}\" already holds device \"{}\" (at most one device per bus)", d.bus, other.name),
                ));
            }
            if dq != Some(d.ctrl.dq) {
                return Err(net_err(
                    format!("{key}.ctrl.dq"),
                    format!(
                        "\"{}\" differs from the first device's \"{}\": all devices share one dq convention",
                        d.ctrl.dq,
                        dq.map(|x| x.to_string()).unwrap_or_default()
                    ),
                ));
            }
            for (k, v) in [("S", d.s), ("S_ref", d.s_ref)] {
                if let Some(v) = v {
                    if !(v.is_finite() && v > 0.0 && v <= 1e10) {
                        return Err(ModelError::OutOfRange {
                            key: format!("{key}.{k}"),
                            value: v,
                            expected: "> 0 and <= 1e10 VA".into(),
                        });
                    }
                }
            }
            self.device_scenario(d).validate().map_err(|e| prefix(e, &key))?;
        }
        let known =
            |b: &str| b == grid || self.devices.iter().any(|d| d.bus == b) || self.buses.iter().any(|x| x.name == b);
        for l in &self.lines {
            let key = format!("lines.{}", l.name);
            for (end, b) in [("from", &l.from), ("to", &l.to)] {
                if !known(b) {
                    return Err(net_err(
                        format!("{key}.{end}"),
                        format!("unknown bus \"{b}\" (buses are the grid bus, device buses and buses[] entries)"),
                    ));
                }
            }
            if l.from == l.to {
                return Err(net_err(format!("{key}.to"), "a line needs two different buses"));
            }
            match (l.zg, l.lg) {
                (Some(_), Some(_)) => return Err(net_err(format!("{key}.Lg"), "give Zg or Lg, not both")),
                (None, None) => return Err(net_err(format!("{key}.Zg"), "a line needs Zg (pu) or Lg (H)")),
                (Some(z), None) => pos(&format!("{key}.Zg"), z, 100.0)?,
                (None, Some(lg)) => pos(&format!("{key}.Lg"), lg, 100.0)?,
            }
            match (l.rg, l.rg_pu) {
                (Some(_), Some(_)) => return Err(net_err(format!("{key}.Rg_pu"), "give Rg or Rg_pu, not both")),
                (Some(r), None) => nonneg(&format!("{key}.Rg"), r, 1e4)?,
                (None, Some(r)) => nonneg(&format!("{key}.Rg_pu"), r, 100.0)?,
                (None, None) => {}
            }
        }
        Ok(())
    }

    /// The checks of [`NetworkSpec::validate`] without the step: what a
    /// parameter change can break (a sweep runs it at every point).
    pub fn validate_network(&self) -> Result<(), ModelError> {
        self.validate_parts()?;
        super::resolve::topology(self)?;
        Ok(())
    }

    /// The step: a valid path and value, or a known line.
    fn validate_step(&self) -> Result<(), ModelError> {
        if let Some(st) = &self.step {
            if !(st.t.is_finite() && (0.0..=1e3).contains(&st.t)) {
                return Err(ModelError::OutOfRange {
                    key: "step.t".into(),
                    value: st.t,
                    expected: ">= 0 and <= 1000 s".into(),
                });
            }
            match (&st.param, st.to, &st.trip) {
                (Some(p), Some(v), None) => {
                    self.with_param(p, v).map_err(|e| net_err("step.param", e.to_string()))?;
                }
                (None, None, Some(t)) => {
                    if self.line(t).is_none() {
                        return Err(net_err("step.trip", format!("unknown line \"{t}\"")));
                    }
                }
                _ => return Err(net_err("step", "give {\"t\", \"param\", \"to\"} or {\"t\", \"trip\": LINE}")),
            }
        }
        Ok(())
    }
}

fn pos(key: &str, v: f64, max: f64) -> Result<(), ModelError> {
    if v.is_finite() && v > 0.0 && v <= max {
        Ok(())
    } else {
        Err(ModelError::OutOfRange { key: key.into(), value: v, expected: format!("> 0 and <= {max}") })
    }
}

fn nonneg(key: &str, v: f64, max: f64) -> Result<(), ModelError> {
    if v.is_finite() && (0.0..=max).contains(&v) {
        Ok(())
    } else {
        Err(ModelError::OutOfRange { key: key.into(), value: v, expected: format!(">= 0 and <= {max}") })
    }
}

/// Puts `devices.NAME.` in front of the key an error names.
pub(crate) fn prefix(e: ModelError, key: &str) -> ModelError {
    match e {
        ModelError::OutOfRange { key: k, value, expected } => {
            ModelError::OutOfRange { key: format!("{key}.{k}"), value, expected }
        }
        ModelError::UnknownChoice { key: k, value, allowed } => {
            ModelError::UnknownChoice { key: format!("{key}.{k}"), value, allowed }
        }
        ModelError::Parse { path, message } => ModelError::Parse { path: format!("{key}.{path}"), message },
        ModelError::Infeasible { reason } => ModelError::Infeasible { reason: format!("{key}: {reason}") },
        other => other,
    }
}
