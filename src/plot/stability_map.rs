//! Stability map: a grid over two parameters coloured by the rightmost
//! real part (or the minimum damping ratio) on a diverging colour map
//! centred at 0 (blue stable, red unstable), infeasible cells grey and
//! hatched (never coloured as stable), cells not computed yet pale, the
//! stability boundary `max Re = 0` as a contour (marching squares), and
//! the current point. Written once against plotters' `DrawingBackend`.

use super::style::{backend, AXIS, GRID_BOLD, LEGEND_BORDER, TEXT};
use super::PlotError;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// One cell of the map.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MapCell {
    /// Not computed yet.
    Pending,
    /// No operating point or no eigenvalues.
    Infeasible,
    /// Rightmost real part (1/s) and minimum damping ratio.
    Value { max_re: f64, min_damping: f64 },
}

impl MapCell {
    fn max_re(&self) -> Option<f64> {
        match *self {
            MapCell::Value { max_re, .. } if max_re.is_finite() => Some(max_re),
            _ => None,
        }
    }
}

/// What the colours show.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColourBy {
    MaxRe,
    MinDamping,
}

/// Everything the map draws.
#[derive(Clone, Debug, PartialEq)]
pub struct StabilityMapPlot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    /// Grid points (cell centres), in order.
    pub xs: Vec<f64>,
    pub ys: Vec<f64>,
    /// `cells[iy][ix]` at `(xs[ix], ys[iy])`.
    pub cells: Vec<Vec<MapCell>>,
    pub colour_by: ColourBy,
    /// The current values of both parameters.
    pub current: Option<(f64, f64)>,
    /// Only the legend's "now" entry (the marker itself is left to the
    /// caller, which draws it over a cached image of the rest).
    pub current_legend_only: bool,
    /// The boundary of the map before the last change of the model (same
    /// axes), drawn dotted, so the user sees how far it moved.
    pub previous: Vec<[(f64, f64); 2]>,
    /// Device pixels per CSS pixel (1 for SVG).
    pub pixel_ratio: f64,
}

/// Where the map's plotting area is, to turn a click into parameter values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapFrame {
    /// Left and right edge, backend pixels.
    pub x_px: (i32, i32),
    /// Top and bottom edge, backend pixels.
    pub y_px: (i32, i32),
    pub x: (f64, f64),
    pub y: (f64, f64),
    /// Segments of the stability boundary (max Re = 0) drawn.
    pub segments: usize,
}

impl MapFrame {
    /// The parameter values at backend pixel `(px, py)`, if inside.
    pub fn value_at(&self, px: f64, py: f64) -> Option<(f64, f64)> {
        let fx = (px - self.x_px.0 as f64) / (self.x_px.1 - self.x_px.0).max(1) as f64;
        let fy = (self.y_px.1 as f64 - py) / (self.y_px.1 - self.y_px.0).max(1) as f64;
        ((0.0..=1.0).contains(&fx) && (0.0..=1.0).contains(&fy))
            .then_some((self.x.0 + fx * (self.x.1 - self.x.0), self.y.0 + fy * (self.y.1 - self.y.0)))
    }
}

