//! Parameter paths: a name for every scalar a sweep, a map, a sensitivity
//! or a step can move. In a network, `lines.L1.Zg`, `buses.B0.C`,
//! `grid.V`, `devices.inv2.ctrl.kpv`, `devices.inv1.S`,
//! `devices.inv1.op.P`; in a single-device scenario `Zg`, `Rg`,
//! `ctrl.kpv`, `filter.Cf`, `op.P`, `delay.Td`. The single-device paths
//! are the device part of the network ones.

use super::spec::{DeviceSpec, NetworkSpec, DEFAULT_RG};
use crate::model::error::{ModelError, NetworkProblem, PathHint};
use crate::model::scenario::{CtrlSpec, DelaySpec, FilterSpec, OpSpec, Scenario};

fn unknown(path: &str, hint: PathHint) -> ModelError {
    ModelError::network(path, NetworkProblem::NotAPath { hint, did_you_mean: None })
}

/// The optimal-string-alignment distance of `a` and `b`: insertions,
/// deletions, substitutions and swaps of two neighbours, one edit each
/// (`kvi` -> `kiv` is one edit).
fn edit_distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    let w = b.len() + 1;
    let mut d = vec![0usize; (a.len() + 1) * w];
    for i in 0..=a.len() {
        for j in 0..=b.len() {
            d[i * w + j] = if i == 0 || j == 0 {
                i + j
            } else {
                let cost = usize::from(a[i - 1] != b[j - 1]);
                let mut best = (d[(i - 1) * w + j] + 1).min(d[i * w + j - 1] + 1).min(d[(i - 1) * w + j - 1] + cost);
                if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                    best = best.min(d[(i - 2) * w + j - 2] + 1);
                }
                best
            };
        }
    }
    d[a.len() * w + b.len()]
}

/// Whether `a` and `b` hold the same letters (a swap, not a new letter).
fn same_letters(a: &str, b: &str) -> bool {
    let sorted = |s: &str| {
        let mut v: Vec<char> = s.chars().collect();
        v.sort_unstable();
        v
    };
    sorted(a) == sorted(b)
}

/// The candidate nearest to `path` if it is near enough to be a typo of
/// it (at most 2 edits, and fewer than a third of its length); of equally
/// near ones, one with the same letters (`kvi` -> `kiv` before `kii`).
fn nearest<I: IntoIterator<Item = String>>(path: &str, candidates: I) -> Option<String> {
    let limit = 2.min(path.chars().count().saturating_sub(1) / 3).max(1);
    candidates
        .into_iter()
        .map(|c| ((edit_distance(path, &c), !same_letters(path, &c)), c))
        .filter(|((d, _), _)| *d <= limit)
        .min_by(|a, b| a.0.cmp(&b.0).then_with(|| a.1.cmp(&b.1)))
        .map(|(_, c)| c)
}

/// `e` with the nearest of `candidates` as its suggestion, when `e` says
/// that `path` is not a parameter path.
fn with_suggestion<I: IntoIterator<Item = String>>(e: ModelError, path: &str, candidates: I) -> ModelError {
    match e {
        ModelError::Network { key, problem: NetworkProblem::NotAPath { hint, did_you_mean: None } } => {
            let did_you_mean = nearest(path, candidates);
            ModelError::Network { key, problem: NetworkProblem::NotAPath { hint, did_you_mean } }
        }
        e => e,
    }
}

/// The single-device paths of a scenario with operating point `op`.
fn single_device_paths(op: &OpSpec) -> Vec<String> {
    let mut out: Vec<String> =
        ["Zg", "Lg", "Rg", "Rg_pu", "base.Vg", "base.Sbase", "base.f0"].iter().map(|s| s.to_string()).collect();
    out.extend(device_keys(op));
    out
}

