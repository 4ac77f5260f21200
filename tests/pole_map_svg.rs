//! The pole map renders natively to SVG, with one cross per pole at the
//! right place and labelled axes.
#![cfg(not(target_arch = "wasm32"))]

use hvc::plot::pole_map::{pole_map_svg, PoleMapData, PoleSeries};
use std::f64::consts::TAU;

/// Centres of the crosses drawn in `stroke` colour: a cross is two `<line>`
/// elements with the same midpoint.
fn cross_centres(svg: &str, stroke: &str) -> Vec<(f64, f64)> {
    let attr = |el: &str, name: &str| -> f64 {
        let key = format!(" {name}=\"");
        let start = el.find(&key).unwrap() + key.len();
        let end = start + el[start..].find('"').unwrap();
        el[start..end].parse().unwrap()
    };
    let mids: Vec<(f64, f64)> = svg
        .split("<line")
        .skip(1)
        .map(|el| &el[..el.find("/>").unwrap()])
        .filter(|el| el.contains(&format!("stroke=\"{stroke}\"")))
        .map(|el| ((attr(el, "x1") + attr(el, "x2")) / 2.0, (attr(el, "y1") + attr(el, "y2")) / 2.0))
        .collect();
    assert_eq!(mids.len() % 2, 0, "crosses are pairs of lines");
    mids.chunks(2)
        .map(|pair| {
            assert!((pair[0].0 - pair[1].0).abs() <= 1.0 && (pair[0].1 - pair[1].1).abs() <= 1.0);
            pair[0]
        })
        .collect()
}

#[test]
fn svg_pole_map_has_a_cross_per_pole_in_order_and_labelled_axes() {
    // Poles in 1/s and rad/s: a left-half-plane pair and one unstable pole.
    let poles = vec![(-40.0, 2.0 * TAU * 100.0), (-40.0, -2.0 * TAU * 100.0), (10.0, 0.0)];
    let data = PoleMapData {
        series: vec![PoleSeries { label: "test poles".into(), color: (0x12, 0x34, 0x56), points: poles.clone() }],
        pixel_ratio: 1.0,
    };
    let svg = pole_map_svg(&data, 640, 400).expect("SVG renders");

    assert!(svg.starts_with("<svg"), "an SVG document");
    assert!(svg.contains("Re λ  (1/s)"), "real axis labelled in 1/s");
    assert!(svg.contains("Im λ / 2π  (Hz)"), "imaginary axis labelled in Hz");
    assert!(svg.contains("test poles"), "legend names the series");
    assert!(svg.contains("unstable"), "right-half plane marked");

    // One cross per pole plus one in the legend (drawn last).
    let centres = cross_centres(&svg, "#123456");
    assert_eq!(centres.len(), poles.len() + 1, "{centres:?}");
    let (p0, p1, p2) = (centres[0], centres[1], centres[2]);
    assert!((p0.0 - p1.0).abs() < 1.0, "same real part, same x");
    assert!(p0.1 < p1.1, "positive frequency above negative frequency");
    assert!(p2.0 > p0.0, "the unstable pole lies to the right");
    assert!((p2.1 - (p0.1 + p1.1) / 2.0).abs() < 1.0, "zero frequency midway");
    assert!(centres.iter().all(|&(x, y)| (0.0..640.0).contains(&x) && (0.0..400.0).contains(&y)));
}
