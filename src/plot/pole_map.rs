//! Pole map: eigenvalues in the complex plane, right-half plane shaded.
//!
//! Horizontal axis: `Re(lambda)` in 1/s. Vertical axis: `Im(lambda) / 2 pi`
//! in Hz (the damped frequency with its sign). Points are given as
//! eigenvalues `(re, im)` with `re` in 1/s and `im` in rad/s; the conversion
//! to Hz happens here, once.

use super::legend::{draw_legend, emptiest_corner, legend_size, Area, Corner, LegendStyle, Swatch};
use super::style::{backend, AXIS, GRID_BOLD, GRID_LIGHT, TEXT};
use super::PlotError;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::f64::consts::TAU;

/// One labelled set of poles, drawn with one colour and marker.
#[derive(Clone, Debug, PartialEq)]
pub struct PoleSeries {
    /// Legend text, e.g. "passive network".
    pub label: String,
    /// Marker colour, sRGB.
    pub color: (u8, u8, u8),
    /// Eigenvalues `(re, im)`: `re` in 1/s, `im` in rad/s.
    pub points: Vec<(f64, f64)>,
}

/// Everything the pole map draws.
#[derive(Clone, Debug, PartialEq)]
pub struct PoleMapData {
    /// Series in drawing order (later ones on top).
    pub series: Vec<PoleSeries>,
    /// Device pixels per CSS pixel (`window.devicePixelRatio`; 1 for SVG).
    /// Fonts, markers and line widths are scaled by it so that a canvas
    /// sized in device pixels stays crisp and readable.
    pub pixel_ratio: f64,
}

/// Plotted ranges: real axis in 1/s, imaginary axis in Hz.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoleMapRanges {
    /// Real axis, 1/s.
    pub re: (f64, f64),
    /// Imaginary axis over 2 pi, Hz.
    pub im_hz: (f64, f64),
}

const UNSTABLE: RGBColor = RGBColor(214, 69, 65);

/// Smallest "nice" number (1, 1.5, 2, 2.5, 3, 4, 5, 6, 8 times a power of
/// ten) at or above `v > 0`. Rounding ranges this way keeps the axes still
/// while a slider moves the poles a little.
fn nice_ceil(v: f64) -> f64 {
    if !v.is_finite() || v <= 0.0 {
        return 1.0;
    }
    let p = 10f64.powf(v.log10().floor());
    [1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0]
        .iter()
        .map(|m| m * p)
        .find(|&c| c >= v * (1.0 - 1e-12))
        .unwrap_or(10.0 * p)
}

/// The ranges the map will use for `data`: the origin always in view, some
/// right-half plane always visible, the imaginary axis symmetric.
pub fn pole_map_ranges(data: &PoleMapData) -> PoleMapRanges {
    ranges_for(data.series.iter().flat_map(|s| s.points.iter().copied()))
}

/// A tick label without trailing zeros: `-15`, `2.5`, `0.01`.
fn tick_label(v: f64) -> String {
    let s = format!("{:.6}", if v.abs() < 1e-9 { 0.0 } else { v });
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// A root locus: one eigenvalue branch followed over a Zg sweep, drawn as a
/// thin line with arrowheads pointing the way the swept parameter grows.
/// Points are `(re, im)` in 1/s and rad/s, in ascending order of the swept
/// parameter; a non-finite point splits the line (a value where the
/// operating point did not solve).
#[derive(Clone, Debug, PartialEq)]
pub struct PoleLocus {
    /// sRGB.
    pub color: (u8, u8, u8),
    pub points: Vec<(f64, f64)>,
}

/// What the interactive pole map adds to [`PoleMapData`]: loci, the poles
/// at the current Zg (filled discs, listed in the legend), a selected pole
/// (ringed) and an explicit zoom.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PoleMapExtras {
    /// Loci, drawn first (under the poles).
    pub loci: Vec<PoleLocus>,
    /// Poles at the current Zg, one series per mode: filled discs.
    pub current: Vec<PoleSeries>,
    /// The selected pole `(re, im)` (1/s, rad/s), ringed.
    pub selected: Option<(f64, f64)>,
    /// Plotted ranges; `None`: fit everything (series, current and loci).
    pub view: Option<PoleMapRanges>,
    /// Which layers to draw (a page can cache the background).
    pub layers: PoleMapLayers,
    /// Whether to say, in the plot's upper left corner, how many of the
    /// poles (`series` and `current`) lie outside the view
    /// ([`offscale_note`]).
    pub note_offscale: bool,
}

