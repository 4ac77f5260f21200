//! The design aids' view-model (the four-mode view's stability map card,
//! robust range and ranked parameters), without the browser: which map the
//! page's state calls for (the user's choices, kept valid as the state
//! changes), the map's cells as they arrive (coarse grid, then rows), where
//! its boundary crosses the current row, and the selected pole's parameters
//! ranked as data: the design knobs by default (gains, filter, set-points;
//! the grid, ratings and on/off switches on request), each named as its
//! slider is, with its advice (the step that damps the mode, kept in the
//! slider; "at its maximum"; a switch, never stepped), and "try it": the
//! step applied natively, its predicted and actual shift and the modes it
//! makes unstable ([`try_step`]). `web/app/design.rs` wires it to the
//! card's controls and draws it.

use super::catalogue::{round_sig, Affects, NumSpec, Slider, NUMS};
use super::design::{
    axis_params, default_request, default_y, knob_label, param_by_id, request_for, slider_range, MapRequest, MapSlice,
    RobustRequest, ROBUST_OVER, ROBUST_SCAN,
};
use super::state::PageState;
use crate::analysis::eigen::eigenvalues;
use crate::analysis::map::{CellReading, Leading};
use crate::analysis::modal::linearise;
use crate::analysis::sensitivity::{knob_kind, scenario_sensitivities, KnobKind};
use crate::model::mode::Mode;
use crate::model::params::Params;
use crate::model::scenario::Scenario;
use crate::plot::stability_map::{zero_contour, ColourBy, MapCell};
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// Ranked parameters shown per pole.
pub const TOP: usize = 6;

/// One computed row of the full map, per cell (`None`: infeasible): max Re
/// (1/s), min damping and the frequencies of their modes (Hz, dq frame).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MapRow {
    pub max_re: Vec<Option<f64>>,
    pub min_damping: Vec<Option<f64>>,
    pub max_re_hz: Vec<Option<f64>>,
    pub min_damping_hz: Vec<Option<f64>>,
}

/// Who leads the rightmost mode of one cell of a job's full grid (the cell
/// under the pointer, found on demand: [`crate::analysis::map::leader_at`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CellLeader {
    /// The job whose cells it is of.
    pub job: f64,
    pub cell: (usize, usize),
    /// The device and the state (`None`: no eigenvectors).
    pub leading: Option<(String, String)>,
}

/// What a map cell under the pointer shows: not in yet, no operating
/// point, or its reading.
#[derive(Clone, Debug, PartialEq)]
pub enum CellInfo {
    Pending,
    Infeasible,
    Value {
        reading: CellReading,
        /// The device and the state leading the rightmost mode (`None`:
        /// not found yet, or no eigenvectors; the coarse grid's never).
        leading: Option<(String, String)>,
        /// Whether the value is the coarse grid's nearest cell (the
        /// cell's own row is not in yet).
        coarse: bool,
        /// Whether the leader is still to be found (a computed cell the
        /// page has not asked [`MapCells::set_leader`] of yet).
        finding_leader: bool,
    },
}

/// One of the map card's selects.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapSelect {
    /// `#map-mode`: a mode index.
    Mode,
    /// `#map-x`, `#map-y`: a control id.
    X,
    Y,
    /// `#map-metric`: `re` or `zeta`.
    Metric,
}

/// The map the user asked for.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MapChoice {
    /// The map asked for (None until the page has a state).
    pub req: Option<MapRequest>,
    /// Whether the user chose the axes or typed a range (else they follow
    /// the shown modes and the sweep).
    pub custom_x: bool,
    pub custom_y: bool,
    pub colour_by: Option<ColourBy>,
}

impl MapChoice {
    /// The request `st` calls for: the user's choices, kept valid (a shown
    /// mode, axes that apply, Zg over the sweep unless the user typed its
    /// range). Remembered as the request from now on.
    pub fn request_now(&mut self, st: &PageState) -> MapRequest {
        let mut req = self.req.clone().unwrap_or_else(|| default_request(st));
        if !st.shown[req.mode] {
            let def = default_request(st);
            req.mode = def.mode;
            if !self.custom_y {
                req.y = def.y;
            }
        }
        let applies = |id: &str| axis_params(st).iter().any(|p| p.id == id);
        if !applies(&req.x.id) {
            req.x = request_for(st, req.mode, "zg", &req.y.id).x;
            self.custom_x = false;
        }
        if !applies(&req.y.id) {
            req.y = request_for(st, req.mode, &req.x.id, default_y(Mode::PAPER[req.mode].1)).y;
            self.custom_y = false;
        }
        let follow = request_for(st, req.mode, &req.x.id, &req.y.id);
        if req.x.id == "zg" && !self.custom_x {
            req.x = follow.x.clone();
        }
        if req.y.id == "zg" && !self.custom_y {
            req.y = follow.y;
        }
        self.req = Some(req.clone());
        req
    }

