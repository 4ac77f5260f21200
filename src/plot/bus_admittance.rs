//! The bus admittance as SimplusGT draws it (its Figure 201, `plot_c` over
//! negative and positive frequency): a complex transfer function such as
//! `Y_dq+` in four panels, magnitude over phase, the negative frequencies
//! on the left and the positive ones on the right, both on log `|f|` axes.
//! The negative side is mirrored like a MATLAB log axis of negative values:
//! `-1k` at its left edge, `|f|` decreasing towards the middle, so the two
//! panels meet at the smallest `|f|`. Phase is unwrapped from the smallest
//! `|f|` outwards on each side (SimplusGT's anti wind-up).
//!
//! Plain data in, drawn once against plotters' `DrawingBackend`: canvas in
//! the page, SVG natively. [`panels`] gives the plotted points themselves
//! (in `|f|`, pu and degrees) so the tests can check them.

use super::legend::{draw_legend, Corner, LegendStyle, Swatch};
use super::lines::{step_125, tick, LineSeries};
use super::style::{backend, AXIS, GRID_BOLD, GRID_LIGHT, TEXT};
use super::PlotError;
use num_complex::Complex64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::f64::consts::PI;

/// One curve: a complex value at signed dq-frame frequencies.
#[derive(Clone, Debug, PartialEq)]
pub struct ComplexCurve {
    /// Legend text.
    pub label: String,
    /// sRGB.
    pub color: (u8, u8, u8),
    /// Dashed (the closed loop, to tell it from the device when they meet).
    pub dashed: bool,
    /// `(f_hz, value)`, `f_hz` signed (dq frame, Hz), value in pu; any
    /// order. `f_hz = 0` and non-finite points are left out.
    pub points: Vec<(f64, Complex64)>,
}

/// The plot: the transfer function's symbol, its curves and a note under
/// the title (e.g. why a curve is missing).
#[derive(Clone, Debug, PartialEq)]
pub struct TwoSidedBode {
    /// e.g. `Y_dq+ at bus 3`.
    pub title: String,
    /// The symbol in the axis labels, e.g. `Ydq+`.
    pub symbol: String,
    pub curves: Vec<ComplexCurve>,
    /// Device pixels per CSS pixel (1 for SVG).
    pub pixel_ratio: f64,
}

/// What the four panels plot, one series per curve in each (same order as
/// [`TwoSidedBode::curves`]): x is `|f|` in Hz, ascending; magnitude in pu,
/// phase in degrees. Only the magnitude series carry the labels.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Panels {
    pub neg_mag: Vec<LineSeries>,
    pub pos_mag: Vec<LineSeries>,
    pub neg_phase: Vec<LineSeries>,
    pub pos_phase: Vec<LineSeries>,
}

/// Unwraps degrees along a sequence: each step kept within +-270 degrees
/// of the last (SimplusGT's 1.5 pi anti wind-up), so a jump through +-180
/// becomes continuous.
fn unwrap_deg(ph: &mut [f64]) {
    for k in 1..ph.len() {
        while ph[k] - ph[k - 1] > 270.0 {
            ph[k] -= 360.0;
        }
        while ph[k] - ph[k - 1] < -270.0 {
            ph[k] += 360.0;
        }
    }
}

/// The side `neg` of a curve, ascending in `|f|`: `(|f|, value)`.
fn side(points: &[(f64, Complex64)], neg: bool) -> Vec<(f64, Complex64)> {
    let mut v: Vec<(f64, Complex64)> = points
        .iter()
        .filter(|(f, y)| {
            f.is_finite() && y.re.is_finite() && y.im.is_finite() && (if neg { *f < 0.0 } else { *f > 0.0 })
        })
        .map(|(f, y)| (f.abs(), *y))
        .collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v
}

/// The plotted points of every curve.
pub fn panels(plot: &TwoSidedBode) -> Panels {
    let mut out = Panels::default();
    for c in &plot.curves {
        for neg in [true, false] {
            let pts = side(&c.points, neg);
            let mag = pts.iter().map(|(f, y)| (*f, y.norm())).collect();
            let mut ph: Vec<f64> = pts.iter().map(|(_, y)| y.arg() * 180.0 / PI).collect();
            unwrap_deg(&mut ph);
            let phase = pts.iter().zip(ph).map(|((f, _), p)| (*f, p)).collect();
            let m = LineSeries { label: c.label.clone(), color: c.color, points: mag, dashed: c.dashed };
            let p = LineSeries { label: String::new(), color: c.color, points: phase, dashed: c.dashed };
            if neg {
                out.neg_mag.push(m);
                out.neg_phase.push(p);
            } else {
                out.pos_mag.push(m);
                out.pos_phase.push(p);
            }
        }
    }
    out
}

