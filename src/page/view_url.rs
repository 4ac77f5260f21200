//! The four-mode view's settings that are not the model, in its URL: the
//! stability map's mode, axes and ranges (`map=`), its metric (`metric=`)
//! and the pole the user clicked (`pole=`); and the sentence the "link to
//! this view" button says when it copies. [`super::url`] holds the model's
//! part of the URL; reading never panics.

use super::design::{AxisReq, MapRequest, COARSE_N, ROWS_PER_SLICE};
use super::design_view::MapChoice;
use super::html::fmt_num;
use super::selection::Selection;
use crate::plot::stability_map::ColourBy;
use num_complex::Complex64;

/// The view settings a URL holds.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ViewSettings {
    /// The map's request (mode and both axes with their ranges and points).
    pub map: Option<MapRequest>,
    /// The map's colouring, when not the default (max Re).
    pub colour_by: Option<ColourBy>,
    /// The pole the user clicked.
    pub pole: Option<Selection>,
}

impl ViewSettings {
    /// The settings on screen: the map's request when the user chose it,
    /// the metric when chosen, the pole when clicked.
    pub fn of(choice: &MapChoice, pole: Option<Selection>) -> ViewSettings {
        let chosen = choice.custom_x || choice.custom_y;
        ViewSettings {
            map: choice.req.clone().filter(|_| chosen),
            colour_by: choice.colour_by.filter(|c| *c != ColourBy::MaxRe),
            pole: pole.filter(|p| p.picked),
        }
    }

    /// The URL parameters (`&`-joined, empty when there is nothing to hold).
    pub fn to_query(&self) -> String {
        let mut parts = Vec::new();
        if let Some(r) = &self.map {
            let ax = |a: &AxisReq| format!("{}:{}:{}:{}", a.id, fmt_num(a.from), fmt_num(a.to), a.n);
            parts.push(format!("map={}:{}:{}", r.mode, ax(&r.x), ax(&r.y)));
        }
        if self.colour_by == Some(ColourBy::MinDamping) {
            parts.push("metric=zeta".into());
        }
        if let Some(p) = &self.pole {
            parts.push(format!("pole={}:{}:{}", p.mode, fmt_num(p.pole.re), fmt_num(p.pole.im)));
        }
        parts.join("&")
    }

    /// Reads the view's keys of `query` (other keys are the model's);
    /// a sentence for each value it cannot use.
    pub fn from_query(query: &str) -> (ViewSettings, Vec<String>) {
        let mut out = ViewSettings::default();
        let mut errors = Vec::new();
        for (k, v) in super::url::query_pairs(query) {
            match k.as_str() {
                "map" => match parse_map(&v) {
                    Some(r) if r.check().is_ok() => out.map = Some(r),
                    _ => errors.push(format!(
                        "URL parameter map: \u{201c}{v}\u{201d} is not MODE:X:FROM:TO:N:Y:FROM:TO:N with a valid range; \
                         the default map is shown."
                    )),
                },
                "metric" => match v.as_str() {
                    "zeta" => out.colour_by = Some(ColourBy::MinDamping),
                    "re" => out.colour_by = Some(ColourBy::MaxRe),
                    _ => errors.push(format!("URL parameter metric: \u{201c}{v}\u{201d} is not re or zeta; kept re.")),
                },
                "pole" => match parse_pole(&v) {
                    Some(p) => out.pole = Some(p),
                    None => errors.push(format!(
                        "URL parameter pole: \u{201c}{v}\u{201d} is not MODE:RE:IM (mode 0-3, 1/s); no pole is held."
                    )),
                },
                _ => {}
            }
        }
        (out, errors)
    }

    /// `choice` with the URL's map and metric put in (the axes then stay as
    /// the link had them).
    pub fn apply_to(&self, choice: &mut MapChoice) {
        if let Some(r) = &self.map {
            choice.req = Some(r.clone());
            choice.custom_x = true;
            choice.custom_y = true;
        }
        if self.colour_by.is_some() {
            choice.colour_by = self.colour_by;
        }
    }
}

fn parse_map(v: &str) -> Option<MapRequest> {
    let f: Vec<&str> = v.split(':').collect();
    if f.len() != 9 {
        return None;
    }
    let mode: usize = f[0].parse().ok().filter(|m| *m < 4)?;
    let axis = |s: &[&str]| -> Option<AxisReq> {
        let n: usize = s[3].parse().ok().filter(|n| (2..=400).contains(n))?;
        Some(AxisReq { id: s[0].to_string(), from: s[1].parse().ok()?, to: s[2].parse().ok()?, n })
    };
    let (x, y) = (axis(&f[1..5])?, axis(&f[5..9])?);
    Some(MapRequest { mode, x, y, coarse: COARSE_N, rows_per_slice: ROWS_PER_SLICE })
}

fn parse_pole(v: &str) -> Option<Selection> {
    let f: Vec<&str> = v.split(':').collect();
    let [m, re, im] = f.as_slice() else { return None };
    let mode: usize = m.parse().ok().filter(|m| *m < 4)?;
    let (re, im): (f64, f64) = (re.parse().ok()?, im.parse().ok()?);
    (re.is_finite() && im.is_finite()).then_some(Selection { mode, pole: Complex64::new(re, im), picked: true })
}

/// What the "link to this view" button says after it acted: on a page
/// opened from a file (`protocol` `file:`) that the link opens the view
/// only where the file is hosted (docs/publishing.md, "Publishing the
/// page"); `copied`: whether the clipboard took it.
pub fn share_message(protocol: &str, copied: bool) -> String {
    let done =
        if copied { "Link copied." } else { "The browser did not let the page copy: the address bar holds the link." };
    if protocol == "file:" {
        format!(
            "{done} This page is a local file: the link opens this view where the file is hosted (see Publishing \
             in docs/publishing.md), not on another computer."
        )
    } else {
        format!("{done} It opens this view with every setting.")
    }
}
