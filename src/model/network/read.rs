//! Reading a network file: parsing by deserialisation (unknown keys are
//! errors naming their path, e.g. `devices[1].ctrl.kpx`), preset expansion
//! (a device block may start from a preset, `"preset": "paper-demo"`, whose
//! filter, controller, delay and operating point the block's own keys
//! override; `op` replaces), then the whole check: parts and topology
//! ([`super::validate`]), the step and the run length. Checks name the key
//! by parameter path (`devices.inv2.ctrl.kpv`, `lines.L1.to`).

use super::machine::{MachineKind, MachineSpec};
use super::spec::{BusSpec, DeviceSpec, GridSpec, LineSpec, NetStepSpec, NetworkSpec};
use crate::model::error::{ModelError, NetworkProblem as P};
use crate::model::mode::Mode;
use crate::model::presets::preset;
use crate::model::scenario::{BaseSpec, Scenario, SimSpec};
use crate::model::simplus;
use serde::Deserialize;
use serde_json::Value;

/// The file's top level; device blocks are read one by one (a SimplusGT
/// kind's block is not the inverter's).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawNetwork {
    #[serde(default)]
    base: BaseSpec,
    #[serde(default)]
    grid: Option<GridSpec>,
    #[serde(default)]
    buses: Vec<BusSpec>,
    devices: Vec<Value>,
    #[serde(default)]
    lines: Vec<LineSpec>,
    #[serde(default)]
    step: Option<NetStepSpec>,
    #[serde(default)]
    sim: SimSpec,
}

fn parse_error<E: std::fmt::Display>(prefix: &str, e: serde_path_to_error::Error<E>) -> ModelError {
    let inner = e.path().to_string();
    let path = match (prefix.is_empty(), inner.as_str()) {
        (true, _) => inner,
        (false, "." | "") => prefix.to_string(),
        (false, _) => format!("{prefix}.{inner}"),
    };
    ModelError::Parse { path, message: e.into_inner().to_string() }
}

/// Device block `i`: a SimplusGT kind (`"kind"`) or the paper's inverter.
fn read_device(v: Value, i: usize) -> Result<DeviceSpec, ModelError> {
    let kind = v.get("kind").cloned();
    let Some(kind) = kind else {
        return serde_path_to_error::deserialize(v).map_err(|e| parse_error(&format!("devices[{i}]"), e));
    };
    let key = format!("devices[{i}].kind");
    let word = kind.as_str().unwrap_or_default();
    let kind = MachineKind::from_word(word)
        .ok_or_else(|| ModelError::network(&key, P::UnknownKind { kind: kind.to_string().trim_matches('"').into() }))?;
    let Value::Object(mut obj) = v else { unreachable!("a value with a key is an object") };
    obj.remove("kind");
    let text = |obj: &mut serde_json::Map<String, Value>, k: &str| -> Result<String, ModelError> {
        match obj.remove(k) {
            Some(Value::String(s)) => Ok(s),
            Some(other) => Err(ModelError::Parse {
                path: format!("devices[{i}].{k}"),
                message: format!("expected a string, got {other}"),
            }),
            None => Err(ModelError::Parse { path: format!("devices[{i}]"), message: format!("missing field `{k}`") }),
        }
    };
    let name = text(&mut obj, "name")?;
    let bus = text(&mut obj, "bus")?;
    let in_service = match obj.remove("in_service") {
        None => true,
        Some(Value::Bool(b)) => b,
        Some(other) => {
            return Err(ModelError::Parse {
                path: format!("devices[{i}].in_service"),
                message: format!("expected true or false, got {other}"),
            })
        }
    };
    let machine = MachineSpec::read(kind, &obj, i)?;
    Ok(DeviceSpec { in_service, machine: Some(machine), ..DeviceSpec::inverter(name, bus) })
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
        if obj.contains_key("kind") {
            // A SimplusGT kind takes no preset: its reader names the key.
            continue;
        }
        let Some(p) = obj.remove("preset") else { continue };
        let key = format!("devices[{i}].preset");
        let name = p.as_str().ok_or_else(|| ModelError::network(&key, P::PresetNotAName))?;
        let sc = preset(name, Mode::GFL).map_err(|e| ModelError::network(&key, P::Preset(Box::new(e))))?;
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
    /// A SimplusGT `UserData` file is converted first ([`simplus`]); an
    /// Excel workbook read as text is refused.
    pub fn from_json(text: &str) -> Result<NetworkSpec, ModelError> {
        simplus::refuse_excel("file", text.as_bytes())?;
        let mut v: Value = serde_json::from_str(text)
            .map_err(|e| ModelError::Parse { path: String::new(), message: e.to_string() })?;
        if simplus::is_simplus(&v) {
            v = simplus::to_network(&v)?;
        }
        NetworkSpec::from_value(v, text)
    }

    /// Whether a JSON text is a network file (an object with `devices`) or
    /// a SimplusGT `UserData` file.
    pub fn is_network_json(text: &str) -> bool {
        serde_json::from_str::<Value>(text).ok().is_some_and(|v| v.get("devices").is_some() || simplus::is_simplus(&v))
    }

    /// A parsed network file (or a single-device file, `text` being its
    /// text), validated.
    pub fn from_value(mut v: Value, text: &str) -> Result<NetworkSpec, ModelError> {
        if v.get("devices").is_none() {
            return Ok(NetworkSpec::from_single(&Scenario::from_json(text)?));
        }
        expand_presets(&mut v)?;
        let raw: RawNetwork = serde_path_to_error::deserialize(v).map_err(|e| parse_error("", e))?;
        let devices =
            raw.devices.into_iter().enumerate().map(|(i, d)| read_device(d, i)).collect::<Result<Vec<_>, _>>()?;
        let slacks: Vec<&DeviceSpec> =
            devices.iter().filter(|d| d.machine.as_ref().is_some_and(|m| m.op.is_slack())).collect();
        if let [first, second, ..] = slacks.as_slice() {
            return Err(ModelError::network(
                format!("devices.{}.op", second.name),
                P::TwoSlacks { first: first.name.clone(), second: second.name.clone() },
            ));
        }
        if let (Some(slack), Some(g)) = (slacks.first(), &raw.grid) {
            return Err(ModelError::network(
                "grid",
                P::GridWithSlack { grid: g.bus.clone(), slack: slack.name.clone() },
            ));
        }
        let spec = NetworkSpec {
            base: raw.base,
            grid: raw.grid.unwrap_or_default(),
            buses: raw.buses,
            devices,
            lines: raw.lines,
            step: raw.step,
            sim: raw.sim,
        };
        spec.validate()?;
        Ok(spec)
    }

    /// Checks names, references, ranges, the topology and the step,
    /// naming the key.
    pub fn validate(&self) -> Result<(), ModelError> {
        self.validate_network()?;
        self.validate_step()?;
        let sim = Scenario { sim: self.sim.clone(), ..Scenario::default() };
        sim.validate()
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
                    self.with_param(p, v).map_err(|e| ModelError::network("step.param", P::StepParam(Box::new(e))))?;
                }
                (None, None, Some(t)) => {
                    if self.line(t).is_none() {
                        return Err(ModelError::network("step.trip", P::UnknownLine { line: t.clone() }));
                    }
                }
                _ => return Err(ModelError::network("step", P::StepShape)),
            }
        }
        Ok(())
    }
}
