//! The text summaries `hvc` prints on a terminal in place of JSON (JSON
//! stays the default when stdout is not a terminal, and `--json` forces
//! it): read off the command's own JSON answer, so the two cannot say
//! different things. Every frequency is in the dq frame (a mode at f Hz
//! in dq appears at 50 +- f Hz in the abc frame on a 50 Hz grid). `eig`,
//! `critical`, `sensitivity` and `map` here, `sim` in [`super::text_sim`].

use serde_json::Value;

/// The commands with a text summary.
pub fn has_summary(command: &str) -> bool {
    matches!(command, "eig" | "critical" | "sensitivity" | "map" | "sim" | "robust" | "sweep")
}

/// The text summary of `command`'s answer `v`, if it has one.
pub fn summary(command: &str, v: &Value) -> Option<String> {
    match command {
        "eig" => Some(eig(v)),
        "critical" => Some(critical(v)),
        "sensitivity" => Some(sensitivity(v)),
        "map" => Some(map(v)),
        "sim" => Some(super::text_sim::sim(v)),
        "robust" => Some(robust(v)),
        "sweep" => Some(sweep(v)),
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
            .take(if network { 3 } else { 2 })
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

/// How many ranked knobs of a mode the sensitivity summary lists.
const KNOBS_SHOWN: usize = 6;

/// `hvc sensitivity`: per mode its eigenvalue, dq-frame frequency, damping
/// and leaders, then the knobs ranked by how far they move its real part,
/// each with its control's label, value and unit, the direction that damps
/// the mode and the predicted shift of Re for a +100 % change.
fn sensitivity(v: &Value) -> String {
    let network = v["network"] == Value::Bool(true);
    let groups: Vec<&str> = v["groups"].as_array().into_iter().flatten().filter_map(Value::as_str).collect();
    let modes = v["modes"].as_array().map(Vec::as_slice).unwrap_or_default();
    let mut s = format!(
        "sensitivity of the {} least-damped mode{} to {} (groups {})",
        modes.len(),
        if modes.len() == 1 { "" } else { "s" },
        if v["design_knobs_only"] == Value::Bool(true) { "the design knobs" } else { "the parameters" },
        groups.join(", ")
    );
    for (k, m) in modes.iter().enumerate() {
        let re = m["lambda"][0].as_f64().unwrap_or(f64::NAN);
        let im = m["lambda"][1].as_f64().unwrap_or(f64::NAN);
        s.push_str(&format!(
            "\n\nmode {}: lambda = {re:.2} {} {:.2}j 1/s, f = {:.2} Hz (dq frame), zeta = {:.4}; led by {}",
            k + 1,
            if im < 0.0 { "-" } else { "+" },
            im.abs(),
            m["f_hz"].as_f64().unwrap_or(f64::NAN),
            m["damping"].as_f64().unwrap_or(f64::NAN),
            leaders(m, network)
        ));
        let ranking = m["ranking"].as_array().map(Vec::as_slice).unwrap_or_default();
        for (i, r) in ranking.iter().take(KNOBS_SHOWN).enumerate() {
            let unit = r["unit"].as_str().filter(|u| !u.is_empty()).map(|u| format!(" {u}")).unwrap_or_default();
            let value = r["value"].as_f64().map(|x| format!("{}{unit}", crate::page::catalogue::round_sig(x, 4)));
            s.push_str(&format!(
                "\n  {}. {} = {}: {}; predicted shift of Re {:+.3} 1/s for +100 %",
                i + 1,
                r["label"].as_str().unwrap_or("?"),
                value.unwrap_or_else(|| "?".into()),
                knob_action(r),
                r["re_scaled"].as_f64().unwrap_or(f64::NAN)
            ));
        }
        if ranking.len() > KNOBS_SHOWN {
            s.push_str(&format!("\n  ({} more: --json)", ranking.len() - KNOBS_SHOWN));
        }
    }
    if let Some(h) = v["hidden_unused"].as_array().filter(|h| !h.is_empty()) {
        s.push_str(&format!("\n\n{} parameters the devices' modes do not use are left out (hidden_unused)", h.len()));
    }
    s.push_str("\n(JSON with every derivative: --json)");
    s
}

/// What a ranked knob's row tells the designer (its `direction` without
/// the label and value the summary line already shows).
fn knob_action(r: &Value) -> String {
    let re = r["re_scaled"].as_f64().unwrap_or(0.0);
    let way = |raise: bool| if raise { "raise" } else { "lower" };
    if r["continuous"] == Value::Bool(false) {
        "switch (on 1, off 0), not continuous: no gradient step".into()
    } else if re == 0.0 {
        "does not move this mode".into()
    } else if let Some(end) = r["at_limit"].as_str() {
        format!("at its {end}: {} it would damp this mode", if re < 0.0 { "raising" } else { "lowering" })
    } else {
        format!("{} it to damp this mode", way(re < 0.0))
    }
}

/// Every cell of a map's `key` grid with its indices `(ix, iy)`, where it
/// has a value.
fn cells<'a>(v: &'a Value, key: &str) -> impl Iterator<Item = (usize, usize, f64)> + 'a {
    let rows = v[key].as_array().map(Vec::as_slice).unwrap_or_default();
    rows.iter().enumerate().flat_map(|(iy, row)| {
        let row = row.as_array().map(Vec::as_slice).unwrap_or_default();
        row.iter().enumerate().filter_map(move |(ix, c)| c.as_f64().map(|x| (ix, iy, x)))
    })
}

