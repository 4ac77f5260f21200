//! The one-line diagram of a network: buses as horizontal bars in one row
//! (the infinite bus first, or without one the slack device's bus, then the
//! others in depth-first order of a breadth-first tree from it, so every
//! bus sits right of the bus that feeds it), lines as orthogonal connectors
//! routed in lanes above the bars (a lane per overlap, so parallel lines
//! and rings never draw over one another or over a bus), each device as a
//! symbol hanging below its bus: the paper's inverter a circle with its
//! mode, a synchronous machine a circle with a tilde, SimplusGT's
//! converters the converter square (DC bar, AC tilde) labelled by kind; a
//! slack device is marked "slack", and a machine's shunt bus (G || C) is
//! written beside its symbol.
//!
//! [`layout`] is deterministic and separate from drawing: it returns the
//! pixel geometry of every element, which [`hit_test`] reads for clicks and
//! [`draw_diagram`] draws against any plotters backend. Plain data in
//! ([`DiagramData`]); the plot knows nothing of the model.

use super::palette::mode_color;
use super::style::{backend, AXIS, TEXT};
use super::PlotError;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The infinite bus.
#[derive(Clone, Debug, PartialEq)]
pub struct DiagramGrid {
    pub name: String,
    /// Voltage magnitude, pu.
    pub v_pu: f64,
}

/// A bus other than the infinite bus.
#[derive(Clone, Debug, PartialEq)]
pub struct DiagramBus {
    pub name: String,
    /// Shunt capacitance, F (0: none).
    pub c: f64,
    /// Shunt conductance, S (0: none).
    pub g: f64,
    /// The shunt in pu of the system base instead, `(G, B = w0 C)`.
    pub pu: Option<(f64, f64)>,
}

/// A line between two buses.
#[derive(Clone, Debug, PartialEq)]
pub struct DiagramLine {
    pub name: String,
    pub from: String,
    pub to: String,
    /// Reactance, pu of the system base.
    pub xg_pu: f64,
    pub in_service: bool,
}

/// What a device holds at its bus: its powers (pu of its rating for the
/// paper's inverter, of the system base for SimplusGT's devices), or, for
/// the slack, the voltage and angle it sets.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Setpoint {
    /// Active and reactive power.
    PQ { p: f64, q: f64 },
    /// Active power and voltage magnitude (pu).
    PV { p: f64, v: f64 },
    /// The slack: voltage magnitude (pu) and angle (degrees), the network's
    /// angle reference; `p` the active power it delivers, once solved.
    Slack { v: f64, theta_deg: f64, p: Option<f64> },
}

/// Which symbol a device gets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DeviceSymbol {
    /// The paper's inverter: a circle with its mode's glyph.
    Inverter,
    /// A synchronous machine: a circle with a tilde.
    Machine,
    /// SimplusGT's droop grid-forming converter with an LCL filter.
    GfmConverter,
    /// SimplusGT's grid-following converter with a DC link.
    GflConverter,
    /// SimplusGT's grid-following converter without a DC link (Type 11).
    GflConverterNoDc,
}

impl DeviceSymbol {
    /// The kind in words, under a SimplusGT device's name.
    pub fn words(self) -> &'static str {
        match self {
            DeviceSymbol::Inverter => "",
            DeviceSymbol::Machine => "SG",
            DeviceSymbol::GfmConverter => "GFM droop",
            DeviceSymbol::GflConverter => "GFL, DC link",
            DeviceSymbol::GflConverterNoDc => "GFL",
        }
    }
}

/// A device at a bus.
#[derive(Clone, Debug, PartialEq)]
pub struct DiagramDevice {
    pub name: String,
    pub bus: String,
    /// The mode's paper name (`GFM`, `GFL`, `HYB_DROOP`, `HYB_PLL`) or the
    /// SimplusGT kind (`SG`, `SGT_GFM`, `SGT_GFL`); its colour is
    /// [`mode_color`].
    pub mode: String,
    pub symbol: DeviceSymbol,
    /// Rating, kVA (`None`: in pu of the system base, SimplusGT's devices).
    pub s_kva: Option<f64>,
    pub setpoint: Setpoint,
    pub in_service: bool,
}

/// How device powers are written.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PowerUnits {
    /// pu of the device's own rating.
    #[default]
    Pu,
    /// kW and kvar.
    Kw,
}

/// An element of the diagram: what a click found, or what to highlight.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DiagramHit {
    Device(String),
    Line(String),
    Bus(String),
    Grid,
}

/// Everything the diagram draws.
#[derive(Clone, Debug, PartialEq)]
pub struct DiagramData {
    /// The infinite bus (`None`: a slack device holds the angle).
    pub grid: Option<DiagramGrid>,
    pub buses: Vec<DiagramBus>,
    pub lines: Vec<DiagramLine>,
    pub devices: Vec<DiagramDevice>,
    /// Drawn thicker, with a halo.
    pub highlight: Option<DiagramHit>,
    pub units: PowerUnits,
    /// Device pixels per CSS pixel (1 for SVG).
    pub pixel_ratio: f64,
}

/// An axis-aligned rectangle, backend pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    pub x0: f64,
    pub y0: f64,
    pub x1: f64,
    pub y1: f64,
}

impl Rect {
    fn around(x: f64, y: f64, half_w: f64, half_h: f64) -> Rect {
        Rect { x0: x - half_w, y0: y - half_h, x1: x + half_w, y1: y + half_h }
    }

    /// Whether `(x, y)` is inside (edges included).
    pub fn contains(&self, x: f64, y: f64) -> bool {
        x >= self.x0 && x <= self.x1 && y >= self.y0 && y <= self.y1
    }

    /// Whether two rectangles overlap (touching edges do not).
    pub fn overlaps(&self, o: &Rect) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }

    fn union(&self, o: &Rect) -> Rect {
        Rect { x0: self.x0.min(o.x0), y0: self.y0.min(o.y0), x1: self.x1.max(o.x1), y1: self.y1.max(o.y1) }
    }
}

