//! `hvc sensitivity` shows only parameters the device's mode uses, and marks
//! the on/off features as not continuous.
#![cfg(not(target_arch = "wasm32"))]

use serde_json::Value;

fn sens(args: &[&str]) -> Value {
    let argv: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    hvc::cli::run("sensitivity", &argv).unwrap_or_else(|e| panic!("sensitivity {args:?}: {e}"))
}

fn params(v: &Value) -> Vec<String> {
    v["modes"][0]["sensitivities"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["param"].as_str().unwrap().to_string())
        .collect()
}

#[test]
fn a_droop_device_shows_no_pll_gains_and_a_pll_device_no_droop() {
    let gfm = sens(&["--preset", "paper-demo", "--mode", "GFM", "--top", "1", "--only", "ctrl"]);
    let p = params(&gfm);
    assert!(p.iter().all(|k| !k.contains("pll") && !k.starts_with("ctrl.hpll.")), "{p:?}");
    assert!(p.iter().any(|k| k == "ctrl.mp") && p.iter().any(|k| k == "ctrl.kpv"), "{p:?}");
    let hidden: Vec<&str> = gfm["hidden_unused"].as_array().unwrap().iter().map(|s| s.as_str().unwrap()).collect();
    assert!(hidden.contains(&"ctrl.kp_pll") && hidden.contains(&"ctrl.ki_pll"), "{hidden:?}");

    // The line, the set-points and the rating act in every mode.
    let all = params(&sens(&["--preset", "paper-demo", "--mode", "GFM", "--top", "1", "--all"]));
    for k in ["Zg", "Rg", "op.P", "op.Q", "S", "filter.Lf", "ctrl.kpi", "delay.Td"] {
        assert!(all.iter().any(|p| p == k), "{k} missing from {all:?}");
    }

    let gfl = sens(&["--preset", "paper-demo", "--mode", "GFL", "--top", "1", "--only", "ctrl"]);
    let p = params(&gfl);
    assert!(p.iter().all(|k| k != "ctrl.mp" && k != "ctrl.nq" && k != "ctrl.kpv"), "{p:?}");
    assert!(p.iter().any(|k| k == "ctrl.kp_pll"), "{p:?}");
}

#[test]
fn a_network_hides_each_devices_unused_gains_by_its_own_mode() {
    let v = sens(&["--preset", "net-feeder", "--top", "1", "--only", "ctrl"]);
    let p = params(&v);
    // net-feeder: gfl is GFL, gfm is GFM.
    assert!(p.iter().any(|k| k == "devices.gfl.ctrl.kp_pll"), "{p:?}");
    assert!(!p.iter().any(|k| k == "devices.gfm.ctrl.kp_pll" || k == "devices.gfl.ctrl.mp"), "{p:?}");
    assert!(p.iter().any(|k| k == "devices.gfm.ctrl.mp"), "{p:?}");
}

#[test]
fn on_off_features_are_marked_not_continuous() {
    let v = sens(&["--preset", "paper-demo", "--mode", "GFL", "--top", "1", "--only", "ctrl"]);
    let rows = v["modes"][0]["sensitivities"].as_array().unwrap();
    for r in rows {
        let k = r["param"].as_str().unwrap();
        let switch = k == "ctrl.vff" || k == "ctrl.dec";
        assert_eq!(r["continuous"], Value::Bool(!switch), "{r}");
    }
    assert!(rows.iter().any(|r| r["param"] == "ctrl.vff"), "{rows:?}");
}

fn ranking(v: &Value) -> Vec<Value> {
    v["modes"].as_array().unwrap().iter().flat_map(|m| m["ranking"].as_array().unwrap().clone()).collect()
}

fn row<'a>(rows: &'a [Value], param: &str) -> &'a Value {
    rows.iter().find(|r| r["param"] == param).unwrap_or_else(|| panic!("{param} not ranked: {rows:?}"))
}

