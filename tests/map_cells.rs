//! A map cell (issue 20, issue 24 item 16): read off the eigenvalues alone,
//! it says what the full modal analysis says (max Re, min damping and the
//! deciding mode's frequency), and the map's grids are those cells.
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::eigen::eigenvalues_schur;
use hvc::analysis::map::{cell, stability_map, stability_map_leading, CellReading, MapAxis};
use hvc::analysis::modal::modes;
use hvc::analysis::network::modal::{linearise_network, network_eigenvalues};
use hvc::model::network::presets::network_preset;
use hvc::model::network::NetworkSpec;
use hvc::model::network::{solve_network, NetworkParams, Owner};
use hvc::model::presets::preset;
use hvc::model::Mode;
use hvc::model::SmallSignalSystem;

/// A fixed pseudo-random sequence in `[0, 1)` (so a failure repeats).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn between(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

/// The full analysis of `spec`: nalgebra's Schur eigenvalues (not the
/// map's QR), every mode read with its participation factors; then max Re,
/// the rightmost mode's frequency, min damping and the least-damped mode's
/// frequency, over the modes stability is judged on.
fn full(spec: &NetworkSpec) -> Option<(f64, f64, f64, f64, f64)> {
    let lin = linearise_network(spec).ok()?;
    let eigs = eigenvalues_schur(&lin.a_pu).ok()?;
    let ms: Vec<_> = modes(&lin, &eigs).into_iter().filter(|m| !m.reference).collect();
    let right = ms.iter().max_by(|a, b| a.eigenvalue[0].total_cmp(&b.eigenvalue[0]))?;
    let least = ms.iter().min_by(|a, b| a.damping.total_cmp(&b.damping))?;
    // How far the runner-up mode's real part is from the rightmost's (a
    // near tie makes "the" rightmost mode's frequency ambiguous).
    let gap = ms
        .iter()
        .filter(|m| !std::ptr::eq(*m, right))
        .map(|m| right.eigenvalue[0] - m.eigenvalue[0])
        .fold(f64::INFINITY, f64::min);
    Some((right.eigenvalue[0], right.freq_hz, least.damping, least.freq_hz, gap))
}

fn check_random_cells(spec: &NetworkSpec, x: (&str, f64, f64), y: (&str, f64, f64), n: usize, seed: u64) {
    let mut rng = Lcg(seed);
    let (mut compared, mut hz_compared) = (0, 0);
    for _ in 0..n {
        let (vx, vy) = (rng.between(x.1, x.2), rng.between(y.1, y.2));
        let s = spec.with_param(x.0, vx).unwrap().with_param(y.0, vy).unwrap();
        let (Some(c), Some((re, re_hz, zeta, zeta_hz, gap))) = (cell(&s), full(&s)) else {
            assert_eq!(cell(&s).is_some(), full(&s).is_some(), "feasible by one and not the other at {vx}, {vy}");
            continue;
        };
        let tol = |v: f64| 1e-6 * (1.0 + v.abs());
        assert!((c.max_re - re).abs() < tol(re), "max Re at {vx}, {vy}: {} vs {re}", c.max_re);
        assert!((c.min_damping - zeta).abs() < 1e-7, "min damping at {vx}, {vy}: {} vs {zeta}", c.min_damping);
        assert!(
            (c.min_damping_hz - zeta_hz).abs() < tol(zeta_hz),
            "least-damped Hz: {} vs {zeta_hz}",
            c.min_damping_hz
        );
        if gap > 1e-3 {
            assert!((c.max_re_hz - re_hz).abs() < tol(re_hz), "rightmost Hz at {vx}, {vy}: {} vs {re_hz}", c.max_re_hz);
            hz_compared += 1;
        }
        compared += 1;
    }
    assert!(compared >= n * 3 / 4 && hz_compared >= n / 2, "{compared} cells compared, {hz_compared} frequencies");
}

#[test]
fn a_cheap_cell_reads_as_the_full_modal_analysis_on_random_single_device_cells() {
    for (k, mode) in [Mode::GFL, Mode::GFM, Mode::HYB_PLL].into_iter().enumerate() {
        let spec = NetworkSpec::from_single(&preset("paper-demo", mode).unwrap());
        check_random_cells(&spec, ("Zg", 0.1, 1.0), ("op.P", 0.1, 1.0), 40, 7 + k as u64);
    }
}

#[test]
fn a_cheap_cell_reads_as_the_full_modal_analysis_on_random_ring_cells() {
    let spec = network_preset("net-ring").unwrap();
    check_random_cells(&spec, ("lines.Lfeed.Zg", 0.05, 0.6), ("devices.gfl.ctrl.kp_pll", 0.05, 2.0), 30, 11);
}

