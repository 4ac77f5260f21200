//! The network view in a URL query string: the whole scenario and the view
//! settings (locus parameter and range, bus of the Bode plot, selected
//! element).
//!
//! The scenario is written as short as it can be read back exactly: a
//! network preset and the numbers and service flags that differ from it
//! (`net=net-feeder&set=devices.gfm.S:900`), else compact JSON (device
//! blocks as `"preset": "paper-demo"` plus what differs) in base64url
//! (`spec=...`), with any number JSON does not read back exactly added as
//! `set=`. Decoding never panics: anything malformed is a [`UrlError`].

use crate::model::error::ModelError;
use crate::model::mode::Mode;
use crate::model::network::presets::{network_preset, NETWORK_PRESETS};
use crate::model::network::spec::DeviceSpec;
use crate::model::network::NetworkSpec;
use crate::model::presets::preset;
use crate::page::input::{read_number, Decimal};
use crate::plot::diagram::DiagramHit;
use serde_json::Value;
use std::fmt;

/// The view settings beside the scenario.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NetUrlView {
    /// The locus parameter path and its range.
    pub locus: Option<(String, f64, f64)>,
    /// The bus of the admittance Bode plot.
    pub bus: Option<String>,
    pub selected: Option<DiagramHit>,
}

/// Everything the URL holds.
#[derive(Clone, Debug, PartialEq)]
pub struct NetUrlState {
    pub spec: NetworkSpec,
    pub view: NetUrlView,
}

/// Why a query string could not be read.
#[derive(Clone, Debug, PartialEq)]
pub enum UrlError {
    /// `key` is not one of this view's.
    UnknownKey(String),
    /// A key appears twice.
    Repeated(String),
    /// A value is malformed (bad escape, base64, number, pair).
    Malformed { key: String, why: String },
    /// Neither `net` nor `spec`, or both.
    NoNetwork,
    /// The scenario was read but the core rejects it.
    Model { key: String, error: ModelError },
    /// A view setting names something the network does not have.
    Dangling { key: String, why: String },
}

impl fmt::Display for UrlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            UrlError::UnknownKey(k) => write!(f, "the link has an unknown key \"{k}\""),
            UrlError::Repeated(k) => write!(f, "the link gives \"{k}\" twice"),
            UrlError::Malformed { key, why } => write!(f, "the link's \"{key}\" is malformed: {why}"),
            UrlError::NoNetwork => write!(f, "the link holds no network (net=PRESET or spec=...)"),
            UrlError::Model { key, error } => write!(f, "the link's \"{key}\": {error}"),
            UrlError::Dangling { key, why } => write!(f, "the link's \"{key}\": {why}"),
        }
    }
}

impl std::error::Error for UrlError {}

const B64: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

