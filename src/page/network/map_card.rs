//! The network view's stability map card (issue 20), without the browser:
//! the map over any two parameter paths of the network (the locus menu's
//! paths, plus each line's SCR = 1/Xg where its Xg is), its request and
//! slices (the four-mode map's [`MapPlan`](crate::page::design::MapPlan) and [`MapSlice`](crate::page::design::MapSlice), cells from
//! [`crate::analysis::map::stability_map`], so the page's cells are
//! `hvc map`'s), the user's choice kept valid as the network changes, the
//! robust range of the y path over the x axis, the plot, the boundary
//! line, the readout of the cell under the pointer and the URL form `map=X:FROM:TO:N:Y:FROM:TO:N` (paths %-encoded).
//! `web/app/net/map.rs` wires it to the card's controls and draws it.

use super::catalogue::{device_kind_name, LocusParam};
use super::editor::Edit;
pub use super::map_request::{
    axis_target, axis_value, map_axes, NetAxis, NetMapChoice, NetMapRequest, NetRobustRequest, MAX_MAP_N,
};
use super::view::NetView;
use crate::model::network::NetworkSpec;
use crate::page::catalogue::round_sig;
use crate::page::design::{robust_intervals, MAP_N};
use crate::page::design_text::{map_readout, MapReadout, ReadoutAxis};
use crate::page::design_view::{BoundaryRow, MapCells};
use crate::plot::stability_map::{ColourBy, StabilityMapPlot};

/// The sentence the card shows for a robust range: `p_label` over
/// `over_label` (both with units), the scan `p` and the range of `over`.
pub fn net_robust_sentence(p_label: &str, over_label: &str, req: &NetRobustRequest, ranges: &[[f64; 2]]) -> String {
    let f = |v: f64| format!("{}", round_sig(v, 3));
    let (o0, o1) = (req.over.from.min(req.over.to), req.over.from.max(req.over.to));
    let (s0, s1) = (req.p.from.min(req.p.to), req.p.from.max(req.p.to));
    if ranges.is_empty() {
        return format!(
            "Robust range: no {p_label} in {}..{} keeps the network stable for every {over_label} in {}..{}.",
            f(s0),
            f(s1),
            f(o0),
            f(o1)
        );
    }
    format!(
        "Robust range: {p_label} keeps the network stable for every {over_label} in {}..{} {}.",
        f(o0),
        f(o1),
        robust_intervals(ranges, (s0, s1))
    )
}

/// Which of the card's selects changed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NetMapSelect {
    /// `#net-map-x`, `#net-map-y`: an axis path.
    X,
    Y,
    /// `#net-map-metric`: `re` or `zeta`.
    Metric,
}

/// A default axis over `path`: the locus range when it is the locus
/// parameter, else the menu's range.
fn axis_for(view: &NetView, path: &str) -> Option<NetAxis> {
    if path == view.path {
        return Some(NetAxis { path: path.into(), from: view.range.0, to: view.range.1, n: MAP_N });
    }
    map_axes(view.spec()).into_iter().find(|p| p.path == path).map(|p| NetAxis {
        path: p.path,
        from: p.range.from,
        to: p.range.to,
        n: MAP_N,
    })
}

/// Whether `path` acts in `spec`: an inverter's gain only where the
/// device's mode has the loop it belongs to (a GFL unit has no voltage
/// loop, so its `ctrl.kpv` moves nothing); every other path does.
fn acts(spec: &NetworkSpec, path: &str) -> bool {
    let mut parts = path.splitn(3, '.');
    let (Some("devices"), Some(name), Some(key)) = (parts.next(), parts.next(), parts.next()) else { return true };
    match (spec.device(name), crate::page::catalogue::param_by_path(key)) {
        (Some(d), Some(p)) if d.machine.is_none() => p.num().group.applies_to(d.mode),
        _ => true,
    }
}

