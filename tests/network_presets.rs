//! The shipped network presets show what their sentences say (the numbers
//! in the sentences were found with the tool; a model change that moves
//! them fails here), and the GNC at a bus agrees with the eigenvalues
//! across a boundary.

use hvc::analysis::admittance::device_admittance;
use hvc::analysis::eigen::eigenvalues;
use hvc::analysis::modal::modes;
use hvc::analysis::network::modal::{linearise_network, PathModel};
use hvc::analysis::network::port::cut_at_bus;
use hvc::analysis::port::{inverse2, Workspace};
use hvc::analysis::sweep::{critical_model, crossings_model, grid, relative_tol, sweep_model};
use hvc::model::network::presets::{network_preset, NETWORK_PRESETS};
use hvc::model::network::NetworkSpec;
use hvc::model::presets::preset;
use hvc::model::{Mode, Params};
use num_complex::Complex64;

fn rightmost(spec: &NetworkSpec) -> (Complex64, Vec<(String, f64)>) {
    let lin = linearise_network(spec).unwrap();
    let e = eigenvalues(&lin.a_pu).unwrap();
    let m = modes(&lin, &e).remove(0);
    (Complex64::new(m.eigenvalue[0], m.eigenvalue[1]), m.participation_by_device)
}

#[test]
fn every_preset_parses_solves_and_names_a_valid_locus_parameter() {
    for p in NETWORK_PRESETS {
        let spec = network_preset(p.name).unwrap();
        assert!(spec.get_param(p.locus.0).is_ok(), "{}: {}", p.name, p.locus.0);
        let lin = linearise_network(&spec).unwrap();
        assert!(lin.op.residual < 1e-9 && lin.op.mismatch < 1e-12, "{}", p.name);
        // The JSON export reads back to the same network.
        assert_eq!(NetworkSpec::from_json(&spec.to_json()).unwrap(), spec, "{}", p.name);
    }
}

#[test]
fn net_single_has_the_single_device_boundary() {
    let spec = network_preset("net-single").unwrap();
    let m = PathModel { spec: &spec, path: "lines.line.Zg" };
    let c = critical_model(&m, 0.2, 0.9, 100, relative_tol(0.2, 0.9)).unwrap().unwrap();
    assert!((c.value - 0.7436).abs() < 2e-4 && (c.freq_hz - 38.91).abs() < 0.05, "{c:?}");
}

#[test]
fn net_feeder_gfl_alone_is_unstable_and_a_gfm_unit_above_0_844_kva_cures_it() {
    let mut spec = network_preset("net-feeder").unwrap();
    assert!(rightmost(&spec).0.re < 0.0, "stable as shipped");
    let m = PathModel { spec: &spec, path: "devices.gfm.S" };
    let c = critical_model(&m, 200.0, 3000.0, 100, relative_tol(200.0, 3000.0)).unwrap().unwrap();
    assert!(!c.loses_stability && (c.value - 844.4).abs() < 1.0 && (c.freq_hz - 22.7).abs() < 0.1, "{c:?}");
    spec.devices[1].in_service = false;
    let (l, who) = rightmost(&spec);
    assert!((l.re - 53.9).abs() < 0.5 && (l.im / (2.0 * std::f64::consts::PI) - 35.1).abs() < 0.2, "{l}");
    assert_eq!(who[0].0, "gfl");
}

#[test]
fn net_ring_is_stable_between_its_two_feed_boundaries_and_the_hybrid_droop_unit_destabilises_it() {
    let mut spec = network_preset("net-ring").unwrap();
    let m = PathModel { spec: &spec, path: "lines.Lfeed.Zg" };
    let s = sweep_model(&m, &grid(0.05, 0.65, 61));
    let c = crossings_model(&m, &s, relative_tol(0.05, 0.65));
    assert_eq!(c.len(), 2, "{c:?}");
    assert!(!c[0].loses_stability && (c[0].value - 0.105).abs() < 1e-3 && (c[0].freq_hz - 13.2).abs() < 0.3, "{c:?}");
    assert!(c[1].loses_stability && (c[1].value - 0.608).abs() < 1e-3 && (c[1].freq_hz - 24.7).abs() < 0.3, "{c:?}");
    spec.devices.iter_mut().find(|d| d.name == "hdroop").unwrap().in_service = true;
    let (l, who) = rightmost(&spec);
    assert!(l.re > 2.0 && (l.im / (2.0 * std::f64::consts::PI) - 1.3).abs() < 0.1, "{l}");
    assert_eq!(who[0].0, "hdroop");
}

/// For the one-device network the two halves of the cut are the device's
/// own admittance and the line's `Zg^-1`.
#[test]
fn cut_of_the_one_device_network_is_the_device_and_its_line() {
    for mode in [Mode::GFM, Mode::GFL, Mode::HYB_DROOP, Mode::HYB_PLL] {
        let sc = preset("paper-demo", mode).unwrap();
        let dev = device_admittance(&Params::from_scenario(&sc).unwrap()).unwrap();
        let lin = linearise_network(&NetworkSpec::from_single(&sc)).unwrap();
        let cut = cut_at_bus(&lin, "pcc").unwrap();
        let mut ws = Workspace::default();
        for f in [0.3, 5.0, 50.0, 700.0] {
            let s = Complex64::new(0.0, 2.0 * std::f64::consts::PI * f);
            let p = cut.point(f, &mut ws).unwrap();
            let y0 = dev.admittance_pcc(s, &mut ws).unwrap();
            let yd = p.y_device.unwrap();
            let d = (yd - y0).iter().map(|v| v.norm()).fold(0.0, f64::max)
                / y0.iter().map(|v| v.norm()).fold(0.0, f64::max);
            assert!(d < 1e-9, "{mode} {f} Hz device: {d:e}");
            let yg = inverse2(&dev.grid_impedance(s)).unwrap();
            let r = hvc::analysis::admittance::rotation(dev.op.delta);
            let yg = r.transpose() * yg * r;
            let d = (p.y_rest - yg).iter().map(|v| v.norm()).fold(0.0, f64::max)
                / yg.iter().map(|v| v.norm()).fold(0.0, f64::max);
            assert!(d < 1e-9, "{mode} {f} Hz rest: {d:e}");
        }
    }
}

#[test]
fn gnc_at_a_bus_equals_the_eigenvalue_verdict_across_the_feeder_boundary() {
    let spec = network_preset("net-feeder").unwrap();
    let mut seen = [false, false];
    for s in [300.0, 600.0, 800.0, 840.0, 850.0, 900.0, 1200.0, 2500.0] {
        let sp = spec.with_param("devices.gfm.S", s).unwrap();
        let lin = linearise_network(&sp).unwrap();
        let e = eigenvalues(&lin.a_pu).unwrap();
        let rhp = e.iter().filter(|l| l.re > 0.0).count() as i64;
        for bus in ["B1", "B2"] {
            let g = cut_at_bus(&lin, bus).unwrap().gnc(400).unwrap();
            assert_eq!(g.z, rhp, "S = {s}, bus {bus}: {g:?}");
        }
        seen[(rhp == 0) as usize] = true;
    }
    assert!(seen[0] && seen[1], "the sweep crosses the boundary");
}
