//! Design aids of the four-mode view (issue 14), without the browser: the
//! page controls that are model parameters (the catalogue's
//! [`PARAM_CONTROLS`]) as map axes, the stability map's
//! request and its progressive plan (a coarse grid first, then slices of
//! rows of the full grid), the robust-range request, and the page's names
//! for the paths the sensitivities rank.
//!
//! The worker runs [`MapRequest::run_slice`] and [`RobustRequest::run`]; the
//! page builds the requests from its [`PageState`] and draws the slices.

pub use super::catalogue::{param_by_id, param_by_path, ParamControl};
use super::catalogue::{Group, NumSpec, Slider, PARAM_CONTROLS};
use super::state::PageState;
use crate::analysis::map::{leader_at, robust_range, stability_map, Leading, MapAxis, StabilityMap};
use crate::analysis::sweep::grid;
use crate::model::network::NetworkSpec;
use crate::model::scenario::{CtrlSpec, OpSpec, Scenario};
use crate::model::Mode;
use serde::{Deserialize, Serialize};

/// The controls a map axis can take in state `st`.
pub fn axis_params(st: &PageState) -> Vec<&'static ParamControl> {
    PARAM_CONTROLS.iter().filter(|p| p.applies(st)).collect()
}

/// How the page names a sensitivity's parameter: the control's plain name
/// (`kpv`, `Zg`, `Lf`) and id where the path is a page control, else the
/// scenario path itself.
pub fn page_name(path: &str) -> (String, Option<&'static str>) {
    match param_by_path(path) {
        Some(p) => (p.num().name.to_string(), Some(p.id)),
        None => (path.to_string(), None),
    }
}

/// The short name of a control group, as a prefix of a gain's label
/// ("Voltage loop kiv"); `None` where the name alone says it (the grid,
/// the operating point, the filter and options of the Advanced group).
fn group_prefix(g: Group) -> Option<&'static str> {
    Some(match g {
        Group::Current => "Current loop",
        Group::Voltage => "Voltage loop",
        Group::Pll => "PLL",
        Group::Droop => "P\u{2013}\u{3c9} droop",
        Group::QvDroop => "Q\u{2013}V droop",
        Group::HybPll => "HYB_PLL law",
        Group::Delay => "Modulation delay",
        Group::Grid | Group::Operating | Group::Sweep | Group::Step | Group::Advanced => return None,
    })
}

/// A ranked parameter as the page names it: its control's label as the
/// sliders show it ("Voltage loop kiv", "Cf") and its unit in plain text
/// as shown in `st` ("A/(V s)", "pu", "µF"; "" for a dimensionless
/// control), and the control's id; a path with no page control gets a
/// description ("grid voltage", "device rating S") and its model unit.
pub fn knob_label(st: &PageState, path: &str) -> (String, String, Option<&'static str>) {
    knob_label_with(&st.sc.ctrl, path)
}

/// [`knob_label`] for a single-device path of a device with controller
/// `ctrl` (whose gain units the unit follows).
pub fn knob_label_with(ctrl: &CtrlSpec, path: &str) -> (String, String, Option<&'static str>) {
    if let Some(p) = param_by_path(path) {
        let n = p.num();
        let label = match group_prefix(n.group) {
            Some(g) => format!("{g} {}", n.name),
            None => n.name.to_string(),
        };
        return (label, super::html::plain_text(n.unit_for(ctrl)), Some(p.id));
    }
    let (label, unit) = match path {
        "grid.V" => ("grid voltage", "pu"),
        "S" => ("device rating S (no page control; not Sbase)", "VA"),
        _ => (path, ""),
    };
    (label.to_string(), unit.to_string(), None)
}

/// The range a control's slider covers, in its units (a logarithmic
/// slider that reaches 0 starts at 0): what "try it" keeps a step in.
pub fn slider_range(n: &NumSpec) -> (f64, f64) {
    match n.slider {
        Slider::Lin { min, max, .. } => (min.max(n.min), max.min(n.max)),
        Slider::Log { min, max, zero } => ((if zero { 0.0 } else { min }).max(n.min), max.min(n.max)),
    }
}

/// A sensible gain to map against Zg for `mode`: the PLL's proportional
/// gain for the PLL modes, the voltage loop's for the others.
pub fn default_y(mode: Mode) -> &'static str {
    if mode == Mode::GFL || mode == Mode::HYB_PLL {
        "kp-pll"
    } else {
        "kpv"
    }
}

