//! The one-line diagram's plain data from a network scenario and, when it
//! solved, its operating point (the plot module knows nothing of the
//! model; this is the bridge).

use crate::model::network::{NetworkOperatingPoint, NetworkSpec};
use crate::model::scenario::OpSpec;
use crate::plot::diagram::{
    DiagramBus, DiagramData, DiagramDevice, DiagramGrid, DiagramHit, DiagramLine, PowerUnits, Second,
};

/// A line's reactance in pu of the system base (a line given by `Lg` in H
/// reads as `Lg / Lbase`).
pub fn line_xg_pu(spec: &NetworkSpec, name: &str) -> f64 {
    spec.get_param(&format!("lines.{name}.Zg")).unwrap_or(f64::NAN)
}

/// The diagram of `spec`. With `op` (its solved operating point) a device
/// in service shows the powers it actually delivers (`P`, `Q` pu of its
/// rating); without, its set-points. `highlight` is passed through.
pub fn diagram_data(
    spec: &NetworkSpec,
    op: Option<&NetworkOperatingPoint>,
    highlight: Option<DiagramHit>,
    units: PowerUnits,
    pixel_ratio: f64,
) -> DiagramData {
    let mut buses: Vec<DiagramBus> =
        spec.buses.iter().map(|b| DiagramBus { name: b.name.clone(), c: b.c, g: b.g }).collect();
    for d in &spec.devices {
        if !buses.iter().any(|b| b.name == d.bus) {
            buses.push(DiagramBus { name: d.bus.clone(), c: 0.0, g: 0.0 });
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
            let (p_pu, second) = match (solved, d.op) {
                (Some(s), OpSpec::PQ { .. }) => (s.terminal.p, Second::Q(s.terminal.q)),
                (Some(s), OpSpec::PV { .. }) => (s.terminal.p, Second::V(s.terminal.v_pcc)),
                (None, OpSpec::PQ { p, q }) => (p, Second::Q(q)),
                (None, OpSpec::PV { p, v }) => (p, Second::V(v)),
            };
            DiagramDevice {
                name: d.name.clone(),
                bus: d.bus.clone(),
                mode: d.mode.to_string(),
                s_kva: spec.rating(d) / 1000.0,
                p_pu,
                second,
                in_service: d.in_service,
            }
        })
        .collect();
    DiagramData {
        grid: DiagramGrid { name: spec.grid.bus.clone(), v_pu: spec.grid.v },
        buses,
        lines,
        devices,
        highlight,
        units,
        pixel_ratio,
    }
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
        assert_eq!((gfm.mode.as_str(), gfm.s_kva), ("GFM", 1.0));
        // The solved powers are the set-points of a PQ device.
        let gfl = d.devices.iter().find(|x| x.name == "gfl").unwrap();
        assert!((gfl.p_pu - 0.5).abs() < 1e-6, "{gfl:?}");
        match gfl.second {
            Second::Q(q) => assert!(q.abs() < 1e-6),
            Second::V(_) => panic!("a PQ device shows Q"),
        }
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
