//! Line charts: several labelled series over a shared x axis, linear or
//! logarithmic. Used for the admittance Bode plots and the time-domain
//! waveforms; written once against plotters' `DrawingBackend`.

use super::legend::{draw_legend, emptiest_corner, legend_size, Area, Corner, LegendStyle, Swatch};
use super::style::{backend, AXIS, GRID_BOLD, GRID_LIGHT, TEXT};
use super::PlotError;
use plotters::coord::Shift;
use plotters::prelude::*;

/// One curve.
#[derive(Clone, Debug, PartialEq)]
pub struct LineSeries {
    /// Legend text.
    pub label: String,
    /// sRGB.
    pub color: (u8, u8, u8),
    /// `(x, y)` in the chart's units. Non-finite points split the curve
    /// (a gap), they are never drawn.
    pub points: Vec<(f64, f64)>,
    /// Dashed (for overlays such as the grid impedance or a prediction).
    pub dashed: bool,
}

/// A chart: axes, labels and series.
#[derive(Clone, Debug, PartialEq)]
pub struct LineChart {
    /// Title above the plot area (may be empty).
    pub title: String,
    /// Axis descriptions with units, e.g. "f (Hz)".
    pub x_label: String,
    pub y_label: String,
    /// Logarithmic x axis (all x must then be > 0).
    pub x_log: bool,
    /// Logarithmic y axis (all y must then be > 0).
    pub y_log: bool,
    pub series: Vec<LineSeries>,
    /// Device pixels per CSS pixel (1 for SVG).
    pub pixel_ratio: f64,
}

/// Data range of the finite points (x, y), padded a little for y.
fn ranges(chart: &LineChart) -> Option<ChartRanges> {
    series_ranges(&chart.series, chart.x_log, chart.y_log)
}

/// [`ranges`] of `series` on axes `x_log`, `y_log`.
fn series_ranges(series: &[LineSeries], x_log: bool, y_log: bool) -> Option<ChartRanges> {
    let ok = |v: f64, log: bool| v.is_finite() && (!log || v > 0.0);
    let mut xr = (f64::INFINITY, f64::NEG_INFINITY);
    let mut yr = (f64::INFINITY, f64::NEG_INFINITY);
    for s in series {
        for &(x, y) in &s.points {
            if ok(x, x_log) && ok(y, y_log) {
                xr = (xr.0.min(x), xr.1.max(x));
                yr = (yr.0.min(y), yr.1.max(y));
            }
        }
    }
    if !(xr.0 <= xr.1) {
        return None;
    }
    if xr.0 == xr.1 {
        xr = if x_log { (xr.0 / 2.0, xr.0 * 2.0) } else { (xr.0 - 1.0, xr.0 + 1.0) };
    }
    if y_log {
        if yr.0 == yr.1 {
            yr = (yr.0 / 2.0, yr.0 * 2.0);
        }
        yr = (yr.0 / 1.3, yr.1 * 1.3);
    } else {
        let span = (yr.1 - yr.0).max(1e-9 * yr.1.abs().max(1e-12));
        yr = (yr.0 - 0.06 * span, yr.1 + 0.06 * span);
    }
    Some((xr, yr))
}

/// A compact tick label: `0.1`, `25`, `1k`, `2.5e-4`.
pub fn tick(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        return "0".into();
    }
    if (1e-3..1e4).contains(&a) {
        let s = format!("{v:.4}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        return s.to_string();
    }
    if (1e4..1e7).contains(&a) && (v / 1e3).fract().abs() < 1e-9 {
        return format!("{}k", v / 1e3);
    }
    format!("{v:.1e}")
}

/// Which parts of a chart to draw: a page caches the frame (background,
/// grid, ticks, axis text) while only the curves change, as the pole map
/// does with its background.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ChartLayers {
    /// Both, in the order frame then curves.
    #[default]
    All,
    /// The white background, grid, ticks and axis descriptions.
    Frame,
    /// The curves and their legend, over what is already on the backend.
    Curves,
}

/// A chart's plotted ranges `((x0, x1), (y0, y1))`.
pub type ChartRanges = ((f64, f64), (f64, f64));

