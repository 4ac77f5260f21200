//! The network core (MODEL.md section 12) against identities that need no
//! reference: a single device equals its one-device network; devices with
//! their own lines to the grid give the union of their spectra; N scaled
//! copies contain the spectrum of the one aggregate device; the power flow
//! balances every bus.

use hvc::analysis::eigen::eigenvalues;
use hvc::analysis::modal::linearise;
use hvc::analysis::network::modal::linearise_network;
use hvc::model::network::powerflow::{power_flow, ybus};
use hvc::model::network::{NetworkParams, NetworkSpec};
use hvc::model::presets::preset;
use hvc::model::{Mode, Params, Scenario};
use num_complex::Complex64;

const MODES: [Mode; 4] = [Mode::GFM, Mode::GFL, Mode::HYB_DROOP, Mode::HYB_PLL];

fn sorted(mut e: Vec<Complex64>) -> Vec<Complex64> {
    e.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    e
}

/// Largest distance from each eigenvalue of `small` to its nearest in
/// `big`, relative to max(1, |lambda|), each `big` entry used once.
fn contained(small: &[Complex64], big: &[Complex64]) -> f64 {
    let mut used = vec![false; big.len()];
    let mut worst: f64 = 0.0;
    for a in small {
        let (j, d) = big
            .iter()
            .enumerate()
            .filter(|(j, _)| !used[*j])
            .map(|(j, b)| (j, (a - b).norm() / a.norm().max(1.0)))
            .min_by(|x, y| x.1.total_cmp(&y.1))
            .expect("big has room");
        used[j] = true;
        worst = worst.max(d);
    }
    worst
}

fn single_eigs(sc: &Scenario) -> Vec<Complex64> {
    let lin = linearise(&Params::from_scenario(sc).unwrap()).unwrap();
    eigenvalues(&lin.a_pu).unwrap()
}

fn net_eigs(spec: &NetworkSpec) -> Vec<Complex64> {
    let lin = linearise_network(spec).unwrap();
    eigenvalues(&lin.a_pu).unwrap()
}

#[test]
fn single_device_scenario_equals_its_one_device_network() {
    for pre in ["paper-demo", "paper-literal"] {
        for mode in MODES {
            for zg in [0.15, 0.5, 0.8] {
                let mut sc = preset(pre, mode).unwrap();
                sc.zg = zg;
                let a = sorted(single_eigs(&sc));
                let b = sorted(net_eigs(&NetworkSpec::from_single(&sc)));
                assert_eq!(a.len(), b.len());
                let d = contained(&a, &b);
                assert!(d < 1e-12, "{pre} {mode} Zg {zg}: {d:e}");
            }
        }
    }
}

fn parse(json: &str) -> NetworkSpec {
    NetworkSpec::from_json(json).unwrap_or_else(|e| panic!("{e}\n{json}"))
}

