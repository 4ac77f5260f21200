//! The parameters a user can put on the locus slider for a network: every
//! path of [`NetworkSpec::param_paths`] with a label, a unit, a default
//! range and its current value; and the network editor's slider + box rows
//! ([`NetControl`]): one table from control to path for every element kind
//! (the paper's inverter, SimplusGT's SG, GFM and GFL, lines, pu buses),
//! each row with its label, unit, slider and the elements it applies to.
//!
//! Gains have the single-device page's ranges and units where that
//! catalogue knows them (passed in as a lookup, so they live in one
//! place); SimplusGT's parameters, the line ratio and pu shunts have the
//! ranges of [`NET_CONTROLS`]; otherwise a decade each side of the current
//! value.

use crate::model::network::machine::MachineKind;
use crate::model::network::spec::{BusSpec, DeviceSpec, LineSpec};
use crate::model::network::NetworkSpec;
use crate::page::catalogue::{Group, ParamControl, Slider, PARAM_CONTROLS};
use std::sync::OnceLock;

/// A range on the slider.
#[derive(Clone, Debug, PartialEq)]
pub struct SliderRange {
    pub from: f64,
    pub to: f64,
    /// Log scale (gains spanning decades).
    pub log: bool,
}

/// What the single-device catalogue knows of a device key
/// (`ctrl.kpv`, `filter.Cf`, `delay.Td`): its range and unit.
#[derive(Clone, Debug, PartialEq)]
pub struct KnownParam {
    pub range: SliderRange,
    pub unit: String,
}

/// One entry of the locus menu.
#[derive(Clone, Debug, PartialEq)]
pub struct LocusParam {
    pub path: String,
    /// "Line L1: Xg", "gfm (GFM): kpv".
    pub label: String,
    pub unit: String,
    pub range: SliderRange,
    pub value: f64,
}

impl LocusParam {
    /// Label and unit, "Line L1: Xg (pu)".
    pub fn title(&self) -> String {
        if self.unit.is_empty() {
            self.label.clone()
        } else {
            format!("{} ({})", self.label, self.unit)
        }
    }
}

/// `value / 10 .. value * 10` on a log scale for a positive value, a
/// symmetric linear range for a negative one, `0..1` for zero.
pub fn around(value: f64) -> SliderRange {
    if value > 0.0 && value.is_finite() {
        SliderRange { from: value / 10.0, to: value * 10.0, log: true }
    } else if value < 0.0 && value.is_finite() {
        SliderRange { from: 10.0 * value, to: -10.0 * value, log: false }
    } else {
        SliderRange { from: 0.0, to: 1.0, log: false }
    }
}

fn lin(from: f64, to: f64) -> SliderRange {
    SliderRange { from, to, log: false }
}

/// The locus menu of `spec`. `known` maps a device key to what the
/// single-device catalogue has for it (`None`: [`around`] the value, no
/// unit for gains).
pub fn locus_params(spec: &NetworkSpec, known: &dyn Fn(&str) -> Option<KnownParam>) -> Vec<LocusParam> {
    spec.param_paths()
        .into_iter()
        .filter_map(|path| {
            let value = spec.get_param(&path).ok()?;
            let parts: Vec<&str> = path.splitn(3, '.').collect();
            if let Some(c) = table_row(spec, &parts) {
                let who = match parts.as_slice() {
                    ["devices", name, _] => {
                        format!("{name} ({})", spec.device(name).map(device_kind_name).unwrap_or_default())
                    }
                    ["lines", name, _] => format!("Line {name}"),
                    [_, name, _] => format!("Bus {name}"),
                    _ => String::new(),
                };
                let (label, unit) = (format!("{who}: {}", c.key), c.unit_text.to_string());
                return Some(LocusParam { label, unit, range: c.range(), path, value });
            }
            let (label, unit, range) = match parts.as_slice() {
                ["grid", "V"] => ("Grid voltage V".to_string(), "pu".to_string(), lin(0.9, 1.1)),
                ["lines", name, "Zg"] => {
                    (format!("Line {name}: Xg"), "pu".into(), SliderRange { from: 0.01, to: 1.0, log: false })
                }
                ["lines", name, "Rg"] => (format!("Line {name}: Rg"), "Ω".into(), lin(0.0, (3.0 * value).max(1.0))),
                ["buses", name, "C"] => (format!("Bus {name}: C"), "F".into(), around(value)),
                ["buses", name, "G"] => (format!("Bus {name}: G"), "S".into(), lin(0.0, (10.0 * value).max(0.01))),
                ["devices", name, rest] => {
                    let mode = spec.device(name).map(device_kind_name).unwrap_or_default();
                    let who = format!("{name} ({mode})");
                    let key = rest.rsplit_once('.').map_or(*rest, |(_, k)| k);
                    match *rest {
                        "S" => (format!("{who}: rating S"), "VA".into(), lin(0.1 * value, 3.0 * value)),
                        "op.P" => (format!("{who}: P"), "pu".into(), lin(-1.0, 1.0)),
                        "op.Q" => (format!("{who}: Q"), "pu".into(), lin(-0.6, 0.6)),
                        "op.V" => (format!("{who}: V"), "pu".into(), lin(0.9, 1.1)),
                        _ => match known(rest) {
                            Some(k) => (format!("{who}: {key}"), k.unit, k.range),
                            None => (format!("{who}: {key}"), String::new(), around(value)),
                        },
                    }
                }
                _ => (path.clone(), String::new(), around(value)),
            };
            Some(LocusParam { path, label, unit, range, value })
        })
        .collect()
}