    /// A select of the card set to `value`; whether the map must be asked
    /// for again (the metric only recolours it). A value that is not one of
    /// the select's changes nothing.
    pub fn select(&mut self, st: &PageState, which: MapSelect, value: &str) -> bool {
        let mut req = self.request_now(st);
        match which {
            MapSelect::Mode => {
                let Ok(m) = value.parse::<usize>() else { return false };
                req.mode = m.min(Mode::PAPER.len() - 1);
                if !self.custom_y {
                    req.y = request_for(st, req.mode, &req.x.id, default_y(Mode::PAPER[req.mode].1)).y;
                }
            }
            MapSelect::X => {
                req.x = request_for(st, req.mode, value, &req.y.id).x;
                self.custom_x = value != "zg";
            }
            MapSelect::Y => {
                req.y = request_for(st, req.mode, &req.x.id, value).y;
                self.custom_y = true;
            }
            MapSelect::Metric => {
                self.colour_by = Some(if value == "zeta" { ColourBy::MinDamping } else { ColourBy::MaxRe });
            }
        }
        self.req = Some(req);
        which != MapSelect::Metric
    }

    /// The axes' ranges typed (control units); the request unchanged and
    /// the reason when they do not make a map.
    pub fn set_ranges(&mut self, st: &PageState, x: (f64, f64), y: (f64, f64)) -> Result<(), String> {
        let req = self.request_now(st);
        let mut r = req.clone();
        (r.x.from, r.x.to, r.y.from, r.y.to) = (x.0, x.1, y.0, y.1);
        r.check()?;
        self.custom_x |= r.x != req.x;
        self.custom_y |= r.y != req.y;
        self.req = Some(r);
        Ok(())
    }
}

/// The current values of the map's two parameters (control units; NaN
/// for an axis that is no control): where its marker goes.
pub fn map_current(st: &PageState, req: &MapRequest) -> (f64, f64) {
    let cur = |id: &str| param_by_id(id).map_or(f64::NAN, |p| (p.num().get)(st));
    (cur(&req.x.id), cur(&req.y.id))
}

/// The robust range the map's request calls for: its y parameter over the
/// y range, for every Zg of the sweep.
pub fn robust_request(st: &PageState, req: &MapRequest) -> RobustRequest {
    let mut p = req.y.clone();
    p.n = ROBUST_SCAN;
    RobustRequest { mode: req.mode, p, over: st.sweep, over_n: ROBUST_OVER }
}

/// The grid a map request asks for, whichever view it is of: what
/// [`MapCells`] needs to place, draw and compare its cells.
pub trait MapGrid {
    /// The x and y values of the full grid, in the axes' own units.
    fn xs(&self) -> Vec<f64>;
    fn ys(&self) -> Vec<f64>;
    /// The axes (and whatever else picks the system mapped, such as the
    /// mode): a new map over the same ones shows the previous boundary.
    fn axes(&self) -> String;
}

impl MapGrid for MapRequest {
    fn xs(&self) -> Vec<f64> {
        self.x.values()
    }
    fn ys(&self) -> Vec<f64> {
        self.y.values()
    }
    fn axes(&self) -> String {
        format!("{}|{:?}|{:?}", self.mode, self.x, self.y)
    }
}

/// The map on screen: its key, the job its cells came from, the coarse
/// grid and the full grid's rows as they arrive, and the boundary of the
/// last complete map over the same axes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MapCells {
    pub key: String,
    pub job: f64,
    pub coarse: Option<MapSlice>,
    pub rows: Vec<Option<MapRow>>,
    /// Cells of the full grid computed.
    pub cells_done: usize,
    /// Bumped whenever the cells change (the cached image).
    pub version: u64,
    pub prev: Vec<Option<MapRow>>,
    /// Who leads the rightmost mode of the last cell asked for
    /// ([`Self::leader_wanted`]).
    pub leader: Option<CellLeader>,
    /// The page has a timer set to find a leader ([`Self::ask_leader`]).
    leader_asked: bool,
    prev_axes: String,
    /// The coarse grid and rows on screen when a new map over the same axes
    /// started: shown until the new job's first slice arrives (the old map
    /// stays while the new one computes, and an input that restarts the
    /// map does not redraw it).
    held: Option<(Option<MapSlice>, Vec<Option<MapRow>>)>,
}

