//! `hvc presets --export NAME` writes a preset as an editable file that
//! every command reads back as the preset, and the files in
//! examples/files/ run: a single device, a network and a SimplusGT case.
#![cfg(not(target_arch = "wasm32"))]

use serde_json::Value;

fn run(args: &[&str]) -> Value {
    let argv: Vec<String> = args[1..].iter().map(|s| s.to_string()).collect();
    hvc::cli::run(args[0], &argv).unwrap_or_else(|e| panic!("{args:?}: {e}"))
}

fn example(name: &str) -> String {
    format!("{}/examples/files/{name}", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn an_exported_preset_reads_back_as_the_preset() {
    let dir = std::env::temp_dir().join(format!("hvc-export-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, mode) in [("paper-demo", Some("GFM")), ("paper-literal", None), ("net-ring", None)] {
        let out = dir.join(format!("{name}.json"));
        let out = out.to_str().unwrap();
        let mut export = vec!["presets", "--export", name, "--out", out];
        let mut preset = vec!["eig", "--preset", name];
        if let Some(m) = mode {
            export.extend(["--mode", m]);
            preset.extend(["--mode", m]);
        }
        assert_eq!(run(&export)["out"], out);
        // On stdout, the same file.
        let stdout = run(&export[..3]);
        let written: Value = serde_json::from_str(&std::fs::read_to_string(out).unwrap()).unwrap();
        if mode.is_none() {
            assert_eq!(stdout, written, "{name}");
        }
        let (from_file, from_preset) = (run(&["eig", out]), run(&preset));
        assert_eq!(from_file["eigenvalues"], from_preset["eigenvalues"], "{name}");
        assert_eq!(from_file["states"], from_preset["states"], "{name}");
    }
    let e = hvc::cli::run("presets", &["--export".into(), "net-ring".into(), "--mode".into(), "GFL".into()]);
    assert!(e.unwrap_err().to_string().contains("--mode does not apply"));
    let e = hvc::cli::run("presets", &["--export".into(), "no-such-preset".into()]);
    assert!(e.unwrap_err().to_string().contains("no-such-preset"));
}

#[test]
fn the_example_files_are_the_exported_presets_they_claim_to_be() {
    for (file, export) in [
        ("single-gfl.json", ["presets", "--export", "paper-demo", "--mode", "GFL"].as_slice()),
        ("network-feeder.json", ["presets", "--export", "net-feeder"].as_slice()),
    ] {
        let text = std::fs::read_to_string(example(file)).unwrap();
        assert_eq!(
            serde_json::from_str::<Value>(&text).unwrap(),
            run(export),
            "{file}: re-export it (examples/files/README.md)"
        );
    }
}

#[test]
fn the_single_device_example_runs_and_finds_the_gfl_boundary() {
    let f = example("single-gfl.json");
    assert_eq!(run(&["eig", &f])["stable"], Value::Bool(true));
    let c = run(&["critical", &f, "--zg", "0.2:0.9"]);
    assert!((c["critical"]["zg"].as_f64().unwrap() - 0.7436).abs() < 2e-4, "{c}");
}

#[test]
fn the_network_example_runs_its_own_step() {
    let f = example("network-feeder.json");
    let e = run(&["eig", &f]);
    assert_eq!(e["network"], Value::Bool(true));
    assert_eq!(e["stable"], Value::Bool(true));
    let s = run(&["sim", &f, "--T", "2"]);
    assert_eq!(s["options"]["disturbance"]["path"], "lines.Lfeed.Zg");
    assert!(s["report"]["diverged"].is_null(), "{}", s["report"]["diverged"]);
}

#[test]
fn the_simplus_example_opens_as_the_network_it_converts_to() {
    let f = example("simplus-userdata.json");
    let direct = run(&["eig", &f]);
    let converted = std::env::temp_dir().join(format!("hvc-example-converted-{}.json", std::process::id()));
    let converted = converted.to_str().unwrap();
    run(&["convert", &f, "--out", converted]);
    let via = run(&["eig", converted]);
    assert_eq!(direct["eigenvalues"], via["eigenvalues"]);
    assert!(direct["eigenvalues"].as_array().unwrap().len() > 20, "two SGs, a GFM and a GFL");
    assert!(direct["stable"].is_boolean());
    // SimplusGT's default case is the simplus-4bus preset.
    assert_eq!(direct["eigenvalues"], run(&["eig", "--preset", "simplus-4bus"])["eigenvalues"]);
}
