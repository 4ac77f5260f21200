//! What the network view shows, natively (`page::network::present`) and
//! its `data-*` attributes from one snapshot (`page::network::snapshot`):
//! the poles grouped by the device leading each, the readouts' boundary,
//! the selected pole's bars, the Bode curves, and a mode the paper does not
//! name shown by its own name.
#![cfg(not(target_arch = "wasm32"))]

use hvc::model::mode::{AxisLoop, Mode, SyncKind};
use hvc::page::compute::{Crossing, Locus};
use hvc::page::network::editor::Edit;
use hvc::page::network::present::{bode_curves, pole_info, pole_map_now, readouts};
use hvc::page::network::snapshot::{Drawn, NetSnapshot};
use hvc::page::network::view::{NetView, NET_BODE_POINTS};
use hvc::plot::diagram::DiagramHit;
use std::rc::Rc;

fn computed() -> NetView {
    let mut v = NetView::default();
    v.compute_now(|| 0.0);
    v.keep_selection();
    v
}

#[test]
fn the_snapshot_groups_every_pole_under_the_device_that_leads_it() {
    let v = computed();
    let Some(Ok(now)) = &v.now else { panic!("the default network has a reading") };
    let drawn = Drawn {
        pole_draws: 3,
        diagram_devices: 2,
        highlight: Some(DiagramHit::Line("L1".into())),
        ..Default::default()
    };
    let s = NetSnapshot::of(&v, &drawn);
    let poles: serde_json::Value = serde_json::from_str(s.get("net-pole-map", "data-poles").unwrap()).unwrap();
    let poles = poles.as_object().unwrap();
    let total: usize = poles.values().map(|p| p.as_array().unwrap().len()).sum();
    assert_eq!(total, now.eigs.len(), "every pole once");
    let owners: Vec<&str> = s.get("net-pole-map", "data-owners").unwrap().split(',').collect();
    assert_eq!(owners.len(), poles.len());
    assert!(owners.iter().all(|o| poles.contains_key(*o)));
    assert_eq!(s.get("net-readouts", "data-stable"), Some(if now.max_re < 0.0 { "true" } else { "false" }));
    assert_eq!(s.get("net-pole-map", "data-param"), Some(v.path.as_str()));
    assert_eq!(s.get("net-pole-map", "data-draws"), Some("3"));
    // The diagram's attributes are those of the diagram drawn, not of the
    // network now.
    assert_eq!(s.get("diagram", "data-devices"), Some("2"));
    assert_eq!(s.get("diagram", "data-highlight"), Some("line:L1"));
    // A selected pole: its bars are its participation by device.
    let z = v.selected.expect("a pole is selected by default");
    assert_eq!(s.get("net-pole-map", "data-selected").unwrap(), format!("{},{}", z.re, z.im.abs()));
    let bars = pole_info(&v).bars;
    assert_eq!(s.get("net-pf", "data-bars").unwrap(), bars.len().to_string());
    let sum: f64 = bars.iter().map(|b| b.1).sum();
    assert!((sum - 1.0).abs() < 0.01, "shares sum to one: {sum}");
}

#[test]
fn no_reading_no_poles_and_no_verdict() {
    let mut v = NetView::default();
    assert!(pole_map_now(&v).series.is_empty());
    let s = NetSnapshot::of(&v, &Drawn::default());
    assert_eq!(s.get("net-readouts", "data-stable"), Some("none"));
    assert_eq!(s.get("net-pole-map", "data-poles"), Some("{}"));
    v.selected = None;
    assert!(pole_info(&v).html.contains("click a pole"));
}

#[test]
fn the_boundary_readout_names_its_value_frequency_and_devices_and_says_when_it_is_stale() {
    let mut v = computed();
    let crossing = Crossing {
        zg: 0.5,
        freq_hz: 12.3456,
        unstable_above: true,
        states: vec![("gfl.i_ld".into(), 0.4), ("gfm.v_cd".into(), 0.3), ("gfl.gi_d".into(), 0.2)],
    };
    let locus = Locus { crossings: vec![crossing], ..Default::default() };
    v.loci = Some((v.loci_key(), Rc::new(locus.clone())));
    let r = readouts(&v);
    assert_eq!((r.crit.as_str(), r.crit_f.as_str(), r.pending), ("0.5", "12.346", false));
    assert!(r.html.contains("(unstable above it), a 12.3 Hz mode of gfl 60 %, gfm 30 %"), "{}", r.html);
    assert!(!r.html.contains("updating"));
    v.loci = Some(("an older network".into(), Rc::new(locus)));
    let r = readouts(&v);
    assert!(r.pending && r.html.contains("updating"), "{}", r.html);
    v.loci = None;
    assert!(readouts(&v).html.contains("computing the locus"));
}

