//! The network editor's rows for SimplusGT's apparatus on `simplus-4bus`:
//! each kind shows exactly its own parameters and operating point (a
//! machine no inverter gain, an inverter no machine row), every row's path
//! resolves, its slider holds the case's value, and a value set through the
//! row moves the spectrum; the line ratio and the pu shunts likewise.
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::network::network_eigenvalues;
use hvc::model::network::machine::MACHINE_KINDS;
use hvc::model::network::presets::network_preset;
use hvc::model::network::NetworkSpec;
use hvc::page::catalogue::Slider;
use hvc::page::network::catalogue::{
    bus_rows, device_kind_name, device_rows, line_rows, locus_params, net_control, row_path, Applies, NetControl,
};

fn four_bus() -> NetworkSpec {
    network_preset("simplus-4bus").unwrap()
}

/// simplus-4bus with GFL4 as the grid-following kind without a DC link
/// (the one kind the default case does not hold).
fn four_bus_no_dc() -> NetworkSpec {
    use hvc::model::network::machine::{MachineKind, MachineSpec};
    let mut spec = four_bus();
    let d = spec.devices.iter_mut().find(|d| d.name == "GFL4").unwrap();
    let op = d.machine.as_ref().unwrap().op;
    d.machine = Some(MachineSpec::default_of(MachineKind::GflNoDc, op));
    spec
}

fn sorted(mut v: Vec<num_complex::Complex64>) -> Vec<num_complex::Complex64> {
    v.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    v
}

/// A value inside the row's slider, away from `now`.
fn moved_value(c: &NetControl, now: f64) -> f64 {
    match c.slider {
        Slider::Log { min, max, .. } => {
            let v = now * 1.5;
            if v < max {
                v
            } else {
                (now / 1.5).max(min)
            }
        }
        Slider::Lin { min, max, .. } => {
            let v = now + 0.1 * (max - min);
            if v <= max {
                v
            } else {
                now - 0.1 * (max - min)
            }
        }
    }
}

/// Whether a row's slider holds `v` (shown units).
fn holds(c: &NetControl, v: f64) -> bool {
    match c.slider {
        Slider::Lin { min, max, .. } => min <= v && v <= max,
        Slider::Log { min, max, zero } => (min <= v && v <= max) || (zero && v == 0.0),
    }
}

#[test]
fn each_kind_shows_exactly_its_parameters_and_operating_point() {
    let spec = four_bus();
    let no_dc = four_bus_no_dc();
    let mut kinds_seen = vec![];
    for d in spec.devices.iter().chain(no_dc.device("GFL4")) {
        let m = d.machine.as_ref().expect("simplus-4bus holds SimplusGT devices only");
        kinds_seen.push(m.kind);
        let mut shown: Vec<String> = device_rows(d).iter().map(|c| c.key.to_string()).collect();
        let mut want: Vec<String> = m.kind.keys().iter().map(|(k, _)| k.to_string()).collect();
        want.extend(m.op.entries().iter().map(|(k, _)| format!("op.{k}")));
        shown.sort();
        want.sort();
        assert_eq!(shown, want, "{} ({})", d.name, m.kind.word());
        assert!(device_rows(d).iter().all(|c| !matches!(c.applies, Applies::Inverter(_))), "{}", d.name);
        assert_eq!(device_kind_name(d), m.kind.word());
    }
    for k in MACHINE_KINDS {
        assert!(kinds_seen.contains(&k), "{} is in the case", k.word());
    }
    // The slack shows its angle, a PV machine its voltage, the PQ GFL its Q.
    let keys = |n: &str| device_rows(spec.device(n).unwrap()).iter().map(|c| c.key).collect::<Vec<_>>();
    assert!(keys("SG1").contains(&"op.theta") && !keys("SG1").contains(&"op.P"));
    assert!(keys("SG2").contains(&"op.V") && !keys("SG2").contains(&"op.theta"));
    assert!(keys("GFL4").contains(&"op.Q") && !keys("GFL4").contains(&"op.V"));
    // The paper's inverter shows no machine row.
    let feeder = network_preset("net-feeder").unwrap();
    for d in &feeder.devices {
        let rows = device_rows(d);
        assert!(!rows.is_empty() && rows.iter().all(|c| matches!(c.applies, Applies::Inverter(_))), "{}", d.name);
        assert!(rows.iter().any(|c| c.key == "ctrl.kpi"));
    }
}

