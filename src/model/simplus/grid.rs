//! SimplusGT's buses and branches read into plain records: `Bus` entries
//! (number, type 1 slack / 2 PV / 3 PQ, voltage, angle in radians, powers
//! in pu, generator convention for `PGi`/`QGi`, load convention for
//! `PLi`/`QLi`), mutual branches (RL lines with the turns ratio at the from
//! end, as SimplusGT's `YbusCalc`) and self branches (`FromBus = ToBus`,
//! R and wL `"NaN"`: a shunt G || C with `wC` = B in pu), summed per bus.
//! Lines in SimplusGT's IEEE form (`NetworkLineIEEE {R, X, B, G}`, a pi
//! line) put half their B and G at each end, as `RearrangeListLineStruct`
//! does.

use super::error::SimplusProblem as S;
use super::value::{bus_number, entries, number, number_or, refuse};
use crate::model::error::ModelError;
use serde_json::Value;
use std::collections::BTreeMap;

/// One `Bus` entry.
pub struct Bus {
    /// `BusNo`.
    pub no: u32,
    /// `BusType`: 1 slack, 2 PV, 3 PQ.
    pub ty: u32,
    /// `Voltage`, pu (the set-point of slack and PV buses).
    pub v: f64,
    /// `Theta`, rad (the slack bus's angle; a start value elsewhere).
    pub theta: f64,
    /// `PGi`, `QGi`: generation into the bus, pu.
    pub pg: f64,
    pub qg: f64,
    /// `PLi`, `QLi`: load drawn from the bus, pu.
    pub pl: f64,
    pub ql: f64,
    /// Where it is in the file (`Bus[2]`).
    pub item: String,
}

/// A line between two buses.
pub struct Line {
    pub from: u32,
    pub to: u32,
    /// Series resistance and reactance at the base frequency, pu.
    pub r: f64,
    pub x: f64,
    /// Off-nominal ratio at the from end.
    pub t: f64,
}

/// The bus shunt of the self branches: G and B = wC, pu.
#[derive(Clone, Copy, Default)]
pub struct Shunt {
    pub g: f64,
    pub b: f64,
}

/// Reads `Bus`: every bus once, ac, one area, a known type.
pub fn read_buses(v: &Value) -> Result<Vec<Bus>, ModelError> {
    let mut out: Vec<Bus> = Vec::new();
    let mut first_area = None;
    for (i, o) in entries(v, "Bus")?.into_iter().enumerate() {
        let item = format!("Bus[{i}]");
        let no = bus_number(o, "BusNo", &item)?;
        if out.iter().any(|b| b.no == no) {
            return Err(refuse(format!("{item}.BusNo"), S::DuplicateBus { bus: no }));
        }
        let ty = number(o, "BusType", &item)?;
        if ![1.0, 2.0, 3.0].contains(&ty) {
            return Err(refuse(format!("{item}.BusType"), S::BusType { bus: no, value: ty }));
        }
        if number_or(o, "AcDc", &item, 1.0)? != 1.0 {
            return Err(refuse(format!("{item}.AcDc"), S::DcBus { bus: no }));
        }
        let area = number_or(o, "AreaNo", &item, 1.0)?;
        match first_area {
            None => first_area = Some(area),
            Some(first) if first != area => {
                return Err(refuse(format!("{item}.AreaNo"), S::SeveralAreas { bus: no, area, first }))
            }
            Some(_) => {}
        }
        let finite = |key: &str, x: f64| {
            if x.is_finite() {
                Ok(x)
            } else {
                Err(refuse(format!("{item}.{key}"), S::Expected { expected: "a finite number" }))
            }
        };
        out.push(Bus {
            no,
            ty: ty as u32,
            v: finite("Voltage", number(o, "Voltage", &item)?)?,
            theta: finite("Theta", number_or(o, "Theta", &item, 0.0)?)?,
            pg: finite("PGi", number_or(o, "PGi", &item, 0.0)?)?,
            qg: finite("QGi", number_or(o, "QGi", &item, 0.0)?)?,
            pl: finite("PLi", number_or(o, "PLi", &item, 0.0)?)?,
            ql: finite("QLi", number_or(o, "QLi", &item, 0.0)?)?,
            item,
        });
    }
    if out.is_empty() {
        return Err(refuse("Bus", S::Expected { expected: "a list of buses" }));
    }
    out.sort_by_key(|b| b.no);
    Ok(out)
}