/// The zero level of `f` on the grid `xs` x `ys` by marching squares:
/// line segments in parameter coordinates, each inside one grid square
/// whose four corners are known (`f(ix, iy)` is `None` for an unknown or
/// infeasible corner; such squares get no segment). Crossings are linear
/// interpolations along the square's edges; a saddle is split by the
/// centre's mean.
pub fn zero_contour(xs: &[f64], ys: &[f64], f: impl Fn(usize, usize) -> Option<f64>) -> Vec<[(f64, f64); 2]> {
    let mut out = Vec::new();
    if xs.len() < 2 || ys.len() < 2 {
        return out;
    }
    for iy in 0..ys.len() - 1 {
        for ix in 0..xs.len() - 1 {
            // Corners counter-clockwise from bottom-left.
            let c = [(ix, iy), (ix + 1, iy), (ix + 1, iy + 1), (ix, iy + 1)];
            let v: Option<Vec<f64>> = c.iter().map(|&(i, j)| f(i, j)).collect();
            let Some(v) = v else { continue };
            let p: Vec<(f64, f64)> = c.iter().map(|&(i, j)| (xs[i], ys[j])).collect();
            let pos: Vec<bool> = v.iter().map(|&x| x >= 0.0).collect();
            // Edge k joins corner k and k+1; its crossing, if signs differ.
            let cross = |k: usize| -> Option<(f64, f64)> {
                let (a, b) = (k, (k + 1) % 4);
                (pos[a] != pos[b]).then(|| {
                    let t = v[a] / (v[a] - v[b]);
                    (p[a].0 + t * (p[b].0 - p[a].0), p[a].1 + t * (p[b].1 - p[a].1))
                })
            };
            let e: Vec<(usize, (f64, f64))> = (0..4).filter_map(|k| cross(k).map(|q| (k, q))).collect();
            match e.len() {
                2 => out.push([e[0].1, e[1].1]),
                4 => {
                    // Saddle: the centre's sign decides which corners join.
                    let centre = v.iter().sum::<f64>() / 4.0 >= 0.0;
                    if centre == pos[0] {
                        out.push([e[0].1, e[1].1]);
                        out.push([e[2].1, e[3].1]);
                    } else {
                        out.push([e[3].1, e[0].1]);
                        out.push([e[1].1, e[2].1]);
                    }
                }
                _ => {}
            }
        }
    }
    out
}

/// RdBu-like diverging colour at `t` in `[-1, 1]`: blue below 0, white at
/// 0, red above.
pub fn diverging(t: f64) -> (u8, u8, u8) {
    const STOPS: [(f64, (f64, f64, f64)); 7] = [
        (-1.0, (33.0, 102.0, 172.0)),
        (-0.6, (103.0, 169.0, 207.0)),
        (-0.25, (209.0, 229.0, 240.0)),
        (0.0, (247.0, 247.0, 247.0)),
        (0.25, (253.0, 219.0, 199.0)),
        (0.6, (239.0, 138.0, 98.0)),
        (1.0, (178.0, 24.0, 43.0)),
    ];
    let t = if t.is_finite() { t.clamp(-1.0, 1.0) } else { 0.0 };
    let k = STOPS.windows(2).position(|w| t <= w[1].0).unwrap_or(STOPS.len() - 2);
    let (a, b) = (STOPS[k], STOPS[k + 1]);
    let f = (t - a.0) / (b.0 - a.0);
    let m = |x: f64, y: f64| (x + f * (y - x)).round() as u8;
    (m(a.1 .0, b.1 .0), m(a.1 .1, b.1 .1), m(a.1 .2, b.1 .2))
}

/// Signed scale of the colours: each side of 0 saturates at its own
/// largest magnitude, through `asinh` for real parts (1/s spans decades).
#[derive(Clone, Copy, Debug)]
struct Scale {
    neg: f64,
    pos: f64,
    v0: f64,
    log: bool,
    /// `g(neg)` and `g(pos)`, once (`t` runs for every cell of every draw).
    g_neg: f64,
    g_pos: f64,
}

impl Scale {
    fn new(values: impl Iterator<Item = f64>, log: bool) -> Scale {
        let (mut neg, mut pos) = (0.0f64, 0.0f64);
        for v in values.filter(|v| v.is_finite()) {
            if v < 0.0 {
                neg = neg.max(-v);
            } else {
                pos = pos.max(v);
            }
        }
        let big = neg.max(pos);
        let v0 = if log { (big / 50.0).max(0.05) } else { 1.0 };
        let mut s = Scale { neg: neg.max(1e-9), pos: pos.max(1e-9), v0, log, g_neg: 1.0, g_pos: 1.0 };
        (s.g_neg, s.g_pos) = (s.g(s.neg), s.g(s.pos));
        s
    }
    fn g(&self, v: f64) -> f64 {
        if self.log {
            (v / self.v0).asinh()
        } else {
            v
        }
    }
    fn ginv(&self, u: f64) -> f64 {
        if self.log {
            self.v0 * u.sinh()
        } else {
            u
        }
    }
    /// Value -> `[-1, 1]`.
    fn t(&self, v: f64) -> f64 {
        if v < 0.0 {
            -self.g(-v) / self.g_neg
        } else {
            self.g(v) / self.g_pos
        }
    }
    /// `[-1, 1]` -> value.
    fn v(&self, t: f64) -> f64 {
        if t < 0.0 {
            -self.ginv(-t * self.g_neg)
        } else {
            self.ginv(t * self.g_pos)
        }
    }
}

