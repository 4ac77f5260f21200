//! The file form of SimplusGT's apparatus in a network (MODEL.md section
//! 13, the network format of issue 19): a device block with `"kind"`
//! (`SG`, `SGT_GFM`, `SGT_GFL`) holds its parameters flat under
//! SimplusGT's names, pu on the system base, and an `op` that may make it
//! the slack (`{V, theta}`, theta in degrees). Reading a block names the
//! offending key by its path in the file (`devices[2].Dx`); a missing
//! parameter takes the value of SimplusGT's default case.

use crate::model::apparatus::MachineParams;
use crate::model::error::{ModelError, NetworkProblem};
use serde_json::{Map, Value};

/// Which SimplusGT apparatus a device block describes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MachineKind {
    /// Synchronous machine (SimplusGT Type 0).
    Sg,
    /// Droop grid-forming inverter with an LCL filter (Type 20).
    Gfm,
    /// Grid-following inverter with a DC link (Type 10).
    Gfl,
}

/// Every kind, in the order the messages list them.
pub const MACHINE_KINDS: [MachineKind; 3] = [MachineKind::Sg, MachineKind::Gfm, MachineKind::Gfl];

impl MachineKind {
    /// Its word in the file (`"kind"`).
    pub fn word(self) -> &'static str {
        match self {
            MachineKind::Sg => "SG",
            MachineKind::Gfm => "SGT_GFM",
            MachineKind::Gfl => "SGT_GFL",
        }
    }

    /// The kind a file word names.
    pub fn from_word(w: &str) -> Option<MachineKind> {
        MACHINE_KINDS.into_iter().find(|k| k.word() == w)
    }

    /// Its parameters, in file order, with the default case's values
    /// (MODEL.md section 13: the bus-1/2 SG, the bus-3 GFM, the bus-4 GFL).
    pub fn keys(self) -> &'static [(&'static str, f64)] {
        match self {
            MachineKind::Sg => &[("J", 3.5), ("D", 1.0), ("wL", 0.05), ("R", 0.01)],
            MachineKind::Gfm => &[
                ("wLf", 0.05),
                ("Rf", 0.01),
                ("wCf", 0.02),
                ("wLc", 0.01),
                ("Rc", 0.002),
                ("Xov", 0.01),
                ("Dw", 0.05),
                ("fdroop", 5.0),
                ("fvdq", 300.0),
                ("fidq", 600.0),
            ],
            MachineKind::Gfl => &[
                ("Vdc", 2.5),
                ("Cdc", 1.25),
                ("fvdc", 5.0),
                ("wLf", 0.03),
                ("R", 0.01),
                ("fpll", 5.0),
                ("ftau_pll", 300.0),
                ("fidq", 600.0),
            ],
        }
    }

    /// The keys as one line for messages (`J, D, wL, R`).
    pub fn key_list(self) -> String {
        self.keys().iter().map(|(k, _)| *k).collect::<Vec<_>>().join(", ")
    }
}

/// A machine's operating point, pu on the system base, generator
/// convention (power from the machine into its bus).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MachineOp {
    /// Active and reactive power (a PQ bus).
    PQ { p: f64, q: f64 },
    /// Active power and voltage magnitude (a PV bus).
    PV { p: f64, v: f64 },
    /// Voltage magnitude and angle (degrees): the slack and the angle
    /// reference of a network without an infinite bus.
    Slack { v: f64, theta: f64 },
}

impl MachineOp {
    /// Whether this is the slack.
    pub fn is_slack(&self) -> bool {
        matches!(self, MachineOp::Slack { .. })
    }

    /// Its keys and values in file order.
    pub fn entries(&self) -> [(&'static str, f64); 2] {
        match *self {
            MachineOp::PQ { p, q } => [("P", p), ("Q", q)],
            MachineOp::PV { p, v } => [("P", p), ("V", v)],
            MachineOp::Slack { v, theta } => [("V", v), ("theta", theta)],
        }
    }

    /// The number under `key`, for writing (`P`, `Q`, `V`, `theta` as the
    /// op has them).
    pub fn field_mut(&mut self, key: &str) -> Option<&mut f64> {
        match (self, key) {
            (MachineOp::PQ { p, .. } | MachineOp::PV { p, .. }, "P") => Some(p),
            (MachineOp::PQ { q, .. }, "Q") => Some(q),
            (MachineOp::PV { v, .. } | MachineOp::Slack { v, .. }, "V") => Some(v),
            (MachineOp::Slack { theta, .. }, "theta") => Some(theta),
            _ => None,
        }
    }
}

/// A SimplusGT apparatus in a network file: its kind, its parameters (in
/// the order of [`MachineKind::keys`]) and its operating point.
#[derive(Clone, Debug, PartialEq)]
pub struct MachineSpec {
    pub kind: MachineKind,
    /// One value per key of [`MachineKind::keys`], pu or Hz as SimplusGT.
    pub values: Vec<f64>,
    pub op: MachineOp,
}

impl MachineSpec {
    /// The kind with the default case's parameters and `op`.
    pub fn default_of(kind: MachineKind, op: MachineOp) -> MachineSpec {
        MachineSpec { kind, values: kind.keys().iter().map(|(_, v)| *v).collect(), op }
    }