/// Reads the branches: `NetworkLineIEEE` when it has entries (SimplusGT
/// then ignores `NetworkLine`), else `NetworkLine`; the lines between buses
/// in file order, and the shunts summed per bus. `buses` are the known
/// bus numbers.
pub fn read_branches(v: &Value, buses: &[u32]) -> Result<(Vec<Line>, BTreeMap<u32, Shunt>), ModelError> {
    let ieee = entries(v, "NetworkLineIEEE")?;
    let (table, x_key, b_key, rows): (_, &'static str, &'static str, _) = if ieee.is_empty() {
        ("NetworkLine", "wL", "wC", entries(v, "NetworkLine")?)
    } else {
        ("NetworkLineIEEE", "X", "B", ieee)
    };
    let pi = table == "NetworkLineIEEE";
    let mut lines = Vec::new();
    let mut shunts: BTreeMap<u32, Shunt> = BTreeMap::new();
    for (i, o) in rows.into_iter().enumerate() {
        let item = format!("{table}[{i}]");
        let from = bus_number(o, "FromBus", &item)?;
        let to = bus_number(o, "ToBus", &item)?;
        for (key, bus) in [("FromBus", from), ("ToBus", to)] {
            if !buses.contains(&bus) {
                return Err(refuse(format!("{item}.{key}"), S::UnknownBus { bus }));
            }
        }
        let r = number(o, "R", &item)?;
        let x = number(o, x_key, &item)?;
        let b = number_or(o, b_key, &item, 0.0)?;
        let g = number_or(o, "G", &item, 0.0)?;
        let t = number_or(o, "TurnsRatio", &item, 1.0)?;
        let value =
            |key: &'static str, value: f64| refuse(format!("{item}.{key}"), S::LineValue { from, to, key, value });
        for (key, val) in [(b_key, b), ("G", g)] {
            if !(val.is_finite() && val >= 0.0) {
                return Err(value(key, val));
            }
        }
        if from == to {
            // Open RL part (R or wL NaN/inf, as SimplusGT's YbusCalc: its
            // admittance 1/(R + jX) is 0): a shunt G || C.
            if r.is_finite() && x.is_finite() {
                return Err(refuse(item, S::SelfBranchImpedance { bus: from }));
            }
            let s = shunts.entry(from).or_default();
            s.g += g;
            s.b += b;
            continue;
        }
        if !(r.is_finite() && x.is_finite()) {
            return Err(refuse(item, S::OpenLine { from, to }));
        }
        if pi {
            // SimplusGT's IEEE form: the line charging B and G of the pi
            // model, half at each end's self branch (not scaled by T).
            for bus in [from, to] {
                let s = shunts.entry(bus).or_default();
                s.g += g / 2.0;
                s.b += b / 2.0;
            }
        } else if b != 0.0 || g != 0.0 {
            return Err(refuse(format!("{item}.{}", if b != 0.0 { "wC" } else { "G" }), S::LineShunt { from, to }));
        }
        if r < 0.0 {
            return Err(value("R", r));
        }
        if x < 0.0 {
            return Err(value(x_key, x));
        }
        if x == 0.0 {
            return Err(refuse(format!("{item}.{x_key}"), S::ResistiveLine { from, to }));
        }
        if !(t.is_finite() && t > 0.0) {
            return Err(value("TurnsRatio", t));
        }
        lines.push(Line { from, to, r, x, t });
    }
    Ok((lines, shunts))
}

/// The network file's name of a line: `L<from><to>` (`L12`), with a dash
/// when a bus number has two digits or more (`L10-11`), and `_2`, `_3`
/// for the second and third of parallel lines.
pub fn line_names(lines: &[Line]) -> Vec<String> {
    let mut seen: BTreeMap<String, usize> = BTreeMap::new();
    lines
        .iter()
        .map(|l| {
            let base =
                if l.from < 10 && l.to < 10 { format!("L{}{}", l.from, l.to) } else { format!("L{}-{}", l.from, l.to) };
            let n = seen.entry(base.clone()).or_insert(0);
            *n += 1;
            if *n == 1 {
                base
            } else {
                format!("{base}_{n}")
            }
        })
        .collect()
}