impl MapCells {
    /// Starts a new map for `req` (state key `key`): the complete map on
    /// screen becomes the previous boundary when the axes are the same.
    /// Over the same axes, what is on screen stays (see [`Self::held`]) and
    /// [`Self::version`] does not change until a slice of the new job comes.
    pub fn restart(&mut self, req: &impl MapGrid, key: &str) {
        let axes = req.axes();
        let same = self.prev_axes == axes;
        let shows_any = self.coarse.is_some() || self.rows.iter().any(Option::is_some);
        if !same {
            self.held = None;
        } else if self.held.is_none() && shows_any {
            self.held = Some((self.coarse.take(), self.rows.clone()));
        }
        let complete = !self.rows.is_empty() && self.rows.iter().all(|r| r.is_some());
        if complete && same {
            self.prev = std::mem::take(&mut self.rows);
        } else if !same {
            self.prev.clear();
        }
        self.prev_axes = axes;
        self.key = key.to_string();
        self.job = 0.0;
        self.coarse = None;
        self.rows = vec![None; req.ys().len()];
        self.cells_done = 0;
        if self.held.is_none() {
            self.version += 1;
        }
    }

    /// Whether the cells shown are the previous map's, held while the new
    /// one has sent nothing yet.
    pub fn held(&self) -> bool {
        self.held.is_some()
    }

    /// A slice of job `id` arrived.
    pub fn take(&mut self, id: f64, slice: MapSlice) {
        self.job = id;
        self.held = None;
        self.version += 1;
        if slice.coarse {
            self.coarse = Some(slice);
            return;
        }
        let mut hz = slice.max_re_hz.into_iter().zip(slice.min_damping_hz);
        for (k, (r, z)) in slice.max_re.into_iter().zip(slice.min_damping).enumerate() {
            let (max_re_hz, min_damping_hz) = hz.next().unwrap_or_default();
            if let Some(slot) = self.rows.get_mut(slice.row0 + k) {
                if slot.is_none() {
                    self.cells_done += r.len();
                }
                *slot = Some(MapRow { max_re: r, min_damping: z, max_re_hz, min_damping_hz });
            }
        }
    }

    /// Whether the page should find who leads cell `(ix, iy)`'s rightmost
    /// mode: the cell is a computed, feasible cell of the job on screen (not
    /// held, not the coarse grid's stand-in) whose leader is not known yet.
    pub fn leader_wanted(&self, ix: usize, iy: usize) -> bool {
        let computed = self.held.is_none()
            && self
                .rows
                .get(iy)
                .and_then(|r| r.as_ref())
                .is_some_and(|r| r.max_re.get(ix).copied().flatten().is_some());
        computed && !self.leader.as_ref().is_some_and(|l| l.job == self.job && l.cell == (ix, iy))
    }

    /// Who leads cell `(ix, iy)`'s rightmost mode, found for job `job`
    /// (dropped if the job on screen is another by now).
    pub fn set_leader(&mut self, job: f64, cell: (usize, usize), leading: Option<Leading>) {
        if job == self.job && self.held.is_none() {
            self.leader = Some(CellLeader { job, cell, leading: leading.map(|l| (l.device, l.state)) });
        }
    }

    /// The readout of `hover` (the cell under the pointer) was written:
    /// whether the page should set a timer to find its leader (it is
    /// wanted and no timer is set; from now on one is).
    pub fn ask_leader(&mut self, hover: Option<(usize, usize)>) -> bool {
        let wanted = hover.is_some_and(|(ix, iy)| self.leader_wanted(ix, iy));
        wanted && !std::mem::replace(&mut self.leader_asked, true)
    }

    /// The page's timer fired with the pointer over `hover`: the cell whose
    /// leader to find now, if it is still wanted (the pointer may have
    /// moved on, the map restarted).
    pub fn leader_due(&mut self, hover: Option<(usize, usize)>) -> Option<(usize, usize)> {
        self.leader_asked = false;
        hover.filter(|&(ix, iy)| self.leader_wanted(ix, iy))
    }

