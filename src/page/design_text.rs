//! What the four-mode view's design aids say and show, as text and plot
//! data the browser layer only puts on screen: the selected pole's ranked
//! parameters (HTML, with "try it" and its outcome), the robust range's
//! sentence, the map card's axis options, the stability map's plot
//! (titles, axes, cells, markers) and the readout of the cell under the
//! pointer (both views' map cards).

use super::catalogue::{param_by_id, round_sig};
use super::design::{axis_params, robust_sentence, MapRequest};
use super::design_view::{robust_request, Advice, CellInfo, MapCells, MapChoice, RankedRow, TryOutcome};
use super::html::{esc, plain_text};
use super::state::PageState;
use crate::analysis::sensitivity::KnobKind;
use crate::model::mode::Mode;
use crate::plot::stability_map::{ColourBy, StabilityMapPlot};

/// `v` with its sign: `+12.3`, `-4`.
fn signed(v: f64) -> String {
    if v > 0.0 {
        format!("+{v}")
    } else {
        format!("{v}")
    }
}

/// A number as the ranking prints it: 4 significant digits.
fn num(v: f64) -> String {
    format!("{}", round_sig(v, 4))
}

/// `v unit` (just `v` for a dimensionless control).
fn with_unit(v: f64, unit: &str) -> String {
    if unit.is_empty() {
        num(v)
    } else {
        format!("{} {unit}", num(v))
    }
}

/// The per-unit of a derivative: "per A/(V s)", "per unit" when the
/// control has no unit.
fn per_unit(unit: &str) -> String {
    if unit.is_empty() {
        "per unit".into()
    } else {
        format!("per {unit}")
    }
}

/// The `data-advice` of a row: raise, lower, at-max, at-min, switch, none.
fn advice_key(r: &RankedRow) -> &'static str {
    match r.advice {
        Advice::Step { .. } if r.raise_damps() => "raise",
        Advice::Step { .. } => "lower",
        Advice::AtLimit { raise: true } => "at-max",
        Advice::AtLimit { raise: false } => "at-min",
        Advice::Switch => "switch",
        Advice::NoControl => "none",
    }
}

/// One row of the ranking: what to do, in the control's own label and
/// unit, its shift, and "try it" where a step is offered.
fn ranking_item(k: usize, r: &RankedRow) -> String {
    let label = esc(&r.label);
    let verb = if r.raise_damps() { "raise" } else { "lower" };
    let now = with_unit(r.value, &r.unit);
    let text = match r.advice {
        Advice::Step { .. } | Advice::NoControl => format!("<b>{verb} {label}</b>: damps this mode"),
        Advice::AtLimit { raise } => format!(
            "<b>{label}</b> is at its {}: {} it would damp this mode",
            if raise { "maximum" } else { "minimum" },
            if raise { "raising" } else { "lowering" }
        ),
        Advice::Switch => format!("<b>{label}</b>: switch, not continuous (on 1, off 0)"),
    };
    // A switch's button toggles it (the page's switches are check boxes).
    let title = if r.advice == Advice::Switch {
        format!("turn {label} on or off")
    } else {
        format!("go to the {label} control")
    };
    let body = match r.control {
        Some(id) => {
            format!("<button type=\"button\" class=\"sens-go\" data-focus=\"{id}\" title=\"{title}\">{text}</button>")
        }
        None => format!("<span title=\"no control on this page\">{text}</span>"),
    };
    let detail =
        format!("now {}; dRe/dp {} 1/s {}", esc(&now), signed(round_sig(r.d_lambda[0], 3)), esc(&per_unit(&r.unit)));
    let try_it = match r.advice {
        Advice::Step { to } => format!(
            " <button type=\"button\" class=\"sens-try\" data-try=\"{k}\" title=\"set {label} to {t} and compare the pole's shift with the first-order prediction\">try it: {t}</button>",
            t = esc(&with_unit(to, &r.unit))
        ),
        _ => String::new(),
    };
    let to = match r.advice {
        Advice::Step { to } => format!(" data-to=\"{to}\""),
        _ => String::new(),
    };
    format!(
        "<li data-param=\"{p}\" data-control=\"{c}\" data-re=\"{re}\" data-kind=\"{kind}\" data-advice=\"{adv}\"{to}>{body} \
         <span class=\"sens-v\">{v} 1/s</span> <span class=\"sens-d\">({detail})</span>{try_it}</li>",
        p = esc(&r.param),
        c = r.control.unwrap_or(""),
        re = r.re_scaled,
        kind = kind_key(r.kind),
        adv = advice_key(r),
        v = signed(round_sig(r.re_scaled, 3)),
    )
}

