//! The design aids' view-model natively: the map request kept valid as the
//! page changes, the map's cells as its slices arrive, the boundary
//! sentence, the ranked parameters of a pole and controls set from a map
//! click.
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::map::{stability_map_leading, MapAxis};
use hvc::model::mode::Mode;
use hvc::model::network::NetworkSpec;
use hvc::page::catalogue::Affects;
use hvc::page::compute::now;
use hvc::page::design::{default_request, MapSlice};
use hvc::page::design_text::{design_map_readout, mode_words};
use hvc::page::design_view::{
    cell_under, pole_ranking, ranking_key, robust_request, row_crossings, set_controls, CellInfo, MapCells, MapChoice,
    MapPointer, MapSelect, PointerAct, TOP,
};
use hvc::page::state::PageState;
use hvc::plot::stability_map::{ColourBy, MapCell};
use num_complex::Complex64;

#[test]
fn the_map_follows_the_shown_modes_and_the_sweep_until_the_user_chooses() {
    let mut st = PageState::default_page();
    let mut c = MapChoice::default();
    let req = c.request_now(&st);
    assert_eq!(req, default_request(&st));
    assert_eq!((req.x.id.as_str(), req.x.from, req.x.to), ("zg", st.sweep.0, st.sweep.1));
    // The sweep moves: Zg on x follows it.
    st.sweep = (0.2, 0.6);
    assert_eq!((c.request_now(&st).x.from, c.request_now(&st).x.to), (0.2, 0.6));
    // The user types a range: it stays.
    let y = c.request_now(&st).y;
    c.set_ranges(&st, (0.3, 0.5), (y.from, y.to)).unwrap();
    st.sweep = (0.1, 0.9);
    assert_eq!((c.request_now(&st).x.from, c.request_now(&st).x.to), (0.3, 0.5));
    // The map's mode is hidden: the map moves to a shown one.
    let mode = c.request_now(&st).mode;
    st.shown[mode] = false;
    let req = c.request_now(&st);
    assert!(st.shown[req.mode] && req.mode != mode, "mode {}", req.mode);
}

#[test]
fn the_selects_change_the_request_and_the_metric_only_recolours() {
    let st = PageState::default_page();
    let mut c = MapChoice::default();
    let before = c.request_now(&st);
    assert!(!c.select(&st, MapSelect::Metric, "zeta"));
    assert_eq!(c.colour_by, Some(ColourBy::MinDamping));
    assert_eq!(c.req.as_ref(), Some(&before));
    assert!(c.select(&st, MapSelect::Y, "kpv"));
    assert!(c.custom_y && c.request_now(&st).y.id == "kpv");
    assert!(c.select(&st, MapSelect::Mode, "0"));
    assert_eq!(c.request_now(&st).mode, 0);
    assert_eq!(c.request_now(&st).y.id, "kpv", "a chosen y stays with the mode");
    // Not a number: nothing changes.
    let now = c.request_now(&st);
    assert!(!c.select(&st, MapSelect::Mode, "GFM"));
    assert_eq!(c.request_now(&st), now);
}

#[test]
fn ranges_that_make_no_map_are_refused_and_the_request_kept() {
    let st = PageState::default_page();
    let mut c = MapChoice::default();
    let before = c.request_now(&st);
    let e = c.set_ranges(&st, (f64::NAN, 0.5), (before.y.from, before.y.to)).unwrap_err();
    assert!(!e.is_empty());
    assert_eq!(c.request_now(&st), before);
    assert!(!c.custom_x);
}

fn slice(coarse: bool, row0: usize, nx: usize, ny: usize, rows: &[Vec<Option<f64>>]) -> MapSlice {
    MapSlice { coarse, row0, nx, ny, max_re: rows.to_vec(), min_damping: rows.to_vec(), ..MapSlice::default() }
}

