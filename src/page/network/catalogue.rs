//! The parameters a user can put on the locus slider for a network: every
//! path of [`NetworkSpec::param_paths`] with a label, a unit, a default
//! range and its current value.
//!
//! Gains have the single-device page's ranges and units where that
//! catalogue knows them (passed in as a lookup, so they live in one
//! place); otherwise a decade each side of the current value.

use crate::model::network::NetworkSpec;
use crate::page::catalogue::{ParamControl, Slider, PARAM_CONTROLS};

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
            let (label, unit, range) = match parts.as_slice() {
                ["grid", "V"] => ("Grid voltage V".to_string(), "pu".to_string(), lin(0.9, 1.1)),
                ["lines", name, "Zg"] => {
                    (format!("Line {name}: Xg"), "pu".into(), SliderRange { from: 0.01, to: 1.0, log: false })
                }
                ["lines", name, "Rg"] => (format!("Line {name}: Rg"), "Ω".into(), lin(0.0, (3.0 * value).max(1.0))),
                ["buses", name, "C"] => (format!("Bus {name}: C"), "F".into(), around(value)),
                ["buses", name, "G"] => (format!("Bus {name}: G"), "S".into(), lin(0.0, (10.0 * value).max(0.01))),
                ["devices", name, rest] => {
                    let mode = spec.device(name).map(|d| d.mode.to_string()).unwrap_or_default();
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