/// `v` to two significant digits.
fn round2(v: f64) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let p = 10f64.powi(1 - v.abs().log10().floor() as i32);
    (v * p).round() / p
}

const INFEASIBLE: RGBColor = RGBColor(196, 198, 204);
const HATCH: RGBColor = RGBColor(120, 124, 134);
const PENDING: RGBColor = RGBColor(238, 239, 243);
const PREVIOUS: RGBColor = RGBColor(60, 60, 60);

fn edges(v: &[f64]) -> Vec<f64> {
    // Cell edges: midpoints, the ends at the first and last point.
    let mut e = Vec::with_capacity(v.len() + 1);
    e.push(v[0]);
    for w in v.windows(2) {
        e.push(0.5 * (w[0] + w[1]));
    }
    e.push(v[v.len() - 1]);
    e
}

fn range(v: &[f64]) -> (f64, f64) {
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if hi > lo {
        (lo, hi)
    } else {
        (lo - 0.5, lo + 0.5)
    }
}

/// An RGB bitmap drawn by the backend's `blit_bitmap` at `pos` (plotters'
/// own `BitMapElement` needs its bitmap backend feature).
struct CellBitmap {
    pos: (i32, i32),
    size: (u32, u32),
    rgb: Vec<u8>,
}

impl<'a> plotters::element::PointCollection<'a, (i32, i32)> for &'a CellBitmap {
    type Point = &'a (i32, i32);
    type IntoIter = std::iter::Once<&'a (i32, i32)>;
    fn point_iter(self) -> Self::IntoIter {
        std::iter::once(&self.pos)
    }
}

impl<DB: DrawingBackend> plotters::element::Drawable<DB> for CellBitmap {
    fn draw<I: Iterator<Item = (i32, i32)>>(
        &self,
        mut points: I,
        backend: &mut DB,
        _: (u32, u32),
    ) -> Result<(), plotters_backend::DrawingErrorKind<DB::ErrorType>> {
        match points.next() {
            Some(p) => backend.blit_bitmap(p, self.size, &self.rgb),
            None => Ok(()),
        }
    }
}

/// How the cells reach the backend.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CellsAs {
    /// One filled rectangle per run of one shade along a row (SVG: a
    /// vector image that scales).
    Rects,
    /// One bitmap of the plotting area (`blit_bitmap`): the page's canvas
    /// backend puts it with one `putImageData`, where thousands of
    /// rectangles cost a long task on every slice of a map.
    Bitmap,
}

/// Draws `plot` onto `area`; returns where the grid is.
pub fn draw_stability_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    plot: &StabilityMapPlot,
) -> Result<MapFrame, PlotError> {
    draw_stability_map_as(area, plot, CellsAs::Rects)
}

