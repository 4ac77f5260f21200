//! Network runs: the one-device network runs exactly as the single-device
//! model, a small step's oscillation is the rightmost eigenvalue, a
//! diverging run names the device, a trip switches a line out.

use hvc::analysis::timedomain::{analyse, simulate, Disturbance, SimOptions};
use hvc::model::network::presets::network_preset;
use hvc::model::network::NetworkSpec;
use hvc::model::presets::preset;
use hvc::model::{Mode, Params};
use std::f64::consts::PI;

#[test]
fn one_device_network_run_equals_the_single_device_run() {
    for mode in [Mode::GFM, Mode::GFL, Mode::HYB_DROOP, Mode::HYB_PLL] {
        let sc = preset("paper-demo", mode).unwrap();
        let single = simulate(&Params::from_scenario(&sc).unwrap(), &SimOptions::from_scenario(&sc)).unwrap();
        let spec = NetworkSpec::from_single(&sc);
        let opts = SimOptions::from_spec(&spec);
        assert_eq!(opts.disturbance, Disturbance::Param { path: "lines.line.Zg".into(), to: sc.step.zg_to });
        let net = simulate(&spec, &opts).unwrap();
        assert_eq!(single.samples.len(), net.samples.len(), "{mode}");
        assert_eq!(single.diverged.is_some(), net.diverged.is_some(), "{mode}");
        let d = single
            .samples
            .iter()
            .zip(&net.samples)
            .map(|(a, b)| {
                (a.p - b.devices[0].p).abs().max((a.q - b.devices[0].q).abs()).max((a.w - b.devices[0].w).abs())
            })
            .fold(0.0, f64::max);
        assert!(d < 1e-9, "{mode}: {d:e}");
    }
}

#[test]
fn small_step_oscillation_matches_the_rightmost_eigenvalue() {
    // The feeder just past its boundary: a slowly growing 21 Hz mode.
    let spec = network_preset("net-feeder").unwrap().with_param("devices.gfm.S", 800.0).unwrap();
    let mut opts = SimOptions::from_spec(&spec);
    opts.disturbance = Disturbance::Param { path: "lines.Lfeed.Zg".into(), to: 0.701 };
    opts.t_end = 4.0;
    let run = simulate(&spec, &opts).unwrap();
    assert!(run.diverged.is_none());
    let rep = analyse(&run, &opts);
    let l = rep.linear.unwrap().rightmost;
    assert!(l[0] > 0.0, "{l:?}");
    let f_lin = l[1].abs() / (2.0 * PI);
    for o in &rep.oscillations {
        let dom = o.oscillation.dominant.unwrap();
        assert!((dom.freq_hz - f_lin).abs() < 0.01 * f_lin, "{}: {} Hz vs {f_lin} Hz", o.device, dom.freq_hz);
        assert!(dom.grows && (dom.sigma - l[0]).abs() < 0.15 * l[0].abs() + 0.05, "{}: {dom:?} vs {l:?}", o.device);
    }
}

#[test]
fn a_diverging_network_run_stops_and_names_the_device() {
    let spec = network_preset("net-feeder").unwrap();
    let mut opts = SimOptions::from_spec(&spec);
    opts.disturbance = Disturbance::Param { path: "devices.gfm.S".into(), to: 250.0 };
    opts.t_end = 4.0;
    let run = simulate(&spec, &opts).unwrap();
    let d = run.diverged.clone().expect("the weakened pair diverges");
    assert!(d.t > 1.0 && d.t < 4.0, "{d:?}");
    let who = d.device.clone().expect("a device is named");
    assert!(who == "gfl" || who == "gfm", "{d:?}");
    assert!(d.to_string().starts_with(&who));
    assert!(run.samples.last().unwrap().t <= d.t + 1e-9);
}

#[test]
fn a_line_trip_switches_the_line_out_and_the_ring_settles() {
    let spec = network_preset("net-ring").unwrap();
    let opts = SimOptions::from_spec(&spec);
    assert_eq!(opts.disturbance, Disturbance::Trip { line: "L31".into() });
    let run = simulate(&spec, &opts).unwrap();
    assert!(run.diverged.is_none());
    let k = run.post_system.lines.iter().position(|l| l.name == "L31").unwrap();
    let o = run.post_system.lines[k].offset;
    assert_eq!((run.x_end[o], run.x_end[o + 1]), (0.0, 0.0));
    let rep = analyse(&run, &opts);
    assert_eq!(rep.linear.map(|l| l.stable), Some(true));
    let after = rep.after.unwrap();
    let line = after.lines.iter().find(|l| l.name == "L31").unwrap();
    assert_eq!(line.i, 0.0);
    // The run ends at the new equilibrium: every device's P within 1e-3 pu.
    let last = run.samples.last().unwrap();
    for (k, d) in after.devices.iter().enumerate() {
        assert!((last.devices[k].p - d.terminal.p).abs() < 1e-3, "{}", d.name);
    }
}

