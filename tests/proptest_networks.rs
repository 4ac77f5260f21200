//! Random networks (2-5 devices, random topologies, modes and options)
//! never panic: every analysis gives finite numbers or a typed error; and
//! random edits (paths, values, names) never panic the parser or the
//! path setter.
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::eigen::eigenvalues;
use hvc::analysis::modal::modes;
use hvc::analysis::network::modal::linearise_network;
use hvc::analysis::network::port::cut_at_bus;
use hvc::analysis::timedomain::{simulate, Disturbance, SimOptions};
use hvc::model::network::NetworkSpec;
use proptest::prelude::*;

const MODES: [&str; 4] = ["GFM", "GFL", "HYB_DROOP", "HYB_PLL"];

#[derive(Clone, Debug)]
struct Dev {
    mode: usize,
    s: f64,
    p: f64,
    q: f64,
    pv: bool,
    v: f64,
    literal: bool,
    in_service: bool,
}

fn dev() -> impl Strategy<Value = Dev> {
    (
        0usize..4,
        200.0f64..4000.0,
        -0.8f64..0.8,
        -0.4f64..0.4,
        any::<bool>(),
        0.9f64..1.1,
        any::<bool>(),
        prop::bool::weighted(0.9),
    )
        .prop_map(|(mode, s, p, q, pv, v, literal, in_service)| Dev { mode, s, p, q, pv, v, literal, in_service })
}

prop_compose! {
    fn network()(
        devs in prop::collection::vec(dev(), 2..=5),
        floating in 0usize..3,
        parents in prop::collection::vec(0usize..100, 8),
        extra in prop::collection::vec((0usize..100, 0usize..100), 0..3),
        zs in prop::collection::vec(0.01f64..0.8, 16),
        rs in prop::collection::vec(0.0f64..0.6, 16),
        g in 0.0f64..0.01,
        dq_amp in any::<bool>(), p_inv in any::<bool>(), delay in 0usize..3,
        trip in any::<bool>(),
    ) -> String {
        // Buses: the grid, the floating ones, then one per device; each bus
        // hangs on an earlier one (a tree), plus a few extra lines (meshes).
        let mut names: Vec<String> = vec!["grid".into()];
        names.extend((0..floating).map(|k| format!("F{k}")));
        names.extend((0..devs.len()).map(|k| format!("D{k}")));
        let mut lines = vec![];
        for k in 1..names.len() {
            let to = parents[k % parents.len()] % k;
            lines.push(format!(r#"{{"name": "L{k}", "from": "{}", "to": "{}", "Zg": {}, "Rg": {}}}"#,
                names[k], names[to], zs[k % zs.len()], rs[k % rs.len()]));
        }
        for (j, (a, b)) in extra.iter().enumerate() {
            let (a, b) = (1 + a % (names.len() - 1), b % names.len());
            if a != b {
                lines.push(format!(r#"{{"name": "X{j}", "from": "{}", "to": "{}", "Zg": {}, "Rg": {}}}"#,
                    names[a], names[b], zs[(j + 9) % zs.len()], rs[(j + 5) % rs.len()]));
            }
        }
        let buses: Vec<String> = (0..floating).map(|k| format!(r#"{{"name": "F{k}", "C": 1e-5, "G": {g}}}"#)).collect();
        let dq = if dq_amp { "amp" } else { "pow" };
        let pm = if p_inv { "inv" } else { "pcc" };
        let dl = ["pade1", "lag1", "none"][delay];
        let devices: Vec<String> = devs.iter().enumerate().map(|(k, d)| {
            let op = if d.pv { format!(r#"{{"P": {}, "V": {}}}"#, d.p, d.v) } else { format!(r#"{{"P": {}, "Q": {}}}"#, d.p, d.q) };
            format!(r#"{{"name": "d{k}", "bus": "D{k}", "mode": "{}", "preset": "{}", "S": {}, "op": {op},
                "ctrl": {{"dq": "{dq}", "p_meas": "{pm}"}}, "delay": {{"type": "{dl}"}}, "in_service": {}}}"#,
                MODES[d.mode], if d.literal { "paper-literal" } else { "paper-demo" }, d.s, d.in_service)
        }).collect();
        let step = if trip { r#"{"t": 0.02, "trip": "L1"}"#.to_string() } else { r#"{"t": 0.02, "param": "lines.L1.Zg", "to": 0.3}"#.to_string() };
        format!(r#"{{"buses": [{}], "devices": [{}], "lines": [{}], "step": {step}, "sim": {{"T": 0.05}}}}"#,
            buses.join(","), devices.join(","), lines.join(","))
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 120, .. ProptestConfig::default() })]

    #[test]
    fn random_networks_give_finite_results_or_a_typed_error(text in network()) {
        let spec = match NetworkSpec::from_json(&text) {
            Ok(s) => s,
            // An out-of-service device can leave an island: a typed error.
            Err(e) => { prop_assert!(!e.to_string().is_empty()); return Ok(()); }
        };
        match linearise_network(&spec) {
            Ok(lin) => {
                let e = eigenvalues(&lin.a_pu);
                if let Ok(e) = e {
                    prop_assert!(e.iter().all(|l| l.re.is_finite() && l.im.is_finite()));
                    let m = modes(&lin, &e);
                    for x in m.iter().take(3) {
                        let s: f64 = x.participation_by_device.iter().map(|p| p.1).sum();
                        prop_assert!((s - 1.0).abs() < 1e-6 || s == 0.0);
                    }
                }
                for d in lin.system.devices.iter().take(2) {
                    let bus = lin.system.buses[d.bus].name.clone();
                    if let Ok(c) = cut_at_bus(&lin, &bus) {
                        let _ = c.curve(&[1.0, 100.0]);
                        let _ = c.gnc(16);
                    }
                }
                let mut opts = SimOptions::from_spec(&spec);
                opts.dt_out = 1e-3;
                if let Ok(run) = simulate(&spec, &opts) {
                    prop_assert!(run.samples.iter().all(|s| s.devices.iter().all(|d| d.p.is_finite())));
                }
            }
            Err(e) => prop_assert!(!e.to_string().is_empty()),
        }
    }

    #[test]
    fn arbitrary_text_never_panics_the_network_parser(text in "\\PC{0,120}") {
        let _ = NetworkSpec::from_json(&text);
        let _ = NetworkSpec::from_json(&format!("{{\"devices\": [{text}]}}"));
    }

    #[test]
    fn arbitrary_paths_and_values_never_panic(path in "[a-zA-Z_.0-9]{0,30}", value in prop_oneof![any::<f64>(), -1e6f64..1e6], pick in 0usize..8) {
        let spec = hvc::model::network::presets::network_preset("net-feeder").unwrap();
        let known = ["lines.Lfeed.Zg", "devices.gfm.S", "devices.gfl.op.P", "devices.gfm.op.Q", "buses.B0.C", "grid.V", "devices.gfl.ctrl.kpi", &path];
        if let Ok(s) = spec.with_param(known[pick], value) {
            let _ = linearise_network(&s);
        }
        let mut o = SimOptions::from_spec(&spec);
        o.disturbance = Disturbance::Param { path: known[pick].to_string(), to: value };
        o.t_end = 0.02;
        o.t_step = 0.01;
        let _ = simulate(&spec, &o);
    }
}