#[test]
fn the_bode_plot_has_the_device_at_the_bus_and_the_rest_of_the_system() {
    let mut v = computed();
    v.compute_bode();
    let c = bode_curves(&v);
    assert_eq!(c.symbol, "Y+");
    assert!(c.error.is_empty(), "{}", c.error);
    assert_eq!(c.mag.len(), 2);
    assert_eq!(c.phase.len(), 2);
    assert!(c.mag[0].label.contains(&format!("(device at {})", v.bus)), "{}", c.mag[0].label);
    assert!(c.mag.iter().all(|s| s.points.len() == NET_BODE_POINTS && s.points.iter().all(|p| p.1 > 0.0)));
    v.entry = "ym".into();
    assert_eq!(bode_curves(&v).symbol, "Y\u{2212}");
}

#[test]
fn a_mode_the_paper_does_not_name_is_shown_by_its_own_name() {
    let mut v = NetView::default();
    let dev = v.spec().devices[0].name.clone();
    let odd = Mode { sync: SyncKind::Pll, d_loop: AxisLoop::Voltage, q_loop: AxisLoop::Voltage };
    assert!(odd.name().is_none());
    v.ed.apply(&Edit::SetMode { device: dev.clone(), mode: odd }).unwrap();
    let label = v.owner_label(&dev);
    assert_eq!(label, format!("{dev} ({odd})"));
    assert!(!label.contains("(mode)"), "{label}");
    assert_eq!(v.owner_label("network"), "lines and buses");
}

#[test]
fn the_csv_downloads_hold_every_pole_each_bode_point_and_the_selected_poles_shares() {
    use hvc::page::network::csv::{admittance_csv, participation_csv, pole_csv, td_csv};
    let mut v = computed();
    v.compute_bode();
    let Some(Ok(now)) = &v.now else { panic!("a reading") };
    let poles = pole_csv(&v);
    assert_eq!(poles.lines().filter(|l| l.starts_with("pole,")).count(), now.eigs.len());
    assert!(poles.starts_with(&format!("# poles at {} = ", v.path)));
    let y = admittance_csv(&v);
    // The device at the bus and the rest of the system at every frequency.
    assert_eq!(y.lines().filter(|l| l.contains(",device,")).count(), NET_BODE_POINTS);
    assert_eq!(y.lines().filter(|l| l.contains(",rest,")).count(), NET_BODE_POINTS);
    assert!(y.lines().filter(|l| l.contains(",rest,")).all(|l| l.split(',').count() == 14));
    let pf = participation_csv(&v);
    assert!(pf.starts_with("# pole ") && pf.lines().count() > 3, "{pf}");
    assert_eq!(td_csv(&v), "t_s\n", "no run yet");
}

/// Without an infinite bus (simplus-4bus) the readout says which
/// eigenvalue is the reference mode and judges stability without it; with
/// one (the default network) it says nothing of the kind.
#[test]
fn the_readout_names_the_reference_mode_of_a_network_without_an_infinite_bus() {
    let v = computed();
    assert!(!readouts(&v).html.contains("reference mode"));
    let mut v = NetView::default();
    v.load_preset("simplus-4bus").unwrap();
    v.compute_now(|| 0.0);
    let now = v.now.as_ref().unwrap().as_ref().unwrap();
    assert_eq!(now.modes.iter().filter(|m| m.reference).count(), 1);
    assert!(now.max_re < 0.0, "stable without the reference mode: {}", now.max_re);
    let html = readouts(&v).html;
    assert!(html.contains("45 states, one of them the reference mode at 0"), "{html}");
    assert!(html.contains("stable"), "{html}");
}