/// `(lo, hi)` of the finite (and, for `log`, positive) values.
fn span(series: &[&[LineSeries]], pick: impl Fn(&(f64, f64)) -> f64, log: bool) -> Option<(f64, f64)> {
    let mut r = (f64::INFINITY, f64::NEG_INFINITY);
    for s in series.iter().flat_map(|s| s.iter()) {
        for p in &s.points {
            let v = pick(p);
            if v.is_finite() && (!log || v > 0.0) {
                r = (r.0.min(v), r.1.max(v));
            }
        }
    }
    (r.0 <= r.1).then_some(r)
}

/// The plotted `|Y|` and phase ranges of data spanning `mag` (pu, > 0)
/// and `phase` (degrees, unwrapped): padded, then widened to 1-2-5 steps
/// and to multiples of 45 degrees, as the one-sided Bode plot's
/// ([`super::lines::BodeRanges`]), so the axes hold while a slider moves
/// the curves a little. The phase is not clamped to +-180 (it is unwrapped).
fn snapped(mag: (f64, f64), phase: (f64, f64)) -> ((f64, f64), (f64, f64)) {
    let my = if mag.0 == mag.1 { (mag.0 / 2.0, mag.0 * 2.0) } else { (mag.0 / 1.3, mag.1 * 1.3) };
    let pspan = (phase.1 - phase.0).max(10.0);
    let (p0, p1) = (phase.0 - 0.06 * pspan, phase.0 + 1.06 * pspan);
    let (p0, p1) = ((p0 / 45.0).floor() * 45.0, (p1 / 45.0).ceil() * 45.0);
    ((step_125(my.0, false), step_125(my.1, true)), (p0, p1.max(p0 + 45.0)))
}

/// How one panel maps `|f|` to its axis: `log10 |f|` (positive side) or
/// `-log10 |f|` (negative side, mirrored).
#[derive(Clone, Copy)]
struct Side {
    neg: bool,
}

impl Side {
    fn x(self, f_abs: f64) -> f64 {
        if self.neg {
            -f_abs.log10()
        } else {
            f_abs.log10()
        }
    }
    /// A decade's label (`-100`, `1k`, ...), empty between decades.
    fn label(self, u: f64) -> String {
        if (u - u.round()).abs() > 1e-6 {
            return String::new();
        }
        let f = 10f64.powf(if self.neg { -u.round() } else { u.round() });
        if self.neg {
            format!("\u{2212}{}", tick(f))
        } else {
            tick(f)
        }
    }
}

struct PanelSpec<'a> {
    side: Side,
    series: &'a [LineSeries],
    x: (f64, f64),
    y: (f64, f64),
    y_log: bool,
    x_label: &'a str,
    y_label: &'a str,
    legend: bool,
}

/// Draws one panel.
fn draw_panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, p: &PanelSpec, k: f64) -> Result<(), PlotError> {
    let px = |v: f64| (v * k).round().max(1.0) as u32;
    let font = |size: f64| ("sans-serif", size * k).into_font();
    let mut builder = ChartBuilder::on(area);
    builder.margin(px(8.0)).x_label_area_size(px(40.0)).y_label_area_size(px(58.0));
    let xs = p.side;
    macro_rules! draw_with {
        ($chart:expr) => {{
            let mut c = $chart;
            c.configure_mesh()
                .x_desc(p.x_label)
                .y_desc(p.y_label)
                .x_labels(12)
                .y_labels(6)
                .max_light_lines(1)
                .x_label_formatter(&|u| xs.label(*u))
                .y_label_formatter(&|v| tick(*v))
                .label_style(font(11.0).color(&TEXT))
                .axis_desc_style(font(12.0).color(&TEXT))
                .bold_line_style(GRID_BOLD.stroke_width(px(1.0)))
                .light_line_style(GRID_LIGHT.stroke_width(px(1.0)))
                .axis_style(AXIS.stroke_width(px(1.0)))
                .draw()
                .map_err(backend)?;
            let mut rows: Vec<(&str, Swatch)> = Vec::new();
            for s in p.series {
                let color = RGBColor(s.color.0, s.color.1, s.color.2);
                let style = color.stroke_width(px(if s.dashed { 1.5 } else { 2.0 }));
                let run: Vec<(f64, f64)> = s
                    .points
                    .iter()
                    .filter(|(f, y)| *f > 0.0 && y.is_finite() && (!p.y_log || *y > 0.0))
                    .map(|(f, y)| (xs.x(*f), *y))
                    .collect();
                if run.is_empty() {
                    continue;
                }
                if s.dashed {
                    c.draw_series(DashedLineSeries::new(run, px(6.0), px(4.0), style)).map_err(backend)?;
                } else {
                    c.draw_series(plotters::series::LineSeries::new(run, style)).map_err(backend)?;
                }
                rows.push((s.label.as_str(), Swatch::Line { color, width: style.stroke_width, len: px(18.0) }));
            }
            if p.legend && rows.iter().any(|r| !r.0.is_empty()) {
                let style = LegendStyle::boxed(11.0 * k, px(6.0), 0.9);
                draw_legend(&c.plotting_area().strip_coord_spec(), &rows, Corner::UpperRight, &style)
                    .map_err(backend)?;
            }
        }};
    }
    let (x0, x1) = p.x;
    let (y0, y1) = p.y;
    if p.y_log {
        draw_with!(builder.build_cartesian_2d(x0..x1, (y0..y1).log_scale()).map_err(backend)?);
    } else {
        draw_with!(builder.build_cartesian_2d(x0..x1, y0..y1).map_err(backend)?);
    }
    Ok(())
}

