//! The text summary of `hvc sim` (see [`super::text`]), read off its JSON
//! answer: the step and whether the run settled or diverged, the fitted
//! oscillation of each device's P (dq-frame Hz), the linear prediction
//! after the step, the operating points before and after it with each
//! number's base (a network's lines at both ends with their loss), and the
//! warnings.

use serde_json::Value;

/// A number, or `?` where the answer has none.
fn n(v: &Value, digits: usize) -> String {
    v.as_f64().map_or_else(|| "?".into(), |x| format!("{x:.digits$}"))
}

/// The step in words.
fn step(d: &Value) -> String {
    let kind = d["kind"].as_str().unwrap_or("?");
    match kind {
        "None" => "no step".into(),
        "Param" => format!("{} -> {}", d["path"].as_str().unwrap_or("?"), d["to"]),
        "GridStep" => format!("Zg -> {} pu", d["zg_to"]),
        "Trip" => format!("trip of line {}", d["line"].as_str().unwrap_or("?")),
        _ => {
            let value = d.as_object().and_then(|o| o.iter().find(|(k, _)| *k != "kind").map(|(_, v)| v.clone()));
            format!("{kind} {}", value.unwrap_or(Value::Null))
        }
    }
}

/// One fitted oscillation (`dominant` of a reading), or why there is none.
fn oscillation(dom: &Value, fit: &str, unit: &str) -> String {
    if dom.is_null() {
        return if fit.starts_with("fitted") { "no oscillatory mode found".into() } else { fit.to_string() };
    }
    format!(
        "f = {} Hz (dq frame), sigma = {} 1/s ({}), zeta = {}, amplitude {} {unit}",
        n(&dom["freq_hz"], 2),
        n(&dom["sigma"], 3),
        if dom["grows"] == Value::Bool(true) { "grows" } else { "decays" },
        n(&dom["damping"], 4),
        dom["amplitude_pu"].as_f64().or(dom["amplitude"].as_f64()).map_or("?".into(), |a| format!("{a:.3e}"))
    )
}

/// The linear prediction at the equilibrium after the step.
fn linear(stable: &Value, rightmost: &Value, osc: &Value, f: &Value) -> String {
    if rightmost.is_null() {
        return "linear prediction after the step: none (no equilibrium after it)".into();
    }
    let verdict = if *stable == Value::Bool(true) { "stable" } else { "UNSTABLE" };
    let mut s = format!(
        "linear prediction after the step: {verdict}, rightmost eigenvalue {} {:+.3}j 1/s",
        n(&rightmost[0], 3),
        rightmost[1].as_f64().unwrap_or(f64::NAN)
    );
    if !osc.is_null() {
        s.push_str(&format!("; rightmost oscillatory {} 1/s at f = {} Hz (dq frame)", n(&osc[0], 3), n(f, 2)));
    }
    s
}

/// A single device's operating point (pu of its rating, the system base).
fn single_op(label: &str, op: &Value) -> String {
    format!(
        "{label}: P = {} pu, Q = {} pu, |V_pcc| = {} pu, delta = {} rad (pu of the device's rating = the system base)",
        n(&op["p"], 4),
        n(&op["q"], 4),
        n(&op["v_pcc"], 4),
        n(&op["delta"], 4)
    )
}