/// Where a bus landed.
#[derive(Clone, Debug, PartialEq)]
pub struct BusPlace {
    pub name: String,
    /// The bar.
    pub bar: Rect,
    /// The bus name's anchor (left, bottom), above the bar.
    pub label: (f64, f64),
    /// Shunt text (floating buses), drawn under the bar at its centre.
    pub detail: String,
    /// The shunt of a machine's bus (`G ..`, `B ..`), drawn right of the
    /// machine's symbol from `shunt_at` (left, top), one line each.
    pub shunt: Vec<String>,
    pub shunt_at: (f64, f64),
}

/// Where a line landed.
#[derive(Clone, Debug, PartialEq)]
pub struct LinePlace {
    pub name: String,
    /// The connector: up from the `from` bar, across its lane, down to the
    /// `to` bar.
    pub points: Vec<(f64, f64)>,
    /// 0 is the lane nearest the bars.
    pub lane: usize,
    /// Centre of the label's bottom line (the value); the name is above.
    pub label: (f64, f64),
    /// The value text, "Xg 0.05 pu".
    pub text: String,
    /// Pointer targets: the segments (widened) and the label.
    pub hit: Vec<Rect>,
    pub in_service: bool,
}

/// Where a device landed.
#[derive(Clone, Debug, PartialEq)]
pub struct DevicePlace {
    pub name: String,
    /// Symbol centre.
    pub center: (f64, f64),
    pub radius: f64,
    /// Stem from the bar to the symbol.
    pub stem: ((f64, f64), (f64, f64)),
    /// Text lines under the symbol (name, rating, powers), top first.
    pub text: Vec<String>,
    /// First text line's top.
    pub text_top: f64,
    /// Symbol and text.
    pub hit: Rect,
    pub in_service: bool,
    pub color: (u8, u8, u8),
    /// Text inside an inverter's circle (empty for the other symbols).
    pub glyph: String,
    pub symbol: DeviceSymbol,
}

/// The geometry of a whole diagram.
#[derive(Clone, Debug, PartialEq)]
pub struct DiagramLayout {
    pub width: u32,
    pub height: u32,
    /// Pixel ratio the sizes were scaled by.
    pub k: f64,
    /// Text size, backend pixels.
    pub font: f64,
    /// The infinite bus (its bar) and its hatched symbol below it, if the
    /// network has one.
    pub grid: Option<(BusPlace, Rect)>,
    pub buses: Vec<BusPlace>,
    pub lines: Vec<LinePlace>,
    pub devices: Vec<DevicePlace>,
    /// Where "no devices yet" goes, if there are none.
    pub empty_note: Option<(f64, f64)>,
}

/// Shown for a network without devices.
pub const EMPTY_NOTE: &str = "no devices yet";

const HALO: RGBColor = RGBColor(255, 190, 40);
const OUT: RGBColor = RGBColor(172, 176, 184);
const BAR: RGBColor = RGBColor(40, 44, 52);

/// Estimated width of `s` in a sans-serif font of `size` px (the layout
/// must not depend on a backend's font metrics). plotters renders a font
/// of size `s` at `s / 1.24` px.
fn text_w(s: &str, size: f64) -> f64 {
    s.chars().map(|c| if c.is_ascii_uppercase() || c == 'm' || c == 'w' { 0.68 } else { 0.55 }).sum::<f64>() * size
        / 1.24
}

