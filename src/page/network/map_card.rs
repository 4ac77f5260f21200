//! The network view's stability map card (issue 20), without the browser:
//! the map over any two parameter paths of the network (the locus menu's
//! paths, plus each line's SCR = 1/Xg where its Xg is), its request and
//! slices (the four-mode map's [`MapPlan`] and [`MapSlice`], cells from
//! [`crate::analysis::map::stability_map`], so the page's cells are
//! `hvc map`'s), the user's choice kept valid as the network changes, the
//! robust range of the y path over the x axis, the plot, the boundary
//! line and the URL form `map=X:FROM:TO:N:Y:FROM:TO:N` (paths %-encoded).
//! `web/app/net/map.rs` wires it to the card's controls and draws it.

use super::catalogue::{known_from_catalogue, locus_params, LocusParam, SliderRange};
use super::editor::Edit;
use super::url::{pct_decode, pct_encode};
use super::view::NetView;
use crate::analysis::map::{robust_range, MapAxis};
use crate::analysis::sweep::grid;
use crate::model::network::NetworkSpec;
use crate::page::catalogue::round_sig;
use crate::page::design::{MapPlan, MapSlice, COARSE_N, MAP_N, ROBUST_OVER, ROBUST_SCAN, ROWS_PER_SLICE};
use crate::page::design_view::{row_crossings, MapCells, MapGrid};
use crate::page::html::fmt_num;
use crate::plot::stability_map::{ColourBy, StabilityMapPlot};
use serde::{Deserialize, Serialize};

/// The suffix of a line's SCR axis (`lines.L1.SCR`): the reciprocal of the
/// line's `Zg` (pu on the system base).
const SCR: &str = ".SCR";

/// Largest number of points per side a map axis takes (from a URL).
pub const MAX_MAP_N: usize = 400;

/// The network path an axis sets, and whether its values are the path's
/// reciprocals (a line's SCR sets its `Zg` to `1/SCR`).
pub fn axis_target(path: &str) -> (String, bool) {
    match path.strip_suffix(SCR) {
        Some(line) if line.starts_with("lines.") => (format!("{line}.Zg"), true),
        _ => (path.to_string(), false),
    }
}

/// The value of axis path `path` in `spec` (an SCR as `1/Zg`), or `None`
/// when the network does not have it.
pub fn axis_value(spec: &NetworkSpec, path: &str) -> Option<f64> {
    let (target, recip) = axis_target(path);
    let v = spec.get_param(&target).ok()?;
    Some(if recip { 1.0 / v } else { v })
}

/// The map's axis menu for `spec`: every locus parameter, each line's
/// `Xg` followed by its SCR.
pub fn map_axes(spec: &NetworkSpec) -> Vec<LocusParam> {
    let mut out = vec![];
    for p in locus_params(spec, &known_from_catalogue) {
        let scr = p.path.strip_suffix(".Zg").filter(|l| l.starts_with("lines.")).map(|l| {
            let line = l.trim_start_matches("lines.");
            LocusParam {
                path: format!("{l}{SCR}"),
                label: format!("Line {line}: SCR = 1/Xg"),
                unit: String::new(),
                range: SliderRange { from: 1.0, to: 20.0, log: true },
                value: 1.0 / p.value,
            }
        });
        out.push(p);
        out.extend(scr);
    }
    out
}

/// One axis of a network map: a path of [`map_axes`] and its range, in the
/// path's own units (an SCR axis: the SCR).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NetAxis {
    pub path: String,
    pub from: f64,
    pub to: f64,
    pub n: usize,
}

impl NetAxis {
    /// The axis values as shown.
    pub fn values(&self) -> Vec<f64> {
        grid(self.from, self.to, self.n)
    }

    /// The map axis over `n` points, in the network path's units.
    pub fn axis(&self, n: usize) -> MapAxis {
        let (path, recip) = axis_target(&self.path);
        let values = grid(self.from, self.to, n).into_iter().map(|v| if recip { 1.0 / v } else { v }).collect();
        MapAxis { path, values }
    }

