//! The one label table of a network's parameter paths: for every path of
//! [`NetworkSpec::param_paths`] the element it belongs to (the device by
//! name and kind, the line, the bus, the grid), the parameter's name, the
//! unit the page shows it in and the scale from the file's value to that
//! unit. The locus menu, the value slider and its boxes, the pole map's
//! heading and the readouts all read it.
//!
//! Units are the four-mode view's: the paper inverter's gains, filter and
//! delay come from the single-device catalogue ([`param_by_path`]: `Lf` in
//! mH, `Cf` in µF, `Td` in µs, a gain in pu when the device's loop says
//! so), SimplusGT's parameters, line ratios and pu shunts from
//! [`super::catalogue::NET_CONTROLS`]; a rating reads in kVA and a bus's SI shunt `C` in µF.
//! The file, the URL and the CLI keep SI values: only what is shown is
//! scaled (`shown = per_si * file value`).

use super::catalogue::{device_kind_name, table_row};
use crate::model::network::NetworkSpec;
use crate::page::catalogue::{param_by_path, round_sig};

/// How the page names and shows one parameter path.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamLabel {
    /// The element: "gfm (GFM)", "Line L1", "Bus B0", "Grid" (empty for a
    /// path the table does not know).
    pub owner: String,
    /// The parameter: "rating S", "kpv", "Lf", "Xg", "J" (the path itself
    /// for a path the table does not know).
    pub name: String,
    /// The shown unit, plain text: "kVA", "mH", "µF", "pu", "" for a plain
    /// number.
    pub unit: String,
    /// Shown units per unit of the file value (1e-3 for kVA from VA).
    pub per_si: f64,
}

impl ParamLabel {
    /// "gfm (GFM): rating S".
    pub fn text(&self) -> String {
        if self.owner.is_empty() {
            self.name.clone()
        } else {
            format!("{}: {}", self.owner, self.name)
        }
    }

    /// "gfm (GFM): rating S (kVA)" (no brackets for a plain number).
    pub fn title(&self) -> String {
        if self.unit.is_empty() {
            self.text()
        } else {
            format!("{} ({})", self.text(), self.unit)
        }
    }

    /// A file (SI) value in the shown unit.
    pub fn shown_of(&self, si: f64) -> f64 {
        si * self.per_si
    }

    /// A value in the shown unit as the file's (SI) value.
    pub fn si_of(&self, shown: f64) -> f64 {
        shown / self.per_si
    }

    /// A file value as the page shows it, number (6 significant digits)
    /// and unit: "0.844 kVA", "22 µF", "0.05 pu".
    pub fn value_text(&self, si: f64) -> String {
        let v = round_sig(self.shown_of(si), 6);
        if self.unit.is_empty() {
            format!("{v}")
        } else {
            format!("{v} {}", self.unit)
        }
    }
}

/// A display unit in plain text with the micro sign (`uF` -> `µF`).
fn micro(unit: &str) -> String {
    match unit.strip_prefix('u') {
        Some(rest) if matches!(rest, "F" | "s" | "H") => format!("µ{rest}"),
        _ => unit.to_string(),
    }
}

fn label(owner: String, name: &str, unit: &str, per_si: f64) -> ParamLabel {
    ParamLabel { owner, name: name.to_string(), unit: unit.to_string(), per_si }
}

/// The label of parameter `path` of `spec` (any path: one the table does
/// not know is named by itself, unscaled).
pub fn param_label(spec: &NetworkSpec, path: &str) -> ParamLabel {
    let parts: Vec<&str> = path.splitn(3, '.').collect();
    let owner = match parts.as_slice() {
        ["devices", name, _] => match spec.device(name) {
            Some(d) => format!("{name} ({})", device_kind_name(d)),
            None => name.to_string(),
        },
        ["lines", name, _] => format!("Line {name}"),
        ["buses", name, _] => format!("Bus {name}"),
        ["grid", _] => "Grid".to_string(),
        _ => String::new(),
    };
    if let Some(c) = table_row(spec, &parts) {
        return label(owner, c.key, c.unit_text, c.per_si);
    }
    match parts.as_slice() {
        ["grid", "V"] => label(owner, "V", "pu", 1.0),
        ["lines", _, "Zg"] => label(owner, "Xg", "pu", 1.0),
        ["lines", _, "Rg"] => label(owner, "Rg", "Ω", 1.0),
        ["buses", _, "C"] => label(owner, "C", "µF", 1e6),
        ["buses", _, "G"] => label(owner, "G", "S", 1.0),
        ["devices", _, "S"] => label(owner, "rating S", "kVA", 1e-3),
        ["devices", _, "S_ref"] => label(owner, "design rating S_ref", "kVA", 1e-3),
        ["devices", name, key] => match param_by_path(key) {
            Some(p) => {
                let n = p.num();
                let ctrl = spec.device(name).map(|d| d.ctrl.clone()).unwrap_or_default();
                let unit = if p.num().unit_for(&ctrl) == "pu" { "pu".to_string() } else { micro(n.unit_text) };
                label(owner, n.name, &unit, p.per_si)
            }
            None => label(owner, key.rsplit_once('.').map_or(*key, |(_, k)| k), "", 1.0),
        },
        [_, _, key] if !owner.is_empty() => label(owner, key.rsplit_once('.').map_or(*key, |(_, k)| k), "", 1.0),
        _ => label(String::new(), path, "", 1.0),
    }
}

