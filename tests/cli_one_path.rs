//! One CLI path per command: the single device and its one-device network
//! (`--bus`, `--param` on a single-device file) answer the same question the
//! same way, and what one kind of input takes the other takes too.
#![cfg(not(target_arch = "wasm32"))]

use serde_json::Value;

fn hvc(args: &[&str]) -> Value {
    let argv: Vec<String> = args[1..].iter().map(|s| s.to_string()).collect();
    hvc::cli::run(args[0], &argv).unwrap_or_else(|e| panic!("{args:?}: {e}"))
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

#[test]
fn the_device_admittance_at_the_pcc_equals_the_one_device_network_cut_at_its_bus() {
    let single = hvc(&["admittance", "--preset", "paper-demo", "--mode", "GFL", "--freq", "1,10,100"]);
    let net = hvc(&["admittance", "--preset", "paper-demo", "--mode", "GFL", "--freq", "1,10,100", "--bus", "pcc"]);
    for (a, b) in single["points"].as_array().unwrap().iter().zip(net["points"].as_array().unwrap()) {
        for k in 0..2 {
            let (ya, yb) = (num(&a["y_plus_pu"][k]), num(&b["device"]["y_plus_pu"][k]));
            assert!((ya - yb).abs() < 1e-9 * (1.0 + ya.abs()), "{} Hz: {ya} vs {yb}", a["f_hz"]);
        }
    }
}

#[test]
fn mirror_adds_the_negative_frequencies_of_a_network_as_of_a_single_device() {
    // The network's default grid used to ignore --mirror.
    for args in [
        vec!["admittance", "--preset", "paper-demo", "--mirror"],
        vec!["admittance", "--preset", "net-feeder", "--bus", "B1", "--mirror"],
    ] {
        let pts = hvc(&args)["points"].as_array().unwrap().clone();
        assert_eq!(pts.len(), 800, "{args:?}");
        assert_eq!(num(&pts[0]["f_hz"]), -num(&pts[799]["f_hz"]), "{args:?}");
        assert!(num(&pts[0]["f_hz"]) < 0.0 && num(&pts[400]["f_hz"]) > 0.0, "{args:?}");
    }
}

#[test]
fn gnc_at_the_pcc_and_at_the_one_device_networks_bus_count_the_same_poles() {
    for zg in ["0.7", "0.8"] {
        let mut sc = hvc::model::presets::preset("paper-demo", hvc::model::Mode::GFL).unwrap();
        sc.zg = zg.parse().unwrap();
        let text = serde_json::to_string(&sc).unwrap();
        let path = std::env::temp_dir().join(format!("hvc-one-path-gnc-{zg}.json"));
        std::fs::write(&path, text).unwrap();
        let file = path.to_str().unwrap();
        let single = hvc(&["gnc", file, "--no-loci"]);
        let net = hvc(&["gnc", file, "--bus", "pcc"]);
        for key in ["P", "N", "Z", "stable"] {
            assert_eq!(single["gnc"][key], net["gnc"][key], "Zg {zg}: {key}");
        }
        assert_eq!(single["eigen"], net["eigen"], "Zg {zg}");
        assert_eq!(single["agree"], Value::Bool(true));
        // 0.8 pu is past the GFL boundary (0.7436 pu).
        assert_eq!(single["gnc"]["stable"], Value::Bool(zg == "0.7"));
        let _ = std::fs::remove_file(&path);
    }
}

#[test]
fn a_zg_sweep_and_the_path_sweep_of_lines_line_zg_find_one_boundary() {
    let zg = hvc(&["sweep", "--preset", "paper-demo", "--mode", "GFL", "--zg", "0.6:0.9:31"]);
    let path = hvc(&[
        "sweep",
        "--preset",
        "paper-demo",
        "--mode",
        "GFL",
        "--param",
        "Zg",
        "--from",
        "0.6",
        "--to",
        "0.9",
        "--n",
        "31",
    ]);
    assert_eq!(path["param"], "lines.line.Zg");
    let (a, b) = (num(&zg["critical"]["zg"]), num(&path["critical"]["value"]));
    assert!((a - 0.7436).abs() < 2e-4 && (a - b).abs() < 1e-4, "{a} vs {b}");
    assert_eq!(zg["critical"]["loses_stability"], path["critical"]["loses_stability"]);
    for (p, q) in zg["points"].as_array().unwrap().iter().zip(path["points"].as_array().unwrap()) {
        assert_eq!(p["zg"], q["value"]);
        assert_eq!(p["eigenvalues"].as_array().unwrap().len(), q["eigenvalues"].as_array().unwrap().len());
    }
}
