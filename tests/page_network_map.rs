//! The network view's stability map card natively (issue 20): the page's
//! `net-map` job gives `analysis::map`'s cells (what `hvc map` prints), an
//! SCR axis is its line's Xg reciprocal, the key ignores the axes' own
//! values, the choice follows the locus parameter until the user picks,
//! the robust range holds over the whole x axis, a click sets both paths
//! and the URL keeps the axes.
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::map::{stability_map, stability_map_leading};
use hvc::analysis::modal::rightmost;
use hvc::analysis::network::modal::network_eigenvalues;
use hvc::model::network::NetworkSpec;
use hvc::page::design::MapSlice;
use hvc::page::design_view::{CellInfo, MapCells};
use hvc::page::jobs::{decode_map, Job, JobResult, JobSpec};
use hvc::page::network::editor::Edit;
use hvc::page::network::map_card::{
    axis_value, click_edits, map_axes, net_boundary_sentence, net_map_plot, net_map_readout, net_robust_sentence,
    NetAxis, NetMapChoice, NetMapRequest, NetMapSelect, NetRobustRequest,
};
use hvc::page::network::view::{page_from_query, NetView};
use hvc::plot::stability_map::{ColourBy, MapCell};

fn ring() -> NetView {
    let (v, errors) = NetView::from_query("net=net-ring");
    assert!(errors.is_empty(), "{errors:?}");
    v
}

fn small(x: NetAxis, y: NetAxis) -> NetMapRequest {
    NetMapRequest { coarse: 3, rows_per_slice: 2, ..NetMapRequest::new(x, y) }
}

/// Every slice of a `net-map` job for `req` over `spec`, as the worker
/// sends them.
fn run_job(spec: &NetworkSpec, req: &NetMapRequest) -> Vec<MapSlice> {
    let mut job = Job {
        id: 1.0,
        key: "k".into(),
        spec: JobSpec::NetMap { req: req.clone() },
        modes: vec![(0, spec.to_json())],
        delay_ms: 0.0,
        next: 0,
        share: Default::default(),
    };
    let mut out = vec![];
    while let Some(s) = job.step(|| 0.0) {
        assert_eq!(s.head.result, JobResult::NetMap { error: None });
        out.push(decode_map(&s.data).unwrap());
    }
    assert_eq!(out.len(), req.slices());
    out
}

#[test]
// The loops index three grids (drawn cells, max Re, min damping) together.
#[allow(clippy::needless_range_loop)]
fn the_pages_network_map_job_gives_the_cells_of_hvc_map() {
    let v = ring();
    let x = NetAxis { path: "lines.Lfeed.Zg".into(), from: 0.05, to: 0.7, n: 7 };
    let y = NetAxis { path: "devices.gfm.ctrl.kpv".into(), from: 0.01, to: 0.2, n: 5 };
    let req = small(x.clone(), y.clone());
    let slices = run_job(v.spec(), &req);
    assert!(slices[0].coarse && slices[0].nx == 3, "the coarse grid comes first");
    let mut cells = MapCells::default();
    cells.restart(&req, "k");
    for s in slices {
        cells.take(1.0, s);
    }
    assert_eq!(cells.cells_done, 35);
    let m = stability_map(v.spec(), x.axis(7), y.axis(5));
    let drawn = cells.cells(&req);
    let (mut stable, mut unstable, mut infeasible) = (0, 0, 0);
    for iy in 0..5 {
        for ix in 0..7 {
            match (drawn[iy][ix], m.max_re[iy][ix], m.min_damping[iy][ix]) {
                (MapCell::Value { max_re, min_damping }, Some(r), Some(z)) => {
                    assert_eq!((max_re, min_damping), (r, z), "cell {ix},{iy}");
                    if r < 0.0 {
                        stable += 1
                    } else {
                        unstable += 1
                    }
                }
                (MapCell::Infeasible, None, None) => infeasible += 1,
                (c, r, _) => panic!("cell {ix},{iy}: page {c:?}, map {r:?}"),
            }
        }
    }
    // The ring is stable for a feed between 0.105 and 0.608 pu and has no
    // power flow beyond about 0.63: the map has all three.
    assert!(stable > 0 && unstable > 0 && infeasible > 0, "{stable} {unstable} {infeasible}");
}