/// The single-device page's controls that are device parameters (the
/// catalogue's [`PARAM_CONTROLS`] less the single-device line), with the
/// device key each sets.
pub fn device_controls() -> impl Iterator<Item = &'static ParamControl> {
    PARAM_CONTROLS.iter().filter(|c| c.is_device_key())
}

/// What the single-device catalogue knows of device key `key`: its slider
/// range and unit, in the key's own (SI) unit. The lookup
/// [`locus_params`] takes.
pub fn known_from_catalogue(key: &str) -> Option<KnownParam> {
    let c = device_controls().find(|c| c.path == key)?;
    let spec = c.num();
    let range = match spec.slider {
        Slider::Lin { min, max, .. } => SliderRange { from: c.si_of(min), to: c.si_of(max), log: false },
        Slider::Log { min, max, .. } => SliderRange { from: c.si_of(min), to: c.si_of(max), log: true },
    };
    let unit = if c.per_si == 1.0 { spec.unit_text.to_string() } else { si_unit(spec.unit_text) };
    Some(KnownParam { range, unit })
}

/// The SI unit of a scaled display unit (`us` -> `s`, `mH` -> `H`).
fn si_unit(display: &str) -> String {
    match display {
        "us" => "s".into(),
        "mH" => "H".into(),
        "uF" => "F".into(),
        u => u.to_string(),
    }
}

/// Which elements of a network a [`NetControl`] row sets.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Applies {
    /// The paper's inverter, where its mode has this group of gains
    /// ([`Group::applies_to`]).
    Inverter(Group),
    /// The SimplusGT kinds that have this parameter (same name, same
    /// meaning: `wLf` of the GFM and the GFL, `R` of the SG and the GFL).
    Kinds(&'static [MachineKind]),
    /// A SimplusGT device whose operating point has this key (`op.P` of a
    /// PQ or PV device, `op.theta` of the slack).
    MachineOp,
    /// Every line.
    Line,
    /// A bus whose shunt is given in pu of the system base.
    PuBus,
}

/// One slider + box row of the network editor: the element key it sets
/// (relative to the element: `ctrl.kpv`, `J`, `op.theta`, `T`, `B_pu`),
/// how it is shown and which elements have it. Scale convention (the
/// single-device catalogue's): `shown = per_si * file value`, and the
/// slider and the box work in shown units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NetControl {
    /// Unique id (element ids `ed-g-{id}`, lookups from the page).
    pub id: &'static str,
    /// The key under the element (`devices.NAME.{key}`, `lines.NAME.{key}`,
    /// `buses.NAME.{key}`).
    pub key: &'static str,
    /// Label in words with the parameter's name, HTML.
    pub label: &'static str,
    /// Unit, HTML ("" for a plain number).
    pub unit: &'static str,
    /// Unit, plain text.
    pub unit_text: &'static str,
    /// Shown units per unit of the file value.
    pub per_si: f64,
    /// The slider, in shown units.
    pub slider: Slider,
    pub applies: Applies,
}

const SG: &[MachineKind] = &[MachineKind::Sg];
const GFM: &[MachineKind] = &[MachineKind::Gfm];
const GFL: &[MachineKind] = &[MachineKind::Gfl];
/// Both grid-following kinds (with and without the DC link).
const GFL_ANY: &[MachineKind] = &[MachineKind::Gfl, MachineKind::GflNoDc];
const GFM_GFL: &[MachineKind] = &[MachineKind::Gfm, MachineKind::Gfl, MachineKind::GflNoDc];
const SG_GFL: &[MachineKind] = &[MachineKind::Sg, MachineKind::Gfl, MachineKind::GflNoDc];

