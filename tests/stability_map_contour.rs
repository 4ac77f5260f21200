//! The page's stability map (issue 14): the boundary it draws (marching
//! squares on `max_re = 0` of the page's own map job) agrees with a
//! bisection along a line through it within one cell, and with the CLI's
//! `hvc map`; infeasible cells are drawn grey, not as stable.
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::network::modal::PathModel;
use hvc::analysis::sweep::{critical_model, relative_tol};
use hvc::model::network::NetworkSpec;
use hvc::model::Mode;
use hvc::page::design::{request_for, MapRequest, MapSlice};
use hvc::page::state::PageState;
use hvc::plot::stability_map::{stability_map_svg, zero_contour, ColourBy, MapCell, StabilityMapPlot};

/// Every slice of the page's map job after the coarse one, assembled.
fn full_map(req: &MapRequest, st: &PageState) -> Vec<Vec<Option<f64>>> {
    let sc = req.scenario(st);
    let mut rows = vec![None; req.y.n];
    for k in 1..req.slices() {
        let s = MapSlice::decode(&req.run_slice(&sc, k).unwrap().encode()).unwrap();
        for (j, r) in s.max_re.into_iter().enumerate() {
            rows[s.row0 + j] = Some(r);
        }
    }
    rows.into_iter().map(|r| r.expect("every row computed")).collect()
}

#[test]
fn the_drawn_boundary_agrees_with_bisection_within_one_cell() {
    let st = PageState::default_page();
    let mut req = request_for(&st, 1, "zg", "kp-pll");
    req.x.n = 40;
    req.y.n = 12;
    let m = full_map(&req, &st);
    let (xs, ys) = (req.x.values(), req.y.values());
    let seg = zero_contour(&xs, &ys, |ix, iy| m[iy][ix]);
    let dx = xs[1] - xs[0];
    let spec = NetworkSpec::from_single(&st.scenario(Mode::GFL));
    let mut checked = 0;
    for &kp in &ys {
        // The segments' points on this row: where the contour crosses it.
        let on_row: Vec<f64> =
            seg.iter().flat_map(|s| s.iter()).filter(|p| (p.1 - kp).abs() < 1e-12).map(|p| p.0).collect();
        let line = spec.with_param("ctrl.kp_pll", kp).unwrap();
        let pm = PathModel { spec: &line, path: "Zg" };
        let (a, b) = (xs[0], xs[xs.len() - 1]);
        let Some(c) = critical_model(&pm, a, b, 400, relative_tol(a, b)).unwrap() else { continue };
        let near = on_row.iter().map(|x| (x - c.value).abs()).fold(f64::INFINITY, f64::min);
        assert!(near <= dx, "kp_pll {kp}: bisection {} vs contour {on_row:?} (cell {dx})", c.value);
        checked += 1;
    }
    assert!(checked >= 6, "rows with a boundary: {checked}");
}

#[test]
fn the_page_map_matches_the_cli_map() {
    // `hvc map --preset paper-demo --mode GFL --x Zg:0.05:0.95:10 --y ctrl.kp_pll:0.1:0.83:4`
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hvc"))
        .args([
            "map",
            "--preset",
            "paper-demo",
            "--mode",
            "GFL",
            "--x",
            "Zg:0.05:0.95:10",
            "--y",
            "ctrl.kp_pll:0.1:0.83:4",
        ])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let cli: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // The page's state for paper-demo at the CLI preset's Zg (the page starts at 0.7).
    let st = PageState::default_page();
    let mut req = request_for(&st, 1, "zg", "kp-pll");
    (req.x.from, req.x.to, req.x.n) = (0.05, 0.95, 10);
    (req.y.from, req.y.to, req.y.n) = (0.1, 0.83, 4);
    let page = full_map(&req, &st);
    for iy in 0..4 {
        for ix in 0..10 {
            let c = cli["max_re"][iy][ix].as_f64();
            match (c, page[iy][ix]) {
                (Some(c), Some(p)) => assert!((c - p).abs() <= 1e-6 * c.abs().max(1.0), "[{iy}][{ix}] {c} vs {p}"),
                (c, p) => assert_eq!(c.is_some(), p.is_some(), "feasibility of [{iy}][{ix}]"),
            }
        }
    }
}

#[test]
fn infeasible_cells_are_grey_in_the_page_map() {
    // P = 1.2 pu has no operating point beyond Zg ~ 0.4 (P_max ~ 1/(2 Zg)).
    let st = PageState::default_page();
    let mut req = request_for(&st, 0, "zg", "p");
    (req.x.from, req.x.to, req.x.n) = (0.1, 0.8, 8);
    (req.y.from, req.y.to, req.y.n) = (0.2, 1.2, 3);
    let m = full_map(&req, &st);
    assert!(m[2][7].is_none() && m[0].iter().all(|c| c.is_some()), "{m:?}");
    let cells: Vec<Vec<MapCell>> = m
        .iter()
        .map(|r| {
            r.iter()
                .map(|c| match c {
                    Some(v) => MapCell::Value { max_re: *v, min_damping: 0.1 },
                    None => MapCell::Infeasible,
                })
                .collect()
        })
        .collect();
    let plot = StabilityMapPlot {
        title: String::new(),
        x_label: "Zg".into(),
        y_label: "P".into(),
        xs: req.x.values(),
        ys: req.y.values(),
        cells,
        colour_by: ColourBy::MaxRe,
        current: None,
        current_legend_only: false,
        previous: vec![],
        pixel_ratio: 1.0,
    };
    let svg = stability_map_svg(&plot, 500, 300).unwrap().to_ascii_uppercase();
    assert!(svg.contains("FILL=\"#C4C6CC\""), "infeasible grey in the SVG");
}
