//! The one-line diagram of every network preset: the SVG holds each
//! device's name and each line's label, and a click at a device's symbol
//! centre finds that device. The SVGs land in the temp directory
//! (`hvc-diagram-PRESET.svg`) to be looked at.
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::network::linearise_network;
use hvc::model::network::presets::{network_preset, NETWORK_PRESETS};
use hvc::page::network::diagram_data::{diagram_data, line_xg_pu};
use hvc::plot::diagram::{diagram_svg, hit_test, layout, line_text, DiagramHit, PowerUnits};

/// The text elements of an SVG, trimmed.
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| Some(t.split_once('>')?.1.split_once("</text>")?.0.trim().to_string()))
        .collect()
}

#[test]
fn every_preset_draws_every_part_and_hit_tests_its_devices() {
    for p in NETWORK_PRESETS {
        let spec = network_preset(p.name).unwrap();
        let lin = linearise_network(&spec).unwrap();
        for (w, h) in [(600, 260), (900, 400)] {
            let mut data = diagram_data(&spec, Some(&lin.op), None, PowerUnits::Pu, 1.0);
            data.highlight = Some(DiagramHit::Device(spec.devices[0].name.clone()));
            let svg = diagram_svg(&data, w, h).unwrap();
            std::fs::write(std::env::temp_dir().join(format!("hvc-diagram-{}-{w}.svg", p.name)), &svg).unwrap();
            let l = layout(&data, w, h);
            let t = texts(&svg);
            let has = |s: &str| t.iter().any(|x| x == s);
            for d in &spec.devices {
                assert!(has(&d.name) || has(&format!("{} (out)", d.name)), "{} {}: {t:?}", p.name, d.name);
                let at = l.devices.iter().find(|x| x.name == d.name).unwrap();
                assert_eq!(
                    hit_test(&l, at.center.0, at.center.1),
                    Some(DiagramHit::Device(d.name.clone())),
                    "{}",
                    p.name
                );
            }
            for line in &spec.lines {
                let text = line_text(line_xg_pu(&spec, &line.name));
                assert!(has(&text), "{}: {text}", p.name);
                assert!(has(&line.name) || has(&format!("{} (out)", line.name)), "{}: {}", p.name, line.name);
                let at = l.lines.iter().find(|x| x.name == line.name).unwrap();
                let mid = (0.5 * (at.points[1].0 + at.points[2].0), at.points[1].1);
                assert_eq!(hit_test(&l, mid.0, mid.1), Some(DiagramHit::Line(line.name.clone())), "{}", p.name);
            }
            // No two device boxes overlap; every box is on the canvas.
            for (i, a) in l.devices.iter().enumerate() {
                assert!(a.hit.x0 >= 0.0 && a.hit.x1 <= w as f64 && a.hit.y1 <= h as f64, "{} {w}x{h}: {a:?}", p.name);
                for b in &l.devices[i + 1..] {
                    assert!(!a.hit.overlaps(&b.hit), "{} {w}x{h}: {} and {}", p.name, a.name, b.name);
                }
            }
        }
    }
}

/// SimplusGT's 4-bus case at the page's sizes: no infinite bus drawn, the
/// two SGs as machines (the slack marked), the GFM and GFL as converters
/// named by kind, each bus's pu shunt beside its device, no paper mode and
/// no rating anywhere; written to `target/e2e/diagram-simplus-4bus-W.svg`
/// to be looked at.
#[test]
fn simplus_4bus_draws_machines_converters_and_the_slack_without_a_grid() {
    let spec = network_preset("simplus-4bus").unwrap();
    let lin = linearise_network(&spec).unwrap();
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/e2e");
    std::fs::create_dir_all(&dir).unwrap();
    for (w, h) in [(600, 260), (900, 400)] {
        let data = diagram_data(&spec, Some(&lin.op), None, PowerUnits::Pu, 1.0);
        assert!(data.grid.is_none());
        let svg = diagram_svg(&data, w, h).unwrap();
        std::fs::write(dir.join(format!("diagram-simplus-4bus-{w}.svg")), &svg).unwrap();
        let t = texts(&svg);
        let has = |s: &str| t.iter().any(|x| x == s);
        assert!(!has("grid") && !svg.contains("kVA"), "{t:?}");
        assert!(has("SG") && has("SG, slack") && has("GFM droop") && has("GFL, DC link"), "{t:?}");
        assert_eq!(t.iter().filter(|x| x.contains("slack")).count(), 1, "{t:?}");
        // The solved slack delivers what the shunts and lines take beyond the
        // other three set-points (1.5 pu): between 0 and 1 pu here.
        let slack = t.iter().find(|x| x.ends_with('\u{b0}')).unwrap();
        let p: f64 = slack.strip_prefix("P ").unwrap().split(' ').next().unwrap().parse().unwrap();
        assert!(p > 0.0 && p < 1.0 && slack.ends_with("V 1  \u{3b8} 0\u{b0}"), "{slack}");
        assert!(has("P 0.5 pu  V 1") && has("P 0.5  Q -0.2 pu"), "{t:?}");
        assert!(has("G 0.75") && has("G 0.05") && t.iter().filter(|x| *x == "B 1e-5 pu").count() == 4, "{t:?}");
        for paper in ["GFM", "GFL", "H-D", "H-P"] {
            assert!(!has(paper), "{w}: a paper mode glyph {paper} on SimplusGT's devices");
        }
        let l = layout(&data, w, h);
        // The slack's bus leads the row.
        assert_eq!(l.buses[0].name, "B1");
        for (i, a) in l.devices.iter().enumerate() {
            assert!(a.hit.x0 >= 0.0 && a.hit.x1 <= w as f64 && a.hit.y1 <= h as f64, "{w}x{h}: {a:?}");
            for b in &l.devices[i + 1..] {
                assert!(!a.hit.overlaps(&b.hit), "{w}x{h}: {} and {}", a.name, b.name);
            }
        }
    }
}