/// base64url without padding.
pub fn base64url_encode(data: &[u8]) -> String {
    let mut out = String::with_capacity(data.len().div_ceil(3) * 4);
    for chunk in data.chunks(3) {
        let b = [chunk[0], *chunk.get(1).unwrap_or(&0), *chunk.get(2).unwrap_or(&0)];
        let n = (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32;
        for i in 0..chunk.len() + 1 {
            out.push(B64[(n >> (18 - 6 * i) & 63) as usize] as char);
        }
    }
    out
}

/// Reads base64url (padding `=` tolerated); `None` on any other character
/// or an impossible length.
pub fn base64url_decode(text: &str) -> Option<Vec<u8>> {
    let t = text.trim_end_matches('=');
    if t.len() % 4 == 1 {
        return None;
    }
    let mut out = Vec::with_capacity(t.len() * 3 / 4);
    let val = |c: u8| B64.iter().position(|&x| x == c).map(|p| p as u32);
    for chunk in t.as_bytes().chunks(4) {
        let mut n = 0u32;
        for (i, &c) in chunk.iter().enumerate() {
            n |= val(c)? << (18 - 6 * i);
        }
        for i in 0..chunk.len() - 1 {
            out.push((n >> (16 - 8 * i) & 255) as u8);
        }
    }
    Some(out)
}

/// Percent-encodes everything but `A-Z a-z 0-9 - _ . ~`.
pub fn pct_encode(s: &str) -> String {
    let mut out = String::new();
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || b"-_.~".contains(&b) {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// Reads percent-encoding (`+` is a space); `None` on a bad escape or
/// invalid UTF-8.
pub fn pct_decode(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = vec![];
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'%' => {
                let hex = s.get(i + 1..i + 3)?;
                out.push(u8::from_str_radix(hex, 16).ok()?);
                i += 3;
            }
            b'+' => {
                out.push(b' ');
                i += 1;
            }
            c => {
                out.push(c);
                i += 1;
            }
        }
    }
    String::from_utf8(out).ok()
}

fn hit_code(h: &DiagramHit) -> String {
    match h {
        DiagramHit::Device(n) => format!("d:{}", pct_encode(n)),
        DiagramHit::Line(n) => format!("l:{}", pct_encode(n)),
        DiagramHit::Bus(n) => format!("b:{}", pct_encode(n)),
        DiagramHit::Grid => "grid".into(),
    }
}

/// Numbers set (path, value) and service flags set (`devices.NAME` or
/// `lines.NAME`, on).
type Overrides = (Vec<(String, f64)>, Vec<(String, bool)>);

/// Numbers and service flags of `spec` that differ from `base`, or `None`
/// when these do not rebuild `spec` exactly.
fn overrides(base: &NetworkSpec, spec: &NetworkSpec) -> Option<Overrides> {
    let mut sets = vec![];
    for p in spec.param_paths() {
        let v = spec.param_value(&p)?;
        if base.param_value(&p).map(f64::to_bits) != Some(v.to_bits()) {
            sets.push((p, v));
        }
    }
    let mut svc = vec![];
    for d in &spec.devices {
        if base.device(&d.name).map(|x| x.in_service) != Some(d.in_service) {
            svc.push((format!("devices.{}", d.name), d.in_service));
        }
    }
    for l in &spec.lines {
        if base.line(&l.name).map(|x| x.in_service) != Some(l.in_service) {
            svc.push((format!("lines.{}", l.name), l.in_service));
        }
    }
    (apply(base.clone(), &sets, &svc).ok()? == *spec).then_some((sets, svc))
}

/// `base` with the numbers set (unchecked until the end) and flags set.
fn apply(mut spec: NetworkSpec, sets: &[(String, f64)], svc: &[(String, bool)]) -> Result<NetworkSpec, UrlError> {
    for (p, v) in sets {
        *spec.param_mut(p).map_err(|e| UrlError::Model { key: "set".into(), error: e })? = *v;
    }
    for (p, on) in svc {
        let bad = || UrlError::Dangling { key: "svc".into(), why: format!("no device or line \"{p}\"") };
        match p.split_once('.') {
            Some(("devices", n)) => spec.devices.iter_mut().find(|d| d.name == n).ok_or_else(bad)?.in_service = *on,
            Some(("lines", n)) => spec.lines.iter_mut().find(|l| l.name == n).ok_or_else(bad)?.in_service = *on,
            _ => return Err(bad()),
        }
    }
    Ok(spec)
}

/// `a` minus what equals `b` (objects key by key).
fn diff(a: &Value, b: &Value) -> Option<Value> {
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            let m: serde_json::Map<String, Value> = x
                .iter()
                .filter_map(|(k, v)| match y.get(k) {
                    Some(w) => diff(v, w).map(|d| (k.clone(), d)),
                    None => Some((k.clone(), v.clone())),
                })
                .collect();
            (!m.is_empty()).then_some(Value::Object(m))
        }
        _ => (a != b).then(|| a.clone()),
    }
}