/// Draws `chart` onto `area`, its ranges fitted to the data.
pub fn draw_line_chart<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, chart: &LineChart) -> Result<(), PlotError> {
    draw_line_chart_with(area, chart, ranges(chart), ChartLayers::All)
}

/// Draws `layers` of `chart` onto `area` over `ranges` (`None`: no data, and
/// the frame says so). Drawing the frame and then the curves lays the same
/// axes and gives the same picture as drawing both at once.
pub fn draw_line_chart_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &LineChart,
    ranges: Option<ChartRanges>,
    layers: ChartLayers,
) -> Result<(), PlotError> {
    let k = if chart.pixel_ratio.is_finite() { chart.pixel_ratio.clamp(0.5, 4.0) } else { 1.0 };
    let px = |v: f64| (v * k).round().max(1.0) as u32;
    let font = |size: f64| ("sans-serif", size * k).into_font();
    let (frame, curves) = (layers != ChartLayers::Curves, layers != ChartLayers::Frame);
    if frame {
        area.fill(&WHITE).map_err(backend)?;
    }
    let Some(((x0, x1), (y0, y1))) = ranges else {
        if frame {
            area.draw(&Text::new("no data to plot", (px(20.0) as i32, px(20.0) as i32), font(14.0).color(&TEXT)))
                .map_err(backend)?;
        }
        return area.present().map_err(backend);
    };
    let mut builder = ChartBuilder::on(area);
    builder.margin(px(12.0)).x_label_area_size(px(44.0)).y_label_area_size(px(64.0));
    if !chart.title.is_empty() {
        // The curves alone keep the title's room but do not write it again
        // over the frame's (text drawn twice looks bolder).
        let ink = if frame { TEXT.to_rgba() } else { TRANSPARENT };
        builder.caption(chart.title.as_str(), font(15.0).color(&ink));
    }
    macro_rules! draw_with {
        ($chart:expr) => {{
            let mut c = $chart;
            if frame {
                c.configure_mesh()
                    .x_desc(chart.x_label.as_str())
                    .y_desc(chart.y_label.as_str())
                    .x_labels(8)
                    .y_labels(7)
                    .max_light_lines(1)
                    .x_label_formatter(&|v| tick(*v))
                    .y_label_formatter(&|v| tick(*v))
                    .label_style(font(12.0).color(&TEXT))
                    .axis_desc_style(font(13.0).color(&TEXT))
                    .bold_line_style(GRID_BOLD.stroke_width(px(1.0)))
                    .light_line_style(GRID_LIGHT.stroke_width(px(1.0)))
                    .axis_style(AXIS.stroke_width(px(1.0)))
                    .draw()
                    .map_err(backend)?;
            }
            for s in chart.series.iter().filter(|_| curves) {
                let color = RGBColor(s.color.0, s.color.1, s.color.2);
                let style = color.stroke_width(px(if s.dashed { 1.5 } else { 2.0 }));
                let ok = |x: f64, y: f64| {
                    x.is_finite() && y.is_finite() && (!chart.x_log || x > 0.0) && (!chart.y_log || y > 0.0)
                };
                // Split at non-finite points so a gap shows as a gap.
                let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
                for &(x, y) in &s.points {
                    if ok(x, y) {
                        runs.last_mut().expect("never empty").push((x, y));
                    } else if !runs.last().expect("never empty").is_empty() {
                        runs.push(Vec::new());
                    }
                }
                for run in runs.into_iter().filter(|r| !r.is_empty()) {
                    if s.dashed {
                        c.draw_series(DashedLineSeries::new(run, px(6.0), px(4.0), style)).map_err(backend)?;
                    } else {
                        c.draw_series(plotters::series::LineSeries::new(run, style)).map_err(backend)?;
                    }
                }
            }
            if curves && chart.series.iter().any(|s| !s.label.is_empty()) {
                // The legend in the corner where it covers the least of the curves.
                let (xr, yr) = c.plotting_area().get_pixel_range();
                let area = Area { x0: xr.start as f64, y0: yr.start as f64, x1: xr.end as f64, y1: yr.end as f64 };
                let drawable = |x: f64, y: f64| {
                    x.is_finite() && y.is_finite() && (!chart.x_log || x > 0.0) && (!chart.y_log || y > 0.0)
                };
                let curves: Vec<Vec<(f64, f64)>> = chart
                    .series
                    .iter()
                    .map(|s| {
                        s.points
                            .iter()
                            .map(|&(x, y)| {
                                if drawable(x, y) {
                                    let (px, py) = c.backend_coord(&(x, y));
                                    (px as f64, py as f64)
                                } else {
                                    (f64::NAN, f64::NAN)
                                }
                            })
                            .collect()
                    })
                    .collect();
                let labels: Vec<&str> =
                    chart.series.iter().map(|s| s.label.as_str()).filter(|l| !l.is_empty()).collect();
                let size = legend_size(&labels, 12.0 * k);
                let prefer = [Corner::UpperRight, Corner::UpperLeft, Corner::LowerRight, Corner::LowerLeft];
                let corner = emptiest_corner(&curves, area, size, 8.0 * k, prefer);
                let rows: Vec<(&str, Swatch)> = chart
                    .series
                    .iter()
                    .map(|s| {
                        let color = RGBColor(s.color.0, s.color.1, s.color.2);
                        let width = px(if s.dashed { 1.5 } else { 2.0 });
                        (s.label.as_str(), Swatch::Line { color, width, len: px(18.0) })
                    })
                    .collect();
                let style = LegendStyle::boxed(12.0 * k, px(8.0), 0.9);
                draw_legend(&c.plotting_area().strip_coord_spec(), &rows, corner, &style).map_err(backend)?;
            }
        }};
    }
    match (chart.x_log, chart.y_log) {
        (false, false) => draw_with!(builder.build_cartesian_2d(x0..x1, y0..y1).map_err(backend)?),
        (true, false) => draw_with!(builder.build_cartesian_2d((x0..x1).log_scale(), y0..y1).map_err(backend)?),
        (false, true) => draw_with!(builder.build_cartesian_2d(x0..x1, (y0..y1).log_scale()).map_err(backend)?),
        (true, true) => {
            draw_with!(builder.build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale()).map_err(backend)?)
        }
    }
    area.present().map_err(backend)
}