/// The y axis the card starts with: the first device gain of the network
/// that acts (a PLL's proportional gain or a voltage loop's, else any
/// gain), else any other path than `x`.
fn default_y(view: &NetView, x: &str) -> Option<NetAxis> {
    let axes = map_axes(view.spec());
    let xt = axis_target(x).0;
    let other = |p: &&LocusParam| axis_target(&p.path).0 != xt;
    let pick = axes
        .iter()
        .filter(other)
        .filter(|p| acts(view.spec(), &p.path))
        .find(|p| p.path.ends_with(".ctrl.kp_pll") || p.path.ends_with(".ctrl.kpv"))
        .or_else(|| axes.iter().filter(other).find(|p| p.path.contains(".ctrl.") && acts(view.spec(), &p.path)))
        .or_else(|| axes.iter().find(other))?;
    axis_for(view, &pick.path)
}

impl NetMapChoice {
    /// The request `view` calls for: the user's axes while the network has
    /// them, else x over the locus parameter and its range and y over
    /// `default_y`; `None` when the network has fewer than two paths.
    /// Remembered as the request from now on.
    pub fn request_now(&mut self, view: &NetView) -> Option<NetMapRequest> {
        let spec = view.spec();
        let has = |a: &NetAxis| axis_value(spec, &a.path).is_some();
        let keep = self.req.clone().filter(|r| has(&r.x) && has(&r.y));
        let req = match keep {
            Some(r) if self.custom => r,
            kept => {
                // x follows the locus parameter and its range; y stays
                // while it is another path.
                self.custom = false;
                let x = axis_for(view, &view.path)
                    .or_else(|| map_axes(spec).first().and_then(|p| axis_for(view, &p.path)))?;
                let y = kept
                    .map(|r| r.y)
                    .filter(|y| axis_target(&y.path).0 != axis_target(&x.path).0)
                    .or_else(|| default_y(view, &x.path))?;
                NetMapRequest::new(x, y)
            }
        };
        self.req = Some(req.clone());
        Some(req)
    }

    /// A select of the card set to `value`; whether the map must be asked
    /// for again (the metric only recolours it). A path the network does
    /// not have changes nothing; choosing the other axis's path swaps them.
    pub fn select(&mut self, view: &NetView, which: NetMapSelect, value: &str) -> bool {
        if which == NetMapSelect::Metric {
            self.colour_by = Some(if value == "zeta" { ColourBy::MinDamping } else { ColourBy::MaxRe });
            return false;
        }
        let Some(mut req) = self.request_now(view) else { return false };
        let Some(axis) = axis_for(view, value) else { return false };
        let (mine, other) = match which {
            NetMapSelect::X => (&mut req.x, &mut req.y),
            _ => (&mut req.y, &mut req.x),
        };
        if axis_target(&other.path).0 == axis_target(value).0 {
            *other = mine.clone();
        }
        *mine = axis;
        self.custom = true;
        self.req = Some(req);
        true
    }

    /// The axes' ranges typed (their paths' units); the request unchanged
    /// and the reason when they do not make a map.
    pub fn set_ranges(&mut self, view: &NetView, x: (f64, f64), y: (f64, f64)) -> Result<(), String> {
        let req = self.request_now(view).ok_or_else(|| "The network has no two parameters to map over.".to_string())?;
        let mut r = req.clone();
        (r.x.from, r.x.to, r.y.from, r.y.to) = (x.0, x.1, y.0, y.1);
        r.check(view.spec())?;
        self.custom |= r != req;
        self.req = Some(r);
        Ok(())
    }
}

/// An axis label: the menu's title of `path` ("Line Lfeed: Xg (pu)").
pub fn axis_label(spec: &NetworkSpec, path: &str) -> String {
    map_axes(spec).into_iter().find(|p| p.path == path).map_or_else(|| path.to_string(), |p| p.title())
}

/// The options of the card's axis selects: every path of [`map_axes`].
pub fn axis_options(spec: &NetworkSpec) -> Vec<(String, String)> {
    map_axes(spec).into_iter().map(|p| (p.path.clone(), p.title())).collect()
}