#[test]
fn cells_come_from_the_coarse_grid_until_their_row_is_in() {
    let st = PageState::default_page();
    let mut req = default_request(&st);
    (req.x.n, req.y.n) = (4, 3);
    let mut m = MapCells::default();
    m.restart(&req, "k1");
    assert!(m.cells(&req).iter().flatten().all(|c| *c == MapCell::Pending));
    let v = m.version;
    m.take(7.0, slice(true, 0, 2, 2, &[vec![Some(-1.0), Some(1.0)], vec![None, Some(2.0)]]));
    assert!(m.version > v && m.job == 7.0 && m.cells_done == 0);
    let cells = m.cells(&req);
    assert_eq!(cells[0][0], MapCell::Value { max_re: -1.0, min_damping: -1.0 });
    assert_eq!(cells[0][3], MapCell::Value { max_re: 1.0, min_damping: 1.0 }, "nearest coarse cell");
    assert_eq!(cells[2][0], MapCell::Infeasible);
    m.take(7.0, slice(false, 1, 4, 3, &[vec![Some(-3.0); 4]]));
    m.take(7.0, slice(false, 1, 4, 3, &[vec![Some(-3.0); 4]]));
    assert_eq!(m.cells_done, 4, "a row counted once");
    assert_eq!(m.cells(&req)[1][2], MapCell::Value { max_re: -3.0, min_damping: -3.0 });
    assert_eq!(m.total(Some(&req)), 12);
}

#[test]
fn a_complete_map_leaves_its_boundary_for_the_next_one_over_the_same_axes() {
    let st = PageState::default_page();
    let mut req = default_request(&st);
    (req.x.n, req.y.n) = (3, 2);
    let mut m = MapCells::default();
    m.restart(&req, "a");
    m.take(
        1.0,
        slice(false, 0, 3, 2, &[vec![Some(-1.0), Some(-1.0), Some(1.0)], vec![Some(-1.0), Some(1.0), Some(1.0)]]),
    );
    m.restart(&req, "b");
    assert_eq!(m.prev.len(), 2);
    assert!(!m.previous_boundary(&req).is_empty());
    // Another axis: the old boundary means nothing there.
    let mut other = req.clone();
    other.y.id = "kpv".into();
    m.restart(&other, "c");
    assert!(m.prev.is_empty() && m.previous_boundary(&other).is_empty());
}

#[test]
fn the_boundary_sentence_names_where_the_current_row_changes_sign() {
    assert_eq!(row_crossings(&[0.0, 1.0, 2.0], &[Some(-1.0), Some(1.0), None]), vec![0.5]);
    assert!(row_crossings(&[0.0, 1.0], &[Some(-1.0), Some(-2.0)]).is_empty());
    let st = PageState::default_page();
    let mut req = default_request(&st);
    req.x.n = 3;
    req.y.n = 2;
    let y_now = hvc::page::design::param_by_id(&req.y.id).map(|p| (p.num().get)(&st)).unwrap();
    req.y.from = y_now;
    req.y.to = y_now * 2.0;
    let xs = req.x.values();
    let mut m = MapCells::default();
    m.restart(&req, "a");
    assert_eq!(m.boundary_sentence(&st, &req).as_deref(), Some(""), "the row is not in yet");
    m.take(1.0, slice(false, 0, 3, 2, &[vec![Some(-1.0), Some(1.0), Some(1.0)], vec![Some(-1.0); 3]]));
    let s = m.boundary_sentence(&st, &req).unwrap();
    let at = (xs[0] + xs[1]) / 2.0;
    assert!(s.starts_with("Boundary at ") && s.contains(&format!("{}", hvc::page::catalogue::round_sig(at, 3))), "{s}");
    assert!(!s.contains("before the last change"), "{s}");
    m.restart(&req, "b");
    m.take(2.0, slice(false, 0, 3, 2, &[vec![Some(-1.0); 3], vec![Some(-1.0); 3]]));
    let s = m.boundary_sentence(&st, &req).unwrap();
    assert!(s.contains("none in the map's range") && s.contains("before the last change"), "{s}");
    let mut off = req.clone();
    off.x.id = "nope".into();
    assert_eq!(m.boundary_sentence(&st, &off), None);
}

#[test]
fn a_map_click_sets_controls_rounded_inside_their_range_or_says_why_not() {
    let st = PageState::default_page();
    let (st2, affects) = set_controls(&st, &[("zg", 0.123456), ("kpv", 1e9)]).unwrap();
    assert_eq!(st2.sc.zg, 0.1235);
    assert_eq!(affects, Affects::Model);
    let kpv = hvc::page::catalogue::NUMS.iter().find(|n| n.id == "kpv").unwrap();
    assert_eq!((kpv.get)(&st2), kpv.max);
    let (_, affects) = set_controls(&st, &[("zg", 0.3)]).unwrap();
    assert_eq!(affects, Affects::Zg);
    let (same, _) = set_controls(&st, &[("no-such-control", 1.0)]).unwrap();
    assert_eq!(same, st);
}

