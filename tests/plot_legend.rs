//! Where a plot's legend goes (src/plot/legend.rs): the corner of the
//! plotting area where its box covers the least data, so on a phone's
//! small canvas it does not sit on the curves or the loci; and a line
//! chart whose curves fill the upper right puts its legend elsewhere.
#![cfg(not(target_arch = "wasm32"))]

use hvc::plot::legend::{emptiest_corner, legend_size, Area, Corner};
use hvc::plot::lines::{line_chart_svg, LineChart, LineSeries};

const AREA: Area = Area { x0: 0.0, y0: 0.0, x1: 400.0, y1: 300.0 };
const BOX: (f64, f64) = (120.0, 60.0);
const LINES_FIRST: [Corner; 4] = [Corner::UpperRight, Corner::UpperLeft, Corner::LowerRight, Corner::LowerLeft];

#[test]
fn the_legend_leaves_the_corner_the_data_fills_and_keeps_the_first_choice_when_empty() {
    assert_eq!(emptiest_corner(&[], AREA, BOX, 8.0, LINES_FIRST), Corner::UpperRight, "no data: the preferred corner");
    let upper_right: Vec<Vec<(f64, f64)>> = vec![(0..20).map(|i| (300.0 + i as f64 * 4.0, 20.0 + i as f64)).collect()];
    assert_eq!(emptiest_corner(&upper_right, AREA, BOX, 8.0, LINES_FIRST), Corner::UpperLeft);
    // Data in both upper corners: the lower right is the next choice.
    let mut both = upper_right.clone();
    both.push((0..20).map(|i| (20.0 + i as f64 * 4.0, 30.0)).collect());
    assert_eq!(emptiest_corner(&both, AREA, BOX, 8.0, LINES_FIRST), Corner::LowerRight);
}

#[test]
fn a_line_crossing_a_corner_counts_even_with_no_point_inside_it() {
    // One long segment through the upper-right box, its ends outside every box.
    let through = vec![vec![(200.0, 20.0), (400.0, 40.0)]];
    assert_ne!(emptiest_corner(&through, AREA, BOX, 8.0, LINES_FIRST), Corner::UpperRight);
    // A NaN breaks the line: no segment, and the corner is free again.
    let broken = vec![vec![(200.0, 20.0), (f64::NAN, f64::NAN), (400.0, 40.0)]];
    assert_eq!(emptiest_corner(&broken, AREA, BOX, 8.0, LINES_FIRST), Corner::UpperRight);
}

#[test]
fn the_legend_box_grows_with_its_labels() {
    let (w1, h1) = legend_size(&["GFL"], 12.0);
    let (w2, h2) = legend_size(&["GFL, Zg = 0.7 pu", "GFM, Zg = 0.7 pu"], 12.0);
    assert!(w2 > w1 && h2 > h1, "{w1}x{h1} vs {w2}x{h2}");
}

/// The x of every text element of an SVG whose content is `label`.
fn text_x(svg: &str, label: &str) -> Vec<f64> {
    svg.split("<text")
        .skip(1)
        .filter(|t| t.split_once('>').is_some_and(|(_, rest)| rest.trim_start().starts_with(label)))
        .filter_map(|t| t.split("x=\"").nth(1)?.split('"').next()?.parse().ok())
        .collect()
}

#[test]
fn a_line_chart_at_phone_width_moves_its_legend_off_the_curves() {
    // Two curves rising into the upper right, as a growing oscillation's envelope does.
    let curve = |label: &str, a: f64| LineSeries {
        label: label.into(),
        color: (200, 60, 60),
        points: (0..200).map(|i| (i as f64 * 0.01, a * (i as f64 * 0.02).exp())).collect(),
        dashed: false,
    };
    let chart = LineChart {
        title: String::new(),
        x_label: "t (s)".into(),
        y_label: "P (pu)".into(),
        x_log: false,
        y_log: false,
        series: vec![curve("first run", 1.0), curve("second run", 0.9)],
        pixel_ratio: 1.0,
    };
    let svg = line_chart_svg(&chart, 360, 240).unwrap();
    let x = text_x(&svg, "first run");
    assert_eq!(x.len(), 1, "one legend entry: {x:?}");
    assert!(x[0] < 180.0, "the legend is on the left, away from the curves: x = {}", x[0]);
}

#[test]
fn the_legend_lists_each_labelled_series_once_in_order_and_leaves_out_unlabelled_ones() {
    let flat = |label: &str, y: f64| LineSeries {
        label: label.into(),
        color: (60, 60, 200),
        points: (0..50).map(|i| (i as f64, y)).collect(),
        dashed: false,
    };
    let chart = LineChart {
        title: String::new(),
        x_label: "t (s)".into(),
        y_label: "P (pu)".into(),
        x_log: false,
        y_log: false,
        series: vec![flat("alpha", 1.0), flat("", 2.0), flat("gamma", 3.0)],
        pixel_ratio: 1.0,
    };
    let svg = line_chart_svg(&chart, 640, 400).unwrap();
    let texts: Vec<&str> = svg
        .split("<text")
        .skip(1)
        .filter_map(|t| t.split_once('>').map(|(_, rest)| rest.split('<').next().unwrap_or("").trim()))
        .filter(|t| ["alpha", "gamma", ""].contains(t))
        .collect();
    assert_eq!(texts, ["alpha", "gamma"], "one row per labelled series, in order, none for the unlabelled one");
    // The rows are one above the other, 1.25 font sizes apart, in one column.
    let y = |label: &str| -> f64 {
        let t = svg
            .split("<text")
            .find(|t| t.contains(&format!(">{label}<")) || t.contains(&format!(">\n{label}")))
            .unwrap();
        t.split("y=\"").nth(1).unwrap().split('"').next().unwrap().parse().unwrap()
    };
    assert_eq!(text_x(&svg, "alpha"), text_x(&svg, "gamma"));
    assert!((y("gamma") - y("alpha") - 15.0).abs() <= 1.0, "rows 1.25 x 12 px apart: {} {}", y("alpha"), y("gamma"));
}

#[test]
fn the_legend_layout_adds_margins_and_the_swatch_column_to_the_widest_row() {
    use hvc::plot::legend::legend_layout;
    let (tops, (w, h)) = legend_layout(&[(40, 14), (70, 14), (55, 14)], 12.0, 8, 30);
    assert_eq!(tops, [0, 15, 30]);
    assert_eq!((w, h), (70 + 30 + 16, 30 + 14 + 16));
    assert_eq!(legend_layout(&[], 12.0, 8, 30).1, (30 + 16, 16));
}
