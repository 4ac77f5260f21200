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
    let (code, out, err) = hvc(&["sweep", "--preset", "paper-demo", "--mode", "GFM", "--zg", "0.2:0.14:31"], None);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    let pts = v["points"].as_array().unwrap();
    assert_eq!(pts.len(), 31);
    assert!((pts[0]["zg"].as_f64().unwrap() - 0.2).abs() < 1e-12);
    assert!((pts[30]["zg"].as_f64().unwrap() - 0.14).abs() < 1e-12);
    assert_eq!(v["branches"][0].as_array().unwrap().len(), 31);
    assert!((v["critical"]["zg"].as_f64().unwrap() - 0.145).abs() < 2e-3);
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
