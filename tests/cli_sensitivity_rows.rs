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
    let all = params(&sens(&["--preset", "paper-demo", "--mode", "GFM", "--top", "1"]));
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