/// The `data-kind` of a row.
fn kind_key(k: KnobKind) -> &'static str {
    match k {
        KnobKind::Gain => "gain",
        KnobKind::Filter => "filter",
        KnobKind::SetPoint => "set_point",
        KnobKind::Grid => "grid",
        KnobKind::Rating => "rating",
        KnobKind::Switch => "switch",
    }
}

/// The ranked list of mode `name`'s selected pole (`#pole-sens`), design
/// knobs only (see [`ranking_html_in`]).
pub fn ranking_html(name: &str, rows: &[RankedRow]) -> String {
    ranking_html_in(name, rows, false)
}

/// The ranked list of mode `name`'s selected pole (`#pole-sens`): each
/// parameter with what to do with it in its control's label and unit (a
/// button to its control when it has one), its shift, 1/s, and "try it"
/// where a step is offered; a toggle (`#sens-all`, checked when `all`)
/// adds the grid, the ratings and the switches.
pub fn ranking_html_in(name: &str, rows: &[RankedRow], all: bool) -> String {
    let items: String = rows.iter().enumerate().map(|(k, r)| ranking_item(k, r)).collect();
    let checked = if all { " checked" } else { "" };
    format!(
        "<p class=\"sens-h\"><b>What moves this {name} pole</b> (Re of p&thinsp;d&lambda;/dp: the shift of \
         its real part for a +100&nbsp;% change)</p><ol class=\"sens-list\">{items}</ol>\
         <label class=\"sens-all\"><input type=\"checkbox\" id=\"sens-all\"{checked}> also the grid, \
         ratings and on/off switches (not design knobs)</label>"
    )
}

/// The outcome of a "try it" step (`.sens-try-out`, above the ranking):
/// the control's move, the predicted and the actual shift of the pole, and
/// a warning for each mode the step made unstable. `data-predicted` and
/// `data-actual` hold `re,im` (1/s).
pub fn try_html(o: &TryOutcome) -> String {
    let shift = |z: num_complex::Complex64| {
        let d = z - o.before;
        format!("Re {} 1/s, Im {} 1/s", signed(round_sig(d.re, 3)), signed(round_sig(d.im, 3)))
    };
    let warn: String = o
        .newly_unstable
        .iter()
        .map(|u| {
            let f = num(u.pole.im / (2.0 * std::f64::consts::PI));
            let whose = if u.mode == o.mode { String::new() } else { format!("{}'s ", Mode::PAPER[u.mode].0) };
            format!(
                "<p class=\"warn sens-warn\">This step makes {whose}{f} Hz mode (dq frame) unstable: Re = {} 1/s.</p>",
                signed(round_sig(u.pole.re, 3))
            )
        })
        .collect();
    let crossed = if o.actual.re > 0.0 && o.before.re <= 0.0 {
        "<p class=\"warn sens-warn\">This pole is now unstable.</p>"
    } else {
        ""
    };
    format!(
        "<div class=\"sens-try-out\" data-param=\"{p}\" data-control=\"{c}\" data-from=\"{from}\" data-to=\"{to}\" \
         data-predicted=\"{pr},{pi}\" data-actual=\"{ar},{ai}\" data-unstable=\"{nu}\"><p>Tried {label}: {a} &rarr; {b}. \
         Shift of the pole predicted (first order) {sp}; actual {sa} (now {re} {sign} j{im} 1/s).</p>{crossed}{warn}</div>",
        p = esc(&o.param),
        c = o.control,
        from = o.from,
        to = o.to,
        pr = o.predicted.re,
        pi = o.predicted.im,
        ar = o.actual.re,
        ai = o.actual.im,
        nu = o.newly_unstable.len(),
        label = esc(&o.label),
        a = esc(&with_unit(o.from, &o.unit)),
        b = esc(&with_unit(o.to, &o.unit)),
        sp = shift(o.predicted),
        sa = shift(o.actual),
        re = num(o.actual.re),
        sign = if o.actual.im < 0.0 { "-" } else { "+" },
        im = num(o.actual.im.abs()),
    )
}