#[test]
fn an_scr_axis_maps_its_lines_xg_at_the_reciprocal() {
    let v = ring();
    let axes = map_axes(v.spec());
    let k = axes.iter().position(|p| p.path == "lines.Lfeed.Zg").unwrap();
    assert_eq!(axes[k + 1].path, "lines.Lfeed.SCR", "SCR is offered right after the line's Xg");
    assert!((axes[k + 1].value - 1.0 / 0.3).abs() < 1e-12);
    let scr = NetAxis { path: "lines.Lfeed.SCR".into(), from: 2.0, to: 8.0, n: 4 };
    let a = scr.axis(4);
    assert_eq!(a.path, "lines.Lfeed.Zg");
    assert_eq!(a.values, vec![0.5, 0.25, 1.0 / 6.0, 0.125]);
    let y = NetAxis { path: "devices.gfl.ctrl.kp_pll".into(), from: 0.2, to: 0.6, n: 2 };
    let cells = stability_map(v.spec(), a, y.axis(2));
    for (iy, &kp) in y.values().iter().enumerate() {
        for (ix, &s) in scr.values().iter().enumerate() {
            let spec = v.spec().with_param("lines.Lfeed.Zg", 1.0 / s).unwrap();
            let spec = spec.with_param("devices.gfl.ctrl.kp_pll", kp).unwrap();
            let r = network_eigenvalues(&spec).ok().and_then(|e| rightmost(&e)).map(|r| r.re);
            assert_eq!(cells.max_re[iy][ix], r, "SCR {s}, kp_pll {kp}");
        }
    }
    assert_eq!(axis_value(v.spec(), "lines.Lfeed.SCR"), Some(1.0 / 0.3));
    assert_eq!(axis_value(v.spec(), "lines.nope.SCR"), None);
}

#[test]
fn the_map_key_ignores_the_axes_values_and_the_step_but_not_another_parameter() {
    let mut v = ring();
    let req = v.map_request_now().unwrap();
    assert_eq!(req.x.path, v.path, "x starts on the locus parameter");
    assert_eq!((req.x.from, req.x.to), v.range);
    assert_ne!(req.y.path, req.x.path);
    let key = req.key(v.spec());
    for path in [req.x.path.clone(), req.y.path.clone()] {
        let value = v.spec().get_param(&path).unwrap() * 1.1;
        v.ed.apply(&Edit::Set { path, value }).unwrap();
    }
    assert_eq!(req.key(v.spec()), key, "moving the map's own parameters keeps the map");
    v.ed.apply(&Edit::Set { path: "lines.L12.Zg".into(), value: 0.12 }).unwrap();
    assert_ne!(req.key(v.spec()), key, "another parameter changes it");
}

#[test]
fn the_choice_follows_the_locus_parameter_until_the_user_picks_axes() {
    let mut v = ring();
    let first = v.map_request_now().unwrap();
    v.path = "lines.L12.Zg".into();
    v.range = (0.02, 0.3);
    let r = v.map_request_now().unwrap();
    assert_eq!((r.x.path.as_str(), r.x.from, r.x.to), ("lines.L12.Zg", 0.02, 0.3));
    assert_eq!(r.y, first.y, "y stays");
    let mut choice = v.map.clone();
    assert!(choice.select(&v, NetMapSelect::Y, "devices.hpll.S"));
    assert!(choice.custom);
    assert_eq!(choice.req.as_ref().unwrap().y.path, "devices.hpll.S");
    // Choosing the other axis's path swaps them.
    assert!(choice.select(&v, NetMapSelect::X, "devices.hpll.S"));
    let r = choice.req.clone().unwrap();
    assert_eq!((r.x.path.as_str(), r.y.path.as_str()), ("devices.hpll.S", "lines.L12.Zg"));
    assert!(!choice.select(&v, NetMapSelect::X, "devices.nobody.S"), "a path the network lacks changes nothing");
    assert!(!choice.select(&v, NetMapSelect::Metric, "zeta"));
    assert_eq!(choice.colour_by, Some(ColourBy::MinDamping));
    assert!(choice.set_ranges(&v, (1.0, 1.0), (0.1, 0.2)).unwrap_err().contains("two different ends"));
    assert_eq!(choice.req.clone().unwrap(), r, "a bad range keeps the request");
    choice.set_ranges(&v, (300.0, 900.0), (0.05, 0.25)).unwrap();
    assert_eq!(choice.req.clone().unwrap().x.to, 900.0);
    // The user's axes go when the network loses them.
    v.ed.apply(&Edit::RemoveDevice("hpll".into())).unwrap();
    let r = choice.request_now(&v).unwrap();
    assert!(!choice.custom && r.x.path == "lines.L12.Zg", "{r:?}");
}

