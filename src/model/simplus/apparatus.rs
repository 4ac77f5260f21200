//! SimplusGT's apparatus as device blocks of the network file (MODEL.md
//! section 13): Type 0 -> kind `SG`, 10 -> `SGT_GFL`, 11 -> `SGT_GFL_NO_DC`,
//! 20 -> `SGT_GFM`, each
//! with every parameter under the file format's name, a `Para` value that is
//! missing or `"NaN"` taking SimplusGT's default (its
//! `RearrangeListApparatus` table, which is also MODEL.md section 13's
//! default case). Type 90 (the infinite bus) has no parameters. Type 11's
//! `V_dc`, `C_dc` and `f_v_dc` are read and dropped: without a DC link
//! SimplusGT's model uses none of them.

use super::error::SimplusProblem as S;
use super::value::{number_opt, refuse};
use crate::model::error::ModelError;
use serde_json::{Map, Value};

/// One apparatus kind: its SimplusGT type, the network file's kind and the
/// prefix of its device name, and its parameters as (SimplusGT key, file
/// key, SimplusGT's default), pu on the system base, Hz for bandwidths.
pub struct Kind {
    /// SimplusGT's `Type`.
    pub ty: u32,
    /// The network file's `kind`.
    pub kind: &'static str,
    /// The device name's prefix (`SG` -> `SG2` at bus 2).
    pub prefix: &'static str,
    /// (SimplusGT `Para` key, network file key, SimplusGT's default).
    pub params: &'static [(&'static str, &'static str, f64)],
    /// `Para` keys SimplusGT's model of this type does not use: accepted
    /// (a finite number or `"NaN"`) and not written.
    pub unused: &'static [&'static str],
}

/// The synchronous generator (Type 0).
pub const SG: Kind = Kind {
    ty: 0,
    kind: "SG",
    prefix: "SG",
    params: &[("J", "J", 3.5), ("D", "D", 1.0), ("wL", "wL", 0.05), ("R", "R", 0.01)],
    unused: &[],
};

/// The grid-following inverter with a dc link (Type 10).
pub const GFL: Kind = Kind {
    ty: 10,
    kind: "SGT_GFL",
    prefix: "GFL",
    params: &[
        ("V_dc", "Vdc", 2.5),
        ("C_dc", "Cdc", 1.25),
        ("f_v_dc", "fvdc", 5.0),
        ("wLf", "wLf", 0.03),
        ("R", "R", 0.01),
        ("f_pll", "fpll", 5.0),
        ("f_tau_pll", "ftau_pll", 300.0),
        ("f_i_dq", "fidq", 600.0),
    ],
    unused: &[],
};

/// The grid-following inverter without a dc link (Type 11): its d-current
/// reference is constant, so the dc link's parameters are unused.
pub const GFL_NO_DC: Kind = Kind {
    ty: 11,
    kind: "SGT_GFL_NO_DC",
    prefix: "GFL",
    params: &[
        ("wLf", "wLf", 0.03),
        ("R", "R", 0.01),
        ("f_pll", "fpll", 5.0),
        ("f_tau_pll", "ftau_pll", 300.0),
        ("f_i_dq", "fidq", 600.0),
    ],
    unused: &["V_dc", "C_dc", "f_v_dc"],
};

/// The grid-forming droop inverter with an LCL filter (Type 20).
pub const GFM: Kind = Kind {
    ty: 20,
    kind: "SGT_GFM",
    prefix: "GFM",
    params: &[
        ("wLf", "wLf", 0.05),
        ("Rf", "Rf", 0.01),
        ("wCf", "wCf", 0.02),
        ("wLc", "wLc", 0.01),
        ("Rc", "Rc", 0.002),
        ("Xov", "Xov", 0.01),
        ("Dw", "Dw", 0.05),
        ("fdroop", "fdroop", 5.0),
        ("fvdq", "fvdq", 300.0),
        ("fidq", "fidq", 600.0),
    ],
    unused: &[],
};

/// What an apparatus entry is.
pub enum Apparatus {
    /// A device of `kind` with its parameters (file key, value).
    Device { kind: &'static Kind, params: Vec<(&'static str, f64)> },
    /// The infinite bus (Type 90).
    InfiniteBus,
}

/// The kind of a SimplusGT type, if this tool models it.
pub fn kind_of(ty: f64) -> Option<&'static Kind> {
    [&SG, &GFL, &GFL_NO_DC, &GFM].into_iter().find(|k| f64::from(k.ty) == ty)
}

/// Reads one apparatus at `bus` of type `ty` with parameters `para` (an
/// object, or `[]`/missing for all defaults). `w_base` is `2 pi Fbase`: a
/// `Para.w0` must equal it.
pub fn read(ty: f64, para: Option<&Value>, bus: u32, w_base: f64, item: &str) -> Result<Apparatus, ModelError> {
    if ty == 90.0 {
        return Ok(Apparatus::InfiniteBus);
    }
    let kind = kind_of(ty).ok_or_else(|| refuse(format!("{item}.Type"), S::ApparatusType { bus, ty }))?;
    let empty = Map::new();
    let para = match para {
        None | Some(Value::Null) => &empty,
        Some(Value::Array(a)) if a.is_empty() => &empty,
        Some(Value::Object(o)) => o,
        Some(_) => return Err(refuse(format!("{item}.Para"), S::Expected { expected: "an object of parameters" })),
    };
    let pitem = format!("{item}.Para");
    for key in para.keys() {
        if key != "w0" && !kind.params.iter().any(|(k, _, _)| k == key) && !kind.unused.contains(&key.as_str()) {
            return Err(refuse(format!("{pitem}.{key}"), S::UnknownParameter { bus, ty: kind.ty, key: key.clone() }));
        }
    }
    let bad = |key: &str| refuse(format!("{pitem}.{key}"), S::BadParameter { bus, key: key.into() });
    if let Some(w0) = number_opt(para, "w0", &pitem).map_err(|_| bad("w0"))? {
        if !w0.is_nan() && (w0 - w_base).abs() > 1e-9 * w_base {
            return Err(refuse(format!("{pitem}.w0"), S::FrequencyMismatch { bus, w0, w_base }));
        }
    }
    for &key in kind.unused {
        match number_opt(para, key, &pitem).map_err(|_| bad(key))? {
            Some(v) if !v.is_finite() && !v.is_nan() => return Err(bad(key)),
            _ => {}
        }
    }
    let mut params = Vec::with_capacity(kind.params.len());
    for &(key, file_key, default) in kind.params {
        let v = match number_opt(para, key, &pitem).map_err(|_| bad(key))? {
            None => default,
            Some(v) if v.is_nan() => default,
            Some(v) if v.is_finite() => v,
            Some(_) => return Err(bad(key)),
        };
        params.push((file_key, v));
    }
    Ok(Apparatus::Device { kind, params })
}
