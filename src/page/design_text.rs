//! What the four-mode view's design aids say and show, as text and plot
//! data the browser layer only puts on screen: the selected pole's ranked
//! parameters (HTML), the robust range's sentence, the map card's axis
//! options and the stability map's plot (titles, axes, cells, markers).

use super::catalogue::{param_by_id, round_sig};
use super::design::{axis_params, robust_sentence, MapRequest};
use super::design_view::{robust_request, MapCells, MapChoice, RankedRow};
use super::html::{esc, plain_text};
use super::state::PageState;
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

/// The ranked list of mode `name`'s selected pole (`#pole-sens`): each
/// parameter with what to do with it (a button to its control when it has
/// one) and its shift, 1/s.
pub fn ranking_html(name: &str, rows: &[RankedRow]) -> String {
    let items: String = rows
        .iter()
        .map(|r| {
            let verb = if r.re_scaled < 0.0 { "raise" } else { "lower" };
            let text = format!("<b>{verb} {}</b>: damps this mode", esc(&r.label));
            let body = match r.control {
                Some(id) => format!(
                    "<button type=\"button\" class=\"sens-go\" data-focus=\"{id}\" title=\"go to the {} control\">{text}</button>",
                    esc(&r.label)
                ),
                None => format!("<span title=\"scenario path\">{text}</span>"),
            };
            format!(
                "<li data-param=\"{p}\" data-control=\"{c}\" data-re=\"{re}\">{body} <span class=\"sens-v\">{v} 1/s</span></li>",
                p = esc(&r.param),
                c = r.control.unwrap_or(""),
                re = r.re_scaled,
                v = signed(round_sig(r.re_scaled, 3)),
            )
        })
        .collect();
    format!(
        "<p class=\"sens-h\"><b>What moves this {name} pole</b> (Re of p&thinsp;d&lambda;/dp: the shift of \
         its real part for a +100&nbsp;% change)</p><ol class=\"sens-list\">{items}</ol>"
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
