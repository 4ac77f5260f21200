//! What a screen reader and a keyboard get in the network view, without
//! the browser: the value slider's text with its unit (`aria-valuetext`),
//! and the one-line diagram's keyboard targets, one button per device,
//! line and bus laid over the canvas where the diagram drew it, so Tab
//! reaches every element and Enter opens its editor as a click does.

use super::catalogue::{known_from_catalogue, locus_params};
use super::view::NetView;
use crate::page::html::{esc, fmt_num};
use crate::plot::diagram::{DiagramHit, DiagramLayout, Rect};

/// A value with its unit as a screen reader should say it: `"0.05 pu"`,
/// the number as the page's boxes show it; no unit, the number alone.
pub fn value_text(v: f64, unit: &str) -> String {
    if unit.is_empty() {
        fmt_num(v)
    } else {
        format!("{} {unit}", fmt_num(v))
    }
}

/// The value slider's `aria-valuetext`: the locus parameter's value `v`
/// in the unit the locus menu gives it.
pub fn locus_value_text(net: &NetView, v: f64) -> String {
    let unit = locus_params(net.spec(), &known_from_catalogue)
        .into_iter()
        .find(|p| p.path == net.path)
        .map(|p| p.unit)
        .unwrap_or_default();
    value_text(v, &unit)
}

/// A keyboard target of the diagram: the element, what a screen reader
/// says for it, and the box it covers in CSS pixels of the canvas.
#[derive(Clone, Debug, PartialEq)]
pub struct DiagramTarget {
    pub hit: DiagramHit,
    pub label: String,
    pub rect: Rect,
}

/// The diagram's keyboard targets in Tab order (devices, then lines, then
/// buses, each as the layout placed them, left to right), for a layout
/// drawn at `px_per_css` backend pixels per CSS pixel. The infinite bus
/// has no editor and no target.
pub fn diagram_targets(l: &DiagramLayout, px_per_css: f64) -> Vec<DiagramTarget> {
    let k = if px_per_css.is_finite() && px_per_css > 0.0 { px_per_css } else { 1.0 };
    let css = |r: &Rect| Rect { x0: r.x0 / k, y0: r.y0 / k, x1: r.x1 / k, y1: r.y1 / k };
    let state = |on: bool| if on { "" } else { ", out of service" };
    let mut out = Vec::new();
    let mut devices: Vec<_> = l.devices.iter().collect();
    devices.sort_by(|a, b| a.center.0.total_cmp(&b.center.0));
    for d in devices {
        let detail = d.text.iter().skip(1).cloned().collect::<Vec<_>>().join(", ");
        let label = if detail.is_empty() {
            format!("Device {}{}: open its editor", d.name, state(d.in_service))
        } else {
            format!("Device {} ({detail}){}: open its editor", d.name, state(d.in_service))
        };
        out.push(DiagramTarget { hit: DiagramHit::Device(d.name.clone()), label, rect: css(&d.hit) });
    }
    for line in &l.lines {
        // The label's box is the last pointer target: a compact place for the focus ring.
        let Some(r) = line.hit.last() else { continue };
        let label = format!("Line {}, {}{}: open its editor", line.name, line.text, state(line.in_service));
        out.push(DiagramTarget { hit: DiagramHit::Line(line.name.clone()), label, rect: css(r) });
    }
    let mut buses: Vec<_> = l.buses.iter().collect();
    buses.sort_by(|a, b| a.bar.x0.total_cmp(&b.bar.x0));
    for b in buses {
        let label = format!("Bus {}: open its editor", b.name);
        // The bar is a few pixels thin: the target reaches above it to the name.
        let mut r = css(&b.bar);
        r.y0 -= 10.0;
        r.y1 += 4.0;
        out.push(DiagramTarget { hit: DiagramHit::Bus(b.name.clone()), label, rect: r });
    }
    out
}

/// The buttons of `targets` (`data-k` the index), absolutely placed over
/// the canvas (the stylesheet makes them transparent to the pointer).
pub fn diagram_keys_html(targets: &[DiagramTarget]) -> String {
    targets
        .iter()
        .enumerate()
        .map(|(k, t)| {
            let r = &t.rect;
            format!(
                "<button type=\"button\" class=\"diagram-key\" data-k=\"{k}\" aria-label=\"{}\" \
                 style=\"left:{:.0}px;top:{:.0}px;width:{:.0}px;height:{:.0}px\"></button>",
                esc(&t.label),
                r.x0,
                r.y0,
                (r.x1 - r.x0).max(8.0),
                (r.y1 - r.y0).max(8.0)
            )
        })
        .collect()
}
