//! SimplusGT's own case files (its `UserData.json`, MATLAB's
//! `jsonencode` of the `Basic`, `Advance`, `Bus`, `NetworkLine`,
//! `NetworkLineIEEE` and `Apparatus` tables) converted into the network
//! file of MODEL.md section 13, so every command and the page open them.
//!
//! The mapping, SimplusGT's conventions as its MATLAB reads them
//! (`RearrangeListBusStruct`, `RearrangeListLineStruct`,
//! `RearrangeListApparatusStruct`, `YbusCalc`, `PowerFlowNR/GS`,
//! `Load2SelfBranch`):
//! - `Basic {Fbase, Sbase, Vbase}` -> `base {f0, Sbase, Vg, Vg_kind: ll_rms}`
//!   (every value of the file is pu on it; `Fs` and `Advance` are
//!   SimplusGT's simulation settings and are not read).
//! - Bus `n` -> bus `B<n>`; `BusType` 1 slack -> device `op {V, theta}`
//!   (`Theta` is in radians in SimplusGT, degrees in the network file),
//!   2 PV -> `op {P: PGi, V}`, 3 PQ -> `op {P: PGi, Q: QGi}` (generator
//!   convention in both). `Qmin`/`Qmax` are not enforced (SimplusGT's
//!   power flow may turn a PV bus into a PQ bus at its limit).
//! - Apparatus Type 0 / 10 / 11 / 20 at bus `n` -> device `SG<n>` /
//!   `GFL<n>` (kind `SGT_GFL`) / `GFL<n>` (kind `SGT_GFL_NO_DC`) / `GFM<n>`
//!   ([`apparatus`]); Type 90 -> the infinite bus (`grid`) at bus
//!   `B<n>` at that bus's `Voltage`; it must be the slack bus at angle 0.
//!   A shunt or a load at the infinite bus does nothing (its voltage is
//!   fixed) and is left out.
//! - A line `{FromBus, ToBus, R, wL, TurnsRatio}` -> line `L<from><to>`
//!   `{Zg: wL, Rg_pu: R, T}` in the file's direction (SimplusGT flips a line
//!   to `from < to` with `R T^2, wL T^2, 1/T`, the same circuit).
//! - A self branch (`FromBus = ToBus`, R and wL `"NaN"`) -> the bus's
//!   `G_pu += G`, `B_pu += wC`.
//! - Lines in `NetworkLineIEEE` (used instead of `NetworkLine` when it has
//!   entries, as SimplusGT does): `{R, X, T}` as above, the pi line's `B`
//!   and `G` half to each end's shunt.
//! - Loads `PLi`, `QLi` at a slack or PV bus -> a constant impedance at the
//!   bus's set voltage V, as SimplusGT's `Load2SelfBranch` makes them after
//!   its power flow: `G_pu += PLi/V^2`, `B_pu += -QLi/V^2` (QLi <= 0: a
//!   capacitor). At a PQ bus V is known only after the power flow, and an
//!   inductive load is a shunt inductor (a state the network file has not):
//!   both are refused.
//! - A bus holding an apparatus without a shunt capacitance (SimplusGT
//!   solves that node algebraically; here the bus voltage is a state) gets
//!   `B_pu` [`ADDED_SHUNT_B_PU`] (1e-5, what SimplusGT's own default case
//!   puts at every bus), told by a [`Note::AddedShunt`]: an approximation
//!   that adds a fast pole far from the slow ones.
//!
//! Refused, each with the item, its bus and what is supported
//! ([`SimplusProblem`]): other apparatus types, dc buses and interlinks,
//! several areas, lines with `wC`/`G` (a branch across the line), self
//! branches with an inductor, and an Excel workbook.

pub mod apparatus;
pub mod error;
pub mod grid;
pub mod value;

pub use error::SimplusProblem;

use crate::model::error::ModelError;
use apparatus::Apparatus;
use grid::{line_names, read_branches, read_buses, Shunt};
use serde_json::{json, Map, Value};
use std::collections::BTreeMap;
use value::{bus_number, entries, number, number_opt, refuse};
use SimplusProblem as S;

/// Whether a JSON value is a SimplusGT `UserData` file: an object with the
/// keys `Basic`, `Bus`, `NetworkLine` and `Apparatus`.
pub fn is_simplus(v: &Value) -> bool {
    ["Basic", "Bus", "NetworkLine", "Apparatus"].iter().all(|k| v.get(k).is_some())
}

/// Refuses an Excel workbook by its file name (`.xlsx`, `.xlsm`, `.xls`)
/// or its first bytes (zip or OLE magic), naming the file.
pub fn refuse_excel(name: &str, head: &[u8]) -> Result<(), ModelError> {
    let lower = name.to_ascii_lowercase();
    let by_name = [".xlsx", ".xlsm", ".xls"].iter().any(|e| lower.ends_with(e));
    let by_magic = head.starts_with(b"PK\x03\x04") || head.starts_with(&[0xD0, 0xCF, 0x11, 0xE0]);
    if by_name || by_magic {
        return Err(refuse(name, S::Excel));
    }
    Ok(())
}

