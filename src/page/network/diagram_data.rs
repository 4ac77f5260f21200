//! The one-line diagram's plain data from a network scenario and, when it
//! solved, its operating point (the plot module knows nothing of the
//! model; this is the bridge).

use super::catalogue::device_kind_name;
use crate::model::network::machine::{MachineKind, MachineOp};
use crate::model::network::spec::DeviceSpec;
use crate::model::network::{NetworkOperatingPoint, NetworkSpec};
use crate::model::scenario::OpSpec;
use crate::plot::diagram::{
    DeviceSymbol, DiagramBus, DiagramData, DiagramDevice, DiagramGrid, DiagramHit, DiagramLine, PowerUnits, Setpoint,
};

/// A line's reactance in pu of the system base (a line given by `Lg` in H
/// reads as `Lg / Lbase`).
pub fn line_xg_pu(spec: &NetworkSpec, name: &str) -> f64 {
    spec.get_param(&format!("lines.{name}.Zg")).unwrap_or(f64::NAN)
}

/// The symbol of a device: the paper's inverter, or its SimplusGT kind.
pub fn device_symbol(d: &DeviceSpec) -> DeviceSymbol {
    match d.machine.as_ref().map(|m| m.kind) {
        None => DeviceSymbol::Inverter,
        Some(MachineKind::Sg) => DeviceSymbol::Machine,
        Some(MachineKind::Gfm) => DeviceSymbol::GfmConverter,
        Some(MachineKind::Gfl) => DeviceSymbol::GflConverter,
        Some(MachineKind::GflNoDc) => DeviceSymbol::GflConverterNoDc,
    }
}

/// The diagram of `spec`. With `op` (its solved operating point) a device
/// in service shows the powers it actually delivers (`P`, `Q` pu of its
/// rating for the paper's inverter, of the system base for SimplusGT's
/// devices; the slack its `P` beside its voltage and angle); without, its
/// set-points.
/// Without an infinite bus (a slack device) no grid is drawn.
/// `highlight` is passed through.
pub fn diagram_data(
    spec: &NetworkSpec,
    op: Option<&NetworkOperatingPoint>,
    highlight: Option<DiagramHit>,
    units: PowerUnits,
    pixel_ratio: f64,
) -> DiagramData {
    let mut buses: Vec<DiagramBus> =
        spec.buses.iter().map(|b| DiagramBus { name: b.name.clone(), c: b.c, g: b.g, pu: pu_shunt(b) }).collect();
    for d in &spec.devices {
        if !buses.iter().any(|b| b.name == d.bus) {
            buses.push(DiagramBus { name: d.bus.clone(), c: 0.0, g: 0.0, pu: None });
        }
    }
    let lines = spec
        .lines
        .iter()
        .map(|l| DiagramLine {
            name: l.name.clone(),
            from: l.from.clone(),
            to: l.to.clone(),
            xg_pu: line_xg_pu(spec, &l.name),
            in_service: l.in_service,
        })
        .collect();
    let devices = spec
        .devices
        .iter()
        .map(|d| {
            let solved = op.and_then(|o| o.devices.iter().find(|x| x.name == d.name)).filter(|_| d.in_service);
            let solved_m = op.and_then(|o| o.machines.iter().find(|x| x.name == d.name)).filter(|_| d.in_service);
            let setpoint = match (&d.machine, solved, d.op) {
                (Some(m), _, _) => match (m.op, solved_m) {
                    (MachineOp::PQ { .. }, Some(s)) => Setpoint::PQ { p: s.p, q: s.q },
                    (MachineOp::PV { .. }, Some(s)) => Setpoint::PV { p: s.p, v: s.v },
                    (MachineOp::PQ { p, q }, None) => Setpoint::PQ { p, q },
                    (MachineOp::PV { p, v }, None) => Setpoint::PV { p, v },
                    (MachineOp::Slack { v, theta }, s) => Setpoint::Slack { v, theta_deg: theta, p: s.map(|s| s.p) },
                },
                (None, Some(s), OpSpec::PQ { .. }) => Setpoint::PQ { p: s.terminal.p, q: s.terminal.q },
                (None, Some(s), OpSpec::PV { .. }) => Setpoint::PV { p: s.terminal.p, v: s.terminal.v_pcc },
                (None, None, OpSpec::PQ { p, q }) => Setpoint::PQ { p, q },
                (None, None, OpSpec::PV { p, v }) => Setpoint::PV { p, v },
            };
            DiagramDevice {
                name: d.name.clone(),
                bus: d.bus.clone(),
                mode: device_kind_name(d),
                symbol: device_symbol(d),
                s_kva: d.machine.is_none().then(|| spec.rating(d) / 1000.0),
                setpoint,
                in_service: d.in_service,
            }
        })
        .collect();
    DiagramData {
        grid: spec.grid_bus().map(|name| DiagramGrid { name: name.to_string(), v_pu: spec.grid.v }),
        buses,
        lines,
        devices,
        highlight,
        units,
        pixel_ratio,
    }
}

/// A bus's shunt `(G, B)` in pu, if it is given so.
fn pu_shunt(b: &crate::model::network::spec::BusSpec) -> Option<(f64, f64)> {
    b.in_pu().then(|| (b.g_pu.unwrap_or(0.0), b.b_pu.unwrap_or(0.0)))
}

impl DiagramData {
    /// [`diagram_data`] in pu, at pixel ratio 1, without highlight.
    pub fn from_spec(spec: &NetworkSpec, op: Option<&NetworkOperatingPoint>) -> DiagramData {
        diagram_data(spec, op, None, PowerUnits::Pu, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::network::linearise_network;
    use crate::model::network::presets::network_preset;

    #[test]
    fn every_part_of_the_feeder_is_in_the_diagram() {
        let spec = network_preset("net-feeder").unwrap();
        let lin = linearise_network(&spec).unwrap();
        let d = DiagramData::from_spec(&spec, Some(&lin.op));
        assert_eq!(d.buses.iter().map(|b| b.name.as_str()).collect::<Vec<_>>(), ["B0", "B1", "B2"]);
        assert_eq!(d.lines.len(), 3);
        assert!((d.lines[0].xg_pu - 0.7).abs() < 1e-12);
        let gfm = d.devices.iter().find(|x| x.name == "gfm").unwrap();
        assert_eq!((gfm.mode.as_str(), gfm.s_kva), ("GFM", Some(1.0)));
        // The solved powers are the set-points of a PQ device.
        let gfl = d.devices.iter().find(|x| x.name == "gfl").unwrap();
        match gfl.setpoint {
            Setpoint::PQ { p, q } => assert!((p - 0.5).abs() < 1e-6 && q.abs() < 1e-6, "{gfl:?}"),
            _ => panic!("a PQ device shows P and Q"),
        }
        assert!(d.grid.is_some());
    }

    #[test]
    fn a_line_given_by_lg_reads_in_pu() {
        let mut spec = network_preset("net-single").unwrap();
        let lbase = spec.get_param("lines.line.Zg").unwrap();
        spec.lines[0].zg = None;
        spec.lines[0].lg = Some(0.01);
        let x = line_xg_pu(&spec, "line");
        assert!(x.is_finite() && x > 0.0 && (x - lbase).abs() > 1e-6);
    }
}