/// The pole map in two layers: the background (axes, shading, grid, loci,
/// `series`) changes only with the loci and the zoom; the foreground
/// (current poles, selection, legend) with every Zg. Drawing the foreground
/// alone leaves what is already on the backend and lays the same axes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PoleMapLayers {
    /// Both.
    #[default]
    All,
    Background,
    Foreground,
}

/// Where the plot landed on the backend, for hit-testing a pointer:
/// the plotting area in backend pixels and the ranges it shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlotFrame {
    /// Left and right edge of the plotting area, backend pixels.
    pub x_px: (i32, i32),
    /// Top and bottom edge, backend pixels.
    pub y_px: (i32, i32),
    pub ranges: PoleMapRanges,
}

impl PlotFrame {
    /// Backend pixel of an eigenvalue `(re, im)` (1/s, rad/s).
    pub fn to_px(&self, re: f64, im: f64) -> (f64, f64) {
        let (x0, x1) = self.ranges.re;
        let (y0, y1) = self.ranges.im_hz;
        let fx = (re - x0) / (x1 - x0);
        let fy = (im / TAU - y0) / (y1 - y0);
        (
            self.x_px.0 as f64 + fx * (self.x_px.1 - self.x_px.0) as f64,
            self.y_px.1 as f64 - fy * (self.y_px.1 - self.y_px.0) as f64,
        )
    }
}

/// The ranges that fit `points` (1/s, rad/s) as [`pole_map_ranges`] does.
pub fn ranges_for(points: impl IntoIterator<Item = (f64, f64)>) -> PoleMapRanges {
    let (mut lo, mut hi, mut fmax) = (0.0f64, 0.0f64, 0.0f64);
    for (re, im) in points {
        if re.is_finite() && im.is_finite() {
            lo = lo.min(re);
            hi = hi.max(re);
            fmax = fmax.max((im / TAU).abs());
        }
    }
    let mut left = if lo < 0.0 { nice_ceil(-lo * 1.15) } else { 0.0 };
    let mut right = if hi > 0.0 { nice_ceil(hi * 1.15) } else { 0.0 };
    if left == 0.0 && right == 0.0 {
        left = 1.0;
    }
    right = right.max(nice_ceil(0.3 * left));
    left = left.max(0.3 * right);
    let f = if fmax > 0.0 { nice_ceil(fmax * 1.1) } else { 1.0 };
    PoleMapRanges { re: (-left, right), im_hz: (-f, f) }
}