/// The ranges of a Bode plot, shared by its two halves' x axis: the
/// frequencies of the data; `|Y|` widened to the 1-2-5 steps around it
/// (log axis); the phase to multiples of 45 degrees, within +-180. Snapped,
/// the axes stay put while a slider moves the curves a little (what moved
/// is then seen against a fixed frame, and a page can keep the frame
/// drawn), and step only when a curve crosses a step. `None` without a
/// drawable point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodeRanges {
    /// Hz (log axis).
    pub f: (f64, f64),
    /// `|Y|` (log axis).
    pub mag: (f64, f64),
    /// Degrees.
    pub phase: (f64, f64),
}

impl BodeRanges {
    /// The snapped ranges of `mag` and `phase` (as [`draw_bode`] takes them).
    pub fn of(mag: &[LineSeries], phase: &[LineSeries]) -> Option<BodeRanges> {
        // Both halves share the x axis; the series are only read.
        let fit = |series: &[LineSeries], y_log: bool| series_ranges(series, true, y_log);
        let (f, (m0, m1)) = fit(mag, true)?;
        let phase = match fit(phase, false) {
            Some((_, (p0, p1))) => {
                (((p0 / 45.0).floor() * 45.0).clamp(-180.0, 135.0), ((p1 / 45.0).ceil() * 45.0).clamp(-135.0, 180.0))
            }
            None => (-180.0, 180.0),
        };
        Some(BodeRanges { f, mag: (step_125(m0, false), step_125(m1, true)), phase })
    }
}

/// The nearest of 1, 2, 5 times a power of ten at or beyond `v` (> 0):
/// above it when `up`, below it otherwise.
pub(crate) fn step_125(v: f64, up: bool) -> f64 {
    let decade = 10f64.powf(v.log10().floor());
    let ladder = [1.0, 2.0, 5.0, 10.0].map(|s| s * decade);
    // A value on a step stays on it (log10 of a power of ten can round).
    let tol = 1e-9 * v;
    if up {
        ladder.into_iter().find(|&x| x >= v - tol).unwrap_or(ladder[3])
    } else {
        ladder.into_iter().rev().find(|&x| x <= v + tol).unwrap_or(ladder[0])
    }
}