/// A number with at most `dec` decimals, trailing zeros dropped.
fn num(v: f64, dec: usize) -> String {
    if !v.is_finite() {
        return "?".into();
    }
    let s = format!("{:.*}", dec, if v.abs() < 0.5 * 10f64.powi(-(dec as i32)) { 0.0 } else { v });
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// The line label, "Xg 0.05 pu".
pub fn line_text(xg_pu: f64) -> String {
    format!("Xg {} pu", num(xg_pu, 3))
}

/// Short text inside a device symbol.
pub fn mode_glyph(mode: &str) -> String {
    match mode {
        "GFM" | "GFL" => mode.into(),
        "HYB_DROOP" => "H-D".into(),
        "HYB_PLL" => "H-P".into(),
        m => m.chars().take(3).collect(),
    }
}

/// A number with 3 significant digits, in exponent form when tiny or
/// huge (`1e-5`, `0.6`, `2.5e5`).
fn short(v: f64) -> String {
    if !v.is_finite() {
        return "?".into();
    }
    if v != 0.0 && !(1e-3..1e5).contains(&v.abs()) {
        let e = format!("{v:.2e}");
        let (m, x) = e.split_once('e').unwrap_or((&e, "0"));
        let m = if m.contains('.') { m.trim_end_matches('0').trim_end_matches('.') } else { m };
        return format!("{m}e{x}");
    }
    num(v, 4)
}

/// The set-point line under a device: the paper's inverter in pu of its
/// rating or in kW, SimplusGT's devices in pu of the system base, a slack
/// by its voltage and angle (and its power once solved).
fn setpoint_text(d: &DiagramDevice, units: PowerUnits) -> String {
    match (d.s_kva, units, d.setpoint) {
        (_, _, Setpoint::Slack { v, theta_deg, p: None }) => {
            format!("V {}  \u{3b8} {}\u{b0}", num(v, 3), num(theta_deg, 2))
        }
        (_, _, Setpoint::Slack { v, theta_deg, p: Some(p) }) => {
            format!("P {} pu  V {}  \u{3b8} {}\u{b0}", num(p, 2), num(v, 3), num(theta_deg, 2))
        }
        (Some(s), PowerUnits::Kw, Setpoint::PQ { p, q }) => format!("{} kW  {} kvar", num(p * s, 2), num(q * s, 2)),
        (Some(s), PowerUnits::Kw, Setpoint::PV { p, v }) => format!("{} kW  V {}", num(p * s, 2), num(v, 3)),
        (_, _, Setpoint::PQ { p, q }) => format!("P {}  Q {} pu", num(p, 2), num(q, 2)),
        (_, _, Setpoint::PV { p, v }) => format!("P {} pu  V {}", num(p, 2), num(v, 3)),
    }
}

fn device_text(d: &DiagramDevice, units: PowerUnits) -> Vec<String> {
    let slack = matches!(d.setpoint, Setpoint::Slack { .. });
    let second = match (d.s_kva, slack) {
        (Some(s), false) => format!("{} kVA", num(s, 3)),
        (Some(s), true) => format!("{} kVA, slack", num(s, 3)),
        (None, false) => d.symbol.words().to_string(),
        (None, true) => format!("{}, slack", d.symbol.words()),
    };
    let name = if d.in_service { d.name.clone() } else { format!("{} (out)", d.name) };
    vec![name, second, setpoint_text(d, units)]
}

fn bus_detail(b: &DiagramBus) -> String {
    if let Some((g, bb)) = b.pu {
        return format!("G {}  B {} pu", short(g), short(bb));
    }
    let mut parts = vec![];
    if b.c > 0.0 {
        parts.push(format!("C {} µF", num(b.c * 1e6, 2)));
    }
    if b.g > 0.0 {
        parts.push(format!("G {} S", num(b.g, 4)));
    }
    parts.join(" ")
}

/// The shunt of a machine's bus, one quantity a line (G || C to ground).
fn shunt_lines(b: &DiagramBus) -> Vec<String> {
    match b.pu {
        Some((g, bb)) => vec![format!("G {}", short(g)), format!("B {} pu", short(bb))],
        None => {
            let mut v = vec![];
            if b.g > 0.0 {
                v.push(format!("G {} S", num(b.g, 4)));
            }
            if b.c > 0.0 {
                v.push(format!("C {} µF", num(b.c * 1e6, 2)));
            }
            v
        }
    }
}

/// The bus order: the grid, then depth-first through a breadth-first tree
/// from it (children in line order), then buses no line reaches. Without
/// an infinite bus the tree grows from the slack device's bus (or the first
/// bus), which comes first.
fn bus_order(data: &DiagramData) -> Vec<String> {
    let grid = data.grid.as_ref().map_or(String::new(), |g| g.name.clone());
    let mut names: Vec<String> = vec![];
    let add = |n: &str, names: &mut Vec<String>| {
        if n != grid && !names.iter().any(|x| x == n) {
            names.push(n.to_string());
        }
    };
    for b in &data.buses {
        add(&b.name, &mut names);
    }
    for d in &data.devices {
        add(&d.bus, &mut names);
    }
    for l in &data.lines {
        add(&l.from, &mut names);
        add(&l.to, &mut names);
    }
    // Breadth-first parents.
    let mut parent: Vec<Option<usize>> = vec![None; names.len()];
    let mut reached = vec![false; names.len()];
    let idx = |n: &str| names.iter().position(|x| x == n);
    let root = if data.grid.is_some() {
        None
    } else {
        let slack = data.devices.iter().find(|d| matches!(d.setpoint, Setpoint::Slack { .. }));
        slack.and_then(|d| idx(&d.bus)).or((!names.is_empty()).then_some(0))
    };
    let mut frontier: Vec<Option<usize>> = vec![root]; // None = grid
    if let Some(r) = root {
        reached[r] = true;
    }
    let mut children: Vec<Vec<usize>> = vec![vec![]; names.len() + 1]; // last = grid
    while !frontier.is_empty() {
        let mut next = vec![];
        for &f in &frontier {
            let fname = f.map_or(grid.as_str(), |i| names[i].as_str());
            if f.is_none() && data.grid.is_none() {
                continue;
            }
            for l in &data.lines {
                let other = if l.from == fname {
                    &l.to
                } else if l.to == fname {
                    &l.from
                } else {
                    continue;
                };
                if let Some(o) = idx(other) {
                    if !reached[o] {
                        reached[o] = true;
                        parent[o] = f;
                        children[f.unwrap_or(names.len())].push(o);
                        next.push(Some(o));
                    }
                }
            }
        }
        frontier = next;
    }
    let mut order = vec![];
    let mut stack: Vec<usize> = match root {
        Some(r) => vec![r],
        None => children[names.len()].iter().rev().copied().collect(),
    };
    while let Some(i) = stack.pop() {
        order.push(names[i].clone());
        stack.extend(children[i].iter().rev());
    }
    for (i, n) in names.iter().enumerate() {
        if !reached[i] {
            order.push(n.clone());
        }
    }
    order
}

/// Lays the diagram out on a `width` x `height` backend.
pub fn layout(data: &DiagramData, width: u32, height: u32) -> DiagramLayout {
    let k = if data.pixel_ratio.is_finite() { data.pixel_ratio.clamp(0.5, 4.0) } else { 1.0 };
    let (w, h) = (width.max(1) as f64, height.max(1) as f64);
    let order = bus_order(data);
    // Slot 0 is the infinite bus's, if there is one.
    let g0 = usize::from(data.grid.is_some());
    let n_slots = (order.len() + g0).max(1);
    let margin = 10.0 * k;
    let slot = ((w - 2.0 * margin) / n_slots as f64).clamp(1.0, 190.0 * k);
    let x_left = margin + ((w - 2.0 * margin) - slot * n_slots as f64).max(0.0) / 2.0;
    // plotters writes text at 1/1.24 of the size asked for.
    let font = (slot / 7.5).clamp(10.5 * k, 14.5 * k);
    let bar_w = (slot * 0.66).max(18.0 * k);
    let bar_h = 5.0 * k;
    let centre = |slot_i: usize| x_left + slot * (slot_i as f64 + 0.5);

    // Line ends: per bus, ends sorted by the other end's position, spread
    // over the bar's right three quarters (the name sits at the left).
    let slot_of = |n: &str| -> Option<usize> {
        if data.grid.as_ref().is_some_and(|g| g.name == n) {
            Some(0)
        } else {
            order.iter().position(|x| x == n).map(|i| i + g0)
        }
    };
    let mut ends: Vec<Vec<(usize, bool, f64)>> = vec![vec![]; n_slots]; // (line, is_from, other slot)
    for (li, l) in data.lines.iter().enumerate() {
        if let (Some(a), Some(b)) = (slot_of(&l.from), slot_of(&l.to)) {
            ends[a].push((li, true, b as f64 + if b < a { -0.0 } else { 0.0 }));
            ends[b].push((li, false, a as f64));
        }
    }
    let mut attach: Vec<[f64; 2]> = vec![[f64::NAN; 2]; data.lines.len()];
    for (s, list) in ends.iter_mut().enumerate() {
        list.sort_by(|p, q| p.2.total_cmp(&q.2).then(p.0.cmp(&q.0)));
        let n = list.len();
        let (a0, a1) = (centre(s) - bar_w * 0.5 + bar_w * 0.3, centre(s) + bar_w * 0.5 - bar_w * 0.08);
        for (j, &(li, is_from, _)) in list.iter().enumerate() {
            let x = if n == 1 { 0.5 * (a0 + a1) } else { a0 + (a1 - a0) * j as f64 / (n - 1) as f64 };
            attach[li][if is_from { 0 } else { 1 }] = x;
        }
    }
    // Lanes: shortest spans first, each on the lowest lane it fits.
    let pad = 4.0 * k;
    let mut spans: Vec<(usize, f64, f64)> = (0..data.lines.len())
        .filter(|&li| attach[li].iter().all(|x| x.is_finite()))
        .map(|li| {
            let (x0, x1) = (attach[li][0].min(attach[li][1]), attach[li][0].max(attach[li][1]));
            // The label (centred over the span) takes lane room too.
            let l = &data.lines[li];
            let half = 0.5 * text_w(&line_text(l.xg_pu), font * 0.92).max(text_w(&l.name, font * 0.85)) + 2.0 * k;
            let c = 0.5 * (x0 + x1);
            (li, x0.min(c - half), x1.max(c + half))
        })
        .collect();
    spans.sort_by(|a, b| (a.2 - a.1).total_cmp(&(b.2 - b.1)).then(a.0.cmp(&b.0)));
    let mut lanes: Vec<Vec<(f64, f64)>> = vec![];
    let mut lane_of = vec![0usize; data.lines.len()];
    for &(li, x0, x1) in &spans {
        let fits = |lane: &Vec<(f64, f64)>| lane.iter().all(|&(a, b)| x1 + pad < a || x0 > b + pad);
        let lane = match lanes.iter().position(fits) {
            Some(l) => l,
            None => {
                lanes.push(vec![]);
                lanes.len() - 1
            }
        };
        lanes[lane].push((x0, x1));
        lane_of[li] = lane;
    }
    // Vertical budget: lanes, the bar zone, the devices below.
    let lane_pitch = 2.0 * font + 8.0 * k;
    let below = 12.0 * k + 28.0 * k + 6.0 * k + 3.0 * (font * 1.2);
    let name_h = font + 6.0 * k;
    let need = lanes.len() as f64 * lane_pitch + name_h + bar_h + below;
    let avail = h - 2.0 * margin;
    let lane_pitch = if need > avail && !lanes.is_empty() {
        ((avail - name_h - bar_h - below) / lanes.len() as f64).max(font + 4.0 * k)
    } else {
        lane_pitch
    };
    let need = lanes.len() as f64 * lane_pitch + name_h + bar_h + below;
    let top = margin + ((avail - need) / 2.0).max(0.0);
    let bar_y = top + lanes.len() as f64 * lane_pitch + name_h;

    let bar_rect =
        |s: usize| Rect { x0: centre(s) - bar_w / 2.0, y0: bar_y, x1: centre(s) + bar_w / 2.0, y1: bar_y + bar_h };
    let place = |s: usize, name: &str, detail: String| BusPlace {
        name: name.to_string(),
        bar: bar_rect(s),
        label: (centre(s) - bar_w / 2.0, bar_y - 3.0 * k),
        detail,
        shunt: vec![],
        shunt_at: (0.0, 0.0),
    };
    let side = 22.0 * k;
    let grid = data.grid.as_ref().map(|g| {
        let symbol = Rect::around(centre(0), bar_y + bar_h + 12.0 * k + side / 2.0, side / 2.0, side / 2.0);
        (place(0, &g.name, format!("V {} pu", num(g.v_pu, 3))), symbol)
    });
    let r = 14.0 * k;
    let symbol_y = bar_y + bar_h + 12.0 * k + r;
    let buses: Vec<BusPlace> = order
        .iter()
        .enumerate()
        .map(|(i, n)| {
            let detail = data
                .buses
                .iter()
                .find(|b| &b.name == n)
                .filter(|_| !data.devices.iter().any(|d| &d.bus == n && d.in_service))
                .map(bus_detail)
                .unwrap_or_default();
            let machine_here =
                data.devices.iter().any(|d| &d.bus == n && d.in_service && d.symbol != DeviceSymbol::Inverter);
            let shunt = data.buses.iter().find(|b| &b.name == n).filter(|_| machine_here).map(shunt_lines);
            BusPlace {
                shunt: shunt.unwrap_or_default(),
                shunt_at: (centre(i + g0) + r + 6.0 * k, symbol_y - r),
                ..place(i + g0, n, detail)
            }
        })
        .collect();

    let lines = data
        .lines
        .iter()
        .enumerate()
        .filter(|(li, _)| attach[*li].iter().all(|x| x.is_finite()))
        .map(|(li, l)| {
            let [xa, xb] = attach[li];
            let y_lane = bar_y - name_h * 0.35 - lane_pitch * lane_of[li] as f64 - lane_pitch * 0.35;
            let y_lane = y_lane.min(bar_y - 8.0 * k);
            let points = vec![(xa, bar_y), (xa, y_lane), (xb, y_lane), (xb, bar_y)];
            let text = line_text(l.xg_pu);
            let (lx, ly) = (0.5 * (xa + xb), y_lane - 3.0 * k);
            let tw = text_w(&text, font * 0.92).max(text_w(&l.name, font * 0.85));
            let lw = 5.0 * k;
            let hit = vec![
                Rect { x0: xa.min(xb) - lw, y0: y_lane - lw, x1: xa.max(xb) + lw, y1: y_lane + lw },
                Rect { x0: xa - lw, y0: y_lane, x1: xa + lw, y1: bar_y },
                Rect { x0: xb - lw, y0: y_lane, x1: xb + lw, y1: bar_y },
                Rect { x0: lx - tw / 2.0, y0: ly - 2.0 * font, x1: lx + tw / 2.0, y1: ly },
            ];
            LinePlace {
                name: l.name.clone(),
                points,
                lane: lane_of[li],
                label: (lx, ly),
                text,
                hit,
                in_service: l.in_service,
            }
        })
        .collect();

    let devices = data
        .devices
        .iter()
        .filter_map(|d| {
            let s = slot_of(&d.bus)?;
            let x = centre(s);
            let stem_top = bar_y + bar_h;
            let cy = symbol_y;
            let text = device_text(d, data.units);
            let text_top = cy + r + 5.0 * k;
            let tw = text.iter().map(|t| text_w(t, font)).fold(2.0 * r, f64::max);
            let hit = Rect::around(x, cy, r + 2.0 * k, r + 2.0 * k).union(&Rect {
                x0: x - tw / 2.0,
                y0: text_top,
                x1: x + tw / 2.0,
                y1: text_top + text.len() as f64 * font * 1.2,
            });
            Some(DevicePlace {
                name: d.name.clone(),
                center: (x, cy),
                radius: r,
                stem: ((x, stem_top), (x, cy - r)),
                text,
                text_top,
                hit,
                in_service: d.in_service,
                color: mode_color(&d.mode),
                glyph: if d.symbol == DeviceSymbol::Inverter { mode_glyph(&d.mode) } else { String::new() },
                symbol: d.symbol,
            })
        })
        .collect();
    let empty_note = if data.devices.is_empty() {
        let lone_grid = order.is_empty() && data.grid.is_some();
        let x = if lone_grid { 0.5 * (centre(0) + bar_w / 2.0 + w - margin) } else { w / 2.0 };
        let y = if lone_grid { bar_y - name_h } else { bar_y + bar_h + 34.0 * k };
        Some((x.max(0.0), y))
    } else {
        None
    };
    DiagramLayout { width, height, k, font, grid, buses, lines, devices, empty_note }
}

/// The element at backend pixel `(x, y)`: devices first, then lines,
/// buses and the infinite bus.
pub fn hit_test(l: &DiagramLayout, x: f64, y: f64) -> Option<DiagramHit> {
    if !(x.is_finite() && y.is_finite()) {
        return None;
    }
    let grow = |r: &Rect, m: f64| Rect { x0: r.x0 - m, y0: r.y0 - m, x1: r.x1 + m, y1: r.y1 + m };
    if let Some(d) = l.devices.iter().find(|d| d.hit.contains(x, y)) {
        return Some(DiagramHit::Device(d.name.clone()));
    }
    if let Some(line) = l.lines.iter().find(|line| line.hit.iter().any(|r| r.contains(x, y))) {
        return Some(DiagramHit::Line(line.name.clone()));
    }
    if let Some(b) = l.buses.iter().find(|b| grow(&b.bar, 5.0 * l.k).contains(x, y)) {
        return Some(DiagramHit::Bus(b.name.clone()));
    }
    if let Some((g, symbol)) = &l.grid {
        if grow(&g.bar, 5.0 * l.k).contains(x, y) || symbol.contains(x, y) {
            return Some(DiagramHit::Grid);
        }
    }
    None
}

fn rgb(c: (u8, u8, u8)) -> RGBColor {
    RGBColor(c.0, c.1, c.2)
}

fn ipt(p: (f64, f64)) -> (i32, i32) {
    (p.0.round() as i32, p.1.round() as i32)
}

/// A polyline, dashed if `dash > 0` (dash and gap of that length).
fn polyline<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    pts: &[(f64, f64)],
    style: ShapeStyle,
    dash: f64,
) -> Result<(), PlotError> {
    if dash <= 0.0 {
        let v: Vec<(i32, i32)> = pts.iter().map(|&p| ipt(p)).collect();
        return area.draw(&PathElement::new(v, style)).map_err(backend);
    }
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        let mut t = 0.0;
        while t < len {
            let t1 = (t + dash).min(len);
            let p = |s: f64| (a.0 + (b.0 - a.0) * s / len, a.1 + (b.1 - a.1) * s / len);
            area.draw(&PathElement::new(vec![ipt(p(t)), ipt(p(t1))], style)).map_err(backend)?;
            t += 2.0 * dash;
        }
    }
    Ok(())
}

