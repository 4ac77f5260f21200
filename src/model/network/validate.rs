//! The checks of a network's parts and topology: names, references,
//! ranges, one device per bus, one dq convention, every live bus connected
//! to the grid bus. What a parameter change can break; the step and the run
//! length are checked when a file is read ([`super::read`]).

use super::machine::MachineSpec;
use super::resolve::topology;
use super::spec::NetworkSpec;
use crate::model::error::{ModelError, NetworkProblem as P, Part};

impl NetworkSpec {
    /// Names, references and ranges of every part.
    fn validate_parts(&self) -> Result<(), ModelError> {
        self.base.validate()?;
        let gv = self.grid.v;
        if self.grid_bus().is_some() && !(gv.is_finite() && gv > 0.1 && gv <= 3.0) {
            return Err(ModelError::OutOfRange {
                key: "grid.V".into(),
                value: gv,
                expected: "between 0.1 and 3 pu".into(),
            });
        }
        // Without an infinite bus no name is the grid's.
        let grid = self.grid_bus().unwrap_or_default();
        // Keys are formatted only on failure: this runs at every map cell.
        let name_ok = |key: &dyn Fn() -> String, n: &str| -> Result<(), ModelError> {
            if n.trim().is_empty() || n.len() > 64 || n.contains('.') {
                Err(ModelError::network(key(), P::UnusableName { name: n.to_string() }))
            } else {
                Ok(())
            }
        };
        if self.grid_bus().is_some() {
            name_ok(&|| "grid.bus".into(), grid)?;
        }
        // Device and line names: usable and unique within their kind.
        let unique = |part: Part, list: &str, names: Vec<&str>| -> Result<(), ModelError> {
            for (i, n) in names.iter().enumerate() {
                name_ok(&|| format!("{list}[{i}].name"), n)?;
                if names[..i].contains(n) {
                    return Err(ModelError::network(
                        format!("{list}[{i}].name"),
                        P::Duplicate { part, name: n.to_string() },
                    ));
                }
            }
            Ok(())
        };
        unique(Part::Device, "devices", self.devices.iter().map(|d| d.name.as_str()).collect())?;
        unique(Part::Line, "lines", self.lines.iter().map(|l| l.name.as_str()).collect())?;
        let mut seen_buses: Vec<&str> = vec![];
        for (i, b) in self.buses.iter().enumerate() {
            name_ok(&|| format!("buses[{i}].name"), &b.name)?;
            if !grid.is_empty() && b.name == grid {
                return Err(ModelError::network(
                    format!("buses[{i}].name"),
                    P::ShuntAtGridBus { grid: grid.to_string() },
                ));
            }
            if seen_buses.contains(&b.name.as_str()) {
                return Err(ModelError::network(
                    format!("buses[{i}].name"),
                    P::Duplicate { part: Part::Bus, name: b.name.clone() },
                ));
            }
            seen_buses.push(&b.name);
            let key = || format!("buses.{}", b.name);
            if b.in_pu() && (b.c != 0.0 || b.g != 0.0) {
                return Err(ModelError::network(key(), P::MixedShuntUnits { bus: b.name.clone() }));
            }
            let pu = [("G_pu", b.g_pu.unwrap_or(0.0), 1e3), ("B_pu", b.b_pu.unwrap_or(0.0), 1e3)];
            for (k, v, max) in [("C", b.c, 1.0), ("G", b.g, 1e6)].into_iter().chain(pu) {
                if !(v.is_finite() && (0.0..=max).contains(&v)) {
                    return Err(ModelError::OutOfRange {
                        key: format!("{}.{k}", key()),
                        value: v,
                        expected: format!(">= 0 and <= {max}"),
                    });
                }
            }
            let has_device = self.devices.iter().any(|d| d.bus == b.name);
            // A C at the bus of an inverter out of service makes that bus
            // floating; with the inverter in service its capacitor is Cf.
            // A machine's bus is a shunt bus and needs its C.
            if self.devices.iter().any(|d| d.bus == b.name && d.in_service && d.machine.is_none()) && b.has_c() {
                let k = if b.in_pu() { "B_pu" } else { "C" };
                return Err(ModelError::network(
                    format!("{}.{k}", key()),
                    P::ShuntCAtDeviceBus { bus: b.name.clone() },
                ));
            }
            if !has_device && !b.has_c() {
                return Err(ModelError::network(
                    format!("{}.C", key()),
                    P::FloatingBusWithoutC { bus: b.name.clone() },
                ));
            }
        }
        let dq = self.devices.iter().find(|d| d.machine.is_none()).map(|d| d.ctrl.dq);
        for (i, d) in self.devices.iter().enumerate() {
            let key = || format!("devices.{}", d.name);
            if !grid.is_empty() && d.bus == grid {
                return Err(ModelError::network(
                    format!("{}.bus", key()),
                    P::DeviceOnGridBus { grid: grid.to_string() },
                ));
            }
            name_ok(&|| format!("{}.bus", key()), &d.bus)?;
            // The device listed later is the one put on a taken bus: it is
            // named, with the device already there.
            if let Some(other) = self.devices[..i].iter().find(|o| o.bus == d.bus && o.name != d.name) {
                return Err(ModelError::network(
                    format!("{}.bus", key()),
                    P::BusTaken { bus: d.bus.clone(), holder: other.name.clone() },
                ));
            }
            if let Some(m) = &d.machine {
                validate_machine(&key(), m)?;
                if d.in_service && !self.buses.iter().any(|b| b.name == d.bus && b.has_c()) {
                    return Err(ModelError::network(
                        format!("{}.bus", key()),
                        P::MachineBusWithoutC { bus: d.bus.clone(), device: d.name.clone() },
                    ));
                }
                continue;
            }
            if dq != Some(d.ctrl.dq) {
                return Err(ModelError::network(
                    format!("{}.ctrl.dq", key()),
                    P::MixedDq { dq: d.ctrl.dq.to_string(), first: dq.map(|x| x.to_string()).unwrap_or_default() },
                ));
            }
            for (k, v) in [("S", d.s), ("S_ref", d.s_ref)] {
                if let Some(v) = v {
                    if !(v.is_finite() && v > 0.0 && v <= 1e10) {
                        return Err(ModelError::OutOfRange {
                            key: format!("{}.{k}", key()),
                            value: v,
                            expected: "> 0 and <= 1e10 VA".into(),
                        });
                    }
                }
            }
            self.device_scenario(d).validate().map_err(|e| e.under(&key()))?;
        }
        let known = |b: &str| {
            (!grid.is_empty() && b == grid)
                || self.devices.iter().any(|d| d.bus == b)
                || self.buses.iter().any(|x| x.name == b)
        };
        for l in &self.lines {
            let key = || format!("lines.{}", l.name);
            for (end, b) in [("from", &l.from), ("to", &l.to)] {
                if !known(b) {
                    return Err(ModelError::network(format!("{}.{end}", key()), P::UnknownBus { bus: b.clone() }));
                }
            }
            if l.from == l.to {
                return Err(ModelError::network(format!("{}.to", key()), P::LineToItself));
            }
            match (l.zg, l.lg) {
                (Some(_), Some(_)) => {
                    return Err(ModelError::network(format!("{}.Lg", key()), P::BothGiven { one: "Zg", other: "Lg" }))
                }
                (None, None) => return Err(ModelError::network(format!("{}.Zg", key()), P::NoLineImpedance)),
                (Some(z), None) => pos(&|| format!("{}.Zg", key()), z, 100.0)?,
                (None, Some(lg)) => pos(&|| format!("{}.Lg", key()), lg, 100.0)?,
            }
            match (l.rg, l.rg_pu) {
                (Some(_), Some(_)) => {
                    return Err(ModelError::network(
                        format!("{}.Rg_pu", key()),
                        P::BothGiven { one: "Rg", other: "Rg_pu" },
                    ))
                }
                (Some(r), None) => nonneg(&|| format!("{}.Rg", key()), r, 1e4)?,
                (None, Some(r)) => nonneg(&|| format!("{}.Rg_pu", key()), r, 100.0)?,
                (None, None) => {}
            }
            if let Some(t) = l.t {
                if !(t.is_finite() && (0.5..=2.0).contains(&t)) {
                    return Err(ModelError::OutOfRange {
                        key: format!("{}.T", key()),
                        value: t,
                        expected: "between 0.5 and 2".into(),
                    });
                }
            }
        }
        Ok(())
    }