/// A default range around a control's value `v`: `v/4 .. 2v` for a
/// positive value, the slider's range otherwise.
pub fn default_range(p: &ParamControl, v: f64) -> (f64, f64) {
    let n = p.num();
    if v > 0.0 && v.is_finite() {
        let lo = super::catalogue::round_sig(v / 4.0, 2).max(n.min);
        let hi = super::catalogue::round_sig(2.0 * v, 2).min(n.max);
        if hi > lo {
            return (lo, hi);
        }
    }
    let (a, b, _) = n.slider.attrs();
    match n.slider {
        super::catalogue::Slider::Log { min, max, .. } => (min, max),
        _ => (a, b),
    }
}

/// Points per side of the full map and of its coarse first pass.
pub const MAP_N: usize = 100;
pub const COARSE_N: usize = 25;
/// Rows of the full grid per refinement slice.
pub const ROWS_PER_SLICE: usize = 5;

/// One axis of a map request, in the control's units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AxisReq {
    /// Page control id.
    pub id: String,
    pub from: f64,
    pub to: f64,
    pub n: usize,
}

impl AxisReq {
    /// The axis values, in the control's units.
    pub fn values(&self) -> Vec<f64> {
        grid(self.from, self.to, self.n)
    }

    fn param(&self) -> Result<&'static ParamControl, String> {
        param_by_id(&self.id).ok_or_else(|| format!("\u{201c}{}\u{201d} is not a model parameter of the page", self.id))
    }

    /// The map axis in scenario units over `n` points.
    fn axis(&self, n: usize) -> Result<MapAxis, String> {
        let p = self.param()?;
        Ok(MapAxis { path: p.path.into(), values: grid(self.from, self.to, n).iter().map(|&v| p.si_of(v)).collect() })
    }

    /// Checks the range: finite, distinct ends inside the control's range.
    pub fn check(&self) -> Result<(), String> {
        let p = self.param()?;
        let n = p.num();
        if !(self.from.is_finite() && self.to.is_finite()) {
            return Err(format!("The {} range needs two numbers.", n.name));
        }
        if self.from == self.to {
            return Err(format!("The {} range needs two different ends.", n.name));
        }
        for v in [self.from, self.to] {
            if v < n.min || v > n.max {
                return Err(format!("{} = {v} is outside {}..{} {}.", n.name, n.min, n.max, n.unit_text));
            }
        }
        if self.n < 2 {
            return Err("A map axis needs at least two points.".into());
        }
        Ok(())
    }
}

/// What the map shows: rightmost real part or minimum damping ratio.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Metric {
    MaxRe,
    MinDamping,
}

/// A stability map of one mode over two page controls.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MapRequest {
    /// Index in [`Mode::PAPER`].
    pub mode: usize,
    pub x: AxisReq,
    pub y: AxisReq,
    /// Points per side of the coarse pass (0: none).
    pub coarse: usize,
    pub rows_per_slice: usize,
}

/// One slice of a map: rows `row0..row0 + rows` of a grid of `nx` x `ny`
/// (`coarse`: the coarse grid), `max_re[r][ix]`, `min_damping[r][ix]`,
/// `None` where infeasible, and per cell the frequency of the mode that
/// decides each (Hz, dq frame), all as `hvc map` gives them. Eigenvalues
/// only: who leads a cell's mode is found for the cell under the pointer
/// alone ([`leader_at`]; one inverse iteration per cell made a 100x100
/// map 15-30 % dearer).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MapSlice {
    pub coarse: bool,
    pub row0: usize,
    pub nx: usize,
    pub ny: usize,
    pub max_re: Vec<Vec<Option<f64>>>,
    pub min_damping: Vec<Vec<Option<f64>>>,
    /// Damped frequency of the rightmost eigenvalue, Hz (dq frame).
    pub max_re_hz: Vec<Vec<Option<f64>>>,
    /// Damped frequency of the least-damped eigenvalue, Hz (dq frame).
    pub min_damping_hz: Vec<Vec<Option<f64>>>,
}

impl MapRequest {
    /// How the map is cut into slices.
    pub fn plan(&self) -> MapPlan {
        MapPlan { nx: self.x.n, ny: self.y.n, coarse: self.coarse, rows_per_slice: self.rows_per_slice }
    }