/// A sine period from `(x0, y)` to `(x1, y)` of amplitude `a` (y down):
/// the tilde of an AC side.
fn tilde(x0: f64, x1: f64, y: f64, a: f64) -> Vec<(f64, f64)> {
    (0..=16)
        .map(|i| {
            let t = i as f64 / 16.0;
            (x0 + (x1 - x0) * t, y - a * (std::f64::consts::TAU * t).sin())
        })
        .collect()
}

/// A circle's outline in dashes (a device out of service).
fn dashed_circle<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    centre: (f64, f64),
    radius: f64,
    style: ShapeStyle,
) -> Result<(), PlotError> {
    let n = 16;
    for i in (0..n).step_by(2) {
        let arc: Vec<(f64, f64)> = (0..=4)
            .map(|j| {
                let a = std::f64::consts::TAU * (i as f64 + j as f64 / 4.0) / n as f64;
                (centre.0 + radius * a.cos(), centre.1 + radius * a.sin())
            })
            .collect();
        polyline(area, &arc, style, 0.0)?;
    }
    Ok(())
}

/// What a device symbol holds: the inverter's mode glyph, the machine's
/// tilde, the converter's diagonal with its DC bars (top left) and AC
/// tilde (bottom right).
fn draw_symbol_inside<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    d: &DevicePlace,
    c: RGBColor,
    k: f64,
    f: f64,
) -> Result<(), PlotError> {
    let sw = |v: f64| (v * k).round().max(1.0) as u32;
    let (cx, cy, r) = (d.center.0, d.center.1, d.radius);
    match d.symbol {
        DeviceSymbol::Inverter => area
            .draw(&Text::new(
                d.glyph.clone(),
                ipt(d.center),
                ("sans-serif", f * 0.8, FontStyle::Bold)
                    .into_font()
                    .color(&c)
                    .pos(Pos::new(HPos::Center, VPos::Center)),
            ))
            .map_err(backend)
            .map(|_| ()),
        DeviceSymbol::Machine => {
            polyline(area, &tilde(cx - 0.6 * r, cx + 0.6 * r, cy, 0.3 * r), c.stroke_width(sw(2.0)), 0.0)
        }
        DeviceSymbol::GfmConverter | DeviceSymbol::GflConverter | DeviceSymbol::GflConverterNoDc => {
            let thin = c.stroke_width(sw(1.3));
            polyline(area, &[(cx - r, cy + r), (cx + r, cy - r)], thin, 0.0)?;
            for dy in [-0.55, -0.3] {
                polyline(area, &[(cx - 0.75 * r, cy + dy * r), (cx - 0.2 * r, cy + dy * r)], thin, 0.0)?;
            }
            polyline(area, &tilde(cx + 0.15 * r, cx + 0.8 * r, cy + 0.45 * r, 0.16 * r), thin, 0.0)
        }
    }
}