/// [`draw_stability_map`] with the cells drawn `cells_as`.
pub fn draw_stability_map_as<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    plot: &StabilityMapPlot,
    cells_as: CellsAs,
) -> Result<MapFrame, PlotError> {
    let k = if plot.pixel_ratio.is_finite() { plot.pixel_ratio.clamp(0.5, 4.0) } else { 1.0 };
    let px = |v: f64| (v * k).round().max(1.0) as u32;
    let font = |size: f64| ("sans-serif", size * k).into_font();
    area.fill(&WHITE).map_err(backend)?;
    let (nx, ny) = (plot.xs.len(), plot.ys.len());
    let finite = plot.xs.iter().chain(&plot.ys).all(|v| v.is_finite());
    if nx < 2 || ny < 2 || !finite || plot.cells.len() != ny || plot.cells.iter().any(|r| r.len() != nx) {
        area.draw(&Text::new("no map", (px(12.0) as i32, px(12.0) as i32), font(13.0).color(&TEXT)))
            .map_err(backend)?;
        area.present().map_err(backend)?;
        return Err(PlotError::NotFinite { series: "map grid".into() });
    }
    let (w, _) = area.dim_in_pixel();
    let legend_w = px(170.0).min(w / 3);
    let (main, legend) = area.split_horizontally(w - legend_w);
    let (xr, yr) = (range(&plot.xs), range(&plot.ys));
    let mut builder = ChartBuilder::on(&main);
    builder.margin(px(8.0)).x_label_area_size(px(40.0)).y_label_area_size(px(58.0));
    if !plot.title.is_empty() {
        builder.caption(plot.title.as_str(), font(13.0).color(&TEXT));
    }
    let mut c = builder.build_cartesian_2d(xr.0..xr.1, yr.0..yr.1).map_err(backend)?;
    c.configure_mesh()
        .disable_mesh()
        .x_desc(plot.x_label.as_str())
        .y_desc(plot.y_label.as_str())
        .x_labels(6)
        .y_labels(6)
        .x_label_formatter(&|v| super::lines::tick(*v))
        .y_label_formatter(&|v| super::lines::tick(*v))
        .label_style(font(12.0).color(&TEXT))
        .axis_desc_style(font(12.0).color(&TEXT))
        .bold_line_style(GRID_BOLD.stroke_width(px(1.0)))
        .axis_style(AXIS.stroke_width(px(1.0)))
        .draw()
        .map_err(backend)?;

    let values = plot.cells.iter().flatten().filter_map(|c| match (*c, plot.colour_by) {
        (MapCell::Value { max_re, .. }, ColourBy::MaxRe) => Some(max_re),
        (MapCell::Value { min_damping, .. }, ColourBy::MinDamping) => Some(min_damping),
        _ => None,
    });
    let scale = Scale::new(values, plot.colour_by == ColourBy::MaxRe);
    let (ex, ey) = (edges(&plot.xs), edges(&plot.ys));
    let mut rects: Vec<(RGBColor, usize, f64, f64)> = Vec::with_capacity(nx * ny);
    let mut hatch = Vec::new();
    for (iy, row) in plot.cells.iter().enumerate() {
        for (ix, cell) in row.iter().enumerate() {
            let (x0, x1, y0, y1) = (ex[ix], ex[ix + 1], ey[iy], ey[iy + 1]);
            let colour = match *cell {
                MapCell::Pending => PENDING,
                MapCell::Infeasible => {
                    // Every third diagonal: continuous hatch lines across
                    // an infeasible region.
                    if (ix + 3 * ny - iy) % 3 == 0 {
                        hatch.push([(x0, y0), (x1, y1)]);
                    }
                    INFEASIBLE
                }
                MapCell::Value { max_re, min_damping } => {
                    let v = if plot.colour_by == ColourBy::MaxRe { max_re } else { min_damping };
                    let t = scale.t(v);
                    // Damping: negative is unstable (red), so flip the sign.
                    let t = if plot.colour_by == ColourBy::MaxRe { t } else { -t };
                    // 40 shades a side (the eye sees no more), so that
                    // neighbours of one shade become one rectangle.
                    let t = if t == 0.0 { 0.0 } else { t.signum() * ((t.abs() * 40.0).ceil() / 40.0) };
                    let (r, g, b) = diverging(t);
                    RGBColor(r, g, b)
                }
            };
            // A run of one colour along the row is one rectangle.
            match rects.last_mut() {
                Some((c, ry, _, rx1)) if *c == colour && *ry == iy && ix > 0 => *rx1 = x1,
                _ => rects.push((colour, iy, x0, x1)),
            }
        }
    }
    match cells_as {
        CellsAs::Rects => {
            let rects: Vec<_> = rects
                .into_iter()
                .map(|(colour, iy, x0, x1)| Rectangle::new([(x0, ey[iy]), (x1, ey[iy + 1])], colour.filled()))
                .collect();
            c.draw_series(rects).map_err(backend)?;
        }
        CellsAs::Bitmap => {
            // The same runs, rasterised over the plotting area (backend
            // pixels relative to its top left corner).
            let (xr, yr) = c.plotting_area().get_pixel_range();
            let (w, h) = ((xr.end - xr.start).max(0) as usize, (yr.end - yr.start).max(0) as usize);
            let mut buf = vec![255u8; w * h * 3];
            for (colour, iy, x0, x1) in rects {
                let (ax, ay) = c.backend_coord(&(x0, ey[iy + 1]));
                let (bx, by) = c.backend_coord(&(x1, ey[iy]));
                let clamp = |v: i32, lo: i32, n: usize| (v - lo).clamp(0, n as i32) as usize;
                let (px0, px1) = (clamp(ax.min(bx), xr.start, w), clamp(ax.max(bx), xr.start, w));
                let (py0, py1) = (clamp(ay.min(by), yr.start, h), clamp(ay.max(by), yr.start, h));
                for py in py0..py1 {
                    for px in px0..px1 {
                        let o = (py * w + px) * 3;
                        buf[o..o + 3].copy_from_slice(&[colour.0, colour.1, colour.2]);
                    }
                }
            }
            let bitmap = CellBitmap { pos: (0, 0), size: (w as u32, h as u32), rgb: buf };
            c.plotting_area().strip_coord_spec().draw(&bitmap).map_err(backend)?;
        }
    }
    c.draw_series(hatch.into_iter().map(|s| PathElement::new(s.to_vec(), HATCH.stroke_width(px(1.0)))))
        .map_err(backend)?;
    let seg = zero_contour(&plot.xs, &plot.ys, |ix, iy| plot.cells[iy][ix].max_re());
    c.draw_series(seg.iter().map(|s| PathElement::new(s.to_vec(), BLACK.stroke_width(px(2.0))))).map_err(backend)?;
    // The previous boundary: a dot per segment (one cell long), a dotted line.
    c.draw_series(plot.previous.iter().map(|s| {
        let m = (0.5 * (s[0].0 + s[1].0), 0.5 * (s[0].1 + s[1].1));
        Circle::new(m, px(1.6), PREVIOUS.filled())
    }))
    .map_err(backend)?;
    let mut outside = false;
    if let Some((x, y)) = plot.current {
        let inside = x.is_finite() && y.is_finite() && (xr.0..=xr.1).contains(&x) && (yr.0..=yr.1).contains(&y);
        if inside && !plot.current_legend_only {
            let r = px(6.0) as i32;
            c.draw_series([EmptyElement::at((x, y))
                + Circle::new((0, 0), r, WHITE.filled())
                + Circle::new((0, 0), r, BLACK.stroke_width(px(2.0)))
                + Circle::new((0, 0), (r / 3).max(1), BLACK.filled())])
                .map_err(backend)?;
        } else if !inside {
            outside = true;
        }
    }
    let (xp, yp) = c.plotting_area().get_pixel_range();
    let frame = MapFrame { x_px: (xp.start, xp.end), y_px: (yp.start, yp.end), x: xr, y: yr, segments: seg.len() };

    // Legend: the colour bar, then the swatches.
    let lx = px(8.0) as i32;
    let top = px(28.0) as i32;
    let bar_h = (frame.y_px.1 - frame.y_px.0 - px(190.0) as i32).max(px(50.0) as i32);
    let bar_w = px(14.0) as i32;
    let title = if plot.colour_by == ColourBy::MaxRe { "max Re \u{03bb} (1/s)" } else { "min \u{03b6}" };
    legend.draw(&Text::new(title, (lx, top - px(18.0) as i32), font(12.0).color(&TEXT))).map_err(backend)?;
    let steps = 64;
    for s in 0..steps {
        let t1 = 1.0 - 2.0 * s as f64 / steps as f64;
        let t = if plot.colour_by == ColourBy::MaxRe { t1 } else { -t1 };
        let (r, g, b) = diverging(t);
        let y0 = top + bar_h * s / steps;
        let y1 = top + bar_h * (s + 1) / steps + 1;
        legend.draw(&Rectangle::new([(lx, y0), (lx + bar_w, y1)], RGBColor(r, g, b).filled())).map_err(backend)?;
    }
    legend
        .draw(&Rectangle::new([(lx, top), (lx + bar_w, top + bar_h)], LEGEND_BORDER.stroke_width(1)))
        .map_err(backend)?;
    for t in [1.0, 0.5, 0.0, -0.5, -1.0] {
        let y = top + ((1.0 - t) / 2.0 * bar_h as f64).round() as i32;
        let v = scale.v(t);
        let label = if t == 0.0 { "0".to_string() } else { super::lines::tick(round2(v)) };
        legend
            .draw(&Text::new(
                label,
                (lx + bar_w + px(4.0) as i32, y),
                font(11.0).color(&TEXT).pos(Pos::new(HPos::Left, VPos::Center)),
            ))
            .map_err(backend)?;
    }
    let side = |t: &str, y: i32| Text::new(t.to_string(), (lx, y), font(11.0).color(&TEXT));
    let mut y = top + bar_h + px(10.0) as i32;
    legend.draw(&side("blue stable, red unstable", y)).map_err(backend)?;
    y += px(20.0) as i32;
    let sw = px(14.0) as i32;
    // Infeasible swatch, hatched.
    legend.draw(&Rectangle::new([(lx, y), (lx + sw, y + sw)], INFEASIBLE.filled())).map_err(backend)?;
    for d in [0, sw / 2] {
        legend
            .draw(&PathElement::new(vec![(lx + d, y + sw), (lx + sw, y + d)], HATCH.stroke_width(px(1.0))))
            .map_err(backend)?;
        legend
            .draw(&PathElement::new(vec![(lx, y + sw - d), (lx + sw - d, y)], HATCH.stroke_width(px(1.0))))
            .map_err(backend)?;
    }
    legend
        .draw(&Text::new("infeasible: no", (lx + sw + px(6.0) as i32, y), font(11.0).color(&TEXT)))
        .map_err(backend)?;
    legend
        .draw(&Text::new("operating point", (lx + sw + px(6.0) as i32, y + px(13.0) as i32), font(11.0).color(&TEXT)))
        .map_err(backend)?;
    y += px(32.0) as i32;
    legend.draw(&Rectangle::new([(lx, y), (lx + sw, y + sw)], PENDING.filled())).map_err(backend)?;
    legend
        .draw(&Text::new("not computed yet", (lx + sw + px(6.0) as i32, y), font(11.0).color(&TEXT)))
        .map_err(backend)?;
    y += px(22.0) as i32;
    legend
        .draw(&PathElement::new(vec![(lx, y + sw / 2), (lx + sw, y + sw / 2)], BLACK.stroke_width(px(2.0))))
        .map_err(backend)?;
    legend
        .draw(&Text::new("boundary: max Re = 0", (lx + sw + px(6.0) as i32, y), font(11.0).color(&TEXT)))
        .map_err(backend)?;
    if !plot.previous.is_empty() {
        y += px(22.0) as i32;
        for d in 0..4 {
            let cx = lx + d * sw / 3;
            legend.draw(&Circle::new((cx, y + sw / 2), px(1.6), PREVIOUS.filled())).map_err(backend)?;
        }
        legend
            .draw(&Text::new("boundary before", (lx + sw + px(6.0) as i32, y), font(11.0).color(&TEXT)))
            .map_err(backend)?;
        legend
            .draw(&Text::new(
                "the last change",
                (lx + sw + px(6.0) as i32, y + px(13.0) as i32),
                font(11.0).color(&TEXT),
            ))
            .map_err(backend)?;
        y += px(10.0) as i32;
    }
    y += px(22.0) as i32;
    let r = px(6.0) as i32;
    legend
        .draw(
            &(EmptyElement::at((lx + sw / 2, y + sw / 2))
                + Circle::new((0, 0), r, WHITE.filled())
                + Circle::new((0, 0), r, BLACK.stroke_width(px(2.0)))),
        )
        .map_err(backend)?;
    let now = if outside { "now (off the map)" } else { "now" };
    legend.draw(&Text::new(now, (lx + sw + px(6.0) as i32, y), font(11.0).color(&TEXT))).map_err(backend)?;
    area.present().map_err(backend)?;
    Ok(frame)
}

