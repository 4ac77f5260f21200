//! The CLI names the base of every number it writes (a device's own rating
//! or the system base), gives each line's power at both ends and its loss,
//! says when a device's design was scaled from `S_ref` to `S`, and reads a
//! range in either spelling (`--param PATH:A:B:N` or `--param PATH --from A
//! --to B --n N`) with one parser, on every command that takes one.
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
fn a_network_operating_point_names_its_bases_and_the_scaled_design() {
    let op = &hvc(&["eig", "--preset", "net-feeder"])["operating_point"];
    assert_eq!(num(&op["bases"]["system_S_VA"]), 1500.0, "{}", op["bases"]);
    assert!(op["bases"]["devices"].as_str().unwrap().contains("own rating"));
    let dev = |n: &str| op["devices"].as_array().unwrap().iter().find(|d| d["name"] == n).unwrap().clone();
    let (gfl, gfm) = (dev("gfl"), dev("gfm"));
    assert_eq!((gfl["base"].as_str(), num(&gfl["S_VA"])), (Some("device"), 1500.0));
    assert!(gfl.get("scaled").is_none(), "gfl is built at its own rating: {gfl}");
    // The GFM unit: paper-demo's 1.5 kVA design scaled to 1 kVA.
    assert_eq!((num(&gfm["S_VA"]), num(&gfm["S_ref_VA"])), (1000.0, 1500.0));
    assert!(gfm["scaled"].as_str().unwrap().contains("S_ref = 1500 VA, scaled to its rating S = 1000 VA"), "{gfm}");
    for l in op["lines"].as_array().unwrap() {
        assert_eq!(l["base"], "system", "{l}");
    }
    let single = hvc(&["eig", "--preset", "paper-demo", "--mode", "GFL"]);
    assert!(single["bases"]["operating_point"].as_str().unwrap().contains("system base"), "{}", single["bases"]);
}

#[test]
fn each_line_gives_its_power_at_both_ends_and_the_loss_and_the_floating_bus_balances() {
    let spec = hvc::model::network::presets::network_preset("net-feeder").unwrap();
    let op = &hvc(&["eig", "--preset", "net-feeder"])["operating_point"];
    let lines = op["lines"].as_array().unwrap();
    assert!(lines.len() >= 3);
    for l in lines {
        let (pf, pt, pl) = (num(&l["p_from"]), num(&l["p_to"]), num(&l["p_loss"]));
        let (qf, qt, ql) = (num(&l["q_from"]), num(&l["q_to"]), num(&l["q_loss"]));
        // What goes in at both ends is what the line consumes: R i^2 >= 0,
        // X i^2 > 0 for a carrying line.
        assert!((pf + pt - pl).abs() < 1e-12 && (qf + qt - ql).abs() < 1e-12, "{l}");
        assert!(pl >= 0.0 && ql >= 0.0 && (num(&l["i"]) == 0.0 || ql > 0.0), "{l}");
    }
    // Bus B0 holds no device: the power into its lines (at whichever end
    // is B0) is what its shunt gives, -G v^2 active and w C v^2 reactive
    // (pu of the system base).
    let b = hvc::model::network::NetworkParams::from_spec(&spec).unwrap().base;
    let b0 = op["buses"].as_array().unwrap().iter().find(|b| b["name"] == "B0").unwrap();
    let shunt = spec.buses.iter().find(|b| b.name == "B0").unwrap();
    let v2 = num(&b0["v"]).powi(2);
    let into_lines = |p: &str| -> f64 {
        lines
            .iter()
            .map(|l| match (l["from"].as_str(), l["to"].as_str()) {
                (Some("B0"), _) => num(&l[format!("{p}_from")]),
                (_, Some("B0")) => num(&l[format!("{p}_to")]),
                _ => 0.0,
            })
            .sum()
    };
    let (p, q) = (into_lines("p"), into_lines("q"));
    assert!((p + shunt.g * b.zbase * v2).abs() < 1e-9, "active power into B0's lines {p}");
    assert!(q > 0.0 && (q - b.w0 * shunt.c * b.zbase * v2).abs() < 1e-9, "reactive power into B0's lines {q}");
}