#[test]
fn the_robust_range_is_stable_over_the_whole_x_axis_and_its_edges_are_not() {
    let v = ring();
    let req = NetMapRequest::new(
        NetAxis { path: "lines.Lfeed.Zg".into(), from: 0.15, to: 0.5, n: 100 },
        NetAxis { path: "devices.gfm.ctrl.kpv".into(), from: 0.005, to: 0.3, n: 100 },
    );
    let rr = NetRobustRequest { p: NetAxis { n: 13, ..req.y.clone() }, over: NetAxis { n: 8, ..req.x.clone() } };
    let r = rr.run(v.spec()).unwrap();
    assert!(!r.is_empty(), "the ring's preset point is robust over 0.15..0.5 pu");
    let stable_everywhere = |kpv: f64| {
        rr.over.axis(8).values.iter().all(|&zg| {
            let s = v.spec().with_param("lines.Lfeed.Zg", zg).unwrap();
            let s = s.with_param("devices.gfm.ctrl.kpv", kpv).unwrap();
            network_eigenvalues(&s).ok().and_then(|e| rightmost(&e)).is_some_and(|r| r.re < 0.0)
        })
    };
    for [lo, hi] in &r {
        assert!(lo < hi);
        assert!(stable_everywhere(0.5 * (lo + hi)), "{lo}..{hi}");
        // An edge inside the scan is where robustness is lost.
        if *hi < 0.3 - 1e-9 {
            assert!(!stable_everywhere(hi + 0.01), "beyond {hi}");
        }
        if *lo > 0.005 + 1e-9 {
            assert!(!stable_everywhere(lo - 0.01), "below {lo}");
        }
    }
    let s = net_robust_sentence("kpv", "Xg", &rr, &r);
    assert!(s.starts_with("Robust range: kpv keeps the network stable for every Xg in 0.15..0.5 from "), "{s}");
    let same =
        NetRobustRequest { over: NetAxis { path: "lines.Lfeed.SCR".into(), from: 2.0, to: 6.0, n: 8 }, ..rr.clone() };
    assert!(same.run(v.spec()).is_ok());
    let bad = NetRobustRequest { p: NetAxis { path: "lines.Lfeed.SCR".into(), from: 2.0, to: 6.0, n: 8 }, ..rr };
    assert!(bad.run(v.spec()).unwrap_err().contains("another y parameter"));
}

#[test]
fn a_click_sets_both_paths_and_an_scr_as_its_lines_xg() {
    let mut v = ring();
    let req = NetMapRequest::new(
        NetAxis { path: "lines.Lfeed.SCR".into(), from: 2.0, to: 8.0, n: 100 },
        NetAxis { path: "devices.gfm.ctrl.kpv".into(), from: 0.01, to: 0.2, n: 100 },
    );
    v.ed.apply_all(&click_edits(&req, 4.0, 0.123456)).unwrap();
    assert_eq!(v.spec().get_param("lines.Lfeed.Zg").unwrap(), 0.25);
    assert_eq!(v.spec().get_param("devices.gfm.ctrl.kpv").unwrap(), 0.1235);
    let plot = net_map_plot(&v, &v.map, &MapCells::default(), &req);
    assert_eq!(plot.current, Some((4.0, 0.1235)));
    assert!(plot.title.contains("SCR") && plot.x_label.contains("Lfeed"), "{}", plot.title);
}