    /// What cell `(ix, iy)` of `req`'s full grid shows: its row where
    /// computed, the coarse grid's nearest cell elsewhere (of the held map
    /// while there is one, as [`Self::cells`] draws); `None` off the grid.
    pub fn cell_at(&self, req: &impl MapGrid, ix: usize, iy: usize) -> Option<CellInfo> {
        let (nx, ny) = (req.xs().len(), req.ys().len());
        if ix >= nx || iy >= ny {
            return None;
        }
        let (coarse, rows) = match &self.held {
            Some((c, r)) => (c, r),
            None => (&self.coarse, &self.rows),
        };
        let get = |g: &[Option<f64>], k: usize| g.get(k).copied().flatten();
        let info = |reading: Option<CellReading>, leading: Option<(&str, &str)>, coarse: bool| match reading {
            Some(reading) => CellInfo::Value {
                reading,
                leading: leading.map(|(d, s)| (d.to_string(), s.to_string())),
                coarse,
                finding_leader: !coarse && self.leader_wanted(ix, iy),
            },
            None => CellInfo::Infeasible,
        };
        if let Some(r) = rows.get(iy).and_then(|r| r.as_ref()) {
            let reading = reading_of([&r.max_re, &r.max_re_hz, &r.min_damping, &r.min_damping_hz].map(|g| get(g, ix)));
            let leading = self
                .leader
                .as_ref()
                .filter(|l| self.held.is_none() && l.job == self.job && l.cell == (ix, iy))
                .and_then(|l| l.leading.as_ref())
                .map(|(d, s)| (d.as_str(), s.as_str()));
            return Some(info(reading, leading, false));
        }
        let Some(c) = coarse else { return Some(CellInfo::Pending) };
        let (cx, cy) = (nearest_index(ix, nx, c.nx), nearest_index(iy, ny, c.ny));
        let at = |g: &[Vec<Option<f64>>]| g.get(cy).and_then(|r| get(r, cx));
        let reading = reading_of([&c.max_re, &c.max_re_hz, &c.min_damping, &c.min_damping_hz].map(|g| at(g)));
        Some(info(reading, None, true))
    }

    /// Cells of the full grid of `req`.
    pub fn total(&self, req: Option<&impl MapGrid>) -> usize {
        self.rows.len() * req.map_or(0, |r| r.xs().len())
    }

    /// The cells to draw, `[iy][ix]`: full rows where computed, the coarse
    /// grid's nearest cell elsewhere, pending where neither is in (of the
    /// held map while there is one).
    pub fn cells(&self, req: &impl MapGrid) -> Vec<Vec<MapCell>> {
        let (nx, ny) = (req.xs().len(), req.ys().len());
        let near = nearest_index;
        let cell = |r: Option<f64>, z: Option<f64>| match (r, z) {
            (Some(max_re), Some(min_damping)) => MapCell::Value { max_re, min_damping },
            _ => MapCell::Infeasible,
        };
        let (coarse, rows) = match &self.held {
            Some((c, r)) => (c, r),
            None => (&self.coarse, &self.rows),
        };
        (0..ny)
            .map(|iy| match rows.get(iy).and_then(|r| r.as_ref()) {
                Some(r) => (0..nx).map(|ix| cell(r.max_re[ix], r.min_damping[ix])).collect(),
                None => match coarse {
                    Some(c) => {
                        let cy = near(iy, ny, c.ny);
                        (0..nx)
                            .map(|ix| {
                                let cx = near(ix, nx, c.nx);
                                cell(c.max_re[cy][cx], c.min_damping[cy][cx])
                            })
                            .collect()
                    }
                    None => vec![MapCell::Pending; nx],
                },
            })
            .collect()
    }

    /// The boundary of the previous complete map (none when it was over
    /// other axes).
    pub fn previous_boundary(&self, req: &impl MapGrid) -> Vec<[(f64, f64); 2]> {
        let ys = req.ys();
        if self.prev.len() != ys.len() {
            return vec![];
        }
        zero_contour(&req.xs(), &ys, |ix, iy| self.prev[iy].as_ref().and_then(|r| r.max_re.get(ix).copied().flatten()))
    }

    /// `#map-boundary`: where the boundary crosses the row of the current
    /// y value, now and before the last change ("" when the current y is
    /// off the map or its row is not in yet; `None` when an axis is no
    /// control).
    pub fn boundary_sentence(&self, st: &PageState, req: &MapRequest) -> Option<String> {
        let (Some(p), Some(px)) = (param_by_id(&req.y.id), param_by_id(&req.x.id)) else { return None };
        let row = BoundaryRow { y: (p.num().get)(st), y_range: (req.y.from, req.y.to), y_name: p.num().name };
        Some(self.boundary_text(req, &row, px.num().name, &format!(" {}", px.num().unit_text)))
    }