    /// Slices in all: the coarse grid, then the full grid's rows.
    pub fn slices(&self) -> usize {
        self.plan().slices()
    }

    /// The key of a map of `st`'s mode `self.mode`: the scenario with both
    /// axis parameters blanked (moving a control the map is drawn over
    /// does not change the map) and the time-domain settings dropped, plus
    /// the request.
    pub fn key(&self, st: &PageState) -> String {
        let mut sc = self.scenario(st);
        for a in [&self.x, &self.y] {
            if let Some(p) = param_by_id(&a.id) {
                if let Ok(v) = sc.param_mut(p.path) {
                    *v = 0.0;
                }
            }
        }
        sc.step = Default::default();
        sc.sim = Default::default();
        format!("map|{}|{}", sc.compact_json(), serde_json::to_string(self).unwrap_or_default())
    }

    /// The scenario the map is of.
    pub fn scenario(&self, st: &PageState) -> Scenario {
        st.scenario(Mode::PAPER.get(self.mode).map_or(Mode::GFL, |m| m.1))
    }

    /// Checks the request (axes, mode).
    pub fn check(&self) -> Result<(), String> {
        if self.mode >= Mode::PAPER.len() {
            return Err("No such mode.".into());
        }
        if self.x.id == self.y.id {
            return Err("Choose two different parameters for the map's axes.".into());
        }
        self.x.check()?;
        self.y.check()
    }

    /// Runs slice `k` for scenario `sc` (the mode's scenario).
    pub fn run_slice(&self, sc: &Scenario, k: usize) -> Result<MapSlice, String> {
        self.check()?;
        self.plan().run_slice(&Self::spec(sc), |n| self.x.axis(n), |n| self.y.axis(n), k)
    }

    /// The network a map of scenario `sc` is of (its one device).
    fn spec(sc: &Scenario) -> NetworkSpec {
        NetworkSpec::from_single(&Scenario { lg: None, ..sc.clone() })
    }

    /// Who leads the rightmost mode of cell `(ix, iy)` of the full grid of
    /// this map of `st` ([`leader_at`]).
    pub fn leader(&self, st: &PageState, ix: usize, iy: usize) -> Option<Leading> {
        self.check().ok()?;
        leader_at(&Self::spec(&self.scenario(st)), &self.x.axis(self.x.n).ok()?, &self.y.axis(self.y.n).ok()?, ix, iy)
    }
}

/// How a map over any network is cut into slices: a coarse grid of
/// `coarse` x `coarse` first (none when 0), then the full `nx` x `ny`
/// grid `rows_per_slice` rows at a time. Both the four-mode view's map and
/// the network view's run through it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapPlan {
    pub nx: usize,
    pub ny: usize,
    pub coarse: usize,
    pub rows_per_slice: usize,
}

impl MapPlan {
    /// Slices in all: the coarse grid, then the full grid's rows.
    pub fn slices(&self) -> usize {
        (self.coarse > 0) as usize + self.ny.div_ceil(self.rows_per_slice.max(1))
    }

    /// Cells slice `k` computes (the coarse grid's, or its rows'): what
    /// it costs, to deal the slices over a pool of workers evenly.
    pub fn cells(&self, k: usize) -> usize {
        let has_coarse = self.coarse > 0;
        if has_coarse && k == 0 {
            return self.coarse * self.coarse;
        }
        let per = self.rows_per_slice.max(1);
        let j = k - has_coarse as usize;
        per.min(self.ny.saturating_sub(j * per)) * self.nx
    }

    /// Slice `k` of the map of `spec`; `x(n)` and `y(n)` give an axis
    /// over `n` points in the paths' own units.
    pub fn run_slice(
        &self,
        spec: &NetworkSpec,
        x: impl Fn(usize) -> Result<MapAxis, String>,
        y: impl Fn(usize) -> Result<MapAxis, String>,
        k: usize,
    ) -> Result<MapSlice, String> {
        let has_coarse = self.coarse > 0;
        if has_coarse && k == 0 {
            let m = stability_map(spec, x(self.coarse)?, y(self.coarse)?);
            return Ok(MapSlice::of_map(true, 0, self.coarse, self.coarse, m));
        }
        let j = k - has_coarse as usize;
        let per = self.rows_per_slice.max(1);
        let row0 = j * per;
        if row0 >= self.ny {
            return Err(format!("slice {k} is past the map's {} slices", self.slices()));
        }
        let rows = per.min(self.ny - row0);
        let mut y = y(self.ny)?;
        y.values = y.values[row0..row0 + rows].to_vec();
        Ok(MapSlice::of_map(false, row0, self.nx, self.ny, stability_map(spec, x(self.nx)?, y)))
    }
}