#[test]
fn the_boundary_line_reads_the_row_of_the_current_y() {
    let v = ring();
    let kpv = v.spec().get_param("devices.gfm.ctrl.kpv").unwrap();
    let req = small(
        NetAxis { path: "lines.Lfeed.Zg".into(), from: 0.05, to: 0.7, n: 27 },
        NetAxis { path: "devices.gfm.ctrl.kpv".into(), from: 0.5 * kpv, to: 1.5 * kpv, n: 3 },
    );
    let mut cells = MapCells::default();
    cells.restart(&req, "k");
    assert_eq!(net_boundary_sentence(&v, &cells, &req), "", "no row yet");
    for s in run_job(v.spec(), &req) {
        cells.take(1.0, s);
    }
    let s = net_boundary_sentence(&v, &cells, &req);
    assert!(s.starts_with("Boundary at gfm (GFM): kpv"), "{s}");
    // The ring's feed boundaries: about 0.105 and 0.608 pu (its preset's
    // description), when kpv is the preset's.
    assert!(s.contains("Line Lfeed: Xg (pu) = 0.1"), "{s}");
}

#[test]
fn the_url_keeps_the_maps_axes_and_metric_and_refuses_what_the_network_lacks() {
    let mut v = ring();
    assert!(v.map_select(NetMapSelect::Y, "devices.gfm.ctrl.kpv"));
    assert!(!v.map_select(NetMapSelect::Metric, "zeta"));
    let q = v.to_query();
    assert!(q.contains("&map=lines.Lfeed.Zg:0.05:0.65:100:devices.gfm.ctrl.kpv:"), "{q}");
    assert!(q.contains("&metric=zeta"), "{q}");
    let (net, _, back, errors) = page_from_query(&format!("?{q}"));
    assert!(net && errors.is_empty(), "{errors:?}");
    assert_eq!(back.map.req, v.map.req);
    assert_eq!(back.map.colour_by, Some(ColourBy::MinDamping));
    let (_, _, d, errors) = page_from_query("?view=network&net=net-ring&map=lines.X.Zg:0:1:10:devices.gfm.S:1:2:10");
    assert!(d.map.req.is_none() && errors.len() == 1 && errors[0].starts_with("URL parameter map:"), "{errors:?}");
    let (_, _, _, errors) = page_from_query("?view=network&net=net-ring&metric=blue");
    assert_eq!(errors.len(), 1, "{errors:?}");
}

#[test]
fn the_network_map_runs_after_the_networks_run_and_bad_input_is_an_error_slice() {
    use hvc::page::jobs::JobKind;
    use hvc::page::queue::JobQueue;
    let v = ring();
    let req = small(
        NetAxis { path: "lines.Lfeed.Zg".into(), from: 0.1, to: 0.5, n: 2 },
        NetAxis { path: "devices.gfm.ctrl.kpv".into(), from: 0.01, to: 0.2, n: 2 },
    );
    let mk = |id: f64, spec: JobSpec, json: &str| Job {
        id,
        key: "k".into(),
        spec,
        modes: vec![(0, json.to_string())],
        delay_ms: 0.0,
        next: 0,
        share: Default::default(),
    };
    // Unreadable networks: each slice an instant error, in rank order.
    let mut q = JobQueue::default();
    q.push(mk(1.0, JobSpec::NetMap { req: req.clone() }, "x"));
    q.push(mk(2.0, JobSpec::NetTd, "x"));
    let first = q.run_slice(|| 0.0).slice.unwrap().head.result;
    assert_eq!(first.kind(), JobKind::NetTd, "the run goes first");
    let second = q.run_slice(|| 0.0).slice.unwrap().head.result;
    assert!(matches!(second, JobResult::NetMap { error: Some(_) }), "{second:?}");
    // A path the network lacks: every slice says so, nothing panics.
    let bad = NetMapRequest { x: NetAxis { path: "lines.nope.Zg".into(), ..req.x.clone() }, ..req };
    let mut job = mk(3.0, JobSpec::NetMap { req: bad }, &v.spec().to_json());
    let s = job.step(|| 0.0).unwrap();
    match s.head.result {
        JobResult::NetMap { error: Some(e) } => assert!(e.contains("lines.nope.Zg"), "{e}"),
        r => panic!("{r:?}"),
    }
}