/// Why the ranking could not be computed.
pub fn ranking_error_html(e: &str) -> String {
    format!("<p class=\"error\">The sensitivities could not be computed: {}.</p>", esc(e))
}

/// The robust range's line (`#map-robust`) for the intervals `ranges`
/// (control units) of the map `req`, or its error.
pub fn robust_text(st: &PageState, req: &MapRequest, ranges: Result<&[[f64; 2]], &str>) -> String {
    let rr = robust_request(st, req);
    match ranges {
        Err(e) => format!("Robust range: {e}"),
        Ok(r) => {
            let (name, unit) = param_by_id(&rr.p.id)
                .map(|p| (p.num().name.to_string(), p.num().unit_text.to_string()))
                .unwrap_or_default();
            let s = robust_sentence(&name, &unit, Mode::PAPER[rr.mode].0, rr.over, r, (rr.p.from, rr.p.to));
            format!("Robust range: {s}")
        }
    }
}

/// The options of the map's mode select (the shown modes) and of its axis
/// selects (the parameters that apply, with their units).
pub fn map_options(st: &PageState) -> (String, String) {
    let modes = st.shown_modes().iter().map(|(i, name, _)| format!("<option value=\"{i}\">{name}</option>")).collect();
    let axes = axis_params(st)
        .iter()
        .map(|p| {
            let n = p.num();
            let unit = n.unit_in(st);
            let unit = if unit.is_empty() { String::new() } else { format!(" ({unit})") };
            format!("<option value=\"{}\">{}{unit}</option>", p.id, n.name)
        })
        .collect();
    (modes, axes)
}

/// An axis label: the parameter's name and its unit in plain text
/// (Unicode: the plot draws text, the HTML entities of the unit are for
/// the page).
pub fn axis_label(st: &PageState, id: &str) -> String {
    param_by_id(id)
        .map(|p| {
            let n = p.num();
            let u = plain_text(n.unit_in(st));
            if u.is_empty() {
                n.name.to_string()
            } else {
                format!("{} ({u})", n.name)
            }
        })
        .unwrap_or_else(|| id.to_string())
}

/// The stability map on screen for `req`: full rows where computed, the
/// coarse grid elsewhere, the current point and the boundary before the
/// last change.
pub fn map_plot(st: &PageState, choice: &MapChoice, cells: &MapCells, req: &MapRequest) -> StabilityMapPlot {
    let cur = |id: &str| param_by_id(id).map_or(f64::NAN, |p| (p.num().get)(st));
    let (x, y) = (axis_label(st, &req.x.id), axis_label(st, &req.y.id));
    StabilityMapPlot {
        title: format!("{}: stability over {x} and {y}", Mode::PAPER[req.mode].0),
        x_label: x,
        y_label: y,
        xs: req.x.values(),
        ys: req.y.values(),
        cells: cells.cells(req),
        colour_by: choice.colour_by.unwrap_or(ColourBy::MaxRe),
        current: Some((cur(&req.x.id), cur(&req.y.id))),
        current_legend_only: false,
        previous: cells.previous_boundary(req),
        pixel_ratio: 1.0,
    }
}

/// What a map's readout says while no cell is under the pointer.
pub const READOUT_HINT: &str = "Point at the map (or tap it) to read a cell.";

/// One axis of the map cell under the pointer: the parameter's name as
/// the card's axis names it, its unit (plain text, "" for none) and the
/// cell's value, in that unit.
#[derive(Clone, Debug, PartialEq)]
pub struct ReadoutAxis {
    pub name: String,
    pub unit: String,
    pub value: f64,
}

