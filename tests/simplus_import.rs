//! SimplusGT's own case files (tests/fixtures/simplus/, README there):
//! the conversion into the network file (MODEL.md section 13), its
//! refusals (each names the item, its bus and what is supported), and
//! `hvc convert`.
// Native only: the wasm32 build runs the browser tests (web_canvas.rs).
#![cfg(not(target_arch = "wasm32"))]

use hvc::model::simplus::{convert, is_simplus, to_network, Note, SimplusProblem as S, ADDED_SHUNT_B_PU};
use hvc::model::ModelError;
use serde_json::{json, Value};
use std::path::PathBuf;

fn fixture_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/simplus").join(name)
}

fn fixture(name: &str) -> Value {
    let text = std::fs::read_to_string(fixture_path(name)).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn refused(v: &Value) -> (String, S, String) {
    match to_network(v) {
        Err(e @ ModelError::Simplus { .. }) => {
            let text = e.to_string();
            let ModelError::Simplus { item, problem } = e else { unreachable!() };
            (item, problem, text)
        }
        other => panic!("expected a SimplusGT refusal, got {other:?}"),
    }
}

/// A refusal's sentence names the item, the bus and what is supported.
fn assert_names(text: &str, item: &str, bus: &str) {
    assert!(text.starts_with(&format!("{item}: ")), "{text}");
    assert!(text.contains(bus), "{text}");
    assert!(text.contains("supported"), "{text}");
}

const W50: f64 = 2.0 * std::f64::consts::PI * 50.0;

#[test]
fn simplus_files_are_told_from_network_files_by_their_four_tables() {
    for f in ["UserData.json", "GfmInverterInfiniteBus.json", "refused/SgInfiniteBus_Type30.json"] {
        assert!(is_simplus(&fixture(f)), "{f}");
    }
    let network = to_network(&fixture("UserData.json")).unwrap();
    assert!(!is_simplus(&network));
    let mut three = fixture("UserData.json");
    three.as_object_mut().unwrap().remove("NetworkLine");
    assert!(!is_simplus(&three));
}

#[test]
fn the_default_case_becomes_the_four_bus_network_of_model_md_section_13() {
    let got = to_network(&fixture("UserData.json")).unwrap();
    let sg = |name: &str, bus: &str, op: Value| json!({"name": name, "bus": bus, "kind": "SG", "J": 3.5, "D": 1.0, "wL": 0.05, "R": 0.01, "op": op});
    let want = json!({
        "base": {"f0": 50.0, "Sbase": 1.0, "Vg": 1.0, "Vg_kind": "ll_rms"},
        "buses": [
            {"name": "B1", "G_pu": 0.6, "B_pu": 1e-5},
            {"name": "B2", "G_pu": 0.6, "B_pu": 1e-5},
            {"name": "B3", "G_pu": 0.75, "B_pu": 1e-5},
            {"name": "B4", "G_pu": 0.05, "B_pu": 1e-5},
        ],
        "devices": [
            sg("SG1", "B1", json!({"V": 1.0, "theta": 0.0})),
            sg("SG2", "B2", json!({"P": 0.5, "V": 1.0})),
            {"name": "GFM3", "bus": "B3", "kind": "SGT_GFM", "wLf": 0.05, "Rf": 0.01, "wCf": 0.02, "wLc": 0.01,
             "Rc": 0.002, "Xov": 0.01, "Dw": 0.05, "fdroop": 5.0, "fvdq": 300.0, "fidq": 600.0,
             "op": {"P": 0.5, "V": 1.0}},
            {"name": "GFL4", "bus": "B4", "kind": "SGT_GFL", "Vdc": 2.5, "Cdc": 1.25, "fvdc": 5.0, "wLf": 0.03,
             "R": 0.01, "fpll": 5.0, "ftau_pll": 300.0, "fidq": 600.0, "op": {"P": 0.5, "Q": -0.2}},
        ],
        "lines": [
            {"name": "L12", "from": "B1", "to": "B2", "Zg": 0.3, "Rg_pu": 0.01},
            {"name": "L23", "from": "B2", "to": "B3", "Zg": 0.3, "Rg_pu": 0.01},
            {"name": "L31", "from": "B3", "to": "B1", "Zg": 0.3, "Rg_pu": 0.01},
            {"name": "L34", "from": "B3", "to": "B4", "Zg": 0.3, "Rg_pu": 0.01, "T": 0.99},
        ],
    });
    assert_eq!(got, want);
}

#[test]
fn an_infinite_bus_apparatus_becomes_the_grid_at_its_voltage_and_frequency() {
    let sg = to_network(&fixture("SgInfiniteBus.json")).unwrap();
    assert_eq!(sg["base"]["f0"], json!(60.0));
    assert_eq!(sg["grid"], json!({"bus": "B1", "V": 0.995}));
    assert_eq!(sg["buses"], json!([{"name": "B2", "G_pu": 0.0, "B_pu": 1e-5}]), "no bus entry for the grid");
    assert_eq!(
        sg["devices"],
        json!([{"name": "SG2", "bus": "B2", "kind": "SG", "J": 3.5, "D": 10.0, "wL": 0.3, "R": 0.003,
                "op": {"P": 0.9, "Q": 0.3}}])
    );
    assert_eq!(sg["lines"], json!([{"name": "L12", "from": "B1", "to": "B2", "Zg": 0.65, "Rg_pu": 0.0}]));

    let gfm = to_network(&fixture("GfmInverterInfiniteBus.json")).unwrap();
    assert_eq!(gfm["grid"], json!({"bus": "B1", "V": 1.0}));
    assert_eq!(gfm["devices"][0]["name"], "GFM2");
    assert_eq!(gfm["devices"][0]["Xov"], json!(0.0), "a given 0 is not the default 0.01");
    assert_eq!(gfm["devices"][0]["op"], json!({"P": 0.0, "Q": 0.0001}));

    let gfl = to_network(&fixture("GflInverterInfiniteBus_Type10.json")).unwrap();
    let d = &gfl["devices"][0];
    assert_eq!((d["name"].clone(), d["kind"].clone()), (json!("GFL2"), json!("SGT_GFL")));
    for (k, v) in [("Vdc", 2.5), ("Cdc", 1.25), ("fvdc", 10.0), ("wLf", 0.05), ("R", 0.001), ("fpll", 10.0)] {
        assert_eq!(d[k], json!(v), "{k}");
    }
    assert_eq!((d["ftau_pll"].clone(), d["fidq"].clone()), (json!(300.0), json!(250.0)));
    assert_eq!(gfl["buses"], json!([{"name": "B2", "G_pu": 0.0, "B_pu": 0.02}]));

    // The published example is Type 11: no dc link, its dc keys dropped.
    let gfl = to_network(&fixture("GflInverterInfiniteBus.json")).unwrap();
    assert_eq!(
        gfl["devices"],
        json!([{"name": "GFL2", "bus": "B2", "kind": "SGT_GFL_NO_DC", "wLf": 0.05, "R": 0.001, "fpll": 10.0,
                "ftau_pll": 300.0, "fidq": 250.0, "op": gfl["devices"][0]["op"].clone()}])
    );
}

#[test]
fn a_missing_or_nan_parameter_takes_simplus_default_and_w0_must_be_the_base_frequency() {
    let mut v = fixture("UserData.json");
    let para = v["Apparatus"][2]["Para"].as_object_mut().unwrap();
    para.remove("Xov");
    para.insert("Dw".into(), json!("NaN"));
    para.insert("fdroop".into(), json!(2.0));
    let got = to_network(&v).unwrap();
    let gfm = &got["devices"][2];
    assert_eq!((gfm["Xov"].clone(), gfm["Dw"].clone(), gfm["fdroop"].clone()), (json!(0.01), json!(0.05), json!(2.0)));

    v["Apparatus"][2]["Para"]["w0"] = json!(2.0 * std::f64::consts::PI * 60.0);
    let (item, problem, text) = refused(&v);
    assert_eq!(item, "Apparatus[2].Para.w0");
    assert!(matches!(problem, S::FrequencyMismatch { bus: 3, w_base, .. } if (w_base - W50).abs() < 1e-9));
    assert_names(&text, &item, "bus 3");

    let mut v = fixture("UserData.json");
    v["Apparatus"][0]["Para"]["H"] = json!(3.0);
    let (item, problem, text) = refused(&v);
    assert_eq!(
        (item.as_str(), problem),
        ("Apparatus[0].Para.H", S::UnknownParameter { bus: 1, ty: 0, key: "H".into() })
    );
    assert!(text.contains("J, D, wL, R, w0"), "{text}");
}

#[test]
fn slack_angle_is_read_in_radians_and_written_in_degrees() {
    let mut v = fixture("UserData.json");
    v["Bus"][0]["Theta"] = json!(0.1);
    let got = to_network(&v).unwrap();
    assert_eq!(got["devices"][0]["op"], json!({"V": 1.0, "theta": 0.1_f64.to_degrees()}));
}

#[test]
fn a_load_at_a_slack_or_pv_bus_is_a_constant_impedance_at_its_set_voltage() {
    let mut v = fixture("UserData.json");
    v["Bus"][1]["Voltage"] = json!(1.02);
    v["Bus"][1]["PLi"] = json!(0.2);
    v["Bus"][1]["QLi"] = json!(-0.1);
    let got = to_network(&v).unwrap();
    let b2 = &got["buses"][1];
    let v2 = 1.02 * 1.02;
    assert_eq!(b2["name"], "B2");
    assert_eq!(b2["G_pu"], json!(0.6 + 0.2 / v2));
    assert_eq!(b2["B_pu"], json!(1e-5 + 0.1 / v2));
    // The device still makes PGi at its bus: the load is the shunt's.
    assert_eq!(got["devices"][1]["op"], json!({"P": 0.5, "V": 1.02}));
}

#[test]
fn loads_that_are_not_a_shunt_capacitance_and_conductance_are_refused() {
    let mut v = fixture("UserData.json");
    v["Bus"][3]["PLi"] = json!(0.1);
    let (item, problem, text) = refused(&v);
    assert_eq!((item.as_str(), &problem), ("Bus[3]", &S::LoadAtPqBus { bus: 4, p: 0.1, q: 0.0 }));
    assert_names(&text, &item, "bus 4");

    let mut v = fixture("UserData.json");
    v["Bus"][1]["QLi"] = json!(0.05);
    let (item, problem, text) = refused(&v);
    assert_eq!((item.as_str(), problem), ("Bus[1].QLi", S::InductiveLoad { bus: 2, q: 0.05 }));
    assert_names(&text, &item, "bus 2");

    let mut v = fixture("UserData.json");
    v["Bus"][0]["PLi"] = json!(-0.05);
    let (item, problem, _) = refused(&v);
    assert_eq!((item.as_str(), problem), ("Bus[0].PLi", S::NegativeLoad { bus: 1, p: -0.05 }));
}

#[test]
fn apparatus_types_other_than_0_10_11_20_90_are_refused_by_name() {
    let (item, problem, text) = refused(&fixture("refused/SgInfiniteBus_Type30.json"));
    assert_eq!((item.as_str(), problem), ("Apparatus[1].Type", S::ApparatusType { bus: 2, ty: 30.0 }));
    assert_names(&text, &item, "bus 2");
    assert!(text.contains("Type 30"), "{text}");
    assert!(
        text.contains("10 (grid-following inverter with dc link), 11 (grid-following inverter without dc link)"),
        "{text}"
    );
}

#[test]
fn a_device_bus_without_shunt_gets_simplus_default_shunt_and_a_note_says_so() {
    for file in ["SgInfiniteBus.json", "GfmInverterInfiniteBus.json"] {
        let (network, notes) = convert(&fixture(file)).unwrap();
        assert_eq!(notes, [Note::AddedShunt { bus: 2 }], "{file}");
        assert_eq!(network["buses"], json!([{"name": "B2", "G_pu": 0.0, "B_pu": ADDED_SHUNT_B_PU}]), "{file}");
        assert!(notes[0].to_string().starts_with("bus B2 has no shunt; added B_pu 1e-5"), "{}", notes[0]);
    }
    // A bus with a self branch keeps it and gets no note.
    let (network, notes) = convert(&fixture("GflInverterInfiniteBus.json")).unwrap();
    assert!(notes.is_empty(), "{notes:?}");
    assert_eq!(network["buses"], json!([{"name": "B2", "G_pu": 0.0, "B_pu": 0.02}]));
}

#[test]
fn dc_and_hybrid_systems_and_unrepresentable_branches_are_refused() {
    let edit = |f: &dyn Fn(&mut Value)| {
        let mut v = fixture("UserData.json");
        f(&mut v);
        refused(&v)
    };
    type Edit = Box<dyn Fn(&mut Value)>;
    let cases: Vec<(Edit, &str, S, &str)> = vec![
        (Box::new(|v| v["Bus"][2]["AcDc"] = json!(2)), "Bus[2].AcDc", S::DcBus { bus: 3 }, "bus 3"),
        (
            Box::new(|v| v["Apparatus"][3]["BusNo"] = json!([4, 5])),
            "Apparatus[3].BusNo",
            S::Interlink { buses: "4, 5".into() },
            "buses 4, 5",
        ),
        (
            Box::new(|v| v["NetworkLine"][0]["wC"] = json!(0.01)),
            "NetworkLine[0].wC",
            S::LineShunt { from: 1, to: 2 },
            "bus 1",
        ),
        (
            Box::new(|v| {
                v["NetworkLine"][7]["R"] = json!(0.0);
                v["NetworkLine"][7]["wL"] = json!(0.5);
            }),
            "NetworkLine[7]",
            S::SelfBranchImpedance { bus: 4 },
            "bus 4",
        ),
        (
            Box::new(|v| v["NetworkLine"][1]["wL"] = json!("NaN")),
            "NetworkLine[1]",
            S::OpenLine { from: 2, to: 3 },
            "bus 2",
        ),
        (
            Box::new(|v| v["Bus"][3]["AreaNo"] = json!(2)),
            "Bus[3].AreaNo",
            S::SeveralAreas { bus: 4, area: 2.0, first: 1.0 },
            "bus 4",
        ),
        (Box::new(|v| v["Bus"][2]["BusType"] = json!(4)), "Bus[2].BusType", S::BusType { bus: 3, value: 4.0 }, "bus 3"),
        (
            Box::new(|v| v["Apparatus"][3]["BusNo"] = json!(3)),
            "Apparatus[3].BusNo",
            S::TwoApparatus { bus: 3 },
            "bus 3",
        ),
        (
            Box::new(|v| v["NetworkLine"][3]["ToBus"] = json!(9)),
            "NetworkLine[3].ToBus",
            S::UnknownBus { bus: 9 },
            "bus 9",
        ),
    ];
    for (f, item, problem, bus) in cases {
        let (got_item, got, text) = edit(&*f);
        assert_eq!((got_item.as_str(), &got), (item, &problem));
        assert!(text.starts_with(&format!("{item}: ")) && text.contains(bus), "{text}");
        assert!(text.contains("supported"), "{text}");
    }
}

#[test]
fn an_infinite_bus_must_be_the_slack_at_angle_zero() {
    let mut v = fixture("SgInfiniteBus.json");
    v["Bus"][0]["Theta"] = json!(0.2);
    let (item, problem, text) = refused(&v);
    assert_eq!((item.as_str(), problem), ("Bus[0].Theta", S::InfiniteBusAngle { bus: 1, theta: 0.2 }));
    assert_names(&text, &item, "bus 1");

    let mut v = fixture("SgInfiniteBus.json");
    v["Bus"][0]["BusType"] = json!(2);
    v["Bus"][1]["BusType"] = json!(1);
    let (item, problem, text) = refused(&v);
    assert_eq!((item.as_str(), problem), ("Apparatus[0]", S::InfiniteBusNotSlack { bus: 1, bus_type: 2 }));
    assert_names(&text, &item, "bus 1");
}

#[test]
fn a_bus_without_apparatus_is_a_floating_shunt_bus_that_injects_nothing() {
    let mut v = fixture("UserData.json");
    // Bus 4's GFL taken out: bus 4 is a floating bus with its shunt.
    v["Apparatus"].as_array_mut().unwrap().pop();
    v["Bus"][3]["PGi"] = json!(0);
    v["Bus"][3]["QGi"] = json!(0);
    let got = to_network(&v).unwrap();
    assert_eq!(got["devices"].as_array().unwrap().len(), 3);
    assert_eq!(got["buses"][3], json!({"name": "B4", "G_pu": 0.05, "B_pu": 1e-5}));

    v["Bus"][3]["PGi"] = json!(0.5);
    let (item, problem, text) = refused(&v);
    assert_eq!((item.as_str(), problem), ("Bus[3]", S::InjectionWithoutApparatus { bus: 4, p: 0.5, q: 0.0 }));
    assert_names(&text, &item, "bus 4");
}

#[test]
fn an_excel_workbook_is_refused_by_every_command() {
    let xlsm = fixture_path("refused/UserData.xlsm");
    for cmd in ["convert", "eig"] {
        let out =
            std::process::Command::new(env!("CARGO_BIN_EXE_hvc")).args([cmd, xlsm.to_str().unwrap()]).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{cmd}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("UserData.xlsm: an Excel workbook") && err.contains(".json"), "{cmd}: {err}");
    }
    // The page reads a file as text: a zip's text starts with its magic.
    let text = String::from_utf8_lossy(&std::fs::read(&xlsm).unwrap()).into_owned();
    let e = hvc::model::network::NetworkSpec::from_json(&text).unwrap_err();
    assert!(matches!(e, ModelError::Simplus { problem: S::Excel, .. }), "{e:?}");
}