    /// Where the boundary of the map over `req` crosses `row`, now and
    /// before the last change, the x values named `x_name` and followed by
    /// `x_unit` (as given: " pu", or ""): both views' boundary line ("" when
    /// the row is off the map or not in yet).
    pub fn boundary_text(&self, req: &impl MapGrid, row: &BoundaryRow, x_name: &str, x_unit: &str) -> String {
        let (ys, xs) = (req.ys(), req.xs());
        let (y, (from, to)) = (row.y, row.y_range);
        let (lo, hi) = (from.min(to), from.max(to));
        if !(lo..=hi).contains(&y) || ys.len() < 2 {
            return String::new();
        }
        let iy = ((y - from) / (to - from) * (ys.len() - 1) as f64).round() as usize;
        let at = |rows: &[Option<MapRow>]| -> Option<Vec<f64>> {
            let r = rows.get(iy)?.as_ref()?;
            Some(row_crossings(&xs, &r.max_re))
        };
        let num = |v: f64| format!("{}", round_sig(round_sig(v, 3), 6));
        let f = |v: &[f64]| {
            if v.is_empty() {
                "none in the map's range".to_string()
            } else {
                v.iter().map(|x| num(*x)).collect::<Vec<_>>().join(", ")
            }
        };
        let yn = &row.y_name;
        match (at(&self.rows), at(&self.prev)) {
            (Some(now), Some(before)) => format!(
                "Boundary at {yn} = {}: {x_name} = {}{x_unit} (before the last change: {}).",
                num(ys[iy]),
                f(&now),
                f(&before)
            ),
            (Some(now), None) => format!("Boundary at {yn} = {}: {x_name} = {}{x_unit}.", num(ys[iy]), f(&now)),
            _ => String::new(),
        }
    }
}

/// The row a boundary line reads: the current value `y` of the map's y
/// axis, the axis's range (its ends as the request gives them) and its
/// name as the line says it.
#[derive(Clone, Debug, PartialEq)]
pub struct BoundaryRow<'a> {
    pub y: f64,
    pub y_range: (f64, f64),
    pub y_name: &'a str,
}

/// The pointer over a map card (both views): the cell read out, whether a
/// tap chose it, and the point tapped. A mouse reads the cell it moves
/// over and a click sets both axes there; a finger (or pen) only reads
/// the cell it taps (its moves are scrolls), and the card's "set both
/// parameters here" sets the point tapped.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MapPointer {
    pub hover: Option<(usize, usize)>,
    pub touch: bool,
    pub tapped: Option<(f64, f64)>,
}

/// What a pointer event over a map asks of the page: rewrite the readout,
/// set both axes to a point (the axes' units).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PointerAct {
    pub rewrite: bool,
    pub set: Option<(f64, f64)>,
}

impl MapPointer {
    /// A pointer event at `at` (the axes' units; `None` outside the
    /// plotting area) over the grid `xs` x `ys`: `down` a press, `touch` a
    /// finger or a pen.
    pub fn event(&mut self, xs: &[f64], ys: &[f64], at: Option<(f64, f64)>, down: bool, touch: bool) -> PointerAct {
        let Some(at) = at.filter(|_| down || !touch) else { return PointerAct::default() };
        let cell = cell_under(xs, ys, at);
        let changed = self.hover != cell || self.touch != touch;
        *self = MapPointer { hover: cell, touch, tapped: (touch && down).then_some(at) };
        PointerAct { rewrite: changed || down, set: (down && !touch).then_some(at) }
    }

    /// The pointer left the map; whether the readout must be rewritten (a
    /// mouse's readout goes; a tap's stays, a lifted finger leaves too).
    pub fn leave(&mut self, touch: bool) -> bool {
        if touch || self.hover.is_none() {
            return false;
        }
        self.hover = None;
        true
    }
}

/// The cell of a `xs` x `ys` grid under the point `(x, y)` (the axes'
/// units): the nearest grid value on each axis, as the map draws each
/// cell from the midpoints to its neighbours; `None` outside the grid.
pub fn cell_under(xs: &[f64], ys: &[f64], (x, y): (f64, f64)) -> Option<(usize, usize)> {
    let near = |v: &[f64], p: f64| -> Option<usize> {
        let (lo, hi) = v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &u| (a.min(u), b.max(u)));
        if !(p.is_finite() && lo <= p && p <= hi) {
            return None;
        }
        (0..v.len()).min_by(|&a, &b| (v[a] - p).abs().total_cmp(&(v[b] - p).abs()))
    };
    Some((near(xs, x)?, near(ys, y)?))
}

/// The coarse index nearest to index `i` of `n` points, on a grid of `c`.
fn nearest_index(i: usize, n: usize, c: usize) -> usize {
    if n < 2 || c < 2 {
        0
    } else {
        ((i as f64) * (c - 1) as f64 / (n - 1) as f64).round() as usize
    }
}