#[test]
// The loops index the page's cells and hvc map's grids together.
#[allow(clippy::needless_range_loop)]
fn the_network_maps_cells_carry_hvc_maps_frequencies_and_leaders_into_the_readout() {
    let v = ring();
    let x = NetAxis { path: "lines.Lfeed.Zg".into(), from: 0.05, to: 0.7, n: 7 };
    let y = NetAxis { path: "devices.gfm.ctrl.kpv".into(), from: 0.01, to: 0.2, n: 3 };
    let req = small(x.clone(), y.clone());
    let mut cells = MapCells::default();
    cells.restart(&req, "k");
    for s in run_job(v.spec(), &req) {
        cells.take(1.0, s);
    }
    let (m, leading) = stability_map_leading(v.spec(), x.axis(7), y.axis(3));
    let choice = NetMapChoice::default();
    let (mut infeasible, mut led, mut texts) = (0, 0, std::collections::BTreeSet::new());
    for iy in 0..3 {
        for ix in 0..7 {
            // The leader is found for the cell under the pointer, on demand.
            if cells.leader_wanted(ix, iy) {
                cells.set_leader(1.0, (ix, iy), req.leader(v.spec(), ix, iy));
            }
            let r = net_map_readout(&v, &choice, &cells, &req, ix, iy).unwrap();
            assert!(r.text.starts_with("Line Lfeed: Xg = "), "{}", r.text);
            match (cells.cell_at(&req, ix, iy).unwrap(), m.reading(ix, iy)) {
                (CellInfo::Value { reading, leading: lead, coarse: false, finding_leader: false }, Some(c)) => {
                    assert_eq!(reading, c, "cell {ix},{iy}");
                    let want = leading[iy][ix].as_ref().map(|l| (l.device.clone(), l.state.clone()));
                    assert_eq!(lead, want, "cell {ix},{iy}");
                    if let Some((d, s)) = lead {
                        let s = s.strip_prefix(&format!("{d}.")).unwrap_or(&s).to_string();
                        assert!(r.text.contains(&format!(", top state {s}")), "{}", r.text);
                        led += 1;
                    }
                    assert_eq!(r.verdict, if c.max_re < 0.0 { "stable" } else { "unstable" });
                }
                (CellInfo::Infeasible, None) => {
                    assert!(r.text.contains("infeasible: no operating point"), "{}", r.text);
                    infeasible += 1;
                }
                (c, r) => panic!("cell {ix},{iy}: page {c:?}, map {r:?}"),
            }
            texts.insert(r.text);
        }
    }
    assert!(infeasible > 0 && led > 0, "{infeasible} {led}");
    assert_eq!(texts.len(), 21, "every cell reads differently");
}

/// The map each network preset opens with has a y axis that moves the
/// spectrum: its two ends give different eigenvalues (net-ring's first
/// gain path is its GFL unit's `kpv`, which no GFL loop reads, so a map
/// over it would be flat along y).
#[test]
fn every_preset_opens_its_map_over_a_y_path_that_acts() {
    for p in hvc::model::network::presets::NETWORK_PRESETS {
        let (mut v, errors) = NetView::from_query(&format!("net={}", p.name));
        assert!(errors.is_empty(), "{errors:?}");
        let req = v.map_request_now().unwrap();
        let ends: Vec<Vec<(f64, f64)>> = [req.y.from, req.y.to]
            .iter()
            .map(|&y| {
                let s = v.spec().with_param(&req.y.path, y).unwrap();
                let mut e: Vec<(f64, f64)> = network_eigenvalues(&s).unwrap().iter().map(|z| (z.re, z.im)).collect();
                e.sort_by(|a, b| a.partial_cmp(b).unwrap());
                e
            })
            .collect();
        let moved =
            ends[0].iter().zip(&ends[1]).map(|(a, b)| (a.0 - b.0).abs() + (a.1 - b.1).abs()).fold(0.0, f64::max);
        assert!(moved > 1e-3, "{}: y = {} moves no eigenvalue ({moved:e})", p.name, req.y.path);
    }
}
