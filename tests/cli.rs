//! The `hvc` command line: JSON shapes and one-line errors.
// Native only: the wasm32 build runs the browser tests (web_canvas.rs).
#![cfg(not(target_arch = "wasm32"))]

use std::io::Write;
use std::process::{Command, Stdio};

fn hvc(args: &[&str], stdin: Option<&str>) -> (i32, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_hvc"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    if let Some(s) = stdin {
        child.stdin.take().unwrap().write_all(s.as_bytes()).unwrap();
    } else {
        drop(child.stdin.take());
    }
    let out = child.wait_with_output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

fn json(s: &str) -> serde_json::Value {
    serde_json::from_str(s).unwrap_or_else(|e| panic!("not JSON ({e}): {s}"))
}

#[test]
fn eig_reports_operating_point_states_eigenvalues_and_modes() {
    let (code, out, err) = hvc(&["eig", "--preset", "paper-demo", "--mode", "GFL"], None);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    let n = v["states"].as_array().unwrap().len();
    assert_eq!(v["eigenvalues"].as_array().unwrap().len(), n);
    assert!((v["operating_point"]["p"].as_f64().unwrap() - 0.5).abs() < 1e-9);
    let m = &v["modes"][0];
    for k in ["freq_hz", "natural_hz", "damping"] {
        assert!(m[k].is_number(), "{k}");
    }
    let part = m["participation"].as_array().unwrap();
    let total: f64 = part.iter().map(|p| p[1].as_f64().unwrap()).sum();
    assert!((total - 1.0).abs() < 1e-9);
}

#[test]
fn sweep_runs_downwards_and_reports_branches_and_the_critical_point() {
    let (code, out, err) =
        hvc(&["sweep", "--preset", "paper-demo", "--mode", "GFM", "--zg", "0.2:0.14:31", "--branches"], None);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    let pts = v["points"].as_array().unwrap();
    assert_eq!(pts.len(), 31);
    assert!((pts[0]["zg"].as_f64().unwrap() - 0.2).abs() < 1e-12);
    assert!((pts[30]["zg"].as_f64().unwrap() - 0.14).abs() < 1e-12);
    assert_eq!(v["branches"][0].as_array().unwrap().len(), 31);
    assert!((v["critical"]["zg"].as_f64().unwrap() - 0.145).abs() < 2e-3);
    // Without --branches the eigenvalues are written once; a dense sweep
    // reads its critical value off its own points, equal to `hvc critical`.
    let (_, out, _) = hvc(&["sweep", "--preset", "paper-demo", "--mode", "GFM", "--zg", "0.2:0.14:400"], None);
    let dense = json(&out);
    assert!(dense.get("branches").is_none());
    let (_, out, _) = hvc(&["critical", "--preset", "paper-demo", "--mode", "GFM", "--zg", "0.2:0.14:400"], None);
    assert_eq!(dense["critical"], json(&out)["critical"]);
}

#[test]
fn critical_is_null_when_stable_over_the_range() {
    let (code, out, _) = hvc(&["critical", "--preset", "paper-demo", "--mode", "HYB_PLL", "--zg", "0.2:0.9"], None);
    assert_eq!(code, 0);
    assert!(json(&out)["critical"].is_null());
    let (code, out, _) = hvc(&["critical", "--preset", "paper-demo", "--mode", "GFL", "--zg", "0.2:0.9"], None);
    assert_eq!(code, 0);
    let c = &json(&out)["critical"];
    assert!((c["freq_hz"].as_f64().unwrap() - 38.91).abs() < 0.4);
    assert!(c["states"].as_array().unwrap().len() >= 2);
}

