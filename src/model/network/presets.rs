//! Network presets shipped with the tool, each with a sentence on what it
//! shows. The numbers in the sentences were found with the tool itself
//! (`hvc critical --param ...`) and are pinned by tests/network_presets.rs,
//! so a change of the model that moves them fails a test.

use super::spec::NetworkSpec;
use crate::model::error::ModelError;

/// A named network preset.
#[derive(Clone, Copy, Debug)]
pub struct NetworkPreset {
    pub name: &'static str,
    pub description: &'static str,
    /// The parameter a user would sweep first, with its range.
    pub locus: (&'static str, f64, f64),
    /// The scenario, in the network file format.
    pub json: &'static str,
}

/// Every network preset.
pub const NETWORK_PRESETS: [NetworkPreset; 4] = [
    NetworkPreset {
        name: "net-single",
        description: "The paper's single inverter as a one-device network: the paper-demo GFL unit behind Zg = 0.7 pu; sweeping lines.line.Zg finds its boundary at 0.7436 pu (38.9 Hz), as the single-device view does.",
        locus: ("lines.line.Zg", 0.2, 0.9),
        json: r#"{
  "base": {"Vg": 200, "Vg_kind": "ll_rms", "Sbase": 1500, "f0": 50},
  "grid": {"bus": "grid", "V": 1.0},
  "devices": [{"name": "inv", "bus": "pcc", "mode": "GFL", "preset": "paper-demo"}],
  "lines": [{"name": "line", "from": "pcc", "to": "grid", "Zg": 0.7, "Rg": 0.33}],
  "step": {"t": 1.0, "param": "lines.line.Zg", "to": 0.8},
  "sim": {"T": 3.0}
}"#,
    },
    NetworkPreset {
        name: "net-feeder",
        description: "A 1.5 kVA GFL plant (P 0.5 pu) at the end of a weak feeder (0.7 pu to the grid through bus B0, then a 0.05 pu connection) is unstable alone (+54 1/s at 35 Hz, take gfm out of service); a grid-forming unit at the neighbouring bus (paper-demo design scaled to its rating, P 0, its own 0.05 pu connection) stabilises the pair from a rating of 0.844 kVA (sweep devices.gfm.S; the crossing is a 22.7 Hz mode the GFM unit leads). With the connection scaled too (0.05 pu on the unit's own base) the boundary is 0.760 kVA.",
        locus: ("devices.gfm.S", 200.0, 3000.0),
        json: r#"{
  "base": {"Vg": 200, "Vg_kind": "ll_rms", "Sbase": 1500, "f0": 50},
  "grid": {"bus": "grid", "V": 1.0},
  "buses": [{"name": "B0", "C": 1e-5}],
  "devices": [
    {"name": "gfl", "bus": "B1", "mode": "GFL", "preset": "paper-demo", "S": 1500, "op": {"P": 0.5, "Q": 0}},
    {"name": "gfm", "bus": "B2", "mode": "GFM", "preset": "paper-demo", "S": 1000, "S_ref": 1500, "op": {"P": 0.0, "Q": 0}}
  ],
  "lines": [
    {"name": "Lfeed", "from": "B0", "to": "grid", "Zg": 0.7, "Rg": 0.33},
    {"name": "L1", "from": "B1", "to": "B0", "Zg": 0.05, "Rg": 0.05},
    {"name": "L2", "from": "B2", "to": "B0", "Zg": 0.05, "Rg": 0.05}
  ],
  "step": {"t": 1.0, "param": "lines.Lfeed.Zg", "to": 0.75},
  "sim": {"T": 3.0}
}"#,
    },
    NetworkPreset {
        name: "net-ring",
        description: "Three units of mixed modes (GFL 1.5 kVA, GFM 1 kVA, HYB_PLL 0.75 kVA) on a ring of three buses fed by the grid through 0.3 pu: stable for a feed between 0.105 and 0.608 pu (sweep lines.Lfeed.Zg); below, a 13 Hz mode the GFM unit leads (a strong grid, as in the paper); above, a 25 Hz mode of the GFM and GFL units (beyond about 0.63 pu the power flow has no solution). A fourth unit, HYB_DROOP at D3, ships out of service: switching it in makes the ring unstable (+2.4 1/s, a 1.3 Hz mode it leads).",
        locus: ("lines.Lfeed.Zg", 0.05, 0.65),
        json: r#"{
  "base": {"Vg": 200, "Vg_kind": "ll_rms", "Sbase": 1500, "f0": 50},
  "grid": {"bus": "grid", "V": 1.0},
  "buses": [{"name": "R1", "C": 1e-5}, {"name": "R2", "C": 1e-5}, {"name": "R3", "C": 1e-5, "G": 0.002}],
  "devices": [
    {"name": "gfl", "bus": "D1", "mode": "GFL", "preset": "paper-demo", "S": 1500, "op": {"P": 0.5, "Q": 0}},
    {"name": "gfm", "bus": "D2", "mode": "GFM", "preset": "paper-demo", "S": 1000, "S_ref": 1500, "op": {"P": 0.4, "Q": 0}},
    {"name": "hdroop", "bus": "D3", "mode": "HYB_DROOP", "preset": "paper-demo", "S": 1000, "S_ref": 1500, "op": {"P": 0.4, "Q": 0}, "in_service": false},
    {"name": "hpll", "bus": "D4", "mode": "HYB_PLL", "preset": "paper-demo", "S": 750, "S_ref": 1500, "op": {"P": 0.3, "Q": 0}}
  ],
  "lines": [
    {"name": "Lfeed", "from": "R1", "to": "grid", "Zg": 0.3, "Rg": 0.2},
    {"name": "L12", "from": "R1", "to": "R2", "Zg": 0.1, "Rg": 0.1},
    {"name": "L23", "from": "R2", "to": "R3", "Zg": 0.1, "Rg": 0.1},
    {"name": "L31", "from": "R3", "to": "R1", "Zg": 0.1, "Rg": 0.1},
    {"name": "Ld1", "from": "D1", "to": "R2", "Zg": 0.05, "Rg": 0.05},
    {"name": "Ld2", "from": "D2", "to": "R3", "Zg": 0.075, "Rg": 0.075},
    {"name": "Ld3", "from": "D3", "to": "R2", "Zg": 0.075, "Rg": 0.075},
    {"name": "Ld4", "from": "D4", "to": "R3", "Zg": 0.1, "Rg": 0.1}
  ],
  "step": {"t": 1.0, "trip": "L31"},
  "sim": {"T": 3.0}
}"#,
    },
    NetworkPreset {
        name: "simplus-4bus",
        description: "SimplusGT's default case (MODEL.md section 13), no infinite bus: the slack synchronous machine SG1 at B1, a PV machine SG2 at B2, a droop grid-forming inverter GFM3 at B3 and a grid-following inverter with a DC link GFL4 at B4 (P 0.5, Q -0.2), on a ring of 0.3 pu lines with a 0.99 ratio on L34; 45 states, one of them the angle reference at 0. Stable; the least-damped mode is the two machines swinging against each other at 2.75 Hz (-0.049 1/s). Raising the GFM's frequency droop (sweep devices.GFM3.Dw) loses stability at 0.212 pu, a 21.1 Hz mode the GFM leads.",
        locus: ("devices.GFM3.Dw", 0.01, 0.4),
        json: r#"{
  "base": {"Vg": 1, "Vg_kind": "ll_rms", "Sbase": 1, "f0": 50},
  "buses": [
    {"name": "B1", "G_pu": 0.6, "B_pu": 1e-5},
    {"name": "B2", "G_pu": 0.6, "B_pu": 1e-5},
    {"name": "B3", "G_pu": 0.75, "B_pu": 1e-5},
    {"name": "B4", "G_pu": 0.05, "B_pu": 1e-5}
  ],
  "devices": [
    {"name": "SG1", "bus": "B1", "kind": "SG", "J": 3.5, "D": 1, "wL": 0.05, "R": 0.01, "op": {"V": 1.0, "theta": 0.0}},
    {"name": "SG2", "bus": "B2", "kind": "SG", "J": 3.5, "D": 1, "wL": 0.05, "R": 0.01, "op": {"P": 0.5, "V": 1.0}},
    {"name": "GFM3", "bus": "B3", "kind": "SGT_GFM", "wLf": 0.05, "Rf": 0.01, "wCf": 0.02, "wLc": 0.01, "Rc": 0.002,
     "Xov": 0.01, "Dw": 0.05, "fdroop": 5, "fvdq": 300, "fidq": 600, "op": {"P": 0.5, "V": 1.0}},
    {"name": "GFL4", "bus": "B4", "kind": "SGT_GFL", "Vdc": 2.5, "Cdc": 1.25, "fvdc": 5, "wLf": 0.03, "R": 0.01,
     "fpll": 5, "ftau_pll": 300, "fidq": 600, "op": {"P": 0.5, "Q": -0.2}}
  ],
  "lines": [
    {"name": "L12", "from": "B1", "to": "B2", "Zg": 0.3, "Rg_pu": 0.01},
    {"name": "L23", "from": "B2", "to": "B3", "Zg": 0.3, "Rg_pu": 0.01},
    {"name": "L31", "from": "B3", "to": "B1", "Zg": 0.3, "Rg_pu": 0.01},
    {"name": "L34", "from": "B3", "to": "B4", "Zg": 0.3, "Rg_pu": 0.01, "T": 0.99}
  ],
  "step": {"t": 1.0, "trip": "L31"},
  "sim": {"T": 3.0}
}"#,
    },
];

/// The scenario of a network preset.
pub fn network_preset(name: &str) -> Result<NetworkSpec, ModelError> {
    match NETWORK_PRESETS.iter().find(|p| p.name == name) {
        Some(p) => NetworkSpec::from_json(p.json),
        None => Err(ModelError::UnknownChoice {
            key: "preset".into(),
            value: name.into(),
            allowed: NETWORK_PRESETS.iter().map(|p| p.name).collect::<Vec<_>>().join(", "),
        }),
    }
}

/// Whether `name` is a network preset.
pub fn is_network_preset(name: &str) -> bool {
    NETWORK_PRESETS.iter().any(|p| p.name == name)
}
