//! `hvc sim`'s diagnostics: no oscillation fit on a diverged trace, the
//! pencil checked against the FFT, the rightmost oscillatory linear mode,
//! every Hz labelled dq-frame, and bus voltages outside 0.9-1.1 pu flagged.
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::oscillation::{Dominant, OscillationReport};
use hvc::analysis::timedomain::pencil_fft_disagreement;
use serde_json::Value;
use std::f64::consts::PI;

fn sim(args: &[&str]) -> Value {
    let argv: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    hvc::cli::run("sim", &argv).unwrap_or_else(|e| panic!("sim {args:?}: {e}"))
}

fn warnings(v: &Value) -> Vec<String> {
    v["warnings"].as_array().unwrap_or_else(|| panic!("no warnings list: {v}")).iter().map(|w| w.to_string()).collect()
}

#[test]
fn a_diverged_network_run_prints_no_oscillation_fit() {
    let v = sim(&["--preset", "net-feeder", "--param", "devices.gfm.S", "--to", "250", "--T", "4"]);
    let r = &v["report"];
    assert!(r["diverged"].is_object(), "{r}");
    assert!(r["oscillation_fit"].as_str().unwrap().starts_with("withheld"), "{}", r["oscillation_fit"]);
    for d in r["oscillations"].as_array().unwrap() {
        let o = &d["oscillation"];
        assert!(o["dominant"].is_null() && o["fft_peak_hz"].is_null(), "{d}");
        assert_eq!(o["modes"].as_array().unwrap().len(), 0, "{d}");
    }
}

#[test]
fn a_settling_run_keeps_its_fit_and_labels_every_hz_dq_frame() {
    let v = sim(&["--preset", "paper-demo", "--mode", "HYB_DROOP", "--T", "1.5"]);
    assert!(v["frequency_frame"].as_str().unwrap().starts_with("dq"), "{v}");
    assert!(v["oscillation_fit"].as_str().unwrap().starts_with("fitted"));
    let f = v["dominant"]["freq_hz"].as_f64().unwrap();
    assert_eq!(v["dominant"]["f_dq_hz"].as_f64(), Some(f));
    assert_eq!(v["fft_peak_f_dq_hz"], v["fft_peak_hz"]);
    assert!(v["fft_peak_hz"].is_number());

    let n = sim(&["--preset", "net-feeder", "--T", "1.5"]);
    let o = &n["report"]["oscillations"][0]["oscillation"];
    assert_eq!(o["dominant"]["f_dq_hz"], o["dominant"]["freq_hz"], "{o}");
    assert!(o["dominant"]["f_dq_hz"].as_f64().unwrap() > 1.0, "{o}");
    assert_eq!(o["fft_peak_f_dq_hz"], o["fft_peak_hz"]);
    for m in o["modes"].as_array().unwrap() {
        assert_eq!(m["f_dq_hz"], m["freq_hz"], "{m}");
    }
    // The pencil and the FFT agree on this clean ringing: no warning.
    assert_eq!(warnings(&n), Vec::<String>::new());
}

#[test]
fn the_linear_prediction_names_the_rightmost_oscillatory_mode_beside_the_rightmost_pole() {
    let n = sim(&["--preset", "net-feeder", "--T", "1.5"]);
    let r = &n["report"];
    let right = r["linear_rightmost"].as_array().unwrap();
    let osc = r["linear_rightmost_oscillatory"].as_array().unwrap();
    let (re, im) = (osc[0].as_f64().unwrap(), osc[1].as_f64().unwrap());
    assert!(im > 2.0 * PI * 0.05, "{osc:?}");
    assert!(re <= right[0].as_f64().unwrap() + 1e-12, "oscillatory {osc:?} right of the rightmost {right:?}");
    let f = r["linear_rightmost_oscillatory_f_dq_hz"].as_f64().unwrap();
    assert!((f - im / (2.0 * PI)).abs() < 1e-9, "{f} vs {im}");
    // The measured ringing is that mode.
    let fit = r["oscillations"][0]["oscillation"]["dominant"]["f_dq_hz"].as_f64().unwrap();
    assert!((fit - f).abs() < 0.02 * f, "fit {fit} Hz vs linear {f} Hz");

    let s = sim(&["--preset", "paper-demo", "--mode", "HYB_DROOP", "--T", "1.5"]);
    let l = &s["linear_prediction"];
    assert_eq!(l["rightmost_oscillatory"], l["least_damped_oscillatory"], "{l}");
    assert_eq!(l["rightmost_oscillatory_f_dq_hz"], l["freq_hz"], "{l}");
    assert!(l["rightmost_is_real"].is_boolean(), "{l}");
}