/// `hvc map`: how much of the map is stable, the rightmost and the
/// least-damped cell with the frequency and leader of the mode deciding
/// each, and the box around the stable cells.
/// `hvc sweep`: the range and how much of it is stable (the runs of
/// stable points), the rightmost real part at both ends and at its worst,
/// then every crossing of the imaginary axis with its frequency and
/// leaders (a path sweep lists them all; a Zg sweep its critical value).
fn sweep(v: &Value) -> String {
    let param = v["param"].as_str();
    let key = if param.is_some() { "value" } else { "zg" };
    let name = param.unwrap_or("Zg (pu)");
    let points = v["points"].as_array().map(Vec::as_slice).unwrap_or_default();
    // Six significant digits: 0.7, not 0.7000000000000001 (a grid point's
    // sum of steps).
    let at = |p: &Value| crate::page::catalogue::round_sig(p[key].as_f64().unwrap_or(f64::NAN), 6);
    let (first, last) = (points.first().map_or(f64::NAN, at), points.last().map_or(f64::NAN, at));
    let stable = points.iter().filter(|p| p["stable"] == Value::Bool(true)).count();
    let without = points.iter().filter(|p| p["max_re"].is_null()).count();
    let mode = v["mode"].as_str().map(|m| format!(" of {m}")).unwrap_or_default();
    let mut s = format!(
        "sweep{mode} over {name} from {first} to {last}, {} points: {stable} stable, {} unstable, {without} without an operating point",
        points.len(),
        points.len() - stable - without
    );
    // The runs of consecutive stable points, by their end values.
    let mut runs: Vec<(f64, f64)> = vec![];
    let mut open: Option<(f64, f64)> = None;
    for p in points {
        match (p["stable"] == Value::Bool(true), open.as_mut()) {
            (true, Some(r)) => r.1 = at(p),
            (true, None) => open = Some((at(p), at(p))),
            (false, _) => runs.extend(open.take()),
        }
    }
    runs.extend(open);
    if !runs.is_empty() && stable < points.len() {
        let list: Vec<String> = runs.iter().map(|(a, b)| format!("{a}..{b}")).collect();
        s.push_str(&format!("\nstable at the points of {name} in {}", list.join(", ")));
    }
    let re = |p: &Value| p["max_re"].as_f64();
    if let Some((p, r)) = points.iter().filter_map(|p| re(p).map(|r| (p, r))).max_by(|a, b| a.1.total_cmp(&b.1)) {
        let end = |p: Option<&Value>| p.and_then(re).map_or("-".to_string(), |r| format!("{r:.3}"));
        s.push_str(&format!(
            "\nmax Re: {} 1/s at the first point, {} at the last, largest {r:.3} at {name} = {}",
            end(points.first()),
            end(points.last()),
            at(p)
        ));
    }
    let crossings: Vec<&Value> = match v["crossings"].as_array() {
        Some(c) => c.iter().collect(),
        None => std::iter::once(&v["critical"]).filter(|c| !c.is_null()).collect(),
    };
    if crossings.is_empty() {
        s.push_str("\nno crossing of the imaginary axis in the range");
        if let Some(verdict) = v["verdict"].as_str() {
            s.push_str(&format!(": {verdict}"));
        }
    }
    for c in crossings {
        let x = c["value"].as_f64().or_else(|| c["zg"].as_f64()).unwrap_or(f64::NAN);
        let how = if c["loses_stability"] == Value::Bool(true) { "loses" } else { "regains" };
        let leaders = c["participation_by_device"]
            .as_array()
            .or_else(|| c["states"].as_array())
            .map(|l| l.iter().take(3).filter_map(|p| p[0].as_str().map(str::to_string)).collect::<Vec<_>>().join(", "))
            .filter(|l| !l.is_empty())
            .map(|l| format!("; led by {l}"))
            .unwrap_or_default();
        s.push_str(&format!(
            "\n{how} stability at {name} = {x:.5}: eigenvalue {:.3} {:+.3}j 1/s, f = {:.2} Hz (dq frame){leaders}",
            c["eigenvalue"][0].as_f64().unwrap_or(f64::NAN),
            c["eigenvalue"][1].as_f64().unwrap_or(f64::NAN),
            c["freq_hz"].as_f64().unwrap_or(f64::NAN)
        ));
    }
    s.push_str("\n(every point's eigenvalues: --json)");
    s
}