    /// Checks the axis against `spec`: a path it has, two finite distinct
    /// ends (positive for an SCR), 2 to [`MAX_MAP_N`] points.
    pub fn check(&self, spec: &NetworkSpec) -> Result<(), String> {
        if axis_value(spec, &self.path).is_none() {
            return Err(format!("The network has no parameter \u{201c}{}\u{201d} to map over.", self.path));
        }
        if !(self.from.is_finite() && self.to.is_finite()) {
            return Err(format!("The {} range needs two numbers.", self.path));
        }
        if self.from == self.to {
            return Err(format!("The {} range needs two different ends.", self.path));
        }
        if axis_target(&self.path).1 && (self.from <= 0.0 || self.to <= 0.0) {
            return Err(format!("The {} range needs two positive ends (SCR = 1/Xg).", self.path));
        }
        if !(2..=MAX_MAP_N).contains(&self.n) {
            return Err(format!("A map axis needs 2 to {MAX_MAP_N} points."));
        }
        Ok(())
    }
}

/// A stability map of the network over two paths.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NetMapRequest {
    pub x: NetAxis,
    pub y: NetAxis,
    /// Points per side of the coarse pass (0: none).
    pub coarse: usize,
    pub rows_per_slice: usize,
}

impl NetMapRequest {
    /// A full map (with the coarse pass first) over `x` and `y`.
    pub fn new(x: NetAxis, y: NetAxis) -> NetMapRequest {
        NetMapRequest { x, y, coarse: COARSE_N, rows_per_slice: ROWS_PER_SLICE }
    }

    fn plan(&self) -> MapPlan {
        MapPlan { nx: self.x.n, ny: self.y.n, coarse: self.coarse, rows_per_slice: self.rows_per_slice }
    }

    /// Slices in all: the coarse grid, then the full grid's rows.
    pub fn slices(&self) -> usize {
        self.plan().slices()
    }

    /// Checks both axes against `spec`, and that they set different paths.
    pub fn check(&self, spec: &NetworkSpec) -> Result<(), String> {
        if axis_target(&self.x.path).0 == axis_target(&self.y.path).0 {
            return Err("Choose two different parameters for the map's axes.".into());
        }
        self.x.check(spec)?;
        self.y.check(spec)
    }

    /// Slice `k` of the map of `spec`.
    pub fn run_slice(&self, spec: &NetworkSpec, k: usize) -> Result<MapSlice, String> {
        self.check(spec)?;
        self.plan().run_slice(spec, |n| Ok(self.x.axis(n)), |n| Ok(self.y.axis(n)), k)
    }

    /// What the map depends on: the network with both axis paths blanked
    /// and its step dropped (moving a parameter the map is drawn over does
    /// not change the map), and the request.
    pub fn key(&self, spec: &NetworkSpec) -> String {
        format!(
            "net-map|{}|{}",
            blanked(spec, [&self.x.path, &self.y.path]),
            serde_json::to_string(self).unwrap_or_default()
        )
    }
}

impl MapGrid for NetMapRequest {
    fn xs(&self) -> Vec<f64> {
        self.x.values()
    }
    fn ys(&self) -> Vec<f64> {
        self.y.values()
    }
    fn axes(&self) -> String {
        format!("{:?}|{:?}", self.x, self.y)
    }
}

/// `spec` as JSON with the paths of `axes` set to 0 and no step.
fn blanked<const N: usize>(spec: &NetworkSpec, axes: [&str; N]) -> String {
    let mut s = spec.clone();
    s.step = None;
    for a in axes {
        if let Ok(v) = s.param_mut(&axis_target(a).0) {
            *v = 0.0;
        }
    }
    s.to_json()
}

/// The robust range of the map's y path over its x axis: the intervals of
/// `p` that keep the network stable at every point of `over`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NetRobustRequest {
    pub p: NetAxis,
    pub over: NetAxis,
}