/// A cell's reading from its `[max_re, max_re_hz, min_damping,
/// min_damping_hz]` (`None` unless all four are in).
fn reading_of(v: [Option<f64>; 4]) -> Option<CellReading> {
    Some(CellReading { max_re: v[0]?, max_re_hz: v[1]?, min_damping: v[2]?, min_damping_hz: v[3]? })
}

/// Where `max_re` changes sign along a row (linear between neighbours).
pub fn row_crossings(xs: &[f64], row: &[Option<f64>]) -> Vec<f64> {
    let mut out = vec![];
    for k in 1..xs.len().min(row.len()) {
        if let (Some(a), Some(b)) = (row[k - 1], row[k]) {
            if (a < 0.0) != (b < 0.0) {
                out.push(xs[k - 1] + a / (a - b) * (xs[k] - xs[k - 1]));
            }
        }
    }
    out
}

/// What a ranked row offers the user.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Advice {
    /// Move the control to `to` (its units) to damp the mode: "try it".
    /// A raise when `to` is above the row's value.
    Step { to: f64 },
    /// The way that damps the mode is blocked: the control is at its
    /// slider's end (`raise`: raising would damp, and it is at its maximum).
    AtLimit { raise: bool },
    /// An on/off feature: its derivative is shown, no gradient step offered.
    Switch,
    /// No page control sets this path (grid voltage, the device rating).
    NoControl,
}

/// One ranked parameter of the selected pole.
#[derive(Clone, Debug, PartialEq)]
pub struct RankedRow {
    /// The scenario path.
    pub param: String,
    /// What the page calls it (the control's label, "Voltage loop kiv"),
    /// its unit as the control shows it (plain text, "" when none) and its
    /// control's id if it has one.
    pub label: String,
    pub unit: String,
    pub control: Option<&'static str>,
    pub kind: KnobKind,
    /// The value now, in the control's units (the path's own without a
    /// control).
    pub value: f64,
    /// `Re(p d lambda / dp)`, 1/s: the shift of the real part for a +100 %
    /// change. Negative: raising the parameter damps the mode.
    pub re_scaled: f64,
    /// `d lambda / d value`, `[re, im]`, 1/s per unit of [`Self::value`].
    pub d_lambda: [f64; 2],
    pub advice: Advice,
}

impl RankedRow {
    /// Whether raising the parameter damps the mode (to first order).
    pub fn raise_damps(&self) -> bool {
        self.re_scaled < 0.0
    }
}

/// The relative size of a "try it" step: 5 %, small enough for the first
/// order to predict the shift, large enough to see it.
pub const TRY_REL_STEP: f64 = 0.05;

/// Where "try it" moves control `n` from `v` (its units): 5 % up
/// (`raise`) or down, from 0 to the slider's first position above 0 (a
/// logarithmic slider) or 5 % of its span, kept in the slider's range and
/// rounded to 4 significant digits as the page sets controls; `None` when
/// the slider's end leaves no step that way.
pub fn try_target(n: &NumSpec, v: f64, raise: bool) -> Option<f64> {
    let (lo, hi) = slider_range(n);
    let dir = if raise { 1.0 } else { -1.0 };
    let to = if v != 0.0 {
        v + dir * TRY_REL_STEP * v.abs()
    } else {
        match n.slider {
            Slider::Log { min, .. } => dir * min,
            Slider::Lin { .. } => dir * TRY_REL_STEP * (hi - lo),
        }
    };
    if !to.is_finite() || lo > hi {
        return None;
    }
    let to = round_sig(to.clamp(lo, hi), 4).clamp(lo, hi);
    let moved = (to - v) * dir > 1e-9 * v.abs().max(1e-12);
    moved.then_some(to)
}

/// The advice for a row: a switch or a path with no control has no step;
/// otherwise the step that damps the mode, or the slider's end that blocks it.
fn advice(st: &PageState, kind: KnobKind, control: Option<&'static str>, raise: bool) -> Advice {
    if kind == KnobKind::Switch {
        return Advice::Switch;
    }
    let Some(p) = control.and_then(param_by_id) else { return Advice::NoControl };
    let n = p.num();
    match try_target(n, (n.get)(st), raise) {
        Some(to) => Advice::Step { to },
        None => Advice::AtLimit { raise },
    }
}

/// The parameters that move the selected pole, ranked: the design knobs
/// (gains, filter, set-points; see [`pole_ranking_in`]).
pub fn pole_ranking(st: &PageState, mode: usize, z: Complex64) -> Result<(Vec<RankedRow>, Option<String>), String> {
    pole_ranking_in(st, mode, z, false)
}