#[test]
fn by_default_only_design_knobs_are_ranked_in_the_controls_labels_and_units() {
    let v = sens(&["--preset", "paper-demo", "--mode", "GFL", "--top", "1"]);
    assert_eq!(v["design_knobs_only"], Value::Bool(true));
    let p = params(&v);
    for k in ["Zg", "Rg", "S", "grid.V", "ctrl.vff", "ctrl.dec"] {
        assert!(!p.iter().any(|x| x == k), "{k} in the default ranking: {p:?}");
    }
    let rows = ranking(&v);
    let kii = row(&rows, "ctrl.kii");
    assert_eq!((kii["label"].as_str(), kii["unit"].as_str()), (Some("Current loop kii"), Some("V/(A\u{b7}s)")));
    let d = kii["direction"].as_str().unwrap();
    let verb = if kii["re_scaled"].as_f64().unwrap() < 0.0 { "raise" } else { "lower" };
    assert_eq!(d, format!("{verb} Current loop kii, now 1278 V/(A\u{b7}s): damps this mode"));
    let lf = row(&rows, "filter.Lf");
    assert_eq!((lf["label"].as_str(), lf["unit"].as_str(), lf["value"].as_f64()), (Some("Lf"), Some("mH"), Some(3.6)));

    // --all adds the grid, the ratings and the switches; a switch is never
    // told to go up or down.
    let v = sens(&["--preset", "paper-demo", "--mode", "GFL", "--top", "1", "--all"]);
    let p = params(&v);
    for k in ["Zg", "S", "grid.V", "ctrl.vff"] {
        assert!(p.iter().any(|x| x == k), "{k} missing with --all: {p:?}");
    }
    let rows = ranking(&v);
    let vff = row(&rows, "ctrl.vff");
    assert_eq!((vff["kind"].as_str(), &vff["continuous"]), (Some("switch"), &Value::Bool(false)));
    let d = vff["direction"].as_str().unwrap();
    assert!(d.contains("switch, not continuous") && !d.starts_with("raise") && !d.starts_with("lower"), "{d}");
    assert!(
        hvc::cli::run("sensitivity", &["--preset", "paper-demo", "--only", "ctrl", "--all"].map(String::from)).is_err()
    );
}