/// The values the network editor's box for a parameter accepts, in the
/// unit the page shows it in ([`ParamLabel::unit`]): `min..=max`, or above
/// `min` when `min_open` (a reactance must be positive).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxRange {
    pub min: f64,
    pub max: f64,
    pub min_open: bool,
}

impl BoxRange {
    /// Whether a value in the shown unit is accepted.
    pub fn contains(&self, shown: f64) -> bool {
        let above = if self.min_open { shown > self.min } else { shown >= self.min };
        above && shown <= self.max
    }

    /// "0.1 to 1000 kVA", "above 0 and at most 100 pu".
    pub fn text(&self, unit: &str) -> String {
        let u = if unit.is_empty() { String::new() } else { format!(" {unit}") };
        let (lo, hi) = (round_sig(self.min, 6), round_sig(self.max, 6));
        if self.min_open {
            format!("above {lo} and at most {hi}{u}")
        } else {
            format!("{lo} to {hi}{u}")
        }
    }
}

const fn closed(min: f64, max: f64) -> BoxRange {
    BoxRange { min, max, min_open: false }
}

/// The range of the editor's box for `path`, shown units (`None`: the
/// core's own checks only). A rating is 0.1 to 1000 kVA on the page (the
/// paper's inverters are 0.75 to 1.5 kVA; a file may hold up to the core's
/// 1e10 VA); a shunt, a line's reactance and resistance have the core's
/// limits (1 F, 1e6 S, 100 pu, 1e4 ohm) in the shown unit.
pub fn box_range(path: &str) -> Option<BoxRange> {
    let parts: Vec<&str> = path.splitn(3, '.').collect();
    match parts.as_slice() {
        ["devices", _, "S" | "S_ref"] => Some(closed(0.1, 1000.0)),
        ["buses", _, "C"] => Some(closed(0.0, 1e6)),
        ["buses", _, "G"] => Some(closed(0.0, 1e6)),
        ["lines", _, "Zg"] => Some(BoxRange { min: 0.0, max: 100.0, min_open: true }),
        ["lines", _, "Rg"] => Some(closed(0.0, 1e4)),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::network::presets::{network_preset, NETWORK_PRESETS};

    #[test]
    fn every_path_has_a_label_with_the_page_unit() {
        let spec = network_preset("net-feeder").unwrap();
        let s = param_label(&spec, "devices.gfm.S");
        assert_eq!((s.title().as_str(), s.value_text(1000.0).as_str()), ("gfm (GFM): rating S (kVA)", "1 kVA"));
        let cf = param_label(&spec, "devices.gfl.filter.Cf");
        assert_eq!(cf.title(), "gfl (GFL): Cf (µF)");
        assert!((cf.shown_of(2.2e-5) - 22.0).abs() < 1e-9 && (cf.si_of(22.0) - 2.2e-5).abs() < 1e-18);
        assert_eq!(param_label(&spec, "devices.gfl.filter.Lf").unit, "mH");
        assert_eq!(param_label(&spec, "devices.gfl.delay.Td").unit, "µs");
        assert_eq!(param_label(&spec, "devices.gfl.ctrl.kpv").title(), "gfl (GFL): kpv (A/V)");
        assert_eq!(param_label(&spec, "buses.B0.C").title(), "Bus B0: C (µF)");
        assert_eq!(param_label(&spec, "lines.L1.Zg").title(), "Line L1: Xg (pu)");
        assert_eq!(param_label(&spec, "grid.V").title(), "Grid: V (pu)");
        assert_eq!(param_label(&spec, "no.such").title(), "no.such");
        // Gains in pu where the device's loop is set to pu.
        let mut pu = spec.clone();
        pu.devices[0].ctrl.loop_units = crate::model::options::Units::Pu;
        assert_eq!(param_label(&pu, "devices.gfl.ctrl.kpv").unit, "pu");
        // Every path of every preset is named after its element, with no
        // raw path left.
        for p in NETWORK_PRESETS {
            let spec = network_preset(p.name).unwrap();
            for path in spec.param_paths() {
                let l = param_label(&spec, &path);
                assert!(!l.owner.is_empty() && !l.title().contains(&path), "{}: {path} -> {l:?}", p.name);
                assert!(l.per_si > 0.0 && l.per_si.is_finite());
            }
        }
    }

    #[test]
    fn the_editor_boxes_accept_their_range_in_the_shown_unit() {
        let s = box_range("devices.gfm.S").unwrap();
        assert!(s.contains(0.1) && s.contains(1000.0) && !s.contains(0.05) && !s.contains(1500.0));
        assert_eq!(s.text("kVA"), "0.1 to 1000 kVA");
        let x = box_range("lines.L1.Zg").unwrap();
        assert!(!x.contains(0.0) && x.contains(1e-6) && !x.contains(100.5));
        assert_eq!(x.text("pu"), "above 0 and at most 100 pu");
        // The core's 1 F, in the µF the box shows.
        assert!(box_range("buses.B0.C").unwrap().contains(1e6) && !box_range("buses.B0.C").unwrap().contains(2e6));
        assert!(box_range("devices.gfm.ctrl.kpv").is_none());
    }

    #[test]
    fn simplus_rows_keep_their_table_units() {
        let spec = network_preset("simplus-4bus").unwrap();
        let dw = param_label(&spec, "devices.GFM3.Dw");
        assert_eq!((dw.title().as_str(), dw.per_si), ("GFM3 (SGT_GFM): Dw (pu)", 1.0));
    }
}