const fn log(min: f64, max: f64) -> Slider {
    Slider::Log { min, max, zero: false }
}

/// A log slider whose leftmost position is 0 (a loss or a reactance that
/// may be switched off).
const fn log0(min: f64, max: f64) -> Slider {
    Slider::Log { min, max, zero: true }
}

const fn row(
    id: &'static str,
    key: &'static str,
    label: &'static str,
    unit: &'static str,
    slider: Slider,
    applies: Applies,
) -> NetControl {
    NetControl { id, key, label, unit, unit_text: unit, per_si: 1.0, slider, applies }
}

/// The rows of SimplusGT's apparatus, the line ratio and pu shunts, in
/// editor order, pu on the system base or Hz as SimplusGT's data (MODEL.md
/// section 13); every slider holds the default case's value.
pub const NET_CONTROLS: &[NetControl] = &[
    row("sg-j", "J", "inertia J", "pu", log(0.3, 30.0), Applies::Kinds(SG)),
    row("sg-d", "D", "damping D", "pu", log(0.05, 50.0), Applies::Kinds(SG)),
    row("sg-wl", "wL", "stator reactance wL", "pu", log(0.005, 0.5), Applies::Kinds(SG)),
    row("m-r", "R", "resistance R", "pu", log0(0.001, 0.1), Applies::Kinds(SG_GFL)),
    row(
        "gfl-vdc",
        "Vdc",
        "DC-link voltage Vdc",
        "pu",
        Slider::Lin { min: 1.0, max: 5.0, step: 0.01 },
        Applies::Kinds(GFL),
    ),
    row("gfl-cdc", "Cdc", "DC-link capacitance Cdc", "pu", log(0.1, 10.0), Applies::Kinds(GFL)),
    row("gfl-fvdc", "fvdc", "DC-voltage loop bandwidth fvdc", "Hz", log(0.5, 50.0), Applies::Kinds(GFL)),
    row("m-wlf", "wLf", "filter reactance wLf", "pu", log(0.005, 0.5), Applies::Kinds(GFM_GFL)),
    row("gfm-rf", "Rf", "filter resistance Rf", "pu", log0(0.001, 0.1), Applies::Kinds(GFM)),
    row("gfm-wcf", "wCf", "filter susceptance wCf", "pu", log(0.002, 0.2), Applies::Kinds(GFM)),
    row("gfm-wlc", "wLc", "coupling reactance wLc", "pu", log(0.001, 0.1), Applies::Kinds(GFM)),
    row("gfm-rc", "Rc", "coupling resistance Rc", "pu", log0(0.0002, 0.02), Applies::Kinds(GFM)),
    row("gfm-xov", "Xov", "virtual reactance Xov", "pu", log0(0.001, 0.1), Applies::Kinds(GFM)),
    row("gfm-dw", "Dw", "droop Dw", "pu", log(0.005, 0.5), Applies::Kinds(GFM)),
    row("gfm-fdroop", "fdroop", "droop filter fdroop", "Hz", log(0.5, 50.0), Applies::Kinds(GFM)),
    row("gfm-fvdq", "fvdq", "voltage loop bandwidth fvdq", "Hz", log(30.0, 3000.0), Applies::Kinds(GFM)),
    row("gfl-fpll", "fpll", "PLL bandwidth fpll", "Hz", log(0.5, 50.0), Applies::Kinds(GFL_ANY)),
    row("gfl-ftau", "ftau_pll", "PLL filter ftau_pll", "Hz", log(30.0, 3000.0), Applies::Kinds(GFL_ANY)),
    row("m-fidq", "fidq", "current loop bandwidth fidq", "Hz", log(60.0, 6000.0), Applies::Kinds(GFM_GFL)),
    row("m-op-p", "op.P", "active power P", "pu", Slider::Lin { min: -1.5, max: 1.5, step: 0.01 }, Applies::MachineOp),
    row(
        "m-op-q",
        "op.Q",
        "reactive power Q",
        "pu",
        Slider::Lin { min: -1.0, max: 1.0, step: 0.01 },
        Applies::MachineOp,
    ),
    row("m-op-v", "op.V", "voltage |V|", "pu", Slider::Lin { min: 0.9, max: 1.1, step: 0.001 }, Applies::MachineOp),
    NetControl {
        unit_text: "deg",
        ..row(
            "m-op-theta",
            "op.theta",
            "angle &theta; (slack)",
            "&deg;",
            Slider::Lin { min: -30.0, max: 30.0, step: 0.1 },
            Applies::MachineOp,
        )
    },
    row(
        "line-t",
        "T",
        "off-nominal ratio T (from end)",
        "",
        Slider::Lin { min: 0.9, max: 1.1, step: 0.001 },
        Applies::Line,
    ),
    row("bus-g-pu", "G_pu", "shunt conductance G", "pu", log0(0.001, 5.0), Applies::PuBus),
    row("bus-b-pu", "B_pu", "shunt susceptance B = &omega;C", "pu", log0(1e-6, 1.0), Applies::PuBus),
];