/// A network's operating point: devices on their own rating, buses and
/// lines on the system base, each line at both ends with its loss.
fn network_op(label: &str, op: &Value) -> String {
    let s_sys = n(&op["bases"]["system_S_VA"], 0);
    let mut s = format!("{label} (buses and lines pu of the system base {s_sys} VA; devices pu of their own rating):");
    for d in op["devices"].as_array().into_iter().flatten() {
        s.push_str(&format!(
            "\n  device {} at {}: P = {}, Q = {}, |V| = {} pu of its S = {} VA",
            d["name"].as_str().unwrap_or("?"),
            d["bus"].as_str().unwrap_or("?"),
            n(&d["p"], 4),
            n(&d["q"], 4),
            n(&d["v_pcc"], 4),
            n(&d["S_VA"], 0)
        ));
        if let Some(sr) = d["S_ref_VA"].as_f64() {
            s.push_str(&format!(" (design scaled from S_ref = {sr} VA)"));
        }
    }
    for m in op["machines"].as_array().into_iter().flatten() {
        s.push_str(&format!(
            "\n  machine {} at {}: P = {}, Q = {}, |V| = {} pu of the system base",
            m["name"].as_str().unwrap_or("?"),
            m["bus"].as_str().unwrap_or("?"),
            n(&m["p"], 4),
            n(&m["q"], 4),
            n(&m["v"], 4)
        ));
    }
    for b in op["buses"].as_array().into_iter().flatten() {
        s.push_str(&format!(
            "\n  bus {}: |V| = {} pu, angle = {} rad",
            b["name"].as_str().unwrap_or("?"),
            n(&b["v"], 4),
            n(&b["angle"], 4)
        ));
    }
    for l in op["lines"].as_array().into_iter().flatten() {
        let ratio = l["T"].as_f64().map(|t| format!(" (ratio T = {t})")).unwrap_or_default();
        s.push_str(&format!(
            "\n  line {} {} -> {}{ratio}: into it P = {} at {}, {} at {}; Q = {}, {}; loss P = {}, Q = {}",
            l["name"].as_str().unwrap_or("?"),
            l["from"].as_str().unwrap_or("?"),
            l["to"].as_str().unwrap_or("?"),
            n(&l["p_from"], 4),
            l["from"].as_str().unwrap_or("?"),
            n(&l["p_to"], 4),
            l["to"].as_str().unwrap_or("?"),
            n(&l["q_from"], 4),
            n(&l["q_to"], 4),
            n(&l["p_loss"], 5),
            n(&l["q_loss"], 5)
        ));
    }
    s
}

/// `hvc sim`'s summary (single device or network).
pub fn sim(v: &Value) -> String {
    let network = v["network"] == Value::Bool(true);
    let r = if network { &v["report"] } else { v };
    let t_end = if network { &v["options"]["t_end"] } else { &v["T"] };
    let mut s = format!(
        "{}: {} at t = {} s, run to {} s: ",
        if network { "network run" } else { "single-device run" },
        step(&r["disturbance"]),
        n(&r["t_step"], 3),
        n(t_end, 3)
    );
    let diverged = if network { &r["diverged"] } else { &v["divergence"] };
    match diverged.is_null() {
        true => s.push_str("ran to the end (no divergence)"),
        false => s.push_str(&format!("DIVERGED at t = {} s", n(&diverged["t"], 4))),
    }
    let fit = r["oscillation_fit"].as_str().unwrap_or("");
    if network {
        for d in r["oscillations"].as_array().into_iter().flatten() {
            let unit = "pu of its rating";
            let line = oscillation(&d["oscillation"]["dominant"], fit, unit);
            let quiet = d["oscillation"]["below_noise"] == Value::Bool(true);
            let line = if quiet && !fit.starts_with("withheld") {
                "no oscillation above numerical noise".into()
            } else {
                line
            };
            s.push_str(&format!("\noscillation of {}.P: {line}", d["device"].as_str().unwrap_or("?")));
        }
        s.push('\n');
        s.push_str(&linear(
            &r["linear_stable"],
            &r["linear_rightmost"],
            &r["linear_rightmost_oscillatory"],
            &r["linear_rightmost_oscillatory_f_dq_hz"],
        ));
        s.push('\n');
        s.push_str(&network_op("operating point before the step", &r["before"]));
        match r["after"].is_null() {
            false => s.push_str(&format!("\n{}", network_op("operating point after the step", &r["after"]))),
            true => s.push_str(&format!(
                "\nno operating point after the step: {}",
                r["after_error"].as_str().unwrap_or("?")
            )),
        }
    } else {
        s.push_str(&format!("\noscillation of P: {}", oscillation(&v["dominant"], fit, "pu")));
        let l = &v["linear_prediction"];
        s.push('\n');
        s.push_str(&linear(
            &l["stable"],
            &l["rightmost"],
            &l["rightmost_oscillatory"],
            &l["rightmost_oscillatory_f_dq_hz"],
        ));
        s.push('\n');
        s.push_str(&single_op("operating point before the step", &v["operating_point_before"]));
        match v["operating_point_after"].is_null() {
            false => {
                s.push_str(&format!("\n{}", single_op("operating point after the step", &v["operating_point_after"])))
            }
            true => s.push_str(&format!(
                "\nno operating point after the step: {}",
                v["operating_point_after_error"].as_str().unwrap_or("?")
            )),
        }
    }
    for w in v["warnings"].as_array().into_iter().flatten().filter_map(Value::as_str) {
        s.push_str(&format!("\nwarning: {w}"));
    }
    s.push_str("\n(JSON with the fitted modes and every number: --json)");
    s
}