/// The scenario as JSON with device blocks relative to a preset.
fn compact_json(spec: &NetworkSpec) -> String {
    let mut v = serde_json::to_value(spec).unwrap_or(Value::Null);
    if let Some(devs) = v.get_mut("devices").and_then(Value::as_array_mut) {
        for (dv, d) in devs.iter_mut().zip(&spec.devices) {
            // The reader expands presets as the GFL variant (spec.rs).
            let Ok(sc) = preset("paper-demo", Mode::GFL) else { continue };
            let base = DeviceSpec { filter: sc.filter, ctrl: sc.ctrl, delay: sc.delay, ..d.clone() };
            let bv = serde_json::to_value(&base).unwrap_or(Value::Null);
            let mut out = serde_json::Map::new();
            out.insert("preset".into(), Value::String("paper-demo".into()));
            if let (Value::Object(x), Value::Object(_)) = (&*dv, &bv) {
                for (k, val) in x {
                    match (k.as_str(), bv.get(k)) {
                        ("filter" | "ctrl" | "delay", Some(w)) => {
                            if let Some(d) = diff(val, w) {
                                out.insert(k.clone(), d);
                            }
                        }
                        _ => {
                            out.insert(k.clone(), val.clone());
                        }
                    }
                }
            }
            *dv = Value::Object(out);
        }
    }
    v.to_string()
}

fn fmt_sets(sets: &[(String, f64)]) -> String {
    sets.iter().map(|(p, v)| format!("{}:{v:e}", pct_encode(p))).collect::<Vec<_>>().join(",")
}

/// The query string (without `?`) of a network view.
pub fn encode(state: &NetUrlState) -> String {
    let spec = &state.spec;
    let mut parts: Vec<String> = vec![];
    let from_preset = NETWORK_PRESETS.iter().find_map(|p| {
        let base = network_preset(p.name).ok()?;
        overrides(&base, spec).map(|o| (p.name, o))
    });
    match from_preset {
        Some((name, (sets, svc))) => {
            parts.push(format!("net={name}"));
            if !sets.is_empty() {
                parts.push(format!("set={}", fmt_sets(&sets)));
            }
            if !svc.is_empty() {
                let s: Vec<String> = svc.iter().map(|(p, on)| format!("{}:{}", pct_encode(p), *on as u8)).collect();
                parts.push(format!("svc={}", s.join(",")));
            }
        }
        None => {
            let mut json = compact_json(spec);
            let mut read = NetworkSpec::from_json(&json).ok();
            if read.as_ref() != Some(spec) {
                json = serde_json::to_string(spec).unwrap_or_default();
                read = NetworkSpec::from_json(&json).ok();
            }
            parts.push(format!("spec={}", base64url_encode(json.as_bytes())));
            // Numbers JSON did not read back to the bit.
            if let Some(r) = read.filter(|r| r != spec) {
                let fix: Vec<(String, f64)> = spec
                    .param_paths()
                    .into_iter()
                    .filter_map(|p| {
                        let v = spec.param_value(&p)?;
                        (r.param_value(&p).map(f64::to_bits) != Some(v.to_bits())).then_some((p, v))
                    })
                    .collect();
                if !fix.is_empty() {
                    parts.push(format!("set={}", fmt_sets(&fix)));
                }
            }
        }
    }
    let v = &state.view;
    if let Some((p, from, to)) = &v.locus {
        parts.push(format!("locus={}&from={from:e}&to={to:e}", pct_encode(p)));
    }
    if let Some(b) = &v.bus {
        parts.push(format!("bus={}", pct_encode(b)));
    }
    if let Some(h) = &v.selected {
        parts.push(format!("sel={}", hit_code(h)));
    }
    parts.join("&")
}

fn malformed(key: &str, why: impl Into<String>) -> UrlError {
    UrlError::Malformed { key: key.into(), why: why.into() }
}

/// A URL number: dot-decimal only (`,` separates the URL's values).
fn number(key: &str, s: &str) -> Result<f64, UrlError> {
    read_number(s, Decimal::Point).map_err(|_| malformed(key, format!("\"{s}\" is not a number")))
}

/// `a:x,b:y` with percent-encoded names.
fn pairs(key: &str, s: &str) -> Result<Vec<(String, String)>, UrlError> {
    if s.is_empty() {
        return Ok(vec![]);
    }
    s.split(',')
        .map(|item| {
            let (a, b) = item.split_once(':').ok_or_else(|| malformed(key, format!("\"{item}\" is not NAME:VALUE")))?;
            let a = pct_decode(a).ok_or_else(|| malformed(key, "bad %-escape"))?;
            Ok((a, b.to_string()))
        })
        .collect()
}

/// Keys of the page that share the URL and are skipped here: the view, and
/// the network view's run and display settings (read by the page).
pub const SHARED_KEYS: [&str; 6] = ["view", "step", "signal", "entry", "map", "metric"];

