//! The network editor's forms natively (`page::network::editor_form`): the
//! form of each element, a new element's form whose defaults make a valid
//! edit, the edits a changed field asks for, and where a rejection goes.
#![cfg(not(target_arch = "wasm32"))]

use hvc::model::mode::{AxisLoop, Mode, SyncKind};
use hvc::model::scenario::OpSpec;
use hvc::page::network::editor::{Edit, EditErrorKind, NetworkEditor};
use hvc::page::network::editor_form::{add_edit, add_form, edit_form, error_field, field_edit, NewElement};
use hvc::plot::diagram::DiagramHit;

/// The value the form's HTML gives field `id` (a box's `value`, a select's
/// selected option).
fn form_value(html: &str, id: &str) -> String {
    let at = html.find(&format!("id=\"{id}\"")).unwrap_or_else(|| panic!("no {id} in {html}"));
    let rest = &html[at..];
    if html[..at].ends_with("<select ") {
        let end = rest.find("</select>").unwrap();
        let sel = rest[..end].find(" selected>").map(|k| &rest[..k]).unwrap_or(&rest[..end]);
        let v = sel.rfind("value=\"").unwrap();
        return sel[v + 7..].split('"').next().unwrap().to_string();
    }
    let v = rest.find("value=\"").unwrap();
    rest[v + 7..].split('"').next().unwrap().to_string()
}

fn feeder() -> NetworkEditor {
    NetworkEditor::from_preset("net-feeder").unwrap()
}

#[test]
fn every_element_has_its_form_and_a_pll_v_v_device_shows_its_pll_gains() {
    let mut ed = feeder();
    let spec = ed.spec().clone();
    for d in &spec.devices {
        let h = edit_form(&spec, &DiagramHit::Device(d.name.clone()));
        for id in ["ed-mode", "ed-in-service", "ed-S", "ed-op-kind", "ed-op-P"] {
            assert!(h.contains(&format!("id=\"{id}\"")), "{id} in the form of {}", d.name);
        }
        assert_eq!(h.contains("id=\"ed-g-kp-pll\""), d.mode.sync == SyncKind::Pll, "{}", d.name);
    }
    for l in &spec.lines {
        let h = edit_form(&spec, &DiagramHit::Line(l.name.clone()));
        assert_eq!(
            form_value(&h, "ed-Zg").parse::<f64>().unwrap(),
            spec.get_param(&format!("lines.{}.Zg", l.name)).unwrap()
        );
    }
    assert!(edit_form(&spec, &DiagramHit::Device("nobody".into())).is_empty());
    let odd = Mode { sync: SyncKind::Pll, d_loop: AxisLoop::Voltage, q_loop: AxisLoop::Voltage };
    let name = spec.devices[0].name.clone();
    ed.apply(&Edit::SetMode { device: name.clone(), mode: odd }).unwrap();
    let h = edit_form(ed.spec(), &DiagramHit::Device(name));
    assert!(h.contains("id=\"ed-g-kp-pll\""), "PLL gains");
    assert!(h.contains("(as in the file)") && form_value(&h, "ed-mode") == odd.to_string());
}

#[test]
fn a_new_elements_defaults_make_an_edit_the_network_takes() {
    for what in [NewElement::Bus, NewElement::Device, NewElement::Line] {
        let mut ed = feeder();
        let html = add_form(ed.spec(), what);
        let (edit, hit) =
            add_edit(ed.spec(), what, |k| form_value(&html, &format!("ed-{}", k.replace('.', "-")))).unwrap();
        let name = form_value(&html, "ed-name");
        let (devices, lines) = (ed.spec().devices.len(), ed.spec().lines.len());
        match (&hit, what) {
            (DiagramHit::Device(n), NewElement::Device)
            | (DiagramHit::Line(n), NewElement::Line)
            | (DiagramHit::Bus(n), NewElement::Bus) => {
                assert_eq!(*n, name)
            }
            h => panic!("{h:?}"),
        }
        if what == NewElement::Line {
            // The default line joins two buses already joined: it may be
            // refused, but never for its numbers.
            if let Err(e) = ed.apply(&edit) {
                assert_ne!(e.kind, EditErrorKind::NotANumber, "{e}");
            }
            continue;
        }
        ed.apply(&edit).unwrap_or_else(|e| panic!("{what:?}: {e}"));
        // A new device on a new bus comes with its line.
        if what == NewElement::Device {
            assert_eq!((ed.spec().devices.len(), ed.spec().lines.len()), (devices + 1, lines + 1));
        }
    }
}

