//! The network view's `data-*` attributes (what the browser tests read)
//! from one snapshot of the view: built here from the [`NetView`] and a
//! record of what the plots on screen were drawn from ([`Drawn`]), and
//! written to the DOM in one place (`web/app/net/draw.rs`) after every
//! redraw. The attributes of a plot that is drawn later than the others
//! (the diagram, the Bode plot) come from [`Drawn`], so they change when
//! that plot does.

use super::present::{locus_points, pole_info, pole_map_now, readouts};
use super::view::NetView;
use crate::page::html::fmt_num;
use crate::plot::diagram::DiagramHit;

/// What the browser layer drew, counted as it draws.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Drawn {
    /// Redraws of the pole map and of its cached background.
    pub pole_draws: u64,
    pub bg_draws: u64,
    /// The diagram on screen: its redraws, the element highlighted, and
    /// how many devices and lines it shows.
    pub diagram_draws: u64,
    pub highlight: Option<DiagramHit>,
    pub diagram_devices: usize,
    pub diagram_lines: usize,
    /// The Bode plot on screen: its redraws and points per curve.
    pub bode_draws: u64,
    pub bode_points: usize,
    /// Redraws of the waveforms.
    pub td_draws: u64,
}

/// One attribute: the element's id, the attribute's name and its value.
pub type Attr = (&'static str, &'static str, String);

/// The view's attributes at one moment.
#[derive(Clone, Debug, PartialEq)]
pub struct NetSnapshot {
    pub attrs: Vec<Attr>,
}

/// `device:NAME`, `line:NAME`, `bus:NAME`, `grid` or nothing.
pub fn hit_text(h: &Option<DiagramHit>) -> String {
    match h {
        Some(DiagramHit::Device(n)) => format!("device:{n}"),
        Some(DiagramHit::Line(n)) => format!("line:{n}"),
        Some(DiagramHit::Bus(n)) => format!("bus:{n}"),
        Some(DiagramHit::Grid) => "grid".into(),
        None => String::new(),
    }
}

impl NetSnapshot {
    /// The attributes of `net` with `drawn` on screen:
    ///
    /// - `#net-pole-map`: `data-poles` (`{owner: [[re, im], ...]}`),
    ///   `data-owners`, `data-loci-points`, `data-param`, `data-value`,
    ///   `data-selected` (`re,|im|`), `data-draws`, `data-bg-draws`;
    /// - `#net-pf`: `data-bars` and `data-devices` (`name:share,...`);
    /// - `#net-readouts`: `data-stable` (`true`, `false`, `none`),
    ///   `data-crit`, `data-crit-f` (Hz), `data-crit-pending`;
    /// - `#diagram`: `data-highlight`, `data-devices`, `data-lines`,
    ///   `data-draws`;
    /// - `#net-bode`: `data-points`, `data-draws`; `#net-waveforms`:
    ///   `data-draws`.
    pub fn of(net: &NetView, drawn: &Drawn) -> NetSnapshot {
        let poles = pole_map_now(net);
        let info = pole_info(net);
        let r = readouts(net);
        let pm = "net-pole-map";
        let attrs = vec![
            (pm, "data-poles", poles.poles_json),
            (pm, "data-owners", poles.owners.join(",")),
            (pm, "data-loci-points", locus_points(net).to_string()),
            (pm, "data-param", net.path.clone()),
            (pm, "data-value", fmt_num(net.value())),
            (pm, "data-selected", net.selected.map(|z| format!("{},{}", z.re, z.im.abs())).unwrap_or_default()),
            (pm, "data-draws", drawn.pole_draws.to_string()),
            (pm, "data-bg-draws", drawn.bg_draws.to_string()),
            ("net-pf", "data-bars", info.bars.len().to_string()),
            (
                "net-pf",
                "data-devices",
                info.bars.iter().map(|(n, p)| format!("{n}:{p:.3}")).collect::<Vec<_>>().join(","),
            ),
            ("net-readouts", "data-stable", r.stable.map(|s| s.to_string()).unwrap_or_else(|| "none".into())),
            ("net-readouts", "data-crit", r.crit),
            ("net-readouts", "data-crit-f", r.crit_f),
            ("net-readouts", "data-crit-pending", r.pending.to_string()),
            ("diagram", "data-highlight", hit_text(&drawn.highlight)),
            ("diagram", "data-devices", drawn.diagram_devices.to_string()),
            ("diagram", "data-lines", drawn.diagram_lines.to_string()),
            ("diagram", "data-draws", drawn.diagram_draws.to_string()),
            ("net-bode", "data-points", drawn.bode_points.to_string()),
            ("net-bode", "data-draws", drawn.bode_draws.to_string()),
            ("net-waveforms", "data-draws", drawn.td_draws.to_string()),
        ];
        NetSnapshot { attrs }
    }

    /// The value of attribute `name` of element `id`.
    pub fn get(&self, id: &str, name: &str) -> Option<&str> {
        self.attrs.iter().find(|a| a.0 == id && a.1 == name).map(|a| a.2.as_str())
    }
}