/// Clips the segment `a`-`b` to the box (Liang-Barsky); `None` if it
/// misses.
fn clip_segment(a: (f64, f64), b: (f64, f64), bx: (f64, f64, f64, f64)) -> Option<((f64, f64), (f64, f64))> {
    let (xmin, xmax, ymin, ymax) = bx;
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [(-dx, a.0 - xmin), (dx, xmax - a.0), (-dy, a.1 - ymin), (dy, ymax - a.1)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    (t0 <= t1).then_some(((a.0 + t0 * dx, a.1 + t0 * dy), (a.0 + t1 * dx, a.1 + t1 * dy)))
}

/// Splits a polyline (x, y in plot units) into the runs inside the box.
fn clipped_runs(points: &[(f64, f64)], bx: (f64, f64, f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let mut runs: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut open = false;
    for w in points.windows(2) {
        let (a, b) = (w[0], w[1]);
        if !(a.0.is_finite() && a.1.is_finite() && b.0.is_finite() && b.1.is_finite()) {
            open = false;
            continue;
        }
        match clip_segment(a, b, bx) {
            Some((p, q)) => {
                let joins = open && runs.last().and_then(|r| r.last()).is_some_and(|l| *l == p);
                if !joins {
                    runs.push(vec![p]);
                }
                runs.last_mut().expect("just pushed").push(q);
                open = q == b;
            }
            None => open = false,
        }
    }
    runs
}

/// An arrowhead on a locus, in plot units (`Re` in 1/s, `Im / 2 pi` in
/// Hz): its tip and the point on the locus one arrow length behind it, so
/// `tail -> tip` is the way the swept parameter grows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocusArrow {
    pub tail: (f64, f64),
    pub tip: (f64, f64),
}

/// Length of a locus arrowhead and the spacing between arrowheads along a
/// locus, CSS pixels.
const ARROW_LEN_PX: f64 = 7.0;
const ARROW_SPACING_PX: f64 = 160.0;

/// The arrowheads of one locus (`points` in plot units, ascending in the
/// swept parameter) clipped to the box `bx` = `(x0, x1, y0, y1)`: one per
/// `spacing_px` of drawn length (at least one on every run longer than two
/// arrow lengths), centred on the run. `px_per_unit` is the pixels per plot
/// unit of each axis, so arrows have the same length whichever way the
/// locus runs on screen.
pub fn locus_arrows(
    points: &[(f64, f64)],
    bx: (f64, f64, f64, f64),
    px_per_unit: (f64, f64),
    len_px: f64,
    spacing_px: f64,
) -> Vec<LocusArrow> {
    let (sx, sy) = px_per_unit;
    if !(sx > 0.0 && sy > 0.0 && len_px > 0.0 && spacing_px > 0.0) {
        return Vec::new();
    }
    let to_px = |p: (f64, f64)| (p.0 * sx, p.1 * sy);
    let mut out = Vec::new();
    for run in clipped_runs(points, bx) {
        let px: Vec<(f64, f64)> = run.iter().map(|&p| to_px(p)).collect();
        let mut cum = vec![0.0];
        for w in px.windows(2) {
            let d = ((w[1].0 - w[0].0).powi(2) + (w[1].1 - w[0].1).powi(2)).sqrt();
            cum.push(cum.last().copied().unwrap_or(0.0) + d);
        }
        let total = cum.last().copied().unwrap_or(0.0);
        if total < 2.0 * len_px {
            continue;
        }
        let n = (total / spacing_px).floor().max(1.0) as usize;
        for k in 0..n {
            let at = (k as f64 + 0.5) * total / n as f64;
            let (tip, tail) = (point_at(&px, &cum, at), point_at(&px, &cum, (at - len_px).max(0.0)));
            out.push(LocusArrow { tail: (tail.0 / sx, tail.1 / sy), tip: (tip.0 / sx, tip.1 / sy) });
        }
    }
    out
}

/// The point at arc length `at` along the polyline `px` whose cumulative
/// lengths are `cum`.
fn point_at(px: &[(f64, f64)], cum: &[f64], at: f64) -> (f64, f64) {
    let i = cum.partition_point(|&c| c <= at).clamp(1, px.len().max(2) - 1);
    let (a, b) = (px[i - 1], px[i]);
    let seg = cum[i] - cum[i - 1];
    let f = if seg > 0.0 { ((at - cum[i - 1]) / seg).clamp(0.0, 1.0) } else { 0.0 };
    (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1))
}

/// The triangle of an arrowhead (plot units): its tip and two barbs one
/// arrow length `len_px` behind it, half as wide, in pixels per plot unit
/// `scale`.
fn arrowhead(a: LocusArrow, scale: (f64, f64), len_px: f64) -> [(f64, f64); 3] {
    let (sx, sy) = scale;
    let (tx, ty) = (a.tip.0 * sx, a.tip.1 * sy);
    let (dx, dy) = (tx - a.tail.0 * sx, ty - a.tail.1 * sy);
    let n = (dx * dx + dy * dy).sqrt().max(1e-12);
    let (ux, uy) = (dx / n, dy / n);
    let (bx, by) = (tx - ux * len_px, ty - uy * len_px);
    let w = 0.45 * len_px;
    [a.tip, ((bx - uy * w) / sx, (by + ux * w) / sy), ((bx + uy * w) / sx, (by - ux * w) / sy)]
}

