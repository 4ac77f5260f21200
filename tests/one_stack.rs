//! One small-signal system: the single device and its one-device network
//! (`NetworkSpec::from_single`) read through the ONE generic path
//! (`linearise`, `eigenvalues`, `modes` over any `SystemParams`) give the
//! same linearisation: the same eigenvalues, the same states in the same
//! order (named `i_ld` in the single device, `inv.i_ld` in the network; the
//! line current `i_gD` / `line.i_D`), the same owners and the same
//! participation by device.

use hvc::analysis::eigen::eigenvalues;
use hvc::analysis::modal::{linearise, modes, ModeInfo, NETWORK_OWNER};
use hvc::model::network::{NetworkParams, NetworkSpec};
use hvc::model::presets::preset;
use hvc::model::{Mode, Owner, Params, SmallSignalSystem, SystemParams};
use num_complex::Complex64;

/// What one generic reading gives: eigenvalues, state names, owners,
/// device names and the modes.
struct Reading {
    eigs: Vec<Complex64>,
    names: Vec<String>,
    owners: Vec<Owner>,
    devices: Vec<String>,
    modes: Vec<ModeInfo>,
}

fn read<P: SystemParams>(p: &P) -> Reading {
    let lin = linearise(p).unwrap();
    let eigs = eigenvalues(&lin.a_pu).unwrap();
    let modes = modes(&lin, &eigs);
    let s = &lin.system;
    Reading {
        eigs,
        names: s.state_names().into_owned(),
        owners: s.owners().into_owned(),
        devices: s.device_names(),
        modes,
    }
}

/// A network state name as the single device names it: the device prefix
/// dropped, the line current `line.i_D` as `i_gD`.
fn single_name(net_name: &str) -> String {
    match net_name {
        "line.i_D" => "i_gD".into(),
        "line.i_Q" => "i_gQ".into(),
        n => n.strip_prefix("inv.").unwrap_or("not a device state").into(),
    }
}

#[test]
fn the_single_device_and_its_one_device_network_give_the_same_linearisation() {
    for (label, mode) in Mode::PAPER {
        for zg in [0.2, 0.5, 0.7] {
            let mut sc = preset("paper-demo", mode).unwrap();
            sc.zg = zg;
            let single = read(&Params::from_scenario(&sc).unwrap());
            let net = read(&NetworkParams::from_spec(&NetworkSpec::from_single(&sc)).unwrap());
            let at = format!("{label} Zg {zg}");

            let mapped: Vec<String> = net.names.iter().map(|n| single_name(n)).collect();
            assert_eq!(single.names, mapped, "{at}: states");
            assert_eq!(single.owners, net.owners, "{at}: owners");
            assert_eq!(single.devices, net.devices, "{at}: devices");

            assert_eq!(single.eigs.len(), net.eigs.len(), "{at}");
            let mut used = vec![false; net.eigs.len()];
            for a in &single.eigs {
                let (j, d) = (0..net.eigs.len())
                    .filter(|j| !used[*j])
                    .map(|j| (j, (a - net.eigs[j]).norm() / a.norm().max(1.0)))
                    .min_by(|x, y| x.1.total_cmp(&y.1))
                    .unwrap();
                used[j] = true;
                assert!(d <= 1e-9, "{at}: eigenvalue {a} off by {d:e} (relative)");
            }

            assert_eq!(single.modes.len(), net.modes.len(), "{at}");
            for (ms, mn) in single.modes.iter().zip(&net.modes) {
                let by_s = &ms.participation_by_device;
                let by_n = &mn.participation_by_device;
                assert_eq!(by_s.len(), 2, "{at}: one device and the network");
                let names = |v: &[(String, f64)]| v.iter().map(|x| x.0.clone()).collect::<Vec<_>>();
                let mut sorted_names = names(by_s);
                sorted_names.sort();
                assert_eq!(sorted_names, vec!["inv".to_string(), NETWORK_OWNER.to_string()], "{at}");
                for (dev, p) in by_s {
                    let q = by_n.iter().find(|x| &x.0 == dev).unwrap().1;
                    assert!((p - q).abs() <= 1e-6, "{at} mode {:?}: {dev} {p} vs {q}", ms.eigenvalue);
                }
            }
        }
    }
}

#[test]
fn a_diverging_single_device_run_names_its_device_as_its_one_device_network_run_does() {
    use hvc::analysis::timedomain::{simulate, SimOptions};
    // P = 0.5 pu is beyond the transfer limit of Zg = 1.5 pu: loss of
    // synchronism after the grid step.
    let mut sc = preset("paper-demo", Mode::GFL).unwrap();
    sc.zg = 0.7;
    sc.step.zg_to = 1.5;
    let single = simulate(&Params::from_scenario(&sc).unwrap(), &SimOptions::from_scenario(&sc)).unwrap();
    let spec = NetworkSpec::from_single(&sc);
    let net = simulate(&spec, &SimOptions::from_spec(&spec)).unwrap();
    assert_eq!(single.devices, net.devices);
    let (ds, dn) = (single.diverged.expect("single diverges"), net.diverged.expect("network diverges"));
    assert_eq!(ds.device.as_deref(), Some("inv"));
    assert_eq!(ds.device, dn.device);
    assert_eq!(std::mem::discriminant(&ds.reason), std::mem::discriminant(&dn.reason), "{ds} vs {dn}");
    assert!((ds.t - dn.t).abs() < 1e-3, "{ds} vs {dn}");
}