/// Controller keys that hold numbers, in the scenario's order.
pub const CTRL_KEYS: [&str; 15] = [
    "kpi", "kii", "kpv", "kiv", "kp_pll", "ki_pll", "mp", "wf", "tau_pll", "vff", "dec", "nq", "hpll.rv", "hpll.kqp",
    "hpll.wpf",
];

fn ctrl_field<'a>(c: &'a mut CtrlSpec, key: &str) -> Option<&'a mut f64> {
    Some(match key {
        "kpi" => &mut c.kpi,
        "kii" => &mut c.kii,
        "kpv" => &mut c.kpv,
        "kiv" => &mut c.kiv,
        "kp_pll" => &mut c.kp_pll,
        "ki_pll" => &mut c.ki_pll,
        "mp" => &mut c.mp,
        "wf" => &mut c.wf,
        "tau_pll" => &mut c.tau_pll,
        "vff" => &mut c.vff,
        "dec" => &mut c.dec,
        "nq" => &mut c.nq,
        "hpll.rv" => &mut c.hpll.rv,
        "hpll.kqp" => &mut c.hpll.kqp,
        "hpll.wpf" => &mut c.hpll.wpf,
        _ => return None,
    })
}

/// The device part shared by single-device scenarios and network devices:
/// `filter.*`, `ctrl.*`, `delay.Td`, `op.P|Q|V`.
fn device_field<'a>(
    filter: &'a mut FilterSpec,
    ctrl: &'a mut CtrlSpec,
    delay: &'a mut DelaySpec,
    op: &'a mut OpSpec,
    rest: &str,
) -> Option<&'a mut f64> {
    let (head, tail) = rest.split_once('.')?;
    match head {
        "filter" => Some(match tail {
            "Lf" => &mut filter.lf,
            "Rf" => &mut filter.rf,
            "Cf" => &mut filter.cf,
            _ => return None,
        }),
        "ctrl" => ctrl_field(ctrl, tail),
        "delay" if tail == "Td" => Some(&mut delay.td),
        "op" => match (op, tail) {
            (OpSpec::PQ { p, .. } | OpSpec::PV { p, .. }, "P") => Some(p),
            (OpSpec::PQ { q, .. }, "Q") => Some(q),
            (OpSpec::PV { v, .. }, "V") => Some(v),
            _ => None,
        },
        _ => None,
    }
}

/// The numeric keys of the device part, as paths relative to the device.
pub fn device_keys(op: &OpSpec) -> Vec<String> {
    let mut keys: Vec<String> = ["filter.Lf", "filter.Rf", "filter.Cf"].iter().map(|s| s.to_string()).collect();
    keys.extend(CTRL_KEYS.iter().map(|k| format!("ctrl.{k}")));
    keys.push("delay.Td".into());
    keys.push("op.P".into());
    keys.push(match op {
        OpSpec::PQ { .. } => "op.Q".into(),
        OpSpec::PV { .. } => "op.V".into(),
    });
    keys
}

impl Scenario {
    /// The number at a single-device path (`Zg`, `ctrl.kpv`, `op.P`, ...).
    pub fn param_mut(&mut self, path: &str) -> Result<&mut f64, ModelError> {
        match path {
            "Zg" => {
                self.lg = None;
                return Ok(&mut self.zg);
            }
            "Rg" => {
                self.rg_pu = None;
                return Ok(&mut self.rg);
            }
            "Lg" => return Ok(self.lg.get_or_insert(0.0)),
            "Rg_pu" => return Ok(self.rg_pu.get_or_insert(0.0)),
            "base.Vg" => return Ok(&mut self.base.vg),
            "base.Sbase" => return Ok(&mut self.base.sbase),
            "base.f0" => return Ok(&mut self.base.f0),
            "step.t" => return Ok(&mut self.step.t),
            "step.Zg_to" => return Ok(&mut self.step.zg_to),
            "sim.T" => return Ok(&mut self.sim.t),
            _ => {}
        }
        device_field(&mut self.filter, &mut self.ctrl, &mut self.delay, &mut self.op, path)
            .ok_or_else(|| unknown(path, PathHint::SingleDevice))
    }