/// How many poles `(re, im)` (1/s, rad/s) lie outside the view `r`, as a
/// note: "3 poles left of -2000 1/s; 2 poles beyond ±400 Hz". `None` when
/// every pole is in view.
pub fn offscale_note(points: impl IntoIterator<Item = (f64, f64)>, r: &PoleMapRanges) -> Option<String> {
    let (mut left, mut right, mut beyond) = (0usize, 0usize, 0usize);
    for (re, im) in points {
        if !(re.is_finite() && im.is_finite()) {
            continue;
        }
        let f = im / TAU;
        if re < r.re.0 {
            left += 1;
        } else if re > r.re.1 {
            right += 1;
        } else if f < r.im_hz.0 || f > r.im_hz.1 {
            beyond += 1;
        }
    }
    let poles = |n: usize| if n == 1 { "1 pole".to_string() } else { format!("{n} poles") };
    let mut parts = Vec::new();
    if left > 0 {
        parts.push(format!("{} left of {} 1/s", poles(left), tick_label(r.re.0)));
    }
    if right > 0 {
        parts.push(format!("{} right of {} 1/s", poles(right), tick_label(r.re.1)));
    }
    if beyond > 0 {
        let f = r.im_hz.0.abs().max(r.im_hz.1.abs());
        parts.push(format!("{} beyond ±{} Hz", poles(beyond), tick_label(f)));
    }
    (!parts.is_empty()).then(|| parts.join("; "))
}

/// Draws the pole map of `data` onto `area` (any plotters backend).
pub fn draw_pole_map<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, data: &PoleMapData) -> Result<(), PlotError> {
    draw_pole_map_with(area, data, &PoleMapExtras::default()).map(|_| ())
}

/// Draws the pole map with loci, current poles, a selection and a zoom;
/// returns where the plotting area landed (for pointer hit-testing).
pub fn draw_pole_map_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &PoleMapData,
    extras: &PoleMapExtras,
) -> Result<PlotFrame, PlotError> {
    for s in data.series.iter().chain(&extras.current) {
        if s.points.iter().any(|(re, im)| !re.is_finite() || !im.is_finite()) {
            return Err(PlotError::NotFinite { series: s.label.clone() });
        }
    }
    let k = if data.pixel_ratio.is_finite() { data.pixel_ratio.clamp(0.5, 4.0) } else { 1.0 };
    let px = |v: f64| (v * k).round().max(1.0) as u32;
    let r = extras.view.unwrap_or_else(|| {
        let pts = data.series.iter().chain(&extras.current).flat_map(|s| s.points.iter().copied());
        let loci = extras.loci.iter().flat_map(|l| l.points.iter().copied());
        ranges_for(pts.chain(loci))
    });
    let (x0, x1) = r.re;
    let (y0, y1) = r.im_hz;
    let inside = |re: f64, f: f64| re >= x0 && re <= x1 && f >= y0 && f <= y1;
    let back = extras.layers != PoleMapLayers::Foreground;
    let front = extras.layers != PoleMapLayers::Background;

    if back {
        area.fill(&WHITE).map_err(backend)?;
    }
    let mut chart = ChartBuilder::on(area)
        .margin(px(14.0))
        .x_label_area_size(px(44.0))
        .y_label_area_size(px(64.0))
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(backend)?;
    if back {
        draw_background(&mut chart, data, extras, k, inside)?;
    }
    if front {
        draw_foreground(&mut chart, data, extras, k, inside)?;
    }
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    area.present().map_err(backend)?;
    Ok(PlotFrame { x_px: (xr.start, xr.end), y_px: (yr.start, yr.end), ranges: r })
}

type Chart<'a, DB> =
    ChartContext<'a, DB, Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>>;