impl NetRobustRequest {
    /// The robust range a map calls for: its y range scanned over
    /// [`ROBUST_SCAN`] points, for each of [`ROBUST_OVER`] points of x.
    pub fn of_map(req: &NetMapRequest) -> NetRobustRequest {
        NetRobustRequest {
            p: NetAxis { n: ROBUST_SCAN, ..req.y.clone() },
            over: NetAxis { n: ROBUST_OVER, ..req.x.clone() },
        }
    }

    /// What the range depends on (as [`NetMapRequest::key`]).
    pub fn key(&self, spec: &NetworkSpec) -> String {
        format!(
            "net-robust|{}|{}",
            blanked(spec, [&self.p.path, &self.over.path]),
            serde_json::to_string(self).unwrap_or_default()
        )
    }

    /// The intervals `[lo, hi]` of `p` (its shown units, ascending) that
    /// keep `spec` stable for every value of `over`; an interval that
    /// reaches an end of the scan reports that end.
    pub fn run(&self, spec: &NetworkSpec) -> Result<Vec<[f64; 2]>, String> {
        if axis_target(&self.p.path).0 == axis_target(&self.over.path).0 {
            return Err("The robust range runs over the map's x axis, so it needs another y parameter.".into());
        }
        self.p.check(spec)?;
        self.over.check(spec)?;
        let (lo, hi) = (self.p.from.min(self.p.to), self.p.from.max(self.p.to));
        let scan = NetAxis { from: lo, to: hi, ..self.p.clone() };
        let recip = axis_target(&self.p.path).1;
        let shown = |v: f64| if recip { 1.0 / v } else { v };
        let tol = if recip { 1e-3 * (1.0 / lo - 1.0 / hi).abs() } else { 1e-3 * (hi - lo) };
        let mut out: Vec<[f64; 2]> = robust_range(spec, &scan.axis(scan.n), &self.over.axis(self.over.n), tol)
            .into_iter()
            .map(|[a, b]| {
                let (a, b) = (shown(a), shown(b));
                [a.min(b).max(lo), a.max(b).min(hi)]
            })
            .collect();
        out.sort_by(|a, b| a[0].total_cmp(&b[0]));
        Ok(out)
    }
}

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
    let parts: Vec<String> = ranges
        .iter()
        .map(|[a, b]| {
            let open_a = if *a <= s0 { " (the scan's start)" } else { "" };
            let open_b = if *b >= s1 { " (the scan's end)" } else { "" };
            format!("from {}{open_a} to {}{open_b}", f(*a), f(*b))
        })
        .collect();
    format!(
        "Robust range: {p_label} keeps the network stable for every {over_label} in {}..{} {}.",
        f(o0),
        f(o1),
        parts.join(" and ")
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

/// The map the user asked for in the network view.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NetMapChoice {
    /// The map asked for (None until the view has asked).
    pub req: Option<NetMapRequest>,
    /// Whether the user chose the axes or typed their ranges (else x
    /// follows the locus parameter and its range).
    pub custom: bool,
    pub colour_by: Option<ColourBy>,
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

/// The y axis the card starts with: the first device gain of the network
/// (a PLL's proportional gain or a voltage loop's, else any gain), else
/// any other path than `x`.
fn default_y(view: &NetView, x: &str) -> Option<NetAxis> {
    let axes = map_axes(view.spec());
    let xt = axis_target(x).0;
    let other = |p: &&LocusParam| axis_target(&p.path).0 != xt;
    let pick = axes
        .iter()
        .filter(other)
        .find(|p| p.path.ends_with(".ctrl.kp_pll") || p.path.ends_with(".ctrl.kpv"))
        .or_else(|| axes.iter().filter(other).find(|p| p.path.contains(".ctrl.")))
        .or_else(|| axes.iter().find(other))?;
    axis_for(view, &pick.path)
}

impl NetMapChoice {
    /// The request `view` calls for: the user's axes while the network has
    /// them, else x over the locus parameter and its range and y over
    /// [`default_y`]; `None` when the network has fewer than two paths.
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

    /// The URL parameters of the choice (`map=...` when the user chose the
    /// axes, `metric=zeta`), `&`-joined; empty when there is nothing.
    pub fn to_query(&self) -> String {
        let mut parts = vec![];
        if let Some(r) = self.req.as_ref().filter(|_| self.custom) {
            // The path %-encoded twice: the query's own decoding leaves
            // a name's `:` still escaped.
            let path = |p: &str| pct_encode(p).replace('%', "%25");
            let ax = |a: &NetAxis| format!("{}:{}:{}:{}", path(&a.path), fmt_num(a.from), fmt_num(a.to), a.n);
            parts.push(format!("map={}:{}", ax(&r.x), ax(&r.y)));
        }
        if self.colour_by == Some(ColourBy::MinDamping) {
            parts.push("metric=zeta".to_string());
        }
        parts.join("&")
    }

    /// Puts a URL's `map` or `metric` value in (as
    /// [`crate::page::url::query_pairs`] decodes it), checked against `spec`;
    /// the sentence the page shows when it cannot be used.
    pub fn apply_query(&mut self, spec: &NetworkSpec, key: &str, value: &str) -> Result<(), String> {
        match key {
            "metric" => match value {
                "zeta" => self.colour_by = Some(ColourBy::MinDamping),
                "re" => self.colour_by = Some(ColourBy::MaxRe),
                _ => return Err(format!("URL parameter metric: \u{201c}{value}\u{201d} is not re or zeta; kept re.")),
            },
            _ => {
                let r = parse_map(value).filter(|r| r.check(spec).is_ok()).ok_or_else(|| {
                    format!(
                        "URL parameter map: \u{201c}{value}\u{201d} is not X:FROM:TO:N:Y:FROM:TO:N over two parameters \
                         of this network with valid ranges; the default map is shown."
                    )
                })?;
                self.req = Some(r);
                self.custom = true;
            }
        }
        Ok(())
    }
}

fn parse_map(v: &str) -> Option<NetMapRequest> {
    let f: Vec<&str> = v.split(':').collect();
    if f.len() != 8 {
        return None;
    }
    let axis = |s: &[&str]| -> Option<NetAxis> {
        let n: usize = s[3].parse().ok().filter(|n| (2..=MAX_MAP_N).contains(n))?;
        Some(NetAxis { path: pct_decode(s[0])?, from: s[1].parse().ok()?, to: s[2].parse().ok()?, n })
    };
    Some(NetMapRequest::new(axis(&f[0..4])?, axis(&f[4..8])?))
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
    let (ys, xs) = (req.y.values(), req.x.values());
    let (lo, hi) = (req.y.from.min(req.y.to), req.y.from.max(req.y.to));
    if !(lo..=hi).contains(&y) || ys.len() < 2 {
        return String::new();
    }
    let iy = ((y - req.y.from) / (req.y.to - req.y.from) * (ys.len() - 1) as f64).round() as usize;
    let at = |rows: &[Option<crate::page::design_view::MapRow>]| -> Option<Vec<f64>> {
        Some(row_crossings(&xs, &rows.get(iy)?.as_ref()?.0))
    };
    let num = |v: f64| format!("{}", round_sig(round_sig(v, 3), 6));
    let f = |v: &[f64]| {
        if v.is_empty() {
            "none in the map's range".to_string()
        } else {
            v.iter().map(|x| num(*x)).collect::<Vec<_>>().join(", ")
        }
    };
    let (yn, xn) = (axis_label(spec, &req.y.path), axis_label(spec, &req.x.path));
    match (at(&cells.rows), at(&cells.prev)) {
        (Some(now), Some(before)) => {
            format!("Boundary at {yn} = {}: {xn} = {} (before the last change: {}).", num(ys[iy]), f(&now), f(&before))
        }
        (Some(now), None) => format!("Boundary at {yn} = {}: {xn} = {}.", num(ys[iy]), f(&now)),
        _ => String::new(),
    }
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