#[test]
fn a_poles_parameters_are_ranked_largest_shift_first() {
    let st = PageState::default_page();
    let gfl = Mode::PAPER.iter().position(|m| m.1 == Mode::GFL).unwrap();
    let p = hvc::model::params::Params::from_scenario(&st.scenario(Mode::GFL)).unwrap();
    let n = now(&p).unwrap();
    let m = n.least_damped().unwrap();
    let z = Complex64::new(m.eigenvalue[0], -m.eigenvalue[1]);
    let (rows, top) = pole_ranking(&st, gfl, z).unwrap();
    assert!(!rows.is_empty() && rows.len() <= TOP);
    assert_eq!(top.as_deref(), Some(rows[0].param.as_str()));
    assert!(rows.windows(2).all(|w| w[0].re_scaled.abs() >= w[1].re_scaled.abs()));
    assert!(rows.iter().any(|r| r.control.is_some()), "{rows:?}");
    // A pole and its conjugate are one ranking.
    assert_eq!(ranking_key(&st, gfl, z), ranking_key(&st, gfl, z.conj()));
    let rr = robust_request(&st, &default_request(&st));
    assert_eq!(rr.over, st.sweep);
}

#[test]
fn a_restarted_map_over_the_same_axes_shows_the_old_cells_until_the_new_job_sends_some() {
    // An input that restarts the map (a gain moved) leaves the old map on
    // screen, unchanged (its version too: the page does not redraw it),
    // until the new job's first slice; another axis drops it at once.
    let st = PageState::default_page();
    let mut req = default_request(&st);
    (req.x.n, req.y.n) = (3, 2);
    let mut m = MapCells::default();
    m.restart(&req, "a");
    assert!(!m.held(), "nothing to hold yet");
    m.take(1.0, slice(false, 0, 3, 2, &[vec![Some(-1.0), Some(-1.0), Some(1.0)], vec![Some(-2.0); 3]]));
    let shown = m.cells(&req);
    let v = m.version;
    m.restart(&req, "b");
    m.restart(&req, "c");
    assert!(m.held());
    assert_eq!(m.version, v, "the image on screen stays valid");
    assert_eq!(m.cells(&req), shown);
    assert_eq!(m.cells_done, 0, "the new job's cells are counted from zero");
    assert!(!m.previous_boundary(&req).is_empty(), "the complete map is the previous boundary");
    // The new job's coarse grid replaces the held map.
    m.take(2.0, slice(true, 0, 2, 2, &[vec![Some(3.0), Some(3.0)], vec![Some(3.0), Some(3.0)]]));
    assert!(!m.held() && m.version > v);
    assert!(m.cells(&req).iter().flatten().all(|c| *c == MapCell::Value { max_re: 3.0, min_damping: 3.0 }));
    // Over other axes the held map means nothing: pending at once.
    m.restart(&req, "d");
    assert!(m.held());
    let mut other = req.clone();
    other.y.id = "kpv".into();
    let v = m.version;
    m.restart(&other, "e");
    assert!(!m.held() && m.version > v);
    assert!(m.cells(&other).iter().flatten().all(|c| *c == MapCell::Pending));
}

/// The four-mode map over `req` as the worker computes it (every slice
/// through the job's numbers), taken in as the page takes it.
fn computed_map(st: &PageState, req: &hvc::page::design::MapRequest) -> MapCells {
    let sc = req.scenario(st);
    let mut m = MapCells::default();
    m.restart(req, "k");
    for k in 0..req.slices() {
        m.take(1.0, MapSlice::decode(&req.run_slice(&sc, k).unwrap().encode()).unwrap());
    }
    m
}