fn draw_background<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    data: &PoleMapData,
    extras: &PoleMapExtras,
    k: f64,
    inside: impl Fn(f64, f64) -> bool,
) -> Result<(), PlotError> {
    let px = |v: f64| (v * k).round().max(1.0) as u32;
    let font = |size: f64| ("sans-serif", size * k).into_font();
    let (xs, ys) = (chart.x_range(), chart.y_range());
    let (x0, x1, y0, y1) = (xs.start, xs.end, ys.start, ys.end);

    // Right-half plane: unstable region.
    if x1 > 0.0 {
        chart
            .draw_series(std::iter::once(Rectangle::new([(0.0f64.max(x0), y0), (x1, y1)], UNSTABLE.mix(0.09).filled())))
            .map_err(backend)?;
    }

    chart
        .configure_mesh()
        .x_desc("Re λ  (1/s)")
        .y_desc("Im λ / 2π  (Hz)")
        .x_labels(9)
        .y_labels(9)
        .max_light_lines(1)
        .x_label_formatter(&|v| tick_label(*v))
        .y_label_formatter(&|v| tick_label(*v))
        .label_style(font(13.0).color(&TEXT))
        .axis_desc_style(font(14.0).color(&TEXT))
        .bold_line_style(GRID_BOLD.stroke_width(px(1.0)))
        .light_line_style(GRID_LIGHT.stroke_width(px(1.0)))
        .axis_style(AXIS.stroke_width(px(1.0)))
        .draw()
        .map_err(backend)?;

    // The axes through the origin.
    let axis = AXIS.mix(0.8).stroke_width(px(1.0));
    let mut axes = Vec::new();
    if x0 <= 0.0 && x1 >= 0.0 {
        axes.push(PathElement::new(vec![(0.0, y0), (0.0, y1)], axis));
    }
    if y0 <= 0.0 && y1 >= 0.0 {
        axes.push(PathElement::new(vec![(x0, 0.0), (x1, 0.0)], axis));
    }
    chart.draw_series(axes).map_err(backend)?;
    if x1 > 0.0 {
        chart
            .draw_series(std::iter::once(
                EmptyElement::at(((x0.max(0.0) + x1) / 2.0, y1))
                    + Text::new(
                        "unstable",
                        (0, px(6.0) as i32),
                        font(12.0).color(&UNSTABLE).pos(Pos::new(HPos::Center, VPos::Top)),
                    ),
            ))
            .map_err(backend)?;
    }

    // Loci under everything else, clipped to the view, with arrowheads the
    // way the parameter grows (sized in pixels: the scale of each axis).
    let bx = (x0, x1, y0, y1);
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    let scale = ((xr.end - xr.start) as f64 / (x1 - x0), (yr.end - yr.start) as f64 / (y1 - y0));
    for l in &extras.loci {
        let c = RGBColor(l.color.0, l.color.1, l.color.2);
        let style = c.mix(0.55).stroke_width(px(1.3));
        let pts: Vec<(f64, f64)> = l.points.iter().map(|&(re, im)| (re, im / TAU)).collect();
        let runs = clipped_runs(&pts, bx);
        chart.draw_series(runs.into_iter().map(|run| PathElement::new(run, style))).map_err(backend)?;
        let heads = locus_arrows(&pts, bx, scale, ARROW_LEN_PX * k, ARROW_SPACING_PX * k)
            .into_iter()
            .map(|a| Polygon::new(arrowhead(a, scale, ARROW_LEN_PX * k).to_vec(), c.mix(0.8).filled()));
        chart.draw_series(heads).map_err(backend)?;
    }

    for s in &data.series {
        let c = RGBColor(s.color.0, s.color.1, s.color.2);
        let style = c.stroke_width(px(2.0));
        let size = px(6.0);
        chart
            .draw_series(
                s.points
                    .iter()
                    .filter(|&&(re, im)| inside(re, im / TAU))
                    .map(move |&(re, im)| Cross::new((re, im / TAU), size, style)),
            )
            .map_err(backend)?;
    }
    if extras.layers == PoleMapLayers::All {
        return Ok(());
    }
    // Background alone: the legend of `series` here (the foreground draws
    // the legend of everything otherwise).
    if !data.series.is_empty() {
        let mut marks: Vec<&[(f64, f64)]> = data.series.iter().map(|s| s.points.as_slice()).collect();
        let loci: Vec<&[(f64, f64)]> = extras.loci.iter().map(|l| l.points.as_slice()).collect();
        marks.extend(&loci);
        let rows: Vec<(&str, Swatch)> = data.series.iter().map(|s| (s.label.as_str(), series_swatch(s, k))).collect();
        draw_legend_here(chart, k, &marks, loci.len(), &rows)?;
    }
    Ok(())
}