/// Renders `plot` to an SVG document.
#[cfg(not(target_arch = "wasm32"))]
pub fn stability_map_svg(plot: &StabilityMapPlot, width: u32, height: u32) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let area = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        draw_stability_map(&area, plot)?;
    }
    Ok(svg)
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    fn plot(f: impl Fn(f64, f64) -> MapCell) -> StabilityMapPlot {
        let xs: Vec<f64> = (0..20).map(|i| i as f64 / 19.0).collect();
        let ys: Vec<f64> = (0..10).map(|i| i as f64 / 9.0).collect();
        let cells = ys.iter().map(|&y| xs.iter().map(|&x| f(x, y)).collect()).collect();
        StabilityMapPlot {
            title: "GFL".into(),
            x_label: "Zg (pu)".into(),
            y_label: "kp_pll".into(),
            xs,
            ys,
            cells,
            colour_by: ColourBy::MaxRe,
            current: Some((0.3, 0.5)),
            current_legend_only: false,
            previous: vec![],
            pixel_ratio: 1.0,
        }
    }

    #[test]
    fn the_contour_of_a_plane_is_its_zero_line() {
        let xs: Vec<f64> = (0..11).map(|i| i as f64 / 10.0).collect();
        let ys = xs.clone();
        // f = x + 0.5 y - 0.6: zero on x = 0.6 - 0.5 y.
        let seg = zero_contour(&xs, &ys, |i, j| Some(xs[i] + 0.5 * ys[j] - 0.6));
        assert!(!seg.is_empty());
        for s in &seg {
            for (x, y) in s {
                assert!((x + 0.5 * y - 0.6).abs() < 1e-12, "({x}, {y})");
            }
        }
        // Unknown corners give no segment.
        assert!(zero_contour(&xs, &ys, |_, _| None).is_empty());
    }

    #[test]
    fn colours_diverge_from_white_at_zero() {
        assert_eq!(diverging(0.0), (247, 247, 247));
        let (r, _, b) = diverging(-1.0);
        assert!(b > r);
        let (r, _, b) = diverging(1.0);
        assert!(r > b);
        assert_eq!(diverging(f64::NAN), diverging(0.0));
        let s = Scale::new([-100.0, 5.0].into_iter(), true);
        assert!((s.t(-100.0) + 1.0).abs() < 1e-12 && (s.t(5.0) - 1.0).abs() < 1e-12 && s.t(0.0) == 0.0);
        assert!((s.v(s.t(-7.0)) + 7.0).abs() < 1e-9);
    }

    #[test]
    fn the_svg_has_cells_boundary_hatching_legend_and_current_point() {
        let p = plot(|x, y| {
            if x > 0.9 {
                MapCell::Infeasible
            } else if y > 0.95 {
                MapCell::Pending
            } else {
                MapCell::Value { max_re: 10.0 * (x - 0.5), min_damping: 0.5 - x }
            }
        });
        let svg = stability_map_svg(&p, 640, 400).unwrap();
        assert!(svg.contains("Zg (pu)") && svg.contains("kp_pll"));
        for t in ["infeasible: no", "not computed yet", "boundary: max Re = 0", "max Re"] {
            assert!(svg.contains(t), "{t}");
        }
        // Infeasible cells are grey, never a colour of the stable side.
        assert!(svg.contains("#C4C6CC") || svg.contains("#c4c6cc"), "infeasible grey");
        // A boundary stroke: black polylines.
        assert!(svg.matches("stroke=\"#000000\"").count() >= 9, "contour segments");
        let frame = draw_frame(&p);
        let (x, y) = frame.value_at(0.5 * (frame.x_px.0 + frame.x_px.1) as f64, frame.y_px.0 as f64).unwrap();
        assert!((x - 0.5).abs() < 0.01 && (y - 1.0).abs() < 1e-9, "({x}, {y})");
        assert!(frame.value_at(-5.0, 0.0).is_none());
        let mut d = p.clone();
        d.colour_by = ColourBy::MinDamping;
        d.current = Some((5.0, 5.0));
        let svg = stability_map_svg(&d, 640, 400).unwrap();
        assert!(svg.contains("min \u{03b6}") && svg.contains("now (off the map)"));
        assert!(!svg.contains("boundary before"));
        d.previous = vec![[(0.1, 0.1), (0.2, 0.2)]];
        assert!(stability_map_svg(&d, 640, 400).unwrap().contains("boundary before"));
    }

    fn draw_frame(p: &StabilityMapPlot) -> MapFrame {
        let mut svg = String::new();
        let area = SVGBackend::with_string(&mut svg, (640, 400)).into_drawing_area();
        draw_stability_map(&area, p).unwrap()
    }

    #[test]
    fn a_malformed_grid_is_an_error_not_a_panic() {
        let mut p = plot(|_, _| MapCell::Pending);
        p.cells.pop();
        assert!(stability_map_svg(&p, 300, 200).is_err());
        let mut p = plot(|_, _| MapCell::Pending);
        p.xs[3] = f64::NAN;
        assert!(stability_map_svg(&p, 300, 200).is_err());
    }

    /// Records filled rectangles and bitmaps (what the cells become).
    type Rects = Vec<((u8, u8, u8), (i32, i32), (i32, i32))>;
    type Bitmap = Option<((i32, i32), (u32, u32), Vec<u8>)>;

    #[derive(Clone, Default)]
    struct Recorder {
        rects: std::rc::Rc<std::cell::RefCell<Rects>>,
        bitmap: std::rc::Rc<std::cell::RefCell<Bitmap>>,
    }

    impl DrawingBackend for Recorder {
        type ErrorType = std::fmt::Error;
        fn get_size(&self) -> (u32, u32) {
            (640, 400)
        }
        fn ensure_prepared(&mut self) -> Result<(), plotters_backend::DrawingErrorKind<std::fmt::Error>> {
            Ok(())
        }
        fn present(&mut self) -> Result<(), plotters_backend::DrawingErrorKind<std::fmt::Error>> {
            Ok(())
        }
        fn draw_pixel(
            &mut self,
            _: (i32, i32),
            _: plotters_backend::BackendColor,
        ) -> Result<(), plotters_backend::DrawingErrorKind<std::fmt::Error>> {
            Ok(())
        }
        fn draw_rect<S: plotters_backend::BackendStyle>(
            &mut self,
            a: (i32, i32),
            b: (i32, i32),
            style: &S,
            fill: bool,
        ) -> Result<(), plotters_backend::DrawingErrorKind<std::fmt::Error>> {
            if fill {
                self.rects.borrow_mut().push((style.color().rgb, a, b));
            }
            Ok(())
        }
        fn draw_text<S: plotters_backend::BackendTextStyle>(
            &mut self,
            _: &str,
            _: &S,
            _: (i32, i32),
        ) -> Result<(), plotters_backend::DrawingErrorKind<std::fmt::Error>> {
            Ok(())
        }
        fn blit_bitmap(
            &mut self,
            pos: (i32, i32),
            size: (u32, u32),
            src: &[u8],
        ) -> Result<(), plotters_backend::DrawingErrorKind<std::fmt::Error>> {
            *self.bitmap.borrow_mut() = Some((pos, size, src.to_vec()));
            Ok(())
        }
    }

    #[test]
    fn the_cells_as_one_bitmap_have_the_colours_of_the_cells_as_rectangles() {
        let p = plot(|x, y| {
            if x > 0.8 {
                MapCell::Infeasible
            } else {
                MapCell::Value { max_re: 10.0 * (x - y), min_damping: 0.1 }
            }
        });
        let a = Recorder::default();
        let f = draw_stability_map_as(&a.clone().into_drawing_area(), &p, CellsAs::Rects).unwrap();
        let rects = (f, a.rects.borrow().clone());
        let b = Recorder::default();
        let frame = draw_stability_map_as(&b.clone().into_drawing_area(), &p, CellsAs::Bitmap).unwrap();
        assert_eq!(frame, rects.0, "the same frame either way");
        let ((bx, by), (w, h), rgb) = b.bitmap.borrow().clone().expect("one bitmap");
        let (fx, fy) = (frame.x_px, frame.y_px);
        let inside = |(x, y): (i32, i32)| fx.0 <= x && x <= fx.1 && fy.0 <= y && y <= fy.1;
        let cells: Vec<_> = rects
            .1
            .iter()
            .filter(|(_, a, b)| inside(*a) && inside(*b) && (*a, *b) != ((fx.0, fy.0), (fx.1, fy.1)))
            .collect();
        assert!(cells.len() >= 20, "one rectangle or more per row: {}", cells.len());
        let mut distinct = std::collections::BTreeSet::new();
        for (c, a, b) in cells {
            let (cx, cy) = ((a.0 + b.0) / 2 - bx, (a.1 + b.1) / 2 - by);
            assert!(cx >= 0 && cy >= 0 && (cx as u32) < w && (cy as u32) < h, "({cx}, {cy}) in {w}x{h}");
            let o = (cy as usize * w as usize + cx as usize) * 3;
            assert_eq!((rgb[o], rgb[o + 1], rgb[o + 2]), *c, "pixel at the centre of a run of cells");
            distinct.insert(*c);
        }
        assert!(distinct.len() > 5, "shades of both signs and the infeasible grey: {distinct:?}");
    }
}