#[test]
// The loops index the page's cells and hvc map's grids together.
#[allow(clippy::needless_range_loop)]
fn the_readout_of_a_cell_gives_hvc_maps_deciding_mode_and_leader() {
    let st = PageState::default_page();
    let mut req = default_request(&st);
    (req.x.n, req.y.n, req.coarse) = (6, 4, 3);
    // Zg up to 1.5 pu: the GFL has no operating point at the far end.
    (req.x.from, req.x.to) = (0.2, 1.5);
    let mut cells = computed_map(&st, &req);
    let spec = NetworkSpec::from_single(&hvc::model::scenario::Scenario { lg: None, ..req.scenario(&st) });
    let axis = |id: &str, v: Vec<f64>| {
        let p = hvc::page::design::param_by_id(id).unwrap();
        MapAxis { path: p.path.into(), values: v.iter().map(|&v| p.si_of(v)).collect() }
    };
    let (m, leading) = stability_map_leading(&spec, axis(&req.x.id, req.x.values()), axis(&req.y.id, req.y.values()));
    let choice = MapChoice::default();
    let (mut texts, mut infeasible, mut led) = (std::collections::BTreeSet::new(), 0, 0);
    for iy in 0..4 {
        for ix in 0..6 {
            // The leader is found for the cell under the pointer, on demand.
            if cells.leader_wanted(ix, iy) {
                let before = design_map_readout(&st, &choice, &cells, &req, ix, iy).unwrap();
                assert!(!before.text.contains("led by"), "{}", before.text);
                assert!(!before.attrs.iter().any(|(k, _)| *k == "data-lead"), "no data-lead while it is found");
                cells.set_leader(1.0, (ix, iy), req.leader(&st, ix, iy));
                assert!(!cells.leader_wanted(ix, iy));
            }
            let r = design_map_readout(&st, &choice, &cells, &req, ix, iy).unwrap();
            if r.verdict != "infeasible" {
                assert!(r.attrs.iter().any(|(k, _)| *k == "data-lead"), "data-lead once found: {:?}", r.attrs);
            }
            let x = format!("Zg = {} pu", hvc::page::catalogue::round_sig(req.x.values()[ix], 4));
            assert!(r.text.starts_with(&x), "{}", r.text);
            match (m.reading(ix, iy), &leading[iy][ix]) {
                (Some(c), lead) => {
                    assert_eq!(r.verdict, if c.max_re < 0.0 { "stable" } else { "unstable" });
                    assert!(r.text.contains(&mode_words(c.max_re_hz, 50.0)), "{} vs {} Hz", r.text, c.max_re_hz);
                    if let Some(l) = lead {
                        let state = l.state.trim_start_matches("inv.");
                        assert!(r.text.contains(&format!("led by GFL, top state {state}")), "{}", r.text);
                        led += 1;
                    }
                }
                (None, _) => {
                    assert_eq!(r.verdict, "infeasible");
                    assert!(r.text.contains("infeasible: no operating point"), "{}", r.text);
                    infeasible += 1;
                }
            }
            texts.insert(r.text);
        }
    }
    assert!(infeasible > 0 && led > 0, "{infeasible} infeasible, {led} led");
    assert_eq!(texts.len(), 24, "every cell reads differently");
    assert!(design_map_readout(&st, &choice, &cells, &req, 6, 0).is_none(), "off the grid");
}

#[test]
fn a_cell_not_in_yet_reads_from_the_coarse_grid_or_as_pending() {
    let st = PageState::default_page();
    let mut req = default_request(&st);
    (req.x.n, req.y.n, req.coarse) = (5, 5, 2);
    let sc = req.scenario(&st);
    let mut m = MapCells::default();
    m.restart(&req, "k");
    assert_eq!(m.cell_at(&req, 1, 1), Some(CellInfo::Pending));
    let r = design_map_readout(&st, &MapChoice::default(), &m, &req, 1, 1).unwrap();
    assert!(r.text.ends_with("not computed yet.") && r.verdict == "pending", "{}", r.text);
    m.take(1.0, req.run_slice(&sc, 0).unwrap());
    assert!(matches!(m.cell_at(&req, 1, 1), Some(CellInfo::Value { coarse: true, .. })));
    let r = design_map_readout(&st, &MapChoice::default(), &m, &req, 1, 1).unwrap();
    assert!(r.text.contains("coarse grid"), "{}", r.text);
    m.take(1.0, req.run_slice(&sc, 1).unwrap());
    assert!(matches!(m.cell_at(&req, 1, 1), Some(CellInfo::Value { coarse: false, .. })));
}