#[test]
fn bus_voltages_outside_the_band_are_flagged() {
    let file = std::env::temp_dir().join(format!("hvc_sim_low_v_{}.json", std::process::id()));
    let exported = hvc::cli::run("presets", &["--export".to_string(), "net-feeder".to_string()]).unwrap();
    let mut spec = exported;
    spec["grid"]["V"] = serde_json::json!(0.85);
    std::fs::write(&file, spec.to_string()).unwrap();
    let v = sim(&[file.to_str().unwrap(), "--T", "1.2"]);
    std::fs::remove_file(&file).ok();
    let w = warnings(&v);
    for bus in ["B0", "B1", "B2"] {
        assert!(w.iter().any(|w| w.contains(&format!("bus {bus}:")) && w.contains("outside 0.9-1.1 pu")), "{w:?}");
    }
    // The infinite bus itself sits at 0.85 pu too.
    assert!(w.iter().any(|w| w.contains("bus grid:")), "{w:?}");
}

fn reading(pencil: Option<f64>, fft: Option<f64>) -> OscillationReport {
    OscillationReport {
        dominant: pencil.map(|freq_hz| Dominant {
            freq_hz,
            sigma: -1.0,
            grows: false,
            damping: 0.01,
            amplitude: 1.0,
            energy_share: 1.0,
        }),
        fft_peak_hz: fft,
        modes: vec![],
        pencil_rate_hz: 1000.0,
        window: [0.0, 1.0],
        noise_floor: 1e-9,
        below_noise: false,
    }
}

#[test]
fn the_pencil_and_the_fft_disagree_beyond_ten_percent_only() {
    assert_eq!(pencil_fft_disagreement(&reading(Some(20.0), Some(21.0))), None);
    assert_eq!(pencil_fft_disagreement(&reading(Some(20.0), Some(25.0))), Some([20.0, 25.0]));
    assert_eq!(pencil_fft_disagreement(&reading(Some(30.0), Some(20.0))), Some([30.0, 20.0]));
    assert_eq!(pencil_fft_disagreement(&reading(None, Some(20.0))), None);
    assert_eq!(pencil_fft_disagreement(&reading(Some(20.0), None)), None);
}

#[test]
fn an_undisturbed_run_reports_no_oscillation_above_numerical_noise() {
    // paper-demo GFL with its grid "step" 0.7 -> 0.7 pu: nothing happens,
    // and the round-off (~1e-16 pu) is not a growing mode.
    let v = sim(&["--preset", "paper-demo", "--mode", "GFL", "--zg", "0.7", "--zg-to", "0.7", "--T", "1.5"]);
    assert!(v["dominant"].is_null() && v["fft_peak_hz"].is_null(), "{}", v["dominant"]);
    assert!(v["fitted_modes"].as_array().unwrap().is_empty(), "{}", v["fitted_modes"]);
    assert!(v["oscillation_fit"].as_str().unwrap().starts_with("no oscillation above numerical noise"), "{v}");
    // A real step keeps its fit.
    let s = sim(&["--preset", "paper-demo", "--mode", "GFL", "--zg", "0.7", "--zg-to", "0.71", "--T", "1.5"]);
    assert!(s["dominant"]["freq_hz"].as_f64().unwrap() > 1.0, "{}", s["dominant"]);
    assert!(s["oscillation_fit"].as_str().unwrap().starts_with("fitted"));
}

#[test]
fn on_a_terminal_sim_prints_its_operating_points_with_their_bases_and_line_ends() {
    let args = ["--preset", "net-feeder", "--T", "1.2"];
    let argv: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    let mut out = Vec::new();
    hvc::cli::run_to_output("sim", &argv, &mut out, true).unwrap();
    let text = String::from_utf8(out).unwrap();
    let v = sim(&args);
    assert!(text.starts_with("network run: lines.Lfeed.Zg -> 0.75 at t = 1.000 s"), "{text}");
    for when in ["before", "after"] {
        let head = format!(
            "operating point {when} the step (buses and lines pu of the system base 1500 VA; devices pu of their own rating):"
        );
        assert!(text.contains(&head), "{head} not in\n{text}");
    }
    assert!(text.contains("pu of its S = 1000 VA (design scaled from S_ref = 1500 VA)"), "{text}");
    // The feeder after the step, at both ends with its loss, as the JSON has it.
    let feed = v["report"]["after"]["lines"].as_array().unwrap().iter().find(|l| l["name"] == "Lfeed").unwrap().clone();
    let line = format!(
        "line Lfeed B0 -> grid: into it P = {:.4} at B0, {:.4} at grid",
        feed["p_from"].as_f64().unwrap(),
        feed["p_to"].as_f64().unwrap()
    );
    let after = text.split("operating point after the step").nth(1).unwrap();
    assert!(after.contains(&line), "{line} not in\n{after}");
    let osc = format!(
        "oscillation of gfl.P: f = {:.2} Hz (dq frame)",
        v["report"]["oscillations"][0]["oscillation"]["dominant"]["freq_hz"].as_f64().unwrap()
    );
    assert!(text.contains(&osc), "{osc} not in\n{text}");
}
