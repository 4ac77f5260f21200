//! `hvc help CMD` and `hvc CMD --help`: every option the parser accepts is
//! in the help, and nothing else; and a command-line step of `hvc sim`
//! happens before the end of the run.
#![cfg(not(target_arch = "wasm32"))]

use hvc::cli::commands::COMMANDS;
use hvc::cli::help::help_text;
use std::collections::BTreeSet;
use std::process::Command;

fn argv(args: &[&str]) -> Vec<String> {
    args.iter().map(|s| s.to_string()).collect()
}

/// The `--options` of a help text's options section.
fn options_in_help(text: &str) -> BTreeSet<String> {
    let section = text.split("\noptions:\n").nth(1).unwrap_or("").split("\nexample:").next().unwrap();
    section
        .lines()
        .filter_map(|l| l.trim_start().strip_prefix("--"))
        .map(|l| l.split_whitespace().next().unwrap().to_string())
        .collect()
}

/// The options a command's parser accepts, as its error for an unknown
/// option lists them.
fn options_the_parser_accepts(command: &str) -> BTreeSet<String> {
    let err = hvc::cli::run(command, &argv(&["--no-such-option-at-all"])).unwrap_err().to_string();
    let list = err.split("this command takes: ").nth(1).unwrap_or_else(|| panic!("{command}: {err}"));
    list.trim_end_matches(')')
        .split(", ")
        .filter(|s| !s.is_empty())
        .map(|s| s.trim_start_matches("--").to_string())
        .collect()
}

#[test]
fn every_commands_help_lists_exactly_the_options_its_parser_accepts() {
    for c in COMMANDS {
        let text = hvc::cli::help_request(&argv(&["help", c.name])).unwrap().unwrap();
        assert_eq!(text, help_text(c));
        let listed = options_in_help(&text);
        if c.options.is_empty() {
            assert!(text.contains("options: none"), "{}", c.name);
            assert!(hvc::cli::run(c.name, &argv(&["--no-such-option-at-all"])).is_err());
            continue;
        }
        assert_eq!(listed, options_the_parser_accepts(c.name), "{}", c.name);
        // The example is a command line of this command using listed options.
        let example = text.split("\nexample:\n").nth(1).unwrap().trim();
        assert!(example.starts_with(&format!("hvc {} ", c.name)) || example == format!("hvc {}", c.name), "{example}");
        for word in example.split_whitespace().filter_map(|w| w.strip_prefix("--")) {
            assert!(listed.contains(word), "{}: the example's --{word} is not an option", c.name);
        }
    }
}

#[test]
fn sim_help_names_the_step_options_the_issue_found_missing() {
    let out = Command::new(env!("CARGO_BIN_EXE_hvc")).args(["sim", "--help"]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    for opt in ["--trip LINE", "--t-step S", "--param PATH", "--to V", "--T S", "--csv OUT"] {
        assert!(text.contains(opt), "{opt} missing from:\n{text}");
    }
    let out = Command::new(env!("CARGO_BIN_EXE_hvc")).args(["help", "admittance"]).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success() && text.contains("--bus B") && text.contains("--rest B"), "{text}");
    let out = Command::new(env!("CARGO_BIN_EXE_hvc")).args(["help", "nosuch"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("commands: eig, sweep"));
}

/// net-feeder's network file without its `step` block.
/// Each test writes its own file (tests run in parallel threads of one process).
fn feeder_without_step(test: &str) -> String {
    let mut spec = hvc::model::network::presets::network_preset("net-feeder").unwrap();
    spec.step = None;
    let path = std::env::temp_dir().join(format!("hvc-cli-help-feeder-{test}-{}.json", std::process::id()));
    std::fs::write(&path, spec.to_json()).unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn a_command_line_step_on_a_file_without_a_step_block_happens_at_one_second() {
    let file = feeder_without_step("t1");
    // A GFM unit of 250 VA cannot hold the feeder: the run after the step diverges.
    let v = hvc::cli::run("sim", &argv(&[&file, "--param", "devices.gfm.S", "--to", "250", "--T", "3"])).unwrap();
    assert_eq!(v["options"]["t_step"], serde_json::json!(1.0), "{}", v["options"]);
    assert!(v["report"]["diverged"]["t"].as_f64().unwrap() > 1.0, "{}", v["report"]["diverged"]);
}

#[test]
fn a_step_at_or_after_the_end_of_the_run_is_refused() {
    let file = feeder_without_step("t2");
    for extra in [&["--t-step", "3"][..], &["--t-step", "4"][..], &["--T", "0.5"][..]] {
        let mut a = vec![file.as_str(), "--trip", "L1", "--T", "3"];
        a.extend_from_slice(extra);
        let err = hvc::cli::run("sim", &argv(&a)).unwrap_err().to_string();
        assert!(err.contains("at or after the end of the run"), "{a:?}: {err}");
    }
    let err = hvc::cli::run("sim", &argv(&["--preset", "paper-demo", "--t-step", "3"])).unwrap_err().to_string();
    assert!(err.contains("at or after the end of the run"), "{err}");
}

fn hvc_out(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_hvc")).args(args).output().unwrap();
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8_lossy(&out.stdout).into()
}

#[test]
fn the_text_summary_names_stability_and_the_rightmost_and_least_damped_modes_as_the_json_does() {
    let args = ["eig", "--preset", "net-feeder"];
    // Not a terminal: JSON, as every script expects.
    let v: serde_json::Value = serde_json::from_str(&hvc_out(&args)).unwrap();
    let text = hvc_out(&[&args[..], &["--text"]].concat());
    assert!(text.starts_with("network: stable"), "{text}");
    let rightmost = format!("f = {:.2} Hz (dq frame)", v["modes"][0]["freq_hz"].as_f64().unwrap());
    let line = text.lines().find(|l| l.starts_with("rightmost mode")).unwrap();
    assert!(line.contains(&rightmost) && line.contains("led by gfm"), "{line} lacks {rightmost}");
    assert!(text.lines().any(|l| l.starts_with("least-damped oscillatory mode")), "{text}");
    // --json gives JSON whatever the output is.
    assert!(serde_json::from_str::<serde_json::Value>(&hvc_out(&[&args[..], &["--json"]].concat())).is_ok());
    let text = hvc_out(&["critical", "--preset", "paper-demo", "--mode", "HYB_PLL", "--zg", "0.2:0.9", "--text"]);
    assert!(text.starts_with("over Zg (pu): stable throughout"), "{text}");
    let text = hvc_out(&["eig", "--preset", "paper-demo", "--mode", "GFL", "--zg", "0.8", "--text"]);
    assert!(text.starts_with("single device: UNSTABLE"), "{text}");
}
