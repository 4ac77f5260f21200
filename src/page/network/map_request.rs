//! The network map's requests, without the view (so the worker protocol
//! can name them): the axes over any path of [`map_axes`] (each line's SCR
//! = 1/Xg where its Xg is), the map request sliced by the four-mode map's
//! [`MapPlan`], and the robust range of the y path over the x axis.

use super::catalogue::{known_from_catalogue, locus_params, LocusParam, SliderRange};
use super::url::{pct_decode, pct_encode};
use crate::analysis::map::{leader_at, robust_range, Leading, MapAxis};
use crate::analysis::sweep::grid;
use crate::model::network::NetworkSpec;
use crate::page::design::{MapPlan, MapSlice, ROBUST_OVER, ROBUST_SCAN};
use crate::page::design_view::MapGrid;
use crate::page::html::fmt_num;
use crate::plot::stability_map::ColourBy;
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

/// Points per side of a network map's coarse pass. Smaller than the
/// four-mode map's: a network cell costs several times a single device's
/// (net-ring about 0.6 ms in the page), and the worker answers nothing else
/// until a slice is done.
pub const NET_COARSE_N: usize = 15;

/// Rows of a network map per worker slice: one (about 60 ms for a
/// 100-column net-ring map), so a locus or a run asked for meanwhile waits
/// at most that long; five rows held a locus up by 150 ms on average.
pub const NET_ROWS_PER_SLICE: usize = 1;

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
        NetMapRequest { x, y, coarse: NET_COARSE_N, rows_per_slice: NET_ROWS_PER_SLICE }
    }

    /// How the map is cut into slices.
    pub fn plan(&self) -> MapPlan {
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

    /// Who leads the rightmost mode of cell `(ix, iy)` of the full grid of
    /// this map of `spec` ([`leader_at`]).
    pub fn leader(&self, spec: &NetworkSpec, ix: usize, iy: usize) -> Option<Leading> {
        self.check(spec).ok()?;
        leader_at(spec, &self.x.axis(self.x.n), &self.y.axis(self.y.n), ix, iy)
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
    s.compact_json()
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

impl NetMapChoice {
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
