//! Where a plot's legend goes: the corner of the plotting area where its
//! box covers the least of the plot's data (curves and markers), so on a
//! small canvas (a phone's 390 px) the legend does not sit on the loci or
//! the curves it explains. Decided from the data as drawn (backend pixels),
//! before the legend is drawn; plotters then places it in that corner.

use plotters::chart::SeriesLabelPosition;

/// A corner of the plotting area.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Corner {
    UpperLeft,
    UpperRight,
    LowerLeft,
    LowerRight,
}

impl Corner {
    /// plotters' name for the corner.
    pub fn position(self) -> SeriesLabelPosition {
        match self {
            Corner::UpperLeft => SeriesLabelPosition::UpperLeft,
            Corner::UpperRight => SeriesLabelPosition::UpperRight,
            Corner::LowerLeft => SeriesLabelPosition::LowerLeft,
            Corner::LowerRight => SeriesLabelPosition::LowerRight,
        }
    }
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