/// A Bode plot: `|sym|` (log-log, upper half of `area`) over its phase in
/// degrees (lower half), against dq-frame frequency in Hz. `mag` and
/// `phase` hold the same curves in the same order (phase labels empty).
/// The axes are [`BodeRanges::of`] the curves.
pub fn draw_bode<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    sym: &str,
    mag: Vec<LineSeries>,
    phase: Vec<LineSeries>,
    pixel_ratio: f64,
) -> Result<(), PlotError> {
    let ranges = BodeRanges::of(&mag, &phase);
    draw_bode_with(area, sym, mag, phase, pixel_ratio, ranges, ChartLayers::All)
}

/// [`draw_bode`]'s `layers` over `ranges` (`None`: no data): the frame
/// depends only on `ranges`, `sym`, the area's size and `pixel_ratio`.
pub fn draw_bode_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    sym: &str,
    mag: Vec<LineSeries>,
    phase: Vec<LineSeries>,
    pixel_ratio: f64,
    ranges: Option<BodeRanges>,
    layers: ChartLayers,
) -> Result<(), PlotError> {
    let (top, bottom) = area.split_vertically(area.dim_in_pixel().1 / 2);
    let chart = |y_label: String, x_label: &str, y_log: bool, series: Vec<LineSeries>| LineChart {
        title: String::new(),
        x_label: x_label.into(),
        y_label,
        x_log: true,
        y_log,
        series,
        pixel_ratio,
    };
    draw_line_chart_with(&top, &chart(format!("|{sym}|  (pu)"), "", true, mag), ranges.map(|r| (r.f, r.mag)), layers)?;
    draw_line_chart_with(
        &bottom,
        &chart(format!("\u{2220}{sym}  (deg)"), "f, dq frame  (Hz)", false, phase),
        ranges.map(|r| (r.f, r.phase)),
        layers,
    )
}