impl NetControl {
    /// The row of a paper-inverter control of the single-device catalogue.
    fn of_page(c: &'static ParamControl) -> NetControl {
        let n = c.num();
        NetControl {
            id: c.id,
            key: c.path,
            label: n.label,
            unit: n.unit,
            unit_text: n.unit_text,
            per_si: c.per_si,
            slider: n.slider,
            applies: Applies::Inverter(n.group),
        }
    }

    /// A shown value as the file value.
    pub fn si_of(&self, shown: f64) -> f64 {
        shown / self.per_si
    }

    /// A file value in shown units.
    pub fn shown_of(&self, si: f64) -> f64 {
        si * self.per_si
    }

    /// Whether device `d` has this row: an inverter row where the
    /// inverter's mode has the group, a kind's row on the kinds that have
    /// the parameter, an `op` row on a machine whose operating point has
    /// the key. A machine shows no inverter gains, an inverter no machine
    /// rows.
    pub fn applies_to_device(&self, d: &DeviceSpec) -> bool {
        match (self.applies, &d.machine) {
            (Applies::Inverter(g), None) => g.applies_to(d.mode),
            (Applies::Kinds(kinds), Some(m)) => kinds.contains(&m.kind),
            (Applies::MachineOp, Some(m)) => {
                m.op.entries().iter().any(|(k, _)| self.key.strip_prefix("op.") == Some(*k))
            }
            _ => false,
        }
    }

    /// The row's range in file units, for the locus slider.
    pub fn range(&self) -> SliderRange {
        match self.slider {
            Slider::Lin { min, max, .. } => SliderRange { from: self.si_of(min), to: self.si_of(max), log: false },
            Slider::Log { min, max, .. } => SliderRange { from: self.si_of(min), to: self.si_of(max), log: true },
        }
    }
}

/// Every row of the network editor: the paper inverter's gains, filter and
/// delay (the single-device catalogue's device controls less the operating
/// point, which the editor sets as fields), then [`NET_CONTROLS`].
pub fn net_controls() -> &'static [NetControl] {
    static ALL: OnceLock<Vec<NetControl>> = OnceLock::new();
    ALL.get_or_init(|| {
        device_controls()
            .filter(|c| !c.path.starts_with("op."))
            .map(NetControl::of_page)
            .chain(NET_CONTROLS.iter().copied())
            .collect()
    })
}

/// The row with id `id`.
pub fn net_control(id: &str) -> Option<&'static NetControl> {
    net_controls().iter().find(|c| c.id == id)
}

/// The rows device `d` shows, in table order.
pub fn device_rows(d: &DeviceSpec) -> Vec<&'static NetControl> {
    net_controls().iter().filter(|c| c.applies_to_device(d)).collect()
}

/// The rows a line shows (its ratio `T`).
pub fn line_rows(_line: &LineSpec) -> Vec<&'static NetControl> {
    net_controls().iter().filter(|c| c.applies == Applies::Line).collect()
}

/// The rows a `buses[]` entry shows: `G_pu` and `B_pu` for a bus given in
/// pu (a bus in SI keeps its `C` and `G` fields).
pub fn bus_rows(b: &BusSpec) -> Vec<&'static NetControl> {
    net_controls().iter().filter(|c| c.applies == Applies::PuBus && b.in_pu()).collect()
}

/// The path a row sets on element `name` (`devices.SG1.J`, `lines.L34.T`,
/// `buses.B1.G_pu`).
pub fn row_path(c: &NetControl, name: &str) -> String {
    let group = match c.applies {
        Applies::Line => "lines",
        Applies::PuBus => "buses",
        _ => "devices",
    };
    format!("{group}.{name}.{}", c.key)
}