#[test]
fn ieee_form_lines_replace_network_line_with_half_the_line_charging_at_each_end() {
    let mut v = fixture("UserData.json");
    let line = |f: u32, t: u32, b: f64, tr: f64| json!({"FromBus": f, "ToBus": t, "R": 0.01, "X": 0.3, "B": b, "G": 0, "TurnsRatio": tr});
    let shunt = |bus: u32, g: f64| json!({"FromBus": bus, "ToBus": bus, "R": "NaN", "X": "NaN", "B": 1e-5, "G": g, "TurnsRatio": 1});
    v["NetworkLineIEEE"] = json!([
        line(1, 2, 0.02, 1.0),
        line(2, 3, 0.0, 1.0),
        line(3, 1, 0.0, 1.0),
        line(3, 4, 0.04, 0.99),
        shunt(1, 0.6),
        shunt(2, 0.6),
        shunt(3, 0.75),
        shunt(4, 0.05),
    ]);
    // NetworkLine says something else: SimplusGT uses the IEEE form then.
    v["NetworkLine"][0]["wL"] = json!(0.9);
    let got = to_network(&v).unwrap();
    let want = to_network(&fixture("UserData.json")).unwrap();
    assert_eq!(got["lines"], want["lines"]);
    let b: Vec<f64> = got["buses"].as_array().unwrap().iter().map(|b| b["B_pu"].as_f64().unwrap()).collect();
    assert_eq!(b, [1e-5 + 0.01, 1e-5 + 0.01, 1e-5 + 0.02, 1e-5 + 0.02]);
    assert_eq!(got["buses"][2]["G_pu"], json!(0.75));
}