#[test]
fn every_row_resolves_holds_its_value_and_moves_the_spectrum() {
    let spec = four_bus();
    let base = sorted(network_eigenvalues(&spec).unwrap());
    let mut checked = vec![];
    let mut rows: Vec<(String, &'static NetControl)> = vec![];
    for d in &spec.devices {
        rows.extend(device_rows(d).into_iter().map(|c| (row_path(c, &d.name), c)));
    }
    for l in &spec.lines {
        rows.extend(line_rows(l).into_iter().map(|c| (row_path(c, &l.name), c)));
    }
    for b in &spec.buses {
        rows.extend(bus_rows(b).into_iter().map(|c| (row_path(c, &b.name), c)));
    }
    for (path, c) in rows {
        assert_eq!(net_control(c.id), Some(c), "{path}: the row is found by its id");
        let now = spec.get_param(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let shown = c.shown_of(now);
        assert!(holds(c, shown), "{path}: the slider holds the case's {shown}");
        // Where the slider puts a value, and back.
        let (lo, hi, _) = c.slider.attrs();
        let pos = c.slider.pos_of(shown);
        assert!(lo <= pos && pos <= hi, "{path}");
        let to = moved_value(c, shown);
        let moved = spec.with_param(&path, c.si_of(to)).unwrap_or_else(|e| panic!("{path} = {to}: {e}"));
        assert_eq!(moved.get_param(&path).unwrap(), c.si_of(to));
        let e = sorted(network_eigenvalues(&moved).unwrap_or_else(|e| panic!("{path} = {to}: {e}")));
        // The slack's angle only turns the frame: it alone may leave the
        // spectrum where it was.
        if c.key != "op.theta" {
            assert_ne!(e, base, "{path} = {to} moves the eigenvalues");
        }
        checked.push(path);
    }
    // 4 SG + 4 SG + 10 GFM + 8 GFL parameters, their op keys, T on 4
    // lines, G_pu and B_pu on 4 buses.
    assert_eq!(checked.len(), 4 + 2 + 4 + 2 + 10 + 2 + 8 + 2 + 4 + 8, "{checked:?}");
}

#[test]
fn the_locus_menu_names_machines_by_kind_with_the_rows_ranges() {
    let spec = four_bus();
    let menu = locus_params(&spec, &|_| None);
    let get = |p: &str| menu.iter().find(|m| m.path == p).unwrap_or_else(|| panic!("{p} on the menu"));
    let j = get("devices.SG1.J");
    assert_eq!(j.title(), "SG1 (SG): J (pu)");
    assert!(j.range.log && j.range.from < 3.5 && 3.5 < j.range.to);
    let f = get("devices.GFL4.fpll");
    assert_eq!(f.title(), "GFL4 (SGT_GFL): fpll (Hz)");
    assert_eq!(get("devices.GFM3.Dw").label, "GFM3 (SGT_GFM): Dw");
    let t = get("lines.L34.T");
    assert_eq!((t.title().as_str(), t.range.log), ("Line L34: T", false));
    assert!(t.range.from < 0.99 && 0.99 < t.range.to);
    let b = get("buses.B1.B_pu");
    assert!(b.range.log && b.range.from <= 1e-5 && 1e-5 < b.range.to, "{b:?}");
    assert_eq!(get("devices.SG1.op.theta").unit, "deg");
    // No machine is labelled by a paper mode.
    for m in &menu {
        assert!(!m.label.contains("(GFL)") && !m.label.contains("(GFM)"), "{}", m.label);
    }
}

#[test]
fn each_kind_has_its_own_colour_apart_from_the_paper_modes() {
    use hvc::plot::palette::mode_color;
    let mut spec = four_bus();
    spec.devices.extend(four_bus_no_dc().device("GFL4").cloned());
    let mut seen: Vec<(String, (u8, u8, u8))> =
        ["GFM", "GFL", "HYB_DROOP", "HYB_PLL", "other"].iter().map(|m| (m.to_string(), mode_color(m))).collect();
    for k in MACHINE_KINDS {
        let d = spec.devices.iter().find(|d| d.machine.as_ref().is_some_and(|m| m.kind == k)).unwrap();
        let name = device_kind_name(d);
        let c = mode_color(&name);
        assert!(seen.iter().all(|(_, x)| *x != c), "{name}: {c:?} is taken: {seen:?}");
        seen.push((name, c));
    }
}

#[test]
fn an_inverter_keeps_exactly_the_gains_its_mode_has() {
    use hvc::page::network::catalogue::device_controls;
    // The rows of the paper's inverter are the single-device controls of
    // its mode, less the operating point the editor sets as fields: the
    // same rows, in the same order, with the same scale as before.
    for p in ["net-feeder", "net-ring"] {
        let spec = network_preset(p).unwrap();
        for d in &spec.devices {
            let want: Vec<(&str, &str, f64)> = device_controls()
                .filter(|c| !c.path.starts_with("op.") && c.num().group.applies_to(d.mode))
                .map(|c| (c.id, c.path, c.per_si))
                .collect();
            let got: Vec<(&str, &str, f64)> = device_rows(d).iter().map(|c| (c.id, c.key, c.per_si)).collect();
            assert_eq!(got, want, "{p} {}", d.name);
            assert!(got.len() >= 5, "{p} {}: {got:?}", d.name);
        }
    }
}

/// The editor's form of a machine is its own rows (kind in the heading, no
/// inverter mode select, no rating), a pu bus is edited in pu, a line
/// shows its ratio; each row's box holds the case's value.
#[test]
fn editor_forms_show_a_machine_its_own_rows_and_a_pu_bus_its_pu_shunt() {
    use hvc::page::network::editor_form::edit_form;
    use hvc::plot::diagram::DiagramHit;
    let spec = four_bus();
    let sg = edit_form(&spec, &DiagramHit::Device("SG1".into()));
    assert!(sg.contains("SG at bus B1"), "{sg}");
    assert!(sg.contains("data-key=\"J\"") && sg.contains("data-key=\"op.theta\""), "{sg}");
    assert!(!sg.contains("data-key=\"ctrl.") && !sg.contains("Rating S"), "{sg}");
    let gfm = edit_form(&spec, &DiagramHit::Device("GFM3".into()));
    assert!(gfm.contains("data-key=\"Dw\" value=\"0.05\""), "{gfm}");
    let bus = edit_form(&spec, &DiagramHit::Bus("B1".into()));
    assert!(bus.contains("data-key=\"G_pu\" value=\"0.6\"") && !bus.contains("Shunt C (F)"), "{bus}");
    let line = edit_form(&spec, &DiagramHit::Line("L34".into()));
    assert!(line.contains("data-key=\"T\" value=\"0.99\""), "{line}");
}

/// The add-device form offers SimplusGT's kinds; an SG added through it on
/// a new bus of the feeder is a machine with the default case's data on a
/// shunt bus (SimplusGT's B_pu 1e-5), and the edited network solves with
/// the machine's states in it.
#[test]
fn an_sg_added_from_the_form_is_a_machine_on_a_shunt_bus_and_the_network_solves() {
    use hvc::page::network::editor::{Edit, NetworkEditor};
    use hvc::page::network::editor_form::{add_edit, add_form, NewElement};
    let mut ed = NetworkEditor::from_preset("net-feeder").unwrap();
    let form = add_form(ed.spec(), NewElement::Device);
    for k in ["SG", "SGT_GFM", "SGT_GFL", "SGT_GFL_NO_DC"] {
        assert!(form.contains(&format!("value=\"{k}\"")), "{k} offered: {form}");
    }
    let values = |k: &str| {
        match k {
            "name" => "sg",
            "kind" => "SG",
            "mode" => "GFM",
            "bus" => "B9",
            "connect" => "B0",
            "Zg" => "0.1",
            "Rg" => "0.05",
            "S" => "1000",
            "op.P" => "0.2",
            "op.Q" => "0",
            "preset" => "paper-demo",
            _ => "",
        }
        .to_string()
    };
    let (edit, _) = add_edit(ed.spec(), NewElement::Device, values).unwrap();
    assert!(matches!(&edit, Edit::AddDevice(nd) if nd.machine.is_some()));
    let n_before = network_eigenvalues(ed.spec()).unwrap().len();
    ed.apply(&edit).unwrap();
    let d = ed.spec().device("sg").unwrap();
    assert_eq!(d.machine.as_ref().map(|m| m.kind.word()), Some("SG"));
    let bus = ed.spec().buses.iter().find(|b| b.name == "B9").unwrap();
    assert_eq!(bus.b_pu, Some(1e-5));
    // 4 SG states, 2 bus voltages, 2 line currents more.
    assert_eq!(network_eigenvalues(ed.spec()).unwrap().len(), n_before + 8);
}