/// Draws `plot` onto `area`: title on top, then magnitude (log-log) over
/// phase, negative frequencies left, positive right. The two magnitude
/// panels share their y range, and so do the two phase panels.
pub fn draw_two_sided_bode<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    plot: &TwoSidedBode,
) -> Result<(), PlotError> {
    let k = if plot.pixel_ratio.is_finite() { plot.pixel_ratio.clamp(0.5, 4.0) } else { 1.0 };
    let font = |size: f64| ("sans-serif", size * k).into_font();
    area.fill(&WHITE).map_err(backend)?;
    let p = panels(plot);
    let all_mag = [p.neg_mag.as_slice(), p.pos_mag.as_slice()];
    let all_ph = [p.neg_phase.as_slice(), p.pos_phase.as_slice()];
    let (Some(fx), Some(my), Some(py)) =
        (span(&all_mag, |q| q.0, true), span(&all_mag, |q| q.1, true), span(&all_ph, |q| q.1, false))
    else {
        area.draw(&Text::new("no data to plot", ((20.0 * k) as i32, (20.0 * k) as i32), font(14.0).color(&TEXT)))
            .map_err(backend)?;
        return area.present().map_err(backend);
    };
    let (lx0, lx1) = (fx.0.log10(), fx.1.log10().max(fx.0.log10() + 1e-3));
    let (my, py) = snapped(my, py);
    let (_, h) = area.dim_in_pixel();
    let title_h = ((22.0 * k).round() as u32).min(h / 4);
    // The legend in a strip under the panels (one row a curve), where it
    // hides no curve.
    let row = (16.0 * k).round() as u32;
    let foot_h = (row * plot.curves.len() as u32 + (6.0 * k) as u32).min(h / 3);
    let (head, rest) = area.split_vertically(title_h);
    let (body, foot) = rest.split_vertically(rest.dim_in_pixel().1.saturating_sub(foot_h));
    head.draw(&Text::new(plot.title.clone(), ((8.0 * k) as i32, (4.0 * k) as i32), font(13.0).color(&TEXT)))
        .map_err(backend)?;
    for (i, c) in plot.curves.iter().enumerate() {
        let y = (i as u32 * row + row / 2 + (3.0 * k) as u32) as i32;
        let (x0, x1) = ((58.0 * k) as i32, (84.0 * k) as i32);
        let color = RGBColor(c.color.0, c.color.1, c.color.2);
        let style = color.stroke_width(((if c.dashed { 1.5 } else { 2.0 }) * k).round().max(1.0) as u32);
        if c.dashed {
            let step = (6.0 * k) as i32;
            let mut x = x0;
            while x < x1 {
                foot.draw(&PathElement::new(vec![(x, y), ((x + step * 2 / 3).min(x1), y)], style)).map_err(backend)?;
                x += step;
            }
        } else {
            foot.draw(&PathElement::new(vec![(x0, y), (x1, y)], style)).map_err(backend)?;
        }
        let text = font(11.0).color(&TEXT).pos(Pos::new(HPos::Left, VPos::Center));
        foot.draw(&Text::new(c.label.clone(), (x1 + (6.0 * k) as i32, y), text)).map_err(backend)?;
    }
    let cells = body.split_evenly((2, 2));
    let mag_label = format!("|{}|  (pu)", plot.symbol);
    let ph_label = format!("\u{2220}{}  (deg)", plot.symbol);
    let specs = [
        (Side { neg: true }, &p.neg_mag, my, true, "", mag_label.as_str(), false),
        (Side { neg: false }, &p.pos_mag, my, true, "", "", false),
        (Side { neg: true }, &p.neg_phase, py, false, "f < 0, dq frame  (Hz)", ph_label.as_str(), false),
        (Side { neg: false }, &p.pos_phase, py, false, "f > 0, dq frame  (Hz)", "", false),
    ];
    for (cell, (side, series, y, y_log, x_label, y_label, legend)) in cells.iter().zip(specs) {
        let x = if side.neg { (-lx1, -lx0) } else { (lx0, lx1) };
        draw_panel(cell, &PanelSpec { side, series, x, y, y_log, x_label, y_label, legend }, k)?;
    }
    area.present().map_err(backend)
}

