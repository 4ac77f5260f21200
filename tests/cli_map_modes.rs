//! `hvc map` per cell (issue 24 item 16): beside max Re and min damping,
//! the frequency of the mode that decides the cell and who leads it, so a
//! map whose edge is decided by another mode than its interior says so.
#![cfg(not(target_arch = "wasm32"))]

use serde_json::Value;
use std::process::Command;

fn map(args: &[&str]) -> Value {
    let out = Command::new(env!("CARGO_BIN_EXE_hvc")).arg("map").args(args).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn a_map_whose_upper_edge_is_another_mode_names_that_modes_frequency_and_leader() {
    // HYB_PLL over Zg and the voltage loop's integral gain: at the preset's
    // kiv the cells are decided by the ~25 Hz mode of the PLL angle; at the
    // top of the kiv range by a kHz mode of the inner current loop, which
    // makes them unstable.
    let v = map(&["--preset", "paper-demo", "--mode", "HYB_PLL", "--x", "Zg:0.3:0.7:3", "--y", "ctrl.kiv:38:1440:2"]);
    let at = |k: &str, iy: usize, ix: usize| v[k][iy][ix].clone();
    for ix in 0..3 {
        let (re_lo, hz_lo) = (at("max_re", 0, ix).as_f64().unwrap(), at("max_re_hz", 0, ix).as_f64().unwrap());
        let (re_hi, hz_hi) = (at("max_re", 1, ix).as_f64().unwrap(), at("max_re_hz", 1, ix).as_f64().unwrap());
        assert!(re_lo < 0.0 && (15.0..40.0).contains(&hz_lo), "kiv 38, Zg #{ix}: {re_lo} 1/s at {hz_lo} Hz");
        assert!(re_hi > 0.0 && hz_hi > 1000.0, "kiv 1440, Zg #{ix}: {re_hi} 1/s at {hz_hi} Hz");
        assert_eq!(at("leading_device", 0, ix), "inv");
        assert_eq!(at("leading_state", 0, ix), "inv.delta", "the PLL angle leads the 25 Hz mode");
        let top = at("leading_state", 1, ix);
        assert!(top.as_str().is_some_and(|s| s.starts_with("inv.") && s != "inv.delta"), "{top}");
        // The least-damped mode's frequency is given too, and it is the
        // rightmost one's where that mode is unstable (damping < 0).
        let zeta_hz = at("min_damping_hz", 1, ix).as_f64().unwrap();
        assert!(at("min_damping", 1, ix).as_f64().unwrap() < 0.0 && zeta_hz > 1000.0, "{zeta_hz}");
    }
}

#[test]
fn infeasible_map_cells_have_no_frequency_and_no_leader() {
    let v = map(&["--preset", "paper-demo", "--mode", "GFM", "--x", "Zg:0.1:0.8:8", "--y", "op.P:0.2:1.2:3"]);
    assert_eq!(v["feasible"][2][7], serde_json::json!(false));
    for k in ["max_re_hz", "min_damping_hz", "leading_device", "leading_state"] {
        assert!(v[k][2][7].is_null(), "{k}");
        assert!(!v[k][0][0].is_null(), "{k} of a feasible cell");
    }
}

#[test]
fn on_a_terminal_map_prints_a_summary_and_json_on_request() {
    let args = ["--preset", "paper-demo", "--mode", "HYB_PLL", "--x", "Zg:0.3:0.7:3", "--y", "ctrl.kiv:38:1440:2"];
    let printed = |extra: &[&str], terminal: bool| {
        let argv: Vec<String> = args.iter().chain(extra).map(|s| s.to_string()).collect();
        let mut out = Vec::new();
        hvc::cli::run_to_output("map", &argv, &mut out, terminal).unwrap_or_else(|e| panic!("{e}"));
        String::from_utf8(out).unwrap()
    };
    // --json is accepted and forces JSON on a terminal; a pipe gets JSON.
    let piped = printed(&[], false);
    assert_eq!(serde_json::from_str::<Value>(&piped).unwrap()["max_re"].as_array().map(Vec::len), Some(2));
    assert!(printed(&["--json"], true) == piped, "--json on a terminal is not the JSON");
    let text = printed(&[], true);
    // The kiv = 38 row is stable, the kiv = 1440 row unstable (a kHz mode).
    assert!(text.contains("3 of 6 cells stable, 3 unstable, 0 without an operating point"), "{text}");
    let right = text.lines().find(|l| l.starts_with("rightmost cell (")).unwrap();
    // The axes by their network paths, as the JSON names them.
    assert!(right.contains("devices.inv.ctrl.kiv = 1440") && right.contains("led by inv (inv."), "{right}");
    let hz: f64 = right.split("f = ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
    assert!(hz > 1000.0, "{right}");
    assert!(
        text.contains("stable cells lie within lines.line.Zg in [0.3, 0.7], devices.inv.ctrl.kiv in [38, 38]"),
        "{text}"
    );
}

/// `hvc robust` on a terminal: the verdict and each interval as the JSON
/// gives them; `--json` forces the JSON. GFL's PLL gain has a window that
/// keeps paper-demo stable over Zg 0.1..0.4 (too slow a PLL and too fast
/// a one both lose it), inside the scan.
#[test]
fn on_a_terminal_robust_prints_its_verdict_and_intervals() {
    let args =
        ["--preset", "paper-demo", "--mode", "GFL", "--param", "ctrl.kp_pll:0.05:2:40", "--over", "Zg:0.1:0.4:20"];
    let printed = |extra: &[&str], terminal: bool| {
        let argv: Vec<String> = args.iter().chain(extra).map(|s| s.to_string()).collect();
        let mut out = Vec::new();
        hvc::cli::run_to_output("robust", &argv, &mut out, terminal).unwrap_or_else(|e| panic!("{e}"));
        String::from_utf8(out).unwrap()
    };
    let piped = printed(&[], false);
    let v: Value = serde_json::from_str(&piped).unwrap();
    assert_eq!(printed(&["--json"], true), piped);
    let ranges = v["robust_ranges"].as_array().unwrap();
    assert_eq!(ranges.len(), 1, "{v}");
    let (lo, hi) = (ranges[0][0].as_f64().unwrap(), ranges[0][1].as_f64().unwrap());
    assert!(0.05 < lo && lo < hi && hi < 2.0, "{v}");
    let text = printed(&[], true);
    assert!(text.starts_with("robust range of devices.inv.ctrl.kp_pll (scanned 0.05..2) over lines.line.Zg = 0.1..0.4 (20 points): stable on part of the scan"), "{text}");
    assert!(text.contains(&format!("is in {lo:.6}..{hi:.6}")), "{text}");
    assert!(!text.contains("end of the scan"), "{text}");
}