fn draw_foreground<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    data: &PoleMapData,
    extras: &PoleMapExtras,
    k: f64,
    inside: impl Fn(f64, f64) -> bool,
) -> Result<(), PlotError> {
    let px = |v: f64| (v * k).round().max(1.0) as u32;
    for s in &extras.current {
        let c = RGBColor(s.color.0, s.color.1, s.color.2);
        let size = px(4.5);
        let edge = WHITE.stroke_width(px(1.0));
        chart
            .draw_series(s.points.iter().filter(|&&(re, im)| inside(re, im / TAU)).flat_map(move |&(re, im)| {
                [Circle::new((re, im / TAU), size, c.filled()), Circle::new((re, im / TAU), size, edge)]
            }))
            .map_err(backend)?;
    }

    if extras.note_offscale {
        let pts = data.series.iter().chain(&extras.current).flat_map(|s| s.points.iter().copied());
        let (xs, ys) = (chart.x_range(), chart.y_range());
        let view = PoleMapRanges { re: (xs.start, xs.end), im_hz: (ys.start, ys.end) };
        if let Some(note) = offscale_note(pts, &view) {
            let font = ("sans-serif", 12.0 * k).into_font().color(&TEXT).pos(Pos::new(HPos::Left, VPos::Top));
            let pad = px(6.0) as i32;
            chart
                .draw_series(std::iter::once(EmptyElement::at((xs.start, ys.end)) + Text::new(note, (pad, pad), font)))
                .map_err(backend)?;
        }
    }

    if let Some((re, im)) = extras.selected {
        if inside(re, im / TAU) {
            let ring = TEXT.stroke_width(px(2.0));
            chart.draw_series(std::iter::once(Circle::new((re, im / TAU), px(9.0), ring))).map_err(backend)?;
        }
    }

    if !data.series.is_empty() || !extras.current.is_empty() {
        // What this layer knows of the data: the series, the current poles
        // and the loci when it draws them (all layers at once).
        let mut marks: Vec<&[(f64, f64)]> = data.series.iter().map(|s| s.points.as_slice()).collect();
        marks.extend(extras.current.iter().map(|s| s.points.as_slice()));
        let loci: Vec<&[(f64, f64)]> = extras.loci.iter().map(|l| l.points.as_slice()).collect();
        let n_loci = loci.len();
        marks.extend(loci);
        // The legend lists `series` too (the foreground layer alone draws
        // the legend of everything, over the background's).
        let mut rows: Vec<(&str, Swatch)> =
            data.series.iter().map(|s| (s.label.as_str(), series_swatch(s, k))).collect();
        rows.extend(extras.current.iter().map(|s| {
            let color = RGBColor(s.color.0, s.color.1, s.color.2);
            (s.label.as_str(), Swatch::Dot { color, size: (4.5 * k).round().max(1.0) as u32 })
        }));
        draw_legend_here(chart, k, &marks, n_loci, &rows)?;
    }
    Ok(())
}

/// The legend in the map's style, in the corner where it covers the least
/// of `marks` (eigenvalues `(re, im)` in 1/s and rad/s; the last `n_lines`
/// of them are loci, drawn as lines, the others markers), lower left when
/// that is as empty as any.
fn draw_legend_here<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    k: f64,
    marks: &[&[(f64, f64)]],
    n_lines: usize,
    rows: &[(&str, Swatch)],
) -> Result<(), PlotError> {
    let px = |v: f64| (v * k).round().max(1.0) as u32;
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    let area = Area { x0: xr.start as f64, y0: yr.start as f64, x1: xr.end as f64, y1: yr.end as f64 };
    let to_px = |&(re, im): &(f64, f64)| {
        if re.is_finite() && im.is_finite() {
            let (x, y) = chart.backend_coord(&(re, im / TAU));
            (x as f64, y as f64)
        } else {
            (f64::NAN, f64::NAN)
        }
    };
    let split = marks.len().saturating_sub(n_lines);
    let mut curves: Vec<Vec<(f64, f64)>> = Vec::new();
    for m in &marks[..split] {
        // A pole under the legend hides more than a stretch of locus does:
        // a marker counts as ten points of a line.
        curves.extend(m.iter().map(|p| vec![to_px(p); 10]));
    }
    curves.extend(marks[split..].iter().map(|m| m.iter().map(to_px).collect()));
    let labels: Vec<&str> = rows.iter().map(|r| r.0).collect();
    let size = legend_size(&labels, 13.0 * k);
    let prefer = [Corner::LowerLeft, Corner::UpperLeft, Corner::LowerRight, Corner::UpperRight];
    let corner = emptiest_corner(&curves, area, size, 8.0 * k, prefer);
    let style = LegendStyle::boxed(13.0 * k, px(8.0), 0.92);
    draw_legend(&chart.plotting_area().strip_coord_spec(), rows, corner, &style).map_err(backend)?;
    Ok(())
}