/// The infinite bus: a thick bar over a hatched square, its name and
/// voltage; a halo when `on`.
fn draw_grid<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    g: &BusPlace,
    s: Rect,
    on: bool,
    k: f64,
    f: f64,
) -> Result<(), PlotError> {
    let sw = |v: f64| (v * k).round().max(1.0) as u32;
    if on {
        let r = Rect::around(
            0.5 * (g.bar.x0 + g.bar.x1),
            0.5 * (g.bar.y0 + s.y1),
            0.5 * (g.bar.x1 - g.bar.x0) + 5.0 * k,
            0.5 * (s.y1 - g.bar.y0) + 5.0 * k,
        );
        area.draw(&Rectangle::new([ipt((r.x0, r.y0)), ipt((r.x1, r.y1))], HALO.mix(0.45).filled())).map_err(backend)?;
    }
    let gb = Rect { y1: g.bar.y1 + 2.0 * k, ..g.bar };
    area.draw(&Rectangle::new([ipt((gb.x0, gb.y0)), ipt((gb.x1, gb.y1))], BAR.filled())).map_err(backend)?;
    let cx = 0.5 * (s.x0 + s.x1);
    polyline(area, &[(cx, gb.y1), (cx, s.y0)], BAR.stroke_width(sw(1.6)), 0.0)?;
    area.draw(&Rectangle::new([ipt((s.x0, s.y0)), ipt((s.x1, s.y1))], BAR.stroke_width(sw(1.4)))).map_err(backend)?;
    let side = s.x1 - s.x0;
    let step = side / 5.0;
    let mut t = step;
    while t < 2.0 * side - 1e-9 {
        let (a, b) = if t <= side {
            ((s.x0 + t, s.y0), (s.x0, s.y0 + t))
        } else {
            ((s.x1, s.y0 + t - side), (s.x0 + t - side, s.y1))
        };
        polyline(area, &[a, b], BAR.stroke_width(sw(1.0)), 0.0)?;
        t += step;
    }
    let font = |size: f64, style: FontStyle| ("sans-serif", size, style).into_font().color(&TEXT);
    let left_bottom = Pos::new(HPos::Left, VPos::Bottom);
    area.draw(&Text::new(g.name.clone(), ipt(g.label), font(f, FontStyle::Bold).pos(left_bottom))).map_err(backend)?;
    let top = Pos::new(HPos::Center, VPos::Top);
    area.draw(&Text::new(g.detail.clone(), ipt((cx, s.y1 + 4.0 * k)), font(f * 0.9, FontStyle::Normal).pos(top)))
        .map_err(backend)?;
    Ok(())
}