/// The shunt susceptance (pu on the system base) given to a bus holding an
/// apparatus that has none: SimplusGT's default case has `wC` 1e-5 at
/// every bus.
pub const ADDED_SHUNT_B_PU: f64 = 1e-5;

/// What the conversion changed that is not in the SimplusGT file.
#[derive(Clone, Debug, PartialEq)]
pub enum Note {
    /// Bus `bus` (SimplusGT's `BusNo`) holds an apparatus and had no shunt
    /// capacitance: it was given `B_pu` [`ADDED_SHUNT_B_PU`].
    AddedShunt { bus: u32 },
}

impl std::fmt::Display for Note {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Note::AddedShunt { bus } => {
                write!(f, "bus B{bus} has no shunt; added B_pu {ADDED_SHUNT_B_PU:e} as SimplusGT's default case has")
            }
        }
    }
}

/// The network file (MODEL.md section 13) of a SimplusGT `UserData` file,
/// as a JSON value for [`crate::model::network::NetworkSpec`]'s reader.
pub fn to_network(v: &Value) -> Result<Value, ModelError> {
    convert(v).map(|(network, _)| network)
}

/// [`to_network`] with the notes on what the conversion added.
pub fn convert(v: &Value) -> Result<(Value, Vec<Note>), ModelError> {
    let basic = v
        .get("Basic")
        .and_then(Value::as_object)
        .ok_or_else(|| refuse("Basic", S::Expected { expected: "an object {Fbase, Sbase, Vbase}" }))?;
    let positive = |key: &str| -> Result<f64, ModelError> {
        let x = number(basic, key, "Basic")?;
        if x.is_finite() && x > 0.0 {
            Ok(x)
        } else {
            Err(refuse(format!("Basic.{key}"), S::Expected { expected: "a number > 0" }))
        }
    };
    let (fbase, sbase, vbase) = (positive("Fbase")?, positive("Sbase")?, positive("Vbase")?);
    let w_base = 2.0 * std::f64::consts::PI * fbase;

    let buses = read_buses(v)?;
    let numbers: Vec<u32> = buses.iter().map(|b| b.no).collect();
    let (lines, mut shunts) = read_branches(v, &numbers)?;
    let apps = read_apparatus(v, &numbers, w_base)?;

    let mut grid = None;
    let mut devices = Vec::new();
    let mut notes = Vec::new();
    for bus in &buses {
        let name = format!("B{}", bus.no);
        match apps.get(&bus.no) {
            Some((item, Apparatus::InfiniteBus)) => {
                if bus.ty != 1 {
                    return Err(refuse(item.clone(), S::InfiniteBusNotSlack { bus: bus.no, bus_type: bus.ty }));
                }
                if bus.theta != 0.0 {
                    return Err(refuse(
                        format!("{}.Theta", bus.item),
                        S::InfiniteBusAngle { bus: bus.no, theta: bus.theta },
                    ));
                }
                shunts.remove(&bus.no);
                grid = Some(json!({"bus": name, "V": bus.v}));
            }
            Some((_, Apparatus::Device { kind, params })) => {
                let shunt = shunts.entry(bus.no).or_default();
                add_load(bus, shunt)?;
                if shunt.b <= 0.0 {
                    shunt.b += ADDED_SHUNT_B_PU;
                    notes.push(Note::AddedShunt { bus: bus.no });
                }
                let mut dev = Map::new();
                dev.insert("name".into(), json!(format!("{}{}", kind.prefix, bus.no)));
                dev.insert("bus".into(), json!(name));
                dev.insert("kind".into(), json!(kind.kind));
                for (k, x) in params {
                    dev.insert((*k).into(), json!(x));
                }
                let op = match bus.ty {
                    1 => json!({"V": bus.v, "theta": bus.theta.to_degrees()}),
                    2 => json!({"P": bus.pg, "V": bus.v}),
                    _ => json!({"P": bus.pg, "Q": bus.qg}),
                };
                dev.insert("op".into(), op);
                devices.push(Value::Object(dev));
            }
            None => {
                if bus.ty != 3 {
                    return Err(refuse(
                        format!("{}.BusType", bus.item),
                        S::NoApparatus { bus: bus.no, bus_type: bus.ty },
                    ));
                }
                if bus.pg != 0.0 || bus.qg != 0.0 {
                    return Err(refuse(
                        bus.item.clone(),
                        S::InjectionWithoutApparatus { bus: bus.no, p: bus.pg, q: bus.qg },
                    ));
                }
                add_load(bus, shunts.entry(bus.no).or_default())?;
            }
        }
    }
    if !buses.iter().any(|b| b.ty == 1) {
        return Err(refuse("Bus", S::NoSlack));
    }

    let bus_list: Vec<Value> = buses
        .iter()
        .filter_map(|b| {
            let s = shunts.get(&b.no)?;
            Some(json!({"name": format!("B{}", b.no), "G_pu": s.g, "B_pu": s.b}))
        })
        .collect();
    let line_list: Vec<Value> = lines
        .iter()
        .zip(line_names(&lines))
        .map(|(l, name)| {
            let mut o = json!({
                "name": name, "from": format!("B{}", l.from), "to": format!("B{}", l.to),
                "Zg": l.x, "Rg_pu": l.r,
            });
            if l.t != 1.0 {
                o["T"] = json!(l.t);
            }
            o
        })
        .collect();
    let mut out = json!({
        "base": {"f0": fbase, "Sbase": sbase, "Vg": vbase, "Vg_kind": "ll_rms"},
        "buses": bus_list,
        "devices": devices,
        "lines": line_list,
    });
    if let Some(g) = grid {
        out["grid"] = g;
    }
    Ok((out, notes))
}

