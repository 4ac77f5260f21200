//! `hvc sweep` on a terminal prints a summary read off its own JSON (the
//! points' stability, the runs of stable points, every crossing); piped or
//! with `--json` it streams the JSON as before.
#![cfg(not(target_arch = "wasm32"))]

use serde_json::Value;

fn printed(args: &[&str], terminal: bool) -> String {
    let argv: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    let mut out = Vec::new();
    hvc::cli::run_to_output("sweep", &argv, &mut out, terminal).unwrap_or_else(|e| panic!("{e}"));
    String::from_utf8(out).unwrap()
}

#[test]
fn a_zg_sweep_summary_gives_its_counts_its_stable_run_and_its_critical_value() {
    let args = ["--preset", "paper-demo", "--mode", "GFL", "--zg", "0.1:0.9:9"];
    let piped = printed(&args, false);
    let v: Value = serde_json::from_str(&piped).unwrap();
    let with_json: Vec<&str> = args.iter().copied().chain(["--json"]).collect();
    assert_eq!(printed(&with_json, true), piped, "--json on a terminal is not the JSON");
    let points = v["points"].as_array().unwrap();
    let stable = points.iter().filter(|p| p["stable"] == Value::Bool(true)).count();
    // GFL on paper-demo loses stability near Zg = 0.74 (the paper's case).
    assert!(0 < stable && stable < points.len(), "{v}");
    let zc = v["critical"]["zg"].as_f64().unwrap();
    let text = printed(&args, true);
    assert!(
        text.starts_with(&format!(
            "sweep of GFL over Zg (pu) from 0.1 to 0.9, 9 points: {stable} stable, {} unstable",
            points.len() - stable
        )),
        "{text}"
    );
    assert!(text.contains("stable at the points of Zg (pu) in 0.1..0.7\n"), "{text}");
    assert!(text.contains(&format!("loses stability at Zg (pu) = {zc:.5}")), "{text}");
}

#[test]
fn a_path_sweep_summary_lists_every_crossing_with_its_leading_devices() {
    let args = ["--preset", "net-ring", "--param", "lines.Lfeed.Zg", "--from", "0.05", "--to", "0.6", "--n", "12"];
    let v: Value = serde_json::from_str(&printed(&args, false)).unwrap();
    let crossings = v["crossings"].as_array().unwrap();
    assert!(!crossings.is_empty(), "{v}");
    let text = printed(&args, true);
    for c in crossings {
        let how = if c["loses_stability"] == Value::Bool(true) { "loses" } else { "regains" };
        let lead = c["participation_by_device"][0][0].as_str().unwrap();
        let line = format!("{how} stability at lines.Lfeed.Zg = {:.5}", c["value"].as_f64().unwrap());
        let l = text.lines().find(|l| l.starts_with(&line)).unwrap_or_else(|| panic!("{line} not in {text}"));
        assert!(l.contains(&format!("led by {lead}")), "{l}");
    }
}