/// Reads a query string (with or without `?`). Every key must be one of
/// this view's (or [`SHARED_KEYS`]), at most once; the scenario is
/// validated as a file is, and the view settings must name what it has.
pub fn decode(query: &str) -> Result<NetUrlState, UrlError> {
    let q = query.strip_prefix('?').unwrap_or(query);
    let mut kv: Vec<(String, String)> = vec![];
    for item in q.split('&').filter(|s| !s.is_empty()) {
        let (k, v) = item.split_once('=').unwrap_or((item, ""));
        let k = pct_decode(k).ok_or_else(|| malformed("?", "bad %-escape in a key"))?;
        if !["net", "spec", "set", "svc", "locus", "from", "to", "bus", "sel"].contains(&k.as_str()) {
            if SHARED_KEYS.contains(&k.as_str()) {
                continue;
            }
            return Err(UrlError::UnknownKey(k));
        }
        if kv.iter().any(|(x, _)| *x == k) {
            return Err(UrlError::Repeated(k));
        }
        kv.push((k, v.to_string()));
    }
    let get = |k: &str| kv.iter().find(|(x, _)| x == k).map(|(_, v)| v.as_str());
    let base = match (get("net"), get("spec")) {
        (Some(n), None) => {
            let n = pct_decode(n).ok_or_else(|| malformed("net", "bad %-escape"))?;
            network_preset(&n).map_err(|error| UrlError::Model { key: "net".into(), error })?
        }
        (None, Some(s)) => {
            let bytes = base64url_decode(s).ok_or_else(|| malformed("spec", "not base64url"))?;
            let text = String::from_utf8(bytes).map_err(|_| malformed("spec", "not UTF-8 text"))?;
            if !NetworkSpec::is_network_json(&text) {
                return Err(malformed("spec", "not a network file (no \"devices\")"));
            }
            NetworkSpec::from_json(&text).map_err(|error| UrlError::Model { key: "spec".into(), error })?
        }
        _ => return Err(UrlError::NoNetwork),
    };
    let sets: Vec<(String, f64)> = pairs("set", get("set").unwrap_or(""))?
        .into_iter()
        .map(|(p, v)| Ok((p, number("set", &v)?)))
        .collect::<Result<_, UrlError>>()?;
    let svc: Vec<(String, bool)> = pairs("svc", get("svc").unwrap_or(""))?
        .into_iter()
        .map(|(p, v)| match v.as_str() {
            "0" => Ok((p, false)),
            "1" => Ok((p, true)),
            _ => Err(malformed("svc", format!("\"{v}\" is not 0 or 1"))),
        })
        .collect::<Result<_, UrlError>>()?;
    let spec = apply(base, &sets, &svc)?;
    spec.validate().map_err(|error| UrlError::Model { key: "set".into(), error })?;

    let mut view = NetUrlView::default();
    match (get("locus"), get("from"), get("to")) {
        (None, None, None) => {}
        (Some(p), Some(a), Some(b)) => {
            let p = pct_decode(p).ok_or_else(|| malformed("locus", "bad %-escape"))?;
            if spec.get_param(&p).is_err() || !spec.param_paths().contains(&p) {
                return Err(UrlError::Dangling { key: "locus".into(), why: format!("no parameter \"{p}\"") });
            }
            view.locus = Some((p, number("from", a)?, number("to", b)?));
        }
        _ => return Err(malformed("locus", "locus, from and to go together")),
    }
    if let Some(b) = get("bus") {
        let b = pct_decode(b).ok_or_else(|| malformed("bus", "bad %-escape"))?;
        let known =
            b == spec.grid.bus || spec.devices.iter().any(|d| d.bus == b) || spec.buses.iter().any(|x| x.name == b);
        if !known {
            return Err(UrlError::Dangling { key: "bus".into(), why: format!("no bus \"{b}\"") });
        }
        view.bus = Some(b);
    }
    if let Some(s) = get("sel") {
        let name = |n: &str| pct_decode(n).ok_or_else(|| malformed("sel", "bad %-escape"));
        let hit = match s.split_once(':') {
            _ if s == "grid" => DiagramHit::Grid,
            Some(("d", n)) => DiagramHit::Device(name(n)?),
            Some(("l", n)) => DiagramHit::Line(name(n)?),
            Some(("b", n)) => DiagramHit::Bus(name(n)?),
            _ => return Err(malformed("sel", format!("\"{s}\" is not d:NAME, l:NAME, b:NAME or grid"))),
        };
        let exists = match &hit {
            DiagramHit::Device(n) => spec.device(n).is_some(),
            DiagramHit::Line(n) => spec.line(n).is_some(),
            DiagramHit::Bus(n) => spec.devices.iter().any(|d| &d.bus == n) || spec.buses.iter().any(|x| &x.name == n),
            DiagramHit::Grid => true,
        };
        if !exists {
            return Err(UrlError::Dangling { key: "sel".into(), why: format!("nothing called {s}") });
        }
        view.selected = Some(hit);
    }
    Ok(NetUrlState { spec, view })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64url_round_trips_and_rejects_garbage() {
        for n in 0..40 {
            let data: Vec<u8> = (0..n).map(|i| (i * 37 + 11) as u8).collect();
            let e = base64url_encode(&data);
            assert!(e.bytes().all(|c| c.is_ascii_alphanumeric() || c == b'-' || c == b'_'));
            assert_eq!(base64url_decode(&e).unwrap(), data);
        }
        assert_eq!(base64url_encode(b"hvc"), "aHZj");
        assert_eq!(base64url_encode(b"hv"), "aHY");
        assert!(base64url_decode("a").is_none() && base64url_decode("ab+c").is_none());
    }

    #[test]
    fn a_preset_with_changes_is_a_short_link() {
        let mut spec = network_preset("net-ring").unwrap();
        spec.set_param("devices.gfm.S", 900.0).unwrap();
        spec.devices.iter_mut().find(|d| d.name == "hdroop").unwrap().in_service = true;
        let state = NetUrlState {
            spec,
            view: NetUrlView {
                locus: Some(("lines.Lfeed.Zg".into(), 0.05, 0.65)),
                bus: Some("D2".into()),
                selected: Some(DiagramHit::Line("L12".into())),
            },
        };
        let q = encode(&state);
        assert!(q.starts_with("net=net-ring&set=devices.gfm.S:9e2&svc=devices.hdroop:1"), "{q}");
        assert!(q.len() < 200, "{q}");
        assert_eq!(decode(&format!("?view=network&{q}")).unwrap(), state);
    }

    #[test]
    fn a_network_built_by_hand_is_compact_json() {
        let mut spec = network_preset("net-feeder").unwrap();
        spec.lines.pop();
        spec.devices.pop();
        spec.devices[0].ctrl.kpi = 10.5;
        let state = NetUrlState { spec, view: NetUrlView::default() };
        let q = encode(&state);
        assert!(q.starts_with("spec=") && q.len() < 1200, "{} chars: {q}", q.len());
        assert_eq!(decode(&q).unwrap(), state);
    }

    #[test]
    fn garbage_is_a_typed_error() {
        let bad = [
            "",
            "net=nope",
            "net=net-feeder&net=net-ring",
            "net=net-feeder&spec=e30",
            "spec=%%%",
            "spec=e30",
            "spec=!!",
            "net=net-feeder&set=devices.gfm.S",
            "net=net-feeder&set=devices.gfm.S:abc",
            "net=net-feeder&set=devices.gfm.S:-5",
            "net=net-feeder&set=devices.ghost.S:5",
            "net=net-feeder&svc=devices.gfm:2",
            "net=net-feeder&svc=lines.nope:1",
            "net=net-feeder&locus=lines.L1.Zg",
            "net=net-feeder&locus=lines.L9.Zg&from=1&to=2",
            "net=net-feeder&bus=Z9",
            "net=net-feeder&sel=x:gfm",
            "net=net-feeder&sel=d:ghost",
            "net=net-feeder&zzz=1",
            "net=net-feeder&set=%E2%82",
            "net=net-feeder&svc=lines.Lfeed:0",
        ];
        for q in bad {
            assert!(decode(q).is_err(), "{q}");
        }
    }
}
