//! Where a plot's legend goes: the corner of the plotting area where its
//! box covers the least of the plot's data (curves and markers), so on a
//! small canvas (a phone's 390 px) the legend does not sit on the loci or
//! the curves it explains. Decided from the data as drawn (backend pixels),
//! before the legend is drawn; [`draw_legend`] then draws it there.
//!
//! The legend is drawn here rather than by plotters' `configure_series_labels`
//! because that measures each row's text with its font code, which in the
//! browser adds a `<span>` to the page and reads its size: a forced layout of
//! the whole document per row, three times per row, on every redraw (a
//! quarter of the page's time per input). [`draw_legend`] asks the backend
//! (`estimate_text_size`), which the page answers from the canvas's own
//! cached `measureText`.

use super::style::{LEGEND_BORDER, TEXT};
use plotters::coord::Shift;
use plotters::prelude::*;

/// A corner of the plotting area.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Corner {
    UpperLeft,
    UpperRight,
    LowerLeft,
    LowerRight,
}

/// The plotting area, backend pixels (x right, y down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Area {
    pub x0: f64,
    pub y0: f64,
    pub x1: f64,
    pub y1: f64,
}

/// The size of a legend of `labels` drawn in a font of `font` backend
/// pixels (plotters renders it at about `font / 1.24`), with its marker,
/// padding and rows as plotters lays them out: `(width, height)`, backend
/// pixels. An estimate on the generous side (the layout must not depend on
/// a backend's font metrics).
pub fn legend_size(labels: &[&str], font: f64) -> (f64, f64) {
    let chars = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0) as f64;
    let rows = labels.iter().filter(|l| !l.is_empty()).count() as f64;
    (chars * 0.6 * font / 1.24 + 2.6 * font, rows * 1.15 * font + 0.8 * font)
}

/// The box a legend of `size` takes in `corner` of `area`, `margin` in
/// from its edges.
fn legend_box(area: Area, size: (f64, f64), margin: f64, corner: Corner) -> Area {
    let left = matches!(corner, Corner::UpperLeft | Corner::LowerLeft);
    let upper = matches!(corner, Corner::UpperLeft | Corner::UpperRight);
    let x0 = if left { area.x0 + margin } else { area.x1 - margin - size.0 };
    let y0 = if upper { area.y0 + margin } else { area.y1 - margin - size.1 };
    Area { x0, y0, x1: x0 + size.0, y1: y0 + size.1 }
}

/// The corner of `area` where a legend of `size`, `margin` in from the
/// edges, covers the least of `curves` (polylines and single markers in
/// backend pixels; NaN points break a line). Coverage counts points along
/// each segment, at most every two pixels, so a long straight stretch
/// weighs as its length. Ties go to the earlier corner of `prefer`.
pub fn emptiest_corner(
    curves: &[Vec<(f64, f64)>],
    area: Area,
    size: (f64, f64),
    margin: f64,
    prefer: [Corner; 4],
) -> Corner {
    let boxes: Vec<Area> = prefer.iter().map(|&c| legend_box(area, size, margin, c)).collect();
    let mut hits = [0usize; 4];
    let mut count = |x: f64, y: f64| {
        for (h, b) in hits.iter_mut().zip(&boxes) {
            if b.x0 <= x && x <= b.x1 && b.y0 <= y && y <= b.y1 {
                *h += 1;
            }
        }
    };
    for curve in curves {
        let finite = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite();
        for (i, p) in curve.iter().enumerate() {
            if !finite(p) {
                continue;
            }
            count(p.0, p.1);
            if let Some(q) = curve.get(i + 1).filter(|q| finite(q)) {
                // A segment that misses every box adds nothing between its
                // ends: skip its samples (loci run far off the view).
                let misses =
                    |b: &Area| p.0.max(q.0) < b.x0 || p.0.min(q.0) > b.x1 || p.1.max(q.1) < b.y0 || p.1.min(q.1) > b.y1;
                if boxes.iter().all(misses) {
                    continue;
                }
                let steps = (((q.0 - p.0).hypot(q.1 - p.1)) / 2.0).ceil().min(400.0) as usize;
                for s in 1..steps {
                    let t = s as f64 / steps as f64;
                    count(p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1));
                }
            }
        }
    }
    let best = (0..4).min_by_key(|&i| (hits[i], i)).unwrap_or(0);
    prefer[best]
}