    /// Sets a single-device path and re-validates.
    pub fn set_param(&mut self, path: &str, value: f64) -> Result<(), ModelError> {
        *self.param_mut(path)? = value;
        self.validate()
    }

    /// Reads a single-device path.
    pub fn get_param(&self, path: &str) -> Result<f64, ModelError> {
        if path == "Zg" && self.lg.is_some() {
            return Ok(self.lg.unwrap_or(0.0) / crate::model::params::Base::from_scenario(self).lbase);
        }
        let mut c = self.clone();
        c.param_mut(path).map(|v| *v).map_err(|e| with_suggestion(e, path, single_device_paths(&self.op)))
    }
}

/// A single-device path in its one-device-network form (`Zg` ->
/// `lines.line.Zg`, `ctrl.kpv` -> `devices.inv.ctrl.kpv`); network paths
/// pass through.
pub fn network_path(path: &str) -> String {
    let top = ["devices.", "lines.", "buses.", "grid.", "base."];
    if top.iter().any(|t| path.starts_with(t)) {
        return path.to_string();
    }
    match path {
        "Zg" | "Lg" | "Rg" | "Rg_pu" => format!("lines.{}.{path}", super::spec::SINGLE_LINE),
        _ => format!("devices.{}.{path}", super::spec::SINGLE_DEVICE),
    }
}

fn device_mut<'a>(d: &'a mut DeviceSpec, rest: &str, sbase: f64) -> Option<&'a mut f64> {
    if let Some(m) = &mut d.machine {
        return match rest.split_once('.') {
            Some(("op", k)) => m.op.field_mut(k),
            Some(_) => None,
            None => m.get_mut(rest),
        };
    }
    match rest {
        "S" => Some(d.s.get_or_insert(sbase)),
        "S_ref" => Some(d.s_ref.get_or_insert(sbase)),
        _ => device_field(&mut d.filter, &mut d.ctrl, &mut d.delay, &mut d.op, rest),
    }
}