// End to end: the converted files read, solve and linearise.

use hvc::analysis::modal::spectrum;
use hvc::analysis::network::modal::linearise_network;
use hvc::model::network::presets::network_preset;
use hvc::model::network::NetworkSpec;
use num_complex::Complex64;

fn spec(name: &str) -> NetworkSpec {
    NetworkSpec::from_json(&std::fs::read_to_string(fixture_path(name)).unwrap()).unwrap()
}

/// The eigenvalues (1/s), sorted by (re, im), the reference mode's index
/// and the state count.
fn eigenvalues(spec: &NetworkSpec) -> (Vec<Complex64>, Option<usize>, usize) {
    let lin = linearise_network(spec).unwrap();
    let sp = spectrum(&lin).unwrap();
    let mut e = sp.eigenvalues.clone();
    e.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    (e, sp.reference, lin.system.n)
}

#[test]
fn the_default_userdata_is_the_simplus_4bus_preset_to_1e_9() {
    let from_file = spec("UserData.json");
    let preset = network_preset("simplus-4bus").unwrap();
    // The same network; the preset adds its time-domain step and run length.
    let same = NetworkSpec { step: preset.step.clone(), sim: preset.sim.clone(), ..from_file.clone() };
    assert_eq!(same, preset);
    let (a, ref_a, n) = eigenvalues(&from_file);
    let (b, ref_b, _) = eigenvalues(&preset);
    assert_eq!(n, 45, "SimplusGT's default case has 45 states");
    assert!(ref_a.is_some() && ref_b.is_some(), "no infinite bus: one reference mode");
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).norm() <= 1e-9 * y.norm().max(1.0), "{x} vs {y}");
    }
}

