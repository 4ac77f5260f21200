//! The CLI's answers say why: `critical` and `robust` without a result say
//! which of "stable throughout", "unstable throughout", "no operating point
//! on a..b" holds; sweep points carry max Re and a stable flag; and errors
//! name what the user typed, suggest the nearest path, and say why.
#![cfg(not(target_arch = "wasm32"))]

use serde_json::{json, Value};

fn run(args: &[&str]) -> Result<Value, String> {
    let argv: Vec<String> = args[1..].iter().map(|s| s.to_string()).collect();
    hvc::cli::run(args[0], &argv).map_err(|e| e.to_string())
}

fn ok(args: &[&str]) -> Value {
    run(args).unwrap_or_else(|e| panic!("{args:?}: {e}"))
}

fn err(args: &[&str]) -> String {
    match run(args) {
        Ok(v) => panic!("{args:?} succeeded: {v}"),
        Err(e) => e,
    }
}

#[test]
fn critical_without_a_crossing_says_which_of_the_three_holds() {
    let base = ["critical", "--preset", "paper-demo", "--mode"];
    let cases = [
        ("HYB_PLL", "0.2:0.9", "stable throughout"),
        // GFL's boundary is 0.7436 pu: beyond it, unstable at every point.
        ("GFL", "0.8:0.9", "unstable throughout"),
        // 0.5 pu of power cannot pass 50 pu of reactance (limit 1/50).
        ("GFL", "50:100", "no operating point on 50..100"),
    ];
    for (mode, zg, want) in cases {
        let mut a = base.to_vec();
        a.extend([mode, "--zg", zg]);
        let v = ok(&a);
        assert!(v["critical"].is_null(), "{a:?}: {v}");
        assert_eq!(v["verdict"], json!(want), "{a:?}");
    }
    let v = ok(&["critical", "--preset", "paper-demo", "--mode", "GFL", "--zg", "0.2:0.9"]);
    assert!(v["verdict"].as_str().unwrap().starts_with("loses stability at 0.743"), "{v}");
}

#[test]
fn a_sweep_without_a_crossing_says_why_and_its_points_carry_max_re_and_stability() {
    let v = ok(&["sweep", "--preset", "paper-demo", "--mode", "GFL", "--zg", "0.8:0.9:5"]);
    assert_eq!(v["verdict"], json!("unstable throughout"));
    let v = ok(&["sweep", "--preset", "paper-demo", "--mode", "GFL", "--zg", "0.6:0.9:7"]);
    assert!(v.get("verdict").is_none(), "a sweep with a crossing needs no verdict: {v}");
    let mut seen = [false, false];
    for p in v["points"].as_array().unwrap() {
        let max_re =
            p["eigenvalues"].as_array().unwrap().iter().map(|l| l[0].as_f64().unwrap()).fold(f64::MIN, f64::max);
        assert_eq!(p["max_re"].as_f64().unwrap(), max_re, "{p}");
        assert_eq!(p["stable"], json!(max_re < 0.0));
        seen[usize::from(max_re < 0.0)] = true;
    }
    assert_eq!(seen, [true, true], "0.6..0.9 pu crosses the GFL boundary");
}

#[test]
fn robust_without_a_range_says_why() {
    // Past the GFL boundary no kp_pll holds the whole Zg range.
    let v = ok(&[
        "robust",
        "--preset",
        "paper-demo",
        "--mode",
        "GFL",
        "--param",
        "ctrl.kpi:5:10:3",
        "--over",
        "Zg:0.8:0.9:2",
    ]);
    assert_eq!(v["robust_ranges"], json!([]));
    assert_eq!(v["verdict"], json!("unstable throughout"));
    let v = ok(&[
        "robust",
        "--preset",
        "paper-demo",
        "--mode",
        "GFL",
        "--param",
        "ctrl.kpi:5:10:3",
        "--over",
        "Zg:50:60:2",
    ]);
    assert_eq!(v["verdict"], json!("no operating point on 5..10"));
    let v = ok(&[
        "robust",
        "--preset",
        "paper-demo",
        "--mode",
        "HYB_PLL",
        "--param",
        "ctrl.kpi:5:10:3",
        "--over",
        "Zg:0.2:0.3:2",
    ]);
    assert_eq!(v["verdict"], json!("stable throughout"), "{v}");
}

