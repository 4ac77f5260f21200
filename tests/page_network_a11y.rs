//! What the keyboard and a screen reader get in the network view
//! (src/page/network/a11y.rs): every device, line and bus of every preset's
//! diagram has a button where it is drawn, and Enter on it opens the
//! element a click at that place opens; the value slider says its unit.
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::network::linearise_network;
use hvc::model::network::presets::{network_preset, NETWORK_PRESETS};
use hvc::page::network::a11y::{diagram_keys_html, diagram_targets, locus_value_text, value_text};
use hvc::page::network::diagram_data::diagram_data;
use hvc::page::network::view::page_from_query;
use hvc::plot::diagram::{hit_test, layout, DiagramHit, PowerUnits};

#[test]
fn every_diagram_element_has_a_keyboard_target_where_a_click_finds_it() {
    for p in NETWORK_PRESETS {
        let spec = network_preset(p.name).unwrap();
        let lin = linearise_network(&spec).unwrap();
        for k in [1.0, 2.0] {
            let data = diagram_data(&spec, Some(&lin.op), None, PowerUnits::Pu, k);
            let (w, h) = ((700.0 * k) as u32, (280.0 * k) as u32);
            let l = layout(&data, w, h);
            let t = diagram_targets(&l, k);
            assert_eq!(t.len(), l.devices.len() + l.lines.len() + l.buses.len(), "{}", p.name);
            assert!(!t.iter().any(|x| x.hit == DiagramHit::Grid), "the infinite bus has no editor");
            for d in &spec.devices {
                assert!(t.iter().any(|x| x.hit == DiagramHit::Device(d.name.clone())), "{} {}", p.name, d.name);
            }
            for x in &t {
                let r = &x.rect;
                assert!(r.x0 >= -1.0 && r.x1 <= w as f64 / k + 1.0 && r.x1 > r.x0, "{} {:?} in the canvas", p.name, x);
                if matches!(x.hit, DiagramHit::Device(_) | DiagramHit::Line(_)) {
                    // The target's centre, in backend pixels, is where a click opens the same element.
                    let (cx, cy) = ((r.x0 + r.x1) / 2.0 * k, (r.y0 + r.y1) / 2.0 * k);
                    assert_eq!(hit_test(&l, cx, cy).as_ref(), Some(&x.hit), "{} k={k}: {}", p.name, x.label);
                }
                assert!(x.label.ends_with("open its editor"), "{}", x.label);
            }
            let html = diagram_keys_html(&t);
            assert_eq!(html.matches("<button").count(), t.len());
            assert!(!html.contains("NaN"), "{html}");
        }
    }
}

#[test]
fn the_value_slider_says_its_value_with_the_unit() {
    assert_eq!(value_text(0.05, "pu"), "0.05 pu");
    assert_eq!(value_text(3.0, ""), "3");
    let (_, _, mut v, errors) = page_from_query("view=network&net=net-feeder");
    assert!(errors.is_empty(), "{errors:?}");
    let line = v.spec().lines[0].name.clone();
    v.set_path(&format!("lines.{line}.Zg")).unwrap();
    assert_eq!(locus_value_text(&v, 0.5), "0.5 pu");
}