/// At a SimplusGT machine's bus the Bode plot adds SimplusGT's closed-loop
/// bus admittance (dashed), the same |Y+| as the analysis gives; at the
/// paper inverter's bus of the default network there is none.
#[test]
fn a_machine_bus_shows_simplus_closed_loop_admittance_beside_the_rest() {
    use hvc::analysis::network::bus_admittance::closed_loop_at_bus;
    let mut v = computed();
    v.compute_bode();
    assert!(v.closed_loop.is_none());
    assert_eq!(bode_curves(&v).mag.len(), 2);
    let mut v = NetView::default();
    v.load_preset("simplus-4bus").unwrap();
    v.compute_now(|| 0.0);
    v.bus = "B3".into();
    v.compute_bode();
    let c = bode_curves(&v);
    let cl = c.mag.iter().find(|s| s.label.starts_with("closed loop at B3")).expect("a closed-loop curve");
    assert!(cl.dashed && cl.points.len() == v.freqs.len());
    let lin = &v.now.as_ref().unwrap().as_ref().unwrap().lin;
    let want = closed_loop_at_bus(lin, "B3").unwrap().curve(&v.freqs).unwrap();
    for ((f, m), w) in cl.points.iter().zip(&want) {
        assert!(
            (f - w.f_hz).abs() < 1e-12 && (m - w.y_plus.norm()).abs() <= 1e-9 * w.y_plus.norm(),
            "{f}: {m} vs {}",
            w.y_plus.norm()
        );
    }
}

/// The run's P axis says which base: an inverter's own rating, the system
/// base for SimplusGT's devices.
#[test]
fn the_waveform_axis_names_the_base_of_each_kind() {
    use hvc::page::network::present::waveforms;
    assert_eq!(waveforms(&computed()).0, "P  (pu of its rating)");
    let mut v = NetView::default();
    v.load_preset("simplus-4bus").unwrap();
    assert_eq!(waveforms(&v).0, "P  (pu of the system base)");
}

/// The `Y+` plot at a machine's bus as SimplusGT draws it: two sides, the
/// closed loop at `-f` and `+f` as the analysis evaluates it there directly
/// (the plot takes `-f` from `conj(Y_dq-(f))`), the machine alone as the
/// device, the rest with the bus's shunt C, and the SVG draws all three.
#[test]
fn the_two_sided_plot_at_a_machine_bus_holds_simplus_closed_loop_at_minus_and_plus_f() {
    use hvc::analysis::network::bus_admittance::{closed_loop_at_bus, machine_alone};
    use hvc::analysis::network::port::cut_at_bus;
    use hvc::analysis::port::Workspace;
    use hvc::page::network::present::bus_admittance_plot;
    use hvc::plot::bus_admittance::{panels, two_sided_bode_svg};
    use num_complex::Complex64;
    let mut v = NetView::default();
    v.load_preset("simplus-4bus").unwrap();
    v.compute_now(|| 0.0);
    v.bus = "B3".into();
    v.compute_bode();
    let (plot, note) = bus_admittance_plot(&v).expect("a plot at B3");
    assert!(note.contains("SimplusGT's bus admittance"), "{note}");
    assert_eq!(plot.curves.len(), 3, "device, rest and closed loop");
    let p = panels(&plot);
    let lin = &v.now.as_ref().unwrap().as_ref().unwrap().lin;
    let sys = &lin.system;
    let cl = closed_loop_at_bus(lin, "B3").unwrap();
    let bus = &sys.buses[sys.bus_index("B3").unwrap()];
    let (mc, o) = (&sys.machines[bus.machine.unwrap()], bus.offset.unwrap());
    let vb = [lin.x0[o] / sys.base.vdq, lin.x0[o + 1] / sys.base.vdq];
    let alone = machine_alone(&mc.m, &lin.x0[mc.offset..mc.offset + mc.n], vb).unwrap();
    let cut = cut_at_bus(lin, "B3").unwrap();
    let mut ws = Workspace::default();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-8 * b.abs().max(1e-12);
    for (side, sign) in [(&p.neg_mag, -1.0), (&p.pos_mag, 1.0)] {
        assert_eq!(side[2].points.len(), v.freqs.len());
        for k in 0..v.freqs.len() {
            let (fa, m_cl) = side[2].points[k];
            let f = sign * fa;
            let want = cl.point(f, &mut ws).unwrap().y_plus.norm();
            assert!(close(m_cl, want), "closed loop at {f} Hz: plotted {m_cl}, analysis {want}");
            let dev = alone.point(f, &mut ws).unwrap().y_plus.norm();
            assert!(close(side[0].points[k].1, dev), "machine alone at {f} Hz");
            // The rest: lines and shunt G as cut, plus (s C) I + w0 C J.
            let s = Complex64::new(0.0, 2.0 * std::f64::consts::PI * f);
            let zb = Complex64::new(cut.zbase, 0.0);
            let (cs, cw) = (s * bus.c, Complex64::new(sys.base.w0 * bus.c, 0.0));
            let yc = nalgebra::Matrix2::new(cs, -cw, cw, cs);
            let yr = (cut.y_rest_grid(s, &mut ws).unwrap() + yc) * zb;
            let j = Complex64::i();
            let rest = ((yr[(0, 0)] + yr[(1, 1)] + j * (yr[(1, 0)] - yr[(0, 1)])) * 0.5).norm();
            assert!(close(side[1].points[k].1, rest), "rest at {f} Hz: {} vs {rest}", side[1].points[k].1);
        }
    }
    let svg = two_sided_bode_svg(&plot, 1000, 700).unwrap();
    assert!(svg.contains("closed loop at B3") && svg.contains("rest of the system seen from B3"));
}