impl NetworkSpec {
    /// The number at a network path, for writing. Single-device paths
    /// (`Zg`, `ctrl.kpv`) are read as [`network_path`] maps them.
    pub fn param_mut(&mut self, path: &str) -> Result<&mut f64, ModelError> {
        let full = network_path(path);
        let parts: Vec<&str> = full.splitn(3, '.').collect();
        let sbase = self.base.sbase;
        // A single-device path (`ctrl.kpv`, `gfm.S`) names the one-device
        // network's device or line; on a network without them it is not a
        // path at all (rather than a path to a device the user never named).
        if full != path {
            let implied = match parts.as_slice() {
                ["devices", name, _] => self.devices.iter().any(|d| d.name == *name),
                ["lines", name, _] => self.lines.iter().any(|l| l.name == *name),
                _ => true,
            };
            if !implied {
                return Err(unknown(path, PathHint::Group));
            }
        }
        match parts.as_slice() {
            ["grid", "V"] => Ok(&mut self.grid.v),
            ["base", "Vg"] => Ok(&mut self.base.vg),
            ["base", "Sbase"] => Ok(&mut self.base.sbase),
            ["base", "f0"] => Ok(&mut self.base.f0),
            ["lines", name, key] => {
                // A line given in the other form reads as its equivalent
                // (Zg of an Lg line, Rg of an Rg_pu line), so that reading
                // and then writing a path never changes the line.
                let base = {
                    let sc = Scenario { base: self.base.clone(), ..Scenario::default() };
                    crate::model::params::Base::from_scenario(&sc)
                };
                let l = self
                    .lines
                    .iter_mut()
                    .find(|l| l.name == *name)
                    .ok_or_else(|| unknown(path, PathHint::NoLine { name: name.to_string() }))?;
                match *key {
                    "Zg" => {
                        let eq = l.lg.take().map(|lg| base.zg_from_lg(lg)).unwrap_or(0.0);
                        Ok(l.zg.get_or_insert(eq))
                    }
                    "Lg" => {
                        let eq = l.zg.take().map(|zg| base.lg_from_zg(zg)).unwrap_or(0.0);
                        Ok(l.lg.get_or_insert(eq))
                    }
                    "Rg" => {
                        let eq = l.rg_pu.take().map(|r| r * base.zbase).unwrap_or(DEFAULT_RG);
                        Ok(l.rg.get_or_insert(eq))
                    }
                    "Rg_pu" => {
                        let eq = l.rg.take().unwrap_or(DEFAULT_RG) / base.zbase;
                        Ok(l.rg_pu.get_or_insert(eq))
                    }
                    "T" => Ok(l.t.get_or_insert(1.0)),
                    _ => Err(unknown(path, PathHint::LineKey)),
                }
            }
            ["buses", name, key] => {
                let b = self
                    .buses
                    .iter_mut()
                    .find(|b| b.name == *name)
                    .ok_or_else(|| unknown(path, PathHint::NoBus { name: name.to_string() }))?;
                // A bus is in SI or in pu; its keys are those of its form.
                match (*key, b.in_pu()) {
                    ("C", false) => Ok(&mut b.c),
                    ("G", false) => Ok(&mut b.g),
                    ("G_pu", true) => Ok(b.g_pu.get_or_insert(0.0)),
                    ("B_pu", true) => Ok(b.b_pu.get_or_insert(0.0)),
                    _ => Err(unknown(path, PathHint::BusKey)),
                }
            }
            ["devices", name, rest] => {
                let d = self
                    .devices
                    .iter_mut()
                    .find(|d| d.name == *name)
                    .ok_or_else(|| unknown(path, PathHint::NoDevice { name: name.to_string() }))?;
                let hint = match &d.machine {
                    Some(m) => PathHint::MachineKey { kind: m.kind.word(), keys: m.kind.key_list() },
                    None => PathHint::DeviceKey,
                };
                device_mut(d, rest, sbase).ok_or_else(|| unknown(path, hint))
            }
            _ => Err(unknown(path, PathHint::Group)),
        }
    }

    /// Sets a path and re-validates what a value can break (the parts and
    /// the topology; the step was checked when the file was read).
    pub fn set_param(&mut self, path: &str, value: f64) -> Result<(), ModelError> {
        *self.param_mut(path)? = value;
        self.validate_network()
    }

    /// A copy with one path set, validated.
    pub fn with_param(&self, path: &str, value: f64) -> Result<NetworkSpec, ModelError> {
        let mut s = self.clone();
        s.set_param(path, value)?;
        Ok(s)
    }

    /// Reads a path (a line given by `Lg` reads its `Zg` in pu and back).
    pub fn get_param(&self, path: &str) -> Result<f64, ModelError> {
        self.read_param(path).map_err(|e| {
            let (probe, candidates) = self.path_candidates(path);
            with_suggestion(e, &probe, candidates)
        })
    }

    /// [`Self::get_param`] without the error: `None` where `path` is not a
    /// parameter of this network. For comparing two networks path by path
    /// (the URL's overrides), where a path one of them lacks is expected
    /// and a "did you mean" over every path (edit distances) cost the
    /// network view's URL 40 ms.
    pub fn param_value(&self, path: &str) -> Option<f64> {
        self.read_param(path).ok()
    }