/// The map on screen for `req`: full rows where computed, the coarse grid
/// elsewhere, the network's current point and the boundary before the
/// last change.
pub fn net_map_plot(view: &NetView, choice: &NetMapChoice, cells: &MapCells, req: &NetMapRequest) -> StabilityMapPlot {
    let spec = view.spec();
    let cur = |p: &str| axis_value(spec, p).unwrap_or(f64::NAN);
    let (x, y) = (axis_label(spec, &req.x.path), axis_label(spec, &req.y.path));
    StabilityMapPlot {
        title: format!("Network: stability over {x} and {y}"),
        x_label: x,
        y_label: y,
        xs: req.x.values(),
        ys: req.y.values(),
        cells: cells.cells(req),
        colour_by: choice.colour_by.unwrap_or(ColourBy::MaxRe),
        current: Some((cur(&req.x.path), cur(&req.y.path))),
        current_legend_only: false,
        previous: cells.previous_boundary(req),
        pixel_ratio: 1.0,
    }
}

/// `#net-map-boundary`: where the boundary crosses the row of the
/// network's current y value, now and before the last change ("" when
/// the current y is off the map or its row is not in yet).
pub fn net_boundary_sentence(view: &NetView, cells: &MapCells, req: &NetMapRequest) -> String {
    let spec = view.spec();
    let Some(y) = axis_value(spec, &req.y.path) else { return String::new() };
    let (yn, xn) = (axis_label(spec, &req.y.path), axis_label(spec, &req.x.path));
    cells.boundary_text(req, &BoundaryRow { y, y_range: (req.y.from, req.y.to), y_name: &yn }, &xn, "")
}

/// The edits a click on the map at `(x, y)` asks for: both axis paths set
/// (each value rounded to 4 significant digits; an SCR as its line's Xg).
pub fn click_edits(req: &NetMapRequest, x: f64, y: f64) -> Vec<Edit> {
    [(&req.x.path, x), (&req.y.path, y)]
        .into_iter()
        .map(|(p, v)| {
            let (path, recip) = axis_target(p);
            let v = round_sig(v, 4);
            Edit::Set { path, value: if recip { round_sig(1.0 / v, 6) } else { v } }
        })
        .collect()
}

impl NetView {
    /// The map request the view calls for ([`NetMapChoice::request_now`]
    /// on its own choice).
    pub fn map_request_now(&mut self) -> Option<NetMapRequest> {
        let mut c = std::mem::take(&mut self.map);
        let r = c.request_now(self);
        self.map = c;
        r
    }

    /// A select of the map card ([`NetMapChoice::select`]).
    pub fn map_select(&mut self, which: NetMapSelect, value: &str) -> bool {
        let mut c = std::mem::take(&mut self.map);
        let again = c.select(self, which, value);
        self.map = c;
        again
    }

    /// The map's ranges typed ([`NetMapChoice::set_ranges`]).
    pub fn map_set_ranges(&mut self, x: (f64, f64), y: (f64, f64)) -> Result<(), String> {
        let mut c = std::mem::take(&mut self.map);
        let res = c.set_ranges(self, x, y);
        self.map = c;
        res
    }
}

/// The readout of the network map's cell `(ix, iy)` of `req` as `cells`
/// show it (`None` off the grid): the axes named as the card's selects
/// name them, a device by name and kind ("gfl (GFL)").
pub fn net_map_readout(
    view: &NetView,
    choice: &NetMapChoice,
    cells: &MapCells,
    req: &NetMapRequest,
    ix: usize,
    iy: usize,
) -> Option<MapReadout> {
    let spec = view.spec();
    let info = cells.cell_at(req, ix, iy)?;
    let axes = map_axes(spec);
    let axis = |a: &NetAxis, k: usize| -> Option<ReadoutAxis> {
        let (name, unit) = axes
            .iter()
            .find(|p| p.path == a.path)
            .map_or((a.path.clone(), String::new()), |p| (p.label.clone(), p.unit.clone()));
        Some(ReadoutAxis { name, unit, value: *a.values().get(k)? })
    };
    let (x, y) = (axis(&req.x, ix)?, axis(&req.y, iy)?);
    let device = |name: &str| match spec.device(name) {
        Some(d) => format!("{name} ({})", device_kind_name(d)),
        None => name.to_string(),
    };
    let (vx, vy) = (x.value, y.value);
    let r = map_readout(&x, &y, &info, choice.colour_by.unwrap_or(ColourBy::MaxRe), spec.base.f0, &device);
    Some(r.with_cell((ix, iy), (vx, vy), &info))
}