/// Draws the diagram of `data` onto `area`; returns the layout used.
pub fn draw_diagram<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &DiagramData,
) -> Result<DiagramLayout, PlotError> {
    let (w, h) = area.dim_in_pixel();
    let l = layout(data, w, h);
    let k = l.k;
    let f = l.font;
    let sw = |v: f64| (v * k).round().max(1.0) as u32;
    area.fill(&WHITE).map_err(backend)?;
    let halo = HALO.mix(0.45);
    let hl = data.highlight.as_ref();
    let text = |s: &str, p: (f64, f64), size: f64, c: RGBColor, pos: Pos| {
        area.draw(&Text::new(s.to_string(), ipt(p), ("sans-serif", size).into_font().color(&c).pos(pos)))
            .map_err(backend)
    };
    let bold = |s: &str, p: (f64, f64), size: f64, c: RGBColor, pos: Pos| {
        area.draw(&Text::new(
            s.to_string(),
            ipt(p),
            ("sans-serif", size, FontStyle::Bold).into_font().color(&c).pos(pos),
        ))
        .map_err(backend)
    };
    let centre_top = Pos::new(HPos::Center, VPos::Top);
    let centre_bottom = Pos::new(HPos::Center, VPos::Bottom);

    // Lines under the bars, then their labels on a white ground (a line
    // of an outer lane may pass through an inner lane's label).
    for line in &l.lines {
        let on = hl == Some(&DiagramHit::Line(line.name.clone()));
        let c = if line.in_service { AXIS } else { OUT };
        if on {
            polyline(area, &line.points, halo.stroke_width(sw(9.0)), 0.0)?;
        }
        let width = if on { 3.0 } else { 1.6 };
        polyline(area, &line.points, c.stroke_width(sw(width)), if line.in_service { 0.0 } else { 5.0 * k })?;
    }
    for line in &l.lines {
        let on = hl == Some(&DiagramHit::Line(line.name.clone()));
        let tc = if line.in_service { TEXT } else { OUT };
        let name_c = if line.in_service { RGBColor(110, 116, 128) } else { OUT };
        let name = if line.in_service { line.name.clone() } else { format!("{} (out)", line.name) };
        let name_at = (line.label.0, line.label.1 - f * 1.05);
        for (s, p, size) in [(&line.text, line.label, f * 0.92), (&name, name_at, f * 0.85)] {
            let half = 0.5 * text_w(s, size) + 1.5 * k;
            let ground = [ipt((p.0 - half, p.1 - size / 1.24 - k)), ipt((p.0 + half, p.1 + k))];
            area.draw(&Rectangle::new(ground, WHITE.filled())).map_err(backend)?;
        }
        if on {
            bold(&line.text, line.label, f * 0.92, tc, centre_bottom)?;
        } else {
            text(&line.text, line.label, f * 0.92, tc, centre_bottom)?;
        }
        text(&name, name_at, f * 0.85, name_c, centre_bottom)?;
    }

    // The infinite bus: a thick bar over a hatched square.
    if let Some((g, symbol)) = &l.grid {
        draw_grid(area, g, *symbol, hl == Some(&DiagramHit::Grid), k, f)?;
    }

    // Buses.
    for b in &l.buses {
        let on = hl == Some(&DiagramHit::Bus(b.name.clone()));
        let r = b.bar;
        if on {
            let m = 4.0 * k;
            area.draw(&Rectangle::new([ipt((r.x0 - m, r.y0 - m)), ipt((r.x1 + m, r.y1 + m))], halo.filled()))
                .map_err(backend)?;
        }
        let r = if on { Rect { y0: r.y0 - k, y1: r.y1 + k, ..r } } else { r };
        area.draw(&Rectangle::new([ipt((r.x0, r.y0)), ipt((r.x1, r.y1))], BAR.filled())).map_err(backend)?;
        text(&b.name, b.label, f, TEXT, Pos::new(HPos::Left, VPos::Bottom))?;
        if !b.detail.is_empty() {
            text(&b.detail, (0.5 * (r.x0 + r.x1), r.y1 + 5.0 * k), f * 0.85, RGBColor(110, 116, 128), centre_top)?;
        }
        for (i, t) in b.shunt.iter().enumerate() {
            let p = (b.shunt_at.0, b.shunt_at.1 + i as f64 * f * 0.95);
            text(t, p, f * 0.8, RGBColor(110, 116, 128), Pos::new(HPos::Left, VPos::Top))?;
        }
    }

    // Devices.
    for d in &l.devices {
        let on = hl == Some(&DiagramHit::Device(d.name.clone()));
        let c = if d.in_service { rgb(d.color) } else { OUT };
        let dash = if d.in_service { 0.0 } else { 3.0 * k };
        if on {
            area.draw(&Circle::new(ipt(d.center), (d.radius + 6.0 * k).round() as i32, halo.filled()))
                .map_err(backend)?;
        }
        polyline(area, &[d.stem.0, d.stem.1], c.stroke_width(sw(if on { 2.6 } else { 1.6 })), dash)?;
        let outline = c.stroke_width(sw(if on { 3.0 } else { 2.0 }));
        let fill = if d.in_service { c.mix(0.14) } else { WHITE.mix(1.0) };
        match d.symbol {
            DeviceSymbol::Inverter | DeviceSymbol::Machine => {
                area.draw(&Circle::new(ipt(d.center), d.radius.round() as i32, fill.filled())).map_err(backend)?;
                if d.in_service {
                    area.draw(&Circle::new(ipt(d.center), d.radius.round() as i32, outline)).map_err(backend)?;
                } else {
                    dashed_circle(area, d.center, d.radius, c.stroke_width(sw(1.6)))?;
                }
            }
            DeviceSymbol::GfmConverter | DeviceSymbol::GflConverter | DeviceSymbol::GflConverterNoDc => {
                let q = Rect::around(d.center.0, d.center.1, d.radius, d.radius);
                area.draw(&Rectangle::new([ipt((q.x0, q.y0)), ipt((q.x1, q.y1))], fill.filled())).map_err(backend)?;
                let edge = [(q.x0, q.y0), (q.x1, q.y0), (q.x1, q.y1), (q.x0, q.y1), (q.x0, q.y0)];
                polyline(area, &edge, if d.in_service { outline } else { c.stroke_width(sw(1.6)) }, dash)?;
            }
        }
        draw_symbol_inside(area, d, c, k, f)?;
        let tc = if d.in_service { TEXT } else { OUT };
        for (i, t) in d.text.iter().enumerate() {
            let p = (d.center.0, d.text_top + i as f64 * f * 1.2);
            if i == 0 {
                bold(t, p, f, tc, centre_top)?;
            } else {
                text(t, p, f * 0.9, tc, centre_top)?;
            }
        }
    }
    if let Some(p) = l.empty_note {
        text(EMPTY_NOTE, p, f * 1.1, RGBColor(110, 116, 128), centre_top)?;
    }
    area.present().map_err(backend)?;
    Ok(l)
}