    fn read_param(&self, path: &str) -> Result<f64, ModelError> {
        let full = network_path(path);
        if let ["lines", name, "Zg"] = full.splitn(3, '.').collect::<Vec<_>>().as_slice() {
            if let Some(l) = self.line(name) {
                if let Some(lg) = l.lg {
                    let sc = Scenario { base: self.base.clone(), ..Scenario::default() };
                    return Ok(lg / crate::model::params::Base::from_scenario(&sc).lbase);
                }
            }
        }
        // `param_mut` may fill in a line's or device's missing field as it
        // walks, so it walks a copy: of the one element the path names
        // (with the base and grid), not the whole network, which a read
        // per menu entry (`map_axes`) would clone dozens of times.
        let mut c = NetworkSpec {
            base: self.base.clone(),
            grid: self.grid.clone(),
            buses: vec![],
            devices: vec![],
            lines: vec![],
            step: None,
            sim: self.sim.clone(),
        };
        match full.splitn(3, '.').collect::<Vec<_>>().as_slice() {
            ["devices", name, _] => c.devices.extend(self.devices.iter().filter(|d| d.name == *name).cloned()),
            ["lines", name, _] => c.lines.extend(self.lines.iter().filter(|l| l.name == *name).cloned()),
            ["buses", name, _] => c.buses.extend(self.buses.iter().filter(|b| b.name == *name).cloned()),
            _ => {}
        }
        c.param_mut(path).map(|v| *v)
    }

    /// The paths a mistyped `path` may have meant, in the form it was given
    /// in, and the text to compare them with: network paths, or for a
    /// single-device path (`ctrl.kvi`) the one-device network's paths in
    /// that form; when its first part names a device, line or bus
    /// (`gfm.S`), that part's paths, compared with `devices.gfm.S`.
    fn path_candidates(&self, path: &str) -> (String, Vec<String>) {
        let all = self.param_paths();
        let head = path.split('.').next().unwrap_or("");
        let group = if self.device(head).is_some() {
            Some("devices")
        } else if self.line(head).is_some() {
            Some("lines")
        } else if self.buses.iter().any(|b| b.name == head) {
            Some("buses")
        } else {
            None
        };
        if let Some(g) = group {
            let prefix = format!("{g}.{head}.");
            return (format!("{g}.{path}"), all.into_iter().filter(|p| p.starts_with(&prefix)).collect());
        }
        if network_path(path) == path {
            return (path.to_string(), all);
        }
        let dev = format!("devices.{}.", super::spec::SINGLE_DEVICE);
        let line = format!("lines.{}.", super::spec::SINGLE_LINE);
        let single =
            all.iter().filter_map(|p| p.strip_prefix(&dev).or_else(|| p.strip_prefix(&line))).map(str::to_string);
        (path.to_string(), single.collect())
    }

    /// Every scalar path of the network: each line's Zg and Rg (and T
    /// where given), each buses[] entry's C and G (or G_pu and B_pu), the
    /// grid voltage (with an infinite bus), and each device's rating,
    /// filter, gains, delay and set-points, or each machine's parameters
    /// and set-points.
    pub fn param_paths(&self) -> Vec<String> {
        let mut out = vec![];
        if self.grid_bus().is_some() {
            out.push("grid.V".to_string());
        }
        for l in &self.lines {
            out.push(format!("lines.{}.Zg", l.name));
            out.push(format!("lines.{}.Rg", l.name));
            if l.t.is_some() {
                out.push(format!("lines.{}.T", l.name));
            }
        }
        for b in &self.buses {
            if b.in_pu() {
                out.push(format!("buses.{}.G_pu", b.name));
                out.push(format!("buses.{}.B_pu", b.name));
                continue;
            }
            if b.c > 0.0 {
                out.push(format!("buses.{}.C", b.name));
            }
            out.push(format!("buses.{}.G", b.name));
        }
        for d in &self.devices {
            if let Some(m) = &d.machine {
                out.extend(m.kind.keys().iter().map(|(k, _)| format!("devices.{}.{k}", d.name)));
                out.extend(m.op.entries().iter().map(|(k, _)| format!("devices.{}.op.{k}", d.name)));
                continue;
            }
            out.push(format!("devices.{}.S", d.name));
            out.extend(device_keys(&d.op).into_iter().map(|k| format!("devices.{}.{k}", d.name)));
        }
        out
    }
}