/// Numbers per cell in [`MapSlice::encode`]: max Re, min damping and
/// their modes' frequencies.
const PER_CELL: usize = 4;

/// Numbers before the cells in [`MapSlice::encode`].
const HEAD: usize = 5;

impl MapSlice {
    /// The slice of map `m` (rows `row0..` of an `nx` x `ny` grid).
    fn of_map(coarse: bool, row0: usize, nx: usize, ny: usize, m: StabilityMap) -> MapSlice {
        MapSlice {
            coarse,
            row0,
            nx,
            ny,
            max_re: m.max_re,
            min_damping: m.min_damping,
            max_re_hz: m.max_re_hz,
            min_damping_hz: m.min_damping_hz,
        }
    }

    /// As numbers: `[coarse, row0, rows, nx, ny]`, then per cell `max_re,
    /// min_damping, max_re_hz, min_damping_hz` (NaN: infeasible).
    pub fn encode(&self) -> Vec<f64> {
        let rows = self.max_re.len();
        let mut d = Vec::with_capacity(HEAD + PER_CELL * rows * self.nx);
        d.extend_from_slice(&[self.coarse as u8 as f64, self.row0 as f64, rows as f64, self.nx as f64, self.ny as f64]);
        let at = |g: &Vec<Vec<Option<f64>>>, r: usize, ix: usize| {
            g.get(r).and_then(|row| row.get(ix)).copied().flatten().unwrap_or(f64::NAN)
        };
        for r in 0..rows {
            for ix in 0..self.nx {
                for g in [&self.max_re, &self.min_damping, &self.max_re_hz, &self.min_damping_hz] {
                    d.push(at(g, r, ix));
                }
            }
        }
        d
    }

    /// The slice from [`Self::encode`]'s numbers.
    pub fn decode(d: &[f64]) -> Result<MapSlice, String> {
        let bad = || "a malformed map slice from the worker".to_string();
        let head = d.get(..HEAD).ok_or_else(bad)?;
        let (rows, nx, ny) = (head[2] as usize, head[3] as usize, head[4] as usize);
        let body = &d[HEAD..];
        if body.len() != PER_CELL * rows * nx || nx == 0 || head[1] as usize + rows > ny {
            return Err(bad());
        }
        let opt = |v: f64| (!v.is_nan()).then_some(v);
        let mut s = MapSlice { coarse: head[0] != 0.0, row0: head[1] as usize, nx, ny, ..MapSlice::default() };
        for row in body.chunks_exact(PER_CELL * nx) {
            let cells = || row.chunks_exact(PER_CELL);
            s.max_re.push(cells().map(|c| opt(c[0])).collect());
            s.min_damping.push(cells().map(|c| opt(c[1])).collect());
            s.max_re_hz.push(cells().map(|c| opt(c[2])).collect());
            s.min_damping_hz.push(cells().map(|c| opt(c[3])).collect());
        }
        Ok(s)
    }
}

/// The robust range of the map's y parameter over the Zg sweep.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RobustRequest {
    pub mode: usize,
    /// The parameter (its range is the map's y range).
    pub p: AxisReq,
    /// The Zg sweep range and its points.
    pub over: (f64, f64),
    pub over_n: usize,
}

/// Points of the robust range's scan and its sweep.
pub const ROBUST_SCAN: usize = 41;
pub const ROBUST_OVER: usize = 30;

impl RobustRequest {
    /// The key: the scenario with `p` and Zg blanked, and the request.
    pub fn key(&self, st: &PageState) -> String {
        let mut sc = st.scenario(Mode::PAPER.get(self.mode).map_or(Mode::GFL, |m| m.1));
        sc.zg = 0.0;
        if let Some(p) = param_by_id(&self.p.id) {
            if let Ok(v) = sc.param_mut(p.path) {
                *v = 0.0;
            }
        }
        sc.step = Default::default();
        sc.sim = Default::default();
        format!("robust|{}|{}", sc.compact_json(), serde_json::to_string(self).unwrap_or_default())
    }