    /// The parameter under SimplusGT's name.
    pub fn get(&self, key: &str) -> Option<f64> {
        self.kind.keys().iter().position(|(k, _)| *k == key).map(|i| self.values[i])
    }

    /// The parameter under SimplusGT's name, for writing.
    pub fn get_mut(&mut self, key: &str) -> Option<&mut f64> {
        self.kind.keys().iter().position(|(k, _)| *k == key).map(move |i| &mut self.values[i])
    }

    /// The typed parameters of its apparatus (by SimplusGT's names, which
    /// the apparatus types deserialise).
    pub fn params(&self) -> Result<MachineParams, ModelError> {
        let obj: Map<String, Value> =
            self.kind.keys().iter().zip(&self.values).map(|((k, _), v)| (k.to_string(), Value::from(*v))).collect();
        let obj = Value::Object(obj);
        let bad = |e: serde_json::Error| ModelError::Parse { path: self.kind.word().into(), message: e.to_string() };
        match self.kind {
            MachineKind::Sg => Ok(MachineParams::Sg(serde_json::from_value(obj).map_err(bad)?)),
            MachineKind::Gfm => Ok(MachineParams::Gfm(serde_json::from_value(obj).map_err(bad)?)),
            MachineKind::Gfl => Ok(MachineParams::Gfl(serde_json::from_value(obj).map_err(bad)?)),
        }
    }

    /// The block's keys after `name`, `bus` and `kind`: the parameters,
    /// then `op`.
    pub fn to_entries(&self, out: &mut Map<String, Value>) {
        for ((k, _), v) in self.kind.keys().iter().zip(&self.values) {
            out.insert(k.to_string(), Value::from(*v));
        }
        let op: Map<String, Value> = self.op.entries().iter().map(|(k, v)| (k.to_string(), Value::from(*v))).collect();
        out.insert("op".into(), Value::Object(op));
    }

    /// Reads the machine part of device block `i` (`obj` without `name`,
    /// `bus`, `kind` and `in_service`): every key a parameter of the kind or
    /// `op`, each a number.
    pub fn read(kind: MachineKind, obj: &Map<String, Value>, i: usize) -> Result<MachineSpec, ModelError> {
        let mut m = MachineSpec::default_of(kind, MachineOp::PQ { p: 0.5, q: 0.0 });
        for (k, v) in obj {
            let key = format!("devices[{i}].{k}");
            if k == "op" {
                m.op = read_op(v, &key)?;
                continue;
            }
            let Some(slot) = m.get_mut(k) else {
                return Err(ModelError::network(
                    key,
                    NetworkProblem::NotAKindKey { kind: kind.word(), keys: kind.key_list() },
                ));
            };
            *slot = number(v, &key)?;
        }
        Ok(m)
    }
}

fn number(v: &Value, key: &str) -> Result<f64, ModelError> {
    v.as_f64()
        .ok_or_else(|| ModelError::Parse { path: key.to_string(), message: format!("expected a number, got {v}") })
}

/// `{P, Q}`, `{P, V}` or `{V, theta}`.
fn read_op(v: &Value, key: &str) -> Result<MachineOp, ModelError> {
    let Some(o) = v.as_object() else {
        return Err(ModelError::Parse { path: key.to_string(), message: format!("expected an object, got {v}") });
    };
    let mut got = [None; 4];
    for (k, x) in o {
        let slot = ["P", "Q", "V", "theta"]
            .iter()
            .position(|n| n == k)
            .ok_or_else(|| ModelError::network(format!("{key}.{k}"), NetworkProblem::MachineOpShape))?;
        got[slot] = Some(number(x, &format!("{key}.{k}"))?);
    }
    match got {
        [Some(p), Some(q), None, None] => Ok(MachineOp::PQ { p, q }),
        [Some(p), None, Some(v), None] => Ok(MachineOp::PV { p, v }),
        [None, None, Some(v), Some(theta)] => Ok(MachineOp::Slack { v, theta }),
        _ => Err(ModelError::network(key, NetworkProblem::MachineOpShape)),
    }
}