#[test]
fn a_knob_at_the_end_of_its_range_is_not_told_to_go_past_it() {
    // The modulation delay at the page's minimum, 1 us: lowering it damps
    // the current-loop modes, and it cannot go lower.
    let mut sc = hvc::model::presets::preset("paper-demo", hvc::model::Mode::GFL).unwrap();
    sc.delay.td = 1e-6;
    let dir = std::env::temp_dir().join(format!("hvc-knobs-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("td-1us.json");
    std::fs::write(&file, sc.to_json()).unwrap();
    let v = sens(&[file.to_str().unwrap(), "--top", "6"]);
    let rows = ranking(&v);
    let td: Vec<&Value> = rows.iter().filter(|r| r["param"] == "delay.Td").collect();
    assert!(td.iter().any(|r| r["re_scaled"].as_f64().unwrap() > 0.0), "{td:?}");
    for r in td {
        let d = r["direction"].as_str().unwrap();
        if r["re_scaled"].as_f64().unwrap() > 0.0 {
            assert_eq!(r["at_limit"].as_str(), Some("minimum"), "{r}");
            assert_eq!(d, "Modulation delay Td: at its minimum (1 \u{b5}s): lowering it would damp this mode");
        } else {
            assert!(d.starts_with("raise Modulation delay Td, now 1 \u{b5}s"), "{d}");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_networks_knobs_are_named_by_their_device_and_control() {
    let v = sens(&["--preset", "net-feeder", "--top", "1"]);
    let rows = ranking(&v);
    assert!(rows.iter().all(|r| !r["param"].as_str().unwrap().starts_with("lines.")), "{rows:?}");
    let r = rows.iter().find(|r| r["param"] == "devices.gfl.ctrl.kp_pll").expect("kp_pll of gfl ranked");
    assert_eq!(r["label"].as_str(), Some("gfl: PLL kp_pll"));
}

/// `hvc sensitivity ARGS` as printed, on a terminal (`terminal`) or a pipe.
fn printed(args: &[&str], terminal: bool) -> String {
    let argv: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    let mut out = Vec::new();
    hvc::cli::run_to_output("sensitivity", &argv, &mut out, terminal).unwrap_or_else(|e| panic!("{args:?}: {e}"));
    String::from_utf8(out).unwrap()
}

#[test]
fn on_a_terminal_sensitivity_prints_the_mode_and_its_ranked_knobs_and_json_on_request() {
    let args = ["--preset", "net-feeder", "--top", "1"];
    let v = sens(&args);
    let m = &v["modes"][0];
    // The mode's leaders are its participation by device, largest first.
    let led = m["participation_by_device"].as_array().unwrap();
    let shares: Vec<f64> = led.iter().map(|p| p[1].as_f64().unwrap()).collect();
    assert!(!led.is_empty() && shares.windows(2).all(|w| w[0] >= w[1]) && shares[0] > 0.2, "{led:?}");
    let text = printed(&args, true);
    let head = format!(
        "mode 1: lambda = {:.2} + {:.2}j 1/s, f = {:.2} Hz (dq frame), zeta = {:.4}; led by {} {:.0} %",
        m["lambda"][0].as_f64().unwrap(),
        m["lambda"][1].as_f64().unwrap(),
        m["f_hz"].as_f64().unwrap(),
        m["damping"].as_f64().unwrap(),
        led[0][0].as_str().unwrap(),
        100.0 * shares[0]
    );
    assert!(text.contains(&head), "{head}\nnot in\n{text}");
    // The first knob: its control's label, value and unit, the direction
    // and the predicted shift of Re, as the JSON ranks it.
    let r = &m["ranking"][0];
    let first = text.lines().find(|l| l.trim_start().starts_with("1. ")).unwrap();
    let verb = if r["re_scaled"].as_f64().unwrap() < 0.0 { "raise" } else { "lower" };
    assert!(r["direction"].as_str().unwrap().starts_with(verb), "{r}");
    let knob = format!(
        "1. {} = {} {}: {verb} it to damp this mode; predicted shift of Re {:+.3} 1/s for +100 %",
        r["label"].as_str().unwrap(),
        hvc::page::catalogue::round_sig(r["value"].as_f64().unwrap(), 4),
        r["unit"].as_str().unwrap(),
        r["re_scaled"].as_f64().unwrap()
    );
    assert_eq!(first.trim(), knob);
    // A pipe gets JSON; --json forces it on a terminal.
    let piped = printed(&args, false);
    let json: Value = serde_json::from_str(&piped).unwrap();
    assert_eq!((&json["modes"][0]["ranking"][0]["param"], &json["groups"]), (&r["param"], &v["groups"]));
    assert!(printed(&[&args[..], &["--json"]].concat(), true) == piped, "--json on a terminal is not the JSON");
}

#[test]
fn the_knob_kind_is_spelt_set_point_in_the_json_and_the_pages_data_kind() {
    use hvc::analysis::sensitivity::KnobKind;
    use hvc::page::design_view::{Advice, RankedRow};
    let v = sens(&["--preset", "paper-demo", "--mode", "GFL", "--top", "1", "--all"]);
    assert_eq!(row(&ranking(&v), "op.P")["kind"], "set_point");
    let kinds =
        [KnobKind::Gain, KnobKind::Filter, KnobKind::SetPoint, KnobKind::Grid, KnobKind::Rating, KnobKind::Switch];
    for kind in kinds {
        let r = RankedRow {
            param: "op.P".into(),
            label: "P".into(),
            unit: "pu".into(),
            control: Some("p"),
            kind,
            value: 0.5,
            re_scaled: -1.0,
            d_lambda: [-2.0, 0.0],
            advice: Advice::NoControl,
        };
        let json = serde_json::to_value(kind).unwrap();
        let html = hvc::page::design_text::ranking_html("GFL", &[r]);
        assert!(html.contains(&format!("data-kind=\"{}\"", json.as_str().unwrap())), "{json}: {html}");
    }
}