#[test]
fn scenario_files_and_stdin_are_read_and_presets_listed() {
    let (code, out, err) =
        hvc(&["eig", "-"], Some(r#"{"mode": {"sync": "pll", "d_loop": "voltage", "q_loop": "voltage"}, "Zg": 0.3}"#));
    assert_eq!(code, 0, "{err}");
    assert!(json(&out)["states"].as_array().unwrap().iter().any(|s| s == "gv_q"));
    let (code, out, _) = hvc(&["presets"], None);
    assert_eq!(code, 0);
    let names: Vec<String> =
        json(&out)["presets"].as_array().unwrap().iter().map(|p| p["name"].as_str().unwrap().to_string()).collect();
    assert_eq!(names, ["paper-literal", "paper-demo", "hyb-pll-fig2"]);
}

#[test]
fn bad_input_exits_non_zero_with_one_line_naming_the_key_or_cause() {
    let cases: [(&[&str], Option<&str>, &str); 10] = [
        (&["eig", "-"], Some(r#"{"ctrl": {"kpq": 1}}"#), "kpq"),
        (&["eig", "-"], Some(r#"{"Zg": "big"}"#), "Zg"),
        (&["eig", "-"], Some(r#"{"filter": {"Lf": -0.003}}"#), "filter.Lf"),
        (&["eig", "-"], Some(r#"{"op": {"P": 2.0}}"#), "static transfer limit"),
        (&["eig", "-"], Some("not json"), "expected"),
        (&["eig", "/nonexistent/file.json"], None, "cannot read"),
        (&["eig", "--preset", "paper-fancy"], None, "preset"),
        (&["eig", "--preset", "paper-demo", "--mode", "GFX"], None, "--mode"),
        (&["sweep", "--preset", "paper-demo", "--zg", "0.2:nan:10"], None, "--zg"),
        (&["eig", "--preset", "paper-demo", "--bogus", "1"], None, "--bogus"),
    ];
    for (args, stdin, needle) in cases {
        let (code, out, err) = hvc(args, stdin);
        assert_ne!(code, 0, "{args:?} succeeded: {out}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: \"{err}\" lacks \"{needle}\"");
        assert!(out.is_empty());
    }
}

#[test]
fn network_files_and_presets_work_through_every_network_command() {
    let net = hvc::model::network::presets::network_preset("net-feeder").unwrap().to_json();
    // eig reads a network from stdin too, with participation by device.
    let (code, out, err) = hvc(&["eig", "-"], Some(&net));
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    let n = v["states"].as_array().unwrap().len();
    assert_eq!(v["eigenvalues"].as_array().unwrap().len(), n);
    assert_eq!(v["stable"], serde_json::json!(true));
    let by_dev: f64 = v["participation_by_device"].as_array().unwrap().iter().map(|p| p[1].as_f64().unwrap()).sum();
    assert!((by_dev - 1.0).abs() < 1e-9);
    // The critical GFM rating, and the same through a single call of sweep.
    let (code, out, err) =
        hvc(&["critical", "--preset", "net-feeder", "--param", "devices.gfm.S", "--from", "200", "--to", "3000"], None);
    assert_eq!(code, 0, "{err}");
    let c = &json(&out)["critical"];
    assert!((c["value"].as_f64().unwrap() - 844.4).abs() < 1.0, "{c}");
    assert_eq!(c["participation_by_device"][0][0], "gfm");
    let (code, out, _) = hvc(
        &["sweep", "--preset", "net-feeder", "--param", "devices.gfm.S", "--from", "500", "--to", "1500", "--n", "11"],
        None,
    );
    assert_eq!(code, 0);
    assert_eq!(json(&out)["points"].as_array().unwrap().len(), 11);
    // Device and rest admittance at a bus, GNC there, and a run.
    let (code, out, err) =
        hvc(&["admittance", "--preset", "net-feeder", "--bus", "B1", "--rest", "B1", "--freq", "1,10"], None);
    assert_eq!(code, 0, "{err}");
    let p = &json(&out)["points"][1];
    assert!(p["device"]["y_plus_pu"].is_array() && p["rest"]["y_plus_pu"].is_array());
    let (code, out, err) = hvc(&["gnc", "--preset", "net-feeder", "--bus", "B2"], None);
    assert_eq!(code, 0, "{err}");
    assert_eq!(json(&out)["agree"], serde_json::json!(true));
    let (code, out, err) =
        hvc(&["sim", "--preset", "net-feeder", "--param", "devices.gfm.S", "--to", "250", "--T", "4"], None);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    assert!(v["report"]["diverged"]["device"].is_string(), "{v}");
}

#[test]
fn a_single_device_file_takes_any_parameter_path() {
    let (code, out, err) = hvc(
        &["critical", "--preset", "paper-demo", "--mode", "GFL", "--param", "Zg", "--from", "0.2", "--to", "0.9"],
        None,
    );
    assert_eq!(code, 0, "{err}");
    let c = &json(&out)["critical"];
    assert_eq!(json(&out)["param"], "lines.line.Zg");
    assert!((c["value"].as_f64().unwrap() - 0.7436).abs() < 2e-4, "{c}");
}

#[test]
fn network_errors_are_one_line_naming_the_key() {
    let cases = [
        (
            r#"{"devices": [{"name": "a", "bus": "b", "mode": "GFL"}], "lines": [{"name": "l", "from": "b", "to": "B9", "Zg": 0.5}]}"#,
            "lines.l.to: unknown bus \"B9\"",
        ),
        (
            r#"{"devices": [{"name": "a", "bus": "b", "mode": "GFL"}, {"name": "a", "bus": "c", "mode": "GFM"}], "lines": []}"#,
            "duplicate device name",
        ),
        (
            r#"{"buses": [{"name": "F"}], "devices": [{"name": "a", "bus": "b", "mode": "GFL"}], "lines": [{"name": "l", "from": "b", "to": "F", "Zg": 0.5}]}"#,
            "buses.F.C",
        ),
        (
            r#"{"devices": [{"name": "a", "bus": "b", "mode": "GFL"}, {"name": "c", "bus": "d", "mode": "GFM"}], "lines": [{"name": "l", "from": "b", "to": "grid", "Zg": 0.5}]}"#,
            "no path to the grid bus",
        ),
        (
            r#"{"devices": [{"name": "a", "bus": "b", "mode": "GFL", "ctrl": {"dq": "amp"}}, {"name": "c", "bus": "d", "mode": "GFM"}], "lines": [{"name": "l", "from": "b", "to": "grid", "Zg": 0.5}, {"name": "m", "from": "d", "to": "grid", "Zg": 0.5}]}"#,
            "devices.c.ctrl.dq",
        ),
        (
            r#"{"devices": [{"name": "a", "bus": "b", "mode": "GFL", "ctrl": {"kpx": 1}}], "lines": []}"#,
            "devices[0].ctrl.kpx: unknown field `kpx`",
        ),
        (
            r#"{"devices": [{"name": "a", "bus": "b", "mode": "GFL", "op": {"P": 5}}], "lines": [{"name": "l", "from": "b", "to": "grid", "Zg": 0.9}]}"#,
            "no power-flow solution for a",
        ),
    ];
    for (text, want) in cases {
        let (code, _, err) = hvc(&["eig", "-"], Some(text));
        assert_eq!(code, 2, "{text}");
        assert!(err.contains(want) && err.trim().lines().count() == 1, "{want}: {err}");
    }
}

#[test]
fn map_gives_a_grid_of_max_re_with_infeasible_cells_marked() {
    let (code, out, err) =
        hvc(&["map", "--preset", "paper-demo", "--mode", "GFM", "--x", "Zg:0.1:0.8:8", "--y", "op.P:0.2:1.2:3"], None);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    assert_eq!(v["x"].as_array().unwrap().len(), 8);
    assert_eq!(v["max_re"].as_array().unwrap().len(), 3);
    assert_eq!(v["x_param"], "lines.line.Zg");
    assert!(v["max_re"][2][7].is_null() && v["feasible"][2][7] == serde_json::json!(false));
    let (code, _, err) = hvc(&["map", "--preset", "paper-demo", "--x", "Zg:0.1:0.8:8", "--y", "Zg:0.2:0.3:2"], None);
    assert_eq!(code, 2);
    assert!(err.contains("two different"), "{err}");
}