/// A load at `bus` as a constant impedance at its set voltage, added to
/// its shunt; refused at a PQ bus, when inductive and when negative.
fn add_load(bus: &grid::Bus, shunt: &mut Shunt) -> Result<(), ModelError> {
    if bus.pl == 0.0 && bus.ql == 0.0 {
        return Ok(());
    }
    if bus.ty == 3 {
        return Err(refuse(bus.item.clone(), S::LoadAtPqBus { bus: bus.no, p: bus.pl, q: bus.ql }));
    }
    if bus.pl < 0.0 {
        return Err(refuse(format!("{}.PLi", bus.item), S::NegativeLoad { bus: bus.no, p: bus.pl }));
    }
    if bus.ql > 0.0 {
        return Err(refuse(format!("{}.QLi", bus.item), S::InductiveLoad { bus: bus.no, q: bus.ql }));
    }
    if !(bus.v > 0.0) {
        return Err(refuse(format!("{}.Voltage", bus.item), S::Expected { expected: "a voltage > 0" }));
    }
    let v2 = bus.v * bus.v;
    shunt.g += bus.pl / v2;
    shunt.b += -bus.ql / v2;
    Ok(())
}

/// Reads `Apparatus`: at most one per bus, each at a listed ac bus.
fn read_apparatus(v: &Value, buses: &[u32], w_base: f64) -> Result<BTreeMap<u32, (String, Apparatus)>, ModelError> {
    let mut out = BTreeMap::new();
    for (i, o) in entries(v, "Apparatus")?.into_iter().enumerate() {
        let item = format!("Apparatus[{i}]");
        let bus = match o.get("BusNo") {
            Some(Value::Array(a)) if a.len() > 1 => {
                let buses: Vec<String> = a.iter().map(|b| b.to_string()).collect();
                return Err(refuse(format!("{item}.BusNo"), S::Interlink { buses: buses.join(", ") }));
            }
            Some(Value::Array(a)) if a.len() == 1 => {
                let mut one = Map::new();
                one.insert("BusNo".into(), a[0].clone());
                bus_number(&one, "BusNo", &item)?
            }
            _ => bus_number(o, "BusNo", &item)?,
        };
        if !buses.contains(&bus) {
            return Err(refuse(format!("{item}.BusNo"), S::UnknownBus { bus }));
        }
        if out.contains_key(&bus) {
            return Err(refuse(format!("{item}.BusNo"), S::TwoApparatus { bus }));
        }
        let ty = number_opt(o, "Type", &item)?
            .ok_or_else(|| refuse(format!("{item}.Type"), S::Expected { expected: "a number" }))?;
        let app = apparatus::read(ty, o.get("Para"), bus, w_base, &item)?;
        out.insert(bus, (item, app));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_names_follow_the_bus_numbers_and_tell_parallels_apart() {
        let l = |from, to| grid::Line { from, to, r: 0.0, x: 0.1, t: 1.0 };
        let names = line_names(&[l(1, 2), l(3, 1), l(1, 2), l(10, 11), l(1, 2)]);
        assert_eq!(names, ["L12", "L31", "L12_2", "L10-11", "L12_3"]);
    }

    #[test]
    fn an_excel_workbook_is_refused_by_name_or_by_its_first_bytes() {
        assert!(refuse_excel("case.XLSM", b"{").is_err());
        assert!(refuse_excel("case.json", b"PK\x03\x04rest").is_err());
        assert!(refuse_excel("case.json", b"{\"Basic\": {}}").is_ok());
        let e = refuse_excel("UserData.xlsx", b"").unwrap_err();
        assert!(e.to_string().starts_with("UserData.xlsx: an Excel workbook"), "{e}");
    }
}