#[test]
fn the_map_grids_are_its_cells_and_each_names_who_leads_its_rightmost_mode() {
    let spec = network_preset("net-ring").unwrap();
    let x = MapAxis { path: "lines.Lfeed.Zg".into(), values: vec![0.08, 0.3, 0.62, 0.7] };
    let y = MapAxis { path: "devices.gfm.ctrl.kpv".into(), values: vec![0.5, 2.0] };
    let m = stability_map(&spec, x.clone(), y.clone());
    let (ml, leading) = stability_map_leading(&spec, x.clone(), y.clone());
    assert_eq!(m, ml, "the map is the same with or without its leaders");
    let names = ["gfl", "gfm", "hpll", "network"];
    for (iy, &vy) in y.values.iter().enumerate() {
        for (ix, &vx) in x.values.iter().enumerate() {
            let s = spec.with_param(&x.path, vx).unwrap().with_param(&y.path, vy).unwrap();
            assert_eq!(m.reading(ix, iy), cell(&s), "cell ({ix}, {iy})");
            assert_eq!(m.feasible[iy][ix], cell(&s).is_some());
            match (&leading[iy][ix], m.feasible[iy][ix]) {
                (Some(l), true) => {
                    assert!(names.contains(&l.device.as_str()), "{}", l.device);
                    assert!(l.device_share > 0.0 && l.device_share <= 1.0 + 1e-9 && l.state_share > 0.0);
                }
                (None, false) => {}
                (l, f) => panic!("cell ({ix}, {iy}): leader {l:?} but feasible {f}"),
            }
        }
    }
    // Below the feed's range the 13 Hz mode the GFM unit leads decides, at
    // its top the 25 Hz mode of the GFM and GFL units (the preset's text).
    assert!(m.feasible[0][0] && m.feasible[0][2]);
    assert!(m.max_re_hz[0][0] != m.max_re_hz[0][2]);
}

/// A cell skips describing the operating point (issue 20) but reads the
/// very spectrum of the full linearisation: the same numbers bit for bit,
/// on the single device, a network with an infinite bus and one without
/// (whose reference mode the cell must leave out, as the analysis does).
#[test]
fn a_cell_reads_the_full_linearisation_s_spectrum_bit_for_bit_with_and_without_an_infinite_bus() {
    let single = NetworkSpec::from_single(&preset("paper-demo", Mode::GFL).unwrap());
    let cases = [
        (single, "Zg", [0.1, 0.45, 0.9]),
        (network_preset("net-ring").unwrap(), "lines.Lfeed.Zg", [0.08, 0.3, 0.62]),
        (network_preset("simplus-4bus").unwrap(), "devices.GFM3.Dw", [0.05, 0.2, 0.3]),
    ];
    let mut with_reference = 0;
    for (spec, path, values) in cases {
        for v in values {
            let s = spec.with_param(path, v).unwrap();
            let full = network_eigenvalues(&s).unwrap();
            let lin = linearise_network(&s).unwrap();
            let all = hvc::analysis::modal::spectrum(&lin).unwrap();
            with_reference += all.reference.is_some() as usize;
            assert_eq!(cell(&s), CellReading::of(&full), "{path} = {v}");
            assert_eq!(all.counted().len(), full.len());
        }
    }
    assert_eq!(with_reference, 3, "simplus-4bus has its reference mode at every point");
}

/// The state names, now built on first use, are in state order: each
/// state's name starts with its owner's (a device, a machine, a floating
/// bus or a line), and they are as many as the states.
#[test]
fn network_state_names_built_on_demand_follow_the_state_order() {
    for name in ["net-ring", "simplus-4bus", "net-feeder"] {
        let spec = network_preset(name).unwrap();
        let (sys, _, _) = solve_network(&NetworkParams::from_spec(&spec).unwrap()).unwrap();
        let names = sys.names();
        assert_eq!(names.len(), sys.n, "{name}");
        let devices = sys.device_names();
        for (k, owner) in sys.owners.iter().enumerate() {
            let prefix = match owner {
                Owner::Device(d) => devices[*d].clone(),
                Owner::Network => names[k].split('.').next().unwrap().to_string(),
            };
            assert!(names[k].starts_with(&format!("{prefix}.")), "{name}: state {k} is {}", names[k]);
        }
        for b in sys.buses.iter().filter_map(|b| b.offset.map(|o| (o, &b.name))) {
            assert_eq!(names[b.0], format!("{}.v_D", b.1), "{name}");
        }
        for l in &sys.lines {
            assert_eq!(names[l.offset + 1], format!("{}.i_Q", l.name), "{name}");
        }
        for d in &sys.devices {
            assert_eq!(names[d.offset], format!("{}.{}", d.name, d.sys.layout.names[0]), "{name}");
        }
    }
}