/// `hvc robust`: the verdict, then each interval of the parameter that
/// keeps the system stable over the whole range of the other.
fn robust(v: &Value) -> String {
    let num = |x: &Value| x.as_f64().unwrap_or(f64::NAN);
    let pair = |k: &str| (num(&v[k][0]), num(&v[k][1]));
    let (p, over) = (v["param"].as_str().unwrap_or("param"), v["over"].as_str().unwrap_or("over"));
    let ((a, b), (c, d)) = (pair("scan"), pair("over_range"));
    let mut s = format!(
        "robust range of {p} (scanned {a}..{b}) over {over} = {c}..{d} ({} points): {}",
        num(&v["over_points"]),
        v["verdict"].as_str().unwrap_or("?")
    );
    for r in v["robust_ranges"].as_array().into_iter().flatten() {
        let (lo, hi) = (num(&r[0]), num(&r[1]));
        let at_end = lo == a || lo == b || hi == a || hi == b;
        let note = if at_end { " (it reaches an end of the scan and may go on beyond it)" } else { "" };
        s.push_str(&format!("\n  stable for every {over} when {p} is in {lo:.6}..{hi:.6}{note}"));
    }
    s
}

fn map(v: &Value) -> String {
    let (xp, yp) = (v["x_param"].as_str().unwrap_or("x"), v["y_param"].as_str().unwrap_or("y"));
    let axis = |k: &str| -> Vec<f64> { v[k].as_array().into_iter().flatten().filter_map(Value::as_f64).collect() };
    let (xs, ys) = (axis("x"), axis("y"));
    let span = |a: &[f64]| {
        format!("{}..{}, {} points", a.first().unwrap_or(&f64::NAN), a.last().unwrap_or(&f64::NAN), a.len())
    };
    let total = xs.len() * ys.len();
    let re: Vec<(usize, usize, f64)> = cells(v, "max_re").collect();
    let stable: Vec<&(usize, usize, f64)> = re.iter().filter(|c| c.2 < 0.0).collect();
    let mut s = format!(
        "map over {xp} ({}) and {yp} ({}): {} of {total} cells stable, {} unstable, {} without an operating point",
        span(&xs),
        span(&ys),
        stable.len(),
        re.len() - stable.len(),
        total - re.len()
    );
    let at = |ix: usize, iy: usize| {
        format!("{xp} = {}, {yp} = {}", xs.get(ix).unwrap_or(&f64::NAN), ys.get(iy).unwrap_or(&f64::NAN))
    };
    let cell = |key: &str, ix: usize, iy: usize| v[key][iy][ix].clone();
    if let Some(&(ix, iy, r)) = re.iter().max_by(|a, b| a.2.total_cmp(&b.2)) {
        s.push_str(&format!(
            "\nrightmost cell ({}): max Re = {r:.3} 1/s, its mode at f = {:.2} Hz (dq frame), led by {} ({})",
            at(ix, iy),
            cell("max_re_hz", ix, iy).as_f64().unwrap_or(f64::NAN),
            cell("leading_device", ix, iy).as_str().unwrap_or("?"),
            cell("leading_state", ix, iy).as_str().unwrap_or("?")
        ));
    }
    if let Some((ix, iy, z)) = cells(v, "min_damping").min_by(|a, b| a.2.total_cmp(&b.2)) {
        s.push_str(&format!(
            "\nleast-damped cell ({}): zeta = {z:.4} at f = {:.2} Hz (dq frame)",
            at(ix, iy),
            cell("min_damping_hz", ix, iy).as_f64().unwrap_or(f64::NAN)
        ));
    }
    if !stable.is_empty() {
        let bound = |f: &dyn Fn(&(usize, usize, f64)) -> f64| {
            let vals: Vec<f64> = stable.iter().map(|c| f(c)).collect();
            (vals.iter().copied().fold(f64::INFINITY, f64::min), vals.iter().copied().fold(f64::NEG_INFINITY, f64::max))
        };
        let (x0, x1) = bound(&|c| xs.get(c.0).copied().unwrap_or(f64::NAN));
        let (y0, y1) = bound(&|c| ys.get(c.1).copied().unwrap_or(f64::NAN));
        s.push_str(&format!("\nstable cells lie within {xp} in [{x0}, {x1}], {yp} in [{y0}, {y1}]"));
    }
    s.push_str("\n(JSON with every cell: --json; the picture: --svg OUT)");
    s
}
