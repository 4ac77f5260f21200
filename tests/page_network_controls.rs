//! The network view's own controls natively (`page::network::view_controls`):
//! what they show for a view, and the changes typed text asks for, each bad
//! value a sentence with the view kept.
#![cfg(not(target_arch = "wasm32"))]

use hvc::page::catalogue::Slider;
use hvc::page::network::view::{NetStep, NetView};
use hvc::page::network::view_controls::{net_controls, parse_value, slider_value, value_slider};

#[test]
fn the_controls_show_the_view() {
    let v = NetView::default();
    let c = net_controls(&v);
    assert!(c.presets_html.contains(&format!("<option value=\"{}\" selected>", v.preset)), "{}", c.presets_html);
    assert!(c.presets_html.contains("empty: build your own"));
    assert!(c.paths_html.contains(&format!("<option value=\"{}\" selected>", v.path)), "{}", c.paths_html);
    assert!(c.buses_html.contains(&format!("<option value=\"{}\" selected>", v.bus)), "{}", c.buses_html);
    assert_eq!((c.range, c.value.to_bits()), (v.range, v.value().to_bits()));
    match &v.step {
        NetStep::Param(to) => assert_eq!((c.step_kind, c.step_to.parse::<f64>().unwrap()), ("param", *to)),
        NetStep::Trip(l) => assert!(c.step_kind == "trip" && c.trips_html.contains(&format!("\"{l}\" selected"))),
    }
    let edited = NetView { preset: "my network".into(), ..Default::default() };
    let c = net_controls(&edited);
    assert!(c.presets_html.contains("<option value=\"my network\" selected>my network</option>"));
    assert_eq!(c.preset_text, "Your own network (edited or imported).");
}

#[test]
fn typed_values_are_read_once_and_bad_ones_are_sentences() {
    assert_eq!(parse_value(" 0,5 ", "Zg"), Ok(0.5));
    assert!(parse_value("", "Zg").unwrap_err().contains("Enter a value for Zg"));
    assert!(parse_value("abc", "Zg").unwrap_err().contains("is not a number; enter Zg"));
    let mut v = NetView::default();
    let before = v.range;
    assert_eq!(v.set_range("1", "1"), Err("The range needs two different ends.".into()));
    assert!(v.set_range("x", "2").unwrap_err().contains(&format!("the start of the {} range", v.path)));
    assert_eq!(v.range, before, "a refused range keeps the last");
    // The default view's parameter is the GFM rating: its boxes read kVA.
    assert_eq!(v.path, "devices.gfm.S");
    v.set_range("0.1", "0,3").unwrap();
    assert_eq!(v.range, (100.0, 300.0));
    assert!(v.set_step("trip", "", "").unwrap_err().contains("no line in service"));
    v.set_step("param", "", "0.2").unwrap();
    assert_eq!(v.step, NetStep::Param(200.0));
    v.set_step("trip", "L1", "").unwrap();
    assert_eq!(v.step, NetStep::Trip("L1".into()));
}

#[test]
fn the_value_slider_is_logarithmic_over_a_decade_and_reads_back() {
    assert!(matches!(value_slider((100.0, 3000.0)), Slider::Log { .. }));
    assert!(matches!(value_slider((0.1, 0.5)), Slider::Lin { .. }));
    assert!(matches!(value_slider((1.0, 1.0)), Slider::Lin { min: 0.0, max: 1.0, .. }), "a degenerate range");
    for range in [(100.0, 3000.0), (0.1, 0.5)] {
        let s = value_slider(range);
        let v = 0.3 * range.0 + 0.7 * range.1;
        assert!((slider_value(range, s.pos_of(v)) - v).abs() < 1e-3 * v, "{range:?}");
    }
}

#[test]
fn presets_paths_and_files_load_or_say_why() {
    let mut v = NetView::default();
    v.load_preset("empty").unwrap();
    assert!(v.spec().devices.is_empty());
    assert!(v.load_preset("no-such-preset").is_err());
    v.load_preset("net-feeder").unwrap();
    let other = v.spec().param_paths().into_iter().find(|p| *p != v.path).unwrap();
    v.set_path(&other).unwrap();
    assert_eq!(v.path, other);
    assert!(v.set_path("devices.nobody.S").is_err());
    assert_eq!(v.path, other, "a refused path keeps the last");
    let json = v.spec().to_json();
    v.load_file("mine.json", &json).unwrap();
    assert_eq!((v.preset.as_str(), v.spec().to_json()), ("mine", json));
    let e = v.load_file("bad.json", "{").unwrap_err();
    assert!(e.starts_with("bad.json was not loaded: "), "{e}");
}

#[test]
fn an_edited_preset_keeps_its_explanation_marked_edited() {
    use hvc::page::network::editor::{Edit, Element};
    let mut v = NetView::default();
    v.load_preset("net-feeder").unwrap();
    let before = net_controls(&v).preset_text;
    assert!(!before.is_empty());
    v.ed.apply(&Edit::InService { element: Element::Device, name: "gfm".into(), on: false }).unwrap();
    v.after_edit();
    assert_eq!(v.preset, "net-feeder (edited)");
    let after = net_controls(&v).preset_text;
    assert_eq!(after, format!("Edited from net-feeder: {before}"));
}

#[test]
fn the_locus_parameter_is_named_and_shown_in_the_page_units() {
    let mut v = NetView::default();
    v.load_preset("net-feeder").unwrap();
    let c = net_controls(&v);
    // The rating: named after its device, in kVA, the boxes scaled.
    assert_eq!(c.label.title(), "gfm (GFM): rating S (kVA)");
    assert_eq!(c.label.shown_of(c.value), 1.0);
    assert!(c.paths_html.contains(">gfm (GFM): rating S (kVA)</option>"), "{}", c.paths_html);
    assert!(c.paths_html.contains(">Bus B0: C (µF)</option>"), "{}", c.paths_html);
    assert!(!c.paths_html.contains(">devices.") && !c.paths_html.contains("(F)<"), "{}", c.paths_html);
    if let NetStep::Param(to) = v.step {
        assert_eq!(c.step_to_shown.parse::<f64>().unwrap(), to / 1000.0);
    }
    // A filter capacitance in µF: typed 22 µF is 22e-6 F in the file.
    v.set_path("devices.gfl.filter.Cf").unwrap();
    assert_eq!(net_controls(&v).label.title(), "gfl (GFL): Cf (µF)");
    v.set_range("5", "50").unwrap();
    assert!((v.range.0 - 5e-6).abs() < 1e-18 && (v.range.1 - 5e-5).abs() < 1e-17, "{:?}", v.range);
}