    /// The intervals of `p` (control units) that keep the scenario stable
    /// for every Zg of the sweep.
    pub fn run(&self, sc: &Scenario) -> Result<Vec<[f64; 2]>, String> {
        self.p.check()?;
        if self.p.id == "zg" {
            return Err("The robust range is over the Zg sweep, so its parameter cannot be Zg itself.".into());
        }
        let (a, b) = self.over;
        if !(a.is_finite() && b.is_finite() && a > 0.0 && b > 0.0 && a != b) {
            return Err("The Zg sweep range needs two different positive ends.".into());
        }
        let spec = NetworkSpec::from_single(&Scenario { lg: None, ..sc.clone() });
        let p = self.p.param()?;
        let scan = self.p.axis(self.p.n)?;
        let over = MapAxis { path: "Zg".into(), values: grid(a.min(b), a.max(b), self.over_n.max(2)) };
        let tol = p.si_of(1e-3 * (self.p.to - self.p.from).abs());
        let mut scan = scan;
        if scan.values.first() > scan.values.last() {
            scan.values.reverse();
        }
        Ok(robust_range(&spec, &scan, &over, tol)
            .into_iter()
            .map(|[lo, hi]| [p.shown_of(lo), p.shown_of(hi)])
            .collect())
    }
}

/// The sentence the page shows for a robust range.
pub fn robust_sentence(
    name: &str,
    unit: &str,
    mode: &str,
    over: (f64, f64),
    ranges: &[[f64; 2]],
    scan: (f64, f64),
) -> String {
    let f = |v: f64| format!("{}", super::catalogue::round_sig(v, 3));
    let (lo, hi) = (over.0.min(over.1), over.0.max(over.1));
    let (s0, s1) = (scan.0.min(scan.1), scan.0.max(scan.1));
    let unit = if unit.is_empty() { String::new() } else { format!(" {unit}") };
    if ranges.is_empty() {
        return format!(
            "No {name} in {}..{}{unit} keeps {mode} stable for every Zg in {}..{} pu.",
            f(s0),
            f(s1),
            f(lo),
            f(hi)
        );
    }
    format!(
        "{name} keeps {mode} stable for every Zg in {}..{} pu {}{unit}.",
        f(lo),
        f(hi),
        robust_intervals(ranges, scan)
    )
}

/// The intervals of a robust range in words, "from 0.1 (the scan's start)
/// to 0.42 and from ...", an end marked where it is the scan's own
/// (`scan` in either order); both views' robust sentences.
pub fn robust_intervals(ranges: &[[f64; 2]], scan: (f64, f64)) -> String {
    let f = |v: f64| format!("{}", super::catalogue::round_sig(v, 3));
    let (s0, s1) = (scan.0.min(scan.1), scan.0.max(scan.1));
    let parts: Vec<String> = ranges
        .iter()
        .map(|[a, b]| {
            let open_a = if *a <= s0 { " (the scan's start)" } else { "" };
            let open_b = if *b >= s1 { " (the scan's end)" } else { "" };
            format!("from {}{open_a} to {}{open_b}", f(*a), f(*b))
        })
        .collect();
    parts.join(" and ")
}

/// The map request the page starts with for `st`: the first shown mode
/// with a stability boundary preference (GFL, then the others), Zg over the
/// sweep range on x and [`default_y`] on y.
pub fn default_request(st: &PageState) -> MapRequest {
    let order = [1usize, 3, 0, 2];
    let mode = order.into_iter().find(|&i| st.shown[i]).unwrap_or(1);
    request_for(st, mode, "zg", default_y(Mode::PAPER[mode].1))
}

/// A map request for `mode` over controls `x` and `y` with default ranges
/// (Zg over the sweep range).
pub fn request_for(st: &PageState, mode: usize, x: &str, y: &str) -> MapRequest {
    let axis = |id: &str| {
        let (from, to) = if id == "zg" {
            (st.sweep.0.min(st.sweep.1), st.sweep.0.max(st.sweep.1))
        } else {
            match param_by_id(id) {
                Some(p) => default_range(p, (p.num().get)(st)),
                None => (0.0, 1.0),
            }
        };
        AxisReq { id: id.into(), from, to, n: MAP_N }
    };
    MapRequest { mode, x: axis(x), y: axis(y), coarse: COARSE_N, rows_per_slice: ROWS_PER_SLICE }
}

