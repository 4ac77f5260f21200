//! Reading a network file: parsing by deserialisation (unknown keys are
//! errors naming their path, e.g. `devices[1].ctrl.kpx`), preset expansion
//! (a device block may start from a preset, `"preset": "paper-demo"`, whose
//! filter, controller, delay and operating point the block's own keys
//! override; `op` replaces), then the whole check: parts and topology
//! ([`super::validate`]), the step and the run length. Checks name the key
//! by parameter path (`devices.inv2.ctrl.kpv`, `lines.L1.to`).

use super::spec::NetworkSpec;
use crate::model::error::{ModelError, NetworkProblem as P};
use crate::model::mode::Mode;
use crate::model::presets::preset;
use crate::model::scenario::Scenario;
use crate::model::simplus;
use serde_json::Value;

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