#[test]
fn a_mistyped_path_gets_the_nearest_name_in_the_form_it_was_typed() {
    let e = err(&["map", "--preset", "paper-demo", "--x", "ctrl.kvi:1:2:3", "--y", "Zg:0.2:0.3:2"]);
    assert!(e.starts_with("ctrl.kvi: not a parameter path") && e.ends_with("did you mean ctrl.kiv?"), "{e}");
    let e = err(&["critical", "--preset", "net-feeder", "--param", "devices.gmf.S", "--from", "200", "--to", "300"]);
    assert!(e.ends_with("did you mean devices.gfm.S?"), "{e}");
    let e = err(&["sweep", "--preset", "net-feeder", "--param", "lines.Lfed.Zg", "--from", "0.5", "--to", "0.6"]);
    assert!(e.ends_with("did you mean lines.Lfeed.Zg?"), "{e}");
    // Far from every path: no guess.
    let e = err(&["critical", "--preset", "net-feeder", "--param", "devices.gfm.zzzzzz", "--from", "1", "--to", "2"]);
    assert!(!e.contains("did you mean"), "{e}");
}

#[test]
fn a_device_name_without_its_group_is_not_answered_with_the_one_device_networks_inv() {
    let e = err(&["critical", "--preset", "net-feeder", "--param", "gfm.S", "--from", "200", "--to", "3000"]);
    assert!(!e.contains("inv"), "{e}");
    assert!(e.starts_with("gfm.S: not a parameter path") && e.ends_with("did you mean devices.gfm.S?"), "{e}");
}

#[test]
fn tripping_a_line_the_network_does_not_have_says_no_such_line() {
    let e = err(&["sim", "--preset", "net-feeder", "--trip", "L99"]);
    assert!(e.contains("no such line \"L99\"") && e.contains("Lfeed, L1, L2") && !e.contains("in service"), "{e}");
}

#[test]
fn the_one_device_per_bus_error_names_the_device_put_on_the_taken_bus() {
    let text = r#"{"devices": [{"name": "gfl", "bus": "B1", "mode": "GFL"}, {"name": "gfm", "bus": "B1", "mode": "GFM"}],
                   "lines": [{"name": "l", "from": "B1", "to": "grid", "Zg": 0.5}]}"#;
    let e = hvc::model::network::NetworkSpec::from_json(text).unwrap_err().to_string();
    assert!(e.starts_with("devices.gfm.bus: bus \"B1\" already holds device \"gfl\""), "{e}");
}

#[test]
fn islanding_the_gfm_unit_says_its_angle_is_undetermined() {
    // net-ring's GFM unit hangs on Ld2 alone.
    let v = ok(&["sim", "--preset", "net-ring", "--trip", "Ld2", "--T", "1.5"]);
    let e = v["report"]["after_error"].as_str().unwrap_or_else(|| panic!("{}", v["report"]));
    assert!(e.contains("islands gfm (GFM)") && e.contains("angle is undetermined"), "{e}");
}

#[test]
fn sensitivity_only_keeps_the_groups_asked_for() {
    let all = ok(&["sensitivity", "--preset", "net-feeder", "--top", "1", "--all"]);
    let some = ok(&["sensitivity", "--preset", "net-feeder", "--top", "1", "--only", "ctrl,filter"]);
    let params = |v: &Value| -> Vec<String> {
        v["modes"][0]["sensitivities"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["param"].as_str().unwrap().to_string())
            .collect()
    };
    let (all, some) = (params(&all), params(&some));
    assert!(all.iter().any(|p| p.starts_with("lines.")) && all.iter().any(|p| p.ends_with(".S")));
    assert!(!some.is_empty() && some.len() < all.len());
    for p in &some {
        assert!(p.contains(".ctrl.") || p.contains(".filter.") || p.contains(".delay."), "{p}");
    }
    // Every ctrl and filter entry of the full list is kept, with the same numbers.
    let kept: Vec<&String> =
        all.iter().filter(|p| p.contains(".ctrl.") || p.contains(".filter.") || p.contains(".delay.")).collect();
    assert_eq!(kept, some.iter().collect::<Vec<_>>());
    let e = err(&["sensitivity", "--preset", "net-feeder", "--only", "gains"]);
    assert!(e.contains("unknown group \"gains\""), "{e}");
}