/// Whether the op in `sc` has the path (`op.Q` needs PQ, `op.V` PV).
pub fn op_has(sc: &Scenario, path: &str) -> bool {
    !matches!((path, &sc.op), ("op.Q", OpSpec::PV { .. }) | ("op.V", OpSpec::PQ { .. }))
}

/// Slices of a map job (its request as JSON; 1 for a request that does
/// not parse, whose one slice says why).
pub fn map_job_slices(req: &str) -> usize {
    serde_json::from_str::<MapRequest>(req).map_or(1, |r| r.slices())
}

fn job_error(e: impl std::fmt::Display) -> (Vec<f64>, String) {
    (Vec::new(), serde_json::json!({ "error": e.to_string() }).to_string())
}

/// Slice `k` of a map job: the request and the mode's scenario as JSON,
/// the slice as numbers ([`MapSlice::encode`]) and `{"rows": [a, b],
/// "coarse": bool}` (or `{"error": ...}`).
pub fn map_job_slice(req: &str, sc_json: &str, k: usize) -> (Vec<f64>, String) {
    let req: MapRequest = match serde_json::from_str(req) {
        Ok(r) => r,
        Err(e) => return job_error(format!("a malformed map request: {e}")),
    };
    let sc = match Scenario::from_json(sc_json) {
        Ok(s) => s,
        Err(e) => return job_error(e),
    };
    match req.run_slice(&sc, k) {
        Ok(s) => {
            let meta = serde_json::json!({"rows": [s.row0, s.row0 + s.max_re.len()], "coarse": s.coarse});
            (s.encode(), meta.to_string())
        }
        Err(e) => job_error(e),
    }
}