/// The legend swatch of a pole series: its cross marker.
fn series_swatch(s: &PoleSeries, k: f64) -> Swatch {
    let px = |v: f64| (v * k).round().max(1.0) as u32;
    Swatch::Cross { color: RGBColor(s.color.0, s.color.1, s.color.2), size: px(6.0), width: px(2.0) }
}

/// Renders the pole map to an SVG document of `width` x `height` pixels.
#[cfg(not(target_arch = "wasm32"))]
pub fn pole_map_svg(data: &PoleMapData, width: u32, height: u32) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let area = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        draw_pole_map(&area, data)?;
    }
    Ok(svg)
}

/// Renders the pole map with loci, current poles and the other
/// [`PoleMapExtras`] to an SVG document of `width` x `height` pixels.
#[cfg(not(target_arch = "wasm32"))]
pub fn pole_map_svg_with(
    data: &PoleMapData,
    extras: &PoleMapExtras,
    width: u32,
    height: u32,
) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let area = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        draw_pole_map_with(&area, data, extras)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn data(points: Vec<(f64, f64)>) -> PoleMapData {
        PoleMapData { series: vec![PoleSeries { label: "test".into(), color: (1, 2, 3), points }], pixel_ratio: 1.0 }
    }

    #[test]
    fn nice_ceil_rounds_up_to_a_short_mantissa() {
        assert_eq!(nice_ceil(12.2), 15.0);
        assert_eq!(nice_ceil(604.0), 800.0);
        assert_eq!(nice_ceil(0.03), 0.03);
        assert_eq!(nice_ceil(0.0), 1.0);
        assert_eq!(nice_ceil(f64::NAN), 1.0);
    }

    #[test]
    fn tick_labels_drop_trailing_zeros() {
        assert_eq!(tick_label(-15.0), "-15");
        assert_eq!(tick_label(2.5), "2.5");
        assert_eq!(tick_label(800.0), "800");
        assert_eq!(tick_label(-1e-12), "0");
    }

    #[test]
    fn ranges_hold_every_point_the_origin_and_some_right_half_plane() {
        let r = pole_map_ranges(&data(vec![(-10.6, 3450.0), (-6.5, -314.0)]));
        assert!(r.re.0 <= -10.6 && r.re.1 > 0.0);
        assert!(r.im_hz.1 >= 3450.0 / TAU && r.im_hz.0 == -r.im_hz.1);
        let r = pole_map_ranges(&data(vec![(5.0, 0.0)]));
        assert!(r.re.0 < 0.0 && r.re.1 >= 5.0);
        let r = pole_map_ranges(&data(vec![]));
        assert!(r.re.0 < 0.0 && r.re.1 > 0.0 && r.im_hz.1 > 0.0);
    }

    #[test]
    fn segments_are_clipped_to_the_view() {
        let bx = (-1.0, 1.0, -1.0, 1.0);
        assert_eq!(clip_segment((-2.0, 0.0), (2.0, 0.0), bx), Some(((-1.0, 0.0), (1.0, 0.0))));
        assert_eq!(clip_segment((2.0, 2.0), (3.0, 3.0), bx), None);
        let runs = clipped_runs(&[(0.0, 0.0), (0.5, 0.0), (5.0, 0.0), (0.5, 0.5), (0.0, 0.5)], bx);
        assert_eq!(runs.len(), 2, "{runs:?}");
        assert_eq!(runs[0], vec![(0.0, 0.0), (0.5, 0.0), (1.0, 0.0)]);
        let gap = clipped_runs(&[(0.0, 0.0), (f64::NAN, 0.0), (0.5, 0.5), (0.6, 0.6)], bx);
        assert_eq!(gap, vec![vec![(0.5, 0.5), (0.6, 0.6)]]);
    }

    #[test]
    fn locus_arrows_point_the_way_the_parameter_grows() {
        let bx = (-100.0, 10.0, -50.0, 50.0);
        // Ascending parameter: the pole moves right and up.
        let up: Vec<(f64, f64)> = (0..=20).map(|i| (-90.0 + 4.0 * i as f64, 2.0 * i as f64)).collect();
        let arrows = locus_arrows(&up, bx, (4.0, 4.0), 7.0, 160.0);
        assert!(!arrows.is_empty());
        for a in &arrows {
            assert!(a.tip.0 > a.tail.0 && a.tip.1 > a.tail.1, "{a:?}");
            // One arrow length (7 px at 4 px per unit) from tail to tip.
            let len = (((a.tip.0 - a.tail.0) * 4.0).powi(2) + ((a.tip.1 - a.tail.1) * 4.0).powi(2)).sqrt();
            assert!((len - 7.0).abs() < 1e-9, "{len}");
        }
        // The same path swept the other way points the other way.
        let down: Vec<(f64, f64)> = up.iter().rev().copied().collect();
        for a in locus_arrows(&down, bx, (4.0, 4.0), 7.0, 160.0) {
            assert!(a.tip.0 < a.tail.0 && a.tip.1 < a.tail.1, "{a:?}");
        }
        // A locus shorter than two arrow lengths on screen gets none; a
        // long one several, spread along it.
        assert!(locus_arrows(&[(0.0, 0.0), (1.0, 0.0)], bx, (4.0, 4.0), 7.0, 160.0).is_empty());
        let long = locus_arrows(&[(-100.0, 0.0), (10.0, 0.0)], bx, (10.0, 10.0), 7.0, 160.0);
        assert_eq!(long.len(), 6, "{long:?}");
    }

    #[test]
    fn the_offscale_note_counts_the_poles_outside_the_view() {
        let r = PoleMapRanges { re: (-2000.0, 500.0), im_hz: (-400.0, 400.0) };
        let pts =
            [(-20000.0, 0.0), (-9000.0, 3000.0), (-9000.0, -3000.0), (-10.0, 0.0), (-5.0, TAU * 900.0), (600.0, 0.0)];
        assert_eq!(
            offscale_note(pts, &r).as_deref(),
            Some("3 poles left of -2000 1/s; 1 pole right of 500 1/s; 1 pole beyond ±400 Hz")
        );
        assert_eq!(offscale_note([(-10.0, 1.0)], &r), None);
    }

    #[cfg(not(target_arch = "wasm32"))]
    #[test]
    fn the_drawn_map_carries_the_locus_arrows_and_the_offscale_note() {
        let locus =
            PoleLocus { color: (10, 20, 30), points: (0..=30).map(|i| (-60.0 + 2.0 * i as f64, 100.0)).collect() };
        let extras = PoleMapExtras {
            loci: vec![locus],
            current: vec![PoleSeries {
                label: "now".into(),
                color: (1, 2, 3),
                points: vec![(-30.0, 100.0), (-5000.0, 0.0)],
            }],
            view: Some(PoleMapRanges { re: (-100.0, 20.0), im_hz: (-30.0, 30.0) }),
            note_offscale: true,
            ..Default::default()
        };
        let svg = pole_map_svg_with(&data(vec![]), &extras, 600, 400).unwrap();
        assert!(svg.contains("<polygon") && svg.contains("fill=\"#0A141E\""), "no arrowhead in the locus colour");
        assert!(svg.contains("1 pole left of -100 1/s"), "no note");
        let plain =
            pole_map_svg_with(&data(vec![]), &PoleMapExtras { note_offscale: false, ..extras }, 600, 400).unwrap();
        assert!(!plain.contains("left of"));
    }

    #[cfg(not(target_arch = "wasm32"))]
    #[test]
    fn a_nan_point_is_an_error_not_a_panic() {
        let d = data(vec![(f64::NAN, 0.0)]);
        assert!(matches!(pole_map_svg(&d, 300, 200), Err(PlotError::NotFinite { .. })));
    }
}
