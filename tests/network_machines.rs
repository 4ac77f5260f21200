//! Machines (SimplusGT's apparatus) in a network (MODEL.md section 13):
//! identities that need no reference. A ratio T = 1 is the plain line bit
//! for bit; moving the slack to another machine (at the solved flow's
//! voltage and angle) leaves the spectrum as it is; a synchronous machine
//! alone behind a line to an infinite bus swings at about a hertz and is
//! stable; the power flow is met; the file format refuses two slacks and a
//! slack beside a grid by name, and reads back what it writes.

use hvc::analysis::modal::spectrum;
use hvc::analysis::network::modal::{linearise_network, network_eigenvalues};
use hvc::model::error::{ModelError, NetworkProblem};
use hvc::model::network::powerflow::power_flow;
use hvc::model::network::presets::network_preset;
use hvc::model::network::{NetworkParams, NetworkSpec};
use num_complex::Complex64;

fn sorted(mut e: Vec<Complex64>) -> Vec<Complex64> {
    e.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    e
}

fn four_bus() -> NetworkSpec {
    network_preset("simplus-4bus").unwrap()
}

#[test]
fn a_ratio_of_one_is_the_line_without_a_ratio_bit_for_bit() {
    let with_one = four_bus().with_param("lines.L34.T", 1.0).unwrap();
    let mut without = four_bus();
    without.lines.iter_mut().for_each(|l| l.t = None);
    let a = linearise_network(&with_one).unwrap();
    let b = linearise_network(&without).unwrap();
    assert_eq!(a.x0, b.x0);
    assert_eq!(a.a_pu, b.a_pu);
    // And the 0.99 of the preset is not 1: the spectrum moves.
    let c = linearise_network(&four_bus()).unwrap();
    assert_ne!(a.a_pu, c.a_pu);
}

#[test]
fn the_slack_moved_to_bus_two_gives_the_same_eigenvalues() {
    let spec = four_bus();
    let np = NetworkParams::from_spec(&spec).unwrap();
    let pf = power_flow(&np).unwrap();
    let (b1, b2) = (np.bus_index("B1").unwrap(), np.bus_index("B2").unwrap());
    let s1 = pf.v[b1] * pf.i_inj[b1].conj();
    let moved = {
        let text = spec.to_json();
        let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
        let devs = v["devices"].as_array_mut().unwrap();
        devs[0]["op"] = serde_json::json!({"P": s1.re, "V": pf.v[b1].norm()});
        devs[1]["op"] = serde_json::json!({"V": pf.v[b2].norm(), "theta": pf.v[b2].arg().to_degrees()});
        NetworkSpec::from_json(&v.to_string()).unwrap()
    };
    assert_eq!(moved.slack().unwrap().name, "SG2");
    let a = sorted(network_eigenvalues(&spec).unwrap());
    let b = sorted(network_eigenvalues(&moved).unwrap());
    assert_eq!(a.len(), 44);
    assert_eq!(b.len(), 44);
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).norm() <= 1e-7 * (1.0 + x.norm()), "{x} vs {y}");
    }
    let sp = spectrum(&linearise_network(&moved).unwrap()).unwrap();
    assert!(sp.reference.is_some());
}

const SG_ON_GRID: &str = r#"{
  "base": {"Vg": 1, "Vg_kind": "ll_rms", "Sbase": 1, "f0": 50},
  "grid": {"bus": "grid", "V": 1.0},
  "buses": [{"name": "B1", "G_pu": 0.1, "B_pu": 1e-5}],
  "devices": [{"name": "SG1", "bus": "B1", "kind": "SG", "op": {"P": 0.5, "Q": 0.1}}],
  "lines": [{"name": "L1", "from": "B1", "to": "grid", "Zg": 0.3, "Rg_pu": 0.01}]
}"#;

#[test]
fn a_machine_alone_behind_a_line_to_an_infinite_bus_swings_near_a_hertz_and_is_stable() {
    let spec = NetworkSpec::from_json(SG_ON_GRID).unwrap();
    let lin = linearise_network(&spec).unwrap();
    assert_eq!(lin.system.n, 8, "4 machine, 2 bus, 2 line states");
    let sp = spectrum(&lin).unwrap();
    assert_eq!(sp.reference, None, "the infinite bus holds the frame");
    assert!(sp.stable());
    // The swing mode: the slowest oscillation, 0.5-5 Hz, lightly damped.
    let swing = sp.eigenvalues.iter().filter(|l| l.im > 1.0).min_by(|a, b| a.im.total_cmp(&b.im)).unwrap();
    let hz = swing.im / (2.0 * std::f64::consts::PI);
    assert!((0.5..5.0).contains(&hz), "swing at {hz} Hz");
    assert!(swing.re < 0.0 && -swing.re / swing.norm() < 0.2, "damping of {swing}");
    // Every other oscillation is a 50 Hz network mode of the frame.
    for l in sp.eigenvalues.iter().filter(|l| l.im > 1.0 && *l != swing) {
        let f = l.im / (2.0 * std::f64::consts::PI);
        assert!((f - 50.0).abs() < 1.0, "{l}");
    }
}