/// The parameters that move the selected pole, ranked by `|Re(p dlambda/dp)|`:
/// the design knobs (gains, filter, set-points), or with `all` also the
/// grid, the ratings and the on/off switches; the top [`TOP`] whose shift
/// is not negligible, each with its label, unit and advice, and the top
/// parameter's path; or why there is no ranking.
pub fn pole_ranking_in(
    st: &PageState,
    mode: usize,
    z: Complex64,
    all: bool,
) -> Result<(Vec<RankedRow>, Option<String>), String> {
    let sc = st.scenario(Mode::PAPER.get(mode).ok_or("no such mode")?.1);
    Ok(ranking_rows(st, &pole_sens(&sc, z)?, all))
}

/// The numbers a ranking is made of: every parameter's sensitivity of one
/// eigenvalue, largest `|Re(p dlambda/dp)|` first. The page's worker
/// computes them (`JobSpec::Sens`: a Jacobian per parameter, 1-14 ms) and
/// the page makes the rows ([`ranking_rows`]), so an input's handler does
/// not wait for them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PoleSens {
    pub ranked: Vec<SensRow>,
}

/// One parameter's sensitivity, as [`PoleSens`] carries it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SensRow {
    pub param: String,
    /// `Re(p d lambda / dp)`, 1/s.
    pub re_scaled: f64,
    /// The parameter's value, SI.
    pub value: f64,
    /// `d lambda / dp`, `[re, im]`, 1/s per SI unit.
    pub d_lambda: [f64; 2],
}

/// The sensitivities of scenario `sc`'s eigenvalue nearest `z` (either
/// half-plane: the upper one is taken).
pub fn pole_sens(sc: &Scenario, z: Complex64) -> Result<PoleSens, String> {
    let res = scenario_sensitivities(sc, &[Complex64::new(z.re, z.im.abs())]).map_err(|e| e.to_string())?;
    let m = res.first().ok_or_else(|| "no mode near this pole".to_string())?;
    let ranked = m
        .ranked()
        .into_iter()
        .map(|r| {
            let s = m.sensitivities.iter().find(|s| s.param == r.param);
            SensRow {
                value: s.map_or(f64::NAN, |s| s.value),
                d_lambda: s.map_or([f64::NAN; 2], |s| s.d_lambda),
                param: r.param,
                re_scaled: r.re_scaled,
            }
        })
        .collect();
    Ok(PoleSens { ranked })
}

/// The ranking's rows from its numbers `m` (see [`pole_ranking_in`]).
pub fn ranking_rows(st: &PageState, m: &PoleSens, all: bool) -> (Vec<RankedRow>, Option<String>) {
    let ranked: Vec<&SensRow> =
        m.ranked.iter().filter(|r| r.re_scaled.is_finite() && (all || knob_kind(&r.param).is_design())).collect();
    let top = ranked.first().map(|r| r.param.clone());
    let big = ranked.first().map_or(0.0, |r| r.re_scaled.abs());
    let ranked = ranked
        .into_iter()
        .filter(|r| r.re_scaled.abs() > 1e-6 * big.max(1e-9))
        .take(TOP)
        .map(|r| {
            let kind = knob_kind(&r.param);
            let (label, unit, control) = knob_label(st, &r.param);
            let p = control.and_then(param_by_id);
            let per = p.map_or(1.0, |p| p.per_si);
            let d_lambda = [r.d_lambda[0] / per, r.d_lambda[1] / per];
            // The value as the control shows it (its own rounding).
            let value = match p {
                Some(p) => (p.num().get)(st),
                None => r.value,
            };
            let advice = advice(st, kind, control, r.re_scaled < 0.0);
            RankedRow {
                param: r.param.clone(),
                label,
                unit,
                control,
                kind,
                value,
                re_scaled: r.re_scaled,
                d_lambda,
                advice,
            }
        })
        .collect();
    (ranked, top)
}

/// A mode a "try it" step made unstable.
#[derive(Clone, Debug, PartialEq)]
pub struct NewlyUnstable {
    /// Index in [`Mode::PAPER`] of the device it belongs to.
    pub mode: usize,
    /// The eigenvalue after the step (`Im >= 0`), 1/s.
    pub pole: Complex64,
}

/// What a "try it" step did.
#[derive(Clone, Debug, PartialEq)]
pub struct TryOutcome {
    /// The mode (index in [`Mode::PAPER`]) of the selected pole.
    pub mode: usize,
    pub param: String,
    pub label: String,
    pub unit: String,
    pub control: &'static str,
    /// The control's value before and after, in its units.
    pub from: f64,
    pub to: f64,
    /// The selected pole before, the first-order prediction
    /// `before + d lambda/d value (to - from)`, and the pole after the step
    /// nearest the prediction (all `Im >= 0`, 1/s).
    pub before: Complex64,
    pub predicted: Complex64,
    pub actual: Complex64,
    /// Modes of the shown devices in the right half-plane after the step
    /// whose nearest pole before it was not (the selected one excepted).
    pub newly_unstable: Vec<NewlyUnstable>,
}