/// Renders the diagram to an SVG document of `width` x `height` pixels.
#[cfg(not(target_arch = "wasm32"))]
pub fn diagram_svg(data: &DiagramData, width: u32, height: u32) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let area = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        draw_diagram(&area, data)?;
    }
    Ok(svg)
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    fn dev(name: &str, bus: &str, mode: &str) -> DiagramDevice {
        DiagramDevice {
            name: name.into(),
            bus: bus.into(),
            mode: mode.into(),
            symbol: DeviceSymbol::Inverter,
            s_kva: Some(1.5),
            setpoint: Setpoint::PQ { p: 0.5, q: 0.0 },
            in_service: true,
        }
    }

    fn line(name: &str, from: &str, to: &str) -> DiagramLine {
        DiagramLine { name: name.into(), from: from.into(), to: to.into(), xg_pu: 0.05, in_service: true }
    }

    fn feeder() -> DiagramData {
        DiagramData {
            grid: Some(DiagramGrid { name: "grid".into(), v_pu: 1.0 }),
            buses: vec![DiagramBus { name: "B0".into(), c: 1e-5, g: 0.0, pu: None }],
            lines: vec![line("Lfeed", "B0", "grid"), line("L1", "B1", "B0"), line("L2", "B2", "B0")],
            devices: vec![dev("gfl", "B1", "GFL"), dev("gfm", "B2", "GFM")],
            highlight: None,
            units: PowerUnits::Pu,
            pixel_ratio: 1.0,
        }
    }

    #[test]
    fn buses_follow_the_feeding_tree() {
        assert_eq!(bus_order(&feeder()), ["B0", "B1", "B2"]);
        let mut d = feeder();
        d.lines.reverse();
        d.buses.push(DiagramBus { name: "lonely".into(), c: 1e-5, g: 0.0, pu: None });
        assert_eq!(bus_order(&d), ["B0", "B2", "B1", "lonely"]);
    }

    #[test]
    fn overlapping_lines_take_different_lanes_and_nothing_overlaps() {
        for (w, h) in [(600, 260), (900, 400), (700, 300)] {
            let l = layout(&feeder(), w, h);
            let lane = |n: &str| l.lines.iter().find(|x| x.name == n).unwrap().lane;
            assert_eq!((lane("Lfeed"), lane("L1"), lane("L2")), (0, 0, 1));
            // Symbols and texts of devices do not overlap, and stay on the canvas.
            let (a, b) = (&l.devices[0].hit, &l.devices[1].hit);
            assert!(!a.overlaps(b), "{a:?} {b:?}");
            for d in &l.devices {
                assert!(d.hit.x0 >= 0.0 && d.hit.x1 <= w as f64 && d.hit.y1 <= h as f64, "{w}x{h} {d:?}");
            }
            for line in &l.lines {
                assert!(line.points.iter().all(|p| p.1 >= 0.0 && p.1 <= h as f64));
                assert!(line.label.1 - 2.0 * l.font >= 0.0, "{w}x{h}: label of {} off the top", line.name);
            }
        }
    }

    #[test]
    fn hit_test_finds_each_element() {
        let l = layout(&feeder(), 800, 320);
        for d in &l.devices {
            assert_eq!(hit_test(&l, d.center.0, d.center.1), Some(DiagramHit::Device(d.name.clone())));
        }
        for line in &l.lines {
            let (a, b) = (line.points[1], line.points[2]);
            assert_eq!(hit_test(&l, 0.5 * (a.0 + b.0), a.1), Some(DiagramHit::Line(line.name.clone())));
        }
        let b0 = &l.buses[0].bar;
        assert_eq!(hit_test(&l, b0.x0 + 2.0, 0.5 * (b0.y0 + b0.y1)), Some(DiagramHit::Bus("B0".into())));
        let g = l.grid.as_ref().unwrap().1;
        assert_eq!(hit_test(&l, 0.5 * (g.x0 + g.x1), 0.5 * (g.y0 + g.y1)), Some(DiagramHit::Grid));
        assert_eq!(hit_test(&l, 1.0, 1.0), None);
        assert_eq!(hit_test(&l, f64::NAN, 3.0), None);
    }

    #[test]
    fn empty_and_degenerate_inputs_lay_out_and_draw() {
        let mut d = feeder();
        d.devices.clear();
        d.lines.clear();
        d.buses.clear();
        let l = layout(&d, 600, 260);
        assert!(l.empty_note.is_some() && l.devices.is_empty());
        let svg = diagram_svg(&d, 600, 260).unwrap();
        assert!(svg.contains(EMPTY_NOTE));
        // Unknown buses, NaN values, tiny canvases: drawn, no panic.
        let mut d = feeder();
        d.lines.push(DiagramLine { xg_pu: f64::NAN, ..line("Lx", "nowhere", "B1") });
        d.devices[0].s_kva = Some(f64::INFINITY);
        d.pixel_ratio = f64::NAN;
        for (w, h) in [(1, 1), (50, 30), (600, 260)] {
            diagram_svg(&d, w, h).unwrap();
        }
    }

    /// A ring of machines without an infinite bus: SG slack at M2, a GFM
    /// and a GFL converter.
    fn islanded() -> DiagramData {
        let machine = |name: &str, bus: &str, mode: &str, symbol, setpoint| DiagramDevice {
            s_kva: None,
            symbol,
            setpoint,
            ..dev(name, bus, mode)
        };
        let pu = |name: &str| DiagramBus { name: name.into(), c: 0.0, g: 0.0, pu: Some((0.6, 1e-5)) };
        DiagramData {
            grid: None,
            buses: vec![pu("M1"), pu("M2"), pu("M3")],
            lines: vec![line("L12", "M1", "M2"), line("L23", "M2", "M3")],
            devices: vec![
                machine("gfm", "M1", "SGT_GFM", DeviceSymbol::GfmConverter, Setpoint::PV { p: 0.5, v: 1.0 }),
                machine("sg", "M2", "SG", DeviceSymbol::Machine, Setpoint::Slack { v: 1.0, theta_deg: 0.0, p: None }),
                machine("gfl", "M3", "SGT_GFL", DeviceSymbol::GflConverter, Setpoint::PQ { p: 0.5, q: -0.2 }),
            ],
            ..feeder()
        }
    }

    #[test]
    fn without_an_infinite_bus_the_slack_bus_leads_and_no_grid_is_drawn() {
        let d = islanded();
        assert_eq!(bus_order(&d), ["M2", "M1", "M3"]);
        let l = layout(&d, 700, 300);
        assert!(l.grid.is_none());
        let svg = diagram_svg(&d, 700, 300).unwrap();
        // The slack is marked; SimplusGT's devices are named by kind, with no rating.
        assert!(svg.contains("SG, slack") && svg.contains("V 1  \u{3b8} 0\u{b0}"), "{svg}");
        assert!(svg.contains("GFM droop") && svg.contains("GFL, DC link") && !svg.contains("kVA"));
        // Each machine's shunt is written beside it, in pu.
        assert!(svg.contains("B 1e-5 pu") && svg.contains("G 0.6"));
        assert!(l.buses.iter().all(|b| b.shunt == ["G 0.6", "B 1e-5 pu"]));
        // A click on the empty place where a grid would be finds nothing.
        assert_eq!(hit_test(&l, 12.0, l.buses[0].bar.y1 + 20.0), None);
        for dev in &l.devices {
            assert_eq!(hit_test(&l, dev.center.0, dev.center.1), Some(DiagramHit::Device(dev.name.clone())));
            assert!(dev.glyph.is_empty(), "{}: machines carry no mode glyph", dev.name);
        }
        // The machine is a circle (its fill and its outline) with a tilde,
        // the converters squares.
        assert_eq!(svg.matches("<circle").count(), 2, "{svg}");
        let empty = DiagramData { buses: vec![], lines: vec![], devices: vec![], ..islanded() };
        assert!(diagram_svg(&empty, 300, 200).unwrap().contains(EMPTY_NOTE));
    }

    #[test]
    fn numbers_are_short() {
        assert_eq!((short(1e-5).as_str(), short(0.6).as_str(), short(2.5e5).as_str()), ("1e-5", "0.6", "2.5e5"));
        assert_eq!(short(1.234e-7), "1.23e-7");
        assert_eq!(num(0.050, 3), "0.05");
        assert_eq!(num(0.7, 3), "0.7");
        assert_eq!(num(1.0, 3), "1");
        assert_eq!(num(-0.0001, 2), "0");
        assert_eq!(line_text(0.075), "Xg 0.075 pu");
        assert_eq!(mode_glyph("HYB_PLL"), "H-P");
    }
}