#[test]
fn each_single_apparatus_infinite_bus_example_loads_and_is_stable() {
    // States: the device's, its bus voltage (2), the line (2).
    for (file, device_states) in [
        ("SgInfiniteBus.json", 4),
        ("GfmInverterInfiniteBus.json", 12),
        ("GflInverterInfiniteBus.json", 7),
        ("GflInverterInfiniteBus_Type10.json", 9),
    ] {
        let s = spec(file);
        assert_eq!(s.grid.bus, "B1", "{file}");
        let (eigs, reference, n) = eigenvalues(&s);
        assert_eq!(n, device_states + 4, "{file}");
        assert_eq!(reference, None, "{file}: an infinite bus is the angle reference");
        assert!(eigs.iter().all(|z| z.re.is_finite() && z.im.is_finite()), "{file}");
        let rightmost = eigs.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
        assert!(rightmost < 0.0, "{file}: SimplusGT's example is stable, rightmost Re {rightmost} 1/s");
    }
}

#[test]
fn hvc_convert_writes_a_network_file_that_reads_back_to_the_same_spec() {
    let dir = std::env::temp_dir().join(format!("hvc-convert-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for name in [
        "UserData.json",
        "SgInfiniteBus.json",
        "GfmInverterInfiniteBus.json",
        "GflInverterInfiniteBus.json",
        "GflInverterInfiniteBus_Type10.json",
    ] {
        let out = dir.join(name);
        let run = std::process::Command::new(env!("CARGO_BIN_EXE_hvc"))
            .args(["convert", fixture_path(name).to_str().unwrap(), "--out", out.to_str().unwrap()])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&run.stderr);
        assert!(run.status.success(), "{name}: {err}");
        // The published SG and GFM examples have no shunt at bus 2: the
        // note names the bus and the fast pole pair the added shunt makes.
        if name == "SgInfiniteBus.json" || name == "GfmInverterInfiniteBus.json" {
            assert!(err.contains("bus B2 has no shunt; added B_pu 1e-5") && err.contains("kHz"), "{name}: {err}");
        } else {
            assert!(err.is_empty(), "{name}: {err}");
        }
        let summary: Value = serde_json::from_slice(&run.stdout).unwrap();
        assert_eq!(summary["out"], json!(out.to_str().unwrap()));
        let written = std::fs::read_to_string(&out).unwrap();
        assert!(!is_simplus(&serde_json::from_str(&written).unwrap()), "{name}: a network file is written");
        assert_eq!(NetworkSpec::from_json(&written).unwrap(), spec(name), "{name}");
        // Without --out the network file is the output.
        let run = std::process::Command::new(env!("CARGO_BIN_EXE_hvc"))
            .args(["convert", fixture_path(name).to_str().unwrap()])
            .output()
            .unwrap();
        let printed: Value = serde_json::from_slice(&run.stdout).unwrap();
        assert_eq!(printed, serde_json::from_str::<Value>(&written).unwrap(), "{name}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn every_command_opens_a_simplus_file_and_a_refusal_is_one_line_naming_the_bus() {
    let run = |args: &[&str]| std::process::Command::new(env!("CARGO_BIN_EXE_hvc")).args(args).output().unwrap();
    let ud = fixture_path("UserData.json");
    let out = run(&["eig", ud.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["eigenvalues"].as_array().unwrap().len(), 45);

    let t30 = fixture_path("refused/SgInfiniteBus_Type30.json");
    let out = run(&["eig", t30.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("Apparatus[1].Type: apparatus Type 30 at bus 2 is not supported; supported: 0"), "{err}");
}

/// The eigenvalues (1/s) of a converted network with bus `bus`'s `B_pu`
/// set to `b`.
fn eigenvalues_with_shunt(network: &Value, bus: &str, b: f64) -> Vec<Complex64> {
    let mut n = network.clone();
    for entry in n["buses"].as_array_mut().unwrap() {
        if entry["name"] == bus {
            entry["B_pu"] = json!(b);
        }
    }
    eigenvalues(&NetworkSpec::from_json(&n.to_string()).unwrap()).0
}

/// The added shunt makes its own poles, lightly damped (|Re| a fraction
/// of a hertz) and far up (tens of kHz): the poles a user looks at, within
/// 5 kHz of the origin (the controllers' bandwidths and below), are those
/// of a 10x smaller shunt to 1e-3 relative.
#[test]
fn the_added_shunt_leaves_the_slow_poles_of_the_published_examples() {
    let slow = |e: &[Complex64]| -> Vec<Complex64> {
        e.iter().copied().filter(|z| z.norm() < 2.0 * std::f64::consts::PI * 5e3).collect()
    };
    for file in ["SgInfiniteBus.json", "GfmInverterInfiniteBus.json"] {
        let (network, _) = convert(&fixture(file)).unwrap();
        let with = eigenvalues_with_shunt(&network, "B2", ADDED_SHUNT_B_PU);
        let smaller = eigenvalues_with_shunt(&network, "B2", ADDED_SHUNT_B_PU / 10.0);
        let fastest = with.iter().copied().max_by(|a, b| a.norm().total_cmp(&b.norm())).unwrap();
        // The shunt's own poles: a lightly damped pair of dq pairs near
        // 42 kHz (SG) that moves up by sqrt(10) with the smaller shunt.
        assert!(fastest.im.abs() > 2.0 * std::f64::consts::PI * 1e4, "{file}: fastest pole {fastest} 1/s");
        let (a, b) = (slow(&with), slow(&smaller));
        assert!(!a.is_empty() && a.len() == b.len(), "{file}: {} vs {} slow poles", a.len(), b.len());
        for z in &a {
            let near = b.iter().map(|y| (y - z).norm()).fold(f64::INFINITY, f64::min);
            assert!(near <= 1e-3 * z.norm(), "{file}: slow pole {z} moved {near} 1/s with a 10x smaller shunt");
        }
        let rightmost = with.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
        assert!(rightmost < 0.0, "{file}: rightmost Re {rightmost} 1/s");
    }
}

/// A network file's `SGT_GFL_NO_DC` has no dc link: a dc key is refused by
/// name with the keys it has.
#[test]
fn a_gfl_without_dc_link_refuses_dc_link_keys_in_a_network_file() {
    let mut network = to_network(&fixture("GflInverterInfiniteBus.json")).unwrap();
    network["devices"][0]["Vdc"] = json!(2.5);
    let e = NetworkSpec::from_json(&network.to_string()).unwrap_err().to_string();
    assert!(e.contains("devices[0].Vdc") && e.contains("wLf, R, fpll, ftau_pll, fidq"), "{e}");
}