#[test]
fn a_sweep_reads_its_range_in_either_spelling() {
    let colon = hvc(&["sweep", "--preset", "net-feeder", "--param", "devices.gfm.S:200:3000:12"]);
    let split = hvc(&[
        "sweep",
        "--preset",
        "net-feeder",
        "--param",
        "devices.gfm.S",
        "--from",
        "200",
        "--to",
        "3000",
        "--n",
        "12",
    ]);
    assert_eq!(colon, split);
    let crit = hvc(&["critical", "--preset", "net-feeder", "--param", "devices.gfm.S:200:3000"]);
    assert!((num(&crit["critical"]["value"]) - 844.4).abs() < 1.0, "{crit}");
    // The range given twice is refused, naming both spellings.
    let argv: Vec<String> = ["--preset", "net-feeder", "--param", "devices.gfm.S:200:3000", "--from", "1"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let e = hvc::cli::run("sweep", &argv).unwrap_err().0;
    assert!(e.contains("not both"), "{e}");
}

#[test]
fn robust_and_gnc_read_their_range_in_either_spelling() {
    let over = ["--over", "Zg:0.2:0.6:3"];
    let base = ["robust", "--preset", "paper-demo", "--mode", "GFL"];
    let colon: Vec<&str> = base.iter().chain(&["--param", "ctrl.kpi:2:30:4"]).chain(&over).copied().collect();
    let split: Vec<&str> = base
        .iter()
        .chain(&["--param", "ctrl.kpi", "--from", "2", "--to", "30", "--n", "4"])
        .chain(&over)
        .copied()
        .collect();
    assert_eq!(hvc(&colon), hvc(&split));
    let g = ["gnc", "--preset", "net-feeder", "--bus", "B1", "--points", "200"];
    let colon: Vec<&str> = g.iter().chain(&["--param", "lines.L1.Zg:0.05:0.1:2"]).copied().collect();
    let split: Vec<&str> =
        g.iter().chain(&["--param", "lines.L1.Zg", "--from", "0.05", "--to", "0.1", "--n", "2"]).copied().collect();
    assert_eq!(hvc(&colon), hvc(&split));
}

#[test]
fn sim_on_a_network_names_the_bases_of_its_operating_points_before_and_after_the_step() {
    // net-feeder's step: lines.Lfeed.Zg 0.7 -> 0.75 pu at t = 1 s.
    let v = hvc(&["sim", "--preset", "net-feeder", "--T", "1.2"]);
    for (when, zg) in [("before", 0.7), ("after", 0.75)] {
        let op = &v["report"][when];
        assert_eq!(num(&op["bases"]["system_S_VA"]), 1500.0, "{when}: {}", op["bases"]);
        let gfm = op["devices"].as_array().unwrap().iter().find(|d| d["name"] == "gfm").unwrap();
        assert_eq!((gfm["base"].as_str(), num(&gfm["S_VA"]), num(&gfm["S_ref_VA"])), (Some("device"), 1000.0, 1500.0));
        assert!(gfm["scaled"].as_str().unwrap().contains("scaled to its rating S = 1000 VA"), "{gfm}");
        for l in op["lines"].as_array().unwrap() {
            assert_eq!(l["base"], "system", "{l}");
            let (pf, pt, pl) = (num(&l["p_from"]), num(&l["p_to"]), num(&l["p_loss"]));
            assert!((pf + pt - pl).abs() < 1e-12, "{when}: {l}");
        }
        // The feeder's reactive loss is its reactance times i^2, at the
        // reactance of that operating point (0.7 pu before, 0.75 after).
        let feed = op["lines"].as_array().unwrap().iter().find(|l| l["name"] == "Lfeed").unwrap();
        assert_eq!((feed["from"].as_str(), feed["to"].as_str()), (Some("B0"), Some("grid")));
        let i = num(&feed["i"]);
        assert!(i > 0.1 && (num(&feed["q_loss"]) - zg * i * i).abs() < 1e-9, "{when}: {feed}");
    }
    let single = hvc(&["sim", "--preset", "paper-demo", "--mode", "GFL", "--T", "1.2"]);
    assert!(single["bases"]["operating_point"].as_str().unwrap().contains("system base"), "{}", single["bases"]);
}