/// Renders `plot` to an SVG document.
#[cfg(not(target_arch = "wasm32"))]
pub fn two_sided_bode_svg(plot: &TwoSidedBode, width: u32, height: u32) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let area = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        draw_two_sided_bode(&area, plot)?;
    }
    Ok(svg)
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    fn curve(points: Vec<(f64, Complex64)>) -> TwoSidedBode {
        TwoSidedBode {
            title: "t".into(),
            symbol: "Y".into(),
            curves: vec![ComplexCurve { label: "c".into(), color: (0, 0, 200), dashed: false, points }],
            pixel_ratio: 1.0,
        }
    }

    #[test]
    fn each_side_is_sorted_by_abs_f_and_zero_frequency_is_left_out() {
        let y = |v: f64| Complex64::new(v, 0.0);
        let p = panels(&curve(vec![(-10.0, y(3.0)), (1.0, y(1.0)), (-1.0, y(2.0)), (0.0, y(9.0)), (10.0, y(4.0))]));
        assert_eq!(p.neg_mag[0].points, vec![(1.0, 2.0), (10.0, 3.0)]);
        assert_eq!(p.pos_mag[0].points, vec![(1.0, 1.0), (10.0, 4.0)]);
    }

    #[test]
    fn phase_is_unwrapped_through_180_degrees_from_the_smallest_f() {
        // 170, -170 (= 190), -150 (= 210): continuous upward.
        let at = |deg: f64| Complex64::from_polar(1.0, deg * PI / 180.0);
        let p = panels(&curve(vec![(1.0, at(170.0)), (2.0, at(-170.0)), (3.0, at(-150.0))]));
        let ph: Vec<f64> = p.pos_phase[0].points.iter().map(|q| q.1).collect();
        assert!((ph[1] - 190.0).abs() < 1e-9 && (ph[2] - 210.0).abs() < 1e-9, "{ph:?}");
    }

    #[test]
    fn the_axes_snap_to_125_steps_and_45_degrees_and_hold_under_a_small_change() {
        let on_125 = |v: f64| {
            let m = v / 10f64.powf(v.log10().floor());
            [1.0, 2.0, 5.0, 10.0].iter().any(|s| (m - s).abs() < 1e-9)
        };
        let (my, py) = snapped((0.031, 7.4), (-197.0, 23.0));
        assert!(on_125(my.0) && on_125(my.1), "{my:?}");
        assert!(my.0 <= 0.031 / 1.3 && my.1 >= 7.4 * 1.3, "{my:?} holds the padded data");
        assert_eq!(py, (-225.0, 45.0), "unwrapped phase, not clamped to +-180");
        // A 2 % change and a 3-degree shift: the same axes.
        assert_eq!(snapped((0.031 * 1.02, 7.4 * 0.98), (-194.0, 20.0)), (my, py));
        // A factor of 4: the magnitude axis moves.
        assert_ne!(snapped((0.031, 7.4 * 4.0), (-197.0, 23.0)).0, my);
        // A flat phase still gets a span.
        let (_, flat) = snapped((1.0, 1.0), (90.0, 90.0));
        assert!(flat.1 - flat.0 >= 45.0 && flat.0 <= 90.0 && flat.1 >= 90.0, "{flat:?}");
    }

    #[test]
    fn the_negative_side_is_mirrored_with_decade_labels() {
        let s = Side { neg: true };
        assert_eq!(s.x(100.0), -2.0);
        assert_eq!(s.label(-2.0), "\u{2212}100");
        assert_eq!(s.label(-2.5), "");
        assert_eq!(Side { neg: false }.label(3.0), "1000");
    }

    #[test]
    fn the_svg_has_four_panels_and_says_when_there_is_nothing() {
        let pts = (1..40).flat_map(|k| {
            let f = 10f64.powf(k as f64 / 10.0);
            [(f, Complex64::new(1.0, f)), (-f, Complex64::new(1.0, -0.5 * f))]
        });
        let svg = two_sided_bode_svg(&curve(pts.collect()), 800, 600).unwrap();
        assert!(svg.contains("f &lt; 0") || svg.contains("f < 0"), "no negative-side axis label");
        assert!(svg.matches("<polyline").count() + svg.matches("<path").count() >= 4, "fewer than 4 curves drawn");
        let empty = two_sided_bode_svg(&curve(vec![]), 300, 200).unwrap();
        assert!(empty.contains("no data to plot"));
    }
}