#[test]
fn a_dq_mode_shows_at_f0_minus_and_plus_its_frequency_in_abc() {
    assert_eq!(mode_words(38.5, 50.0), "a 38.5 Hz mode (dq frame; 11.5 / 88.5 Hz in abc)");
    assert_eq!(mode_words(133.0, 50.0), "a 133 Hz mode (dq frame; 83 / 183 Hz in abc)");
    assert!(mode_words(0.0, 60.0).contains("non-oscillatory") && mode_words(0.0, 60.0).contains("60 Hz in abc"));
}

#[test]
fn the_pointer_picks_the_cell_whose_value_is_nearest() {
    let xs = [0.0, 1.0, 2.0];
    let ys = [10.0, 5.0];
    assert_eq!(cell_under(&xs, &ys, (0.49, 9.0)), Some((0, 0)));
    assert_eq!(cell_under(&xs, &ys, (1.51, 7.4)), Some((2, 1)));
    assert_eq!(cell_under(&xs, &ys, (2.01, 7.0)), None);
    assert_eq!(cell_under(&xs, &ys, (f64::NAN, 7.0)), None);
}

#[test]
fn a_mouse_reads_and_clicks_set_a_tap_only_reads_and_a_finger_move_is_a_scroll() {
    let (xs, ys) = ([0.0, 1.0, 2.0], [0.0, 1.0]);
    let mut p = MapPointer::default();
    // The mouse over a cell: read out, nothing set; the same cell again
    // rewrites nothing (the pointer path does nothing per move).
    assert_eq!(p.event(&xs, &ys, Some((0.9, 0.2)), false, false), PointerAct { rewrite: true, set: None });
    assert_eq!(p.hover, Some((1, 0)));
    assert_eq!(p.event(&xs, &ys, Some((1.1, 0.1)), false, false), PointerAct { rewrite: false, set: None });
    // A click sets both axes at the point.
    assert_eq!(p.event(&xs, &ys, Some((1.7, 0.9)), true, false).set, Some((1.7, 0.9)));
    assert_eq!(p.tapped, None);
    // Leaving with the mouse clears the readout.
    assert!(p.leave(false) && p.hover.is_none());
    // A finger's move is a scroll: nothing.
    assert_eq!(p.event(&xs, &ys, Some((0.0, 0.0)), false, true), PointerAct::default());
    // A tap reads the cell and keeps the point for the button; sets nothing.
    assert_eq!(p.event(&xs, &ys, Some((2.0, 1.0)), true, true), PointerAct { rewrite: true, set: None });
    assert_eq!((p.hover, p.tapped), (Some((2, 1)), Some((2.0, 1.0))));
    // The finger lifted leaves the map: the tap's readout stays.
    assert!(!p.leave(true) && p.hover == Some((2, 1)));
    // Outside the plotting area: nothing.
    assert_eq!(p.event(&xs, &ys, None, true, false), PointerAct::default());
}

#[test]
fn the_page_asks_one_leader_at_a_time_and_only_for_a_computed_cell_still_under_the_pointer() {
    let st = PageState::default_page();
    let mut req = default_request(&st);
    (req.x.n, req.y.n, req.coarse) = (4, 3, 2);
    let mut cells = computed_map(&st, &req);
    assert!(!cells.ask_leader(None), "no pointer, no leader");
    assert!(cells.ask_leader(Some((1, 1))), "a computed cell: set a timer");
    assert!(!cells.ask_leader(Some((2, 1))), "one timer at a time");
    // The timer fires with the pointer moved on: the cell now under it.
    assert_eq!(cells.leader_due(Some((2, 1))), Some((2, 1)));
    cells.set_leader(1.0, (2, 1), req.leader(&st, 2, 1));
    assert!(!cells.ask_leader(Some((2, 1))), "found: nothing to ask");
    assert_eq!(cells.leader_due(Some((2, 1))), None);
    assert!(cells.ask_leader(Some((0, 0))), "another cell asks again");
    assert_eq!(cells.leader_due(None), None, "the pointer left");
    assert!(!cells.ask_leader(Some((5, 0))), "off the grid");
}