#[test]
fn the_power_flow_is_met_and_the_operating_point_is_an_equilibrium() {
    let lin = linearise_network(&four_bus()).unwrap();
    assert!(lin.op.mismatch <= 1e-12, "mismatch {}", lin.op.mismatch);
    assert!(lin.op.residual <= 1e-9, "residual {}", lin.op.residual);
    // The PV machines and the GFM hold 1 pu; the slack its angle 0.
    for b in &lin.op.buses {
        if ["B1", "B2", "B3"].contains(&b.name.as_str()) {
            assert!((b.v - 1.0).abs() < 1e-12, "{} at {}", b.name, b.v);
        }
    }
    assert_eq!(lin.op.buses.iter().find(|b| b.name == "B1").unwrap().angle, 0.0);
    // Bus 4 delivers P 0.5 and Q -0.2 into the network (its own and the
    // machine's): S = v conj(i_inj) = 0.5 - 0.2 j minus nothing else.
    let np = NetworkParams::from_spec(&four_bus()).unwrap();
    let pf = power_flow(&np).unwrap();
    let b4 = np.bus_index("B4").unwrap();
    let s4 = pf.v[b4] * pf.i_inj[b4].conj();
    assert!((s4 - Complex64::new(0.5, -0.2)).norm() < 1e-12, "{s4}");
}

fn network_problem(e: ModelError) -> (String, NetworkProblem) {
    match e {
        ModelError::Network { key, problem } => (key, problem),
        other => panic!("expected a network error, got {other:?}"),
    }
}

#[test]
fn two_slacks_are_refused_naming_both() {
    let mut v: serde_json::Value = serde_json::from_str(&four_bus().to_json()).unwrap();
    v["devices"][1]["op"] = serde_json::json!({"V": 1.0, "theta": 0.0});
    let e = NetworkSpec::from_json(&v.to_string()).unwrap_err();
    let msg = e.to_string();
    let (key, p) = network_problem(e);
    assert_eq!(p, NetworkProblem::TwoSlacks { first: "SG1".into(), second: "SG2".into() });
    assert_eq!(key, "devices.SG2.op");
    assert!(msg.contains("SG1") && msg.contains("SG2"), "{msg}");
}

#[test]
fn a_slack_beside_an_infinite_bus_is_refused_naming_both() {
    let mut v: serde_json::Value = serde_json::from_str(&four_bus().to_json()).unwrap();
    v["grid"] = serde_json::json!({"bus": "G0", "V": 1.0});
    let e = NetworkSpec::from_json(&v.to_string()).unwrap_err();
    let msg = e.to_string();
    let (key, p) = network_problem(e);
    assert_eq!(key, "grid");
    assert_eq!(p, NetworkProblem::GridWithSlack { grid: "G0".into(), slack: "SG1".into() });
    assert!(msg.contains("G0") && msg.contains("SG1"), "{msg}");
}

#[test]
fn the_four_bus_file_reads_back_what_it_writes_and_omits_the_grid() {
    let spec = four_bus();
    let text = spec.to_json();
    assert!(!text.contains("\"grid\""), "no infinite bus in the file");
    assert!(text.contains("\"kind\": \"SGT_GFM\"") && text.contains("\"B_pu\"") && text.contains("\"T\": 0.99"));
    assert_eq!(NetworkSpec::from_json(&text).unwrap(), spec);
}

#[test]
fn a_kind_block_refuses_inverter_keys_and_unknown_kinds_by_path() {
    let mut v: serde_json::Value = serde_json::from_str(&four_bus().to_json()).unwrap();
    v["devices"][2]["ctrl"] = serde_json::json!({});
    let (key, p) = network_problem(NetworkSpec::from_json(&v.to_string()).unwrap_err());
    assert_eq!(key, "devices[2].ctrl");
    assert!(matches!(p, NetworkProblem::NotAKindKey { kind: "SGT_GFM", .. }));
    let mut v: serde_json::Value = serde_json::from_str(&four_bus().to_json()).unwrap();
    v["devices"][0]["kind"] = serde_json::json!("SG6");
    let (key, p) = network_problem(NetworkSpec::from_json(&v.to_string()).unwrap_err());
    assert_eq!(key, "devices[0].kind");
    assert_eq!(p, NetworkProblem::UnknownKind { kind: "SG6".into() });
    // A machine's bus needs its shunt C.
    let mut v: serde_json::Value = serde_json::from_str(&four_bus().to_json()).unwrap();
    v["buses"][3] = serde_json::json!({"name": "B4", "G_pu": 0.05});
    let (key, p) = network_problem(NetworkSpec::from_json(&v.to_string()).unwrap_err());
    assert_eq!(key, "devices.GFL4.bus");
    assert!(matches!(p, NetworkProblem::MachineBusWithoutC { .. }));
}

#[test]
fn the_new_keys_are_parameter_paths_that_move_the_spectrum() {
    let spec = four_bus();
    let base = sorted(network_eigenvalues(&spec).unwrap());
    for (path, value) in [
        ("devices.SG1.J", 5.0),
        ("devices.GFM3.Dw", 0.08),
        ("devices.GFL4.fpll", 8.0),
        ("devices.SG2.op.P", 0.6),
        ("lines.L34.T", 0.97),
        ("buses.B1.G_pu", 0.5),
        ("buses.B2.B_pu", 2e-5),
    ] {
        assert!(spec.param_paths().contains(&path.to_string()), "{path} is listed");
        let before = spec.get_param(path).unwrap();
        assert_ne!(before, value);
        let moved = spec.with_param(path, value).unwrap();
        assert_eq!(moved.get_param(path).unwrap(), value);
        let e = sorted(network_eigenvalues(&moved).unwrap());
        assert_ne!(e, base, "{path} moves the eigenvalues");
    }
    let e = spec.with_param("devices.SG1.Dx", 1.0).unwrap_err();
    assert!(e.to_string().contains("J, D, wL, R"), "{e}");
}