/// What a legend row shows left of its text.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Swatch {
    /// A line segment `len` backend pixels long.
    Line { color: RGBColor, width: u32, len: u32 },
    /// A cross marker (the pole map's poles).
    Cross { color: RGBColor, size: u32, width: u32 },
    /// A filled dot (the pole map's current poles).
    Dot { color: RGBColor, size: u32 },
}

/// How a legend box looks: text font, inner margin (backend pixels), the
/// width of the swatch column, fill and border.
pub struct LegendStyle<'a> {
    pub font: TextStyle<'a>,
    pub margin: u32,
    pub swatch_width: u32,
    pub background: ShapeStyle,
    pub border: ShapeStyle,
}

impl<'a> LegendStyle<'a> {
    /// The plots' legend box: `font_px` text in the text colour, `margin`
    /// inside, the 30 px swatch column plotters used, a white fill of
    /// `opacity` and the light border.
    pub fn boxed(font_px: f64, margin: u32, opacity: f64) -> LegendStyle<'a> {
        LegendStyle {
            font: ("sans-serif", font_px).into_font().color(&TEXT),
            margin,
            swatch_width: 30,
            background: WHITE.mix(opacity).filled(),
            border: LEGEND_BORDER.into(),
        }
    }
}

/// Row offsets and box size of a legend of rows with text sizes `sizes`
/// (backend pixels) in a font of `font_px`: rows `1.25 font_px` apart, as
/// plotters lays out multi-line text. Returns each row's top and the
/// box's `(width, height)` with `margin` and the swatch column included.
pub fn legend_layout(sizes: &[(u32, u32)], font_px: f64, margin: u32, swatch_width: u32) -> (Vec<i32>, (i32, i32)) {
    let tops: Vec<i32> = (0..sizes.len()).map(|i| (i as f64 * font_px * 1.25).round() as i32).collect();
    let w = sizes.iter().map(|s| s.0 as i32).max().unwrap_or(0);
    let h = tops.iter().zip(sizes).map(|(t, s)| t + s.1 as i32).max().unwrap_or(0);
    (tops, (w + swatch_width as i32 + 2 * margin as i32, h + 2 * margin as i32))
}

/// Draws a legend of `rows` (label, swatch; rows with an empty label are
/// left out) in `corner` of `area` (the chart's plotting area, backend
/// pixels), 5 px in from its edges.
pub fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    rows: &[(&str, Swatch)],
    corner: Corner,
    style: &LegendStyle,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let rows: Vec<&(&str, Swatch)> = rows.iter().filter(|r| !r.0.is_empty()).collect();
    if rows.is_empty() {
        return Ok(());
    }
    let mut sizes = Vec::with_capacity(rows.len());
    for r in &rows {
        sizes.push(area.estimate_text_size(r.0, &style.font)?);
    }
    let (tops, (w, h)) = legend_layout(&sizes, style.font.font.get_size(), style.margin, style.swatch_width);
    let (aw, ah) = area.dim_in_pixel();
    let left = matches!(corner, Corner::UpperLeft | Corner::LowerLeft);
    let upper = matches!(corner, Corner::UpperLeft | Corner::UpperRight);
    let x = if left { 5 } else { aw as i32 - w - 5 };
    let y = if upper { 5 } else { ah as i32 - h - 5 };
    area.draw(&Rectangle::new([(x, y), (x + w, y + h)], style.background.filled()))?;
    area.draw(&Rectangle::new([(x, y), (x + w, y + h)], style.border))?;
    let m = style.margin as i32;
    for ((r, top), size) in rows.iter().zip(&tops).zip(&sizes) {
        let ty = y + m + top;
        area.draw_text(r.0, &style.font, (x + m + style.swatch_width as i32, ty))?;
        let (sx, sy) = (x + m, ty + size.1 as i32 / 2);
        match r.1 {
            Swatch::Line { color, width, len } => {
                area.draw(&PathElement::new(vec![(sx, sy), (sx + len as i32, sy)], color.stroke_width(width)))?
            }
            Swatch::Cross { color, size, width } => {
                area.draw(&Cross::new((sx, sy), size, color.stroke_width(width)))?
            }
            Swatch::Dot { color, size } => area.draw(&Circle::new((sx, sy), size, color.filled()))?,
        }
    }
    Ok(())
}
