//! The URL form of the four-mode view's state: the preset, then every
//! value that differs from it. Reading never panics: every bad value
//! becomes a sentence naming the URL parameter.

use super::catalogue::{CHOICES, NUMS};
use super::input::{parse_control, Decimal};
use super::state::PageState;
use crate::model::mode::Mode;

/// The URL keys of the view's own settings (the map, its metric, the
/// clicked pole), read by [`super::view_url`]; this codec skips them.
pub const VIEW_KEYS: [&str; 3] = ["map", "metric", "pole"];

impl PageState {
    /// The state as a query string (without `?`): the preset, then every
    /// value that differs from it.
    pub fn to_query(&self) -> String {
        let base = PageState::from_preset(&self.preset).unwrap_or_else(|_| PageState::default_page());
        let mut parts = vec![format!("preset={}", if self.preset == "custom" { "paper-demo" } else { &self.preset })];
        for s in NUMS {
            let (a, b) = ((s.get)(self), (s.get)(&base));
            if s.id != "scr" && a != b {
                parts.push(format!("{}={}", s.id, a));
            }
        }
        for c in CHOICES {
            let (a, b) = ((c.get)(self), (c.get)(&base));
            if a != b {
                parts.push(format!("{}={}", c.id, a));
            }
        }
        if self.shown != base.shown {
            let names: Vec<&str> = self.shown_modes().iter().map(|m| m.1).collect();
            parts.push(format!("modes={}", if names.is_empty() { "none".into() } else { names.join(",") }));
        }
        if self.full_view != base.full_view {
            parts.push(format!("full={}", if self.full_view { 1 } else { 0 }));
        }
        parts.join("&")
    }

    /// Reads a query string (with or without `?`). Returns the state and a
    /// sentence for every parameter that could not be used (those keep the
    /// preset's value). Never panics.
    pub fn from_query(query: &str) -> (PageState, Vec<String>) {
        let pairs = query_pairs(query);
        let mut errors = Vec::new();
        let preset = pairs.iter().find(|(k, _)| k == "preset").map(|(_, v)| v.clone());
        let mut st = match preset.as_deref() {
            None => PageState::default_page(),
            Some(name) => PageState::from_preset(name).unwrap_or_else(|e| {
                errors.push(format!("URL parameter preset: {e}"));
                PageState::default_page()
            }),
        };
        // Choices first (op kind decides whether q or v applies), then numbers.
        for (k, v) in &pairs {
            if let Some(c) = CHOICES.iter().find(|c| c.id == k) {
                if c.options.iter().any(|o| o.0 == v) {
                    (c.set)(&mut st, v);
                } else {
                    let allowed: Vec<&str> = c.options.iter().map(|o| o.0).collect();
                    errors.push(format!(
                        "URL parameter {k}: \u{201c}{v}\u{201d} is not one of {}; kept {}.",
                        allowed.join(", "),
                        (c.get)(&st)
                    ));
                }
            }
        }
        for (k, v) in &pairs {
            // The view's own keys (map, metric, pole): see VIEW_KEYS.
            if k == "preset" || CHOICES.iter().any(|c| c.id == k) || VIEW_KEYS.contains(&k.as_str()) {
                continue;
            }
            if let Some(s) = NUMS.iter().find(|s| s.id == k) {
                match parse_control(v, s, Decimal::Point) {
                    Ok(x) => (s.set)(&mut st, x),
                    Err(msg) => errors.push(format!("URL parameter {k}: {msg}")),
                }
            } else if k == "modes" {
                let mut shown = [false; 4];
                let mut ok = true;
                for name in v.split(',').filter(|n| !n.is_empty() && *n != "none") {
                    match Mode::from_name(name).and_then(|m| m.paper_index()) {
                        Some(i) => shown[i] = true,
                        None => {
                            ok = false;
                            errors.push(format!(
                                "URL parameter modes: \u{201c}{name}\u{201d} is not a mode ({}).",
                                Mode::paper_names()
                            ));
                        }
                    }
                }
                if ok {
                    st.shown = shown;
                }
            } else if k == "full" {
                st.full_view = v == "1" || v == "true";
            } else {
                errors.push(format!("URL parameter \u{201c}{k}\u{201d} is not known to this page; it was ignored."));
            }
        }
        if let Err(e) = st.scenario(Mode::GFL).validate() {
            errors.push(format!("The URL's values do not form a valid scenario ({e}); the preset was restored."));
            st = PageState::default_page();
        }
        (st, errors)
    }
}

/// The `key=value` pairs of a query string (with or without `?`), both
/// sides percent-decoded, in order; empty items are skipped and a key
/// without `=` has the value "". Every reader of the page's URL splits it
/// here.
pub fn query_pairs(query: &str) -> Vec<(String, String)> {
    let q = query.strip_prefix('?').unwrap_or(query);
    q.split('&')
        .filter(|kv| !kv.is_empty())
        .map(|kv| {
            let (k, v) = kv.split_once('=').unwrap_or((kv, ""));
            (decode(k), decode(v))
        })
        .collect()
}

/// Percent-decoding of a query component (`+` is a space). Invalid escapes
/// are kept as they are.
pub fn decode(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'+' => out.push(b' '),
            b'%' if i + 2 < b.len() => {
                let hex = std::str::from_utf8(&b[i + 1..i + 3]).ok().and_then(|h| u8::from_str_radix(h, 16).ok());
                match hex {
                    Some(v) => {
                        out.push(v);
                        i += 2;
                    }
                    None => out.push(b'%'),
                }
            }
            c => out.push(c),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}