#[test]
fn devices_on_their_own_lines_give_the_union_of_their_spectra() {
    for pre in ["paper-demo", "paper-literal"] {
        // All four modes on one grid bus, each behind its own line.
        let zgs = [0.16, 0.7, 0.2, 0.6];
        let mut devices = vec![];
        let mut lines = vec![];
        let mut union = vec![];
        for (k, (mode, zg)) in MODES.iter().zip(zgs).enumerate() {
            devices.push(format!(r#"{{"name": "d{k}", "bus": "b{k}", "mode": "{mode}", "preset": "{pre}"}}"#));
            lines.push(format!(r#"{{"name": "l{k}", "from": "b{k}", "to": "grid", "Zg": {zg}, "Rg": 0.33}}"#));
            let mut sc = preset(pre, *mode).unwrap();
            sc.zg = zg;
            union.extend(single_eigs(&sc));
        }
        let spec = parse(&format!(r#"{{"devices": [{}], "lines": [{}]}}"#, devices.join(","), lines.join(",")));
        let e = net_eigs(&spec);
        assert_eq!(e.len(), union.len());
        let d = contained(&union, &e);
        assert!(d < 1e-9, "{pre}: {d:e}");
    }
}

/// The aggregation identity of MODEL.md section 12.
#[test]
fn n_scaled_copies_contain_the_spectrum_of_the_aggregate() {
    for mode in MODES {
        for n in [2usize, 3] {
            let (za, ra, zb) = (0.1, 0.1, 0.4);
            let one = parse(&format!(
                r#"{{"buses": [{{"name": "B0", "C": 2e-5, "G": 0.002}}],
                    "devices": [{{"name": "a", "bus": "B1", "mode": "{mode}", "preset": "paper-demo", "S": 1500, "op": {{"P": 0.4, "Q": 0.05}}}}],
                    "lines": [{{"name": "La", "from": "B1", "to": "B0", "Zg": {za}, "Rg": {ra}}},
                              {{"name": "Lb", "from": "B0", "to": "grid", "Zg": {zb}, "Rg": 0.2}}]}}"#
            ));
            let s = 1500.0 / n as f64;
            let devs: Vec<String> = (0..n)
                .map(|k| {
                    format!(
                        r#"{{"name": "c{k}", "bus": "C{k}", "mode": "{mode}", "preset": "paper-demo", "S": {s}, "S_ref": 1500, "op": {{"P": 0.4, "Q": 0.05}}}}"#
                    )
                })
                .collect();
            let lines: Vec<String> = (0..n)
                .map(|k| {
                    format!(
                        r#"{{"name": "L{k}", "from": "C{k}", "to": "B0", "Zg": {}, "Rg": {}}}"#,
                        za * n as f64,
                        ra * n as f64
                    )
                })
                .chain([format!(r#"{{"name": "Lb", "from": "B0", "to": "grid", "Zg": {zb}, "Rg": 0.2}}"#)])
                .collect();
            let many = parse(&format!(
                r#"{{"buses": [{{"name": "B0", "C": 2e-5, "G": 0.002}}], "devices": [{}], "lines": [{}]}}"#,
                devs.join(","),
                lines.join(",")
            ));
            let (e1, en) = (net_eigs(&one), net_eigs(&many));
            assert!(en.len() > e1.len());
            let d = contained(&e1, &en);
            assert!(d < 1e-9, "{mode} N = {n}: {d:e}");
        }
    }
}

/// A meshed network with PQ and PV devices, a floating bus and loads.
const MESH: &str = r#"{
  "buses": [{"name": "B0", "C": 1e-5, "G": 0.001}, {"name": "B2", "G": 0.004}],
  "devices": [
    {"name": "gfl", "bus": "B1", "mode": "GFL", "preset": "paper-demo", "S": 1500, "op": {"P": 0.5, "Q": 0.1}},
    {"name": "gfm", "bus": "B2", "mode": "GFM", "preset": "paper-demo", "S": 1000, "S_ref": 1500, "op": {"P": 0.3, "V": 1.02}},
    {"name": "hyb", "bus": "B3", "mode": "HYB_PLL", "preset": "paper-demo", "S": 2000, "S_ref": 1500, "op": {"P": -0.2, "Q": 0.0}}
  ],
  "lines": [
    {"name": "L1", "from": "B1", "to": "B0", "Zg": 0.1, "Rg": 0.1},
    {"name": "L2", "from": "B2", "to": "B0", "Zg": 0.12, "Rg": 0.1},
    {"name": "L3", "from": "B3", "to": "B1", "Zg": 0.08, "Rg": 0.05},
    {"name": "L4", "from": "B3", "to": "B2", "Zg": 0.09, "Rg": 0.05},
    {"name": "Lf", "from": "B0", "to": "grid", "Zg": 0.3, "Rg": 0.2},
    {"name": "Lf2", "from": "B0", "to": "grid", "Zg": 0.5, "Rg": 0.3}
  ]}"#;

#[test]
fn power_flow_balances_every_bus_of_a_meshed_network_with_pq_and_pv_devices() {
    let spec = parse(MESH);
    let np = NetworkParams::from_spec(&spec).unwrap();
    let pf = power_flow(&np).unwrap();
    let y = ybus(&np);
    for (k, bus) in np.buses.iter().enumerate() {
        let i: Complex64 = (0..np.buses.len()).map(|j| y[(k, j)] * pf.v[j]).sum();
        let s = pf.v[k] * i.conj();
        let want = match bus.kind {
            hvc::model::network::BusKind::Grid => continue,
            hvc::model::network::BusKind::Floating => Complex64::new(0.0, 0.0),
            hvc::model::network::BusKind::Device(d) => {
                let r = np.devices[d].params.base.sbase / np.base.sbase;
                match np.devices[d].params.op {
                    hvc::model::scenario::OpSpec::PQ { p, q } => Complex64::new(p * r, q * r),
                    hvc::model::scenario::OpSpec::PV { p, v } => {
                        assert!((pf.v[k].norm() - v).abs() < 1e-12, "PV bus {}", bus.name);
                        Complex64::new(p * r, s.im)
                    }
                }
            }
        };
        assert!((s - want).norm() < 1e-12, "bus {}: {s} vs {want}", bus.name);
    }
    let lin = linearise_network(&spec).unwrap();
    assert!(lin.op.residual < 1e-12, "residual {:e}", lin.op.residual);
    assert!(lin.op.mismatch < 1e-12);
    // Every device delivers its own request, pu of its own rating.
    let gfm = lin.op.devices.iter().find(|d| d.name == "gfm").unwrap();
    assert!((gfm.terminal.p - 0.3).abs() < 1e-9 && (gfm.terminal.v_pcc - 1.02).abs() < 1e-9, "{gfm:?}");
    let hyb = lin.op.devices.iter().find(|d| d.name == "hyb").unwrap();
    assert!((hyb.terminal.p + 0.2).abs() < 1e-9 && hyb.terminal.q.abs() < 1e-9, "{hyb:?}");
}

#[test]
fn an_out_of_service_device_is_the_same_as_no_device() {
    // Its bus with a shunt C becomes a floating bus; without one, the line
    // that ends there carries nothing.
    let with = |flag: &str, bus_c: &str| {
        parse(&format!(
            r#"{{"buses": [{bus_c}],
                "devices": [{{"name": "a", "bus": "B1", "mode": "GFL", "preset": "paper-demo"}},
                            {{"name": "b", "bus": "B2", "mode": "GFM", "preset": "paper-demo", "in_service": {flag}}}],
                "lines": [{{"name": "L1", "from": "B1", "to": "grid", "Zg": 0.5}},
                          {{"name": "L2", "from": "B2", "to": "B1", "Zg": 0.1}}]}}"#
        ))
    };
    let floating = parse(
        r#"{"buses": [{"name": "B2", "C": 2e-5}],
            "devices": [{"name": "a", "bus": "B1", "mode": "GFL", "preset": "paper-demo"}],
            "lines": [{"name": "L1", "from": "B1", "to": "grid", "Zg": 0.5}, {"name": "L2", "from": "B2", "to": "B1", "Zg": 0.1}]}"#,
    );
    let a = sorted(net_eigs(&with("false", r#"{"name": "B2", "C": 2e-5}"#)));
    let b = sorted(net_eigs(&floating));
    assert_eq!(a.len(), b.len());
    assert!(contained(&a, &b) < 1e-12);
    let alone = parse(
        r#"{"devices": [{"name": "a", "bus": "B1", "mode": "GFL", "preset": "paper-demo"}],
            "lines": [{"name": "L1", "from": "B1", "to": "grid", "Zg": 0.5}]}"#,
    );
    let (c, d) = (sorted(net_eigs(&with("false", ""))), sorted(net_eigs(&alone)));
    assert_eq!(c.len(), d.len());
    assert!(contained(&c, &d) < 1e-12);
    // With the device in service, the C at its bus is an error naming it.
    let e = NetworkSpec::from_json(
        r#"{"buses": [{"name": "B2", "C": 2e-5}],
            "devices": [{"name": "a", "bus": "B1", "mode": "GFL"}, {"name": "b", "bus": "B2", "mode": "GFM"}],
            "lines": [{"name": "L1", "from": "B1", "to": "grid", "Zg": 0.5}, {"name": "L2", "from": "B2", "to": "B1", "Zg": 0.1}]}"#,
    )
    .unwrap_err();
    assert!(e.to_string().starts_with("buses.B2.C:"), "{e}");
}

#[test]
fn a_network_with_every_device_out_of_service_is_a_typed_error_not_a_panic() {
    // Found by proptest_networks: with no states left, the integrator and
    // the eigenvector solves met empty matrices.
    let spec = parse(
        r#"{"devices": [{"name": "a", "bus": "B1", "mode": "GFM", "in_service": false}],
            "lines": [{"name": "L1", "from": "B1", "to": "grid", "Zg": 0.5}]}"#,
    );
    let e = NetworkParams::from_spec(&spec).unwrap_err();
    assert!(e.to_string().starts_with("devices: no device is in service"), "{e}");
    assert!(linearise_network(&spec).is_err());
    let opts = hvc::analysis::timedomain::SimOptions::from_spec(&spec);
    assert!(hvc::analysis::timedomain::simulate(&spec, &opts).is_err());
}

#[test]
fn a_line_path_reads_the_equivalent_of_the_other_form_and_round_trips() {
    use hvc::analysis::network::modal::network_eigenvalues;
    use hvc::model::network::presets::network_preset;
    let spec = network_preset("net-feeder").unwrap();
    let (zg, rg) = (spec.get_param("lines.L1.Zg").unwrap(), spec.get_param("lines.L1.Rg").unwrap());
    let (lg, rg_pu) = (spec.get_param("lines.L1.Lg").unwrap(), spec.get_param("lines.L1.Rg_pu").unwrap());
    assert!(lg > 0.0 && rg_pu > 0.0, "the other forms read as equivalents, not defaults: {lg} {rg_pu}");
    // The same line written in the other forms.
    let other = spec.with_param("lines.L1.Lg", lg).unwrap().with_param("lines.L1.Rg_pu", rg_pu).unwrap();
    assert!((other.get_param("lines.L1.Zg").unwrap() / zg - 1.0).abs() < 1e-12);
    assert!((other.get_param("lines.L1.Rg").unwrap() / rg - 1.0).abs() < 1e-12);
    let sorted = |s: &hvc::model::network::NetworkSpec| {
        let mut v: Vec<(f64, f64)> = network_eigenvalues(s).unwrap().iter().map(|z| (z.re, z.im)).collect();
        v.sort_by(|x, y| x.partial_cmp(y).unwrap());
        v
    };
    for (x, y) in sorted(&spec).iter().zip(&sorted(&other)) {
        assert!((x.0 - y.0).abs() + (x.1 - y.1).abs() <= 1e-9 * (1.0 + x.0.abs() + x.1.abs()), "{x:?} vs {y:?}");
    }
}

/// Two devices behind lines with an off-nominal ratio: `L1` has `T` at its
/// device end, `Lf` at its grid end (the floating bus B0 is its to end).
const RATIO: &str = r#"{
  "base": {"Vg": 200, "Vg_kind": "ll_rms", "Sbase": 1500, "f0": 50},
  "grid": {"bus": "grid", "V": 1.0},
  "buses": [{"name": "B0", "C": 1e-5, "G": 1e-3}],
  "devices": [
    {"name": "gfm", "bus": "B1", "mode": "GFM", "preset": "paper-demo", "op": {"P": 0.5, "Q": 0.1}},
    {"name": "gfl", "bus": "B2", "mode": "GFL", "preset": "paper-demo", "op": {"P": -0.3, "Q": 0.05}}
  ],
  "lines": [
    {"name": "L1", "from": "B1", "to": "B0", "Zg": 0.1, "Rg": 0.1, "T": 1.05},
    {"name": "L2", "from": "B2", "to": "B0", "Zg": 0.08, "Rg": 0.05},
    {"name": "Lf", "from": "grid", "to": "B0", "Zg": 0.2, "Rg": 0.2, "T": 1.05}
  ]}"#;

#[test]
fn a_line_with_an_off_nominal_ratio_gives_the_power_flows_injections_at_both_ends() {
    let spec = parse(RATIO);
    let np = NetworkParams::from_spec(&spec).unwrap();
    let pf = power_flow(&np).unwrap();
    let op = linearise_network(&spec).unwrap().op;
    assert!(np.lines.iter().filter(|l| l.t == 1.05).count() == 2);
    for l in &op.lines {
        // What goes in at both ends is what the series branch consumes.
        let (dp, dq) = (l.p_from + l.p_to - l.p_loss, l.q_from + l.q_to - l.q_loss);
        assert!(dp.abs() < 1e-9 && dq.abs() < 1e-9, "{l:?}: {dp:e} {dq:e}");
        assert!(l.p_loss > 0.0 && l.q_loss > 0.0, "{l:?}");
    }
    // Each bus sends into the network (pf.i_inj, pu of the system base)
    // what goes into its lines' ends there plus what its shunt takes,
    // (G - j w0 C) |v|^2.
    let (zb, w0) = (np.base.zbase, np.base.w0);
    for (k, bus) in np.buses.iter().enumerate() {
        let injected = pf.v[k] * pf.i_inj[k].conj();
        let shunt = Complex64::new(bus.g * zb, -w0 * bus.c * zb) * pf.v[k].norm_sqr();
        let into_lines: Complex64 = op
            .lines
            .iter()
            .map(|l| {
                let from = if l.from == bus.name { Complex64::new(l.p_from, l.q_from) } else { 0.0.into() };
                let to = if l.to == bus.name { Complex64::new(l.p_to, l.q_to) } else { 0.0.into() };
                from + to
            })
            .sum();
        assert!(
            (injected - into_lines - shunt).norm() < 1e-9,
            "bus {}: {injected} vs {into_lines} + {shunt}",
            bus.name
        );
    }
    // The devices' own readings (rated at the system base here) are the
    // powers into their lines.
    for (dev, line) in [("gfm", "L1"), ("gfl", "L2")] {
        let d = op.devices.iter().find(|d| d.name == dev).unwrap();
        let l = op.lines.iter().find(|l| l.name == line).unwrap();
        assert!((d.terminal.p - l.p_from).abs() < 1e-9 && (d.terminal.q - l.q_from).abs() < 1e-9, "{d:?} {l:?}");
    }
}