    /// The checks of [`NetworkSpec::validate`] without the step: what a
    /// parameter change can break (a sweep runs it at every point).
    pub fn validate_network(&self) -> Result<(), ModelError> {
        self.validate_parts()?;
        topology(self)?;
        Ok(())
    }
}

/// A machine's parameters and operating point: resistances and damping
/// `>= 0`, everything else `> 0`, each below a bound no real design meets;
/// the op within the ranges a power flow can mean.
fn validate_machine(key: &str, m: &MachineSpec) -> Result<(), ModelError> {
    const MAY_BE_ZERO: [&str; 6] = ["R", "Rf", "Rc", "Xov", "D", "Dw"];
    for ((k, _), &v) in m.kind.keys().iter().zip(&m.values) {
        let path = || format!("{key}.{k}");
        if MAY_BE_ZERO.contains(k) {
            nonneg(&path, v, 1e4)?;
        } else {
            pos(&path, v, 1e6)?;
        }
    }
    for (k, v) in m.op.entries() {
        let path = format!("{key}.op.{k}");
        match k {
            "V" if !(v.is_finite() && v > 0.1 && v <= 3.0) => {
                return Err(ModelError::OutOfRange { key: path, value: v, expected: "between 0.1 and 3 pu".into() })
            }
            "theta" if !(v.is_finite() && v.abs() <= 360.0) => {
                return Err(ModelError::OutOfRange { key: path, value: v, expected: "within +-360 degrees".into() })
            }
            "P" | "Q" if !(v.is_finite() && v.abs() <= 100.0) => {
                return Err(ModelError::OutOfRange { key: path, value: v, expected: "within +-100 pu".into() })
            }
            _ => {}
        }
    }
    Ok(())
}

/// `0 < v <= max`; the key is formatted only on failure.
fn pos(key: &dyn Fn() -> String, v: f64, max: f64) -> Result<(), ModelError> {
    if v.is_finite() && v > 0.0 && v <= max {
        Ok(())
    } else {
        Err(ModelError::OutOfRange { key: key(), value: v, expected: format!("> 0 and <= {max}") })
    }
}

/// `0 <= v <= max`; the key is formatted only on failure.
fn nonneg(key: &dyn Fn() -> String, v: f64, max: f64) -> Result<(), ModelError> {
    if v.is_finite() && (0.0..=max).contains(&v) {
        Ok(())
    } else {
        Err(ModelError::OutOfRange { key: key(), value: v, expected: format!(">= 0 and <= {max}") })
    }
}