/// A bus without a device: the rest and the closed loop, which is the
/// rest itself, and a sentence saying so.
#[test]
fn the_two_sided_plot_at_a_bus_without_a_device_says_the_closed_loop_is_the_rest() {
    use hvc::page::network::present::bus_admittance_plot;
    let mut v = NetView::default();
    v.load_preset("net-feeder").unwrap();
    v.compute_now(|| 0.0);
    v.bus = "B0".into();
    v.compute_bode();
    let (plot, note) = bus_admittance_plot(&v).expect("a plot at B0");
    assert!(note.contains("holds no device"), "{note}");
    assert_eq!(plot.curves.len(), 2);
    assert_eq!(plot.curves[0].points, plot.curves[1].points);
    assert_eq!(plot.curves[0].points.len(), 2 * v.freqs.len());
    // At a paper inverter's bus the closed loop is the two in series.
    v.bus = v.spec().devices[0].bus.clone();
    v.compute_bode();
    let (plot, note) = bus_admittance_plot(&v).unwrap();
    assert!(note.contains("in series"), "{note}");
    assert_eq!(plot.curves.len(), 3);
}

/// Importing SimplusGT's GFM infinite-bus example on the page says, in words, that a
/// shunt was added at every shunt-less apparatus bus; a preset clears it.
#[test]
fn a_simplus_import_says_which_buses_got_an_added_shunt() {
    let text = std::fs::read_to_string(
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/simplus/GfmInverterInfiniteBus.json"),
    )
    .unwrap();
    let v0: serde_json::Value = serde_json::from_str(&text).unwrap();
    let (_, notes) = hvc::model::simplus::convert(&v0).unwrap();
    assert!(!notes.is_empty(), "the GFM example has a shunt-less apparatus bus");
    let mut v = NetView::default();
    v.load_file("GfmInverterInfiniteBus.json", &text).unwrap();
    assert_eq!(v.import_notes.len(), notes.len());
    for (n, s) in notes.iter().zip(&v.import_notes) {
        assert!(s.contains(&n.to_string()) && s.contains("SimplusGT"), "{s}");
    }
    v.load_preset("simplus-4bus").unwrap();
    assert!(v.import_notes.is_empty());
    v.load_file("net.json", &v.spec().to_json()).unwrap();
    assert!(v.import_notes.is_empty(), "a network file adds nothing");
}

#[test]
fn the_readouts_name_the_parameter_by_its_label_in_its_unit() {
    let mut v = hvc::page::network::view::NetView::default();
    v.load_preset("net-feeder").unwrap();
    v.compute_now(|| 0.0);
    let r = readouts(&v);
    assert!(r.html.contains("<b>At gfm (GFM): rating S = 1 kVA</b>"), "{}", r.html);
    assert!(!r.html.contains("devices.gfm.S"), "{}", r.html);
}