/// Renders `chart` to an SVG document.
#[cfg(not(target_arch = "wasm32"))]
pub fn line_chart_svg(chart: &LineChart, width: u32, height: u32) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let area = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        draw_line_chart(&area, chart)?;
    }
    Ok(svg)
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    fn chart(points: Vec<(f64, f64)>, x_log: bool) -> LineChart {
        LineChart {
            title: "t".into(),
            x_label: "f (Hz)".into(),
            y_label: "|Y| (pu)".into(),
            x_log,
            y_log: false,
            series: vec![LineSeries { label: "curve".into(), color: (200, 0, 0), points, dashed: false }],
            pixel_ratio: 1.0,
        }
    }

    #[test]
    fn a_curve_is_drawn_as_a_path_with_its_legend() {
        let svg =
            line_chart_svg(&chart((1..50).map(|i| (i as f64, (i as f64).sin())).collect(), true), 600, 400).unwrap();
        assert!(svg.contains("<polyline") || svg.contains("<path"), "no path drawn");
        assert!(svg.contains("curve") && svg.contains("f (Hz)"));
    }

    #[test]
    fn non_finite_points_are_gaps_not_errors_and_empty_data_says_so() {
        let svg = line_chart_svg(&chart(vec![(1.0, 1.0), (2.0, f64::NAN), (3.0, 2.0), (4.0, 1.0)], false), 300, 200);
        assert!(svg.is_ok());
        let empty = line_chart_svg(&chart(vec![], false), 300, 200).unwrap();
        assert!(empty.contains("no data to plot"));
    }

    fn bode_curves(scale: f64, shift_deg: f64) -> (Vec<LineSeries>, Vec<LineSeries>) {
        let f: Vec<f64> = (0..200).map(|i| 10f64.powf(i as f64 / 60.0)).collect();
        let series = |label: &str, y: &dyn Fn(f64) -> f64| LineSeries {
            label: label.into(),
            color: (0, 90, 200),
            points: f.iter().map(|&x| (x, y(x))).collect(),
            dashed: false,
        };
        // A resonance near 30 Hz on a slope: |Y| 0.03..40, phase -150..+100 degrees.
        let mag = series("m", &|x: f64| scale * (0.03 * x.sqrt() + 3.0 / (1.0 + ((x - 30.0) / 3.0).powi(2))));
        let phase = series("", &|x: f64| shift_deg - 150.0 + 250.0 * x.log10() / 3.4);
        (vec![mag], vec![phase])
    }

    #[test]
    fn the_frame_then_the_curves_draw_what_both_at_once_draw() {
        let (mag, phase) = bode_curves(1.0, 0.0);
        let ranges = BodeRanges::of(&mag, &phase);
        let svg = |layers: &[ChartLayers]| {
            let mut out = String::new();
            {
                let area = SVGBackend::with_string(&mut out, (700, 500)).into_drawing_area();
                for &l in layers {
                    draw_bode_with(&area, "Ydd", mag.clone(), phase.clone(), 1.0, ranges, l).unwrap();
                }
            }
            out
        };
        // The same elements; only the order between the two halves differs
        // (they do not overlap), so compare them sorted.
        let elements = |svg: String| {
            let mut v: Vec<String> = svg.split('\n').map(str::to_string).collect();
            v.sort();
            v
        };
        let both = svg(&[ChartLayers::All]);
        assert!(both.contains("polyline") || both.contains("<path"), "no curve drawn");
        assert_eq!(elements(svg(&[ChartLayers::Frame, ChartLayers::Curves])), elements(both));
        // The frame alone has the axes' text but no curve; the curves alone no tick text.
        let frame = svg(&[ChartLayers::Frame]);
        assert!(frame.contains("(Hz)") && !frame.contains("#005AC8"));
        let curves = svg(&[ChartLayers::Curves]);
        assert!(curves.contains("#005AC8") && !curves.contains("(Hz)"));
    }

    #[test]
    fn bode_axes_are_snapped_and_stay_while_the_curves_move_a_little() {
        let (mag, phase) = bode_curves(1.0, 0.0);
        let r = BodeRanges::of(&mag, &phase).unwrap();
        let (lo, hi) = mag[0].points.iter().fold((f64::INFINITY, 0.0f64), |a, p| (a.0.min(p.1), a.1.max(p.1)));
        assert!(r.mag.0 <= lo && r.mag.1 >= hi, "{r:?} does not hold {lo}..{hi}");
        let on_ladder = |v: f64| {
            let m = v / 10f64.powf(v.log10().floor());
            [1.0, 2.0, 5.0, 10.0].iter().any(|s| (m - s).abs() < 1e-9)
        };
        assert!(on_ladder(r.mag.0) && on_ladder(r.mag.1), "{r:?}");
        assert!(r.phase.0 % 45.0 == 0.0 && r.phase.1 % 45.0 == 0.0 && r.phase.0 >= -180.0 && r.phase.1 <= 180.0);
        assert_eq!((r.f.0, r.f.1), (1.0, 10f64.powf(199.0 / 60.0)));
        // A 2 % change and a 3-degree shift keep every axis; a factor of 4 does not.
        let (m2, p2) = bode_curves(1.02, 3.0);
        assert_eq!(BodeRanges::of(&m2, &p2), Some(r));
        let (m4, _) = bode_curves(4.0, 0.0);
        assert_ne!(BodeRanges::of(&m4, &phase).unwrap().mag, r.mag);
        assert_eq!(BodeRanges::of(&[], &[]), None);
    }

    #[test]
    fn steps_are_one_two_five() {
        assert_eq!(step_125(0.3, false), 0.2);
        assert_eq!(step_125(0.3, true), 0.5);
        assert_eq!(step_125(7.0, true), 10.0);
        assert_eq!(step_125(1000.0, true), 1000.0);
        assert_eq!(step_125(1000.0, false), 1000.0);
        assert!((step_125(0.0123, false) - 0.01).abs() < 1e-15);
    }

    #[test]
    fn ticks_are_compact() {
        assert_eq!(tick(0.1), "0.1");
        assert_eq!(tick(25.0), "25");
        assert_eq!(tick(5000.0), "5000");
        assert_eq!(tick(20000.0), "20k");
        assert_eq!(tick(0.0), "0");
    }
}
