//! A network's operating point as the CLI writes it, every number with its
//! base: each device's terminal reading is pu of its own rating `S` (and
//! says so, with `S` in VA and, when its design was given at another
//! rating `S_ref`, that it was scaled from it: MODEL.md section 12); buses,
//! lines and SimplusGT machines are pu of the system base. Each line gives
//! the power into it at both ends and what it consumes (its series `R i^2`
//! and `X i^2`).

use crate::model::network::init::NetworkOperatingPoint;
use crate::model::network::resolve::NetworkParams;
use crate::model::network::NetworkSpec;
use serde_json::{json, Value};

/// `op` of `spec` as JSON with its bases named, line flows at both ends
/// and device scalings stated.
pub fn network_op_json(spec: &NetworkSpec, op: &NetworkOperatingPoint) -> Value {
    let mut out = json!(op);
    let np = NetworkParams::from_spec(spec).ok();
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
    if let (Some(Value::Array(lines)), Some(np)) = (out.get_mut("lines"), np.as_ref()) {
        let b = &np.base;
        for l in lines.iter_mut() {
            let Some(lp) = l["name"].as_str().and_then(|n| np.lines.iter().find(|x| x.name == n)) else { continue };
            let (p_from, q_from, i) = (l["p_from"].as_f64(), l["q_from"].as_f64(), l["i"].as_f64());
            let (Some(p_from), Some(q_from), Some(i)) = (p_from, q_from, i) else { continue };
            // The series branch consumes R i^2 and X i^2 (the ratio's ideal
            // transformer nothing): what goes in at `from` less that comes
            // out at `to`, so the power into the line at `to` is minus it.
            let (r_pu, x_pu) = (lp.line.rg / b.zbase, b.w0 * lp.line.lg / b.zbase);
            let (p_loss, q_loss) = (r_pu * i * i, x_pu * i * i);
            l["base"] = json!("system");
            l["from"] = json!(np.buses[lp.from].name);
            l["to"] = json!(np.buses[lp.to].name);
            l["p_to"] = json!(-(p_from - p_loss));
            l["q_to"] = json!(-(q_from - q_loss));
            l["p_loss"] = json!(p_loss);
            l["q_loss"] = json!(q_loss);
        }
    }
    out
}