/// A robust-range job: the intervals as `[lo, hi, lo, hi, ...]` (control
/// units) and `{}` (or `{"error": ...}`).
pub fn robust_job(req: &str, sc_json: &str) -> (Vec<f64>, String) {
    let req: RobustRequest = match serde_json::from_str(req) {
        Ok(r) => r,
        Err(e) => return job_error(format!("a malformed robust-range request: {e}")),
    };
    let sc = match Scenario::from_json(sc_json) {
        Ok(s) => s,
        Err(e) => return job_error(e),
    };
    match req.run(&sc) {
        Ok(r) => (r.into_iter().flatten().collect(), "{}".into()),
        Err(e) => job_error(e),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_design_param_reads_and_writes_its_path_with_its_scale() {
        for op_v in [false, true] {
            let mut st = PageState::default_page();
            if op_v {
                st.op_v = true;
                let p = st.sc.op.p();
                st.set_op(p);
            }
            for p in axis_params(&st) {
                let n = p.num();
                let sc = st.scenario(Mode::GFL);
                let page = (n.get)(&st);
                let model = sc.get_param(p.path).unwrap();
                assert!((p.si_of(page) - model).abs() <= 1e-9 * model.abs().max(1e-12), "{}: {page} vs {model}", p.id);
                // Setting the control is setting the path.
                let mut st2 = st.clone();
                let v = if page > 0.0 { page * 1.37 } else { 0.5 };
                (n.set)(&mut st2, v);
                let got = st2.scenario(Mode::GFL).get_param(p.path).unwrap();
                assert!((got - p.si_of(v)).abs() <= 1e-9 * got.abs().max(1e-12), "{}: set {v}, path reads {got}", p.id);
                assert!(op_has(&sc, p.path));
            }
        }
    }

    #[test]
    fn sensitivity_paths_are_named_by_page_controls() {
        assert_eq!(page_name("ctrl.kpv"), ("kpv".into(), Some("kpv")));
        assert_eq!(page_name("ctrl.kp_pll"), ("kp_pll".into(), Some("kp-pll")));
        assert_eq!(page_name("filter.Lf"), ("Lf".into(), Some("lf")));
        assert_eq!(page_name("grid.V"), ("grid.V".into(), None));
    }

    #[test]
    fn map_slices_cover_the_grid_once_and_round_trip() {
        let st = PageState::default_page();
        let mut req = default_request(&st);
        assert_eq!(Mode::PAPER[req.mode].0, "GFL");
        req.x.n = 7;
        req.y.n = 12;
        req.coarse = 3;
        req.rows_per_slice = 5;
        assert_eq!(req.slices(), 1 + 3);
        let sc = req.scenario(&st);
        let c = req.run_slice(&sc, 0).unwrap();
        assert!(c.coarse && c.nx == 3 && c.max_re.len() == 3);
        let mut rows = vec![0; 12];
        for k in 1..req.slices() {
            let s = req.run_slice(&sc, k).unwrap();
            assert_eq!(MapSlice::decode(&s.encode()).unwrap(), s);
            for n in rows.iter_mut().skip(s.row0).take(s.max_re.len()) {
                *n += 1;
            }
        }
        assert!(rows.iter().all(|&n| n == 1), "{rows:?}");
        assert!(req.run_slice(&sc, 4).is_err());
        assert!(MapSlice::decode(&[0.0, 0.0, 3.0, 2.0, 2.0, 1.0]).is_err());
        assert!(MapSlice::decode(&[]).is_err());
    }

    #[test]
    fn bad_requests_are_sentences_not_panics() {
        let st = PageState::default_page();
        let sc = st.scenario(Mode::GFL);
        let mut r = default_request(&st);
        r.y.id = "zg".into();
        assert!(r.run_slice(&sc, 0).unwrap_err().contains("two different"));
        let mut r = default_request(&st);
        r.y.from = f64::NAN;
        assert!(r.run_slice(&sc, 1).unwrap_err().contains("two numbers"));
        let mut r = default_request(&st);
        r.x.id = "nope".into();
        assert!(r.run_slice(&sc, 0).is_err());
        let mut r = default_request(&st);
        r.y.to = 1e9;
        assert!(r.check().unwrap_err().contains("outside"));
        let rr = RobustRequest { mode: 1, p: r.x.clone(), over: (0.05, 0.95), over_n: 5 };
        assert!(rr.run(&sc).is_err());
    }

    #[test]
    fn jobs_answer_in_numbers_or_a_sentence() {
        let st = PageState::default_page();
        let mut req = default_request(&st);
        req.x.n = 4;
        req.y.n = 3;
        req.coarse = 2;
        let rq = serde_json::to_string(&req).unwrap();
        let sc = st.scenario(Mode::GFL).to_json();
        assert_eq!(map_job_slices(&rq), 2);
        let (d, meta) = map_job_slice(&rq, &sc, 1);
        assert_eq!(MapSlice::decode(&d).unwrap().max_re.len(), 3, "{meta}");
        assert!(meta.contains("\"rows\":[0,3]"), "{meta}");
        let (d, meta) = map_job_slice("{", &sc, 0);
        assert!(d.is_empty() && meta.contains("malformed map request"));
        let (_, meta) = map_job_slice(&rq, "not json", 0);
        assert!(meta.contains("error"));
        assert_eq!(map_job_slices("nope"), 1);
        let (_, meta) = robust_job("[]", &sc);
        assert!(meta.contains("malformed robust"));
    }

    #[test]
    fn the_key_ignores_the_axis_values_and_the_time_domain() {
        let st = PageState::default_page();
        let r = default_request(&st);
        let mut st2 = st.clone();
        st2.sc.zg = 0.33;
        st2.sc.ctrl.kp_pll *= 1.5;
        st2.sc.step.zg_to = 0.4;
        assert_eq!(r.key(&st), r.key(&st2));
        st2.sc.ctrl.ki_pll *= 1.5;
        assert_ne!(r.key(&st), r.key(&st2));
    }

    #[test]
    fn robust_range_of_kp_pll_holds_paper_demo_gfl_over_its_sweep() {
        let st = PageState::default_page();
        let p = AxisReq { id: "kp-pll".into(), from: 0.1, to: 1.5, n: 15 };
        let rr = RobustRequest { mode: 1, p, over: (0.1, 0.7), over_n: 12 };
        let r = rr.run(&st.scenario(Mode::GFL)).unwrap();
        assert_eq!(r.len(), 1, "{r:?}");
        assert!(r[0][0] < 0.417 && r[0][1] > 0.417, "{r:?}");
        let s = robust_sentence("kp_pll", "", "GFL", (0.1, 0.7), &r, (0.1, 1.5));
        assert!(s.starts_with("kp_pll keeps GFL stable for every Zg in 0.1..0.7 pu from "), "{s}");
        assert!(robust_sentence("kpv", "pu", "GFL", (0.1, 0.7), &[], (1.0, 2.0)).starts_with("No kpv"));
    }
}
