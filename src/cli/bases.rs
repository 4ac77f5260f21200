//! A network's operating point as the CLI writes it, every number with its
//! base: each device's terminal reading is pu of its own rating `S` (and
//! says so, with `S` in VA and, when its design was given at another
//! rating `S_ref`, that it was scaled from it: MODEL.md section 12); buses,
//! lines and SimplusGT machines are pu of the system base. Each line gives
//! the power into it at both ends and what it consumes (its series `R i^2`
//! and `X i^2`: [`NetworkOperatingPoint`] computes them, through a line's
//! off-nominal ratio `T`, which is written when it is not 1). `hvc eig`
//! and `hvc sim` (before and after the step) write their operating points
//! through this one file.

use crate::model::network::init::NetworkOperatingPoint;
use crate::model::network::NetworkSpec;
use serde_json::{json, Value};

/// `op` of `spec` as JSON with its bases named, line flows at both ends
/// and device scalings stated.
pub fn network_op_json(spec: &NetworkSpec, op: &NetworkOperatingPoint) -> Value {
    with_bases(spec, json!(op))
}

/// A serialised [`NetworkOperatingPoint`] of `spec` (as `hvc sim` holds
/// it inside its report), with its bases named and device scalings stated
/// as [`network_op_json`] writes them.
pub fn with_bases(spec: &NetworkSpec, mut out: Value) -> Value {
    let sbase = spec.base.sbase;
    out["bases"] = json!({
        "system_S_VA": sbase,
        "devices": "pu of each device's own rating S (its S_VA)",
        "buses": "pu of the system base (v) and rad against the reference (angle)",
        "lines": "pu of the system base",
        "machines": "pu of the system base",
    });
    if let Some(Value::Array(devs)) = out.get_mut("devices") {
        for d in devs.iter_mut() {
            let Some(dev) = d["name"].as_str().and_then(|n| spec.device(n)) else { continue };
            let (s, s_ref) = (spec.rating(dev), spec.rating_ref(dev));
            d["base"] = json!("device");
            d["S_VA"] = json!(s);
            if s != s_ref {
                d["S_ref_VA"] = json!(s_ref);
                d["scaled"] = json!(format!(
                    "design given at S_ref = {s_ref} VA, scaled to its rating S = {s} VA (N = S_ref/S = {}: Lf, Rf and SI kpi, mp, nq, rv times N, Cf and SI kpv over N; MODEL.md section 12)",
                    crate::page::catalogue::round_sig(s_ref / s, 6)
                ));
            }
        }
    }
    if let Some(Value::Array(ms)) = out.get_mut("machines") {
        for m in ms.iter_mut() {
            m["base"] = json!("system");
        }
    }
    if let Some(Value::Array(lines)) = out.get_mut("lines") {
        for l in lines.iter_mut() {
            l["base"] = json!("system");
            let ratio = l["name"].as_str().and_then(|n| spec.line(n)).map(|l| l.ratio());
            if let Some(t) = ratio.filter(|t| *t != 1.0) {
                l["T"] = json!(t);
            }
        }
    }
    out
}