impl ReadoutAxis {
    /// "Zg = 0.45 pu", "kp_pll = 0.62".
    fn text(&self) -> String {
        let v = round_sig(self.value, 4);
        if self.unit.is_empty() {
            format!("{} = {v}", self.name)
        } else {
            format!("{} = {v} {}", self.name, self.unit)
        }
    }
}

/// The readout of the map cell under the pointer (`#map-readout`,
/// `#net-map-readout`): the sentence, the verdict (`stable`, `unstable`,
/// `infeasible`, `pending`) and the data attributes the page puts on the
/// readout for the tests: `data-cell` (`ix,iy`), `data-x`, `data-y` (the
/// cell's values), `data-verdict`, and for a computed cell `data-max-re`
/// (1/s), `data-zeta`, `data-hz` (the rightmost mode's, dq frame),
/// `data-zeta-hz` (the least-damped mode's) and, once it is known,
/// `data-lead` (`device|state`, empty without a leader; absent while the
/// page is still finding it).
#[derive(Clone, Debug, PartialEq)]
pub struct MapReadout {
    pub text: String,
    pub verdict: &'static str,
    pub attrs: Vec<(&'static str, String)>,
}

/// Every data attribute a readout may carry (cleared before a new one).
pub const READOUT_ATTRS: [&str; 9] = [
    "data-cell",
    "data-x",
    "data-y",
    "data-verdict",
    "data-max-re",
    "data-zeta",
    "data-hz",
    "data-zeta-hz",
    "data-lead",
];

impl MapReadout {
    /// The readout with the data attributes of cell `(ix, iy)` at
    /// `(x, y)` showing `info`.
    pub fn with_cell(mut self, (ix, iy): (usize, usize), (x, y): (f64, f64), info: &CellInfo) -> MapReadout {
        self.attrs = vec![
            ("data-cell", format!("{ix},{iy}")),
            ("data-x", format!("{x}")),
            ("data-y", format!("{y}")),
            ("data-verdict", self.verdict.to_string()),
        ];
        if let CellInfo::Value { reading: r, leading, finding_leader, .. } = info {
            self.attrs.extend([
                ("data-max-re", format!("{}", r.max_re)),
                ("data-zeta", format!("{}", r.min_damping)),
                ("data-hz", format!("{}", r.max_re_hz)),
                ("data-zeta-hz", format!("{}", r.min_damping_hz)),
            ]);
            if !finding_leader {
                self.attrs.push(("data-lead", leading.as_ref().map_or(String::new(), |(d, s)| format!("{d}|{s}"))));
            }
        }
        self
    }
}

/// A mode at `hz` (dq frame) in words, with where it shows in the abc
/// frame of an `f0` grid (`|f0 - hz|` and `f0 + hz`): "a 38.5 Hz mode (dq
/// frame; 11.5 / 88.5 Hz in abc)"; a real mode is "a non-oscillatory mode
/// (0 Hz in dq, f0 in abc)".
pub fn mode_words(hz: f64, f0: f64) -> String {
    let f = |v: f64| round_sig(v, 3);
    if !hz.is_finite() {
        return "a mode of unknown frequency".into();
    }
    if hz < 1e-6 {
        return format!("a non-oscillatory mode (0 Hz in the dq frame; {} Hz in abc)", f(f0));
    }
    if !(f0.is_finite() && f0 > 0.0) {
        return format!("a {} Hz mode (dq frame)", f(hz));
    }
    format!("a {} Hz mode (dq frame; {} / {} Hz in abc)", f(hz), f((f0 - hz).abs()), f(f0 + hz))
}

/// Who leads a mode: the device with the largest summed participation as
/// `device_name` names it, and the single state with the largest one,
/// without the prefix when it is that device's ("GFL, top state delta";
/// "GFL, top state line.i_Q" when a line state tops the list; "the
/// network" for the network's own states).
fn leader_words(device: &str, state: &str, device_name: &dyn Fn(&str) -> String) -> String {
    let state = state.strip_prefix(device).and_then(|s| s.strip_prefix('.')).unwrap_or(state);
    let who =
        if device == crate::analysis::modal::NETWORK_OWNER { "the network".to_string() } else { device_name(device) };
    format!("{who}, top state {state}")
}

/// The readout of cell `info` at axes `x`, `y` of a map coloured by
/// `colour_by`, on an `f0` Hz grid: both axis values, the metric, stable
/// or unstable, and the mode that decides it with who leads the rightmost
/// mode (`device_name` names a device of the leader); "infeasible: no
/// operating point" where the cell has none. The leader is of the
/// rightmost mode (as `hvc map` gives it): on a damping map it is said of
/// the least-damped mode only when that is the rightmost one.
pub fn map_readout(
    x: &ReadoutAxis,
    y: &ReadoutAxis,
    info: &CellInfo,
    colour_by: ColourBy,
    f0: f64,
    device_name: &dyn Fn(&str) -> String,
) -> MapReadout {
    let at = format!("{}, {}", x.text(), y.text());
    let (reading, leading, coarse) = match info {
        CellInfo::Pending => {
            return MapReadout { text: format!("{at}: not computed yet."), verdict: "pending", attrs: vec![] }
        }
        CellInfo::Infeasible => {
            return MapReadout {
                text: format!("{at}: infeasible: no operating point."),
                verdict: "infeasible",
                attrs: vec![],
            }
        }
        CellInfo::Value { reading, leading, coarse, .. } => (reading, leading, *coarse),
    };
    let stable = reading.max_re < 0.0;
    let verdict = if stable { "stable" } else { "unstable" };
    let led = leading.as_ref().map(|(d, s)| leader_words(d, s, device_name));
    let led_by = led.as_ref().map_or(String::new(), |l| format!(" led by {l}"));
    let body = match colour_by {
        ColourBy::MaxRe => format!(
            "max Re = {} 1/s, {verdict}; decided by {}{led_by}",
            signed(round_sig(reading.max_re, 3)),
            mode_words(reading.max_re_hz, f0)
        ),
        ColourBy::MinDamping => {
            let least = mode_words(reading.min_damping_hz, f0);
            let same = (reading.min_damping_hz - reading.max_re_hz).abs() <= 1e-9 * reading.max_re_hz.abs().max(1.0);
            let who = match (&led, same) {
                (Some(_), true) => led_by,
                (Some(l), false) => {
                    format!("; the rightmost mode, {}, is led by {l}", mode_words(reading.max_re_hz, f0))
                }
                (None, _) => String::new(),
            };
            format!(
                "min damping \u{3b6} = {}, {verdict} (max Re {} 1/s); least damped: {least}{who}",
                round_sig(reading.min_damping, 3),
                signed(round_sig(reading.max_re, 3))
            )
        }
    };
    let coarse = if coarse { " (coarse grid: this row is not in yet)" } else { "" };
    MapReadout { text: format!("{at}: {body}{coarse}."), verdict, attrs: vec![] }
}

/// The readout of the four-mode map's cell `(ix, iy)` of `req` as `cells`
/// show it (`None` off the grid): the axes named as the card's selects
/// name them, the device as the mode ("GFL").
pub fn design_map_readout(
    st: &PageState,
    choice: &MapChoice,
    cells: &MapCells,
    req: &MapRequest,
    ix: usize,
    iy: usize,
) -> Option<MapReadout> {
    let info = cells.cell_at(req, ix, iy)?;
    let axis = |id: &str, values: Vec<f64>, k: usize| -> Option<ReadoutAxis> {
        let (name, unit) = param_by_id(id).map_or((id.to_string(), String::new()), |p| {
            let n = p.num();
            (n.name.to_string(), plain_text(n.unit_in(st)))
        });
        Some(ReadoutAxis { name, unit, value: *values.get(k)? })
    };
    let (x, y) = (axis(&req.x.id, req.x.values(), ix)?, axis(&req.y.id, req.y.values(), iy)?);
    let mode = Mode::PAPER[req.mode.min(Mode::PAPER.len() - 1)].0;
    let (vx, vy) = (x.value, y.value);
    let r =
        map_readout(&x, &y, &info, choice.colour_by.unwrap_or(ColourBy::MaxRe), st.sc.base.f0, &|_| mode.to_string());
    Some(r.with_cell((ix, iy), (vx, vy), &info))
}
