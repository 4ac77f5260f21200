//! The network editor's forms natively (`page::network::editor_form`): the
//! form of each element, a new element's form whose defaults make a valid
//! edit, the edits a changed field asks for, and where a rejection goes.
#![cfg(not(target_arch = "wasm32"))]

use hvc::model::mode::{AxisLoop, Mode, SyncKind};
use hvc::model::scenario::OpSpec;
use hvc::page::network::editor::{Edit, EditErrorKind, NetworkEditor};
use hvc::page::network::editor_form::{add_edit, add_form, edit_form, error_field, field_edit, read_field, NewElement};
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

/// The text of the `<label>` of field `id`.
fn label_of(html: &str, id: &str) -> String {
    let at = html.find(&format!("<label for=\"{id}\">")).unwrap_or_else(|| panic!("no label of {id} in {html}"));
    let rest = &html[at..];
    rest[rest.find('>').unwrap() + 1..rest.find("</label>").unwrap()].to_string()
}

#[test]
fn the_editor_shows_a_rating_in_kva_and_a_shunt_in_microfarads() {
    let spec = feeder().spec().clone();
    let gfm = DiagramHit::Device("gfm".into());
    let h = edit_form(&spec, &gfm);
    assert_eq!(label_of(&h, "ed-S"), "Rating S (kVA)");
    assert_eq!(form_value(&h, "ed-S").parse::<f64>().unwrap(), spec.get_param("devices.gfm.S").unwrap() / 1e3);
    let b0 = spec.buses.iter().find(|b| !b.in_pu() && b.c > 0.0).expect("net-feeder has a floating bus");
    let h = edit_form(&spec, &DiagramHit::Bus(b0.name.clone()));
    assert_eq!(label_of(&h, "ed-C"), "Shunt C (µF)");
    assert!((form_value(&h, "ed-C").parse::<f64>().unwrap() - b0.c * 1e6).abs() < 1e-9 * b0.c * 1e6);
    let h = edit_form(&spec, &DiagramHit::Line("L1".into()));
    assert_eq!(label_of(&h, "ed-Rg"), "Resistance R<sub>g</sub> (Ω)");
    // The new-element forms too, with defaults in those units.
    let h = add_form(&spec, NewElement::Device);
    assert!(label_of(&h, "ed-S").starts_with("Rating S (kVA"), "{}", label_of(&h, "ed-S"));
    assert_eq!(form_value(&h, "ed-S"), "1");
    let h = add_form(&spec, NewElement::Bus);
    assert_eq!((label_of(&h, "ed-C").as_str(), form_value(&h, "ed-C").as_str()), ("Shunt C (µF)", "10"));
    for h in [edit_form(&spec, &gfm), add_form(&spec, NewElement::Device), add_form(&spec, NewElement::Bus)] {
        assert!(!h.contains("(VA") && !h.contains("(F)"), "no SI label left: {h}");
    }
}

#[test]
fn typing_2_in_the_kva_box_stores_2000_va_and_10_microfarads_store_1e_5_farad() {
    let mut ed = feeder();
    let spec = ed.spec().clone();
    let gfm = DiagramHit::Device("gfm".into());
    let e = field_edit(&spec, &gfm, "S", |_| "2".to_string(), true).unwrap().unwrap();
    assert_eq!(e, Edit::Set { path: "devices.gfm.S".into(), value: 2000.0 });
    ed.apply(&e).unwrap();
    assert_eq!(ed.spec().get_param("devices.gfm.S").unwrap(), 2000.0, "the scenario stays in VA");
    // The form shows it back in kVA.
    assert_eq!(form_value(&edit_form(ed.spec(), &gfm), "ed-S"), "2");
    // A new bus of 10 µF holds 1e-5 F; a decimal comma reads as the point.
    let html = add_form(ed.spec(), NewElement::Bus);
    let vals = |k: &str| if k == "C" { "4,7".to_string() } else { form_value(&html, &format!("ed-{k}")) };
    let (edit, _) = add_edit(ed.spec(), NewElement::Bus, vals).unwrap();
    match edit {
        Edit::AddBus { c, .. } => assert!((c - 4.7e-6).abs() < 1e-18, "{c}"),
        e => panic!("{e:?}"),
    }
}

#[test]
fn a_bad_value_is_refused_in_the_unit_the_box_shows() {
    let spec = feeder().spec().clone();
    let x = read_field(&spec, "devices.gfm.S", "2000").unwrap_err();
    assert_eq!((x.kind.clone(), x.field.as_str()), (EditErrorKind::OutOfRange, "devices.gfm.S"));
    assert!(x.message.contains("Rating S must be 0.1 to 1000 kVA") && x.message.contains("2000 kVA"), "{x}");
    let x = read_field(&spec, "devices.gfm.S", "abc").unwrap_err();
    assert_eq!(x.kind, EditErrorKind::NotANumber);
    assert!(x.message.contains("in kVA") && !x.message.contains("devices.gfm"), "{x}");
    let x = read_field(&spec, "devices.gfm.S", "").unwrap_err();
    assert!(x.message.contains("enter a value in kVA, for example 1"), "{x}");
    let x = read_field(&spec, "lines.L1.Zg", "0").unwrap_err();
    assert!(x.message.contains("above 0 and at most 100 pu"), "{x}");
    // The add form's rating is read the same way.
    let html = add_form(&spec, NewElement::Device);
    let vals =
        |k: &str| if k == "S" { "0.01".to_string() } else { form_value(&html, &format!("ed-{}", k.replace('.', "-"))) };
    let x = add_edit(&spec, NewElement::Device, vals).unwrap_err();
    assert!(x.field.ends_with(".S") && x.message.contains("kVA"), "{x}");
}

#[test]
fn vff_and_dec_are_switches_in_the_editor_and_a_fraction_shows_as_on_with_a_note() {
    let mut ed = feeder();
    let spec = ed.spec().clone();
    let d = spec.devices.iter().find(|d| d.machine.is_none()).unwrap();
    let hit = DiagramHit::Device(d.name.clone());
    let h = edit_form(&spec, &hit);
    for id in ["vff", "dec"] {
        let at = h.find(&format!("id=\"ed-g-{id}\"")).unwrap_or_else(|| panic!("no {id} switch"));
        let tag = &h[h[..at].rfind('<').unwrap()..at + h[at..].find('>').unwrap()];
        assert!(tag.contains("type=\"checkbox\"") && tag.contains("role=\"switch\""), "{tag}");
        assert_eq!(tag.contains(" checked"), spec.get_param(&format!("devices.{}.ctrl.{id}", d.name)).unwrap() != 0.0);
        assert!(!h.contains(&format!("id=\"ed-g-{id}-number\"")), "no number box for a switch");
    }
    let path = format!("devices.{}.ctrl.vff", d.name);
    ed.apply(&Edit::Set { path: path.clone(), value: 0.5 }).unwrap();
    let h = edit_form(ed.spec(), &hit);
    let at = h.find("id=\"ed-g-vff\"").unwrap();
    assert!(h[at..at + 200].contains(" checked"), "a fraction shows as on");
    assert!(h.contains("vff = 0.5 (from a file or link)"), "with its note");
    // A SimplusGT device has no such switch.
    let sgt = NetworkEditor::from_preset("simplus-4bus").unwrap();
    let m = sgt.spec().devices.iter().find(|d| d.machine.is_some()).unwrap();
    assert!(!edit_form(sgt.spec(), &DiagramHit::Device(m.name.clone())).contains("ed-g-vff"));
}
