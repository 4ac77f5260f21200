//! Pole map: eigenvalues in the complex plane, right-half plane shaded.
//!
//! Horizontal axis: `Re(lambda)` in 1/s. Vertical axis: `Im(lambda) / 2 pi`
//! in Hz (the damped frequency with its sign). Points are given as
//! eigenvalues `(re, im)` with `re` in 1/s and `im` in rad/s; the conversion
//! to Hz happens here, once.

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
    pub re: (f64, f64),
    pub im_hz: (f64, f64),
}

const TEXT: RGBColor = RGBColor(40, 44, 52);
const AXIS: RGBColor = RGBColor(90, 96, 110);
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
    let pts = data.series.iter().flat_map(|s| s.points.iter());
    let (mut lo, mut hi, mut fmax) = (0.0f64, 0.0f64, 0.0f64);
    for &(re, im) in pts {
        lo = lo.min(re);
        hi = hi.max(re);
        fmax = fmax.max((im / TAU).abs());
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

/// A tick label without trailing zeros: `-15`, `2.5`, `0.01`.
fn tick_label(v: f64) -> String {
    let s = format!("{:.6}", if v.abs() < 1e-9 { 0.0 } else { v });
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

fn backend<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> PlotError {
    PlotError::Backend(e.to_string())
}

/// Draws the pole map of `data` onto `area` (any plotters backend).
pub fn draw_pole_map<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, data: &PoleMapData) -> Result<(), PlotError> {
    for s in &data.series {
        if s.points.iter().any(|(re, im)| !re.is_finite() || !im.is_finite()) {
            return Err(PlotError::NotFinite { series: s.label.clone() });
        }
    }
    let k = if data.pixel_ratio.is_finite() { data.pixel_ratio.clamp(0.5, 4.0) } else { 1.0 };
    let px = |v: f64| (v * k).round().max(1.0) as u32;
    let font = |size: f64| ("sans-serif", size * k).into_font();
    let r = pole_map_ranges(data);
    let (x0, x1) = r.re;
    let (y0, y1) = r.im_hz;

    area.fill(&WHITE).map_err(backend)?;
    let mut chart = ChartBuilder::on(area)
        .margin(px(16.0))
        .x_label_area_size(px(48.0))
        .y_label_area_size(px(68.0))
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(backend)?;

    // Right-half plane: unstable region.
    chart
        .draw_series(std::iter::once(Rectangle::new([(0.0, y0), (x1, y1)], UNSTABLE.mix(0.09).filled())))
        .map_err(backend)?;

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
        .bold_line_style(RGBColor(222, 225, 232).stroke_width(px(1.0)))
        .light_line_style(RGBColor(241, 242, 246).stroke_width(px(1.0)))
        .axis_style(AXIS.stroke_width(px(1.0)))
        .draw()
        .map_err(backend)?;

    // The axes through the origin.
    let axis = AXIS.mix(0.8).stroke_width(px(1.0));
    chart
        .draw_series([
            PathElement::new(vec![(0.0, y0), (0.0, y1)], axis),
            PathElement::new(vec![(x0, 0.0), (x1, 0.0)], axis),
        ])
        .map_err(backend)?;
    // Label the shaded region just below its top edge, centred.
    chart
        .draw_series(std::iter::once(
            EmptyElement::at((x1 / 2.0, y1))
                + Text::new(
                    "unstable",
                    (0, px(6.0) as i32),
                    font(12.0).color(&UNSTABLE).pos(Pos::new(HPos::Center, VPos::Top)),
                ),
        ))
        .map_err(backend)?;

    for s in &data.series {
        let c = RGBColor(s.color.0, s.color.1, s.color.2);
        let style = c.stroke_width(px(2.0));
        let size = px(6.0);
        chart
            .draw_series(s.points.iter().map(move |&(re, im)| Cross::new((re, im / TAU), size, style)))
            .map_err(backend)?
            .label(s.label.as_str())
            .legend(move |(x, y)| Cross::new((x, y), size, style));
    }

    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerRight)
        .margin(px(8.0))
        .label_font(font(13.0).color(&TEXT))
        .background_style(WHITE.mix(0.92))
        .border_style(RGBColor(210, 214, 222))
        .draw()
        .map_err(backend)?;

    area.present().map_err(backend)?;
    Ok(())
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

    #[cfg(not(target_arch = "wasm32"))]
    #[test]
    fn a_nan_point_is_an_error_not_a_panic() {
        let d = data(vec![(f64::NAN, 0.0)]);
        assert!(matches!(pole_map_svg(&d, 300, 200), Err(PlotError::NotFinite { .. })));
    }
}