#[test]
fn one_disturbance_type_each_system_takes_what_applies_and_names_what_does_not() {
    use hvc::analysis::timedomain::SimError;
    let sc = preset("paper-demo", Mode::GFM).unwrap();
    let params = Params::from_scenario(&sc).unwrap();
    let mut opts = SimOptions::from_scenario(&sc);
    opts.t_end = 1.2;
    // The grid step is the step of lines.line.Zg, under any spelling of the
    // path: `Zg` gives the same run to the bit.
    let grid = simulate(&params, &opts).unwrap();
    let spelled = simulate(
        &params,
        &SimOptions { disturbance: Disturbance::Param { path: "Zg".into(), to: sc.step.zg_to }, ..opts.clone() },
    )
    .unwrap();
    assert_eq!(grid.samples, spelled.samples);
    assert_eq!(grid.post_system.params.line.lg, spelled.post_system.params.line.lg);
    assert!(grid.post_system.params.line.lg != grid.pre_system.params.line.lg);
    // What the single device cannot take is a typed error naming it.
    for d in [Disturbance::Trip { line: "line".into() }, Disturbance::Param { path: "ctrl.kpv".into(), to: 0.1 }] {
        let e = simulate(&params, &SimOptions { disturbance: d.clone(), ..opts.clone() }).unwrap_err();
        assert!(matches!(e, SimError::NotApplicable { system: "the single device", .. }), "{d:?}: {e}");
        assert!(e.to_string().contains(d.kind()), "{e}");
    }
    // A network takes path steps and trips, not the single device's
    // reference steps.
    let spec = NetworkSpec::from_single(&sc);
    let mut nopts = SimOptions::from_spec(&spec);
    nopts.t_end = 1.2;
    for d in [Disturbance::PowerStep { dp_pu: 0.1 }, Disturbance::VoltageStep { dv_pu: 0.01 }] {
        let e = simulate(&spec, &SimOptions { disturbance: d.clone(), ..nopts.clone() }).unwrap_err();
        assert!(matches!(e, SimError::NotApplicable { system: "a network", .. }), "{d:?}: {e}");
    }
    assert!(simulate(&spec, &SimOptions { disturbance: Disturbance::grid_step(0.2), ..nopts }).is_ok());
}

#[test]
fn the_one_report_reads_the_single_device_as_its_one_device_network() {
    // The same run through the one generic `analyse`: the single device's
    // report and its one-device network's agree on the equilibrium after the
    // step, the linear prediction and the oscillation of the device `inv`.
    let sc = preset("paper-demo", Mode::HYB_PLL).unwrap();
    let opts = SimOptions::from_scenario(&sc);
    let single = simulate(&Params::from_scenario(&sc).unwrap(), &opts).unwrap();
    let spec = NetworkSpec::from_single(&sc);
    let net = simulate(&spec, &SimOptions::from_spec(&spec)).unwrap();
    let (rs, rn) = (analyse(&single, &opts), analyse(&net, &SimOptions::from_spec(&spec)));
    assert_eq!(rs.disturbance, rn.disturbance);
    assert_eq!(rs.oscillations.len(), 1);
    assert_eq!((rs.oscillations[0].device.as_str(), rn.oscillations[0].device.as_str()), ("inv", "inv"));
    let (ls, ln) = (rs.linear.unwrap(), rn.linear.unwrap());
    assert_eq!(ls.stable, ln.stable);
    for k in 0..2 {
        assert!((ls.rightmost[k] - ln.rightmost[k]).abs() < 1e-6 * (1.0 + ls.rightmost[k].abs()), "{ls:?} vs {ln:?}");
    }
    let p_after = rn.after.as_ref().unwrap().devices[0].terminal.p;
    assert!((rs.after.as_ref().unwrap().p - p_after).abs() < 1e-9);
    let (ds, dn) = (rs.oscillation().dominant.unwrap(), rn.oscillations[0].oscillation.dominant.unwrap());
    assert!((ds.freq_hz - dn.freq_hz).abs() < 1e-6 * ds.freq_hz, "{ds:?} vs {dn:?}");
}

/// SimplusGT's 4-bus case (no infinite bus, shunt poles near -3.7e6 Hz):
/// the preset's trip of L31 runs its 3 s without the step size
/// collapsing; every machine is sampled, starts at its power-flow P, and
/// the two SGs swing (at 1-5 Hz: the pre-trip electromechanical mode is
/// 2.75 Hz) and the swing decays.
#[test]
fn a_line_trip_on_the_four_bus_case_runs_its_three_seconds_and_the_machines_settle() {
    let spec = network_preset("simplus-4bus").unwrap();
    let opts = SimOptions::from_spec(&spec);
    let run = simulate(&spec, &opts).unwrap();
    assert!(run.diverged.is_none(), "{:?}", run.diverged);
    assert_eq!(run.devices, ["SG1", "SG2", "GFM3", "GFL4"]);
    let last = run.samples.last().unwrap();
    assert!((last.t - 3.0).abs() < 1e-9);
    // Stiff but not collapsing: well under one accepted step per 100 us.
    assert!(run.stats.accepted < 30_000, "{:?}", run.stats);
    let rep = analyse(&run, &opts);
    let first = &run.samples[0];
    for (k, m) in rep.before.machines.iter().enumerate() {
        assert!((first.devices[k].p - m.p).abs() < 1e-6, "{}: {} vs {}", m.name, first.devices[k].p, m.p);
        assert!((first.devices[k].w - 2.0 * PI * 50.0).abs() < 1e-9);
    }
    for o in &rep.oscillations[..2] {
        let d = o.oscillation.dominant.as_ref().expect("the SGs swing after the trip");
        assert!(!d.grows && d.sigma < 0.0, "{}: {d:?}", o.device);
        assert!((1.0..5.0).contains(&d.freq_hz), "{}: {d:?}", o.device);
    }
}

#[test]
fn tripping_a_line_the_network_does_not_have_says_no_such_line() {
    let spec = network_preset("net-ring").unwrap();
    let mut opts = SimOptions::from_spec(&spec);
    opts.disturbance = Disturbance::Trip { line: "L99".into() };
    let e = simulate(&spec, &opts).expect_err("a trip of an unknown line must be refused").to_string();
    assert!(e.contains("no such line \"L99\""), "{e}");
    assert!(!e.contains("not in service"), "{e}");
}