#[test]
fn a_new_device_can_hold_p_and_its_voltage_magnitude() {
    let mut ed = feeder();
    let html = add_form(ed.spec(), NewElement::Device);
    assert_eq!(form_value(&html, "ed-op-kind"), "PQ", "P and Q by default");
    assert_eq!(form_value(&html, "ed-op-V"), "1");
    let vals = |k: &str| match k {
        "op.kind" => "PV".to_string(),
        "op.P" => "0.3".to_string(),
        "op.V" => "1.02".to_string(),
        k => form_value(&html, &format!("ed-{}", k.replace('.', "-"))),
    };
    let (edit, hit) = add_edit(ed.spec(), NewElement::Device, vals).unwrap();
    ed.apply(&edit).unwrap();
    let DiagramHit::Device(name) = hit else { panic!("{hit:?}") };
    let d = ed.spec().device(&name).unwrap();
    assert!(matches!(d.op, OpSpec::PV { p, v } if p == 0.3 && v == 1.02), "{:?}", d.op);
    // The solved network holds the device's bus at that |V|.
    let lin = hvc::analysis::network::modal::linearise_network(ed.spec()).unwrap();
    let bus = &d.bus;
    let vm = lin.op.buses.iter().find(|b| &b.name == bus).unwrap().v;
    assert!((vm - 1.02).abs() < 1e-9, "|V| at {bus}: {vm}");
    // Letters in |V| are refused, naming the field.
    let bad = |k: &str| if k == "op.V" { "abc".to_string() } else { vals(k) };
    let e = add_edit(ed.spec(), NewElement::Device, bad).unwrap_err();
    assert!(e.field.ends_with("op.V"), "{}", e.field);
}

#[test]
fn a_changed_field_asks_for_its_edit() {
    let spec = feeder().spec().clone();
    let d = spec.devices.iter().find(|d| matches!(d.op, OpSpec::PQ { .. })).unwrap();
    let hit = DiagramHit::Device(d.name.clone());
    let vals = |k: &str| match k {
        "op.kind" => "PV".to_string(),
        "op.P" => "0,25".to_string(),
        "op.Q" => "0.1".to_string(),
        "mode" => "GFL".to_string(),
        _ => "abc".to_string(),
    };
    let e = field_edit(&spec, &hit, "op.kind", vals, true).unwrap().unwrap();
    assert_eq!(
        e,
        Edit::SetOp { device: d.name.clone(), op: OpSpec::PV { p: 0.25, v: 1.0 } },
        "a new kind starts neutral"
    );
    let e = field_edit(&spec, &hit, "op.Q", vals, true).unwrap().unwrap();
    assert_eq!(e, Edit::SetOp { device: d.name.clone(), op: OpSpec::PQ { p: 0.25, q: 0.1 } });
    let e = field_edit(&spec, &hit, "mode", vals, true).unwrap().unwrap();
    assert_eq!(e, Edit::SetMode { device: d.name.clone(), mode: Mode::GFL });
    let bad = |k: &str| if k == "op.P" { "abc".to_string() } else { vals(k) };
    let x = field_edit(&spec, &hit, "op.P", bad, true).unwrap().unwrap_err();
    assert_eq!((x.kind, x.field), (EditErrorKind::NotANumber, format!("devices.{}.op.P", d.name)));
    let e = field_edit(&spec, &DiagramHit::Line("L1".into()), "in_service", vals, false).unwrap().unwrap();
    assert!(matches!(e, Edit::InService { on: false, .. }));
    assert!(field_edit(&spec, &DiagramHit::Grid, "S", vals, true).is_none());
    assert!(field_edit(&spec, &hit, "", vals, true).is_none());
}

#[test]
fn a_rejection_goes_next_to_the_longest_key_it_ends_with() {
    let keys = || vec![("S".to_string(), "ed-S"), ("op.P".to_string(), "ed-op-P"), ("P".to_string(), "ed-P")];
    assert_eq!(error_field("devices.gfl.op.P", keys()), Some("ed-op-P"));
    assert_eq!(error_field("devices.gfl.S", keys()), Some("ed-S"));
    assert_eq!(error_field("devices.gfl.bus", keys()), None);
}