/// The eigenvalues with `Im >= 0` of device `mode` in `st`.
fn upper_poles(st: &PageState, mode: usize) -> Result<Vec<Complex64>, String> {
    let sc = st.scenario(Mode::PAPER[mode].1);
    let params = Params::from_scenario(&sc).map_err(|e| e.to_string())?;
    let lin = linearise(&params).map_err(|e| e.to_string())?;
    let eigs = eigenvalues(&lin.a_pu).map_err(|e| e.to_string())?;
    Ok(eigs.into_iter().filter(|z| z.im >= 0.0).collect())
}

/// The pole of `poles` nearest `z`.
fn nearest(poles: &[Complex64], z: Complex64) -> Option<Complex64> {
    poles.iter().copied().min_by(|a, b| (a - z).norm().total_cmp(&(b - z).norm()))
}

/// "Try it" on ranked row `row` of the selected pole `z` of device `mode`:
/// the page state with the row's control moved to its step, what the step
/// affects, and the outcome: predicted vs actual pole and the modes it made
/// unstable in every shown device; the reason when the row offers no step
/// or the state after it has no poles.
pub fn try_step(
    st: &PageState,
    mode: usize,
    z: Complex64,
    row: &RankedRow,
) -> Result<(PageState, Affects, TryOutcome), String> {
    let Advice::Step { to } = row.advice else {
        return Err(format!("{} offers no step to try", row.label));
    };
    let control = row.control.ok_or_else(|| format!("{} has no control", row.label))?;
    if Mode::PAPER.get(mode).is_none() {
        return Err("No such mode.".into());
    }
    let before = Complex64::new(z.re, z.im.abs());
    let (after, affects) = set_controls(st, &[(control, to)])?;
    let n = param_by_id(control).ok_or("not a model parameter")?.num();
    let (from, to) = ((n.get)(st), (n.get)(&after));
    let d = Complex64::new(row.d_lambda[0], row.d_lambda[1]);
    let predicted = before + d * (to - from);
    let mut actual = None;
    let mut newly_unstable = vec![];
    for i in (0..Mode::PAPER.len()).filter(|&i| st.shown[i] || i == mode) {
        let (old, new) = match (upper_poles(st, i), upper_poles(&after, i)) {
            (Ok(a), Ok(b)) => (a, b),
            (_, Err(e)) if i == mode => return Err(e),
            _ => continue,
        };
        let moved = if i == mode { nearest(&new, predicted) } else { None };
        if i == mode {
            actual = moved;
        }
        for p in new.iter().copied().filter(|p| p.re > 0.0 && Some(*p) != moved) {
            if nearest(&old, p).is_some_and(|q| q.re <= 0.0) {
                newly_unstable.push(NewlyUnstable { mode: i, pole: p });
            }
        }
    }
    let actual = actual.ok_or("no pole after the step")?;
    newly_unstable.sort_by(|a, b| b.pole.re.total_cmp(&a.pole.re));
    let outcome = TryOutcome {
        mode,
        param: row.param.clone(),
        label: row.label.clone(),
        unit: row.unit.clone(),
        control,
        from,
        to,
        before,
        predicted,
        actual,
        newly_unstable,
    };
    Ok((after, affects, outcome))
}

/// The key of a ranking: the model, Zg, the mode and the pole.
pub fn ranking_key(st: &PageState, mode: usize, z: Complex64) -> String {
    format!("{}|{}|{mode}|{:.9e}|{:.9e}", st.model_key(), st.sc.zg, z.re, z.im.abs())
}

/// `st` with controls set by id (each value rounded to 4 significant
/// digits and kept in its control's range), and what the change affects;
/// the reason when the scenario would not be valid.
pub fn set_controls(st: &PageState, values: &[(&str, f64)]) -> Result<(PageState, Affects), String> {
    let mut affects = Affects::View;
    let mut st = st.clone();
    for &(id, v) in values {
        let Some(n) = NUMS.iter().find(|n| n.id == id) else { continue };
        let v = round_sig(v, 4).clamp(n.min, n.max);
        (n.set)(&mut st, v);
        affects = match (affects, n.affects) {
            (_, Affects::Model) | (Affects::Model, _) => Affects::Model,
            (_, a) => a,
        };
    }
    st.scenario(Mode::GFL).validate().map_err(|e| format!("Not applied: {e}."))?;
    Ok((st, affects))
}
