//! The text summaries `hvc` prints on a terminal in place of JSON (JSON
//! stays the default when stdout is not a terminal, and `--json` forces
//! it): read off the command's own JSON answer, so the two cannot say
//! different things. Every frequency is in the dq frame (a mode at f Hz
//! in dq appears at 50 +- f Hz in the abc frame on a 50 Hz grid).

use serde_json::Value;

/// The commands with a text summary.
pub fn has_summary(command: &str) -> bool {
    matches!(command, "eig" | "critical")
}

/// The text summary of `command`'s answer `v`, if it has one.
pub fn summary(command: &str, v: &Value) -> Option<String> {
    match command {
        "eig" => Some(eig(v)),
        "critical" => Some(critical(v)),
        _ => None,
    }
}

/// The leaders of a mode: its devices (a network) or its states (a
/// single device), the largest two with their share.
fn leaders(m: &Value, network: bool) -> String {
    let key = if network { "participation_by_device" } else { "participation" };
    let list = m[key].as_array();
    list.map(|l| {
        l.iter()
            .take(2)
            .filter_map(|p| Some(format!("{} {:.0} %", p[0].as_str()?, 100.0 * p[1].as_f64()?)))
            .collect::<Vec<_>>()
            .join(", ")
    })
    .unwrap_or_default()
}

/// One mode in a line: eigenvalue, dq-frame frequency, damping ratio,
/// leaders.
fn mode_line(label: &str, m: &Value, network: bool) -> String {
    let re = m["eigenvalue"][0].as_f64().unwrap_or(f64::NAN);
    let im = m["eigenvalue"][1].as_f64().unwrap_or(f64::NAN);
    format!(
        "{label}: lambda = {re:.2} {} {:.2}j 1/s, f = {:.2} Hz (dq frame), zeta = {:.4}; led by {}",
        if im < 0.0 { "-" } else { "+" },
        im.abs(),
        m["freq_hz"].as_f64().unwrap_or(f64::NAN),
        m["damping"].as_f64().unwrap_or(f64::NAN),
        leaders(m, network)
    )
}

/// `hvc eig`: stable or not, the rightmost mode (which decides stability)
/// and the least-damped oscillatory mode (which may be another).
fn eig(v: &Value) -> String {
    let modes: Vec<&Value> = v["modes"]
        .as_array()
        .map(|m| m.iter().filter(|m| m["reference"] != Value::Bool(true)).collect())
        .unwrap_or_default();
    let network = v["network"] == Value::Bool(true);
    let mut s = format!(
        "{}: {}, {} states\n",
        if network { "network" } else { "single device" },
        if v["stable"] == Value::Bool(true) {
            "stable (every eigenvalue in the left half-plane)"
        } else {
            "UNSTABLE (an eigenvalue in the right half-plane)"
        },
        v["states"].as_array().map_or(0, |s| s.len())
    );
    if let Some(m) = modes.first() {
        s.push_str(&mode_line("rightmost mode (decides stability)", m, network));
        s.push('\n');
    }
    let least = modes
        .iter()
        .filter(|m| m["eigenvalue"][1].as_f64().is_some_and(|im| im > 0.0))
        .min_by(|a, b| a["damping"].as_f64().unwrap_or(1.0).total_cmp(&b["damping"].as_f64().unwrap_or(1.0)));
    if let Some(m) = least {
        s.push_str(&mode_line("least-damped oscillatory mode", m, network));
        s.push('\n');
    }
    s.push_str("(JSON with every mode: --json)");
    s
}

/// `hvc critical`: the verdict, and the crossing when there is one.
fn critical(v: &Value) -> String {
    let what = v["param"].as_str().map(|p| format!("over {p}")).unwrap_or_else(|| "over Zg (pu)".into());
    let mut s = format!("{what}: {}", v["verdict"].as_str().unwrap_or("?"));
    if let Some(x) = v["critical"]["value"].as_f64().or_else(|| v["critical"]["zg"].as_f64()) {
        s.push_str(&format!(" (critical value {x:.5})"));
    }
    let c = &v["critical"];
    if !c.is_null() {
        s.push_str(&format!(
            "\ncrossing eigenvalue: {:.3} {:+.3}j 1/s at f = {:.2} Hz (dq frame)",
            c["eigenvalue"][0].as_f64().unwrap_or(f64::NAN),
            c["eigenvalue"][1].as_f64().unwrap_or(f64::NAN),
            c["freq_hz"].as_f64().unwrap_or(f64::NAN)
        ));
        let states = c["states"]
            .as_array()
            .map(|s| s.iter().take(3).filter_map(|p| p[0].as_str().map(str::to_string)).collect::<Vec<_>>().join(", "));
        if let Some(st) = states.filter(|s| !s.is_empty()) {
            s.push_str(&format!("; led by {st}"));
        }
    }
    s.push_str("\n(JSON: --json)");
    s
}