/// What a device is called in labels and colours: its SimplusGT kind
/// (`SG`, `SGT_GFM`, `SGT_GFL`) or its inverter mode's paper name.
pub fn device_kind_name(d: &DeviceSpec) -> String {
    match &d.machine {
        Some(m) => m.kind.word().to_string(),
        None => d.mode.to_string(),
    }
}

/// The row of a device key of a SimplusGT device, a line key or a bus key
/// (`None` for the paper inverter's keys: [`locus_params`] takes those from
/// the single-device catalogue). `parts`: the path split in at most three
/// at its dots (`["devices", "SG1", "J"]`).
pub fn table_row(spec: &NetworkSpec, parts: &[&str]) -> Option<&'static NetControl> {
    match parts {
        ["devices", name, key] => {
            let d = spec.device(name)?;
            d.machine.as_ref()?;
            NET_CONTROLS.iter().find(|c| c.key == *key && c.applies_to_device(d))
        }
        ["lines", _, key] => NET_CONTROLS.iter().find(|c| c.applies == Applies::Line && c.key == *key),
        ["buses", _, key] => NET_CONTROLS.iter().find(|c| c.applies == Applies::PuBus && c.key == *key),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::network::presets::{network_preset, NETWORK_PRESETS};

    #[test]
    fn every_path_has_a_label_a_range_and_its_value() {
        let spec = network_preset("net-feeder").unwrap();
        let menu = locus_params(&spec, &|_| None);
        assert_eq!(menu.len(), spec.param_paths().len());
        let get = |p: &str| menu.iter().find(|m| m.path == p).unwrap();
        let l1 = get("lines.L1.Zg");
        assert_eq!((l1.title().as_str(), l1.value), ("Line L1: Xg (pu)", 0.05));
        assert_eq!((l1.range.from, l1.range.to), (0.01, 1.0));
        let s = get("devices.gfm.S");
        assert_eq!(s.title(), "gfm (GFM): rating S (VA)");
        assert_eq!((s.range.from, s.range.to, s.value), (100.0, 3000.0, 1000.0));
        let kpv = get("devices.gfm.ctrl.kpv");
        assert_eq!(kpv.label, "gfm (GFM): kpv");
        assert!(kpv.range.log && kpv.range.from < kpv.value && kpv.value < kpv.range.to);
        // The single-device catalogue's ranges win where it has them.
        let known = |k: &str| {
            (k == "ctrl.kpv")
                .then(|| KnownParam { range: SliderRange { from: 1e-4, to: 1.0, log: true }, unit: "A/V".into() })
        };
        let menu = locus_params(&spec, &known);
        let kpv = menu.iter().find(|m| m.path == "devices.gfl.ctrl.kpv").unwrap();
        assert_eq!((kpv.unit.as_str(), kpv.range.from), ("A/V", 1e-4));
        // Every preset's own locus parameter is on the menu.
        for p in NETWORK_PRESETS {
            let spec = network_preset(p.name).unwrap();
            assert!(locus_params(&spec, &|_| None).iter().any(|m| m.path == p.locus.0), "{}", p.name);
        }
    }

    #[test]
    fn device_gains_carry_the_page_ranges_in_si_units() {
        // Td: the page's slider is 5..2000 us, the device key is in s.
        let td = known_from_catalogue("delay.Td").unwrap();
        assert_eq!((td.unit.as_str(), td.range.log), ("s", true));
        assert!((td.range.from - 5e-6).abs() < 1e-18 && (td.range.to - 2e-3).abs() < 1e-15, "{td:?}");
        let lf = known_from_catalogue("filter.Lf").unwrap();
        assert_eq!(lf.unit, "H");
        let kpv = known_from_catalogue("ctrl.kpv").unwrap();
        assert_eq!(kpv.unit, crate::page::catalogue::param_by_id("kpv").unwrap().num().unit_text);
        // The single-device line is no device key.
        assert!(known_from_catalogue("Zg").is_none() && device_controls().all(|c| c.path != "Rg"));
        // A value shown in the control's units and back.
        for c in device_controls() {
            assert!((c.si_of(c.shown_of(0.0123)) / 0.0123 - 1.0).abs() < 1e-15, "{}", c.id);
        }
    }

    #[test]
    fn ranges_around_a_value() {
        assert_eq!(around(2.0), SliderRange { from: 0.2, to: 20.0, log: true });
        assert_eq!(around(-0.5), SliderRange { from: -5.0, to: 5.0, log: false });
        assert_eq!(around(0.0), SliderRange { from: 0.0, to: 1.0, log: false });
        assert_eq!(around(f64::NAN), SliderRange { from: 0.0, to: 1.0, log: false });
    }
}
